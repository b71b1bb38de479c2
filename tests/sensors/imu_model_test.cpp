#include "sumonav/sensors/imu_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "sumonav/core/earth.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/core/units.hpp"
#include "sumonav/sensors/allan_deviation.hpp"
#include "sumonav/sensors/bias_instability.hpp"
#include "sumonav/sensors/ziggurat_normal.hpp"

namespace sumonav::sensors {
namespace {

constexpr double kLatRad = 44.2312 * units::kDegToRad;  // Kingston, ON

// Stationary, level vehicle facing north: body axes = ENU, so the IMU senses only gravity
// (up) and Earth rate.
TruthSample stationary_truth(double t_s) {
  TruthSample t;
  t.t_s = t_s;
  t.f_b = -earth::gravity_enu(kLatRad, 80.0);
  t.w_ib_b = earth::w_ie_enu(kLatRad);
  return t;
}

// An IMU with every error term off: a base to switch single terms on.
ImuConfig perfect_imu() {
  ImuConfig c;
  c.gyro = InertialTriadSpec{};
  c.accel = InertialTriadSpec{};
  c.gyro_g_sensitivity_sigma = 0.0;
  return c;
}

// ---------------------------------------------------------------------------------------
// Bias-instability design.

TEST(BiasInstability, GaussMarkovAllanPeakIs0617SigmaAt189Tau) {
  double best = 0.0;
  double best_tau = 0.0;
  for (double tau = 0.1; tau < 20.0; tau *= 1.001) {
    const double adev = std::sqrt(gauss_markov_allan_variance(2.0, 1.0, tau));
    if (adev > best) {
      best = adev;
      best_tau = tau;
    }
  }
  // IEEE Std 952: peak 0.437 q sqrt(T) with q^2 = 2 sigma^2 / T, i.e. 0.618 sigma (3 digits).
  EXPECT_NEAR(best / 2.0, 0.437 * std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(best_tau, 1.89, 0.01);
  // Long cluster times: white-noise like, AVAR -> 2 sigma^2 T / tau.
  EXPECT_NEAR(gauss_markov_allan_variance(2.0, 1.0, 1e4) / (8.0 / 1e4), 1.0, 2e-4);
  // The series (x < 1) and the closed form agree where they meet, and the series' leading
  // term is the random-walk-like 2 x / 3.
  EXPECT_NEAR(gauss_markov_allan_variance(1.0, 1.0, 1.0 - 1e-9) / gauss_markov_allan_variance(1.0, 1.0, 1.0), 1.0,
              1e-8);
  EXPECT_NEAR(gauss_markov_allan_variance(1.0, 1.0, 1e-6) / (2e-6 / 3.0), 1.0, 1e-6);
}

TEST(BiasInstability, FlickerSumIsFlatWithin3PercentOverItsBand) {
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {20.0, 2000.0}, {5.0, 500.0}, {20.0, 3000.0}, {1.0, 1e5}, {10.0, 30.0}, {100.0, 100.0}}) {
    const FlickerTerms terms = flicker_terms(0.5, lo, hi);
    ASSERT_GE(terms.count, 2);
    ASSERT_LE(terms.count, kMaxFlickerTerms);
    for (int p = 0; p <= 200; ++p) {
      const double tau = lo * std::pow(hi / lo, p / 200.0);
      EXPECT_NEAR(std::sqrt(flicker_allan_variance(terms, tau)) / 0.5, 1.0, 0.03)
          << "band [" << lo << ", " << hi << "] tau " << tau;
    }
    // Outside the band it rolls off.
    EXPECT_LT(std::sqrt(flicker_allan_variance(terms, lo / 30.0)), 0.5 * 0.6);
  }
  EXPECT_EQ(flicker_terms(0.0, 1.0, 10.0).count, 0);
}

// ---------------------------------------------------------------------------------------
// Ziggurat sampler: moments of 1e6 draws within 4 standard errors (sd of the sample mean
// 1e-3, of the variance sqrt(2) 1e-3, of the 4th moment sqrt(96) 1e-3), and the tail.

TEST(ZigguratNormal, MomentsAndTailMatchTheStandardNormal) {
  RngStream rng(2024);
  const int n = 1000000;
  double m1 = 0.0, m2 = 0.0, m4 = 0.0;
  int beyond3 = 0;
  for (int k = 0; k < n; ++k) {
    const double x = ziggurat_normal(rng);
    m1 += x;
    m2 += x * x;
    m4 += x * x * x * x;
    if (std::abs(x) > 3.0) ++beyond3;
  }
  m1 /= n;
  m2 /= n;
  m4 /= n;
  EXPECT_NEAR(m1, 0.0, 4e-3);
  EXPECT_NEAR(m2, 1.0, 4.0 * std::sqrt(2.0) * 1e-3);
  EXPECT_NEAR(m4, 3.0, 4.0 * std::sqrt(96.0) * 1e-3);
  // P(|x| > 3) = 2.6998e-3: 2700 expected, Poisson sd 52.
  EXPECT_NEAR(beyond3, 2699.8, 4.0 * 52.0);
  EXPECT_NEAR(portable_exp(1.0), std::exp(1.0), 4e-16 * std::exp(1.0));
  EXPECT_NEAR(portable_exp(-20.5), std::exp(-20.5), 4e-16 * std::exp(-20.5));
  EXPECT_EQ(portable_exp(0.0), 1.0);
}

// ---------------------------------------------------------------------------------------
// Allan deviation of every preset's stationary record.
//
// Confidence: for an overlapping Allan deviation over N samples at cluster size m the
// equivalent degrees of freedom are >= N / m for every noise type present here (white FM
// ~1.5 N/m, flicker FM ~1.25 N/m, random-walk FM ~N/m; Riley, NIST SP 1065, table 12). The
// three axes of a triad are independent, so their mean Allan variance has >= 3 N / m, and the
// relative standard deviation of the deviation is <= 1 / sqrt(6 N / m). With N / m = 400 at
// tau = 1 s and N / m = 200 at the floor this is 2.0 % and 2.9 %; we assert the model's
// analytic Allan deviation within 4 of these, and the datasheet figure within 15 %.

struct TriadRecord {
  std::array<std::vector<double>, 3> full;        // errors at the IMU rate, first part
  std::array<std::vector<double>, 3> per_second;  // 1 s means of the errors, whole record
};

struct StationaryRecord {
  TriadRecord gyro;
  TriadRecord accel;
};

StationaryRecord record_stationary(const ImuConfig& config, double seconds, double full_seconds, std::uint64_t seed) {
  ImuModel imu(config, RngStream::derive(seed, 0, 0, "imu"));
  const auto per_second = static_cast<std::size_t>(config.rate_hz);
  const auto total = static_cast<std::size_t>(seconds) * per_second;
  const auto full = static_cast<std::size_t>(full_seconds) * per_second;
  StationaryRecord r;
  for (int i = 0; i < 3; ++i) {
    r.gyro.full[static_cast<std::size_t>(i)].reserve(full);
    r.accel.full[static_cast<std::size_t>(i)].reserve(full);
  }
  TruthSample truth = stationary_truth(0.0);
  Eigen::Vector3d gyro_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_sum = Eigen::Vector3d::Zero();
  for (std::size_t n = 0; n < total; ++n) {
    truth.t_s = static_cast<double>(n) / config.rate_hz;
    imu.measure(truth);
    const ImuTrueError& e = imu.last_error();
    gyro_sum += e.w_ib_b_error;
    accel_sum += e.f_b_error;
    for (std::size_t i = 0; i < 3; ++i) {
      if (n < full) {
        r.gyro.full[i].push_back(e.w_ib_b_error[static_cast<int>(i)]);
        r.accel.full[i].push_back(e.f_b_error[static_cast<int>(i)]);
      }
    }
    if ((n + 1) % per_second == 0) {
      for (std::size_t i = 0; i < 3; ++i) {
        r.gyro.per_second[i].push_back(gyro_sum[static_cast<int>(i)] / static_cast<double>(per_second));
        r.accel.per_second[i].push_back(accel_sum[static_cast<int>(i)] / static_cast<double>(per_second));
      }
      gyro_sum.setZero();
      accel_sum.setZero();
    }
  }
  return r;
}

// Mean Allan variance of the three axes, as a deviation.
double triad_adev(const std::array<std::vector<double>, 3>& axes, double dt_s, std::size_t m) {
  double avar = 0.0;
  for (const std::vector<double>& a : axes) {
    const double d = allan_deviation(a, dt_s, m).deviation;
    avar += d * d / 3.0;
  }
  return std::sqrt(avar);
}

// The Allan variance the model should have at cluster time tau_s, term by term.
struct ModelAvar {
  double white = 0.0;
  double quantisation = 0.0;
  double floor = 0.0;
  double rest = 0.0;  // extra GM and rate random walk
  double total() const { return white + quantisation + floor + rest; }
};

ModelAvar model_avar(const InertialTriadSpec& s, double dt_s, double tau_s) {
  ModelAvar a;
  a.white = s.white_noise_density * s.white_noise_density / tau_s;
  // Quantisation of a signal whose noise spans several LSB: white, of variance LSB^2 / 12.
  a.quantisation = s.quantisation * s.quantisation / 12.0 * dt_s / tau_s;
  a.floor = flicker_allan_variance(
      flicker_terms(s.bias_instability, s.bias_instability_tau_min_s, s.bias_instability_tau_max_s), tau_s);
  a.rest = gauss_markov_allan_variance(s.bias_gm_sigma, s.bias_gm_tau_s, tau_s) +
           s.rate_random_walk * s.rate_random_walk * tau_s / 3.0;
  return a;
}

// The shortest octave cluster time inside the flat band at which white noise is at most half
// the floor: where a datasheet's floor can be read.
double floor_tau(const InertialTriadSpec& s) {
  const double ratio = s.white_noise_density / (0.5 * s.bias_instability);
  double tau = 1.0;
  while (tau < ratio * ratio || tau < s.bias_instability_tau_min_s) tau *= 2.0;
  return tau;
}

void check_triad(const std::string& what, const InertialTriadSpec& spec, const TriadRecord& rec, double dt_s,
                 double tau_floor) {
  // White noise at tau = 1 s.
  const auto m1 = static_cast<std::size_t>(std::lround(1.0 / dt_s));
  const double adev1 = triad_adev(rec.full, dt_s, m1);
  const double n1 = static_cast<double>(rec.full[0].size()) / static_cast<double>(m1);
  const double model1 = std::sqrt(model_avar(spec, dt_s, 1.0).total());
  EXPECT_NEAR(adev1 / model1, 1.0, 4.0 / std::sqrt(6.0 * n1)) << what << " ADEV(1 s) vs model";
  EXPECT_NEAR(adev1 / spec.white_noise_density, 1.0, 0.15) << what << " ADEV(1 s) vs datasheet noise";

  // Bias-instability floor.
  ASSERT_LE(tau_floor, spec.bias_instability_tau_max_s) << what;
  const auto mf = static_cast<std::size_t>(tau_floor);
  const double adevf = triad_adev(rec.per_second, 1.0, mf);
  const double nf = static_cast<double>(rec.per_second[0].size()) / static_cast<double>(mf);
  const ModelAvar mod = model_avar(spec, dt_s, tau_floor);
  EXPECT_NEAR(adevf / std::sqrt(mod.total()), 1.0, 4.0 / std::sqrt(6.0 * nf))
      << what << " ADEV(" << tau_floor << " s) vs model";
  // The floor read off the record: the measured variance less the known white terms.
  const double floor_read = std::sqrt(std::max(0.0, adevf * adevf - mod.white - mod.quantisation - mod.rest));
  EXPECT_NEAR(floor_read / spec.bias_instability, 1.0, 0.15) << what << " floor vs datasheet";
  ::testing::Test::RecordProperty(what + "_adev_1s_over_noise", std::to_string(adev1 / spec.white_noise_density));
  ::testing::Test::RecordProperty(what + "_floor_over_datasheet", std::to_string(floor_read / spec.bias_instability));
}

class ImuPresetAllan : public ::testing::TestWithParam<std::string> {};

TEST_P(ImuPresetAllan, RandomWalkAndFloorMatchPreset) {
  ImuConfig c = imu_preset(GetParam());
  // Datasheet Allan curves are taken at constant temperature.
  c.temperature.final_c = c.temperature.start_c;
  const double dt = 1.0 / c.rate_hz;
  const double tau_g = floor_tau(c.gyro);
  const double tau_a = floor_tau(c.accel);
  const double seconds = 200.0 * std::max(tau_g, tau_a);
  const StationaryRecord rec = record_stationary(c, seconds, 400.0, 1234);
  check_triad(GetParam() + " gyro", c.gyro, rec.gyro, dt, tau_g);
  check_triad(GetParam() + " accel", c.accel, rec.accel, dt, tau_a);
}

INSTANTIATE_TEST_SUITE_P(Presets, ImuPresetAllan, ::testing::ValuesIn(imu_preset_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// ---------------------------------------------------------------------------------------
// Gauss-Markov correlation time, from the autocorrelation of the bias state at lag T.
// Bartlett's formula gives the variance of the sample autocorrelation r_k of an AR(1)
// sequence (phi = exp(-dt / T)) over n samples; the six axes are independent, and
// T_hat = -lag / ln r has sd T sd(r) / (r |ln r|) with r = e^-1 at lag T. 20000 s of a 2 s
// process give sd(T_hat) / T = 0.9 %; we assert within 4 sd.
TEST(ImuModel, GaussMarkovBiasHasItsCorrelationTime) {
  ImuConfig c = perfect_imu();
  c.rate_hz = 10.0;
  const double tau = 2.0;
  const double sigma = 1e-3;
  c.gyro.bias_gm_sigma = sigma;
  c.gyro.bias_gm_tau_s = tau;
  c.accel.bias_gm_sigma = sigma;
  c.accel.bias_gm_tau_s = tau;
  ImuModel imu(c, RngStream(99));
  const std::size_t n = 200000;
  const std::size_t lag = 20;  // = tau at 10 Hz
  std::array<std::vector<double>, 6> x;
  for (std::size_t k = 0; k < n; ++k) {
    imu.measure(stationary_truth(static_cast<double>(k) * 0.1));
    for (int i = 0; i < 3; ++i) {
      x[static_cast<std::size_t>(i)].push_back(imu.last_error().gyro_bias[i]);
      x[static_cast<std::size_t>(i + 3)].push_back(imu.last_error().accel_bias[i]);
    }
  }
  double r_sum = 0.0;
  double var_sum = 0.0;
  for (const std::vector<double>& a : x) {
    double c0 = 0.0;
    double ck = 0.0;
    for (std::size_t k = 0; k < n; ++k) c0 += a[k] * a[k];
    for (std::size_t k = 0; k + lag < n; ++k) ck += a[k] * a[k + lag];
    r_sum += ck / c0;
    var_sum += c0 / static_cast<double>(n);
  }
  const double r = r_sum / 6.0;
  const double tau_hat = -static_cast<double>(lag) * 0.1 / std::log(r);
  const double phi = std::exp(-0.1 / tau);
  const double phik2 = std::pow(phi, 2.0 * static_cast<double>(lag));
  const double var_r =
      ((1.0 + phi * phi) * (1.0 - phik2) / (1.0 - phi * phi) - 2.0 * static_cast<double>(lag) * phik2) /
      static_cast<double>(n) / 6.0;
  const double sd_tau = tau * std::sqrt(var_r) / (std::exp(-1.0) * 1.0);
  EXPECT_NEAR(tau_hat, tau, 4.0 * sd_tau);
  ::testing::Test::RecordProperty("gm_tau_hat_s", std::to_string(tau_hat));
  // Stationary variance sigma^2: sd of the variance estimate ~ sigma^2 sqrt(2 T / (n dt)) / sqrt(6).
  EXPECT_NEAR(var_sum / 6.0 / (sigma * sigma), 1.0, 4.0 * std::sqrt(2.0 * tau / (0.1 * n)) / std::sqrt(6.0));
}

// ---------------------------------------------------------------------------------------
// Deterministic terms, each alone, checked exactly.

TEST(ImuModel, PerfectImuReproducesTruth) {
  ImuModel imu(perfect_imu(), RngStream(1));
  TruthSample t = stationary_truth(0.0);
  t.w_ib_b = Eigen::Vector3d(0.3, -0.2, 0.1);
  t.f_b = Eigen::Vector3d(1.0, 2.0, 9.8);
  const ImuSample s = imu.measure(t);
  EXPECT_EQ(s.w_ib_b, t.w_ib_b);
  EXPECT_EQ(s.f_b, t.f_b);
  EXPECT_EQ(imu.last_error().w_ib_b_error, Eigen::Vector3d::Zero());
}

TEST(ImuModel, ScaleFactorNonlinearityAndMisalignmentAreAppliedAsSpecified) {
  ImuConfig c = perfect_imu();
  c.gyro.range = 10.0;
  c.gyro.scale_factor_sigma = 0.01;
  c.gyro.scale_factor_asymmetry_sigma = 0.002;
  c.gyro.nonlinearity_quadratic_sigma = 0.003;
  c.gyro.misalignment_sigma = 0.004;
  c.accel.range = 100.0;
  c.accel.scale_factor_sigma = 0.02;
  c.accel.misalignment_sigma = 0.005;
  ImuModel imu(c, RngStream(5));
  const TriadRealisation& g = imu.realisation().gyro;
  const TriadRealisation& a = imu.realisation().accel;
  EXPECT_EQ(g.misalignment.diagonal(), Eigen::Vector3d::Ones());
  EXPECT_GT(g.misalignment.cwiseAbs().sum(), 3.0);  // off-diagonals drawn
  EXPECT_EQ(a.asymmetry, Eigen::Vector3d::Zero());
  EXPECT_EQ(a.quadratic, Eigen::Vector3d::Zero());
  const std::vector<Eigen::Vector3d> inputs{{1.0, -2.0, 3.0}, {-4.0, 0.5, -0.25}, {0.0, 0.0, 5.0}};
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    TruthSample t = stationary_truth(static_cast<double>(k) / c.rate_hz);
    t.w_ib_b = inputs[k];
    t.f_b = 3.0 * inputs[k];
    const ImuSample s = imu.measure(t);
    const Eigen::Vector3d xg = g.misalignment * t.w_ib_b;
    const Eigen::Vector3d xa = a.misalignment * t.f_b;
    for (int i = 0; i < 3; ++i) {
      const double expected_g =
          (1.0 + g.scale_factor[i]) * xg[i] + g.asymmetry[i] * std::abs(xg[i]) + g.quadratic[i] * xg[i] * xg[i];
      EXPECT_NEAR(s.w_ib_b[i], expected_g, 1e-15) << k << " " << i;
      EXPECT_NEAR(s.f_b[i], (1.0 + a.scale_factor[i]) * xa[i], 1e-14) << k << " " << i;
    }
    EXPECT_EQ(imu.last_error().gyro_scale_factor, g.scale_factor);
  }
}

// The drawn constants follow their sigmas: 3000 units, 3 axes each, sd within 4 / sqrt(2 n).
TEST(ImuModel, DrawnConstantsFollowTheirSigmas) {
  ImuConfig c = perfect_imu();
  c.gyro.scale_factor_sigma = 1e-3;
  c.gyro.turn_on_bias_sigma = 2e-3;
  c.accel.misalignment_sigma = 3e-3;
  double sf = 0.0;
  double bias = 0.0;
  double mis = 0.0;
  const int units = 3000;
  for (int u = 0; u < units; ++u) {
    const ImuModel imu(c, RngStream::derive(1, 0, static_cast<std::uint64_t>(u), "imu"));
    sf += imu.realisation().gyro.scale_factor.squaredNorm();
    bias += imu.realisation().gyro.turn_on_bias.squaredNorm();
    mis += (imu.realisation().accel.misalignment - Eigen::Matrix3d::Identity()).squaredNorm();
  }
  const double tol = 4.0 / std::sqrt(2.0 * 3.0 * units);
  EXPECT_NEAR(std::sqrt(sf / (3.0 * units)) / 1e-3, 1.0, tol);
  EXPECT_NEAR(std::sqrt(bias / (3.0 * units)) / 2e-3, 1.0, tol);
  EXPECT_NEAR(std::sqrt(mis / (6.0 * units)) / 3e-3, 1.0, 4.0 / std::sqrt(2.0 * 6.0 * units));
}

TEST(ImuModel, SaturatesAtRange) {
  ImuConfig c = perfect_imu();
  c.gyro.range = 1.0;
  c.accel.range = 20.0;
  ImuModel imu(c, RngStream(2));
  TruthSample t = stationary_truth(0.0);
  t.w_ib_b = Eigen::Vector3d(2.0, -3.0, 0.5);
  const ImuSample s = imu.measure(t);
  EXPECT_EQ(s.w_ib_b, Eigen::Vector3d(1.0, -1.0, 0.5));
  EXPECT_TRUE(imu.last_error().gyro_saturated);
  EXPECT_FALSE(imu.last_error().accel_saturated);
  EXPECT_EQ(s.f_b, t.f_b);
  EXPECT_DOUBLE_EQ(imu.last_error().w_ib_b_error[1], 2.0);
}

TEST(ImuModel, QuantisesToTheLsb) {
  ImuConfig c = perfect_imu();
  c.gyro.quantisation = 1e-3;
  c.accel.quantisation = 0.01;
  ImuModel imu(c, RngStream(3));
  RngStream inputs(4);
  for (int k = 0; k < 1000; ++k) {
    TruthSample t = stationary_truth(k / c.rate_hz);
    t.w_ib_b = Eigen::Vector3d(inputs.uniform(-1, 1), inputs.uniform(-1, 1), inputs.uniform(-1, 1));
    t.f_b = Eigen::Vector3d(inputs.uniform(-20, 20), inputs.uniform(-20, 20), inputs.uniform(-20, 20));
    const ImuSample s = imu.measure(t);
    for (int i = 0; i < 3; ++i) {
      // A whole number of LSB, the nearest one to the input.
      EXPECT_NEAR(s.w_ib_b[i] / 1e-3, std::round(s.w_ib_b[i] / 1e-3), 1e-9);
      EXPECT_LE(std::abs(s.w_ib_b[i] - t.w_ib_b[i]), 0.5e-3 * (1.0 + 1e-9));
      EXPECT_NEAR(s.f_b[i] / 0.01, std::round(s.f_b[i] / 0.01), 1e-9);
      EXPECT_LE(std::abs(s.f_b[i] - t.f_b[i]), 0.5e-2 * (1.0 + 1e-9));
    }
  }
}

TEST(ImuModel, TemperatureDriftsBiasAndScaleFactorAlongWarmUp) {
  ImuConfig c = perfect_imu();
  c.gyro.bias_temp_coeff_sigma = 1e-3;
  c.accel.scale_factor_temp_coeff_sigma = 1e-4;
  c.temperature = TemperatureProfile{10.0, 30.0, 100.0};
  ImuModel imu(c, RngStream(8));
  const Eigen::Vector3d kb = imu.realisation().gyro.bias_temp_coeff;
  const Eigen::Vector3d ks = imu.realisation().accel.scale_factor_temp_coeff;
  TruthSample t = stationary_truth(0.0);
  for (int k = 0; k <= 20000; ++k) {
    t.t_s = k / c.rate_hz;
    imu.measure(t);
    if (k % 5000 != 0) continue;
    const double rise = 20.0 * (1.0 - std::exp(-t.t_s / 100.0));
    EXPECT_NEAR(imu.last_error().temperature_c, 10.0 + rise, 1e-9) << t.t_s;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(imu.last_error().w_ib_b_error[i], kb[i] * rise, 1e-12);
      EXPECT_NEAR(imu.last_error().f_b_error[i], ks[i] * rise * t.f_b[i], 1e-12);
    }
  }
}

// The temperature reading: the warm-up profile plus its noise, on its LSB, from a stream of
// its own (the inertial outputs do not change with its settings).
TEST(ImuModel, TemperatureReadingFollowsTheProfileOnItsLsb) {
  ImuConfig c = imu_preset("adi-mems");
  c.temperature = TemperatureProfile{-5.0, 30.0, 900.0};
  ImuConfig quiet = c;
  quiet.temperature_sensor = TemperatureSensorSpec{0.0, 0.0};
  ImuModel imu(c, RngStream(9));
  ImuModel exact(quiet, RngStream(9));
  TruthSample t = stationary_truth(0.0);
  double sum = 0.0, sum2 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    t.t_s = k / c.rate_hz;
    const ImuSample a = imu.measure(t);
    const ImuSample b = exact.measure(t);
    ASSERT_EQ(a.w_ib_b, b.w_ib_b) << k;
    ASSERT_EQ(a.f_b, b.f_b) << k;
    EXPECT_EQ(b.temp_c, exact.last_error().temperature_c);
    EXPECT_NEAR(a.temp_c / 0.14, std::round(a.temp_c / 0.14), 1e-9);
    const double e = a.temp_c - imu.last_error().temperature_c;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  // 0.1 degC of noise and a 0.14 degC LSB: sqrt(0.1^2 + 0.14^2 / 12) = 0.108 degC.
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.108 / std::sqrt(static_cast<double>(n)));
  EXPECT_NEAR(sd, std::sqrt(0.01 + 0.14 * 0.14 / 12.0), 0.004);
}

