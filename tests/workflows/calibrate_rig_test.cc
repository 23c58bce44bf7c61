// Self-calibration from throws (calibrate-rig) against its independent truth: true rigs drawn
// within the study's tolerances (rig.h), their throws measured by the analytic sensor, the
// refinement's values compared with the truth under its own covariance; the degenerate cases
// and bad input.
#include "workflows/calibrate_rig.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "studies/study_error.h"
#include "studies/study_loader.h"
#include "workflows/observe.h"

namespace throwcam {
namespace calibrate_rig {
namespace {

namespace fs = std::filesystem;

// The study as committed, or with its cameras: section replaced by `cameras`.
Study SelfCalibration(const std::string& cameras = "") {
  const fs::path path = fs::path(THROWCAM_SOURCE_DIR) / "studies/calibration/self-calibration.yaml";
  if (cameras.empty()) return LoadStudy(path).study;
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const size_t from = text.find("\ncameras:");
  const size_t to = text.find("\n\n", from + 1);
  text.replace(from, to - from, "\ncameras:" + cameras);
  const std::string lab = "plant_file: ../paper/lab.yaml";
  text.replace(text.find(lab), lab.size(),
               "plant_file: " + std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/lab.yaml");
  return LoadStudyFromString(text, path.string()).study;
}

std::vector<ObservedCamera> ThreeCameras(const Study& study) {
  return SelectCameras(study, {"C1", "C2", "C3"}, [](size_t) { return SourceLocation{}; });
}

TEST(CalibrateRigCamera, RefinementRoundTripsAndThePrincipalPointTurnsTheImage) {
  const Study study = SelfCalibration();
  const Camera believed = ThreeCameras(study)[1].camera;
  CameraVector d;
  d << 1e-3, -2e-3, 0.5e-3, 1e-3, -0.5e-3, 2e-3, 3e-3, 0.7, -1.2, 4e-3, 3e-4, -2e-4, 0.0, 0.0;
  const CameraVector back = RefinementBetween(believed, RefinedCamera(believed, d));
  EXPECT_LT((back - d).cwiseAbs().maxCoeff(), 1e-12);
  // A principal point moved by (0.8, -0.6) px projects a point near the axis where the turn
  // AnchorPrincipalTurn gives for it does, to second order in the angle off the axis.
  Camera shifted = believed;
  shifted.intrinsics.cx_px += 0.8;
  shifted.intrinsics.cy_px -= 0.6;
  CameraVector turn = CameraVector::Zero();
  turn.segment<3>(kCalAngle) = AnchorPrincipalTurn(believed) * Eigen::Vector2d(0.8, -0.6);
  const Camera turned = RefinedCamera(believed, turn);
  const Vec3 on_axis = believed.pose.Center() + 1.5 * believed.pose.Forward();
  const Vec2 a = ProjectPoint(shifted, on_axis).pixel, b = ProjectPoint(turned, on_axis).pixel;
  EXPECT_LT((a - b).norm(), 1e-3) << a.transpose() << " vs " << b.transpose();
  EXPECT_GT((ProjectPoint(believed, on_axis).pixel - a).norm(), 0.9);
}

// The analytic sensor's throws of drawn true rigs: every value within its sigma's reach, the
// clocks and the radius recovered, the covariance consistent.
TEST(CalibrateRig, RecoversDrawnTrueRigsWithinTheirCovariance) {
  const Study study = SelfCalibration();
  SelfCalibrationCheckOptions o;
  o.rigs = 3;
  o.throws = 5;
  o.analytic = true;
  o.calibrate.intrinsics = true;
  o.threads = 2;
  const std::vector<SelfCalibrationTrial> trials = CheckSelfCalibration(study, ThreeCameras(study), o);
  ASSERT_EQ(trials.size(), 3u);
  for (const SelfCalibrationTrial& t : trials) {
    SCOPED_TRACE(t.rig);
    ASSERT_GT(t.dof, 30);
    EXPECT_LT(t.max_clock_error_us, 50.0);
    EXPECT_LT(t.max_clock_error_us, 0.2 * t.max_clock_error_before_us);
    EXPECT_LT(t.radius_error_mm, 0.05);
    EXPECT_LT(t.max_centre_error_mm, t.max_centre_error_before_mm);
    EXPECT_LT(t.frame_error_after_mm, 1.5 * t.frame_error_ideal_mm);
    EXPECT_GT(t.frame_error_before_mm, 3 * t.frame_error_after_mm);
    // Far inside the chi-square's 99.9 % point of 35 degrees of freedom (66.6).
    EXPECT_LT(t.nees, 66.6);
    for (size_t i = 0; i < t.labels.size(); ++i) {
      EXPECT_LT(std::abs(t.estimate[i] - t.truth[i]), 4.5 * t.sigma[i]) << t.labels[i];
    }
  }
}

// Throws, each frame's measurements as the analytic sensor gives them for the study's rig draw 0.
std::vector<CalibrationThrow> AnalyticThrows(const Study& study,
                                             const std::vector<ObservedCamera>& cameras, int n) {
  ObserveOptions oo;
  oo.sensor = SensorKind::kAnalytic;
  oo.throws = n;
  oo.rigs = 1;
  return CalibrationThrowsOf(ObserveAll(study, cameras, oo), cameras.size());
}

bool Mentions(const RigCalibration& cal, const std::string& what) {
  for (const std::string& w : cal.warnings) {
    if (w.find(what) != std::string::npos) return true;
  }
  return false;
}

// One throw in one plane cannot fix every camera: what it leaves is named, and held.
TEST(CalibrateRig, ASingleThrowLeavesValuesUndeterminedAndSaysWhich) {
  const Study study = SelfCalibration();
  const auto cameras = ThreeCameras(study);
  CalibrateRigOptions options;
  options.intrinsics = true;
  const RigCalibration cal = CalibrateRig(study, cameras, AnalyticThrows(study, cameras, 1), options);
  EXPECT_TRUE(Mentions(cal, "do not determine")) << cal.warnings.size();
  int held = 0;
  for (const CalibratedCamera& c : cal.cameras) {
    for (int i = 0; i < kCalParams; ++i) {
      if (c.estimated[static_cast<size_t>(i)] && !c.determined[static_cast<size_t>(i)]) {
        ++held;
        // Held at the believed value in what is written.
        EXPECT_NEAR(RefinementBetween(c.believed, c.refined)[i], 0.0, 1e-9) << c.name << " " << i;
      }
    }
  }
  EXPECT_GT(held, 3);
  // Five throws determine more.
  const RigCalibration five = CalibrateRig(study, cameras, AnalyticThrows(study, cameras, 5), options);
  int held5 = 0;
  for (const CalibratedCamera& c : five.cameras) {
    for (int i = 0; i < kCalParams; ++i) {
      held5 += c.estimated[static_cast<size_t>(i)] && !c.determined[static_cast<size_t>(i)];
    }
  }
  EXPECT_LT(held5, held);
  ASSERT_EQ(five.curve.size(), 5u);
  EXPECT_LT(five.curve.back().median_clock_sigma_us, five.curve.front().median_clock_sigma_us);
}

// Two cameras on the line of the flight (one behind the thrower, one beyond the catcher, both
// looking along it): their rays run nearly with the flight, the triangulation has no baseline
// across it, and part of the far camera's place is left to its prior; the refinement says so.
TEST(CalibrateRig, CamerasInLineWithTheFlightAreFlagged) {
  const Study study = SelfCalibration(R"(
  - name: behind
    position_m: [0.0, -1.0, 0.05]
    look_at_m: [0.0, 1.5, 0.3]
  - name: beyond
    position_m: [0.0, 4.0, 0.3]
    look_at_m: [0.0, 1.5, 0.3]
)");
  const auto cameras =
      SelectCameras(study, {"behind", "beyond"}, [](size_t) { return SourceLocation{}; });
  const RigCalibration cal = CalibrateRig(study, cameras, AnalyticThrows(study, cameras, 3), {});
  bool along = false;
  for (const std::string& w : cal.warnings) {
    along = along || (w.find("do not determine position_") != std::string::npos &&
                      w.find("of beyond") != std::string::npos);
  }
  std::string all;
  for (const std::string& w : cal.warnings) all += w + "\n";
  EXPECT_TRUE(along) << all;
}

TEST(CalibrateRig, RefusesWhatItCannotUse) {
  const Study study = SelfCalibration();
  const auto cameras = ThreeCameras(study);
  EXPECT_THROW(CalibrateRig(study, cameras, {}, {}), InputError);
  CalibrateRigOptions anchor;
  anchor.anchor = "C9";
  std::vector<CalibrationThrow> throws = AnalyticThrows(study, cameras, 2);
  try {
    CalibrateRig(study, cameras, throws, anchor);
    ADD_FAILURE() << "an unknown anchor was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'C9'"), std::string::npos) << e.what();
  }
  // A throw the believed rig sees in three frames only.
  CalibrationThrow short_throw = throws[0];
  short_throw.source = "short/detections.csv";
  short_throw.frames.resize(3);
  short_throw.stamps_s.resize(3);
  try {
    CalibrateRig(study, cameras, {throws[1], short_throw}, {});
    ADD_FAILURE() << "a three-frame throw was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short/detections.csv"), std::string::npos) << e.what();
  }
  // A camera that sees none of the throws.
  for (CalibrationThrow& t : throws) {
    for (auto& f : t.frames) f[2].visible = false;
  }
  try {
    CalibrateRig(study, cameras, throws, {});
    ADD_FAILURE() << "a camera without detections was calibrated";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'C3'"), std::string::npos) << e.what();
  }
}


