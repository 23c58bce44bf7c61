// throwcam: plans camera networks for catching robots. See README.md.
#include <CLI/CLI.hpp>
#include <iostream>
#include <opencv2/core/utility.hpp>

#include "dynamics/cvode_integrator.h"
#include "prediction/bilstm.h"
#include "studies/commands.h"
#include "studies/study_error.h"

namespace {

constexpr int kExitBadInput = 2;

void AddCommon(CLI::App* command, throwcam::CommonArgs& args) {
  command->add_option("study", args.study_path, "study file (YAML)")->required();
  command->add_option("--out", args.out_dir,
                      "output folder (default: runs/<study name>/<command>)");
  command->add_flag("--quiet", args.quiet, "print nothing but errors");
}

}  // namespace

int main(int argc, char** argv) {
  // throwcam parallelises over throws, frames and grid points itself; OpenCV's own thread pool
  // would only oversubscribe the cores (and hides its synchronisation from ThreadSanitizer).
  cv::setNumThreads(0);
  CLI::App app{
      "throwcam plans camera networks that watch a thrown ball for a catching robot.\n"
      "Each command reads a study file and writes one output folder (CSV, summary.json,\n"
      "study.resolved.yaml)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "throwcam 0.1.0");

  throwcam::CommonArgs simulate_args;
  CLI::App* simulate = app.add_subcommand(
      "simulate", "fly the study's throws (CVODE) and write trajectory.csv and catch.csv");
  AddCommon(simulate, simulate_args);

  throwcam::CommonArgs render_args;
  throwcam::RenderArgs render;
  CLI::App* render_cmd = app.add_subcommand(
      "render", "write the cameras' frames of one throw as PNG, laid out as 'track' reads them");
  AddCommon(render_cmd, render_args);
  render_cmd->add_option("--camera", render.camera,
                         "camera name, or several as C1,C3 (default: all)");
  render_cmd->add_option("--throw", render.throw_index, "throw number")
      ->check(CLI::Range(0, 10000000))
      ->capture_default_str();

  throwcam::CommonArgs calibrate_args;
  throwcam::CalibrateArgs calibrate;
  CLI::App* calibrate_cmd = app.add_subcommand(
      "calibrate-noise",
      "measure the image pipeline's noise by ball size, for the analytic error model");
  AddCommon(calibrate_cmd, calibrate_args);
  calibrate_cmd->add_option("--samples", calibrate.samples, "rendered frames")
      ->check(CLI::Range(100, 10000000))
      ->capture_default_str();
  calibrate_cmd->add_option("--min-distance", calibrate.min_distance_m, "nearest ball (m)")
      ->check(CLI::Range(0.05, 100.0))
      ->capture_default_str();
  calibrate_cmd->add_option("--max-distance", calibrate.max_distance_m, "farthest ball (m)")
      ->check(CLI::Range(0.05, 100.0))
      ->capture_default_str();
  calibrate_cmd->add_option("--threads", calibrate.threads, "worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();

  throwcam::CommonArgs track_args;
  throwcam::TrackArgs track;
  CLI::App* track_cmd =
      app.add_subcommand("track",
                         "find and reconstruct the ball in recorded image sequences "
                         "(DIR/<camera>/<frame>.png, optional DIR/<camera>/background.png)");
  AddCommon(track_cmd, track_args);
  track_cmd->add_option("--images", track.images, "folder of the recordings")->required();
  track_cmd->add_option("--threads", track.threads, "worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();

  throwcam::CommonArgs check_args;
  throwcam::CheckModelArgs check;
  CLI::App* check_cmd = app.add_subcommand(
      "check-model",
      "compare the analytic error model with the image pipeline over random camera poses");
  AddCommon(check_cmd, check_args);
  check_cmd->add_option("--poses", check.poses, "camera poses")
      ->check(CLI::Range(3, 10000))
      ->capture_default_str();
  check_cmd->add_option("--throws", check.throws, "throws per pose (at most the study's)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  check_cmd->add_option("--threads", check.threads, "worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();

  throwcam::CommonArgs grid_args;
  throwcam::GridArgs grid;
  CLI::App* grid_cmd = app.add_subcommand(
      "grid",
      "the paper's single-camera grid search (500, 250, 100 mm) or a dense grid, on the "
      "analytic error model");
  AddCommon(grid_cmd, grid_args);
  grid_cmd
      ->add_option("--spacing-mm", grid.spacing_mm,
                   "one dense grid at this spacing instead of the paper's stages")
      ->check(CLI::Range(0, 100000));
  grid_cmd->add_option("--threads", grid.threads, "worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  grid_cmd
      ->add_option("--sensor", grid.sensor,
                   "analytic (the error model) or image (render + detect every placement)")
      ->check(CLI::IsMember({"analytic", "image"}))
      ->capture_default_str();
  std::string shard;
  grid_cmd->add_option("--shard", shard,
                       "i/N: this machine's part of a dense grid split over N (join with merge)");
  grid_cmd->add_flag("--resume", grid.resume,
                     "continue an interrupted run: points it scored (kept in <out>.checkpoint) "
                     "are not scored again");

  throwcam::MergeArgs merge;
  CLI::App* merge_cmd = app.add_subcommand(
      "merge", "join the folders of 'grid --shard i/N' into the result of one run");
  merge_cmd->add_option("shards", merge.shards, "shard folders")->required();
  merge_cmd->add_option("--out", merge.out_dir, "output folder (default: runs/<study>/grid)");
  merge_cmd->add_flag("--quiet", merge.quiet, "print nothing but errors");

  throwcam::CommonArgs plan_args;
  throwcam::PlanArgs plan;
  CLI::App* plan_cmd = app.add_subcommand(
      "plan", "place k cameras with NLopt (global + local search), then validate on fresh throws");
  AddCommon(plan_cmd, plan_args);
  plan_cmd->add_option("--cameras", plan.cameras, "how many cameras")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  plan_cmd->add_option("--aim", plan.aim, "launch (aimed at the launch point) or free (yaw, pitch)")
      ->check(CLI::IsMember({"launch", "free"}));
  plan_cmd->add_option("--global", plan.global, "DIRECT_L, CRS2, MLSL or ISRES")
      ->check(CLI::IsMember({"DIRECT_L", "CRS2", "MLSL", "ISRES"}))
      ->capture_default_str();
  plan_cmd->add_option("--local", plan.local, "SBPLX, BOBYQA or COBYLA")
      ->check(CLI::IsMember({"SBPLX", "BOBYQA", "COBYLA"}))
      ->capture_default_str();
  plan_cmd->add_option("--strategy", plan.strategy, "joint or greedy")
      ->check(CLI::IsMember({"joint", "greedy"}))
      ->capture_default_str();
  plan_cmd
      ->add_option("--global-evaluations", plan.global_evaluations, "budget of the global search")
      ->check(CLI::Range(10, 10000000))
      ->capture_default_str();
  plan_cmd->add_option("--local-evaluations", plan.local_evaluations, "budget of each local polish")
      ->check(CLI::Range(0, 10000000))
      ->capture_default_str();
  plan_cmd->add_option("--starts", plan.starts, "local polishes (the first from the global best)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  plan_cmd
      ->add_option("--validate-throws", plan.validate_throws,
                   "fresh throws for the image-pipeline check (0: none)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  plan_cmd->add_option("--threads", plan.threads, "worker threads (validation)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();

  throwcam::CommonArgs subsets_args;
  throwcam::SubsetsArgs subsets;
  CLI::App* subsets_cmd = app.add_subcommand(
      "subsets", "score every 2-4 camera subset of the study's cameras (the paper's Table 4)");
  AddCommon(subsets_cmd, subsets_args);
  subsets_cmd->add_option("--min-size", subsets.min_size, "smallest subset")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  subsets_cmd->add_option("--max-size", subsets.max_size, "largest subset")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  subsets_cmd
      ->add_option("--pipeline", subsets.pipeline, "analytic, or image to measure every subset too")
      ->check(CLI::IsMember({"analytic", "image"}))
      ->capture_default_str();
  subsets_cmd
      ->add_option("--exhaustive-limit", subsets.exhaustive_limit,
                   "above this many subsets of a size, greedy + swaps instead")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  subsets_cmd->add_option("--threads", subsets.threads, "worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();

  throwcam::CommonArgs observe_args;
  throwcam::ObserveArgs observe;
  CLI::App* observe_cmd = app.add_subcommand(
      "observe",
      "watch the throws with the cameras (image pipeline or analytic sensor), reconstruct, and "
      "report the paper's errors");
  AddCommon(observe_cmd, observe_args);
  observe_cmd->add_option("--pipeline", observe.pipeline, "image (render + detect) or analytic")
      ->capture_default_str();
  observe_cmd->add_option("--cameras", observe.cameras,
                          "cameras to use, e.g. C1,C3,C4 (default: all)");
  observe_cmd->add_option("--threads", observe.threads, "worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();

  throwcam::CommonArgs dataset_args;
  throwcam::DatasetArgs dataset;
  CLI::App* dataset_cmd = app.add_subcommand(
      "dataset",
      "make the prediction dataset: throws whose first frames the cameras observe and whose "
      "last frames are actual (the paper's Section 4.2)");
  AddCommon(dataset_cmd, dataset_args);
  dataset_cmd
      ->add_option("--sensor", dataset.sensor,
                   "image (render + detect) or analytic (default: the study's prediction.sensor)")
      ->check(CLI::IsMember({"image", "analytic"}));
  dataset_cmd->add_option("--threads", dataset.threads, "worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  dataset_cmd
      ->add_option("--checkpoint-every", dataset.checkpoint_every,
                   "throws per checkpoint (kept in <out>.checkpoint until the dataset is whole)")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  dataset_cmd->add_flag("--resume", dataset.resume,
                        "continue an interrupted run from its checkpoint (same result)");

  throwcam::CommonArgs train_args;
  throwcam::TrainArgs train;
  CLI::App* train_cmd = app.add_subcommand(
      "train", "train the encoder-decoder Bi-LSTM on the dataset (LibTorch, CPU)");
  AddCommon(train_cmd, train_args);
  train_cmd->add_option("--dataset", train.dataset,
                        "dataset.csv or its folder (default: runs/<study name>/dataset)");
  train_cmd
      ->add_option("--checkpoint-every", train.checkpoint_every,
                   "epochs per checkpoint (kept in <out>.checkpoint until the model is saved)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  train_cmd->add_flag("--resume", train.resume,
                      "continue an interrupted training from its checkpoint (same model)");

  throwcam::CommonArgs evaluate_args;
  throwcam::EvaluateArgs evaluate;
  CLI::App* evaluate_cmd = app.add_subcommand(
      "evaluate", "score the predictors on the test throws (the paper's Eq. 4.1-4.4)");
  AddCommon(evaluate_cmd, evaluate_args);
  evaluate_cmd->add_option("--dataset", evaluate.dataset,
                           "dataset.csv or its folder (default: runs/<study name>/dataset)");
  evaluate_cmd->add_option("--model", evaluate.model,
                           "model.pt or its folder (default: runs/<study name>/train)");
  evaluate_cmd->add_option("--models", evaluate.models, "predictors, comma-separated")
      ->capture_default_str();

  throwcam::CommonArgs predict_args;
  throwcam::PredictArgs predict;
  CLI::App* predict_cmd = app.add_subcommand(
      "predict", "predict the last frames and the catch point from observed positions");
  AddCommon(predict_cmd, predict_args);
  predict_cmd
      ->add_option("--observed", predict.observed,
                   "CSV of observed positions: frame[,t_s],x_m,y_m,z_m (a track.csv will do)")
      ->required();
  predict_cmd->add_option("--model", predict.model,
                          "model.pt or its folder, for bilstm (default: runs/<study name>/train)");
  predict_cmd->add_option("--dataset", predict.dataset,
                          "dataset for knn (default: runs/<study name>/dataset)");
  predict_cmd->add_option("--models", predict.models, "predictors, comma-separated")
      ->capture_default_str();

  throwcam::ReportArgs report;
  CLI::App* report_cmd = app.add_subcommand(
      "report",
      "regenerate results/ from the paper's study files: tables beside the paper's, CSV, "
      "figures");
  report_cmd->add_option("--studies", report.studies, "folder of the paper's study files")
      ->capture_default_str();
  report_cmd->add_option("--out", report.out, "results folder (default: results)");
  report_cmd->add_option("--only", report.only,
                         "sections, comma-separated: table3, table4, plan, drag, prediction");
  report_cmd->add_flag("--fast", report.fast, "the sections CI checks (all but prediction)");
  report_cmd->add_option("--threads", report.threads, "worker threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  report_cmd->add_flag("--quiet", report.quiet, "print nothing but errors");

  app.add_subcommand("params", "print the table of every study-file parameter (Markdown)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "throwcam: " << e.what() << "\n(run 'throwcam --help' for usage)\n";
    return kExitBadInput;
  }

  try {
    if (simulate->parsed()) return throwcam::RunSimulate(simulate_args);
    if (render_cmd->parsed()) return throwcam::RunRender(render_args, render);
    if (calibrate_cmd->parsed()) return throwcam::RunCalibrateNoise(calibrate_args, calibrate);
    if (track_cmd->parsed()) return throwcam::RunTrack(track_args, track);
    if (check_cmd->parsed()) return throwcam::RunCheckModel(check_args, check);
    if (grid_cmd->parsed()) {
      if (!shard.empty()) {
        const size_t slash = shard.find('/');
        try {
          if (slash == std::string::npos) throw std::invalid_argument("no slash");
          size_t used = 0;
          grid.shard_index = std::stoi(shard.substr(0, slash), &used);
          grid.shard_count = std::stoi(shard.substr(slash + 1));
        } catch (const std::exception&) {
          grid.shard_count = 0;
        }
        if (grid.shard_count < 1 || grid.shard_index < 0 || grid.shard_index >= grid.shard_count) {
          std::cerr << "--shard: give i/N with 0 <= i < N, found '" << shard << "'\n";
          return kExitBadInput;
        }
      }
      return throwcam::RunGrid(grid_args, grid);
    }
    if (merge_cmd->parsed()) return throwcam::RunMerge(merge);
    if (plan_cmd->parsed()) return throwcam::RunPlan(plan_args, plan);
    if (subsets_cmd->parsed()) return throwcam::RunSubsets(subsets_args, subsets);
    if (observe_cmd->parsed()) return throwcam::RunObserve(observe_args, observe);
    if (report_cmd->parsed()) return throwcam::RunReport(report);
    if (dataset_cmd->parsed()) return throwcam::RunDataset(dataset_args, dataset);
    if (train_cmd->parsed()) return throwcam::RunTrain(train_args, train);
    if (evaluate_cmd->parsed()) return throwcam::RunEvaluate(evaluate_args, evaluate);
    if (predict_cmd->parsed()) return throwcam::RunPredict(predict_args, predict);
    if (app.got_subcommand("params")) return throwcam::RunParams();
  } catch (const throwcam::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const throwcam::ModelFileError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const throwcam::FlightError& e) {
    std::cerr << "throwcam: the study's throws cannot be flown with its object, environment "
                 "and launch values ("
              << e.what() << ")\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "throwcam: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
