// TC 3D KF and KF-PCI throughput: vehicle-seconds per core-second with ~8 satellites at 1 Hz,
// 100 Hz IMU and 10 Hz odometer (docs/tc3d.md). Streams are generated before timing.
#include <benchmark/benchmark.h>

#include <vector>

#include "sumonav/nav/tc3d_filter.hpp"
#include "sumonav/nav/tc3d_kf_pci.hpp"
#include "tc_test_support.hpp"

namespace {
using namespace sumonav;
using namespace sumonav::nav;

struct BenchStream {
  std::vector<ImuSample> imu;
  std::vector<OdoSample> odo;
  std::vector<GnssEpoch> epochs;
  NavSolution start;
  double duration_s = 0.0;
};

const BenchStream& stream() {
  static const BenchStream s = [] {
    BenchStream b;
    b.duration_s = 120.0;
    test::TruthGenerator tg(test::rounded_rectangle(), test::kingston(), 0.01);
    test::Constellation c;
    for (long k = 0; k <= 12000; ++k) {
      if (k > 0) tg.advance();
      const test::TruthPoint tp = tg.current();
      ImuSample imu;
      imu.t_s = tp.t_s;
      imu.w_ib_b = tp.w_ib_b;
      imu.f_b = tp.f_b;
      b.imu.push_back(imu);
      if (k % 10 == 0) b.odo.push_back(OdoSample{tp.t_s, tp.input.odo_speed_mps});
      if (k > 0 && k % 100 == 0) {
        GnssEpoch ep = test::exact_epoch(c, tp.t_s, test::ReceiverTruth{tp.position, tp.v_enu, 0.0, 0.0});
        test::keep_highest(ep, 8);
        b.epochs.push_back(ep);
      }
    }
    b.start.position = test::kingston();
    b.start.azimuth_rad = test::rounded_rectangle().azimuth(0.0);
    return b;
  }();
  return s;
}

template <typename Filter, typename Config>
void run(benchmark::State& state, const Config& config) {
  const BenchStream& s = stream();
  for (auto _ : state) {
    Filter f(config);
    f.initialize(s.start, s.odo.front().speed_mps, 0.0, 0.0);
    std::size_t io = 0, ie = 0;
    for (const ImuSample& imu : s.imu) {
      while (io < s.odo.size() && s.odo[io].t_s <= imu.t_s) f.on_odometer(s.odo[io++]);
      f.on_imu(imu);
      if (ie < s.epochs.size() && s.epochs[ie].t_s == imu.t_s) f.on_gnss(s.epochs[ie++]);
    }
    benchmark::DoNotOptimize(f.solution());
  }
  state.counters["vehicle_s_per_core_s"] =
      benchmark::Counter(s.duration_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Tc3dKf(benchmark::State& state) {
  Tc3dConfig c;
  c.covariance_rate_hz = static_cast<double>(state.range(0));
  run<Tc3dFilter>(state, c);
}
BENCHMARK(BM_Tc3dKf)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_Tc3dKfPci(benchmark::State& state) {
  Tc3dKfPciConfig c;
  run<Tc3dKfPci>(state, c);
}
BENCHMARK(BM_Tc3dKfPci)->Unit(benchmark::kMillisecond);

}  // namespace
