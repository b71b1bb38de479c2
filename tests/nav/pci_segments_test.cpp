// Records made of segments (Record::scored): each segment led by R unscored rows of its own
// history, as the LC KF-PCI's pseudo-outage targets are built.

#include <gtest/gtest.h>

#include <cmath>

#include "pci_test_support.hpp"
#include "sumonav/core/errors.hpp"
#include "sumonav/nav/pci/pci_fit.hpp"
#include "sumonav/nav/pci/pci_json.hpp"

namespace sumonav::pci {
namespace {

using test::make_record;
using test::validation_nmse;

using test::single_cascade;

FitConfig config() {
  FitConfig c;
  c.max_lag = 12;
  c.degree = 3;
  c.seed = 3;
  return c;
}

// `count` independent runs of the system, each `length` rows long and simulated from rest,
// concatenated; with `masked`, each run's first R rows are unscored.
Record segments(int count, Eigen::Index length, int max_lag, bool masked, RngStream& rng) {
  Record out;
  out.x.resize(count * length, 1);
  out.y.resize(count * length);
  for (int k = 0; k < count; ++k) {
    const Record one = make_record(single_cascade(), length, 1, InputKind::white_gaussian, rng);
    out.x.block(k * length, 0, length, 1) = one.x;
    out.y.segment(k * length, length) = one.y;
    for (Eigen::Index n = 0; n < length; ++n) out.scored.push_back(!masked || n >= max_lag);
  }
  out.input_names = {"x0"};
  return out;
}

TEST(PciSegments, AllRowsScoredIsTheUnmaskedFitBitForBit) {
  RngStream rng(31);
  Record r = make_record(single_cascade(), 1500, 1, InputKind::white_gaussian, rng);
  const std::string plain = model_to_json(fit(r, config()).model);
  r.scored.assign(static_cast<std::size_t>(r.x.rows()), true);
  EXPECT_EQ(model_to_json(fit(r, config()).model), plain);
  r.scored[0] = false;  // rows before R are never scored anyway
  EXPECT_EQ(model_to_json(fit(r, config()).model), plain);
}

// Short segments: a third of the rows of an unmasked record see the previous run's tail as
// their history, which the system never saw. Masked, the fit identifies the system.
TEST(PciSegments, MaskedSegmentsIdentifyTheSystemUnmaskedOnesDoNot) {
  const FitConfig c = config();
  RngStream rng_a(32);
  RngStream rng_b(32);
  RngStream val_rng(33);
  const Record masked = segments(400, 30, c.max_lag, true, rng_a);
  const Record unmasked = segments(400, 30, c.max_lag, false, rng_b);
  const Record val = make_record(single_cascade(), 4000, 1, InputKind::white_gaussian, val_rng);
  const FitResult fm = fit(masked, c);
  const FitResult fu = fit(unmasked, c);
  const double e_masked = validation_nmse(fm.model, val);
  const double e_unmasked = validation_nmse(fu.model, val);
  RecordProperty("nmse_masked", std::to_string(e_masked));
  RecordProperty("nmse_unmasked", std::to_string(e_unmasked));
  EXPECT_EQ(fm.report.samples_used, 400 * (30 - c.max_lag));
  EXPECT_LT(e_masked, 1e-3);
  EXPECT_GT(e_unmasked, 4.0 * e_masked);
}

TEST(PciSegments, UnscoredOutputsAreNotRead) {
  RngStream rng(34);
  Record r = segments(20, 60, config().max_lag, true, rng);
  const std::string a = model_to_json(fit(r, config()).model);
  for (std::size_t n = 0; n < r.scored.size(); ++n) {
    if (!r.scored[n]) r.y[static_cast<Eigen::Index>(n)] = std::nan("");
  }
  EXPECT_EQ(model_to_json(fit(r, config()).model), a);
}

TEST(PciSegments, MalformedMasksAreRefused) {
  RngStream rng(35);
  Record r = make_record(single_cascade(), 200, 1, InputKind::white_gaussian, rng);
  r.scored.assign(10, true);
  EXPECT_THROW(fit(r, config()), DataError);
  r.scored.assign(200, false);
  r.scored[150] = true;
  EXPECT_THROW(fit(r, config()), DataError);  // one scored row
  r.scored[151] = true;
  r.scored[152] = true;
  FitConfig c = config();
  c.degree = 3;
  EXPECT_THROW(fit(r, c), DataError);  // D = 3 > 3 scored rows - 1
}

}  // namespace
}  // namespace sumonav::pci
