// The throwcam subcommands. Each is a study driver: load the study, run, write one output
// folder atomically. They return the process exit code.
#pragma once

#include <string>
#include <vector>

namespace throwcam {

struct CommonArgs {
  std::string study_path;
  std::string out_dir;  // empty: runs/<study name>/<command>
  bool quiet = false;
};

struct ObserveArgs {
  std::string pipeline = "image";
  std::string cameras;  // comma-separated names; empty: all
  int threads = 2;
};

struct RenderArgs {
  std::string camera;
  int throw_index = 0;
};

struct CalibrateArgs {
  int samples = 4000;
  double min_distance_m = 0.3;
  double max_distance_m = 6.0;
  int threads = 2;
};

struct TrackArgs {
  std::string images;
  int threads = 2;
};

struct CheckModelArgs {
  int poses = 30;
  int throws = 10;
  int threads = 2;
};

struct GridArgs {
  int spacing_mm = 0;  // 0: the paper's 500 -> 250 -> 100 mm stages
  int threads = 2;
  std::string sensor = "analytic";  // or "image": the objective through the image pipeline
  int shard_index = 0;              // --shard i/N: points i, i + N, ... of a dense grid
  int shard_count = 1;
  bool resume = false;  // reuse the points scored by an interrupted run
};

struct MergeArgs {
  std::vector<std::string> shards;
  std::string out_dir;
  bool quiet = false;
};

struct PlanArgs {
  int cameras = 1;
  std::string aim;  // empty: the study's planner.aim
  std::string global = "ISRES";
  std::string local = "SBPLX";
  std::string strategy = "joint";
  int global_evaluations = 150;
  int local_evaluations = 100;
  int starts = 3;
  int validate_throws = 20;
  int threads = 2;
};

struct SubsetsArgs {
  int min_size = 2;
  int max_size = 4;
  std::string pipeline = "analytic";  // or "image": also measure every subset
  int exhaustive_limit = 5000;        // more subsets of a size than this: greedy + swaps
  int threads = 2;
};

struct DatasetArgs {
  std::string sensor;  // empty: the study's prediction.sensor
  int threads = 2;
  int checkpoint_every = 250;  // throws per checkpointed chunk
  bool resume = false;         // reuse the chunks of an interrupted run
};

struct TrainArgs {
  std::string dataset;  // dataset.csv or its folder; empty: runs/<study>/dataset
  int checkpoint_every = 5;  // epochs
  bool resume = false;       // continue an interrupted training
};

struct EvaluateArgs {
  std::string dataset;  // empty: runs/<study>/dataset
  std::string model;    // model.pt or its folder; empty: runs/<study>/train
  std::string models = "bilstm,physics,parabola,knn,mean";
};

struct PredictArgs {
  std::string observed;  // CSV with frame[,t_s],x_m,y_m,z_m (a track.csv will do)
  std::string model;     // for bilstm; empty: runs/<study>/train
  std::string dataset;   // for knn; empty: runs/<study>/dataset
  std::string models = "physics";
};

struct ReportArgs {
  std::string studies = "studies/paper";
  std::string out;   // empty: results
  std::string only;  // comma-separated sections; empty: all (or the fast ones with --fast)
  bool fast = false;
  int threads = 2;
  bool quiet = false;
};

// Regenerates results/ from the paper's study files.
int RunReport(const ReportArgs& report);
int RunDataset(const CommonArgs& args, const DatasetArgs& dataset);
int RunTrain(const CommonArgs& args, const TrainArgs& train);
int RunEvaluate(const CommonArgs& args, const EvaluateArgs& evaluate);
int RunPredict(const CommonArgs& args, const PredictArgs& predict);
int RunSimulate(const CommonArgs& args);
int RunSubsets(const CommonArgs& args, const SubsetsArgs& subsets);
int RunPlan(const CommonArgs& args, const PlanArgs& plan);
int RunGrid(const CommonArgs& args, const GridArgs& grid);
// Joins `grid --shard` folders into the files one run gives.
int RunMerge(const MergeArgs& merge);
int RunCheckModel(const CommonArgs& args, const CheckModelArgs& check);
int RunTrack(const CommonArgs& args, const TrackArgs& track);
int RunCalibrateNoise(const CommonArgs& args, const CalibrateArgs& calibrate);
int RunRender(const CommonArgs& args, const RenderArgs& render);
int RunObserve(const CommonArgs& args, const ObserveArgs& observe);
// Prints the table of every study parameter (Markdown).
int RunParams();

}  // namespace throwcam
