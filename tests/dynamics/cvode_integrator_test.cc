#include "dynamics/cvode_integrator.h"
#include "dynamics/erk_integrator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "core/random.h"

namespace throwcam {
namespace {

// Independent reference: classic RK4 with a tiny fixed step that lands on every frame time.
std::vector<Vec3> ReferenceFrames(const FlightModel& model, Vec3 p, Vec3 v, double fps, int frames,
                                  int substeps = 4000) {
  const double h = 1.0 / fps / substeps;
  std::vector<Vec3> out{p};
  for (int k = 1; k < frames; ++k) {
    for (int s = 0; s < substeps; ++s) {
      const Vec3 k1p = v;
      const Vec3 k1v = model.Acceleration(v);
      const Vec3 k2p = v + 0.5 * h * k1v;
      const Vec3 k2v = model.Acceleration(v + 0.5 * h * k1v);
      const Vec3 k3p = v + 0.5 * h * k2v;
      const Vec3 k3v = model.Acceleration(v + 0.5 * h * k2v);
      const Vec3 k4p = v + h * k3v;
      const Vec3 k4v = model.Acceleration(v + h * k3v);
      p += h / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p);
      v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    out.push_back(p);
  }
  return out;
}

CaptureOptions FarPlane(double fps, int frames) {
  CaptureOptions c;
  c.fps = fps;
  c.frames = frames;
  c.catch_plane_y_m = 1e3;
  return c;
}

TEST(CvodeIntegrator, MatchesReferenceIntegrationWithin1umAcrossBallsAndLaunches) {
  Rng rng(20261212, 1);
  CvodeIntegrator integrator;
  for (int trial = 0; trial < 12; ++trial) {
    ObjectProperties ball;
    ball.radius_m = rng.Uniform(0.015, 0.06);
    ball.mass_kg = rng.Uniform(0.02, 0.3);
    ball.drag_coefficient = rng.Uniform(0.2, 0.6);
    ball.lift_coefficient = rng.Uniform(0.0, 0.3);
    Environment air;
    Launch launch;
    launch.speed_m_s = rng.Uniform(5.0, 16.0);
    launch.azimuth_deg = rng.Uniform(-20.0, 20.0);
    launch.inclination_deg = rng.Uniform(-5.0, 40.0);
    launch.spin_rad_s = Vec3(rng.Symmetric(200), rng.Symmetric(200), rng.Symmetric(200));
    const FlightModel model = FlightModel::Make(ball, air, launch.spin_rad_s);
    const CaptureOptions capture = FarPlane(60.0, 20);
    const Trajectory t = integrator.Fly(model, launch.position_m, launch.VelocityMS(), capture);
    const std::vector<Vec3> ref =
        ReferenceFrames(model, launch.position_m, launch.VelocityMS(), capture.fps, 20);
    ASSERT_EQ(t.frames(), 20);
    for (int k = 0; k < 20; ++k) {
      EXPECT_LT((t.position_m[k] - ref[k]).norm(), 1e-6) << "trial " << trial << " frame " << k;
      EXPECT_DOUBLE_EQ(t.t_s[k], k / 60.0);
    }
  }
}

// ARKODE's explicit pairs fly the same flights: within 1 um of the reference at every frame,
// and the catch plane where CVODE finds it.
TEST(ErkIntegrator, MatchesReferenceIntegrationAndCvodesCatchPoint) {
  Rng rng(20261217, 2);
  for (ErkMethod method : {ErkMethod::kDormandPrince45, ErkMethod::kVerner56, ErkMethod::kFehlberg78}) {
    ErkOptions options;
    options.method = method;
    ErkIntegrator erk(options);
    CvodeIntegrator cvode;
    for (int trial = 0; trial < 6; ++trial) {
      ObjectProperties ball;
      ball.radius_m = rng.Uniform(0.015, 0.06);
      ball.mass_kg = rng.Uniform(0.02, 0.3);
      ball.drag_coefficient = rng.Uniform(0.2, 0.6);
      ball.lift_coefficient = rng.Uniform(0.0, 0.3);
      Launch launch;
      launch.speed_m_s = rng.Uniform(5.0, 16.0);
      launch.azimuth_deg = rng.Uniform(-20.0, 20.0);
      launch.inclination_deg = rng.Uniform(-5.0, 40.0);
      launch.spin_rad_s = Vec3(rng.Symmetric(200), rng.Symmetric(200), rng.Symmetric(200));
      const FlightModel model = FlightModel::Make(ball, Environment{}, launch.spin_rad_s);
      const CaptureOptions far = FarPlane(60.0, 20);
      const Trajectory t = erk.Fly(model, launch.position_m, launch.VelocityMS(), far);
      const std::vector<Vec3> ref =
          ReferenceFrames(model, launch.position_m, launch.VelocityMS(), far.fps, 20);
      ASSERT_EQ(t.frames(), 20);
      for (int k = 0; k < 20; ++k) {
        EXPECT_LT((t.position_m[k] - ref[k]).norm(), 1e-6) << trial << " frame " << k;
        EXPECT_DOUBLE_EQ(t.t_s[k], k / 60.0);
      }
      CaptureOptions capture;
      capture.catch_plane_y_m = 2.0;
      const Trajectory a = erk.Fly(model, launch.position_m, launch.VelocityMS(), capture);
      const Trajectory b = cvode.Fly(model, launch.position_m, launch.VelocityMS(), capture);
      ASSERT_EQ(a.catch_event.has_value(), b.catch_event.has_value()) << trial;
      EXPECT_EQ(a.frames(), b.frames()) << trial;
      if (a.catch_event) {
        EXPECT_LT((a.catch_event->position_m - b.catch_event->position_m).norm(), 1e-6) << trial;
        EXPECT_NEAR(a.catch_event->t_s, b.catch_event->t_s, 1e-8) << trial;
      }
    }
  }
}

// The default tolerances (1e-9) keep errors at the nanometre level: closed forms are checked
// to 10 nm, three orders below the millimetre the planner works in.
TEST(CvodeIntegrator, DragFreeFlightIsAParabola) {
  ObjectProperties ball;
  ball.drag_coefficient = 0.0;
  Environment air;
  Launch launch;
  launch.position_m = Vec3(0.1, -0.2, 1.0);
  launch.speed_m_s = 9.0;
  launch.azimuth_deg = 12.0;
  launch.inclination_deg = 30.0;
  CvodeIntegrator integrator;
  const FlightModel model = FlightModel::Make(ball, air, Vec3::Zero());
  const CaptureOptions capture = FarPlane(100.0, 60);
  const Trajectory t = integrator.Fly(model, launch.position_m, launch.VelocityMS(), capture);
  const Vec3 g(0, 0, -air.gravity_m_s2);
  for (int k = 0; k < t.frames(); ++k) {
    const double s = t.t_s[k];
    const Vec3 expected = launch.position_m + launch.VelocityMS() * s + 0.5 * g * s * s;
    EXPECT_LT((t.position_m[k] - expected).norm(), 1e-8) << "frame " << k;
    EXPECT_LT((t.velocity_m_s[k] - (launch.VelocityMS() + g * s)).norm(), 1e-8);
  }
}

TEST(CvodeIntegrator, OneDimensionalQuadraticDragHasTheLogSolution) {
  ObjectProperties ball;
  Environment air;
  air.gravity_m_s2 = 0.0;
  const FlightModel model = FlightModel::Make(ball, air, Vec3::Zero());
  const double k = model.drag_per_m;
  const double v0 = 11.0;
  CvodeIntegrator integrator;
  const Trajectory t = integrator.Fly(model, Vec3::Zero(), Vec3(0, v0, 0), FarPlane(60.0, 30));
  for (int i = 0; i < t.frames(); ++i) {
    const double s = t.t_s[i];
    EXPECT_NEAR(t.position_m[i].y(), std::log(1.0 + k * v0 * s) / k, 1e-8);
    EXPECT_NEAR(t.velocity_m_s[i].y(), v0 / (1.0 + k * v0 * s), 1e-8);
    EXPECT_EQ(t.position_m[i].x(), 0.0);
    EXPECT_EQ(t.position_m[i].z(), 0.0);
  }
}

TEST(CvodeIntegrator, CatchPlaneCrossingTimeMatchesClosedForms) {
  CvodeIntegrator integrator;
  {  // Drag-free: y = v_y t.
    ObjectProperties ball;
    ball.drag_coefficient = 0.0;
    Launch launch;
    const FlightModel model = FlightModel::Make(ball, Environment{}, Vec3::Zero());
    CaptureOptions capture;
    const Trajectory t = integrator.Fly(model, Vec3::Zero(), launch.VelocityMS(), capture);
    ASSERT_TRUE(t.catch_event.has_value());
    EXPECT_NEAR(t.catch_event->t_s, capture.catch_plane_y_m / launch.VelocityMS().y(), 1e-9);
    EXPECT_NEAR(t.catch_event->position_m.y(), capture.catch_plane_y_m, 1e-9);
  }
  {  // 1-D drag: y(t) = ln(1 + k v0 t) / k  =>  t = (exp(k y) - 1) / (k v0).
    Environment air;
    air.gravity_m_s2 = 0.0;
    const FlightModel model = FlightModel::Make(ObjectProperties{}, air, Vec3::Zero());
    const double k = model.drag_per_m;
    const double v0 = 11.0;
    CaptureOptions capture;
    const Trajectory t = integrator.Fly(model, Vec3::Zero(), Vec3(0, v0, 0), capture);
    ASSERT_TRUE(t.catch_event.has_value());
    EXPECT_NEAR(t.catch_event->t_s, (std::exp(k * capture.catch_plane_y_m) - 1) / (k * v0), 1e-9);
  }
}

TEST(CvodeIntegrator, FramesEndAtTheCatchPlane) {
  CvodeIntegrator integrator;
  Throw paper;  // the paper's throw: 11 m/s, 8 degrees, tennis ball
  CaptureOptions capture;
  capture.frames = 40;
  const Trajectory t = integrator.Fly(paper, Environment{}, capture);
  ASSERT_TRUE(t.catch_event.has_value());
  EXPECT_EQ(t.frames(), 17);  // the paper's 17 frames at 60 fps
  EXPECT_NEAR(t.position_m.back().y(), 2.85, 0.01);
  for (const Vec3& p : t.position_m) EXPECT_LT(p.y(), capture.catch_plane_y_m);
  EXPECT_GT(t.catch_event->t_s, t.t_s.back());
  EXPECT_LT(t.catch_event->t_s, 17.0 / capture.fps);
}

TEST(CvodeIntegrator, NeverGainsEnergy) {
  ObjectProperties ball;
  ball.lift_coefficient = 0.25;  // lift is normal to v: it does no work
  Environment air;
  CvodeIntegrator integrator;
  const Vec3 spin(30, -80, 120);
  const FlightModel model = FlightModel::Make(ball, air, spin);
  Launch launch;
  launch.inclination_deg = 35;
  launch.speed_m_s = 14;
  const Trajectory t = integrator.Fly(model, Vec3::Zero(), launch.VelocityMS(), FarPlane(240, 300));
  double previous = INFINITY;
  for (int k = 0; k < t.frames(); ++k) {
    const double e = 0.5 * t.velocity_m_s[k].squaredNorm() + air.gravity_m_s2 * t.position_m[k].z();
    EXPECT_LE(e, previous + 1e-9) << "frame " << k;
    previous = e;
  }
}

TEST(CvodeIntegrator, LiftActsOnlyAcrossTheVelocity) {
  ObjectProperties ball;
  ball.lift_coefficient = 0.2;
  const Vec3 v(0, 10, 0);
  // Spin along v: no lift.
  const FlightModel along = FlightModel::Make(ball, Environment{}, Vec3(0, 50, 0));
  const FlightModel none = FlightModel::Make(ball, Environment{}, Vec3::Zero());
  EXPECT_LT((along.Acceleration(v) - none.Acceleration(v)).norm(), 1e-12);
  // Spin across v: lift of size k_L |v|^2 along w x v.
  const FlightModel spin = FlightModel::Make(ball, Environment{}, Vec3(-50, 0, 0));
  const Vec3 lift = spin.Acceleration(v) - none.Acceleration(v);
  const Vec3 expected_dir = Vec3(-50, 0, 0).cross(v).normalized();
  EXPECT_NEAR(lift.normalized().dot(expected_dir), 1.0, 1e-12);
  EXPECT_NEAR(lift.norm(), spin.lift_per_m * v.squaredNorm(), 1e-12);
}

TEST(CvodeIntegrator, ReinitialisedSolverGivesTheSameFlightAsAFreshOne) {
  Throw a;
  Throw b;
  b.launch.speed_m_s = 12.5;
  b.launch.inclination_deg = 20;
  CaptureOptions capture;
  CvodeIntegrator reused;
  reused.Fly(a, Environment{}, capture);
  const Trajectory second = reused.Fly(b, Environment{}, capture);
  CvodeIntegrator fresh;
  const Trajectory expected = fresh.Fly(b, Environment{}, capture);
  ASSERT_EQ(second.frames(), expected.frames());
  for (int k = 0; k < second.frames(); ++k) {
    EXPECT_EQ(second.position_m[k], expected.position_m[k]);
  }
}

TEST(CvodeIntegrator, ReportsAPlaneNeverReached) {
  CvodeIntegrator integrator;
  const FlightModel model = FlightModel::Make(ObjectProperties{}, Environment{}, Vec3::Zero());
  CaptureOptions capture;
  capture.catch_plane_y_m = 500.0;  // far beyond where a ball stops moving forward usefully
  const Trajectory t = integrator.Fly(model, Vec3::Zero(), Vec3(0, 1.0, 0.1), capture);
  EXPECT_FALSE(t.catch_event.has_value());
  EXPECT_EQ(t.frames(), capture.frames);
}

TEST(CvodeIntegrator, RejectsALaunchBeyondThePlane) {
  CvodeIntegrator integrator;
  const FlightModel model = FlightModel::Make(ObjectProperties{}, Environment{}, Vec3::Zero());
  CaptureOptions capture;
  EXPECT_THROW(integrator.Fly(model, Vec3(0, 3.0, 0), Vec3(0, 1, 0), capture), Error);
}

// A flight the solver cannot follow within its step budget (a feather in treacle) ends in a
// FlightError that names the call and carries the solver's own message.
TEST(CvodeIntegrator, AFlightItCannotFollowIsAFlightErrorWithTheSolversMessage) {
  FlightModel model = FlightModel::Make(ObjectProperties{}, Environment{}, Vec3::Zero());
  model.drag_per_m = 1e7;
  CaptureOptions capture;
  CvodeOptions cvode_options;
  cvode_options.max_steps = 50;
  CvodeIntegrator cvode(cvode_options);
  ErkOptions erk_options;
  erk_options.max_steps = 50;
  ErkIntegrator erk(erk_options);
  auto message = [&](auto& integrator) -> std::string {
    try {
      integrator.Fly(model, Vec3::Zero(), Vec3(0, 10.0, 1.0), capture);
    } catch (const FlightError& e) {
      return e.what();
    }
    return "";
  };
  const std::string from_cvode = message(cvode);
  EXPECT_NE(from_cvode.find("CVode failed with CV_TOO_MUCH_WORK"), std::string::npos) << from_cvode;
  EXPECT_NE(from_cvode.find("mxstep"), std::string::npos) << from_cvode;
  const std::string from_erk = message(erk);
  EXPECT_NE(from_erk.find("ERKStepEvolve failed with ARK_TOO_MUCH_WORK"), std::string::npos)
      << from_erk;
  // The next flight starts clean: no message of the last one.
  model.drag_per_m = 0.01;
  EXPECT_NO_THROW(cvode.Fly(model, Vec3::Zero(), Vec3(0, 10.0, 1.0), capture));
}

}  // namespace
}  // namespace throwcam