TEST(ImuModel, GyroGSensitivityAddsGTimesSpecificForce) {
  ImuConfig c = perfect_imu();
  c.gyro_g_sensitivity_sigma = 1e-4;
  ImuModel imu(c, RngStream(9));
  TruthSample t = stationary_truth(0.0);
  t.f_b = Eigen::Vector3d(3.0, -1.0, 9.8);
  imu.measure(t);
  const Eigen::Vector3d expected = imu.realisation().gyro_g_sensitivity * t.f_b;
  EXPECT_LT((imu.last_error().w_ib_b_error - expected).cwiseAbs().maxCoeff(), 1e-18);
  EXPECT_EQ(imu.last_error().gyro_bias, expected);
}

TEST(ImuModel, TrueErrorIsMeasuredMinusTruthAndBiasIsTheAdditivePart) {
  ImuConfig c = perfect_imu();
  c.gyro.turn_on_bias_sigma = 1e-3;
  c.gyro.bias_instability = 1e-4;
  c.accel.turn_on_bias_sigma = 1e-2;
  c.accel.rate_random_walk = 1e-4;
  ImuModel imu(c, RngStream(10));
  TruthSample t = stationary_truth(0.0);
  for (int k = 0; k < 3000; ++k) {
    t.t_s = k / c.rate_hz;
    const ImuSample s = imu.measure(t);
    ASSERT_EQ(imu.last_error().w_ib_b_error, s.w_ib_b - t.w_ib_b);
    ASSERT_EQ(imu.last_error().f_b_error, s.f_b - t.f_b);
    ASSERT_LT((imu.last_error().w_ib_b_error - imu.last_error().gyro_bias).cwiseAbs().maxCoeff(), 1e-15);
    ASSERT_LT((imu.last_error().f_b_error - imu.last_error().accel_bias).cwiseAbs().maxCoeff(), 1e-14);
  }
  EXPECT_NE(imu.last_error().gyro_bias, imu.realisation().gyro.turn_on_bias);  // in-run part moved
}

