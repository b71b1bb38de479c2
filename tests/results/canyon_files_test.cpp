// canyon.csv and canyon.json from hand-made rows: the exact text of a CSV line (quoted names,
// an empty PDOP cell when no epoch had one) and the keys canyon.json carries.

#include <gtest/gtest.h>

#include <cmath>

#include "sumonav/results/canyon_files.hpp"

namespace sumonav::results {
namespace {

TEST(CanyonCsv, OneLinePerPointWithQuotedNamesAndAnEmptyMissingPdop) {
  CanyonPointRow a{"e,1", 1.5, -2.0, 44.25, -76.5, 5.0, 1.0, 2.0, 0.0, 6.0, 1.75, 100.0, 50.0, false, ""};
  CanyonPointRow b = a;
  b.edge = "e2";
  b.pdop = std::nan("");
  b.inside_building = true;
  b.zone = "say \"x\"";
  const std::string csv = canyon_csv({a, b});
  EXPECT_EQ(csv,
            "edge,x_m,y_m,lat_deg,lon_deg,los,nlos,blocked,outage,received,pdop,lc_fix_pct,tc_aiding_pct,"
            "inside_building,in_zone\n"
            "\"e,1\",1.5,-2,44.25,-76.5,5,1,2,0,6,1.75,100,50,0,\n"
            "e2,1.5,-2,44.25,-76.5,5,1,2,0,6,,100,50,1,\"say \"\"x\"\"\"\n");
}

TEST(CanyonJson, CarriesTheSurveyAndItsLists) {
  CanyonSummary s;
  s.scenario = "street";
  s.sampled = "every edge";
  s.step_m = 25.0;
  s.epochs = 3;
  s.first_t_s = 0.0;
  s.last_t_s = 2.0;
  s.points = 4;
  s.edges = 2;
  s.lc_fix_share = 0.5;
  s.worst_edges.push_back({"e1", 100.0, 4, 5.5, 50.0, 75.0});
  s.zones.push_back({"tunnel", "visible", 0, 2});
  s.zones.push_back({"jam", "jammer", std::nullopt, 0});
  s.scenario_file = "street.yaml";
  s.receiver = {{"mask_deg", 5.0}};
  s.buildings = {{"count", 2}};
  s.road_length_m = 100.0;
  s.tc_aiding_share = 0.75;
  s.mean_received = 5.5;
  const nlohmann::json expected = nlohmann::json::parse(R"({
    "scenario": "street", "scenario_file": "street.yaml", "sampled": "every edge", "step_m": 25.0,
    "epochs": {"count": 3, "first_t_s": 0.0, "last_t_s": 2.0},
    "receiver": {"mask_deg": 5.0}, "buildings": {"count": 2},
    "points": 4, "edges": 2, "road_length_m": 100.0,
    "lc_fix_share": 0.5, "tc_aiding_share": 0.75, "mean_received": 5.5,
    "worst_edges": [{"edge": "e1", "length_m": 100.0, "points": 4, "mean_received": 5.5, "lc_fix_pct": 50.0,
                     "tc_aiding_pct": 75.0}],
    "zones": [{"name": "tunnel", "rule": "visible", "visible": 0, "points": 2},
              {"name": "jam", "rule": "jammer", "visible": null, "points": 0}],
    "geometry_only": "C/N0 and the tracking threshold are not modelled; study windows are not applied"})");
  EXPECT_EQ(canyon_json(s), expected) << canyon_json(s).dump(2);
  s.epoch_note = "thinned";
  EXPECT_EQ(canyon_json(s)["epochs"]["note"], "thinned");
}

}  // namespace
}  // namespace sumonav::results
