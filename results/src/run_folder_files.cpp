#include "sumonav/results/run_folder_files.hpp"

#include <filesystem>

#include "sumonav/core/file_io.hpp"
#include "sumonav/results/report_html.hpp"
#include "sumonav/results/results_store.hpp"
#include "sumonav/results/run_summary.hpp"
#include "sumonav/results/tracks_geojson.hpp"

namespace sumonav::results {

nlohmann::json write_run_folder_files(const std::string& folder, const RunResults& r,
                                      const std::map<std::string, std::string>& study, const RunFolderFiles& files,
                                      const std::string& program) {
  const auto file = [&folder](const char* name) { return (std::filesystem::path(folder) / name).string(); };
  const nlohmann::json summary = summarize(r);
  write_file_atomically(file("summary.json"), summary.dump(2) + "\n");
  write_file_atomically(file("outages.csv"), outages_csv(r));
  if (files.sqlite) write_results_sqlite(file("results.sqlite"), r, program, study);
  if (files.tracks) write_file_atomically(file("tracks.geojson"), tracks_geojson(r));
  if (files.report) {
    ReportOptions options;
    options.paper_tables = files.paper_tables;
    write_file_atomically(file("report.html"), report_html(r, summary, options));
  }
  return summary;
}

}  // namespace sumonav::results
