// The building readers beyond the canyon generator's own files: GeoJSON footprints (valid
// sample file and each malformation), netedit-style polygon files, OSM-style height values
// ("12 m", "40 ft", "tall"), and the read_buildings dispatcher.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/maps/building_geojson.hpp"
#include "sumonav/maps/building_polygons.hpp"
#include "sumonav/maps/building_sources.hpp"
#include "sumonav/maps/footprint_ring.hpp"
#include "sumonav/maps/net_projection.hpp"

namespace sumonav::maps {
namespace {

const std::string kData = SUMONAV_MAPS_TEST_DATA_DIR;

// The projection of tests/maps/data/osm/tiny.osm's net (netconvert --osm-files): UTM 18N.
NetProjection tiny_net_projection() {
  return NetProjection::from_location("-381162.37,-4898489.69",
                                      "+proj=utm +zone=18 +ellps=WGS84 +datum=WGS84 +units=m +no_defs", "tiny.net.xml");
}

const ExtrudedBuilding* find(const BuildingFile& f, const std::string& id) {
  for (const ExtrudedBuilding& b : f.buildings) {
    if (b.id == id) return &b;
  }
  return nullptr;
}

double height_of(const BuildingFile& f, const std::string& id) {
  const ExtrudedBuilding* b = find(f, id);
  return b == nullptr ? -1.0 : b->height_m;
}

Eigen::Vector2d net_of(const NetProjection& p, double lon_deg, double lat_deg) {
  return p.to_net(Geodetic{units::deg_to_rad(lat_deg), units::deg_to_rad(lon_deg), 0.0});
}

// ---- heights as OSM writes them ----

TEST(BuildingHeights, LengthsWithUnitsAndUnparsableValues) {
  EXPECT_EQ(parse_height_m("12"), 12.0);
  EXPECT_EQ(parse_height_m(" 12.5 "), 12.5);
  EXPECT_EQ(parse_height_m("+7"), 7.0);
  EXPECT_EQ(parse_height_m("12 m"), 12.0);
  EXPECT_EQ(parse_height_m("12m"), 12.0);
  EXPECT_EQ(parse_height_m("12 metres"), 12.0);
  EXPECT_EQ(parse_height_m("12 M"), 12.0);
  EXPECT_DOUBLE_EQ(*parse_height_m("40 ft"), 40 * 0.3048);
  EXPECT_DOUBLE_EQ(*parse_height_m("33'"), 33 * 0.3048);
  EXPECT_DOUBLE_EQ(*parse_height_m("12'6\""), 12 * 0.3048 + 6 * 0.0254);
  for (const char* bad :
       {"", " ", "tall", "12,5", "3;4", "12 km", "0", "-3", "0 m", "nan", "inf", "12 m m", "m", "1e999", "12'x\""}) {
    EXPECT_FALSE(parse_height_m(bad).has_value()) << bad;
  }
  EXPECT_EQ(parse_levels("4"), 4.0);
  EXPECT_EQ(parse_levels("4.5"), 4.5);
  for (const char* bad : {"", "four", "0", "-1", "3;4", "4 m"}) EXPECT_FALSE(parse_levels(bad).has_value()) << bad;
}

TEST(BuildingHeights, UnusableValuesAreReportedWithIdAndLineAndFallBack) {
  const std::string xml =
      "<additional>\n"
      "  <poly id=\"a\" type=\"building\" shape=\"0,0 10,0 10,10\">\n"
      "    <param key=\"height\" value=\"tall\"/>\n"
      "  </poly>\n"
      "  <poly id=\"b\" type=\"building\" shape=\"20,0 30,0 30,10\">\n"
      "    <param key=\"height\" value=\"-3\"/>\n"
      "    <param key=\"building:levels\" value=\"2\"/>\n"
      "  </poly>\n"
      "  <poly id=\"c\" type=\"building\" shape=\"40,0 50,0 50,10\">\n"
      "    <param key=\"building:levels\" value=\"many\"/>\n"
      "  </poly>\n"
      "  <poly id=\"d\" type=\"building\" shape=\"60,0 70,0 70,10\">\n"
      "    <param key=\"height\" value=\"12 m\"/>\n"
      "  </poly>\n"
      "</additional>\n";
  BuildingReadOptions o;
  o.default_height_m = 9.0;
  const BuildingFile f = parse_building_polygons(xml, "t.xml", o);
  EXPECT_EQ(f.report.buildings_kept, 4u);
  EXPECT_EQ(height_of(f, "a"), 9.0);
  EXPECT_EQ(height_of(f, "b"), 6.0);
  EXPECT_EQ(height_of(f, "c"), 9.0);
  EXPECT_EQ(height_of(f, "d"), 12.0);
  EXPECT_EQ(f.report.missing_height, (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(f.report.height_from_levels, std::vector<std::string>{"b"});
  ASSERT_EQ(f.report.unusable_height.size(), 3u);
  const UnusableHeight& u = f.report.unusable_height[0];
  EXPECT_EQ(u.id, "a");
  EXPECT_EQ(u.key, "height");
  EXPECT_EQ(u.value, "tall");
  EXPECT_EQ(u.where, "t.xml:3");
  EXPECT_EQ(f.report.unusable_height[1].value, "-3");
  EXPECT_EQ(f.report.unusable_height[1].where, "t.xml:6");
  EXPECT_EQ(f.report.unusable_height[2].key, "building:levels");
  EXPECT_EQ(f.report.unusable_height[2].where, "t.xml:10");
  // Strict: the first unusable value is a DataError at its line, naming id and value.
  o.unusable_height_is_error = true;
  try {
    parse_building_polygons(xml, "t.xml", o);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(e.where(), "t.xml:3");
    EXPECT_NE(std::string(e.what()).find("'a' height=\"tall\""), std::string::npos) << e.what();
  }
}

// ---- netedit ----

TEST(NeteditPolygons, AdditionalFileAsNeteditSavesIt) {
  const NetProjection proj = tiny_net_projection();
  BuildingReadOptions o;
  o.projection = &proj;
  const BuildingFile f = read_buildings(kData + "/netedit_buildings.add.xml", o);
  const BuildingLoadReport& r = f.report;
  EXPECT_EQ(r.polys_read, 4u);  // the <poi> is not a poly
  EXPECT_EQ(r.skipped_not_building, 1u);
  EXPECT_EQ(r.buildings_kept, 3u);
  EXPECT_EQ(height_of(f, "201"), 18.5);
  EXPECT_EQ(height_of(f, "poly_0"), 10.0);  // drawn in netedit without a height: the default
  EXPECT_EQ(height_of(f, "poly_1"), 21.0);  // 7 levels x 3 m
  EXPECT_EQ(r.missing_height, std::vector<std::string>{"poly_0"});
  EXPECT_EQ(r.height_from_levels, std::vector<std::string>{"poly_1"});
  EXPECT_TRUE(r.zero_area.empty());
  EXPECT_TRUE(r.self_intersecting.empty());
  EXPECT_TRUE(r.unusable_height.empty());
  const ExtrudedBuilding* geo = find(f, "poly_1");
  ASSERT_NE(geo, nullptr);
  ASSERT_EQ(geo->footprint_xy_m.size(), 4u);
  EXPECT_LT((geo->footprint_xy_m[2] - net_of(proj, -76.4865, 44.2324)).norm(), 1e-9);
  EXPECT_NEAR(find(f, "201")->footprint_xy_m[1].x(), 90.0, 0.0);
  EXPECT_NEAR(ring_signed_area(find(f, "poly_0")->footprint_xy_m), 400.0, 1e-9);
}

TEST(NeteditPolygons, GeoShapeOutsideTheNetsZoneIsADataErrorAtItsLine) {
  const NetProjection proj = tiny_net_projection();
  BuildingReadOptions o;
  o.projection = &proj;
  try {
    parse_building_polygons(
        "<additional>\n  <poly id=\"far\" type=\"building\" geo=\"1\"\n"
        "     shape=\"10,50 10.001,50 10.001,50.001\"/>\n</additional>\n",
        "far.xml", o);
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(e.where(), "far.xml:3");
    EXPECT_NE(std::string(e.what()).find("'10,50' (lon,lat) cannot be projected"), std::string::npos) << e.what();
  }
}

TEST(NeteditPolygons, OlderPolygonsRootAndUnitHeights) {
  const BuildingFile f = read_buildings(kData + "/netedit_buildings.poly.xml");
  EXPECT_EQ(f.report.buildings_kept, 2u);
  EXPECT_EQ(height_of(f, "a"), 12.0);
  EXPECT_DOUBLE_EQ(height_of(f, "b"), 33 * 0.3048);
  EXPECT_TRUE(f.report.missing_height.empty());
  EXPECT_TRUE(f.report.unusable_height.empty());
}

// ---- GeoJSON ----

TEST(GeoJsonBuildings, SampleFileRulesAndReport) {
  const NetProjection proj = tiny_net_projection();
  BuildingReadOptions o;
  o.projection = &proj;
  o.default_height_m = 9.5;
  const std::string path = kData + "/buildings.geojson";
  const BuildingFile f = read_building_geojson(path, o);
  const BuildingLoadReport& r = f.report;
  EXPECT_EQ(r.source, path);
  EXPECT_EQ(r.polys_read, 10u);  // features
  // 11 footprints (the MultiPolygon has 2), the zero-area one dropped.
  EXPECT_EQ(r.buildings_kept, 10u);
  ASSERT_EQ(f.buildings.size(), 10u);
  std::vector<std::string> ids;
  for (const ExtrudedBuilding& b : f.buildings) ids.push_back(b.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"b-height", "way/202", "b-metres", "feature-3", "b-multi#0", "b-multi#1",
                                           "b-courtyard", "b-bowtie", "b-tall", "7"}));
  EXPECT_EQ(height_of(f, "b-height"), 12.5);
  EXPECT_EQ(height_of(f, "way/202"), 12.0);   // building:levels 4 x 3 m; the feature's own id
  EXPECT_EQ(height_of(f, "b-metres"), 20.0);  // "20 m" wins over 6 levels
  EXPECT_EQ(height_of(f, "feature-3"), 9.5);  // no id, no height: index id, default height
  EXPECT_EQ(height_of(f, "b-multi#0"), 9.0);
  EXPECT_EQ(height_of(f, "b-multi#1"), 9.0);
  EXPECT_DOUBLE_EQ(height_of(f, "b-courtyard"), 40 * 0.3048);
  EXPECT_EQ(height_of(f, "b-tall"), 6.0);  // "tall" unusable: 2 levels
  EXPECT_EQ(height_of(f, "7"), 15.0);      // numeric id; null height; "levels": "5"
  EXPECT_EQ(r.missing_height, std::vector<std::string>{"feature-3"});
  EXPECT_EQ(r.height_from_levels, (std::vector<std::string>{"way/202", "b-tall", "7"}));
  EXPECT_EQ(r.zero_area, std::vector<std::string>{"b-flat"});
  EXPECT_EQ(r.self_intersecting, std::vector<std::string>{"b-bowtie"});
  EXPECT_EQ(r.holes_ignored, std::vector<std::string>{"b-courtyard"});
  ASSERT_EQ(r.unusable_height.size(), 1u);
  EXPECT_EQ(r.unusable_height[0].id, "b-tall");
  EXPECT_EQ(r.unusable_height[0].value, "tall");
  EXPECT_EQ(r.unusable_height[0].where, path + ": features[8]");
  // Footprints are the projected lon/lat, closing vertex dropped, altitude ignored.
  const ExtrudedBuilding* b = find(f, "b-height");
  ASSERT_EQ(b->footprint_xy_m.size(), 4u);
  EXPECT_LT((b->footprint_xy_m[0] - net_of(proj, -76.4875, 44.2305)).norm(), 1e-9);
  EXPECT_LT((b->footprint_xy_m[2] - net_of(proj, -76.487, 44.2309)).norm(), 1e-9);
  EXPECT_LT((find(f, "b-metres")->footprint_xy_m[1] - net_of(proj, -76.485, 44.2305)).norm(), 1e-9);
  // 0.0005 deg x 0.0004 deg at 44.23 N: about 39.9 m x 44.4 m.
  EXPECT_NEAR(ring_signed_area(b->footprint_xy_m), 39.9 * 44.4, 20.0);
  EXPECT_NO_THROW(BuildingMap m(f.buildings));
  // The dispatcher picks the same reader.
  EXPECT_EQ(read_buildings(path, o).buildings.size(), 10u);
}

std::string geojson_error(const std::string& text, const NetProjection* proj) {
  BuildingReadOptions o;
  o.projection = proj;
  try {
    parse_building_geojson(text, "b.geojson", o);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

std::string collection(const std::string& features) {
  return R"({"type": "FeatureCollection", "features": [)" + features + "]}";
}

const std::string kSquare = R"([[[-76.4875, 44.2305], [-76.487, 44.2305], [-76.487, 44.2309], [-76.4875, 44.2309]]])";
const std::string kGood =
    R"({"type": "Feature", "properties": {"id": "ok", "height": 5}, "geometry": {"type": "Polygon", "coordinates": )" +
    kSquare + "}}";

TEST(GeoJsonBuildings, MalformedInputIsADataErrorNamingFileAndFeature) {
  const NetProjection proj = tiny_net_projection();
  struct Case {
    std::string text;
    std::string expect;
  };
  const std::string feature_head = R"({"type": "Feature", "properties": {"id": "x"}, "geometry": )";
  const std::vector<Case> cases = {
      {"{\"type\": \"FeatureCollection\",\n \"features\": [\n  {\"type\": \"Feature\",,}]}", "b.geojson:3:"},
      {"", "b.geojson:1:"},
      {"{\"type\": ", "not valid JSON"},
      {R"({"type": "Feature"})", "b.geojson: expected a GeoJSON FeatureCollection"},
      {R"([1, 2])", "expected a GeoJSON FeatureCollection"},
      {R"({"type": "FeatureCollection"})", "needs a \"features\" array"},
      {collection(kGood + R"(, {"type": "Point"})"), "b.geojson: features[1]: is not a GeoJSON Feature"},
      {collection(kGood + ", " + feature_head + R"({"type": "Point", "coordinates": [-76.48, 44.23]}})"),
       "features[1]: building 'x' geometry type 'Point' is not Polygon or MultiPolygon"},
      {collection(feature_head + R"({"type": "LineString", "coordinates": [[-76.48, 44.23], [-76.47, 44.23]]}})"),
       "features[0]: building 'x' geometry type 'LineString'"},
      {collection(feature_head + "null}"), "features[0]: building 'x' has no geometry"},
      {collection(feature_head + R"({"type": "Polygon", "coordinates": []}})"), "needs a non-empty \"coordinates\""},
      {collection(feature_head + R"({"type": "Polygon", "coordinates": [[[-76.48, "44.23"], [0, 0], [1, 1]]]}})"),
       "features[0]: building 'x' position [-76.48,\"44.23\"] is not [lon, lat]"},
      {collection(feature_head + R"({"type": "Polygon", "coordinates": [[[4423000, 381000], [0, 0], [1, 1]]]}})"),
       "position [4423000,381000] is not WGS84"},
      {collection(feature_head + R"({"type": "Polygon", "coordinates": [[-76.48, 44.23]]}})"), "position -76.48"},
      {collection(feature_head + R"({"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1]]]}})"),
       "features[0]: building 'x' position [0,0] cannot be projected into the net: "},
      {collection(
           feature_head +
           R"({"type": "MultiPolygon", "coordinates": [[[[-76.48, 44.23], [-76.47, 44.23], [-76.47, 44.24]]], 5]}})"),
       "polygon must be a non-empty array of rings"},
      {collection(
           R"({"type": "Feature", "properties": {"id": "x", "height": true}, "geometry": {"type": "Polygon", "coordinates": )" +
           kSquare + "}}"),
       "features[0]: building 'x' \"height\" must be a number or a string, got boolean true"},
      {collection(R"({"type": "Feature", "properties": {"id": ["x"]}, "geometry": null})"),
       "\"id\" must be a string or a number, got array"},
      {collection(R"({"type": "Feature", "properties": 3, "geometry": null})"), "\"properties\" must be an object"},
      {R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:32618"}}, "features": []})",
       "is not WGS84 lon/lat"},
      {R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": 4326}}, "features": []})",
       "is not WGS84 lon/lat"},
  };
  for (const Case& c : cases) {
    const std::string what = geojson_error(c.text, &proj);
    EXPECT_NE(what.find(c.expect), std::string::npos) << c.text << "\n -> " << what;
  }
  EXPECT_NE(geojson_error(collection(kGood), nullptr).find("needs the network's projection"), std::string::npos);
  EXPECT_EQ(geojson_error(collection(kGood), &proj), "no error");
  EXPECT_THROW(read_building_geojson("/nonexistent/b.geojson", BuildingReadOptions{}), DataError);
}