TEST(ImuModel, SameSeedIsIdenticalOtherComponentDiffers) {
  const ImuConfig c = imu_preset("adi-mems");
  ImuModel a(c, RngStream::derive(42, 0, 3, "imu"));
  ImuModel b(c, RngStream::derive(42, 0, 3, "imu"));
  ImuModel d(c, RngStream::derive(42, 0, 4, "imu"));
  int differ = 0;
  for (int k = 0; k < 2000; ++k) {
    const TruthSample t = stationary_truth(k / c.rate_hz);
    const ImuSample sa = a.measure(t);
    const ImuSample sb = b.measure(t);
    const ImuSample sd = d.measure(t);
    ASSERT_EQ(sa.w_ib_b, sb.w_ib_b);
    ASSERT_EQ(sa.f_b, sb.f_b);
    if (sa.w_ib_b != sd.w_ib_b) ++differ;
  }
  EXPECT_GT(differ, 1900);
}

TEST(ImuModel, RejectsSamplesOffTheRate) {
  ImuModel imu(perfect_imu(), RngStream(11));
  imu.measure(stationary_truth(5.0));
  imu.measure(stationary_truth(5.01));
  EXPECT_THROW(imu.measure(stationary_truth(5.03)), DataError);
  TruthSample bad = stationary_truth(5.02);
  bad.f_b[1] = std::nan("");
  EXPECT_THROW(imu.measure(bad), DataError);
}