// plan --calibration-throws: the study's three cameras after 1 .. 20 calibration throws. The
// error budget falls from the declared rig's as the throws fix the rig; an ideal rig needs none.
TEST(CalibrationThrowsNeeded, TheBudgetFallsWithTheThrowsAndAnIdealRigNeedsNone) {
  const Study study = SelfCalibration();
  std::vector<CameraSpec> specs(study.cameras.begin(), study.cameras.begin() + 3);
  const CalibrationNeed need = CalibrationThrowsNeeded(study, specs, 0.9);
  ASSERT_GE(need.curve.size(), 6u);
  EXPECT_EQ(need.curve.front().throws, 0);
  EXPECT_LT(need.curve.back().budget_mm, 0.9 * need.curve.front().budget_mm);
  ASSERT_TRUE(need.throws.has_value());
  EXPECT_LE(*need.throws, 20);
  EXPECT_LT(need.curve.back().clock_sigma_us, 50.0);
  EXPECT_LT(need.curve.back().radius_sigma_mm, need.curve[1].radius_sigma_mm);

  Study ideal = study;
  ideal.rig = RigOptions::Ideal();
  const CalibrationNeed none = CalibrationThrowsNeeded(ideal, specs, 0.5);
  EXPECT_EQ(none.curve.size(), 1u);
  EXPECT_FALSE(none.throws.has_value());
}


