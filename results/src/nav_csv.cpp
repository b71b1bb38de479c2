#include "sumonav/results/nav_csv.hpp"

#include <cmath>
#include <filesystem>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"

namespace sumonav::results {

const char* const kNavCsvHeader =
    "t_s,lat_deg,lon_deg,h_m,v_east_mps,v_north_mps,v_up_mps,roll_deg,pitch_deg,azimuth_deg,outage,err_2d_m\n";

std::string nav_csv_name(const std::string& stem, const NavRow& row) {
  return "nav_" + (stem.empty() ? std::string() : stem + "_") + std::string(row.scheme) + "_" +
         std::string(row.method) + (row.variants > 1 ? "_variant" + std::to_string(row.visible_variant) : "") + ".csv";
}

NavCsvWriter::NavCsvWriter(std::string folder, std::string stem) : folder_(std::move(folder)), stem_(std::move(stem)) {}

void NavCsvWriter::write(const NavRow& row) {
  const std::string name = nav_csv_name(stem_, row);
  auto it = files_.find(name);
  if (it == files_.end()) {
    const std::string path = (std::filesystem::path(folder_) / name).string();
    it = files_.emplace(name, std::ofstream(path, std::ios::binary)).first;
    if (!it->second) throw Error("cannot create '" + path + "'");
    it->second << kNavCsvHeader;
  }
  const NavSolution& n = *row.solution;
  line_.clear();
  for (const double v :
       {n.t_s, units::rad_to_deg(n.position.lat_rad), units::rad_to_deg(n.position.lon_rad), n.position.h_m,
        n.v_enu.x(), n.v_enu.y(), n.v_enu.z(), units::rad_to_deg(n.roll_rad), units::rad_to_deg(n.pitch_rad),
        units::rad_to_deg(n.azimuth_rad), static_cast<double>(row.outage)}) {
    line_ += format_number(v);
    line_ += ',';
  }
  if (!std::isnan(row.err_2d_m)) line_ += format_number(row.err_2d_m);
  line_ += '\n';
  it->second << line_;
}

void NavCsvWriter::close() {
  for (auto& [name, f] : files_) {
    f.flush();
    if (!f) throw Error("cannot write '" + (std::filesystem::path(folder_) / name).string() + "' (disk full?)");
  }
}

}  // namespace sumonav::results
