// throwcam check-model: the analytic error model against the image pipeline over random
// single-camera poses, and the paper's on-axis size formula against the exact geometry.
#include <iostream>

#include "app/commands.h"
#include "studies/csv_writer.h"
#include "workflows/check_model.h"
#include "workflows/parts.h"

namespace throwcam {

void WritePartCheck(OutputDir& out, const PartCheck& c) {
  CsvWriter table(
      "throw,frame,x_m,y_m,z_m,cameras,predicted_position_mm,measured_position_mm,position_ratio,"
      "predicted_orientation_deg,measured_orientation_deg,orientation_ratio,cold_starts");
  for (const PartPoseCheck& p : c.poses) {
    table.Int(p.throw_index).Int(p.frame).Fixed(p.position_m.x(), 4).Fixed(p.position_m.y(), 4);
    table.Fixed(p.position_m.z(), 4).Int(p.cameras).Fixed(p.predicted_position_mm, 4);
    table.Fixed(p.measured_position_mm, 4).Fixed(p.PositionRatio(), 3);
    table.Fixed(p.predicted_orientation_deg, 4).Fixed(p.measured_orientation_deg, 4);
    table.Fixed(p.OrientationRatio(), 3).Int(p.cold_starts).EndRow();
  }
  out.WriteText("part_check.csv", table.str());
  CsvWriter catches("throw,draw,frames,x_error_mm,z_error_mm,orientation_error_deg,nees");
  for (const PartCatchCheck& k : c.catches) {
    catches.Int(k.throw_index).Int(k.draw).Int(k.frames).Fixed(k.x_error_mm, 5);
    catches.Fixed(k.z_error_mm, 5).Fixed(k.orientation_error_deg, 5).Fixed(k.nees, 3).EndRow();
  }
  out.WriteText("catch.csv", catches.str());
  const ShapeSpec& shape = *c.checked.object.shape;
  nlohmann::json summary;
  summary["command"] = "check-model";
  summary["study"] = c.checked.name;
  summary["shape"] = ToString(shape.kind);
  summary["throws"] = c.checked.launch.throws;
  summary["poses"] = c.poses.size();
  summary["fits"] = c.fits;
  summary["cold_starts"] = c.cold_starts;
  summary["roll_unobservable"] = c.roll_unobservable;
  summary["position_ratio_measured_over_predicted"] = {
      {"median", c.position_ratio_median}, {"min", c.position_ratio_min}, {"max", c.position_ratio_max}};
  summary["orientation_ratio_measured_over_predicted"] = {{"median", c.orientation_ratio_median},
                                                          {"min", c.orientation_ratio_min},
                                                          {"max", c.orientation_ratio_max}};
  summary["catch"] = {
      {"decision_frame", c.decision_frame},
      {"estimates", c.catch_estimates},
      {"nees_within_chi2_95", c.catch_nees_within},
      {"nees_within_share", c.catch_estimates > 0 ? double(c.catch_nees_within) / c.catch_estimates : 0.0},
      {"nees_mean", c.catch_nees_mean},
      {"nees_dof", c.catch_dof},
      {"measured_position_mm", c.measured_catch_position_mm},
      {"predicted_position_mm", c.predicted_catch_position_mm},
      {"measured_orientation_deg", c.measured_catch_orientation_deg},
      {"predicted_orientation_deg", c.predicted_catch_orientation_deg},
      {"measured_weighted_mm", c.measured_catch_weighted_mm},
      {"predicted_weighted_mm", c.predicted_catch_weighted_mm}};
  summary["nees_mean"] = {{"position", c.position_nees},
                          {"position_dof", 3},
                          {"orientation", c.orientation_nees},
                          {"orientation_dof", c.roll_unobservable ? 2 : 3}};
  WriteStandardFiles(out, c.checked, summary);
}

namespace {

struct CheckArgs {
  StudyArgs study;
  CheckModelOptions options;
  std::string shard;
  int draws = 4;  // a part's noise draws per throw
  bool poses_given = false;
  bool rigs_given = false;
};

void PrintPartCheck(const PartCheck& c) {
  std::cout << Format(
      "%s: %zu poses over %d throws, %d fits (%d from the silhouettes alone): measured / model "
      "position error median %.2f (%.2f-%.2f), orientation %.2f (%.2f-%.2f); NEES %.2f (3), "
      "%.2f (%d)%s\n",
      std::string(ToString(c.checked.object.shape->kind)).c_str(), c.poses.size(), c.checked.launch.throws, c.fits,
      c.cold_starts, c.position_ratio_median, c.position_ratio_min, c.position_ratio_max,
      c.orientation_ratio_median, c.orientation_ratio_min, c.orientation_ratio_max,
      c.position_nees, c.orientation_nees, c.roll_unobservable ? 2 : 3,
      c.roll_unobservable ? "; its roll about its axis is unobservable (not fitted)" : "");
  if (c.catch_estimates > 0) {
    std::cout << Format(
        "catch pose after frame %d (online estimator, %d tracks): position %.3f mm (predicted "
        "%.3f), orientation %.3f deg (predicted %.3f); NEES within its chi-square 95 %% bounds "
        "on %d (%.1f %%), mean %.2f (%d)\n",
        c.decision_frame, c.catch_estimates, c.measured_catch_position_mm,
        c.predicted_catch_position_mm, c.measured_catch_orientation_deg,
        c.predicted_catch_orientation_deg, c.catch_nees_within,
        100.0 * c.catch_nees_within / c.catch_estimates, c.catch_nees_mean, c.catch_dof);
  }
}

// A part's check: its throws tracked through the cameras' rendered frames.
int RunPart(const CheckArgs& a, CommandRun& run) {
  if (!a.shard.empty() || a.poses_given || a.rigs_given) {
    throw InputError(run.study().Where("object.shape"),
                     "--poses, --rigs and --shard are the sphere's model check; a part's check "
                     "(object.shape) takes --throws and --draws");
  }
  PartCheckOptions options;
  options.throws = a.options.throws;
  options.draws = a.draws;
  options.threads = a.options.threads;
  options.progress = run.progress();
  const PartCheck c = CheckPartModel(run.study(), options);
  WritePartCheck(run.out(), c);
  run.Commit();
  if (!run.quiet()) PrintPartCheck(c);
  run.SayWrote();
  return 0;
}

void WriteModelCheck(OutputDir& out, const ModelCheck& c) {
  CsvWriter table(
      "pose,x_m,y_m,z_m,frames_compared,predicted_mean_error_mm,measured_mean_error_mm,ratio,"
      "predicted_lost_frames,measured_lost_frames");
  for (const PoseCheck& p : c.poses) {
    table.Text(p.name).Fixed(p.position_m.x(), 3).Fixed(p.position_m.y(), 3);
    table.Fixed(p.position_m.z(), 3).Int(p.frames_compared);
    table.Fixed(p.predicted_mean_error_mm, 3).Fixed(p.measured_mean_error_mm, 3);
    table.Fixed(p.Ratio(), 3).Fixed(p.predicted_lost_frames, 2).Fixed(p.measured_lost_frames, 2);
    table.EndRow();
  }
  for (const PoseCheck& p : c.unseen) {  // lost frames only: no error to compare
    table.Text(p.name).Fixed(p.position_m.x(), 3).Fixed(p.position_m.y(), 3);
    table.Fixed(p.position_m.z(), 3).Int(0).Text("").Text("").Text("");
    table.Fixed(p.predicted_lost_frames, 2).Fixed(p.measured_lost_frames, 2).EndRow();
  }
  out.WriteText("model_check.csv", table.str());
  CsvWriter bias("off_axis_deg,distance_m,on_axis_error_mm,exact_error_mm");
  for (const OnAxisBias& b : c.on_axis) {
    bias.Fixed(b.off_axis_deg, 1).Fixed(b.distance_m, 2).Fixed(b.on_axis_error_mm, 3);
    bias.Fixed(b.exact_error_mm, 6).EndRow();
  }
  out.WriteText("on_axis_bias.csv", bias.str());
  nlohmann::json summary;
  summary["command"] = "check-model";
  summary["study"] = c.checked.name;
  summary["poses"] = c.poses.size();
  summary["unseen_poses"] = c.unseen.size();
  summary["throws"] = c.checked.launch.throws;
  summary["spearman_rank_correlation"] = c.spearman;
  summary["ratio_measured_over_predicted"] = {{"overall", c.ratio_overall},
                                              {"median", c.ratio_median},
                                              {"min", c.ratio_min},
                                              {"max", c.ratio_max},
                                              {"poses_within_0.67_1.5", c.poses_within}};
  int within_tight = 0;
  for (const PoseCheck& p : c.poses) within_tight += p.Ratio() >= 0.8 && p.Ratio() <= 1.25;
  summary["ratio_measured_over_predicted"]["poses_within_0.8_1.25"] = within_tight;
  summary["lost_frames_per_throw"] = {{"worst_difference", c.worst_lost_difference}};
  WriteStandardFiles(out, c.checked, summary);
}

void PrintModelCheck(const ModelCheck& c) {
  std::cout << Format(
      "%zu poses, %d throws each: Spearman rank correlation %.3f; measured / predicted mean "
      "error: overall %.2f, median %.2f (%.2f-%.2f), %d of %zu poses within 0.67-1.5; lost "
      "frames per throw, predicted against measured (%zu poses): worst difference %.2f\n",
      c.poses.size(), c.checked.launch.throws, c.spearman, c.ratio_overall, c.ratio_median,
      c.ratio_min, c.ratio_max, c.poses_within, c.poses.size(), c.poses.size() + c.unseen.size(),
      c.worst_lost_difference);
}

std::string CheckShardOptions(const CheckModelOptions& o) {
  return "poses=" + std::to_string(o.poses) + "; throws=" + std::to_string(o.throws) +
         "; rigs=" + (o.rigs > 0 ? std::to_string(o.rigs) : std::string("study"));
}

int Run(const CheckArgs& a) {
  const ShardSpec shard = ParseShard(a.shard);
  CommandRun run(a.study, shard.split() ? shard.FolderName("check-model") : "check-model");
  if (run.study().object.shape) return RunPart(a, run);
  CheckModelOptions options = a.options;
  options.progress = run.progress();
  if (!shard.split()) {
    const ModelCheck c = CheckModel(run.study(), options);
    WriteModelCheck(run.out(), c);
    run.Commit();
    if (!run.quiet()) PrintModelCheck(c);
    run.SayWrote();
    return 0;
  }
  // A shard: a block of the drawn poses, compared; the study as given (merge draws again).
  const Study checked = CheckedStudy(run.study(), options);
  const auto poses = static_cast<std::int64_t>(checked.cameras.size());
  CheckShardItems(shard, poses, "poses");
  const auto [first, last] = shard.Block(poses);
  const std::vector<PoseCheck> compared =
      CheckPoses(checked, static_cast<int>(first), static_cast<int>(last), options);
  run.out().WriteText("shard.csv", PoseShardTable(static_cast<int>(first), compared));
  WriteShardInfo(run.out(),
                 {"check-model", shard.index, shard.count, poses, CheckShardOptions(options),
                  options.threads},
                 run.quiet(),
                 Format("poses %lld-%lld of %lld", static_cast<long long>(first),
                        static_cast<long long>(last) - 1, static_cast<long long>(poses)));
  nlohmann::json summary;
  summary["command"] = "check-model";
  summary["study"] = run.study().name;
  summary["shard"] = {{"index", shard.index}, {"count", shard.count}};
  summary["poses"] = compared.size();
  run.Finish(summary);
  return 0;
}

}  // namespace

void MergeCheckModel(const ShardSet& set, OutputDir& out, bool quiet) {
  const long long poses = set.IntegerOption("poses"), throws = set.IntegerOption("throws");
  if (poses < 3 || poses > 10000 || throws < 1 || throws > 100000) {
    throw InputError(set.Where(), "poses must be 3 to 10000 and throws 1 to 100000");
  }
  CheckModelOptions options;
  options.poses = static_cast<int>(poses);
  options.throws = static_cast<int>(throws);
  if (set.Option("rigs") != "study") options.rigs = static_cast<int>(set.IntegerOption("rigs"));
  set.RequireOptions(CheckShardOptions(options));
  const Study& study = set.study.study;
  Study checked = CheckedStudy(study, options);
  std::vector<PoseCheck> compared = MergePoseShards(set, checked);
  const ModelCheck c = SummarizeModelCheck(study, std::move(checked), std::move(compared));
  WriteModelCheck(out, c);
  if (!quiet) PrintModelCheck(c);
}

Command CheckModelCommand() {
  return {"check-model",
          "compare the analytic error model with the image pipeline over random camera poses",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<CheckArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option_function<int>(
                   "--poses",
                   [a](int n) {
                     a->options.poses = n;
                     a->poses_given = true;
                   },
                   "camera poses")
                ->check(CLI::Range(3, 10000))
                ->default_str(std::to_string(a->options.poses));
            cmd.add_option("--throws", a->options.throws, "throws per pose (at most the study's)")
                ->check(CLI::Range(1, 100000))
                ->capture_default_str();
            cmd.add_option("--draws", a->draws,
                           "a part's check (object.shape): independent noise draws of each throw")
                ->check(CLI::Range(1, 1000))
                ->capture_default_str();
            AddThreads(cmd, a->options.threads);
            AddRigs(cmd, a->options.rigs);
            AddShard(cmd, a->shard, "poses");
            cmd.callback([a, &cmd] { a->rigs_given = cmd.count("--rigs") > 0; });
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam
