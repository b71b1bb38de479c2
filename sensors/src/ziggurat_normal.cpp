#include "sumonav/sensors/ziggurat_normal.hpp"

#include <array>
#include <cmath>
#include <limits>

namespace sumonav::sensors {
namespace {

constexpr int kLayers = 128;
constexpr double kR = 3.442619855899;       // start of the tail (Doornik 2005, C = 128)
constexpr double kV = 9.91256303526217e-3;  // area of each layer

detail::ZigguratTables build_tables() {
  detail::ZigguratTables z{};
  double f = portable_exp(-0.5 * kR * kR);
  z.x[0] = kV / f;
  z.x[1] = kR;
  z.x[kLayers] = 0.0;
  for (std::size_t i = 2; i < static_cast<std::size_t>(kLayers); ++i) {
    z.x[i] = std::sqrt(-2.0 * portable_log(kV / z.x[i - 1] + f));
    f = portable_exp(-0.5 * z.x[i] * z.x[i]);
  }
  for (std::size_t i = 0; i < static_cast<std::size_t>(kLayers); ++i) z.ratio[i] = z.x[i + 1] / z.x[i];
  for (std::size_t i = 0; i <= static_cast<std::size_t>(kLayers); ++i) z.f[i] = portable_exp(-0.5 * z.x[i] * z.x[i]);
  return z;
}

// Uniform in (0, 1]: never 0, so its logarithm is finite.
double uniform_open0(RngStream& rng) noexcept { return (static_cast<double>(rng.next_u64() >> 11) + 1.0) * 0x1.0p-53; }

// Marsaglia's tail beyond kR.
double tail(RngStream& rng, bool negative) noexcept {
  double x = 0.0;
  double y = 0.0;
  do {
    x = portable_log(uniform_open0(rng)) / kR;
    y = portable_log(uniform_open0(rng));
  } while (-2.0 * y < x * x);
  return negative ? x - kR : kR - x;
}

}  // namespace

double portable_exp(double x) noexcept {
  if (std::isnan(x)) return x;
  if (x < -745.2) return 0.0;
  if (x > 709.8) return std::numeric_limits<double>::infinity();
  // x = k ln2 + r, |r| <= ln2 / 2, with ln2 split so that k * kLn2Hi is exact.
  constexpr double kLn2Hi = 6.93147180369123816490e-01;
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  constexpr double kInvLn2 = 1.44269504088896338700e+00;
  const double k = std::nearbyint(x * kInvLn2);
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  // Taylor series to r^16 / 16!: below 1e-19 relative for |r| <= 0.35.
  double p = 1.0;
  for (int n = 16; n >= 1; --n) p = 1.0 + p * r / static_cast<double>(n);
  return std::ldexp(p, static_cast<int>(k));
}

namespace detail {

const ZigguratTables kZiggurat = build_tables();

double ziggurat_slow(RngStream& rng, std::uint64_t bits) noexcept {
  for (;;) {
    const std::size_t i = static_cast<std::size_t>(bits & 0x7F);
    const double u = 2.0 * (static_cast<double>(bits >> 11) * 0x1.0p-53) - 1.0;
    if (std::abs(u) < kZiggurat.ratio[i]) return u * kZiggurat.x[i];
    if (i == 0) return tail(rng, u < 0.0);
    // In the wedge: accept under the density, f(x_{i+1}) + U (f(x_i) - f(x_{i+1})) < f(x),
    // with the edges' densities from the table (one exponential per wedge test).
    const double x = u * kZiggurat.x[i];
    const double f0 = kZiggurat.f[i];
    const double f1 = kZiggurat.f[i + 1];
    if (f1 + rng.uniform() * (f0 - f1) < portable_exp(-0.5 * x * x)) return x;
    bits = rng.next_u64();
  }
}

}  // namespace detail

}  // namespace sumonav::sensors