// A recording that holds the ball still before the launch: those frames are not the flight's,
// and are left out (and said to be), the rest refined as without them.
TEST(CalibrateRig, FramesOfTheBallAtRestAreLeftOut) {
  const Study study = SelfCalibration();
  const auto cameras = ThreeCameras(study);
  std::vector<CalibrationThrow> throws = AnalyticThrows(study, cameras, 3);
  CalibrateRigOptions options;
  const RigCalibration plain = CalibrateRig(study, cameras, throws, options);
  // Six frame sets before the first, a frame period apart, of the ball where the flight starts.
  CalibrationThrow& first = throws[0];
  const double period = 1.0 / study.capture.fps;
  const std::vector<Measurement> start = first.frames.front();
  const std::vector<double> start_stamps = first.stamps_s.front();
  for (int i = 1; i <= 6; ++i) {
    std::vector<double> stamps = start_stamps;
    for (double& t : stamps) t -= i * period;
    first.frames.insert(first.frames.begin(), start);
    first.stamps_s.insert(first.stamps_s.begin(), stamps);
  }
  const RigCalibration trimmed = CalibrateRig(study, cameras, throws, options);
  EXPECT_TRUE(Mentions(trimmed, "6 frame set(s) outside the ball's free flight")) << trimmed.warnings.size();
  EXPECT_EQ(trimmed.throws[0].frames_left_out, 6);
  EXPECT_EQ(trimmed.throws[1].frames_left_out, 0);
  EXPECT_NEAR(trimmed.radius_m, plain.radius_m, 2e-6);
  for (size_t c = 0; c < plain.cameras.size(); ++c) {
    EXPECT_LT((trimmed.cameras[c].delta - plain.cameras[c].delta).segment<3>(kCalPosition).norm(), 1e-5);
  }
}


