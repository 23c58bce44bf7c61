// The plan workflow: its validation's prediction is the analytic objective of the same fresh
// throws, computed apart; subsets score as the objective does.
#include "workflows/plan.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dynamics/cvode_integrator.h"
#include "tests/workflows/test_studies.h"
#include "studies/study_loader.h"
#include "workflows/observed_camera.h"
#include "workflows/parts.h"
#include "workflows/planning.h"
#include "workflows/subsets.h"

namespace throwcam {
namespace {

TEST(Plan, ValidationPredictsWhatTheObjectiveGivesOnTheSameFreshThrows) {
  const Study study = PaperScene(12);
  PlanOptions options;
  options.cameras = 2;
  options.aim = Aim::kFree;
  options.validate_throws = 3;
  const PlanResult plan = PlanCameras(study, options);
  ASSERT_EQ(plan.cameras.size(), 2u);
  ASSERT_TRUE(plan.validation.has_value());
  EXPECT_EQ(plan.validation->first_throw, study.planner.objective_throws);
  // The fresh throws flown apart and scored by the objective with the study's own margin.
  CvodeIntegrator integrator;
  std::vector<Trajectory> fresh;
  for (int i = 0; i < 3; ++i) {
    fresh.push_back(integrator.Fly(DrawThrow(study.launch, study.object, 42, 10 + i),
                                   study.environment, study.capture));
  }
  const TrajectoryObjective objective(fresh, study.object.radius_m, study.imaging.noise_model,
                                      study.planner.lost_frame_penalty_mm, StudyScene(study));
  std::vector<Camera> cameras;
  for (const CameraSpec& spec : plan.cameras) cameras.push_back(MakeCamera(spec, study.sensor));
  EXPECT_NEAR(plan.validation->predicted_total_error_mm, objective.Evaluate(cameras).total_mm,
              1e-9);
  // The search's own score is the objective's over its throws.
  EXPECT_NEAR(plan.search.total_error_mm, MakeObjective(study)->Evaluate(cameras).total_mm, 1e-9);
}

// The search holds every view within planner.pose_tolerance: the paper scene's one-camera
// plan (its views a needle of the search box) mounted anywhere within it loses no frame and
// stays within 1.5 times its nominal error. Searched on the nominal objective, the same plan
// rests on views a mounting 10 mm or 0.5 degrees off loses.
TEST(Plan, APlanHoldsWithinTheMountingTolerance) {
  const Study study = PaperScene(12);
  PlanOptions options;
  options.validate_throws = 0;
  const PlanResult plan = PlanCameras(study, options);
  EXPECT_GT(plan.tolerance.mountings, 12);
  EXPECT_EQ(plan.tolerance.nominal.lost_frames, 0.0);
  EXPECT_EQ(plan.tolerance.worst.lost_frames, 0.0);
  EXPECT_LE(plan.tolerance.worst.total_mm, 1.5 * plan.tolerance.nominal.total_mm);
  // The nominal view is what the search's objective gives where no view is at risk.
  EXPECT_NEAR(plan.tolerance.nominal.total_mm, plan.search.total_error_mm, 1e-9);

  const PlanResult fragile = PlanCameras(AtNominalMounting(study), options);
  std::vector<Camera> cameras;
  for (const PlannedCamera& p : fragile.search.cameras) cameras.push_back(p.camera);
  const ToleranceCheck mounted =
      CheckMountingTolerance(*MakeObjective(AtNominalMounting(study)), cameras,
                             study.planner.pose_tolerance, 1);
  EXPECT_LT(mounted.nominal.total_mm, plan.tolerance.nominal.total_mm);
  EXPECT_GE(mounted.worst.lost_frames, 1.0);
}

// The plant study with seed 10, no mounting tolerance held by the search and no planning for
// the launch's spread: its one-camera plan loses frames on 40 fresh throws (the view only just
// works); the second round, its margin doubled, validates on 40 throws that the first did not
// see. With one round the plan is the first, reported as not validated.
TEST(Plan, APlanThatLosesAFrameIsSearchedAgainOnFreshThrows) {
  std::ifstream in(std::string(THROWCAM_SOURCE_DIR) + "/studies/plant/cell.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("seed: 7"), 7, "seed: 10");
  yaml.replace(yaml.find("  objective_throws: 12"), 22,
               "  objective_throws: 12\n  pose_tolerance: {position_m: 0, angle_deg: 0}\n"
               "  plan_for_spread: false");
  yaml.replace(yaml.find("plant_file: cell-plant.yaml"), 27,
               "plant_file: " + std::string(THROWCAM_SOURCE_DIR) + "/studies/plant/cell-plant.yaml");
  const Study study = LoadStudyFromString(WithIdealRig(yaml), "cell.yaml").study;
  PlanOptions options;
  options.validate_throws = 40;
  const PlanResult plan = PlanCameras(study, options);
  ASSERT_EQ(plan.rounds.size(), 2u);
  EXPECT_FALSE(plan.rounds[0].validated);
  ASSERT_TRUE(plan.rounds[0].validation.has_value());
  EXPECT_GT(plan.rounds[0].validation->measured_lost_frames, 0);
  EXPECT_EQ(plan.rounds[0].view_margin_px, study.planner.view_margin_px);
  EXPECT_EQ(plan.rounds[1].view_margin_px, 2 * study.planner.view_margin_px);
  EXPECT_TRUE(plan.rounds[1].validated);
  EXPECT_TRUE(plan.validated);
  ASSERT_TRUE(plan.validation.has_value());
  EXPECT_EQ(plan.validation->measured_lost_frames, 0);
  EXPECT_TRUE(Validates(*plan.validation));
  EXPECT_EQ(plan.validation->first_throw, study.planner.objective_throws + 40);
  EXPECT_EQ(plan.cameras.front().position_m, plan.rounds[1].cameras.front().position_m);

  options.rounds = 1;
  const PlanResult once = PlanCameras(study, options);
  EXPECT_FALSE(once.validated);
  ASSERT_EQ(once.rounds.size(), 1u);
  EXPECT_EQ(once.cameras.front().position_m, plan.rounds[0].cameras.front().position_m);
}

TEST(Plan, NoFeasiblePlacementIsThePlannerSectionsError) {
  const Study study = PaperScene(3, "planner:\n  catch_clearance_m: 100\n");
  PlanOptions options;
  options.validate_throws = 0;
  try {
    PlanCameras(study, options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_GT(e.where().line, 0) << e.what();
    EXPECT_NE(std::string(e.what()).find("no feasible placement"), std::string::npos);
  }
}

TEST(Subsets, ScoresAreTheObjectivesAndGreedyFindsThePapersBestSet) {
  const Study study = PaperScene(5);
  SubsetsOptions options;
  options.min_size = 2;
  options.max_size = 4;
  const SubsetsResult r = ScoreSubsets(study, options);
  EXPECT_EQ(r.subsets.size(), 6u + 4u + 1u);  // C(4,2) + C(4,3) + C(4,4)
  const std::vector<Camera> all = study.MakeCameras();
  const TrajectoryObjective objective = MakeTrajectoryObjective(study);
  for (const SubsetScore& s : r.subsets) {
    std::vector<Camera> chosen;
    for (int i : s.cameras) chosen.push_back(all[static_cast<size_t>(i)]);
    EXPECT_EQ(s.value.total_mm, objective.Evaluate(chosen).total_mm) << s.names;
  }
  ASSERT_EQ(r.best.size(), 3u);
  EXPECT_EQ(r.best[1].names, "C1+C3+C4");
  for (const SubsetSizeBest& b : r.best) {
    EXPECT_TRUE(b.exhaustive);
    EXPECT_EQ(b.greedy_total_error_mm, b.total_error_mm) << b.size;
  }
}

TEST(Subsets, OneCameraIsTheCamerasFieldsError) {
  std::string text = PaperSceneText(3);
  text = text.substr(0, text.find("  - name: C2"));
  const Study study = LoadStudyFromString(text, "one.yaml").study;
  try {
    ScoreSubsets(study, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "one.yaml");
    EXPECT_GT(e.where().line, 0) << e.what();
  }
}

}  // namespace
}  // namespace throwcam

namespace throwcam {
namespace {

// The planner's objective for a part judges its frames as the camera takes them: with a 1 ms
// exposure the thrown cylinder's frames are blurred, they say less about its pose, and the
// catch pose the study's cameras predict is worse than with still frames; without an
// exposure the flights carry no motion at all.
TEST(PartObjective, ABlurredStudysCatchPoseIsWorseThanItsStillOne) {
  const std::string dir = std::string(THROWCAM_SOURCE_DIR) + "/studies/parts/";
  const Study still = LoadStudy(dir + "cylinder.yaml").study;
  const Study blurred = LoadStudy(dir + "cylinder-blur.yaml").study;
  const PartCatchObjective a = MakePartObjective(still, PartOfStudy(still), 1);
  const PartCatchObjective b = MakePartObjective(blurred, PartOfStudy(blurred), 1);
  EXPECT_TRUE(a.flights()[0].exposures.empty());
  ASSERT_EQ(b.flights()[0].exposures.size(), b.flights()[0].poses.size());
  EXPECT_NEAR(b.flights()[0].exposures[3].velocity_m_s.norm(), 11.0, 0.5);
  const std::vector<Camera> cameras = still.MakeCameras();
  const CatchPoseForecast fa = a.Forecast(cameras, 0);
  const CatchPoseForecast fb = b.Forecast(cameras, 0);
  ASSERT_TRUE(fa.determined);
  ASSERT_TRUE(fb.determined);
  std::printf("catch pose at the gripper's tolerances: still %.4f mm, 1 ms exposure %.4f mm\n",
              fa.weighted_mm, fb.weighted_mm);
  EXPECT_GT(fb.weighted_mm, 1.02 * fa.weighted_mm);
  EXPECT_GT(fb.position_mm, fa.position_mm);
}

}  // namespace
}  // namespace throwcam
