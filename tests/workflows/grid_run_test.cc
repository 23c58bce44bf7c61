// The grid workflow: the checkpoint's points are read back (and a line a kill cut short is
// scored again), shards merge into the result of one run, and an infeasible grid is the
// study's error.
#include "workflows/grid_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "studies/study_loader.h"
#include "tests/workflows/test_studies.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(GridRun, ResumeTakesTheCheckpointsPointsAndScoresOnlyTheRest) {
  const Study study = PaperScene(3);
  GridRunOptions options;
  options.spacing_mm = 1000;
  const GridRun fresh = RunGrid(study, options);
  // A checkpoint of this study holding: a fake value for the first feasible point, and a
  // line cut short for the second.
  std::vector<const GridRecord*> feasible;
  for (const GridRecord& r : fresh.result.records)
    if (r.feasibility == Feasibility::kOk) feasible.push_back(&r);
  ASSERT_GE(feasible.size(), 2u);
  auto key = [](const Vec3& p) {
    return std::to_string(std::llround(p.x() * 1e6)) + "," + std::to_string(std::llround(p.y() * 1e6)) +
           "," + std::to_string(std::llround(p.z() * 1e6));
  };
  options.checkpoint = TempDir("grid_checkpoint");
  fs::create_directories(options.checkpoint);
  std::ofstream(options.checkpoint / "study.resolved.yaml")
      << ResolvedStudyYaml(study) + "# sensor: analytic\n";
  std::ofstream(options.checkpoint / "points.csv")
      << key(feasible[0]->position_m) << ",ok,123,1,2,3,4,0,end\n"
      << key(feasible[1]->position_m) << ",ok,99,1,2";
  options.resume = true;
  const GridRun resumed = RunGrid(study, options);
  EXPECT_FALSE(fs::exists(options.checkpoint));
  ASSERT_EQ(resumed.result.records.size(), fresh.result.records.size());
  for (size_t i = 0; i < fresh.result.records.size(); ++i) {
    const GridRecord& a = fresh.result.records[i];
    const GridRecord& b = resumed.result.records[i];
    if (&a == feasible[0]) {
      EXPECT_EQ(b.value.total_mm, 123.0) << "taken from the checkpoint, not scored again";
    } else {
      EXPECT_EQ(a.value.total_mm, b.value.total_mm) << i;
    }
  }
}

TEST(GridRun, ACheckpointOfAnotherStudyIsRefusedAndKept) {
  GridRunOptions options;
  options.spacing_mm = 1000;
  options.checkpoint = TempDir("grid_other_checkpoint");
  fs::create_directories(options.checkpoint);
  std::ofstream(options.checkpoint / "study.resolved.yaml") << "name: another\n";
  options.resume = true;
  EXPECT_THROW(RunGrid(PaperScene(3), options), InputError);
  EXPECT_TRUE(fs::exists(options.checkpoint / "study.resolved.yaml"));
  fs::remove_all(options.checkpoint);
}

TEST(GridRun, ShardsMergeIntoTheResultOfOneRun) {
  const Study study = PaperScene(3);
  GridRunOptions options;
  options.spacing_mm = 500;
  const GridRun whole = RunGrid(study, options);
  const fs::path root = TempDir("grid_shards");
  std::vector<fs::path> folders;
  options.shard.count = 3;
  for (int i = 2; i >= 0; --i) {  // any order
    options.shard.index = i;
    const GridShard shard = RunGridShard(study, options);
    const fs::path dir = root / std::to_string(i);
    fs::create_directories(dir);
    std::ofstream(dir / "shard.csv") << GridShardTable(shard);
    std::ofstream(dir / "shard.yaml") << ShardInfoYaml(GridShardInfo(shard, 2));
    std::ofstream(dir / "study.resolved.yaml") << ResolvedStudyYaml(study);
    folders.push_back(dir);
  }
  const GridMerge merged = MergeGridShards(ReadShardSet(folders));
  ASSERT_EQ(merged.run.result.records.size(), whole.result.records.size());
  for (size_t i = 0; i < whole.result.records.size(); ++i) {
    EXPECT_EQ(merged.run.result.records[i].feasibility, whole.result.records[i].feasibility);
    EXPECT_EQ(merged.run.result.records[i].value.total_mm, whole.result.records[i].value.total_mm);
  }
  EXPECT_EQ(merged.run.result.best, whole.result.best);
  EXPECT_EQ(merged.run.best_total, whole.best_total);
  // A missing shard is named.
  folders.pop_back();
  try {
    ReadShardSet(folders);
    ADD_FAILURE() << "merged without shard 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("shard 0 of 3 is missing"), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

TEST(GridRun, NoFeasiblePointIsThePlannerSectionsError) {
  const Study study = PaperScene(3, "planner:\n  catch_clearance_m: 100\n");
  try {
    RunGrid(study, {});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "scene.yaml");
    EXPECT_GT(e.where().line, 0) << "at the planner section: " << e.what();
  }
}

}  // namespace
}  // namespace throwcam
