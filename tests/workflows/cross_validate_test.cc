// The held-out comparison on the real Ball Butler captures (data/real/jugglebot, MIT, see its
// README): identified on one half of the launches, predicted on the other, swapped.
#include "workflows/cross_validate.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "studies/study_loader.h"

namespace throwcam {
namespace cross_validate {
namespace {

namespace fs = std::filesystem;

Study Launcher() {
  return LoadStudy(fs::path(THROWCAM_SOURCE_DIR) / "studies/ballbutler/launcher.yaml").study;
}

std::vector<RecordedFlight> BallButlerFlights() {
  const fs::path data = fs::path(THROWCAM_SOURCE_DIR) / "data/real/jugglebot/ballbutler";
  std::vector<RecordedFlight> flights;
  for (const char* session : {"session4.json", "session7.json", "session8.json", "session3_timing.json"}) {
    for (const RecordedTrack& t : ReadRecording(data / session)) {
      for (RecordedFlight& f : SplitFlights(t)) flights.push_back(std::move(f));
    }
  }
  Vec3 origin;
  double yaw;
  AlignFlights(flights, &origin, &yaw);
  return flights;
}

const CrossValidationRow& Row(const CrossValidation& cv, const std::string& name) {
  for (const CrossValidationRow& r : cv.rows) {
    if (r.predictor == name) return r;
  }
  throw std::runtime_error("no row " + name);
}

TEST(CrossValidate, TheLearnedPriorIsTheFitsMeanAndCovariance) {
  const Study study = Launcher();
  Identification id;
  id.launches = 3;
  const double cl[] = {0.2, 0.4, 0.6}, cd[] = {0.5, 0.6, 0.7};
  const Vec3 axis[] = {Vec3::UnitX(), Vec3::UnitX(), Vec3(0, 0.6, 0.8)};
  for (int i = 0; i < 3; ++i) {
    FlightFit f;
    f.drag_coefficient = cd[i];
    f.lift_coefficient = cl[i];
    f.spin_axis = axis[i];
    id.flights.push_back(f);
  }
  id.drag_coefficient.mean = 0.6;
  id.drag_coefficient.sd = 0.1;
  id.lift_coefficient.mean = 0.4;
  id.gravity_m_s2.median = 9.7;
  const FlightPrior p = IdentifiedFlightPrior(study, id, 300.0, true);
  ASSERT_TRUE(p.learned.has_value());
  // s_i = (C_L,i / mean C_L) axis_i.
  const Vec3 s[] = {0.5 * Vec3::UnitX(), Vec3::UnitX(), 1.5 * Vec3(0, 0.6, 0.8)};
  const Vec3 mean = (s[0] + s[1] + s[2]) / 3.0;
  EXPECT_NEAR((p.learned->mean.tail<3>() - mean).norm(), 0.0, 1e-12);
  EXPECT_NEAR(p.learned->mean[0], 0.6, 1e-12);
  // The sample covariance (n - 1) with the spin's floor of 0.01.
  double c_x = 0.0, c_dx = 0.0;
  for (int i = 0; i < 3; ++i) {
    c_x += (s[i].x() - mean.x()) * (s[i].x() - mean.x()) / 2.0;
    c_dx += (cd[i] - 0.6) * (s[i].x() - mean.x()) / 2.0;
  }
  EXPECT_NEAR(p.learned->covariance(1, 1), c_x + 0.01, 1e-12);
  EXPECT_NEAR(p.learned->covariance(0, 1), c_dx, 1e-12);
  EXPECT_NEAR(p.learned->covariance(0, 0), 0.01 + 1e-6, 1e-12);
  EXPECT_NEAR(p.environment.gravity_m_s2, 9.7, 0.0);
  EXPECT_NEAR(p.capture.fps, 300.0, 0.0);
  EXPECT_NEAR(p.drag_jitter, std::sqrt(3.0) * 0.1, 1e-12);
  EXPECT_GT(Eigen::LLT<Eigen::Matrix4d>(p.learned->covariance).info() == Eigen::Success, 0);
}

TEST(CrossValidate, OnTheBallButlerThrowsThePriorFedPredictorsBeatTheUnconstrainedFits) {
  CrossValidationOptions options;
  options.horizons_s = {0.1};
  const CrossValidation cv =
      CrossValidateFlights(Launcher(), BallButlerFlights(), options, {"ballbutler", 0, 0});
  ASSERT_GE(cv.launches, 70);
  const CrossValidationRow& physics = Row(cv, "physics");
  EXPECT_EQ(physics.predictions, 3 * cv.launches);
  for (const char* baseline : {"quadratic", "drag-spin-ls"}) {
    const CrossValidationRow& b = Row(cv, baseline);
    EXPECT_LT(physics.rmse_mm, 0.6 * b.rmse_mm) << baseline;
    EXPECT_LT(physics.median_mm, 0.7 * b.median_mm) << baseline;
    EXPECT_LT(physics.p90_mm, 0.6 * b.p90_mm) << baseline;
  }
  // 0.25 s ahead of 0.1 s observed, a lob of 2.8 m/s: a few millimetres.
  EXPECT_LT(physics.median_mm, 5.0);
  EXPECT_LT(physics.p90_mm, 12.0);
  // The iterated filter and the batch fit are two estimators of the same posterior.
  const CrossValidationRow& ekf = Row(cv, "ekf");
  EXPECT_NEAR(ekf.rmse_mm, physics.rmse_mm, 0.05 * physics.rmse_mm);
  EXPECT_NEAR(ekf.median_mm, physics.median_mm, 0.05 * physics.median_mm);
}

TEST(CrossValidate, TooFewLongLaunchesAreRefused) {
  std::vector<RecordedFlight> flights = BallButlerFlights();
  flights.resize(3);
  try {
    CrossValidateFlights(Launcher(), flights, {}, {"three.json", 0, 0});
    FAIL() << "three launches were taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("three.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("needs 4 launches"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cross_validate
}  // namespace throwcam