// ---------------------------------------------------------------------------------------
// Configuration: presets, validation, field table.

TEST(ImuConfig, PresetsValidateAndUnknownNameListsKnown) {
  for (const std::string& name : imu_preset_names()) EXPECT_NO_THROW(validate(imu_preset(name), name));
  try {
    imu_preset("hg9900");
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("hg9900"), std::string::npos);
    for (const std::string& name : imu_preset_names()) EXPECT_NE(m.find(name), std::string::npos) << m;
  }
  // Table 1 of the seed paper, as configured.
  const ImuConfig adi = imu_preset("adi-mems");
  EXPECT_DOUBLE_EQ(adi.gyro.range, 150.0 * units::kDegToRad);
  EXPECT_DOUBLE_EQ(adi.accel.range, 5.0 * units::kStandardGravity);
  EXPECT_DOUBLE_EQ(imu_preset("imu-cpt").gyro.scale_factor_sigma, 1500e-6);
}

TEST(ImuConfig, ValidateNamesTheField) {
  ImuConfig c = imu_preset("hg1700");
  c.accel.scale_factor_sigma = -1e-3;
  try {
    validate(c, "scn.yaml:12");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("accel.scale_factor_sigma"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-0.001"), std::string::npos) << e.what();
    EXPECT_EQ(e.where(), "scn.yaml:12");
  }
  c = imu_preset("hg1700");
  c.gyro.bias_instability_tau_max_s = 1.0;  // below tau_min
  EXPECT_THROW(validate(c, ""), ConfigError);
  c = imu_preset("hg1700");
  c.rate_hz = 0.0;
  EXPECT_THROW(ImuModel(c, RngStream(1)), ConfigError);
}

TEST(ImuConfig, FieldTableRoundTripsEveryField) {
  const std::vector<ImuField>& fields = imu_fields();
  std::set<std::string> keys;
  for (const ImuField& f : fields) EXPECT_TRUE(keys.insert(f.key).second) << "duplicate " << f.key;
  EXPECT_GE(fields.size(), 35u);
  ImuConfig c = imu_preset("adi-mems");
  for (const ImuField& f : fields) {
    // Writing the value read back changes nothing; a new in-range value is read back.
    const double v = get_user_value(f, c);
    set_user_value(f, c, v, "test");
    EXPECT_NEAR(get_user_value(f, c), v, 1e-12 * std::abs(v)) << f.key;
    const double w = std::min(f.max_user, std::max(f.min_user, 0.5 * v + 1.0));
    set_user_value(f, c, w, "test");
    EXPECT_NEAR(get_user_value(f, c), w, 1e-12 * std::abs(w)) << f.key;
    EXPECT_THROW(set_user_value(f, c, f.max_user * 2.0 + 1.0, "test"), ConfigError) << f.key;
    EXPECT_FALSE(f.doc.empty());
  }
  // User units at the boundary.
  ImuConfig d;
  set_user_value(*find_field(fields, "gyro.bias_instability_deg_h"), d, 25.2, "x");
  EXPECT_DOUBLE_EQ(d.gyro.bias_instability, 25.2 * units::kDegPerHour);
  set_user_value(*find_field(fields, "gyro.arw_deg_rt_h"), d, 2.0, "x");
  EXPECT_DOUBLE_EQ(d.gyro.white_noise_density, 2.0 * units::kDegToRad / 60.0);
  set_user_value(*find_field(fields, "accel.bias_instability_mg"), d, 6.0, "x");
  EXPECT_DOUBLE_EQ(d.accel.bias_instability, 6.0 * units::kMilliG);
  EXPECT_EQ(find_field(fields, "gyro.nonsense"), nullptr);
  try {
    set_user_value(*find_field(fields, "accel.scale_factor_ppm"), d, -5.0, "scn.yaml:3:7");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("accel.scale_factor_ppm"), std::string::npos);
    EXPECT_EQ(e.where(), "scn.yaml:3:7");
  }
}

}  // namespace
}  // namespace sumonav::sensors
