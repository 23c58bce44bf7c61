// The grid workflow: the paper's single-camera search (Algorithms 1, 2, 4) or a dense grid,
// each point one camera aimed at the launch point and scored by the analytic objective or
// through the image pipeline. Scored points are checkpointed so that a killed run resumes;
// a dense grid can be split into shards (points i, i + N, ...) that run apart and merge into
// exactly the result of one run.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "imaging/sensor_kind.h"
#include "planner/grid_search.h"
#include "studies/study_loader.h"
#include "workflows/progress.h"
#include "workflows/shard.h"

namespace throwcam {

struct GridRunOptions {
  int spacing_mm = 0;  // 0: the paper's 500 -> 250 -> 100 mm stages; else one dense grid
  SensorKind sensor = SensorKind::kAnalytic;
  int threads = 2;
  ShardSpec shard;  // a dense grid's points shard.index + k * shard.count
  std::filesystem::path checkpoint;  // folder for scored points; empty: none
  bool resume = false;               // reuse the points in the checkpoint
  ProgressFn progress;
};

struct GridRun {
  GridSearchResult result;
  int spacing_mm = 0;
  int objective_throws = 0;
  Vec3 aim_m = Vec3::Zero();
  int best_total = -1;  // into result.records: the least total error
  std::string SearchLabel() const;
};

// A dense grid scores one camera at each point on the objective's throws and keeps each
// point's record: InputError at `spacing_flag`, with the figure, when points x throws x frames
// is more camera frames than `max_work` (`work_flag` and the figure lift it).
void CheckDenseGridWork(const Study& study, int spacing_mm, double max_work,
                        const std::string& spacing_flag, const std::string& work_flag);

// The whole grid. InputError at the study's planner section when no point is feasible.
GridRun RunGrid(const Study& study, const GridRunOptions& options);

// One shard of a dense grid: its points' indices in the whole grid and their records.
struct GridShard {
  int spacing_mm = 0;
  ShardSpec shard;
  size_t grid_points = 0;
  std::vector<size_t> points;
  std::vector<GridRecord> records;
};
GridShard RunGridShard(const Study& study, const GridRunOptions& options);
// The two files of a shard folder that MergeGridShards reads back, beside the shard's
// study.resolved.yaml: shard.csv (every record at full precision) and shard.yaml (the split).
std::string GridShardTable(const GridShard& shard);
ShardInfo GridShardInfo(const GridShard& shard, int threads);

struct GridMerge {
  LoadedStudy study;  // the study the shards ran, from their resolved copy
  GridRun run;
};
// Joins the shard folders of a dense grid (ReadShardSet); InputError at the file and field at
// fault when they do not make one grid (another study or split, a shard missing or given
// twice, damaged tables).
GridMerge MergeGridShards(const ShardSet& set);

// The objective of one camera aimed at `aim` from `position` measured through the image
// pipeline on the objective's throws (what --sensor image scores).
ObjectiveValue ImagePipelineValue(const Study& study, const Camera& camera);

}  // namespace throwcam
