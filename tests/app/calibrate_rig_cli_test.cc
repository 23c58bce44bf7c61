// calibrate-rig end to end, as a user runs it: three throws rendered by a true rig that lies
// within the study's tolerances (render --rig), tracked and refined from their frames and from
// their detections (centre-only ones too); and the input it refuses. (Not a Cli.* test: TSan
// runs those; Release only, as it renders.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/cli_support.h"

namespace calibrate_rig_cli_test {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

class CalibrateRigEndToEnd : public Cli {
 protected:
  // The self-calibration study, its lab named by absolute path.
  std::string Study() const {
    std::string text = ReadSourceFile("studies/calibration/self-calibration.yaml");
    const std::string from = "plant_file: ../paper/lab.yaml";
    text.replace(text.find(from), from.size(),
                 "plant_file: " + std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/lab.yaml");
    const fs::path path = work_ / "calibration.yaml";
    std::ofstream(path) << text;
    return path.string();
  }
  nlohmann::json Json(const fs::path& p) const { return nlohmann::json::parse(ReadFile(p)); }
};

TEST_F(CalibrateRigEndToEnd, RefinesTheRigFromRenderedThrowsFramesAndDetections) {
  const std::string study = Study();
  std::string dirs;
  for (int t = 0; t < 3; ++t) {
    const fs::path dir = work_ / ("throw" + std::to_string(t));
    const RunResult r = RunThrowcam("render " + study + " --cameras C1,C2,C3 --rig 2 --throw " +
                                    std::to_string(t) + " --quiet --out " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    dirs += " " + dir.string();
  }
  const double true_radius = Json(work_ / "throw0/summary.json")["true_rig"]["radius_m"];

  const RunResult r = RunThrowcam("calibrate-rig " + study + " --images" + dirs +
                                  " --intrinsics --out " + (work_ / "cal").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("refined 3 cameras from 3 throws"), std::string::npos) << r.out;
  for (const char* f : {"rig.yaml", "cameras.csv", "residuals.csv", "noise.csv",
                        "throws_curve.csv", "summary.json", "study.resolved.yaml"}) {
    EXPECT_TRUE(fs::exists(work_ / "cal" / f)) << f;
  }
  const nlohmann::json s = Json(work_ / "cal/summary.json");
  EXPECT_NEAR(s["radius_m"]["estimate"].get<double>(), true_radius, 5e-5);
  for (const auto& c : s["cameras"]) {
    EXPECT_LT(c["rms_after_px"].get<double>(), 0.5 * c["rms_before_px"].get<double>()) << c;
  }
  for (const auto& f : s["flights"]) {
    EXPECT_LT(f["flight_rms_after_mm"].get<double>(), f["flight_rms_before_mm"].get<double>()) << f;
  }
  const std::string fragment = ReadFile(work_ / "cal/rig.yaml");
  EXPECT_NE(fragment.find("radius_m: "), std::string::npos);
  EXPECT_NE(fragment.find("- name: C3"), std::string::npos);
  EXPECT_NE(fragment.find("sync_sigma_s"), std::string::npos) << fragment;

  // The same throws as track's centre-only detections: the clocks and poses from the centres
  // alone; the radius is not seen, and that is said.
  std::string detections;
  for (int t = 0; t < 3; ++t) {
    const fs::path out = work_ / ("track" + std::to_string(t));
    const RunResult tr = RunThrowcam("track " + study + " --images " +
                                     (work_ / ("throw" + std::to_string(t))).string() +
                                     " --centres-only --quiet --out " + out.string());
    ASSERT_EQ(tr.exit_code, 0) << tr.err;
    detections += " " + (out / "detections.csv").string();
  }
  const RunResult c = RunThrowcam("calibrate-rig " + study + " --detections" + detections +
                                  " --out " + (work_ / "centres").string());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(c.out.find("do not determine the ball's radius"), std::string::npos) << c.out;
}

TEST_F(CalibrateRigEndToEnd, RefusesThrowsItCannotUse) {
  const std::string study = Study();
  RunResult r = RunThrowcam("calibrate-rig " + study + " --out " + (work_ / "x").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--images DIR"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "x/rig.yaml"));

  for (int t = 0; t < 2; ++t) {
    const RunResult rr = RunThrowcam("render " + study + " --cameras C1,C2,C3 --throw " +
                                     std::to_string(t) + " --quiet --out " +
                                     (work_ / ("t" + std::to_string(t))).string());
    ASSERT_EQ(rr.exit_code, 0) << rr.err;
  }
  // The second recording lacks a camera.
  fs::remove_all(work_ / "t1/C2");
  r = RunThrowcam("calibrate-rig " + study + " --images " + (work_ / "t0").string() + " " +
                  (work_ / "t1").string() + " --out " + (work_ / "y").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find((work_ / "t1").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cameras differ"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "y/rig.yaml"));

  // A baseline is A:B=DIST,SIGMA in metres.
  r = RunThrowcam("calibrate-rig " + study + " --images " + (work_ / "t0").string() +
                  " --baseline C1-C3=3.4 --out " + (work_ / "b").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--baseline C1-C3=3.4: write it A:B=DIST,SIGMA"), std::string::npos) << r.err;

  // view --calibration takes calibrate-rig's folder only.
  r = RunThrowcam("view " + study + " --calibration " + (work_ / "t0").string() + " --out " +
                  (work_ / "v").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not the summary.json of throwcam calibrate-rig"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "v/view.html"));
}

}  // namespace calibrate_rig_cli_test
