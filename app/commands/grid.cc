// throwcam grid: the paper's single-camera grid search (Algorithms 1, 2, 4) or a dense grid,
// one machine's shard of it, and the merge of the shards into the result of one run.
#include <chrono>
#include <iostream>

#include "app/commands.h"
#include "imaging/trajectory_errors.h"
#include "studies/csv_writer.h"

namespace throwcam {
namespace {

using Clock = std::chrono::steady_clock;

// "1-5": the frames of sub-trajectory s, 1-based (Algorithm 2).
std::string SubFrames(const Study& study, size_t s) {
  const auto ranges = SubTrajectoryRanges(study.capture.frames);
  return std::to_string(ranges[s].first + 1) + "-" + std::to_string(ranges[s].second);
}

void PrintGrid(const Study& study, const GridRun& run, double wall_s) {
  const GridSearchResult& result = run.result;
  std::cout << run.SearchLabel() << " grid: " << result.evaluations << " evaluations in " << wall_s
            << " s\n";
  if (study.planner.objective == PlanObjective::kCatch) {
    // The catch has no sub-trajectories: one best placement.
    const GridRecord& top = result.records[static_cast<size_t>(run.best_total)];
    const std::array<long, 3> p = Millimetres(top.position_m);
    std::cout << Format(
        "best for the catch after frame %d: (%ld, %ld, %ld) mm, catch-point error "
        "%.4f mm\n",
        study.planner.decision_frame, p[0], p[1], p[2], top.value.total_mm);
    return;
  }
  for (size_t s = 0; s < 4; ++s) {
    const GridRecord& r = result.records[static_cast<size_t>(result.best[s])];
    const std::array<long, 3> p = Millimetres(r.position_m);
    std::cout << Format(
        "best for frames %-5s: (%5ld, %5ld, %5ld) mm, sub-trajectory error %.2f mm, total %.2f "
        "mm\n",
        SubFrames(study, s).c_str(), p[0], p[1], p[2], r.value.sub_mm[s], r.value.total_mm);
  }
  const GridRecord& top = result.records[static_cast<size_t>(run.best_total)];
  const std::array<long, 3> p = Millimetres(top.position_m);
  std::cout << Format("best total: (%ld, %ld, %ld) mm, %.2f mm\n", p[0], p[1], p[2],
                      top.value.total_mm);
}

struct GridArgs {
  StudyArgs study;
  GridRunOptions options;
  std::string shard;
};

int RunShard(CommandRun& run, const GridRunOptions& options, Clock::time_point start) {
  const Study& study = run.study();
  const GridShard shard = RunGridShard(study, options);
  run.out().WriteText("shard.csv", GridShardTable(shard));
  nlohmann::json summary;
  summary["command"] = "grid";
  summary["study"] = study.name;
  summary["search"] = "dense " + std::to_string(options.spacing_mm) + " mm";
  summary["spacing_mm"] = options.spacing_mm;
  summary["shard"] = {{"index", options.shard.index}, {"count", options.shard.count}};
  summary["points"] = shard.records.size();
  summary["grid_points"] = shard.grid_points;
  summary["wall_s"] = SecondsSince(start);
  WriteShardInfo(
      run.out(), GridShardInfo(shard, options.threads), run.quiet(),
      Format("%zu of %zu grid points (i, i + N, ...)", shard.records.size(), shard.grid_points));
  run.Finish(summary);
  return 0;
}

int Run(const GridArgs& a) {
  const auto start = Clock::now();
  GridRunOptions options = a.options;
  options.shard = ParseShard(a.shard);
  if (options.spacing_mm != 0 && options.spacing_mm < 10) {
    throw InputError({"--spacing-mm", 0, 0}, "must be 0 (the paper's stages) or at least 10");
  }
  if (options.shard.split() && options.spacing_mm == 0) {
    throw InputError({"--shard", 0, 0},
                     "only a dense grid (--spacing-mm) can be split; the paper's stages depend "
                     "on each other");
  }
  StudyArgs study_args = a.study;
  const bool sharded = options.shard.split();
  CommandRun run(study_args, sharded ? options.shard.FolderName("grid") : "grid");
  if (options.spacing_mm != 0) {
    CheckDenseGridWork(run.study(), options.spacing_mm, a.study.max_work, "--spacing-mm",
                       "--max-work ");
  }
  options.checkpoint = run.CheckpointPath();
  options.progress = run.progress();
  if (sharded) return RunShard(run, options, start);
  const GridRun grid = RunGrid(run.study(), options);
  const double wall_s = SecondsSince(start);
  WriteGrid(run.out(), run.study(), grid, wall_s);
  run.Commit();
  if (!run.quiet()) PrintGrid(run.study(), grid, wall_s);
  run.SayWrote();
  return 0;
}

}  // namespace

void MergeGrid(const ShardSet& set, OutputDir& out, bool quiet) {
  const auto start = Clock::now();
  const GridMerge merge = MergeGridShards(set);
  const double wall_s = SecondsSince(start);
  WriteGrid(out, merge.study.study, merge.run, wall_s);
  if (!quiet) PrintGrid(merge.study.study, merge.run, wall_s);
}

void WriteGrid(OutputDir& out, const Study& study, const GridRun& run, double wall_s) {
  const GridSearchResult& result = run.result;
  CsvWriter records(
      "stage,x_mm,y_mm,z_mm,feasibility,total_error_mm,sub1_error_mm,sub2_error_mm,"
      "sub3_error_mm,sub4_error_mm,lost_frames");
  // The catch's micrometres keep their digits.
  const int digits = study.planner.objective == PlanObjective::kCatch ? 6 : 3;
  for (const GridRecord& r : result.records) {
    records.Int(r.stage);
    for (long v : Millimetres(r.position_m)) records.Int(v);
    records.Text(ToString(r.feasibility));
    if (r.feasibility == Feasibility::kOk) {
      records.Fixed(r.value.total_mm, digits);
      for (double e : r.value.sub_mm) records.Fixed(e, digits);
      records.Fixed(r.value.lost_frames, 2);
    } else {
      for (int k = 0; k < 6; ++k) records.Text("");
    }
    records.EndRow();
  }
  CsvWriter best("sub_trajectory,frames,x_mm,y_mm,z_mm,sub_error_mm,total_error_mm");
  nlohmann::json best_json = nlohmann::json::array();
  for (size_t s = 0; s < 4; ++s) {
    const GridRecord& r = result.records[static_cast<size_t>(result.best[s])];
    const std::string frames = SubFrames(study, s);
    best.Int(static_cast<long long>(s + 1)).Text(frames);
    for (long v : Millimetres(r.position_m)) best.Int(v);
    best.Fixed(r.value.sub_mm[s], digits).Fixed(r.value.total_mm, digits).EndRow();
    const std::array<long, 3> p = Millimetres(r.position_m);
    best_json.push_back({{"sub_trajectory", s + 1},
                         {"frames", frames},
                         {"position_mm", {p[0], p[1], p[2]}},
                         {"sub_error_mm", r.value.sub_mm[s]},
                         {"total_error_mm", r.value.total_mm}});
  }
  out.WriteText("grid.csv", records.str());
  out.WriteText("best.csv", best.str());
  const GridRecord& top = result.records[static_cast<size_t>(run.best_total)];
  nlohmann::json summary;
  summary["command"] = "grid";
  summary["study"] = study.name;
  summary["search"] = run.SearchLabel();
  summary["evaluations"] = result.evaluations;
  summary["points"] = result.records.size();
  summary["wall_s"] = wall_s;
  summary["objective_throws"] = run.objective_throws;
  // With objective catch, every sub-trajectory's row is the catch's one best placement.
  if (study.planner.objective == PlanObjective::kCatch) {
    summary["objective"] = ToString(study.planner.objective);
    summary["decision_frame"] = study.planner.decision_frame;
  }
  summary["total_error_mm"] = top.value.total_mm;
  summary["poses"] = {{{"position_m", JsonVec(top.position_m)}, {"look_at_m", JsonVec(run.aim_m)}}};
  summary["best_per_sub_trajectory"] = best_json;
  WriteStandardFiles(out, study, summary);
}

Command GridCommand() {
  return {"grid",
          "the paper's single-camera grid search (500, 250, 100 mm) or a dense grid, on the "
          "analytic error model",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<GridArgs>();
            AddStudyArgs(cmd, a->study);
            AddObjectiveArgs(cmd, a->study);
            cmd.add_option("--spacing-mm", a->options.spacing_mm,
                           "one dense grid at this spacing instead of the paper's stages")
                ->check(CLI::Range(0, 100000));
            AddSensor(cmd, a->options.sensor);
            AddThreads(cmd, a->options.threads);
            AddShard(cmd, a->shard, "points of a dense grid");
            AddResume(cmd, a->options.resume);
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam
