// sumonav pci fit | predict: Parallel Cascade Identification on a user's CSV record.

#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"
#include "sumonav/nav/pci/pci_json.hpp"

namespace sumonav::cli {
namespace {

constexpr const char* kFitCommand = "sumonav pci fit";
constexpr const char* kPredictCommand = "sumonav pci predict";

std::string origin_text(const pci::CandidateOrigin& o, const pci::Model& m) {
  std::ostringstream s;
  const auto name = [&](int ch) { return ch < 0 ? std::string("all") : m.inputs[static_cast<std::size_t>(ch)].name; };
  s << name(o.channel);
  if (o.order >= 2) s << " A1=" << o.lag_a1 << (o.sign_a1 > 0 ? "+" : "-");
  if (o.order >= 3) s << " A2=" << o.lag_a2 << (o.sign_a2 > 0 ? "+" : "-");
  return s.str();
}

void print_fit_report(std::ostream& out, const pci::FitResult& r, const pci::FitConfig& c,
                      const std::string& model_path) {
  const pci::FitReport& rep = r.report;
  char line[256];
  out << "PCI fit: " << rep.samples_used << " usable samples (rows R..T), " << r.model.input_count()
      << " input(s), output '" << r.model.output_name << "'\n";
  std::snprintf(line, sizeof line, "  R = %d, D = %d, order <= %d, element %s, acceptance %s, refit %s, seed %llu\n",
                c.max_lag, c.degree, c.max_order, pci::to_string(c.linear_element).c_str(),
                pci::to_string(c.acceptance).c_str(), pci::to_string(c.refit).c_str(),
                static_cast<unsigned long long>(c.seed));
  out << line;
  std::snprintf(line, sizeof line, "  candidates tried %d, cascades accepted %d, stopped: %s\n", rep.candidates_tried,
                rep.cascades_accepted, pci::to_string(rep.stop_reason).c_str());
  out << line;
  std::snprintf(line, sizeof line, "  MSE %.6g -> %.6g, NMSE %.6g, VAF %.3f %%\n", rep.mse.front(), rep.mse.back(),
                rep.mse.back() / rep.output_ms, rep.vaf_pct);
  out << line;
  if (!r.model.cascades.empty()) {
    out << "  cascade  order  linear element        MSE after\n";
    for (std::size_t k = 0; k < r.model.cascades.size(); ++k) {
      const pci::Cascade& cas = r.model.cascades[k];
      std::snprintf(line, sizeof line, "  %7zu  %5d  %-20s  %.6g\n", k + 1, cas.origin.order,
                    origin_text(cas.origin, r.model).c_str(), rep.mse[k + 1]);
      out << line;
    }
  }
  out << "model written to " << model_path << "\n";
}

pci::FitConfig fit_config_from(const cxxopts::ParseResult& a) {
  pci::FitConfig c;
  c.max_lag = static_cast<int>(int_in_range(a, "memory", 0, 100000));
  c.degree = static_cast<int>(int_in_range(a, "degree", 1, 12));
  c.max_order = static_cast<int>(int_in_range(a, "order", 1, 3));
  c.max_cascades = static_cast<int>(int_in_range(a, "max-cascades", 1, 1000000));
  c.max_candidates = static_cast<int>(int_in_range(a, "max-candidates", 1, 100000000));
  c.max_consecutive_rejections = static_cast<int>(int_in_range(a, "max-rejections", 1, 100000000));
  c.min_nmse = double_in_range(a, "min-nmse", 0.0, 0.999999);
  c.acceptance = pci::parse_acceptance(a["acceptance"].as<std::string>(), "--acceptance");
  c.alpha = double_in_range(a, "alpha", 1e-300, 0.999999);
  c.paper_factor = double_in_range(a, "paper-factor", 1e-300, 1e300);
  c.linear_element = pci::parse_linear_element(a["element"].as<std::string>(), "--element");
  c.refit = pci::parse_refit(a["refit"].as<std::string>(), "--refit");
  c.seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  return c;
}

int pci_fit(const std::vector<std::string>& args) {
  const pci::FitConfig d;
  cxxopts::Options o(kFitCommand,
                     "Identify a parallel-cascade model of OUTPUT from INPUT column(s) of a CSV "
                     "record (seed paper section 4) and save it as JSON.");
  // clang-format off
  o.add_options()
    ("data", "CSV file: header row, comma-separated numeric cells", cxxopts::value<std::string>())
    ("input", "input column(s), comma-separated (multi-input record)", cxxopts::value<std::string>())
    ("output", "output column", cxxopts::value<std::string>())
    ("rows", "0-based data rows A:B (B excluded) to fit on", cxxopts::value<std::string>())
    ("memory", "maximum lag R [samples]; linear elements see x(n)..x(n-R), memory R+1",
     cxxopts::value<std::string>()->default_value(std::to_string(d.max_lag)))
    ("degree", "polynomial degree D of the static nonlinearities (1..12)",
     cxxopts::value<std::string>()->default_value(std::to_string(d.degree)))
    ("order", "highest cross-correlation order for impulse responses: 1, 2 or 3",
     cxxopts::value<std::string>()->default_value(std::to_string(d.max_order)))
    ("max-cascades", "stop after this many accepted cascades",
     cxxopts::value<std::string>()->default_value(std::to_string(d.max_cascades)))
    ("max-candidates", "stop after this many candidates tried",
     cxxopts::value<std::string>()->default_value(std::to_string(d.max_candidates)))
    ("max-rejections", "stop after this many consecutive rejected candidates",
     cxxopts::value<std::string>()->default_value(std::to_string(d.max_consecutive_rejections)))
    ("min-nmse", "stop when residual MS / output variance falls to this",
     cxxopts::value<std::string>()->default_value(format_number(d.min_nmse)))
    ("acceptance", "candidate test: chi-square (eq. 11 with the fitted degrees of freedom) or "
     "paper (eq. 11 as printed)",
     cxxopts::value<std::string>()->default_value(pci::to_string(d.acceptance)))
    ("alpha", "family-wise false-acceptance level of the chi-square test",
     cxxopts::value<std::string>()->default_value(format_number(d.alpha)))
    ("paper-factor", "factor of eq. 11 under --acceptance paper",
     cxxopts::value<std::string>()->default_value(format_number(d.paper_factor)))
    ("element", "linear element of multi-input cascades: per-input or all-inputs",
     cxxopts::value<std::string>()->default_value(pci::to_string(d.linear_element)))
    ("refit", "none (the paper's algorithm) or joint (refit all polynomials together)",
     cxxopts::value<std::string>()->default_value(pci::to_string(d.refit)))
    ("seed", "seed of the random lags, channels and signs",
     cxxopts::value<std::string>()->default_value(std::to_string(d.seed)))
    ("model", "where to write the model (JSON)", cxxopts::value<std::string>())
    ("json", "print the fit report as JSON (with every candidate) instead of text")
    ("h,help", "show this help");
  // clang-format on
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string data = required(a, "data", kFitCommand);
  const std::string model_path = required(a, "model", kFitCommand);
  const std::vector<std::string> inputs = parse_name_list(required(a, "input", kFitCommand), "input", kFitCommand);
  const std::string output = required(a, "output", kFitCommand);
  const pci::FitConfig config = fit_config_from(a);
  pci::validate(config);
  check_writable_target(model_path, "--model");

  const CsvFile csv = CsvFile::read(data);
  const RowRange range = a.count("rows") ? parse_row_range(a["rows"].as<std::string>(), csv.rows()) : csv.all_rows();
  pci::Record record;
  record.x = csv.numeric(inputs, range);
  record.y = csv.numeric({output}, range).col(0);
  record.input_names = inputs;
  record.output_name = output;
  const pci::FitResult result = pci::fit(record, config);
  pci::save_model(result.model, model_path);
  if (a.count("json")) {
    std::cout << pci::report_to_json(result.report, config, true);
  } else {
    print_fit_report(std::cout, result, config, model_path);
  }
  return 0;
}

int pci_predict(const std::vector<std::string>& args) {
  cxxopts::Options o(kPredictCommand,
                     "Evaluate a saved parallel-cascade model on a CSV record. Writes one row per "
                     "sample with a full input history (the first R rows of the range have none): "
                     "row, the model's input columns, y_hat.");
  // clang-format off
  o.add_options()
    ("model", "model file written by 'sumonav pci fit'", cxxopts::value<std::string>())
    ("data", "CSV file holding the model's input columns", cxxopts::value<std::string>())
    ("rows", "0-based data rows A:B (B excluded)", cxxopts::value<std::string>())
    ("out", "where to write the predictions (CSV)", cxxopts::value<std::string>())
    ("h,help", "show this help");
  // clang-format on
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const std::string model_path = required(a, "model", kPredictCommand);
  const std::string data = required(a, "data", kPredictCommand);
  const std::string out_path = required(a, "out", kPredictCommand);
  check_writable_target(out_path, "--out");
  const pci::Model model = pci::load_model(model_path);
  const CsvFile csv = CsvFile::read(data);
  const RowRange range = a.count("rows") ? parse_row_range(a["rows"].as<std::string>(), csv.rows()) : csv.all_rows();
  std::vector<std::string> names;
  for (const pci::ChannelScaling& s : model.inputs) names.push_back(s.name);
  if (range.size() < static_cast<std::size_t>(model.max_lag) + 1) {
    throw DataError(data, "row range has " + std::to_string(range.size()) + " rows; the model's maximum lag R = " +
                              std::to_string(model.max_lag) + " needs at least " + std::to_string(model.max_lag + 1));
  }
  const Eigen::MatrixXd x = csv.numeric(names, range);
  const Eigen::VectorXd y_hat = pci::predict(model, x);
  std::string text = "row";
  for (const std::string& n : names) text += "," + n;
  text += ",y_hat\n";
  for (Eigen::Index i = 0; i < y_hat.size(); ++i) {
    const Eigen::Index n = i + model.max_lag;
    text += std::to_string(range.begin + static_cast<std::size_t>(n));
    for (Eigen::Index p = 0; p < x.cols(); ++p) text += "," + format_number(x(n, p));
    text += "," + format_number(y_hat[i]) + "\n";
  }
  write_file_atomically(out_path, text);
  std::cout << "wrote " << y_hat.size() << " predictions to " << out_path << "\n";
  return 0;
}

}  // namespace

int run_pci(const std::vector<std::string>& args) {
  const std::string usage = "usage: sumonav pci <fit|predict> [options]   (sumonav pci <cmd> --help for options)";
  if (args.size() < 2 || args[1] == "-h" || args[1] == "--help") {
    if (args.size() < 2) throw UsageError("sumonav pci", "missing subcommand\n" + usage);
    std::cout << usage << "\n"
              << "  fit      identify a parallel-cascade model from a CSV record\n"
              << "  predict  evaluate a saved model on a CSV record\n";
    return 0;
  }
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[1] == "fit") {
    rest[0] = kFitCommand;
    return pci_fit(rest);
  }
  if (args[1] == "predict") {
    rest[0] = kPredictCommand;
    return pci_predict(rest);
  }
  throw UsageError("sumonav pci", "unknown subcommand '" + args[1] + "'\n" + usage);
}

}  // namespace sumonav::cli
