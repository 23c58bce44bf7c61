// The commands that had no command-line test (calibrate-noise, check-model, subsets, predict's
// output), study-field errors found after loading, and the flags every command shares.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/app/cli_support.h"

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

// The folder holds nothing (a failed run leaves no output, no partial folder, no checkpoint).
bool Empty(const fs::path& dir) { return fs::is_empty(dir); }

TEST_F(Cli, CalibrateNoiseWritesATableToPasteIntoAStudy) {
  const fs::path out = work_ / "calib";
  const RunResult r = RunThrowcam("calibrate-noise " + SmallScene(work_, 1) +
                                  " --samples 300 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("radius_px  sigma_center_px"), std::string::npos) << r.out;
  const auto table = ReadCsv(out / "noise_model.csv");
  ASSERT_GE(table.size(), 3u);
  EXPECT_EQ(table[0][0], "radius_px");
  EXPECT_EQ(ReadCsv(out / "samples.csv").size(), 301u);
  // The section it writes is a valid noise model for a study.
  std::string study = ReadFile(SmallScene(work_, 1));
  std::string section = ReadFile(out / "noise_model.yaml");
  section = section.substr(section.find('\n') + 1);  // drop the comment line
  std::string indented;
  std::istringstream lines(section);
  for (std::string line; std::getline(lines, line);) indented += "  " + line + "\n";
  const fs::path with = work_ / "with-noise.yaml";
  std::ofstream(with) << study << "imaging:\n" << indented;
  const RunResult sim = RunThrowcam("simulate " + with.string() + " --quiet --out " +
                                    (work_ / "sim").string());
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
}

TEST_F(Cli, CheckModelComparesTheModelWithTheImagePipeline) {
  const fs::path out = work_ / "check";
  const RunResult r = RunThrowcam("check-model " + SmallScene(work_, 2) +
                                  " --poses 4 --throws 2 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Spearman rank correlation"), std::string::npos) << r.out;
  const auto table = ReadCsv(out / "model_check.csv");
  ASSERT_GE(table.size(), 4u);
  EXPECT_EQ(table[0][7], "ratio");
  EXPECT_EQ(table[0].back(), "measured_lost_frames");
  EXPECT_FALSE(ReadCsv(out / "on_axis_bias.csv").empty());
  EXPECT_NE(ReadFile(out / "summary.json").find("spearman_rank_correlation"), std::string::npos);
}

TEST_F(Cli, SubsetsScoresThePapersSetsAndNamesItsOwnFlags) {
  const fs::path out = work_ / "subsets";
  RunResult r = RunThrowcam("subsets " + PaperScene() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("best of size 3: C1+C3+C4 (exhaustive)"), std::string::npos) << r.out;
  EXPECT_EQ(ReadCsv(out / "subsets.csv").size(), 1u + 6 + 4 + 1);
  r = RunThrowcam("subsets " + PaperScene() + " --min-size 3 --max-size 2 --out " +
                  (work_ / "bad").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "--max-size: must be at least --min-size (3)\n");
  EXPECT_FALSE(fs::exists(work_ / "bad"));
}

TEST_F(Cli, AnUnknownPredictionCameraIsTheStudyFieldsErrorAndLeavesNothingBehind) {
  std::string text = ReadFile(SmallScene(work_, 2));
  text += "prediction:\n  throws: 10\n  test_sets: [5]\n  cameras: [C1, C9]\n";
  const fs::path study = work_ / "c9.yaml";
  std::ofstream(study) << text;
  const fs::path runs = work_ / "runs";
  fs::create_directories(runs);
  const RunResult r = RunThrowcam("dataset " + study.string() + " --sensor analytic --out " +
                                  (runs / "ds").string());
  EXPECT_EQ(r.exit_code, 2);
  // At the field, line and column of 'C9' in the study: its last line.
  const int last_line = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_EQ(r.err, study.string() + ":" + std::to_string(last_line) +
                       ":17: no camera named 'C9' in the study (cameras: C1, C2, C3, C4)\n");
  EXPECT_TRUE(Empty(runs)) << "no output, no partial folder, no checkpoint";
}

