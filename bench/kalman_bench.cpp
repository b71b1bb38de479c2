// Error-state Kalman filter core benchmarks (docs/kalman.md): predict at the LC 2D (N = 7) and
// TC 3D (N = 13) sizes, one scalar (pseudorange-like) update at N = 13, and the discretisation
// methods at N = 13. Run: build/bench/kalman_bench --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include "sumonav/core/rng.hpp"
#include "sumonav/nav/kalman.hpp"
#include "sumonav/nav/kalman_discretisation_expm.hpp"

namespace {

using namespace sumonav;
using nav::Discrete;
using nav::ErrorStateKf;

template <int N>
struct Model {
  Eigen::Matrix<double, N, N> f;
  Eigen::Matrix<double, N, N> qc;
  Eigen::Matrix<double, N, N> p0;
};

// Navigation-like structure: kinematic couplings, Gauss-Markov sensor states, small random
// cross terms; a dense SPD Qc and P0 (seeded).
template <int N>
Model<N> make_model() {
  RngStream rng(4242);
  Model<N> m;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) m.f(i, j) = 0.05 * rng.normal();
  }
  for (int i = 0; i + 3 < N && i < 3; ++i) m.f(i, i + 3) = 1.0;
  for (int i = N / 2; i < N; ++i) m.f(i, i) = -0.1;
  Eigen::Matrix<double, N, N> g;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) g(i, j) = 0.1 * rng.normal();
  }
  m.qc = g * g.transpose() + 0.01 * Eigen::Matrix<double, N, N>::Identity();
  m.p0 = g.transpose() * g + Eigen::Matrix<double, N, N>::Identity();
  return m;
}

template <int N>
void BM_Predict(benchmark::State& state) {
  const Model<N> m = make_model<N>();
  const Discrete<N> d = nav::discretize_van_loan<N>(m.f, m.qc, 0.1);
  ErrorStateKf<N> kf(m.p0);
  int k = 0;
  for (auto _ : state) {
    kf.predict(d);
    if (++k == 1000) {  // keep P bounded (phi is not contractive)
      kf.reset(m.p0);
      k = 0;
    }
    benchmark::DoNotOptimize(kf.P().data());
  }
}
BENCHMARK(BM_Predict<7>);
BENCHMARK(BM_Predict<13>);

// One gated scalar update at N = 13, cycling through 13 measurement rows.
void BM_UpdateScalar13(benchmark::State& state) {
  const Model<13> m = make_model<13>();
  ErrorStateKf<13> kf(m.p0);
  nav::UpdateRecordRing<64> ring;
  kf.set_sink(&ring);
  const nav::GateConfig gate = nav::GateConfig::chi_square(0.999, 1);
  std::array<Eigen::Matrix<double, 1, 13>, 13> rows;
  for (int i = 0; i < 13; ++i) {
    rows[static_cast<std::size_t>(i)].setZero();
    rows[static_cast<std::size_t>(i)](i) = 1.0;
    rows[static_cast<std::size_t>(i)]((i + 5) % 13) = 0.3;
  }
  std::size_t i = 0;
  int k = 0;
  for (auto _ : state) {
    const nav::UpdateRecord rec = kf.update_scalar(rows[i], 0.3, 4.0, gate, "pr", static_cast<int>(i));
    benchmark::DoNotOptimize(rec.nis);
    i = (i + 1) % 13;
    if (++k == 1000) {
      kf.reset(m.p0);
      k = 0;
    }
  }
}
BENCHMARK(BM_UpdateScalar13);

// 3-component (position-like) vector update at N = 13, for comparison with 3 scalar ones.
void BM_UpdateVector3_13(benchmark::State& state) {
  const Model<13> m = make_model<13>();
  ErrorStateKf<13> kf(m.p0);
  const nav::GateConfig gate = nav::GateConfig::chi_square(0.999, 3);
  Eigen::Matrix<double, 3, 13> h = Eigen::Matrix<double, 3, 13>::Zero();
  h(0, 0) = h(1, 1) = h(2, 2) = 1.0;
  const Eigen::Matrix<double, 3, 3> r = Eigen::Matrix<double, 3, 3>::Identity() * 4.0;
  const Eigen::Matrix<double, 3, 1> nu = Eigen::Matrix<double, 3, 1>::Constant(0.3);
  int k = 0;
  for (auto _ : state) {
    const nav::UpdateRecord rec = kf.update<3>(h, nu, r, gate, "pos");
    benchmark::DoNotOptimize(rec.nis);
    if (++k == 1000) {
      kf.reset(m.p0);
      k = 0;
    }
  }
}
BENCHMARK(BM_UpdateVector3_13);

template <int N>
void BM_DiscretizeVanLoan(benchmark::State& state) {
  const Model<N> m = make_model<N>();
  for (auto _ : state) {
    const Discrete<N> d = nav::discretize_van_loan<N>(m.f, m.qc, 0.1);
    benchmark::DoNotOptimize(d.qd.data());
  }
}
BENCHMARK(BM_DiscretizeVanLoan<7>);
BENCHMARK(BM_DiscretizeVanLoan<13>);

template <int N>
void BM_DiscretizeFirstOrder(benchmark::State& state) {
  const Model<N> m = make_model<N>();
  const bool trapezoidal = state.range(0) != 0;
  for (auto _ : state) {
    const Discrete<N> d = nav::discretize_first_order<N>(m.f, m.qc, 0.1, trapezoidal);
    benchmark::DoNotOptimize(d.qd.data());
  }
}
BENCHMARK(BM_DiscretizeFirstOrder<7>)->Arg(0)->Arg(1);
BENCHMARK(BM_DiscretizeFirstOrder<13>)->Arg(0)->Arg(1);

void BM_DiscretizeTaylor13(benchmark::State& state) {
  const Model<13> m = make_model<13>();
  const int order = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const nav::TaylorDiscrete<13> d = nav::discretize_taylor<13>(m.f, m.qc, 0.1, order);
    benchmark::DoNotOptimize(d.qd.data());
  }
}
BENCHMARK(BM_DiscretizeTaylor13)->Arg(2)->Arg(3)->Arg(4);

}  // namespace
