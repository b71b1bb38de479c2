#pragma once
// Checks of SUMO demand files before SUMO sees them. libsumo 1.15 aborts the whole host
// process on some bad values (NaN in departSpeed or accel, for instance) and only warns when
// it drops vehicles whose departures are out of order; both are caught here and reported as
// errors naming the file and line.

#include <string>
#include <vector>

namespace sumonav::sim {

/// Throws DataError ("file:line") when a route file has an attribute whose value is NaN or
/// infinite, or numeric departure times (vehicle/trip/person depart, flow begin) that
/// decrease.
void validate_route_file(const std::string& path);

/// The route files a .sumocfg names (<route-files value="a,b"/>), resolved against its folder.
std::vector<std::string> route_files_of_sumocfg(const std::string& sumocfg_path);

}  // namespace sumonav::sim
