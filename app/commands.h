// The throwcam commands (one file each under app/commands/) and the writers of their output
// folders, which `report` shares so that results/ holds exactly what the commands write.
#pragma once

#include <string>
#include <vector>

#include "app/command.h"
#include "workflows/dataset.h"
#include "workflows/grid_run.h"
#include "workflows/network.h"
#include "workflows/observe.h"
#include "workflows/parts.h"
#include "workflows/plan.h"
#include "workflows/scene_view.h"
#include "workflows/shard.h"
#include "workflows/simulate.h"
#include "workflows/subsets.h"
#include "workflows/track.h"

namespace throwcam {

struct Evaluation;
struct Training;

Command SimulateCommand();
Command RenderCommand();
Command ObserveCommand();
Command TrackCommand();
Command CalibrateNoiseCommand();
Command CheckModelCommand();
Command GridCommand();
Command MergeCommand();
Command PlanCommand();
Command SubsetsCommand();
Command DatasetCommand();
Command TrainCommand();
Command EvaluateCommand();
Command PredictCommand();
Command ReportCommand();
Command ParamsCommand();
Command ViewCommand();
Command ExportCommand();
Command IdentifyCommand();
Command CalibrateRigCommand();
Command NetworkCommand();

// Each writes its command's tables, summary.json and study.resolved.yaml into `out` (not
// committed). With `rows` false the per-throw tables are left out (the report keeps summaries).
SimulateSummary WriteSimulate(OutputDir& out, const Study& study, const ProgressFn& progress,
                              bool rows);
// With `shard`, also the shard's shard.csv (options.first_throw, options.throws: its block).
ObserveSummary WriteObserve(OutputDir& out, const Study& study,
                            const std::vector<std::string>& cameras, const ObserveOptions& options,
                            bool rows, bool shard = false);
void WriteGrid(OutputDir& out, const Study& study, const GridRun& run, double wall_s);
void WritePlan(OutputDir& out, const Study& study, const PlanResult& plan);
// A part's (object.shape): simulate's trajectory.csv and catch.csv with each frame's
// orientation and body rates; check-model's part_check.csv; plan's plan.csv and plan.yaml.
// Each with summary.json and study.resolved.yaml. WritePartPlan says whether it validated.
void WritePartSimulate(OutputDir& out, const Study& study, bool quiet);
void WritePartCheck(OutputDir& out, const PartCheck& check);
bool WritePartPlan(OutputDir& out, const Study& study, const PartPlanResult& plan);
// network's files: visited.csv, pareto.csv, refused.csv, catalogue.yaml, and for the chosen
// network bom.csv, mounts.csv, network.yaml and network-study.yaml.
void WriteNetwork(OutputDir& out, const Study& study, const NetworkPlan& plan);
// view/ beside it (nothing without a placed network): the 3-D page of every placed network (the
// chosen first, the others one at a time), the lanes in their colours; `images`: the chosen network's cameras' images with it.
void WriteNetworkView(OutputDir& out, const Study& study, const NetworkPlan& plan, bool images,
                      const ProgressFn& progress);
// A placed network's bill of materials as a Markdown table.
std::string BomMarkdown(const NetworkPlan& plan, const PlacedNetwork& network);
// plan.csv: camera,x_m,y_m,z_m,yaw_deg,pitch_deg.
std::string PlanCsv(const PlanResult& plan);
// online.csv of the online estimator (track --online, predict --detections): per frame the
// windows' work, the state and the catch point with its sigma.
// `t_s`: each frame's time (empty: frame / fps).
std::string OnlineCsv(const std::vector<long long>& frames, const std::vector<OnlineFrame>& online,
                      double fps, const std::vector<double>& t_s = {});
// The estimator's last catch point of `online`, for a summary and a line on the terminal.
nlohmann::json FinalCatchJson(const std::vector<OnlineFrame>& online);
std::string FinalCatchLine(const std::vector<OnlineFrame>& online);
DatasetSummary WriteDataset(OutputDir& out, const Study& study, const DatasetOptions& options,
                            bool rows);
void WriteDatasetSummary(OutputDir& out, const Study& study, const DatasetSummary& summary,
                         int threads, double wall_s);
void WriteTraining(OutputDir& out, const Study& study, const PredictionDataset& data,
                   const Training& training, double wall_s);
void WriteEvaluation(OutputDir& out, const Study& study, const Evaluation& evaluation,
                     double wall_s);

// view.html with its images and three.js, summary.json and study.resolved.yaml
// (app/commands/view.cc); `observed` is an observe run's measurements (null: none), `plan` the
// plan folder it shows (for the summary).
struct ViewSummary {
  int cameras = 0;
  int surfaces = 0;
  int frames = 0;
  long bytes = 0;  // the page, its scripts and images
};
// `calibration`: a calibrate-rig run's values by camera name (null: none).
ViewSummary WriteView(OutputDir& out, const Study& study, const SceneView& view,
                      const nlohmann::json& observed, const std::string& plan,
                      const nlohmann::json& calibration = nlohmann::json());

// A shard's shard.yaml beside its command's files and its shard.csv (workflows/shard.h); and
// "shard 0/2 of observe: throws 0-4 of 10 ..." on stdout unless quiet.
void WriteShardInfo(OutputDir& out, const ShardInfo& info, bool quiet, const std::string& items);

// The joiners of `merge` (merge.cc), one per command that can be split: each writes into `out`
// (not committed) exactly what one run of the command writes, timings aside, and prints what
// it prints unless quiet.
void MergeGrid(const ShardSet& set, OutputDir& out, bool quiet);
void MergeObserve(const ShardSet& set, OutputDir& out, bool quiet);
void MergeDataset(const ShardSet& set, OutputDir& out, bool quiet);
void MergeCheckModel(const ShardSet& set, OutputDir& out, bool quiet);
void MergeCalibrateNoise(const ShardSet& set, OutputDir& out, bool quiet);

}  // namespace throwcam
