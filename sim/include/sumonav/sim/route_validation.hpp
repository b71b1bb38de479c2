#pragma once
// Checks of SUMO demand and additional files before SUMO sees them. libsumo 1.15 aborts the
// whole host process on some bad values (NaN in departSpeed or in a vType's accel, for
// instance) and only warns when it drops vehicles whose departures are out of order; both are
// caught here and reported as errors naming the file and line. The screen reads attribute
// values as SUMO's XML parser delivers them: either quote, blanks around '=', values across
// lines, character and entity references, any element (vType, vehicle, flow, ...).

#include <string>
#include <vector>

namespace sumonav::sim {

/// Throws DataError ("file:line") when a route or additional file has an attribute whose value
/// reads as a non-finite number (NaN in any spelling, infinity, or beyond the range of a
/// double such as 1e999), numeric departure times (vehicle/trip/person/container depart, flow
/// begin) that decrease, a document type with its own entity declarations (which the screen
/// cannot expand as SUMO's parser would), or an unterminated tag, comment or attribute value.
/// Throws DataError when the file cannot be read.
void validate_route_file(const std::string& path);

/// The route files a .sumocfg names (<route-files value="a,b"/>), resolved against its folder.
std::vector<std::string> route_files_of_sumocfg(const std::string& sumocfg_path);

/// The additional files a .sumocfg names (<additional-files value="a,b"/>), resolved the same way.
std::vector<std::string> additional_files_of_sumocfg(const std::string& sumocfg_path);

}  // namespace sumonav::sim
