// SUMO XML text of a canyon layout: plain nodes and edges for netconvert, building polygons,
// demand and the simulation config. Only locale-independent number formatting (to_chars) is
// used, and nothing depends on the time or the machine, so the same layout gives the same bytes.

#include <charconv>

#include "sumonav/core/csv.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/maps/canyon_generator.hpp"

namespace sumonav::maps {
namespace {

constexpr const char* kXmlDecl = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
constexpr const char* kXsi =
    "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
    "xsi:noNamespaceSchemaLocation=\"http://sumo.dlr.de/xsd/";

std::string fixed(double v, int decimals) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

std::string deg(double rad) { return format_number(units::rad_to_deg(rad)); }

// Every file names the parameters that made it, so a folder documents itself.
std::string provenance(const CanyonConfig& c, const std::string& what) {
  return "<!-- " + what + " | sumonav map generate: blocks " + std::to_string(c.blocks_east) + "x" +
         std::to_string(c.blocks_north) + ", block size " + format_number(c.block_size_m) + " m, street width " +
         format_number(c.street_width_m) + " m (face to face), heights " + "normal(" + format_number(c.height_mean_m) +
         ", " + format_number(c.height_sd_m) + ") m truncated at >= " + format_number(kMinBuildingHeight_m) +
         " m, lanes " + std::to_string(c.lanes_per_direction) + " per direction, speed " +
         format_number(c.speed_limit_mps) + " m/s, vehicles " + std::to_string(c.equipped_vehicles) + " equipped + " +
         std::to_string(c.background_vehicles) + " background, duration " + format_number(c.duration_s) + " s" +
         (c.equipped_drive_s > 0.0 ? ", equipped drive " + format_number(c.equipped_drive_s) + " s" : "") + ", seed " +
         std::to_string(c.seed) + ", origin " + deg(c.origin.lat_rad) + "," + deg(c.origin.lon_rad) + " -->\n";
}

std::string nodes_xml(const CanyonLayout& g) {
  std::string s = kXmlDecl;
  s += provenance(g.config, "street-grid nodes, x = lon, y = lat [deg WGS84]; read by netconvert with proj.utm");
  s += "<nodes " + std::string(kXsi) + "nodes_file.xsd\">\n";
  for (const GridNode& n : g.nodes) {
    s += "    <node id=\"" + n.id + "\" x=\"" + deg(n.lon_rad) + "\" y=\"" + deg(n.lat_rad) + "\" type=\"" +
         (n.traffic_light ? "traffic_light" : "priority") + "\"/>\n";
  }
  s += "</nodes>\n";
  return s;
}

std::string edges_xml(const CanyonLayout& g) {
  const CanyonConfig& c = g.config;
  const std::string attrs = "\" numLanes=\"" + std::to_string(c.lanes_per_direction) + "\" speed=\"" +
                            format_number(c.speed_limit_mps) + "\" width=\"" + format_number(kLaneWidth_m) + "\"/>\n";
  std::string s = kXmlDecl;
  s += provenance(c, "street-grid edges, one per direction of every street");
  s += "<edges " + std::string(kXsi) + "edges_file.xsd\">\n";
  for (const GridEdge& e : g.edges) {
    s += "    <edge id=\"" + e.id + "\" from=\"" + g.nodes[e.from].id + "\" to=\"" + g.nodes[e.to].id + attrs;
  }
  s += "</edges>\n";
  return s;
}

std::string buildings_xml(const CanyonLayout& g) {
  const CanyonConfig& c = g.config;
  const LocalEnuFrame frame(Geodetic{c.origin.lat_rad, c.origin.lon_rad, 0.0});
  std::string s = kXmlDecl;
  s += provenance(c, "buildings: shape in lon,lat [deg WGS84] (geo=\"1\"), height [m]");
  s += "<additional " + std::string(kXsi) + "additional_file.xsd\">\n";
  for (const Building& b : g.buildings) {
    std::string shape;
    // Closed ring: SUMO draws filled polygons either way, but readers of the file get the
    // footprint without having to know that convention.
    for (std::size_t k = 0; k <= b.footprint.size(); ++k) {
      const Point2& p = b.footprint[k % b.footprint.size()];
      const Geodetic q = frame.to_geodetic(Eigen::Vector3d(p.east_m, p.north_m, 0.0));
      if (k > 0) shape += ' ';
      shape += deg(q.lon_rad) + "," + deg(q.lat_rad);
    }
    s += "    <poly id=\"" + b.id +
         "\" type=\"building\" color=\"0.72,0.66,0.58\" fill=\"1\" layer=\"-1\" geo=\"1\" "
         "shape=\"" +
         shape + "\">\n" + "        <param key=\"height\" value=\"" + fixed(b.height_m, 2) + "\"/>\n" + "    </poly>\n";
  }
  s += "</additional>\n";
  return s;
}

std::string routes_xml(const CanyonLayout& g) {
  std::string s = kXmlDecl;
  s += provenance(g.config, "demand: equipped test vehicles and background traffic");
  s += "<routes " + std::string(kXsi) + "routes_file.xsd\">\n";
  s += "    <vType id=\"equipped\" vClass=\"passenger\" color=\"1,0,0\">\n"
       "        <param key=\"sumonav.equipped\" value=\"true\"/>\n"
       "    </vType>\n"
       "    <vType id=\"background\" vClass=\"passenger\" color=\"0.8,0.8,0.8\"/>\n";
  for (const DemandVehicle& v : g.vehicles) {
    std::string edges;
    for (std::size_t k = 0; k < v.route.size(); ++k) {
      if (k > 0) edges += ' ';
      edges += g.edges[v.route[k]].id;
    }
    s += "    <vehicle id=\"" + v.id + "\" type=\"" + (v.kind == VehicleKind::equipped ? "equipped" : "background") +
         "\" depart=\"" + fixed(v.depart_s, 1) + "\" departLane=\"best\">\n" + "        <route edges=\"" + edges +
         "\"/>\n" + "    </vehicle>\n";
  }
  s += "</routes>\n";
  return s;
}

std::string sumo_config(const CanyonLayout& g) {
  const CanyonConfig& c = g.config;
  std::string s = kXmlDecl;
  s += provenance(c, "SUMO configuration: sumo -c " + std::string(kSumoConfigFile));
  s += "<configuration " + std::string(kXsi) + "sumoConfiguration.xsd\">\n";
  s += "    <input>\n";
  s += "        <net-file value=\"" + std::string(kNetFile) + "\"/>\n";
  s += "        <route-files value=\"" + std::string(kRoutesFile) + "\"/>\n";
  s += "        <additional-files value=\"" + std::string(kBuildingsFile) + "\"/>\n";
  s += "    </input>\n";
  s += "    <time>\n";
  s += "        <begin value=\"0\"/>\n";
  s += "        <end value=\"" + format_number(c.duration_s) + "\"/>\n";
  s += "        <step-length value=\"0.1\"/>\n";
  s += "    </time>\n";
  s += "    <processing>\n";
  s += "        <lanechange.duration value=\"3\"/>\n";
  s += "    </processing>\n";
  // SUMO's own draws (speed factors, driver imperfection) follow the canyon seed too; SUMO
  // takes a non-negative 32-bit int.
  // The files declare SUMO's schemas, but a SUMO without SUMO_HOME cannot find them and
  // fails to load them; the generator has validated its output already, so a plain
  // `sumo -c` must not depend on the environment. `-X local` with SUMO_HOME set re-enables the check.
  s += "    <report>\n";
  s += "        <xml-validation value=\"never\"/>\n";
  s += "        <xml-validation.routes value=\"never\"/>\n";
  s += "    </report>\n";
  s += "    <random_number>\n";
  s += "        <seed value=\"" + std::to_string(c.seed % 2147483647ULL) + "\"/>\n";
  s += "    </random_number>\n";
  s += "</configuration>\n";
  return s;
}

}  // namespace

CanyonFiles render_canyon_files(const CanyonLayout& layout) {
  validate_layout(layout);
  CanyonFiles f;
  f.nodes_xml = nodes_xml(layout);
  f.edges_xml = edges_xml(layout);
  f.buildings_xml = buildings_xml(layout);
  f.routes_xml = routes_xml(layout);
  f.sumo_config = sumo_config(layout);
  return f;
}

}  // namespace sumonav::maps
