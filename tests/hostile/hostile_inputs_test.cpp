// The hostile-input suite (issue 20): scenario YAML, SUMO files, command lines, PCI records,
// models, baselines and shard folders, each case asserting its exit code, a message that names
// the file and the row, key or option at fault, and that nothing is left at the requested
// output, beside it or in the temp folder. Drive logs and recordings: hostile_logs_test.cpp.

#include <string>
#include <vector>

#include "hostile_cli.hpp"

namespace sumonav::hostile {
namespace {

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  write_file_atomically(file.string(), text);
}

// A scenario file "s.yaml" with `text`.
std::function<void(const fs::path&)> yaml(const std::string& text) {
  return [text](const fs::path& d) { write(d / "s.yaml", text); };
}

std::string valid() { return grid_scenario("hostile"); }

// The valid scenario with `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string t = valid();
  t.replace(t.find(from), from.size(), to);
  return t;
}

std::string alias_bomb() {
  std::string t = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  std::string prev = "a";
  for (int level = 0; level < 9; ++level) {
    const std::string name = "l" + std::to_string(level);
    t += name + ": &" + name + " [";
    for (int k = 0; k < 10; ++k) t += (k ? ", *" : "*") + prev;
    t += "]\n";
    prev = name;
  }
  return valid() + t;
}

// A demand case: the grid with the probe carrying `attribute`, through `command`.
Case demand(const std::string& name, const std::string& attribute, const std::string& shown,
            const std::string& command = "truth {d}/demand.sumocfg --vehicles probe --out {d}/out") {
  return {name,
          [attribute](const fs::path& d) { grid_with_routes(d, probe_routes(attribute)); },
          command,
          2,
          {"demand.rou.xml:4: attribute 'departSpeed' of <vehicle> is '" + shown + "'"}};
}

