// Noise calibration: the binning recovers a known Gaussian, and a calibration of the paper's
// scene measures the refined detector's small errors.
#include "workflows/calibrate_noise.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"
#include "tests/workflows/test_studies.h"

namespace throwcam {
namespace {

TEST(CalibrateNoise, BinsRecoverTheSigmaAndBiasTheSamplesWereDrawnWith) {
  Rng rng(11, 0);
  std::vector<NoiseSample> samples;
  for (int i = 0; i < 20000; ++i) {
    NoiseSample s;
    s.true_radius_px = rng.Uniform(8.5, 11.5);  // one bin: 8-12 px
    s.found = i % 10 != 0;
    s.center_error_px = Vec2(0.02 * rng.Normal(), 0.02 * rng.Normal());
    s.radius_error_px = -0.01 + 0.005 * rng.Normal();
    samples.push_back(s);
  }
  const std::vector<NoiseBin> bins = BinNoiseSamples(samples);
  ASSERT_EQ(bins.size(), 1u);
  EXPECT_NEAR(bins[0].sigma_center_px, 0.02, 0.02 * 0.02);
  EXPECT_NEAR(bins[0].rms_center_px, 0.02, 0.02 * 0.02);
  EXPECT_NEAR(bins[0].sigma_radius_px, 0.005, 0.005 * 0.03);
  EXPECT_NEAR(bins[0].bias_radius_px, -0.01, 3 * 0.005 / std::sqrt(18000.0));
  EXPECT_EQ(bins[0].samples, 20000);
  EXPECT_EQ(bins[0].detected, 18000);
  EXPECT_GT(bins[0].radius_px, 8.5);
  EXPECT_LT(bins[0].radius_px, 11.5);
}

// Samples drawn as a fisheye's detector measures: twice the table's sigma 45-55 degrees off the
// axis, three times 55-65, and beyond 65 degrees a third of the balls missed; nothing under
// 2.5 px found. The fit gives the factors, trusts the field out to 65 degrees, and finds the
// smallest radius; the radius table comes from the axis's samples alone.
TEST(CalibrateNoise, FitsTheOffAxisFactorsTheTrustedFieldAndTheSmallestRadius) {
  Rng rng(12, 0);
  std::vector<NoiseSample> samples;
  auto factor = [](double deg) { return deg < 45 ? 1.0 : deg < 55 ? 2.0 : 3.0; };
  for (int i = 0; i < 40000; ++i) {
    NoiseSample s;
    s.true_radius_px = 1.5 * std::pow(8.0, rng.Uniform(0, 1));  // 1.5-12 px
    s.off_axis_deg = rng.Uniform(0, 80);
    s.contrast_dn = 0;  // no contrast scaling
    s.found = s.true_radius_px >= 2.5 && (s.off_axis_deg < 65 || rng.Uniform(0, 1) < 0.67);
    const double sigma = 0.01 * factor(s.off_axis_deg);
    s.center_error_px = Vec2(sigma * rng.Normal(), sigma * rng.Normal());
    s.radius_error_px = 0.5 * sigma * rng.Normal();
    samples.push_back(s);
  }
  const NoiseCalibration c = FitNoiseCalibration(PaperScene(1), samples);
  EXPECT_NO_THROW(c.fitted.Validate());
  for (double sigma : c.fitted.sigma_center_px) EXPECT_NEAR(sigma, 0.01, 0.001);
  for (double sigma : c.fitted.sigma_radius_px) EXPECT_NEAR(sigma, 0.005, 0.0005);
  EXPECT_EQ(c.fitted.max_off_axis_deg, 65.0);
  EXPECT_EQ(c.fitted.min_radius_px, 2.5);
  ASSERT_EQ(c.fitted.off_axis_deg, (std::vector<double>{45, 50, 55, 60, 65}));
  const std::vector<double> expected = {1, 2, 2, 3, 3};
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(c.fitted.off_axis_factor[i], expected[i], 0.05 * expected[i]) << i;
  }
  // Within the trusted field every ball large enough was found.
  ASSERT_FALSE(c.fitted.detection_probability.empty());
  EXPECT_EQ(c.fitted.detection_probability.back(), 1.0);
}

TEST(CalibrateNoise, ThePapersSceneGivesSubHundredthPixelSigmas) {
  CalibrateNoiseOptions options;
  options.samples = 300;
  const NoiseCalibration c = CalibrateNoise(PaperScene(1), options);
  ASSERT_FALSE(c.bins.empty());
  int detected = 0;
  for (const NoiseSample& s : c.samples) detected += s.found;
  EXPECT_GT(detected, 250);
  for (const NoiseBin& b : c.bins) {
    EXPECT_LT(b.sigma_center_px, 0.02) << b.radius_px;
    EXPECT_LT(b.sigma_radius_px, 0.02) << b.radius_px;
  }
  EXPECT_EQ(c.fitted.radius_px.size(), c.bins.size());
  EXPECT_NO_THROW(c.fitted.Validate());
}

}  // namespace
}  // namespace throwcam
