// LC 2D KF and KF-PCI throughput: vehicle-seconds per core-second at 100 Hz IMU, 10 Hz
// odometer, 1 Hz GNSS, a 600 s drive with one 120 s outage (one PCI fit at its start).
// Counter "veh_s_per_core_s" = simulated seconds / CPU seconds (docs/lc2d.md); the KF-PCI
// with the seed's target and with the pseudo-outage one.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sumonav/nav/lc2d_filter.hpp"
#include "sumonav/nav/lc2d_kf_pci.hpp"
#include "sumonav/nav/riss.hpp"

namespace {

using namespace sumonav;
using namespace sumonav::nav;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDuration = 600.0;

struct Stream {
  std::vector<ImuSample> imu;
  std::vector<OdoSample> odo;
  std::vector<GnssFix> gnss;
  NavSolution start;
  double speed0 = 0.0;
};

// Truth from a perfect 2D mechanization of smooth synthetic inputs, with small deterministic
// sensor offsets so that the filter has something to estimate.
const Stream& stream() {
  static const Stream s = [] {
    Stream out;
    const double dt = 0.01;
    RissInput u;
    u.odo_speed_mps = 15.0;
    const Geodetic p0{0.772, -1.335, 75.0};
    Riss2dState truth = riss2d_init(p0, 0.3, u);
    out.start = to_nav_solution(truth);
    out.speed0 = 15.0;
    const auto n = static_cast<int>(kDuration / dt);
    for (int k = 0; k <= n; ++k) {
      const double t = k * dt;
      u.t_s = t;
      u.odo_speed_mps = 15.0 + 3.0 * std::sin(2.0 * kPi * t / 70.0);
      u.w_z_radps = 0.15 * std::sin(2.0 * kPi * t / 40.0);
      if (k > 0) truth = riss2d_step(truth, u, dt);
      ImuSample imu;
      imu.t_s = t;
      imu.w_ib_b.z() = u.w_z_radps + 1e-3;
      imu.temp_c = 30.0 - 35.0 * std::exp(-t / 900.0);  // a cold start, for the temperature inputs
      out.imu.push_back(imu);
      if (k % 10 == 0) out.odo.push_back(OdoSample{t, u.odo_speed_mps + 0.05});
      if (k % 100 == 0) {
        GnssFix f;
        f.valid = !(t >= 300.0 && t < 420.0);
        f.satellites_used = f.valid ? 8 : 2;
        f.position = truth.position;
        f.v_enu = velocity_enu(truth);
        f.velocity_valid = true;
        f.sigma_east_m = f.sigma_north_m = 2.0;
        f.sigma_v_mps = 0.1;
        out.gnss.push_back(f);
      }
    }
    return out;
  }();
  return s;
}

template <typename Filter>
void run(Filter& f, const Stream& s) {
  f.initialize(s.start, s.speed0);
  for (std::size_t k = 0; k < s.imu.size(); ++k) {
    if (k % 10 == 0) f.on_odometer(s.odo[k / 10]);
    f.on_imu(s.imu[k]);
    if (k > 0 && k % 100 == 0) f.on_gnss_fix(s.imu[k].t_s, s.gnss[k / 100]);
  }
  benchmark::DoNotOptimize(f.solution());
}

void BM_Lc2dKf(benchmark::State& state) {
  const Stream& s = stream();
  Lc2dFilter f{Lc2dConfig{}};
  for (auto _ : state) run(f, s);
  state.counters["veh_s_per_core_s"] =
      benchmark::Counter(kDuration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Lc2dKf)->Unit(benchmark::kMillisecond);

// Both outputs (KF and KF-PCI) from one object: the KF-PCI shares its KF.
void BM_Lc2dKfAndKfPci(benchmark::State& state) {
  const Stream& s = stream();
  Lc2dKfPci f{Lc2dConfig{}, PciAidingConfig{}};
  for (auto _ : state) run(f, s);
  state.counters["veh_s_per_core_s"] =
      benchmark::Counter(kDuration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  if (!f.outage_reports().empty()) {
    state.counters["fit_us"] = f.outage_reports().back().fit_time_us;
    state.counters["cascades"] = f.outage_reports().back().cascades;
  }
}
BENCHMARK(BM_Lc2dKfAndKfPci)->Unit(benchmark::kMillisecond);

// The pseudo-outage KF-PCI of kfpci-warmup.yaml: epoch rows while GNSS is there, shadows in
// closed form, one gated fit and one refit at the outage start.
PciAidingConfig pseudo_outage_config() {
  PciAidingConfig c;
  c.target = LcPciTarget::pseudo_outage;
  c.pseudo_outage.horizon_s = 120.0;
  c.inputs = {LcPciInput::time_since_outage, LcPciInput::temperature_change, LcPciInput::temperature_integral};
  c.fit.max_lag = 0;
  c.window_s = 600.0;
  c.validation_s = 60.0;
  c.validation_max_ratio = 0.7;
  return c;
}

void BM_Lc2dKfAndKfPciPseudoOutage(benchmark::State& state) {
  const Stream& s = stream();
  Lc2dKfPci f{Lc2dConfig{}, pseudo_outage_config()};
  for (auto _ : state) run(f, s);
  state.counters["veh_s_per_core_s"] =
      benchmark::Counter(kDuration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  if (!f.outage_reports().empty()) {
    state.counters["fit_us"] = f.outage_reports().back().fit_time_us;
    state.counters["training_samples"] = f.outage_reports().back().training_samples;
  }
}
BENCHMARK(BM_Lc2dKfAndKfPciPseudoOutage)->Unit(benchmark::kMillisecond);

void BM_Lc2dPciFitAtOutageStart(benchmark::State& state) {
  const Stream& s = stream();
  double total = 0.0;
  int n = 0;
  for (auto _ : state) {
    Lc2dKfPci f{Lc2dConfig{}, PciAidingConfig{}};
    run(f, s);
    total += f.outage_reports().back().fit_time_us;
    ++n;
  }
  state.counters["fit_us_mean"] = total / n;
}
BENCHMARK(BM_Lc2dPciFitAtOutageStart)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
