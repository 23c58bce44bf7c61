// A plan folder's plan.yaml, read back for the commands that show or export a plan: what plan
// writes loads as it was written, and a bad file is one message at its line and field.
#include "studies/plan_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "studies/study_loader.h"
#include "tests/app/cli_support.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

class PlanFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("throwcam-plan-file-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The error of loading `text` as plan.yaml; fails the test if it loads.
  std::string ErrorOf(const std::string& text) {
    std::ofstream(dir_ / "plan.yaml") << text;
    try {
      LoadPlanCameras(dir_.string(), study_);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "loaded without error";
    return "";
  }

  Study study_ = LoadStudyFromString(throwcam_cli::PaperSceneText(), "scene.yaml").study;
  fs::path dir_;
};

TEST_F(PlanFile, ReadsWhatPlanWrites) {
  std::ofstream(dir_ / "plan.yaml")
      << "# Cameras chosen by throwcam plan; paste into a study.\ncameras:\n"
         "  - name: P1\n    position_m: [0.048840084815635273, -0.17412374494274435, 0.0258919231063391]\n"
         "    yaw_deg: -20.320396415928254\n    pitch_deg: -7.191369051402704\n    roll_deg: 0.0\n"
         "  - name: P2\n    position_m: [1.5, 0.1, -0.2]\n    yaw_deg: -46.6\n    pitch_deg: -1.9\n";
  const std::vector<CameraSpec> plan = LoadPlanCameras(dir_.string(), study_);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].name, "P1");
  EXPECT_EQ(plan[0].position_m.x(), 0.048840084815635273);
  EXPECT_EQ(*plan[0].yaw_deg, -20.320396415928254);
  EXPECT_EQ(plan[1].position_m, Vec3(1.5, 0.1, -0.2));
  // The file itself may be given instead of its folder.
  EXPECT_EQ(LoadPlanCameras((dir_ / "plan.yaml").string(), study_).size(), 2u);
}

TEST_F(PlanFile, ABadPlanIsOneMessageAtItsLine) {
  const std::string file = (dir_ / "plan.yaml").string();
  EXPECT_EQ(ErrorOf("cameras:\n  - name: C1\n    position_m: [0, 0, 0]\n    yaw_deg: 1\n"
                    "    pitch_deg: 2\n"),
            file + ":2:11: camera name 'C1' is also a camera of the study 'paper-scene'");
  EXPECT_EQ(ErrorOf("cameras:\n  - name: P1\n    position_m: [0, 0, 0]\n    yaw_deg: 1\n"),
            file + ":2:5: camera 'P1' needs look_at_m, or yaw_deg and pitch_deg");
  const std::string unknown = ErrorOf("cameras:\n  - name: P1\n    position: [0, 0, 0]\n");
  EXPECT_EQ(unknown.rfind(file + ":3:5: unknown key 'position' in 'cameras[0]' (known: ", 0), 0u)
      << unknown;
  EXPECT_NE(unknown.find(" position_m, "), std::string::npos) << unknown;
  EXPECT_EQ(ErrorOf("cameras: []\n"), file + ":1:10: the plan has no cameras");
  EXPECT_EQ(ErrorOf("cameras: [\n"), file + ":2:1: YAML syntax error: end of sequence flow not found");
  fs::remove(dir_ / "plan.yaml");
  try {
    LoadPlanCameras(dir_.string(), study_);
    ADD_FAILURE() << "a folder without plan.yaml loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace throwcam
