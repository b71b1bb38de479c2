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

// What the command line asks for.
struct DemoOptions {
  std::string out;
  std::uint64_t seed = 0;
  Eigen::Index samples = 0;
};

void add_demo_options(cxxopts::Options& o) {
  // clang-format off
  o.add_options()
    ("out", "output folder (default results/runs/pci-demo-<UTC timestamp>)",
     cxxopts::value<std::string>())
    ("seed", "seed of the records and of PCI", cxxopts::value<std::string>()->default_value("42"))
    ("samples", "rows of each record", cxxopts::value<std::string>()->default_value("8000"))
    ("h,help", "show this help");
  // clang-format on
}

DemoOptions demo_options(const cxxopts::ParseResult& a) {
  DemoOptions r;
  r.seed = static_cast<std::uint64_t>(int_in_range(a, "seed", 0, INT64_MAX));
  r.samples = static_cast<Eigen::Index>(int_in_range(a, "samples", 200, 10000000));
  r.out = a.count("out") ? a["out"].as<std::string>() : "results/runs/pci-demo-" + utc_timestamp();
  return r;
}

// The training and validation records of the known system, from independent input streams.
struct DemoRecords {
  pci::Record train;
  Eigen::MatrixXd x_val;
  Eigen::VectorXd y_val;
};

DemoRecords make_records(const DemoOptions& r) {
  const pci::LnSystem system = pci::three_branch_system();
  RngStream rng_train = seeds::pci_demo(r.seed, "pci-demo-train-input");
  RngStream rng_val = seeds::pci_demo(r.seed, "pci-demo-validation-input");
  DemoRecords rec;
  rec.train.x = pci::make_input(r.samples, 1, pci::InputKind::coloured_non_gaussian, rng_train);
  rec.train.y = system.simulate(rec.train.x);
  rec.train.input_names = {"x"};
  rec.train.output_name = "y";
  rec.x_val = pci::make_input(r.samples, 1, pci::InputKind::coloured_non_gaussian, rng_val);
  rec.y_val = system.simulate(rec.x_val);
  return rec;
}

// The paper's PCI and joint refit on the training record, scored on the validation record.
struct DemoFits {
  pci::FitConfig config;
  pci::FitConfig joint_config;
  pci::FitResult plain;
  pci::FitResult joint;
  Eigen::VectorXd hat_plain;
  Eigen::VectorXd hat_joint;
  double nmse_plain = 0.0;
  double nmse_joint = 0.0;
};

DemoFits fit_both(const DemoRecords& rec, std::uint64_t seed) {
  DemoFits f;
  f.config.max_lag = 20;
  f.config.degree = 3;
  f.config.max_order = 2;
  f.config.max_cascades = 30;
  f.config.max_candidates = 600;
  f.config.seed = seed;
  f.joint_config = f.config;
  f.joint_config.refit = pci::Refit::joint;

  f.plain = pci::fit(rec.train, f.config);
  f.joint = pci::fit(rec.train, f.joint_config);
  f.hat_plain = pci::predict(f.plain.model, rec.x_val);
  f.hat_joint = pci::predict(f.joint.model, rec.x_val);
  // The predictions start max_lag rows in, once the memory is filled.
  const Eigen::VectorXd y_val_used = rec.y_val.tail(f.hat_plain.size());
  f.nmse_plain = pci::nmse(y_val_used, f.hat_plain);
  f.nmse_joint = pci::nmse(y_val_used, f.hat_joint);
  return f;
}

void write_demo_files(const StagedDirectory& dir, const DemoRecords& rec, const DemoFits& f) {
  write_file_atomically(dir.file("train.csv"), record_csv(rec.train.x, rec.train.y));
  write_file_atomically(dir.file("validation.csv"), record_csv(rec.x_val, rec.y_val));
  pci::save_model(f.plain.model, dir.file("model_paper.json"));
  pci::save_model(f.joint.model, dir.file("model_joint.json"));
  write_file_atomically(dir.file("report_paper.json"), pci::report_to_json(f.plain.report, f.config, true));
  write_file_atomically(dir.file("report_joint.json"), pci::report_to_json(f.joint.report, f.joint_config, true));
  std::string pred = "row,x,y,y_hat_paper,y_hat_joint\n";
  for (Eigen::Index i = 0; i < f.hat_plain.size(); ++i) {
    const Eigen::Index n = i + f.config.max_lag;
    pred += std::to_string(n) + "," + format_number(rec.x_val(n, 0)) + "," + format_number(rec.y_val[n]) + "," +
            format_number(f.hat_plain[i]) + "," + format_number(f.hat_joint[i]) + "\n";
  }
  write_file_atomically(dir.file("validation_predictions.csv"), pred);
}

void print_demo(const DemoOptions& r, const DemoFits& f, const std::string& folder) {
  char line[256];
  std::cout << "PCI demo: y = sum of 3 LN cascades (cubic, quadratic, linear; memory 16) of a "
               "coloured, skewed input\n";
  std::snprintf(line, sizeof line,
                "  %lld training + %lld validation samples; R = %d, D = %d, order <= %d, seed %llu\n",
                static_cast<long long>(r.samples), static_cast<long long>(r.samples), f.config.max_lag, f.config.degree,
                f.config.max_order, static_cast<unsigned long long>(r.seed));
  std::cout << line;
  std::cout << "  cascades  training NMSE (paper PCI)  training NMSE (joint refit)\n";
  const std::size_t rows = std::max(f.plain.report.mse.size(), f.joint.report.mse.size());
  for (std::size_t k = 0; k < rows; ++k) {
    const auto cell = [&](const pci::FitReport& report) {
      char c[32] = "";
      if (k < report.mse.size()) std::snprintf(c, sizeof c, "%.3e", report.mse[k] / report.output_variance);
      return std::string(c);
    };
    std::snprintf(line, sizeof line, "  %8zu  %23s  %27s\n", k, cell(f.plain.report).c_str(),
                  cell(f.joint.report).c_str());
    std::cout << line;
  }
  std::snprintf(line, sizeof line,
                "  validation NMSE: paper PCI %.3e (%d cascades, %d candidates), joint refit %.3e "
                "(%d cascades, %d candidates)\n",
                f.nmse_plain, f.plain.report.cascades_accepted, f.plain.report.candidates_tried, f.nmse_joint,
                f.joint.report.cascades_accepted, f.joint.report.candidates_tried);
  std::cout << line;
  std::cout << "results in " << folder << "\n";
}

}  // namespace

int run_demo(const std::vector<std::string>& args) {
  cxxopts::Options o("sumonav demo",
                     "Parallel Cascade Identification demo: generates a training and a validation "
                     "record from a known sum of three LN cascades driven by coloured, skewed "
                     "input, identifies it with the paper's PCI and with joint refit, and scores "
                     "both on the validation record.");
  add_demo_options(o);
  const cxxopts::ParseResult a = parse(o, args);
  if (a.count("help")) {
    std::cout << o.help() << "\n";
    return 0;
  }
  const DemoOptions r = demo_options(a);
  StagedDirectory dir(r.out, "--out");

  const DemoRecords rec = make_records(r);
  const DemoFits fits = fit_both(rec, r.seed);
  write_demo_files(dir, rec, fits);
  dir.commit();
  print_demo(r, fits, dir.final_path());
  return 0;
}

}  // namespace sumonav::cli
