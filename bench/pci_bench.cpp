// PCI benchmarks (docs/performance.md): the fit of the reference size and the two
// prediction paths. Run: build/bench/pci_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include "sumonav/core/rng.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"
#include "sumonav/nav/pci/pci_synthetic.hpp"

namespace {

using namespace sumonav;

// T = 20,000 (20,001 rows), three LN branches of coloured skewed input plus 1 % output noise,
// so that the fit neither runs out of signal nor stops before trying every candidate.
pci::Record reference_record() {
  RngStream rng(2024);
  pci::Record r;
  r.x = pci::make_input(20001, 1, pci::InputKind::coloured_non_gaussian, rng);
  r.y = pci::three_branch_system().simulate(r.x);
  const double sd = std::sqrt((r.y.array() - r.y.mean()).square().mean());
  for (Eigen::Index n = 0; n < r.y.size(); ++n) r.y[n] += 0.01 * sd * rng.normal();
  return r;
}

pci::FitConfig reference_config() {
  pci::FitConfig c;
  c.max_lag = 50;
  c.degree = 5;
  c.max_order = 2;
  c.max_candidates = 200;
  c.max_cascades = 1000000;
  c.max_consecutive_rejections = 1000000;
  c.min_nmse = 0.0;
  return c;
}

// The reference: T = 20,000, R = 50, D = 5, order 2, 200 candidates, one core.
void BM_PciFitReference(benchmark::State& state) {
  const pci::Record record = reference_record();
  pci::FitConfig config = reference_config();
  config.refit = state.range(0) == 0 ? pci::Refit::none : pci::Refit::joint;
  int accepted = 0;
  int tried = 0;
  for (auto _ : state) {
    const pci::FitResult r = pci::fit(record, config);
    accepted = r.report.cascades_accepted;
    tried = r.report.candidates_tried;
    benchmark::DoNotOptimize(r.model.cascades.data());
  }
  state.counters["candidates"] = tried;
  state.counters["accepted"] = accepted;
  state.SetLabel(state.range(0) == 0 ? "refit none" : "refit joint");
}
BENCHMARK(BM_PciFitReference)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

pci::Model reference_model() {
  pci::FitConfig c = reference_config();
  c.max_candidates = 60;
  return pci::fit(reference_record(), c).model;
}

void BM_PciPredictBatch(benchmark::State& state) {
  const pci::Model model = reference_model();
  const pci::Record record = reference_record();
  for (auto _ : state) {
    const Eigen::VectorXd y = pci::predict(model, record.x);
    benchmark::DoNotOptimize(y.data());
  }
  state.SetItemsProcessed(state.iterations() * record.x.rows());
  state.counters["cascades"] = static_cast<double>(model.cascades.size());
}
BENCHMARK(BM_PciPredictBatch)->Unit(benchmark::kMillisecond);

void BM_PciPredictStreamingPerSample(benchmark::State& state) {
  const pci::Model model = reference_model();
  const pci::Record record = reference_record();
  pci::StreamingPredictor predictor(model);
  Eigen::Index n = 0;
  Eigen::VectorXd x(1);
  for (auto _ : state) {
    x[0] = record.x(n, 0);
    benchmark::DoNotOptimize(predictor.push(x));
    n = (n + 1) % record.x.rows();
  }
  state.counters["cascades"] = static_cast<double>(model.cascades.size());
}
BENCHMARK(BM_PciPredictStreamingPerSample)->Unit(benchmark::kNanosecond);

}  // namespace