TEST_F(Cli, AStudyFieldErrorFoundDuringARunNamesTheFieldAndRemovesTheCheckpoint) {
  // A background image that is there but not an image is found only when the dataset starts
  // observing, after its checkpoint folder was made.
  std::string text = ReadFile(SmallScene(work_, 2));
  text += "imaging:\n  render:\n    background: 'bg-{camera}.png'\n"
          "prediction:\n  throws: 10\n  test_sets: [5]\n";
  const fs::path study = work_ / "bg.yaml";
  std::ofstream(study) << text;
  for (const char* c : {"C1", "C2", "C3", "C4"}) {
    std::ofstream(work_ / (std::string("bg-") + c + ".png")) << "not a picture";
  }
  const fs::path runs = work_ / "runs";
  fs::create_directories(runs);
  const RunResult r = RunThrowcam("dataset " + study.string() + " --sensor image --out " +
                                  (runs / "ds").string());
  EXPECT_EQ(r.exit_code, 2);
  const int line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) - 3;
  EXPECT_EQ(r.err.rfind(study.string() + ":" + std::to_string(line) + ":17: "
                        "'imaging.render.background' of camera 'C1': ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("not a PNG, JPEG, BMP or PNM image"), std::string::npos) << r.err;
  EXPECT_TRUE(Empty(runs)) << "a failed run leaves no output and no checkpoint";
  // A missing one is found by the loader, before any work.
  fs::remove(work_ / "bg-C3.png");
  const RunResult missing = RunThrowcam("simulate " + study.string() + " --out " +
                                        (runs / "sim").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find(":" + std::to_string(line) + ":17: no background image"),
            std::string::npos) << missing.err;
  EXPECT_TRUE(Empty(runs));
}

TEST_F(Cli, PredictWritesItsPredictionsLikeEveryCommand) {
  const fs::path render = work_ / "render";
  ASSERT_EQ(RunThrowcam("simulate " + SmallScene(work_, 1) + " --quiet --out " + render.string())
                .exit_code,
            0);
  // The flown positions of throw 0 as observed positions.
  std::string observed = "frame,x_m,y_m,z_m\n";
  const auto rows = ReadCsv(render / "trajectory.csv");
  for (size_t i = 1; i <= 12; ++i) {
    observed += rows[i][1] + "," + rows[i][3] + "," + rows[i][4] + "," + rows[i][5] + "\n";
  }
  std::ofstream(work_ / "observed.csv") << observed;
  const fs::path out = work_ / "predict";
  RunResult r = RunThrowcam("predict " + SmallScene(work_, 1) + " --observed " +
                            (work_ / "observed.csv").string() + " --models physics,parabola --out " +
                            out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadCsv(out / "predictions.csv").size(), 1u + 2 * 5);
  EXPECT_NE(ReadFile(out / "summary.json").find("catch_point_m"), std::string::npos);
  r = RunThrowcam("predict " + SmallScene(work_, 1) + " --quiet --observed " +
                  (work_ / "observed.csv").string() + " --out " + (work_ / "q").string());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "") << "--quiet prints nothing";
}

TEST_F(Cli, EveryStudyCommandTakesTheSharedFlagsOnce) {
  for (const char* command : {"simulate", "render", "observe", "track", "calibrate-noise",
                              "check-model", "grid", "plan", "subsets", "dataset", "train",
                              "evaluate", "predict"}) {
    const RunResult r = RunThrowcam(std::string(command) + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.out.find("--out"), std::string::npos) << command;
    EXPECT_NE(r.out.find("--quiet"), std::string::npos) << command;
    EXPECT_EQ(r.out.find("--pipeline"), std::string::npos) << command << ": one flag, --sensor";
  }
  const RunResult r = RunThrowcam("observe " + PaperScene() + " --sensor magic");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--sensor"), std::string::npos) << r.err;
}

}  // namespace