std::vector<Case> yaml_cases() {
  return {
      {"yaml_duplicate_key",
       yaml(valid() + "seed: 8\n"),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:", "duplicate key 'seed'"}},
      {"yaml_octal_seed", yaml(edited("seed: 7", "seed: 010")), "validate {d}/s.yaml", 2, {"s.yaml:2", "seed"}},
      {"yaml_leading_zero_08", yaml(edited("seed: 7", "seed: 08")), "validate {d}/s.yaml", 2, {"s.yaml:2", "seed"}},
      {"yaml_hex_seed", yaml(edited("seed: 7", "seed: 0x2A")), "validate {d}/s.yaml", 2, {"s.yaml:2", "seed"}},
      {"yaml_seed_out_of_range",
       yaml(edited("seed: 7", "seed: 99999999999999999999")),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:2", "'seed' must be in 0..9223372036854775807"}},
      {"yaml_negative_seed", yaml(edited("seed: 7", "seed: -1")), "validate {d}/s.yaml", 2, {"s.yaml:2", "seed"}},
      {"yaml_nul_byte",
       yaml(edited("name: hostile", std::string("name: host\0ile", 14))),
       "validate {d}/s.yaml",
       2,
       {"s.yaml", "NUL"}},
      {"yaml_alias_bomb", yaml(alias_bomb()), "validate {d}/s.yaml", 2, {"s.yaml", "alias"}},
      {"yaml_two_documents", yaml(valid() + "---\nname: other\n"), "validate {d}/s.yaml", 2, {"s.yaml", "document"}},
      {"yaml_too_large",
       yaml(valid() + "# " + std::string(5 << 20, 'x') + "\n"),
       "validate {d}/s.yaml",
       2,
       {"s.yaml", "a scenario is at most 4194304 bytes"}},
      {"yaml_syntax_error",
       yaml(edited("nav: {schemes: [lc2d]", "nav: {schemes: [lc2d")),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:"}},
      {"yaml_empty_file", yaml(""), "validate {d}/s.yaml", 2, {"s.yaml"}},
      {"yaml_binary_garbage", yaml(std::string("\x89PNG\r\n\x1a\n\xff\xfe", 10)), "validate {d}/s.yaml", 2, {"s.yaml"}},
      {"yaml_unknown_key", yaml(valid() + "sensorz: {}\n"), "validate {d}/s.yaml", 2, {"s.yaml:", "sensorz"}},
      {"yaml_missing_name", yaml(edited("name: hostile\n", "")), "validate {d}/s.yaml", 2, {"s.yaml", "'name'"}},
      {"yaml_name_one_megabyte",
       yaml(edited("name: hostile", "name: " + std::string(1 << 20, 'n'))),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:1", "'name' must have 1 to 120 characters"}},
      {"yaml_name_with_slash",
       yaml(edited("name: hostile", "name: a/b")),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:1", "'name' must not contain '/'"}},
      {"yaml_bad_start_time",
       yaml(edited("2021-06-16T14:00:00Z", "2021-13-16T14:00:00Z")),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:3", "start_time"}},
      {"yaml_false_leap_second",
       yaml(edited("2021-06-16T14:00:00Z", "2021-06-16T23:59:60Z")),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:3", "invalid UTC"}},
      {"yaml_real_leap_second_is_valid",
       yaml(edited("2021-06-16T14:00:00Z", "2016-12-31T23:59:60Z")),
       "validate {d}/s.yaml",
       0,
       {"hostile"}},
      {"yaml_negative_duration",
       yaml(edited("duration_s: 120", "duration_s: -5")),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:4", "duration_s"}},
      {"yaml_nan_duration",
       yaml(edited("duration_s: 120", "duration_s: .nan")),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:4", "duration_s"}},
      {"yaml_pci_memory_out_of_range",
       yaml(edited("nav: {schemes: [lc2d], methods: [kf]}",
                   "nav: {schemes: [lc2d], methods: [kf, kf-pci], pci: {memory: 1000000000}}")),
       "validate {d}/s.yaml",
       2,
       {"s.yaml:", "memory"}},
      {"yaml_folder_as_scenario",
       [](const fs::path& d) { fs::create_directories(d / "s.yaml"); },
       "validate {d}/s.yaml",
       2,
       {"s.yaml", "folder"}},
      {"yaml_missing_file", {}, "validate {d}/none.yaml", 2, {"none.yaml"}},
      {"yaml_sumocfg_missing",
       yaml(grid_scenario("hostile", "", "", "/nonexistent/x.sumocfg")),
       "validate {d}/s.yaml",
       2,
       {"x.sumocfg"}},
      {"run_bad_yaml_leaves_nothing",
       yaml(valid() + "seed: 8\n"),
       "run {d}/s.yaml --quiet --out {d}/out",
       2,
       {"s.yaml:", "duplicate key"}},
  };
}

std::vector<Case> sumo_cases() {
  const std::string run = "run {d}/s.yaml --quiet --out {d}/out";
  const auto scenario_on_demand = [](const std::string& attribute) {
    return [attribute](const fs::path& d) {
      const std::string cfg = grid_with_routes(d, probe_routes(attribute));
      write(d / "s.yaml", grid_scenario("hostile", "", "", cfg));
    };
  };
  return {
      demand("sumo_nan_single_quotes", "departSpeed='nan'", "nan"),
      demand("sumo_nan_leading_blank", "departSpeed=\" nan\"", " nan"),
      demand("sumo_nan_blanks_around_equals", "departSpeed = \"nan\"", "nan"),
      demand("sumo_nan_character_reference", "departSpeed=\"&#110;an\"", "nan"),
      demand("sumo_nan_hex_reference", "departSpeed=\"&#x6e;an\"", "nan"),
      demand("sumo_nan_payload", "departSpeed=\"nan(1)\"", "nan(1)"),
      demand("sumo_infinity", "departSpeed=\"-Infinity\"", "-Infinity"),
      demand("sumo_overflow", "departSpeed=\"1e999\"", "1e999"),
      demand("sumo_nan_through_record", "departSpeed='nan'", "nan", "record {d}/demand.sumocfg --out {d}/rec.trec"),
      {"sumo_nan_through_sensors_scenario",
       scenario_on_demand("departSpeed='nan'"),
       "sensors {d}/s.yaml --out {d}/out",
       2,
       {"demand.rou.xml:4", "departSpeed"}},
      {"sumo_nan_through_run", scenario_on_demand("departSpeed='nan'"), run, 2, {"demand.rou.xml:4", "departSpeed"}},
      {"sumo_nan_accel_in_additional_vtype",
       [](const fs::path& d) {
         grid_with_routes(d, probe_routes("", "bad"),
                          "<additional>\n  <vType id=\"bad\"\n    accel=\"nan\"/>\n</additional>\n");
       },
       "truth {d}/demand.sumocfg --vehicles probe --out {d}/out",
       2,
       {"types.add.xml:3", "'accel' of <vType>"}},
      {"sumo_entity_declaration",
       [](const fs::path& d) {
         grid_with_routes(d, "<!DOCTYPE routes [<!ENTITY v \"nan\">]>\n" + probe_routes("departSpeed=\"&v;\""));
       },
       "truth {d}/demand.sumocfg --vehicles probe --out {d}/out",
       2,
       {"demand.rou.xml:5", "unknown entity '&v;'"}},
      {"sumo_unsorted_departures",
       [](const fs::path& d) {
         grid_with_routes(d,
                          "<routes>\n  <route id=\"r\" edges=\"e00_01 e01_11\"/>\n  <vehicle id=\"probe\" route=\"r\" "
                          "depart=\"5\"/>\n  <vehicle id=\"early\" route=\"r\" depart=\"1\"/>\n</routes>\n");
       },
       "truth {d}/demand.sumocfg --vehicles probe --out {d}/out",
       2,
       {"demand.rou.xml:4", "'early' departs at 1"}},
      {"sumo_unterminated_tag",
       [](const fs::path& d) { grid_with_routes(d, "<routes>\n  <vehicle id=\"probe\" depart=\"0\"\n"); },
       "truth {d}/demand.sumocfg --vehicles probe --out {d}/out",
       2,
       {"demand.rou.xml:2", "unterminated"}},
      {"sumo_truncated_net",
       [](const fs::path& d) {
         grid_with_routes(d, probe_routes(""));
         const std::string net = read_file((d / "grid.net.xml").string());
         write(d / "grid.net.xml", net.substr(0, net.size() / 2));
       },
       "truth {d}/demand.sumocfg --vehicles probe --out {d}/out",
       2,
       {"SUMO: Error", "grid.net.xml"}},
      {"sumo_missing_route_file",
       [](const fs::path& d) {
         grid_with_routes(d, probe_routes(""));
         fs::remove(d / "demand.rou.xml");
       },
       "truth {d}/demand.sumocfg --vehicles probe --out {d}/out",
       2,
       {"demand.rou.xml"}},
      {"sumo_unknown_vtype_is_bad_input",
       [](const fs::path& d) { grid_with_routes(d, probe_routes("", "nosuch")); },
       "truth {d}/demand.sumocfg --vehicles probe --out {d}/out",
       2,
       {"SUMO", "nosuch"}},
      {"sumo_vehicle_never_appears",
       [](const fs::path& d) { grid_with_routes(d, probe_routes("")); },
       "truth {d}/demand.sumocfg --vehicles nobody --out {d}/out",
       2,
       {"demand.sumocfg", "nobody"}},
      {"sumo_aborting_worker_is_bad_input",
       yaml(grid_scenario("hostile", "", "  sumo_seed: 5\n")),
       run,
       2,
       {"traffic seed 5: the SUMO worker was killed by signal 6 (Aborted)"},
       {},
       "SUMONAV_FAULT_ABORT_TRAFFIC_SEED=5"},
      {"sumo_trailing_slash_out_is_the_folder",
       [](const fs::path& d) { grid_with_routes(d, probe_routes("")); },
       "truth {d}/demand.sumocfg --vehicles probe --duration 5 --out {d}/out/",
       0,
       {"1 truth trajectories"},
       {"out"}},
  };
}

std::vector<Case> command_line_cases() {
  const auto pci_record = [](const fs::path& d) {
    std::string csv = "u,y\n";
    for (int i = 0; i < 200; ++i) csv += std::to_string(i % 7) + "," + std::to_string((i * 3) % 5) + "\n";
    write(d / "r.csv", csv);
  };
  const auto with_model = [pci_record](const std::string& model) {
    return [pci_record, model](const fs::path& d) {
      pci_record(d);
      write(d / "m.json", model);
    };
  };
  return {
      {"cli_no_command", {}, "", 2, {"usage: sumonav"}},
      {"cli_unknown_command", {}, "frobnicate", 2, {"unknown command 'frobnicate'"}},
      {"cli_unknown_option", yaml(valid()), "run {d}/s.yaml --frobnicate", 2, {"frobnicate"}},
      {"cli_run_missing_scenario", {}, "run --quiet", 2, {"missing the SCENARIO argument"}},
      {"cli_truth_missing_scenario", {}, "truth --out {d}/out", 2, {"missing the SCENARIO_OR_SUMOCFG argument"}},
      {"cli_runs_zero", yaml(valid()), "run {d}/s.yaml --runs 0 --out {d}/out", 2, {"--runs"}},
      {"cli_runs_not_integer", yaml(valid()), "run {d}/s.yaml --runs 2.5 --out {d}/out", 2, {"--runs"}},
      {"cli_threads_zero", yaml(valid()), "run {d}/s.yaml --threads 0 --out {d}/out", 2, {"--threads"}},
      {"cli_bad_shard", yaml(valid()), "run {d}/s.yaml --shard 3/2 --out {d}/out", 2, {"--shard"}},
      {"cli_seed_out_of_range",
       yaml(valid()),
       "run {d}/s.yaml --seed 99999999999999999999999 --out {d}/out",
       2,
       {"--seed: must be in 0..", "got 99999999999999999999999"}},
      {"cli_out_not_empty",
       [](const fs::path& d) {
         write(d / "s.yaml", valid());
         write(d / "out" / "keep.txt", "x");
       },
       "run {d}/s.yaml --quiet --out {d}/out",
       2,
       {"out", "not empty"}},
      {"cli_out_is_a_file",
       [](const fs::path& d) {
         write(d / "s.yaml", valid());
         write(d / "out", "x");
       },
       "run {d}/s.yaml --quiet --out {d}/out",
       2,
       {"out", "file"}},
      {"cli_out_parent_missing", yaml(valid()), "canyon {d}/s.yaml --out {d}/no/such/out", 2, {"--out", "no/such"}},
      {"cli_record_out_ends_in_slash",
       [](const fs::path& d) { grid_with_routes(d, probe_routes("")); },
       "record {d}/demand.sumocfg --out {d}/rec/",
       2,
       {"--out", "ends in '/'"}},
      {"cli_vehicles_twice",
       yaml(valid()),
       "run {d}/s.yaml --vehicles probe,probe --out {d}/out",
       2,
       {"--vehicles names 'probe' twice"}},
      {"cli_duration_negative",
       [](const fs::path& d) { grid_with_routes(d, probe_routes("")); },
       "truth {d}/demand.sumocfg --vehicles probe --duration -1 --out {d}/out",
       2,
       {"--duration"}},
      {"cli_rate_out_of_range",
       [](const fs::path& d) { grid_with_routes(d, probe_routes("")); },
       "truth {d}/demand.sumocfg --vehicles probe --rate 0 --out {d}/out",
       2,
       {"--rate"}},
      {"cli_canyon_step_zero", yaml(valid()), "canyon {d}/s.yaml --step 0 --out {d}/out", 2, {"--step"}},
      {"cli_canyon_span_reversed", yaml(valid()), "canyon {d}/s.yaml --span 50:10 --out {d}/out", 2, {"--span"}},
      {"map_zero_blocks",
       {},
       "map generate --out {d}/out --blocks 0x2 --block-size 80 --street-width 20 --height-mean 20 --height-sd 2 "
       "--seed 1",
       2,
       {"--blocks"}},
      {"map_height_sd_missing",
       {},
       "map generate --out {d}/out --blocks 2x2 --block-size 80 --street-width 20 --height-mean 20 --seed 1",
       2,
       {"--height-sd"}},
      {"map_negative_street",
       {},
       "map generate --out {d}/out --blocks 2x2 --block-size 80 --street-width -20 --height-mean 20 --height-sd 2 "
       "--seed 1",
       2,
       {"--street-width"}},
      {"map_nan_height",
       {},
       "map generate --out {d}/out --blocks 2x2 --block-size 80 --street-width 20 --height-mean nan --height-sd 2 "
       "--seed 1",
       2,
       {"--height-mean"}},
      {"pci_fit_missing_data",
       {},
       "pci fit --data {d}/none.csv --input u --output y --model {d}/m.json",
       2,
       {"none.csv"}},
      {"pci_fit_input_twice",
       pci_record,
       "pci fit --data {d}/r.csv --input u,u --output y --model {d}/m.json",
       2,
       {"--input names 'u' twice"}},
      {"pci_fit_unknown_column",
       pci_record,
       "pci fit --data {d}/r.csv --input v --output y --model {d}/m.json",
       2,
       {"r.csv", "'v'"}},
      {"pci_fit_nan_cell",
       [](const fs::path& d) { write(d / "r.csv", "u,y\n1,2\n2,nan\n3,4\n"); },
       "pci fit --data {d}/r.csv --input u --output y --model {d}/m.json",
       2,
       {"r.csv", "nan"}},
      {"pci_fit_ragged_row",
       [](const fs::path& d) { write(d / "r.csv", "u,y\n1,2\n2\n3,4\n"); },
       "pci fit --data {d}/r.csv --input u --output y --model {d}/m.json",
       2,
       {"r.csv line 3", "has 1 cells"}},
      {"pci_fit_reversed_rows",
       pci_record,
       "pci fit --data {d}/r.csv --input u --output y --rows 50:10 --model {d}/m.json",
       2,
       {"--rows"}},
      {"pci_fit_memory_negative",
       pci_record,
       "pci fit --data {d}/r.csv --input u --output y --memory -1 --model {d}/m.json",
       2,
       {"--memory"}},
      {"pci_fit_memory_not_integer",
       pci_record,
       "pci fit --data {d}/r.csv --input u --output y --memory 1e3 --model {d}/m.json",
       2,
       {"--memory"}},
      {"pci_fit_degree_too_high",
       pci_record,
       "pci fit --data {d}/r.csv --input u --output y --degree 40 --model {d}/m.json",
       2,
       {"--degree"}},
      {"pci_fit_model_is_a_folder",
       [pci_record](const fs::path& d) {
         pci_record(d);
         fs::create_directories(d / "m.json");
       },
       "pci fit --data {d}/r.csv --input u --output y --model {d}/m.json",
       2,
       {"--model", "directory"}},
      {"pci_predict_model_not_json",
       with_model("not json"),
       "pci predict --model {d}/m.json --data {d}/r.csv --out {d}/p.csv",
       2,
       {"m.json", "not valid JSON"}},
      {"pci_predict_model_overflow",
       with_model("{\"format\": \"sumonav-pci-model\", \"constant\": 1e999}"),
       "pci predict --model {d}/m.json --data {d}/r.csv --out {d}/p.csv",
       2,
       {"m.json", "1e999"}},
      {"pci_predict_model_wrong_format",
       with_model("{\"format\": \"other\"}"),
       "pci predict --model {d}/m.json --data {d}/r.csv --out {d}/p.csv",
       2,
       {"m.json", "format"}},
      {"pci_predict_model_is_an_array",
       with_model("[1, 2]"),
       "pci predict --model {d}/m.json --data {d}/r.csv --out {d}/p.csv",
       2,
       {"m.json", "object"}},
      {"regress_baseline_overflow",
       [](const fs::path& d) { write(d / "b.json", "{\"format\": \"sumonav-baseline\", \"seed\": 1e999}"); },
       "regress " + std::string(SUMONAV_SCENARIOS_DIR) + "/ci-regress.yaml --baseline {d}/b.json",
       2,
       {"b.json", "1e999"}},
      {"regress_baseline_not_json",
       [](const fs::path& d) { write(d / "b.json", "{"); },
       "regress " + std::string(SUMONAV_SCENARIOS_DIR) + "/ci-regress.yaml --baseline {d}/b.json",
       2,
       {"b.json", "not a JSON file"}},
      {"regress_baseline_missing",
       {},
       "regress " + std::string(SUMONAV_SCENARIOS_DIR) + "/ci-regress.yaml --baseline {d}/none.json",
       2,
       {"none.json"}},
      {"merge_not_sqlite",
       [](const fs::path& d) {
         write(d / "shard0" / "results.sqlite", "not a database\n");
         write(d / "shard1" / "results.sqlite", "not a database\n");
       },
       "merge --out {d}/merged {d}/shard0 {d}/shard1",
       2,
       {"{d}/shard0/results.sqlite", "not a database"}},
      {"merge_missing_shard", {}, "merge --out {d}/merged {d}/shard0", 2, {"shard0"}},
      {"merge_no_shard", {}, "merge --out {d}/merged", 2, {"give the shard folders"}},
  };
}

class HostileYaml : public ::testing::TestWithParam<Case> {};
TEST_P(HostileYaml, Case) { run_case(GetParam(), ""); }
INSTANTIATE_TEST_SUITE_P(Scenario, HostileYaml, ::testing::ValuesIn(yaml_cases()), CaseName());

class HostileSumoFiles : public ::testing::TestWithParam<Case> {};
TEST_P(HostileSumoFiles, Case) { run_case(GetParam(), ""); }
INSTANTIATE_TEST_SUITE_P(Demand, HostileSumoFiles, ::testing::ValuesIn(sumo_cases()), CaseName());

class HostileCommandLine : public ::testing::TestWithParam<Case> {};
TEST_P(HostileCommandLine, Case) { run_case(GetParam(), ""); }
INSTANTIATE_TEST_SUITE_P(Options, HostileCommandLine, ::testing::ValuesIn(command_line_cases()), CaseName());

}  // namespace
}  // namespace sumonav::hostile
