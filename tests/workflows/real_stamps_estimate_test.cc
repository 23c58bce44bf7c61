// The online estimator on raw detections with a real capture's stamps: each camera's exposure
// 2 ms apart from the others', the frames' trigger jittered by up to 30 % of the period and a
// fifth of them dropped. It gives the catch point and time of the same flight on a regular
// clock within their sigma; the same detections taken at their frame numbers' times do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "dynamics/flight_model.h"
#include "dynamics/flight_sensitivity.h"
#include "imaging/image_pipeline.h"
#include "imaging/sphere_model.h"
#include "tests/workflows/test_studies.h"
#include "workflows/track.h"

namespace throwcam {
namespace real_stamps_estimate {
namespace {

struct Recording {
  DetectionsFile file;
  Vec3 catch_m;
  double catch_t_s = 0.0;
};

// The study's nominal throw seen by its cameras. `real`: camera c exposes at the frame's
// trigger + offsets[c], the trigger jitters within +-30 % of the period, frames 3, 8 and 13
// are dropped; otherwise every frame at k / fps. Centres and radii get the noise of the
// study's detector model.
Recording Record(const Study& study, bool real, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::vector<Camera> cameras = study.MakeCameras();
  const double offsets[] = {0.0, 0.002, -0.002, 0.001};
  const double period = 1.0 / study.capture.fps;
  const int frames = study.capture.frames - 1;  // all before the plane
  std::vector<long long> numbers;
  std::vector<std::vector<double>> stamps;
  std::vector<double> times;
  for (int k = 0; k < frames; ++k) {
    if (real && k % 5 == 3) continue;
    const double trigger = k * period + (real && k > 0 ? jitter(rng) * period : 0.0);
    numbers.push_back(k);
    stamps.emplace_back();
    for (size_t c = 0; c < cameras.size(); ++c) {
      stamps.back().push_back(trigger + (real ? offsets[c % 4] : 0.0) + 0.01);
      times.push_back(stamps.back().back());
    }
  }
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  const Vec3 v0 = study.launch.nominal.speed_m_s *
                  Vec3(0, std::cos(DegToRad(study.launch.nominal.inclination_deg)),
                       std::sin(DegToRad(study.launch.nominal.inclination_deg)));
  LiftingFlight model;
  model.gravity_m_s2 = Vec3(0, 0, -study.environment.gravity_m_s2);
  model.drag_per_m = FlightModel::Make(study.object, study.environment, Vec3::Zero()).drag_per_m;
  CvodeOptions tight;
  tight.relative_tolerance = 1e-11;
  tight.absolute_tolerance = 1e-12;
  SensitivityIntegrator integrator(tight);
  // The flight starts 10 ms before the first frame's stamp.
  const SensitiveTrajectory flight = integrator.Fly(model, study.launch.nominal.position_m, v0, sorted,
                                                    false, study.capture.catch_plane_y_m);
  auto at = [&](double t) {
    const size_t i = static_cast<size_t>(std::lower_bound(sorted.begin(), sorted.end(), t) -
                                         sorted.begin());
    return flight.position_m[i];
  };
  Recording r;
  for (const CameraSpec& c : study.cameras) r.file.cameras.push_back(c.name);
  r.file.frames = numbers;
  for (size_t f = 0; f < numbers.size(); ++f) {
    r.file.detections.emplace_back();
    for (size_t c = 0; c < cameras.size(); ++c) {
      Detection d;
      const auto seen = PredictSphere(cameras[c], at(stamps[f][c]), study.object.radius_m);
      if (seen) {
        d.status = DetectionStatus::kFound;
        d.center_px = seen->center_px;
        d.radius_px = seen->radius_px;
        // The noise the study's model gives the detector at this size.
        const Measurement m = MeasurementFromDetection(static_cast<int>(c), d,
                                                       study.imaging.noise_model,
                                                       cameras[c].intrinsics);
        d.center_px += m.sigma_center_px * Vec2(noise(rng), noise(rng));
        d.radius_px += m.sigma_radius_px * noise(rng);
      }
      r.file.detections.back().push_back(d);
    }
  }
  if (real) r.file.t_s = stamps;
  r.catch_m = flight.catch_event->position_m;
  r.catch_t_s = flight.catch_event->t_s;
  return r;
}

void ExpectTheCatchWithinSigma(const Study& study) {
  for (unsigned seed : {1u, 2u}) {
    SCOPED_TRACE(seed);
    const Recording regular = Record(study, false, seed);
    const Recording real = Record(study, true, seed);
    ASSERT_EQ(real.file.frames.size(), 13u);
    // Regular: frame k at k / fps, which is 10 ms after the flight's start.
    const DetectionsEstimate on_regular = EstimateFromDetections(study, regular.file);
    const DetectionsEstimate on_real = EstimateFromDetections(study, real.file);
    DetectionsFile unstamped = real.file;
    unstamped.t_s.clear();
    const DetectionsEstimate on_unstamped = EstimateFromDetections(study, unstamped);
    const CatchEstimate& a = *on_regular.online.back().estimate;
    const CatchEstimate& b = *on_real.online.back().estimate;
    const CatchEstimate& c = *on_unstamped.online.back().estimate;
    ASSERT_TRUE(a.catch_m.has_value());
    ASSERT_TRUE(b.catch_m.has_value()) << b.frames_used;

    const double sx = std::sqrt(b.catch_covariance_m2(0, 0)), sz = std::sqrt(b.catch_covariance_m2(2, 2));
    const double st = std::sqrt(b.catch_t_variance_s2);
    EXPECT_LT(std::abs(b.catch_m->x() - real.catch_m.x()), 3 * sx);
    EXPECT_LT(std::abs(b.catch_m->z() - real.catch_m.z()), 3 * sz);
    EXPECT_LT(std::abs(b.catch_t_s - real.catch_t_s), 3 * st);
    // The regular clock's frame k is at k / fps, 10 ms after the start: its catch time is
    // 10 ms early on the flight's clock.
    EXPECT_LT(std::abs(a.catch_t_s + 0.01 - regular.catch_t_s), 3 * std::sqrt(a.catch_t_variance_s2));
    EXPECT_LT((*a.catch_m - regular.catch_m).norm(), 3 * std::hypot(sx, sz));
    // Without the stamps the catch time is off by several sigma, or the filter, its gate
    // refusing the frames, has none.
    EXPECT_TRUE(!c.catch_m || std::abs(c.catch_t_s + 0.01 - real.catch_t_s) > 3 * st)
        << c.catch_t_s + 0.01 - real.catch_t_s << " s off, sigma " << st;
    EXPECT_EQ(b.frames_used, 13);
  }
}

TEST(RealStamps, TheEstimatorTakesEachCamerasStampUnderTheRigsBudget) {
  ExpectTheCatchWithinSigma(LoadStudyFromString(PaperSceneText(1, true), "scene.yaml").study);
}

TEST(RealStamps, TheEstimatorTakesEachCamerasStampOnTheExactRig) {
  ExpectTheCatchWithinSigma(PaperScene(1));
}

}  // namespace
}  // namespace real_stamps_estimate
}  // namespace throwcam
