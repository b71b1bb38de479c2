// sumonav demo: PCI on a record it generates from a known system, scored on a fresh
// validation record. The main job until the end-to-end scenario run lands.

#include <cstdio>
#include <iostream>

#include "cli_support.hpp"
#include "commands.hpp"
#include "sumonav/core/csv.hpp"
#include "sumonav/core/file_io.hpp"
#include "sumonav/core/rng.hpp"
#include "sumonav/core/seed_tree.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"
#include "sumonav/nav/pci/pci_json.hpp"
#include "sumonav/nav/pci/pci_synthetic.hpp"

namespace sumonav::cli {
namespace {

std::string record_csv(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  std::string text = "x,y\n";
  for (Eigen::Index n = 0; n < x.rows(); ++n) {
    text += format_number(x(n, 0)) + "," + format_number(y[n]) + "\n";
  }
  return text;
}

}  // namespace

int run_demo(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav demo",
                     "Parallel Cascade Identification demo: generates a training and a validation "
                     "record from a known sum of three LN cascades driven by coloured, skewed "
                     "input, identifies it with the paper's PCI and with joint refit, and scores "
                     "both on the validation record.");
  o.add_options()
    ("out", "output folder (default results/runs/pci-demo-<UTC timestamp>)",
     cxxopts::value<std::string>())
    ("seed", "seed of the records and of PCI", cxxopts::value<std::string>()->default_value("42"))
    ("samples", "rows of each record", cxxopts::value<std::string>()->default_value("8000"))
    ("h,help", "show this help");
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const auto seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  const auto samples = static_cast<Eigen::Index>(int_in_range(a, "samples", 200, 10000000));
  const std::string out =
      a.count("out") ? a["out"].as<std::string>() : "results/runs/pci-demo-" + utc_timestamp();
  StagedDirectory dir(out, "--out");

  const pci::LnSystem system = pci::three_branch_system();
  RngStream rng_train = seeds::pci_demo(seed, "pci-demo-train-input");
  RngStream rng_val = seeds::pci_demo(seed, "pci-demo-validation-input");
  pci::Record train;
  train.x = pci::make_input(samples, 1, pci::InputKind::coloured_non_gaussian, rng_train);
  train.y = system.simulate(train.x);
  train.input_names = {"x"};
  train.output_name = "y";
  const Eigen::MatrixXd x_val =
      pci::make_input(samples, 1, pci::InputKind::coloured_non_gaussian, rng_val);
  const Eigen::VectorXd y_val = system.simulate(x_val);

  pci::FitConfig config;
  config.max_lag = 20;
  config.degree = 3;
  config.max_order = 2;
  config.max_cascades = 30;
  config.max_candidates = 600;
  config.seed = seed;
  pci::FitConfig joint_config = config;
  joint_config.refit = pci::Refit::joint;

  const pci::FitResult plain = pci::fit(train, config);
  const pci::FitResult joint = pci::fit(train, joint_config);
  const Eigen::VectorXd hat_plain = pci::predict(plain.model, x_val);
  const Eigen::VectorXd hat_joint = pci::predict(joint.model, x_val);
  const Eigen::VectorXd y_val_used = y_val.tail(hat_plain.size());
  const double nmse_plain = pci::nmse(y_val_used, hat_plain);
  const double nmse_joint = pci::nmse(y_val_used, hat_joint);

  write_file_atomically(dir.file("train.csv"), record_csv(train.x, train.y));
  write_file_atomically(dir.file("validation.csv"), record_csv(x_val, y_val));
  pci::save_model(plain.model, dir.file("model_paper.json"));
  pci::save_model(joint.model, dir.file("model_joint.json"));
  write_file_atomically(dir.file("report_paper.json"), pci::report_to_json(plain.report, config, true));
  write_file_atomically(dir.file("report_joint.json"),
                        pci::report_to_json(joint.report, joint_config, true));
  std::string pred = "row,x,y,y_hat_paper,y_hat_joint\n";
  for (Eigen::Index i = 0; i < hat_plain.size(); ++i) {
    const Eigen::Index n = i + config.max_lag;
    pred += std::to_string(n) + "," + format_number(x_val(n, 0)) + "," + format_number(y_val[n]) +
            "," + format_number(hat_plain[i]) + "," + format_number(hat_joint[i]) + "\n";
  }
  write_file_atomically(dir.file("validation_predictions.csv"), pred);
  dir.commit();

  char line[256];
  std::cout << "PCI demo: y = sum of 3 LN cascades (cubic, quadratic, linear; memory 16) of a "
               "coloured, skewed input\n";
  std::snprintf(line, sizeof line,
                "  %lld training + %lld validation samples; R = %d, D = %d, order <= %d, seed %llu\n",
                static_cast<long long>(samples), static_cast<long long>(samples), config.max_lag,
                config.degree, config.max_order, static_cast<unsigned long long>(seed));
  std::cout << line;
  std::cout << "  cascades  training NMSE (paper PCI)  training NMSE (joint refit)\n";
  const std::size_t rows = std::max(plain.report.mse.size(), joint.report.mse.size());
  for (std::size_t k = 0; k < rows; ++k) {
    const auto cell = [&](const pci::FitReport& r) {
      char c[32] = "";
      if (k < r.mse.size()) std::snprintf(c, sizeof c, "%.3e", r.mse[k] / r.output_variance);
      return std::string(c);
    };
    std::snprintf(line, sizeof line, "  %8zu  %23s  %27s\n", k, cell(plain.report).c_str(),
                  cell(joint.report).c_str());
    std::cout << line;
  }
  std::snprintf(line, sizeof line,
                "  validation NMSE: paper PCI %.3e (%d cascades, %d candidates), joint refit %.3e "
                "(%d cascades, %d candidates)\n",
                nmse_plain, plain.report.cascades_accepted, plain.report.candidates_tried,
                nmse_joint, joint.report.cascades_accepted, joint.report.candidates_tried);
  std::cout << line;
  std::cout << "results in " << dir.final_path() << "\n";
  return 0;
}

}  // namespace sumonav::cli