TEST(GeoJsonBuildings, NonNumericHeightIsReportedOrStrictError) {
  const NetProjection proj = tiny_net_projection();
  BuildingReadOptions o;
  o.projection = &proj;
  const std::string text = collection(
      R"({"type": "Feature", "properties": {"id": "x", "height": "twelve"}, "geometry": {"type": "Polygon", "coordinates": )" +
      kSquare + "}}, " + kGood);
  const BuildingFile f = parse_building_geojson(text, "b.geojson", o);
  EXPECT_EQ(f.report.missing_height, std::vector<std::string>{"x"});
  ASSERT_EQ(f.report.unusable_height.size(), 1u);
  EXPECT_EQ(f.report.unusable_height[0].where, "b.geojson: features[0]");
  EXPECT_EQ(height_of(f, "x"), o.default_height_m);
  EXPECT_EQ(height_of(f, "ok"), 5.0);
  o.unusable_height_is_error = true;
  try {
    parse_building_geojson(text, "b.geojson", o);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_EQ(e.where(), "b.geojson: features[0]");
    EXPECT_NE(std::string(e.what()).find("\"twelve\""), std::string::npos) << e.what();
  }
}

TEST(BuildingSources, DispatchByExtension) {
  EXPECT_EQ(building_format_of("a/b.geojson"), BuildingFormat::geojson);
  EXPECT_EQ(building_format_of("B.JSON"), BuildingFormat::geojson);
  EXPECT_EQ(building_format_of("buildings.poly.xml"), BuildingFormat::sumo_polygons);
  EXPECT_EQ(building_format_of("x.add.XML"), BuildingFormat::sumo_polygons);
  for (const char* bad : {"buildings.shp", "buildings", "b.xml.gz", "b.osm"}) {
    try {
      (void)building_format_of(bad);
      ADD_FAILURE() << bad;
    } catch (const DataError& e) {
      EXPECT_EQ(e.where(), bad);
      EXPECT_NE(std::string(e.what()).find(".geojson"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(read_buildings("/nonexistent/b.osm"), DataError);
}

}  // namespace
}  // namespace sumonav::maps
