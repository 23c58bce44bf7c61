// identify against flights of known drag, lift and gravity (tight CVODES flights with noise),
// and on the real Ball Butler captures (data/real/jugglebot, MIT, see its README).
#include "workflows/identify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include <unistd.h>

#include "dynamics/flight_sensitivity.h"
#include "studies/recorded_flights.h"
#include "studies/study_loader.h"
#include "workflows/cross_validate.h"
#include "tests/workflows/test_studies.h"

namespace throwcam {
namespace identify {
namespace {

namespace fs = std::filesystem;

// A 40 mm, 2.7 g ball: the drag per unit C_d, rho A / 2m.
Study PingPong() {
  return LoadStudyFromString(
             "name: pp\nobject: {radius_m: 0.02, mass_kg: 0.0027, drag_coefficient: 0.4}\n"
             "launch: {speed_m_s: 5, inclination_deg: 30, throws: 1}\n"
             "capture: {fps: 300, frames: 300, catch_plane_y_m: 2.0}\n"
             "sensor: {resolution_px: [752, 480], pixel_pitch_m: 6.0e-6, focal_length_m: 6.0e-3}\n"
             "cameras:\n  - {name: C1, position_m: [-2, -1, 1], look_at_m: [0, 1, 0.5]}\n",
             "pp.yaml")
      .study;
}

RecordedFlight Fly(const Study& study, const Vec3& v0, double c_d, const Vec3& lift, double g,
                   double noise_m, unsigned seed) {
  const double per_cd = study.environment.air_density_kg_m3 * study.object.CrossSectionM2() /
                        (2.0 * study.object.mass_kg);
  LiftingFlight m;
  m.gravity_m_s2 = Vec3(0, 0, -g);
  m.drag_per_m = per_cd * c_d;
  m.lift_per_m = 1.0;
  m.spin_state = lift;
  std::vector<double> t;
  for (int k = 0; k < 180; ++k) t.push_back(k / 300.0);
  CvodeOptions tight;
  tight.relative_tolerance = 1e-11;
  tight.absolute_tolerance = 1e-12;
  const SensitiveTrajectory fl = SensitivityIntegrator(tight).Fly(m, Vec3(0.1, 0.2, 1.0), v0, t, false);
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, noise_m);
  RecordedFlight f;
  f.name = "synthetic " + std::to_string(seed);
  f.seen_from_start = true;
  for (size_t i = 0; i < t.size(); ++i) {
    f.t_s.push_back(5.0 + t[i]);
    f.position_m.push_back(fl.position_m[i] + Vec3(n(rng), n(rng), n(rng)));
    f.sigma_m.push_back(0.0);
  }
  return f;
}

TEST(Identify, RecoversTheDragLiftAndGravityOfKnownFlights) {
  const Study study = PingPong();
  const Vec3 v0(0.3, 4.0, 3.0);
  // Lift across the flight (1/m): about 3 m/s^2 at 5 m/s.
  const Vec3 lift = 0.12 * v0.normalized().cross(Vec3::UnitZ()).normalized();
  std::vector<RecordedFlight> flights;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    flights.push_back(Fly(study, v0, 0.5, lift, 9.6, 0.3e-3, seed));
  }
  const Identification id = IdentifyFlights(study, flights, IdentifyOptions{}, {"test", 0, 0});
  ASSERT_EQ(id.flights.size(), 4u);
  const double per_cd = study.environment.air_density_kg_m3 * study.object.CrossSectionM2() /
                        (2.0 * study.object.mass_kg);
  for (const FlightFit& f : id.flights) {
    SCOPED_TRACE(f.name);
    EXPECT_NEAR(f.drag_coefficient, 0.5, 0.03);
    EXPECT_NEAR(f.gravity_m_s2, 9.6, 0.05);
    EXPECT_NEAR(f.lift_coefficient, lift.norm() / per_cd, 0.03);
    EXPECT_GT(f.spin_axis.dot(lift.normalized()), 0.99);
    EXPECT_LT((f.velocity_m_s - v0).norm(), 0.01);
    // The residual is the noise's: sqrt(3) x 0.3 mm in 3-D.
    EXPECT_NEAR(f.rms_mm, std::sqrt(3.0) * 0.3, 0.1);
    EXPECT_GT(f.parabola_rms_mm, 3 * f.rms_mm);
    EXPECT_EQ(f.kind, "launch");
  }
  EXPECT_NEAR(id.speed_m_s.mean, v0.norm(), 0.01);
  EXPECT_NEAR(id.inclination_deg.mean, RadToDeg(std::atan2(3.0, std::hypot(0.3, 4.0))), 0.1);
  // The fragment loads as the study's launch and object, with its model error field beside it.
  const std::string fragment = IdentifiedStudyYaml(study, id, {"synthetic"});
  ASSERT_NE(fragment.find("model_error: model_error.csv"), std::string::npos) << fragment;
  const fs::path dir = fs::temp_directory_path() / ("throwcam_identified_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "model_error.csv") << ModelErrorCsv(id.model_error);
  std::ofstream(dir / "identified.yaml")
      << fragment + "capture: {fps: 300, frames: 300, catch_plane_y_m: 2.0}\n"
                    "sensor: {resolution_px: [752, 480], pixel_pitch_m: 6.0e-6, "
                    "focal_length_m: 6.0e-3}\n"
                    "cameras:\n  - {name: C1, position_m: [-2, -1, 1], look_at_m: [0, 1, 0.5]}\n";
  const Study again = LoadStudy((dir / "identified.yaml").string()).study;
  fs::remove_all(dir);
  ASSERT_TRUE(again.model_error);
  EXPECT_EQ(again.model_error->at_m.size(), id.model_error.at_m.size());
  EXPECT_LT((again.model_error->At(id.model_error.at_m[7]) - id.model_error.At(id.model_error.at_m[7])).norm(), 1e-6);
  EXPECT_NEAR(again.object.drag_coefficient, 0.5, 0.03);
  EXPECT_NEAR(again.launch.nominal.speed_m_s, v0.norm(), 0.01);
}

// The field is the kernel-weighted mean of the residuals near a point, with a zero residual of
// weight prior_weight: against the closed form at two residuals, and none far from them.
TEST(Identify, TheModelErrorFieldIsTheKernelMeanOfItsResiduals) {
  FlightModelError e;
  EXPECT_EQ(e.At(Vec3(1, 2, 3)), Vec3::Zero());
  e.bandwidth_m = 0.02;
  e.prior_weight = 0.5;
  e.at_m = {Vec3(0, 0, 0), Vec3(0.01, 0, 0)};
  e.residual_m = {Vec3(1e-3, 0, 0), Vec3(0, 2e-3, 0)};
  const Vec3 p(0.004, 0.003, 0.0);
  const double w0 = std::exp(-0.5 * (0.004 * 0.004 + 0.003 * 0.003) / (0.02 * 0.02));
  const double w1 = std::exp(-0.5 * (0.006 * 0.006 + 0.003 * 0.003) / (0.02 * 0.02));
  const Vec3 expected = (w0 * e.residual_m[0] + w1 * e.residual_m[1]) / (0.5 + w0 + w1);
  EXPECT_LT((e.At(p) - expected).norm(), 1e-15);
  EXPECT_EQ(e.At(Vec3(0.2, 0, 0)), Vec3::Zero());  // beyond four bandwidths
}

// Throws through a capture that bends space by 2 mm (a smooth field along the flight): the
// fits' residuals hold it, identify learns it from ten throws, and the physics predictor with it
// predicts two more throws' recorded positions from their first 0.1 s far better than without.
TEST(Identify, LearnsTheCapturesDistortionAndThePredictorsTakeItOff) {
  const Study study = PingPong();
  const auto distortion = [](const Vec3& p) {
    return Vec3(2e-3 * std::sin(p.y() / 0.25), 0.0, 2e-3 * std::cos(p.y() / 0.25));
  };
  std::vector<RecordedFlight> flights;
  for (unsigned k = 0; k < 12; ++k) {
    const Vec3 v0(0.3 + 0.02 * std::sin(k), 4.0 + 0.05 * std::cos(3.0 * k), 3.0 + 0.04 * std::sin(2.0 * k));
    RecordedFlight f = Fly(study, v0, 0.4, Vec3::Zero(), 9.81, 1e-4, 40 + k);
    for (Vec3& p : f.position_m) p += distortion(p);
    flights.push_back(f);
  }
  const std::vector<RecordedFlight> train(flights.begin(), flights.begin() + 10);
  const Identification id = IdentifyFlights(study, train, {}, {"test", 0, 0});
  ASSERT_FALSE(id.model_error.empty());
  EXPECT_GT(id.residual_rms_mm, 0.5);
  EXPECT_LT(id.corrected_rms_mm, 0.4 * id.residual_rms_mm) << id.residual_rms_mm;
  FlightPrior with = IdentifiedFlightPrior(study, id, 300.0, true);
  FlightPrior without = with;
  without.model_error = {};
  PhysicsOptions options;
  options.max_iterations = 50;
  const PhysicsPredictor corrected(with, options), uncorrected(without, options);
  for (size_t k = 10; k < 12; ++k) {
    const RecordedFlight& f = flights[k];
    ObservedTrack o;
    for (size_t i = 0; i <= 30; ++i) {
      o.t_s.push_back(f.t_s[i]);
      o.position_m.push_back(f.position_m[i]);
    }
    const std::vector<double> ahead = {f.t_s[105], f.t_s[150]};
    const PredictedTrack a = corrected.Predict(o, ahead), b = uncorrected.Predict(o, ahead);
    for (size_t j = 0; j < ahead.size(); ++j) {
      const Vec3& truth = f.position_m[j == 0 ? 105 : 150];
      const double err_with = (a.future_m[j] - truth).norm(), err_without = (b.future_m[j] - truth).norm();
      EXPECT_LT(err_with, 0.5 * err_without) << "throw " << k << " at " << ahead[j];
      EXPECT_LT(err_with, 1.5e-3) << "throw " << k << " at " << ahead[j] << ", without " << err_without;
    }
  }
}

TEST(Identify, AlignsTheRecordingWithThrowcamsFrame) {
  const Study study = PingPong();
  // Thrown along -X from (2, 3, 1): aligned, along +Y from the origin.
  RecordedFlight f = Fly(study, Vec3(-4.0, 0.0, 3.0), 0.4, Vec3::Zero(), 9.81, 0.0, 1);
  for (Vec3& p : f.position_m) p += Vec3(1.9, 2.8, 0.0);
  IdentifyOptions options;
  options.align = true;
  options.lift = false;
  const Identification id = IdentifyFlights(study, {f}, options, {"test", 0, 0});
  EXPECT_NEAR(id.yaw_deg, -90.0, 1e-6);
  EXPECT_NEAR(id.azimuth_deg.mean, 0.0, 0.01);
  EXPECT_LT(id.flights[0].position_m.norm(), 1e-6);
  EXPECT_NEAR(id.gravity_m_s2.mean, 9.81, 1e-3);
}

TEST(Identify, FitsTheBallButlerThrowsToTheirNoise) {
  const fs::path data = fs::path(THROWCAM_SOURCE_DIR) / "data/real/jugglebot/ballbutler";
  Study study = PingPong();
  std::vector<RecordedFlight> flights;
  for (const char* session : {"session4.json", "session7.json", "session8.json", "session3_timing.json"}) {
    for (const RecordedTrack& t : ReadRecording(data / session)) {
      for (RecordedFlight& f : SplitFlights(t)) {
        if (!f.after_impact && f.t_s.back() - f.t_s.front() >= 0.3) flights.push_back(std::move(f));
      }
    }
  }
  IdentifyOptions options;
  options.align = true;
  const Identification id = IdentifyFlights(study, flights, options, {"ballbutler", 0, 0});
  EXPECT_GE(id.launches, 70);
  // The data's README: 80 launcher throws, a capture whose free parabola implies 9.5-9.7.
  EXPECT_LE(id.rms_mm.median, 2.5);
  EXPECT_LE(id.rms_mm.max, 5.0);
  EXPECT_GT(id.gravity_m_s2.median, 9.5);
  EXPECT_LT(id.gravity_m_s2.median, 9.81);
  EXPECT_LT(id.rms_mm.median, 0.5 * id.parabola_rms_mm.median);
}

}  // namespace
}  // namespace identify
}  // namespace throwcam
