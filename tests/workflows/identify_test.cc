// identify against flights of known drag, lift and gravity (tight CVODES flights with noise),
// and on the real Ball Butler captures (data/real/jugglebot, MIT, see its README).
#include "workflows/identify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dynamics/flight_sensitivity.h"
#include "studies/study_loader.h"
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
  // The fragment loads as the study's launch and object.
  const std::string fragment = IdentifiedStudyYaml(study, id, {"synthetic"});
  const Study again = LoadStudyFromString(
      fragment + "capture: {fps: 300, frames: 300, catch_plane_y_m: 2.0}\n"
                 "sensor: {resolution_px: [752, 480], pixel_pitch_m: 6.0e-6, "
                 "focal_length_m: 6.0e-3}\n"
                 "cameras:\n  - {name: C1, position_m: [-2, -1, 1], look_at_m: [0, 1, 0.5]}\n",
      "identified.yaml")
                          .study;
  EXPECT_NEAR(again.object.drag_coefficient, 0.5, 0.03);
  EXPECT_NEAR(again.launch.nominal.speed_m_s, v0.norm(), 0.01);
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
