#pragma once
// The files of a finished run folder, written from its RunResults (by the study after its
// last work unit, and by `sumonav merge` from shard stores): summary.json, outages.csv,
// results.sqlite, tracks.geojson, report.html. Formats: docs/results.md, docs/monte-carlo.md.

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "sumonav/results/run_results.hpp"

namespace sumonav::results {

struct RunFolderFiles {
  bool sqlite = true;
  bool tracks = true;
  bool report = true;
  bool paper_tables = false;  ///< the seed paper's values beside ours (outputs.paper_tables)
};

/// Writes the files into `folder` (each atomically) and returns the summary. `study` goes to
/// results.sqlite's study table, `program` (name and version) to its header. Throws Error
/// (disk full, unwritable) / DataError.
nlohmann::json write_run_folder_files(const std::string& folder, const RunResults& r,
                                      const std::map<std::string, std::string>& study, const RunFolderFiles& files,
                                      const std::string& program);

}  // namespace sumonav::results
