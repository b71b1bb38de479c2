#pragma once
// Navigation files: one CSV per (vehicle, scheme, method, satellite-count variant) with every
// output instant of that filter, written by `sumonav run` (outputs.nav_csv) and `sumonav
// replay` alike. Columns (docs/results.md): t_s, lat_deg, lon_deg, h_m, v_east_mps,
// v_north_mps, v_up_mps, roll_deg, pitch_deg, azimuth_deg, outage (1-based id, 0 outside),
// err_2d_m (empty without truth).

#include <fstream>
#include <map>
#include <string>
#include <string_view>

#include "sumonav/core/types.hpp"

namespace sumonav::results {

/// One output instant of one filter.
struct NavRow {
  std::string_view scheme;  ///< "lc2d" / "tc3d"
  std::string_view method;  ///< the method id
  int visible_variant = 0;  ///< index of the satellite-count variant
  int variants = 1;         ///< how many variants the session runs
  const NavSolution* solution = nullptr;
  int outage = 0;         ///< 1-based outage id, 0 outside
  double err_2d_m = 0.0;  ///< NaN without truth [m]
};

/// The header line of a navigation file (with its newline).
extern const char* const kNavCsvHeader;

/// The file name of a row: nav_[<stem>_]<scheme>_<method>[_variant<k>].csv, the variant suffix
/// only when the session runs more than one.
std::string nav_csv_name(const std::string& stem, const NavRow& row);

/// The files of one drive in `folder`, each opened (with its header) when its first row arrives.
class NavCsvWriter {
 public:
  NavCsvWriter(std::string folder, std::string stem);
  /// Appends the row; throws Error when its file cannot be created.
  void write(const NavRow& row);
  /// Flushes every file; throws Error (naming the file) when a write failed (disk full).
  void close();

 private:
  std::string folder_;
  std::string stem_;
  std::map<std::string, std::ofstream> files_;
  std::string line_;
};

}  // namespace sumonav::results
