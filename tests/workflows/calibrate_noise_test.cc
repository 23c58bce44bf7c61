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
