// The online catch-point filter: its flight model against a tight-tolerance CVODE flight and
// its transition matrix against central differences; and its consistency (NEES within the
// chi-square 95 % bounds) on throws of the paper's scene watched by C1, C3 and C4 through the
// analytic sensor, with drag that varies between throws and frames that cameras miss.
#include "prediction/catch_filter.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <optional>

#include "core/random.h"
#include "dynamics/cvode_integrator.h"
#include "imaging/error_model.h"
#include "imaging/reconstruction.h"
#include "imaging/rig.h"

namespace throwcam {
namespace {

constexpr double kCd = 0.45;
constexpr double kCdJitter = 0.10;

FlightPrior Prior() {
  FlightPrior p;
  p.object.drag_coefficient = kCd;
  p.capture.frames = 17;
  p.capture.catch_plane_y_m = 2.9;
  p.drag_jitter = kCdJitter;
  return p;
}

std::vector<Camera> PaperCameras() {
  SensorOptions sensor;
  sensor.resolution_px = {752, 480};
  sensor.pixel_pitch_m = 6e-6;
  sensor.focal_length_m = 6e-3;
  std::vector<Camera> out;
  for (const Vec3& p : {Vec3(-0.2, -0.5, 0.1), Vec3(0.2, 2.9, 0.2), Vec3(0.1, 3.0, 0.4)}) {
    Camera c;
    c.intrinsics = Intrinsics::Ideal(sensor);
    c.pose = CameraPose::LookAt(p, Vec3::Zero());
    out.push_back(c);
  }
  return out;
}

double DragPerM(double c_d) {
  ObjectProperties o = Prior().object;
  o.drag_coefficient = c_d;
  return FlightModel::Make(o, Environment{}, Vec3::Zero()).drag_per_m;
}

// The transition matrix over 0.1 s against central differences of the propagation.
void ExpectTransitionIsTheCentralDifferences(const CatchFilter& filter, const StateVec& x) {
  StateMat phi;
  filter.Propagate(x, 0.1, &phi);
  for (int j = 0; j < kStateSize; ++j) {
    const double h = j == 6 ? 1e-6 : 1e-5;
    StateVec dx = StateVec::Zero();
    dx[j] = h;
    const StateVec d =
        (filter.Propagate(x + dx, 0.1, nullptr) - filter.Propagate(x - dx, 0.1, nullptr)) / (2 * h);
    EXPECT_LT((phi.col(j) - d).norm(), 1e-6 * std::max(1.0, d.norm())) << j;
  }
}

TEST(CatchFilter, FliesAsATightCvodeFlightAndItsTransitionIsTheFiniteDifferences) {
  const CatchFilter filter(PaperCameras(), Prior());
  StateVec x;
  x << 0.01, 0.2, 0.05, 0.3, 10.8, 1.4, DragPerM(0.5), 0, 0, 0;
  CvodeOptions tight;
  tight.relative_tolerance = tight.absolute_tolerance = 1e-12;
  CvodeIntegrator cvode(tight);
  ObjectProperties o = Prior().object;
  o.drag_coefficient = 0.5;
  CaptureOptions capture = Prior().capture;
  capture.catch_plane_y_m = 100;
  const Trajectory t = cvode.Fly(FlightModel::Make(o, Environment{}, Vec3::Zero()),
                                 x.head<3>(), x.segment<3>(3), capture, false);
  for (int k = 1; k < 17; ++k) {
    const StateVec y = filter.Propagate(x, k / 60.0, nullptr);
    EXPECT_LT((y.head<3>() - t.position_m[static_cast<size_t>(k)]).norm(), 1e-8) << k;
    EXPECT_LT((y.segment<3>(3) - t.velocity_m_s[static_cast<size_t>(k)]).norm(), 1e-8) << k;
  }
  // The catch point, flown on by the filter's own steps, is CVODE's crossing of the plane.
  CaptureOptions to_plane = Prior().capture;
  to_plane.frames = 1000;
  const Trajectory c =
      cvode.Fly(FlightModel::Make(o, Environment{}, Vec3::Zero()), x.head<3>(), x.segment<3>(3),
                to_plane);
  const CatchEstimate e = filter.CatchFrom(0.0, x, StateMat::Identity());
  ASSERT_TRUE(c.catch_event && e.catch_m);
  EXPECT_LT((*e.catch_m - c.catch_event->position_m).norm(), 1e-7);
  EXPECT_NEAR(e.catch_t_s, c.catch_event->t_s, 1e-9);
  ExpectTransitionIsTheCentralDifferences(filter, x);
}

struct FilterRun {
  std::vector<double> catch_nees;  // per throw at the checked frame, 2 dof (x, z)
  std::vector<double> state_nees;  // 7 dof
  double early_error_mm = 0, late_error_mm = 0;
  int throws = 0;
};

// Throws with launch and drag jitter; the filter fed frame by frame. `miss` drops each
// camera's frame with that probability; `positions` feeds fused reconstructions instead.
// With `spin`, every throw spins (+/-5 rad/s per axis) with a Magnus lift of C_L 0.02, as in
// the realistic regime; `filter_prior` is what the filter is told (default: the truth's).
// With `rig`, each throw is seen by a true rig drawn within its tolerances (its cameras, clocks,
// jitter, rolling shutter and ball) and the filter works under its budget with the believed.
FilterRun Simulate(int throws, double miss, bool positions, int checked_frame, bool spin = false,
                   std::optional<FlightPrior> filter_prior = std::nullopt,
                   const RigOptions* rig = nullptr) {
  FlightPrior prior = Prior();
  if (spin) {
    prior.object.lift_coefficient = 0.02;
    prior.spin_jitter_rad_s = Vec3(5, 5, 5);
  }
  const FlightPrior told = filter_prior.value_or(prior);
  const std::vector<Camera> cameras = PaperCameras();
  const AnalyticSensor sensor(cameras, NoiseModel{});
  RigBudget budget;
  if (rig) {
    for (const Camera& c : cameras) {
      budget.cameras.push_back(ToleranceOf(*rig, c.name, prior.capture.fps));
      budget.names.push_back(c.name);
    }
    budget.fallback = ToleranceOf(*rig, "", prior.capture.fps);
    budget.radius_sigma_m = rig->object.radius_sigma_m;
    budget.out_of_roundness_m = rig->object.out_of_roundness_m;
  }
  CvodeIntegrator cvode;
  FilterRun run;
  Rng rng(77, 3);
  for (int i = 0; i < throws; ++i) {
    const double speed = 11.0 + rng.Symmetric(0.3);
    const double az = DegToRad(rng.Symmetric(2.0));
    const double inc = DegToRad(8.0 + rng.Symmetric(2.0));
    const Vec3 v0 = speed * Vec3(std::sin(az) * std::cos(inc), std::cos(az) * std::cos(inc),
                                 std::sin(inc));
    const double c_d = kCd + rng.Symmetric(kCdJitter);
    ObjectProperties o = prior.object;
    o.drag_coefficient = c_d;
    const Vec3 w = spin ? Vec3(rng.Symmetric(5), rng.Symmetric(5), rng.Symmetric(5)) : Vec3::Zero();
    const FlightModel model = FlightModel::Make(o, prior.environment, w);
    const Trajectory t = cvode.Fly(model, Vec3::Zero(), v0, prior.capture);
    if (!t.catch_event || t.position_m.size() <= static_cast<size_t>(checked_frame)) continue;
    CatchFilter filter(cameras, told);
    std::optional<TrueRig> true_rig;
    std::optional<AnalyticSensor> true_sensor;
    if (rig) {
      filter.SetBudget(budget);
      true_rig = DrawTrueRig(cameras, {0, 1, 2}, budget, o.radius_m, 91, i);
      true_sensor.emplace(true_rig->cameras, NoiseModel{});
    }
    for (size_t k = 0; k < t.position_m.size(); ++k) {
      std::vector<Measurement> ms;
      for (int c = 0; c < 3; ++c) {
        Measurement m;
        if (true_rig) {
          const auto cu = static_cast<size_t>(c);
          const double late = true_rig->clock_offset_s[cu] + true_rig->jitter_sigma_s[cu] * rng.Normal();
          const double radius = true_rig->radius_m + true_rig->out_of_roundness_m * rng.Normal();
          const Vec3& v = t.velocity_m_s[k];
          const Vec3 a = model.Acceleration(v);
          m = true_sensor->MeasureMoving(c, t.position_m[k] + v * late + 0.5 * late * late * a,
                                         v + a * late, a, true_rig->readout_s[cu], radius, rng);
        } else {
          m = sensor.Measure(c, t.position_m[k], o.radius_m, rng);
        }
        if (rng.Uniform(0, 1) < miss) m.visible = false;
        ms.push_back(m);
      }
      if (positions) {
        const Reconstruction r = ReconstructFused(cameras, ms, o.radius_m);
        if (r.ok()) filter.UpdatePosition(t.t_s[k], r.position_m, r.covariance_m2);
      } else {
        filter.Update(t.t_s[k], ms);
      }
      if (!filter.initialised()) continue;
      const CatchEstimate e = filter.Estimate();
      if (!e.catch_m) continue;
      const Vec3 err = *e.catch_m - t.catch_event->position_m;
      if (static_cast<int>(k) == 4) run.early_error_mm += 1000 * err.norm();
      if (static_cast<int>(k) == 12) run.late_error_mm += 1000 * err.norm();
      if (static_cast<int>(k) != checked_frame) continue;
      Eigen::Matrix2d c2;
      c2 << e.catch_covariance_m2(0, 0), e.catch_covariance_m2(0, 2), e.catch_covariance_m2(2, 0),
          e.catch_covariance_m2(2, 2);
      const Eigen::Vector2d e2(err.x(), err.z());
      run.catch_nees.push_back(e2.dot(c2.ldlt().solve(e2)));
      Eigen::Matrix<double, 7, 1> truth;
      truth << t.position_m[k], t.velocity_m_s[k], model.drag_per_m;
      const Eigen::Matrix<double, 7, 1> de = e.state.head<7>() - truth;
      run.state_nees.push_back(de.dot(e.covariance.topLeftCorner<7, 7>().ldlt().solve(de)));
    }
    ++run.throws;
  }
  run.early_error_mm /= run.throws;
  run.late_error_mm /= run.throws;
  return run;
}

// Share of values within the chi-square two-sided 95 % interval.
double WithinBounds(const std::vector<double>& v, double lo, double hi) {
  int n = 0;
  for (double x : v) n += x >= lo && x <= hi;
  return static_cast<double>(n) / static_cast<double>(v.size());
}

// With the Magnus lift in the model (C_L 0.02, the spin a state): its transition against
// central differences, and the lift's pull on the flight against CVODE's with the spin's own
// model for a spin across the flight (where the state's linear lift is exact).
TEST(CatchFilter, TheLiftsTransitionIsTheFiniteDifferencesAndItsFlightCvodes) {
  FlightPrior prior = Prior();
  prior.object.lift_coefficient = 0.02;
  prior.spin_jitter_rad_s = Vec3(5, 5, 5);
  const CatchFilter filter(PaperCameras(), prior);
  StateVec x;
  x << 0.01, 0.2, 0.05, 0.3, 10.8, 1.4, DragPerM(0.5), 0.6, -0.3, 0.7;
  ExpectTransitionIsTheCentralDifferences(filter, x);
  // Spin about x, across a flight in the y-z plane: |w x v^| = |w| all along, so s = w / |w|.
  ObjectProperties o = prior.object;
  o.drag_coefficient = 0.5;
  const Vec3 w(4.0, 0, 0);
  StateVec y;
  y << 0, 0, 0, 0, 10.8, 1.4, DragPerM(0.5), 1.0, 0, 0;
  CvodeOptions tight;
  tight.relative_tolerance = tight.absolute_tolerance = 1e-12;
  CvodeIntegrator cvode(tight);
  CaptureOptions capture = prior.capture;
  capture.catch_plane_y_m = 100;
  const Trajectory t = cvode.Fly(FlightModel::Make(o, Environment{}, w), Vec3::Zero(),
                                 y.segment<3>(3), capture, false);
  const Trajectory no_lift = cvode.Fly(FlightModel::Make(o, Environment{}, Vec3::Zero()),
                                       Vec3::Zero(), y.segment<3>(3), capture, false);
  EXPECT_GT((t.position_m[16] - no_lift.position_m[16]).norm(), 1e-3);  // the lift matters
  EXPECT_LT((filter.Propagate(y, 16 / 60.0, nullptr).head<3>() - t.position_m[16]).norm(), 1e-8);
}

// chi2 with 2 dof: [0.0506, 7.378]; with 7 dof: [1.690, 16.013].
TEST(CatchFilter, IsConsistentOnCameraMeasurementsWithDragThatVaries) {
  for (int frame : {6, 12}) {
    const FilterRun r = Simulate(300, 0.0, false, frame);
    ASSERT_GT(r.catch_nees.size(), 280u);
    EXPECT_GE(WithinBounds(r.catch_nees, 0.0506, 7.378), 0.90) << "frame " << frame;
    EXPECT_GE(WithinBounds(r.state_nees, 1.690, 16.013), 0.90) << "frame " << frame;
  }
}

// On drawn true rigs (a good calibration, the ITF's ball; triggered by hardware, by software,
// by software with a 10 ms rolling shutter, and free-running) the filter under the budget
// stays consistent: its sigma covers the rig's errors.
TEST(CatchFilter, StaysConsistentOnDrawnTrueRigsUnderTheirBudget) {
  RigOptions hardware;
  RigOptions software;
  software.time.trigger = Trigger::kSoftware;
  RigOptions rolling = software;
  rolling.time.readout_s = 0.01;
  RigOptions free_running;
  free_running.time.trigger = Trigger::kFreeRunning;
  for (const RigOptions* rig : {&hardware, &software, &rolling, &free_running}) {
    for (int frame : {6, 12}) {
      const FilterRun r = Simulate(200, 0.0, false, frame, false, std::nullopt, rig);
      ASSERT_GT(r.catch_nees.size(), 180u);
      std::printf("trigger %s frame %d: catch %.3f state %.3f late %.2f mm\n",
                  rig == &hardware   ? "hardware"
                  : rig == &software ? "software"
                  : rig == &rolling  ? "software, 10 ms rolling shutter"
                                     : "free-running",
                  frame,
                  WithinBounds(r.catch_nees, 0.0506, 7.378),
                  WithinBounds(r.state_nees, 1.690, 16.013), r.late_error_mm);
      EXPECT_GE(WithinBounds(r.catch_nees, 0.0506, 7.378), 0.90) << "frame " << frame;
      EXPECT_GE(WithinBounds(r.state_nees, 1.690, 16.013), 0.90) << "frame " << frame;
    }
  }
}

TEST(CatchFilter, StaysConsistentWhenCamerasMissFramesAndOnReconstructedPositions) {
  const FilterRun missing = Simulate(200, 0.2, false, 10);
  EXPECT_GE(WithinBounds(missing.catch_nees, 0.0506, 7.378), 0.90);
  const FilterRun positions = Simulate(200, 0.0, true, 10);
  EXPECT_GE(WithinBounds(positions.catch_nees, 0.0506, 7.378), 0.90);
}

// Throws that spin as the realistic regime's do: told of the lift, the filter stays
// consistent and predicts the catch point better than when it is not.
TEST(CatchFilter, WithTheSpinsLiftItStaysConsistentAndBeatsTheModelWithout) {
  const FilterRun aware = Simulate(200, 0.0, false, 12, true);
  EXPECT_GE(WithinBounds(aware.catch_nees, 0.0506, 7.378), 0.90);
  const FilterRun unaware = Simulate(200, 0.0, false, 12, true, Prior());
  EXPECT_LT(aware.late_error_mm, unaware.late_error_mm);
}

TEST(CatchFilter, TheCatchPointSharpensFrameByFrame) {
  const FilterRun r = Simulate(100, 0.0, false, 12);
  EXPECT_LT(r.late_error_mm, 0.5 * r.early_error_mm);
  EXPECT_LT(r.late_error_mm, 2.0);  // mm, three cameras at 60 fps
}

TEST(CatchFilter, WaitsForTwoReconstructableFrames) {
  CatchFilter filter(PaperCameras(), Prior());
  EXPECT_FALSE(filter.Update(0.0, {}));
  EXPECT_FALSE(filter.initialised());
  EXPECT_FALSE(filter.UpdatePosition(0.0, Vec3::Zero(), 1e-8 * Mat3::Identity()));
  EXPECT_TRUE(filter.UpdatePosition(1 / 60.0, Vec3(0, 0.18, 0.02), 1e-8 * Mat3::Identity()));
  EXPECT_TRUE(filter.initialised());
  EXPECT_EQ(filter.Estimate().frames_used, 2);
}

// As a predictor of the dataset's kind: 12 observed positions (0.3 mm noise) of throws whose
// drag varies; the future frames and the catch point within a millimetre, as the physics
// predictor (the batch fit of the same model) gives them.
TEST(CatchFilter, PredictsTheDatasetsFutureFramesAsThePhysicsPredictor) {
  const FlightPrior prior = Prior();
  const EkfPredictor ekf(prior);
  const PhysicsPredictor physics(prior, PhysicsOptions{});
  CvodeIntegrator cvode;
  Rng rng(5, 1);
  double ekf_sq = 0, physics_sq = 0;
  int n = 0;
  for (int i = 0; i < 40; ++i) {
    ObjectProperties o = prior.object;
    o.drag_coefficient = kCd + rng.Symmetric(kCdJitter);
    const Trajectory t = cvode.Fly(FlightModel::Make(o, prior.environment, Vec3::Zero()),
                                   Vec3::Zero(), Vec3(rng.Symmetric(0.3), 10.9, 1.5), prior.capture);
    ASSERT_GE(t.position_m.size(), 17u);
    ObservedTrack observed;
    for (size_t k = 0; k < 12; ++k) {
      observed.t_s.push_back(t.t_s[k]);
      observed.position_m.push_back(t.position_m[k] +
                                    3e-4 * Vec3(rng.Normal(), rng.Normal(), rng.Normal()));
      observed.sigma_m.push_back(3e-4);
    }
    const std::vector<double> future(t.t_s.begin() + 12, t.t_s.begin() + 17);
    const PredictedTrack a = ekf.Predict(observed, future);
    const PredictedTrack b = physics.Predict(observed, future);
    ASSERT_EQ(a.future_m.size(), 5u);
    ASSERT_TRUE(a.catch_m && t.catch_event);
    EXPECT_LT((*a.catch_m - t.catch_event->position_m).norm(), 3e-3);
    ekf_sq += (a.future_m.back() - t.position_m[16]).squaredNorm();
    physics_sq += (b.future_m.back() - t.position_m[16]).squaredNorm();
    ++n;
  }
  const double ekf_rms = std::sqrt(ekf_sq / n), physics_rms = std::sqrt(physics_sq / n);
  EXPECT_LT(ekf_rms, 1e-3);
  EXPECT_LT(ekf_rms, 1.25 * physics_rms) << ekf_rms << " " << physics_rms;
}

}  // namespace
}  // namespace throwcam
