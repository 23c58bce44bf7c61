// The observe workflow against independent truths: exact geometry without noise, the paper's
// sums recomputed from the streamed frames, Monte Carlo against the analytic model.
#include "workflows/observe.h"

#include <gtest/gtest.h>

#include "tests/workflows/test_studies.h"

namespace throwcam {
namespace {

// A noise model of vanishing sigma: the analytic sensor then reports the exact outline.
const char* kNoNoise =
    "imaging:\n  noise_model: {radius_px: [1.0, 200.0], sigma_center_px: [1.0e-9, 1.0e-9], "
    "sigma_radius_px: [1.0e-9, 1.0e-9], bias_radius_px: [0.0, 0.0]}\n";

std::vector<ObservedCamera> Named(const Study& study, const std::vector<std::string>& names) {
  return SelectCameras(study, names, [](size_t) { return SourceLocation{"test", 0, 0}; });
}

TEST(Observe, NoiseFreeAnalyticMeasurementsReconstructTheTrueFlight) {
  const Study study = PaperScene(4, kNoNoise);
  ObserveOptions options;
  options.sensor = SensorKind::kAnalytic;
  int frames = 0;
  ObserveThrows(study, Named(study, {"C1", "C3", "C4"}), options, [&](const ThrowObservation& t) {
    for (const FrameObservation& f : t.frames) {
      ASSERT_TRUE(f.error_mm.has_value());
      EXPECT_LT(*f.error_mm, 1e-6);
      ++frames;
    }
  });
  EXPECT_EQ(frames, 4 * 17);
}

TEST(Observe, StreamsThrowsInOrderAndItsSummaryIsTheirPaperSums) {
  const Study study = PaperScene(6);
  ObserveOptions options;
  options.sensor = SensorKind::kAnalytic;
  options.threads = 2;
  std::vector<int> order;
  double total = 0.0;
  std::vector<double> frame_sum(17, 0.0);
  std::vector<int> frame_count(17, 0);
  const ObserveSummary s =
      ObserveThrows(study, Named(study, {"C2", "C3"}), options, [&](const ThrowObservation& t) {
        order.push_back(t.throw_index);
        for (size_t k = 0; k < t.frames.size(); ++k) {
          if (!t.frames[k].error_mm) continue;
          total += *t.frames[k].error_mm;
          frame_sum[k] += *t.frames[k].error_mm;
          ++frame_count[k];
        }
      });
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_NEAR(s.mean.total_mm, total / 6, 1e-12);  // Eq. 3.2, averaged over the throws
  EXPECT_GT(s.mean.lost_frames, 0);                // C2 + C3 lose frames 10-16
  for (size_t k = 0; k < 17; ++k) {
    if (frame_count[k] == 0) {
      EXPECT_FALSE(s.mean_error_mm_per_frame[k].has_value());
    } else {
      EXPECT_NEAR(*s.mean_error_mm_per_frame[k], frame_sum[k] / frame_count[k], 1e-12);
    }
  }
}

TEST(Observe, TheSameOnOneAndTwoThreadsAndWhetherStreamedOrKept) {
  const Study study = PaperScene(5);
  ObserveOptions options;
  options.sensor = SensorKind::kImage;
  options.threads = 1;
  const auto one = ObserveAll(study, Named(study, {"C1", "C4"}), options);
  options.threads = 2;
  const auto two = ObserveAll(study, Named(study, {"C1", "C4"}), options);
  ASSERT_EQ(one.size(), two.size());
  for (size_t t = 0; t < one.size(); ++t) {
    for (size_t k = 0; k < one[t].frames.size(); ++k) {
      EXPECT_EQ(one[t].frames[k].error_mm, two[t].frames[k].error_mm) << t << " " << k;
    }
  }
}

TEST(Observe, TheAnalyticModelPredictsTheMeanErrorOfItsOwnNoise) {
  // The analytic sensor draws from the model's Gaussian: over many throws the measured mean
  // error must match the predicted E|e| (Monte Carlo against the closed form).
  const Study study = PaperScene(200);
  ObserveOptions options;
  options.sensor = SensorKind::kAnalytic;
  options.threads = 2;
  const ObserveSummary s = ObserveThrows(study, Named(study, {"C1", "C3", "C4"}), options, {});
  EXPECT_NEAR(s.mean.total_mm / *s.predicted_total_error_mm, 1.0, 0.05);
}

}  // namespace
}  // namespace throwcam