// Throws a minute apart on one time base, one camera's clock running 30 ppm fast: over the four
// minutes its exposures drift 7 ms against its stamps, and the refinement finds the rate.
TEST(CalibrateRig, FindsAClocksRateOverALongSession) {
  const Study study = SelfCalibration();
  const auto cameras = ThreeCameras(study);
  std::vector<CalibrationThrow> throws = AnalyticThrows(study, cameras, 5);
  const double rate = 30e-6, mid = 120.0;
  for (size_t k = 0; k < throws.size(); ++k) {
    for (auto& stamps : throws[k].stamps_s) {
      for (size_t c = 0; c < stamps.size(); ++c) {
        stamps[c] += 60.0 * static_cast<double>(k);
        // C2 stamps its frames early by its rate's drift: its exposures are late by it.
        if (c == 1) stamps[c] -= rate * (stamps[c] - mid);
      }
    }
  }
  const RigCalibration cal = CalibrateRig(study, cameras, throws, {});
  const CalibratedCamera& c2 = cal.cameras[1];
  ASSERT_TRUE(c2.estimated[kCalRate]);
  EXPECT_FALSE(cal.cameras[0].estimated[kCalRate]) << "the anchor's rate is the time base";
  EXPECT_NEAR(c2.delta[kCalRate], rate, 4 * c2.sigma[kCalRate]);
  EXPECT_LT(c2.sigma[kCalRate], 5e-6);
  EXPECT_NEAR(cal.cameras[2].delta[kCalRate], 0.0, 4 * cal.cameras[2].sigma[kCalRate]);
}


// A distance between two cameras measured to 0.2 mm fixes the scale the flights leave loose:
// the refined C1-C3 distance comes within 3 sigma of the tape's accuracy of the truth. Bad
// baselines are refused.
// Frame sets whose earliest stamps go back in time (one camera alone in a set, another's stamp
// earlier in the next) are refined as the others, not refused by the start's fit.
TEST(CalibrateRig, FrameSetsWhoseStampsInterleaveAreTaken) {
  const Study study = SelfCalibration();
  const auto cameras = ThreeCameras(study);
  std::vector<CalibrationThrow> throws = AnalyticThrows(study, cameras, 3);
  CalibrationThrow& t = throws[0];
  const double period = 1.0 / study.capture.fps;
  t.frames[5][1].visible = t.frames[5][2].visible = false;
  t.frames[6][0].visible = t.frames[6][2].visible = false;
  t.stamps_s[6][1] -= 1.2 * period;  // before frame 5's only stamp
  ASSERT_TRUE(t.frames[5][0].visible && t.frames[6][1].visible);
  const RigCalibration cal = CalibrateRig(study, cameras, throws, {});
  EXPECT_EQ(cal.throws.size(), 3u);
  EXPECT_LT(cal.cameras[1].rms_after_px, cal.cameras[1].rms_before_px);
}

TEST(CalibrateRig, AMeasuredBaselineFixesTheScale) {
  const Study study = SelfCalibration();
  const auto cameras = ThreeCameras(study);
  SelfCalibrationCheckOptions o;
  o.rigs = 2;
  o.throws = 5;
  o.analytic = true;
  o.calibrate.intrinsics = true;
  o.measured_baselines.push_back({"C1", "C3", 0.0, 2e-4});
  for (const SelfCalibrationTrial& t : CheckSelfCalibration(study, cameras, o)) {
    Vec3 c3 = Vec3::Zero(), c3_true = Vec3::Zero();
    for (size_t i = 0; i < t.labels.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        if (t.labels[i] == std::string("C3.") + CameraParamName(kCalPosition + k)) {
          c3[k] = t.estimate[i];
          c3_true[k] = t.truth[i];
        }
      }
    }
    const Vec3 base = cameras[2].camera.pose.Center() - cameras[0].camera.pose.Center();
    // Along the baseline the anchor's place is the gauge's: the error of C3's move along it.
    EXPECT_LT(std::abs((c3 - c3_true).dot(base.normalized())), 3 * 2e-4 + 1e-4) << t.rig;
  }
  CalibrateRigOptions bad;
  bad.baselines.push_back({"C1", "C9", 3.4, 2e-4});
  EXPECT_THROW(CalibrateRig(study, cameras, AnalyticThrows(study, cameras, 2), bad), InputError);
  bad.baselines = {{"C1", "C3", 0.0, 2e-4}};
  EXPECT_THROW(CalibrateRig(study, cameras, AnalyticThrows(study, cameras, 2), bad), InputError);
}

}  // namespace
}  // namespace calibrate_rig
}  // namespace throwcam
