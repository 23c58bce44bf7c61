// throwcam train / evaluate / predict: the catch-point prediction of Section 4.2 of
// the paper, and the predictors that compete with its Bi-LSTM.
#include <chrono>
#include <iostream>

#include "app/commands.h"
#include "app/prediction_commands.h"
#include "studies/detections_file.h"
#include "studies/csv_writer.h"
#include "studies/dataset_file.h"
#include "workflows/evaluate.h"
#include "workflows/parts.h"
#include "workflows/predict.h"
#include "workflows/train.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A file given as itself or as the run folder that holds it; the default run folder when empty.
fs::path FileIn(const std::string& given, const Study& study, const std::string& command,
                const std::string& file) {
  fs::path p = given.empty() ? DefaultOutput(study, command) : fs::path(given);
  if (fs::is_directory(p)) p /= file;
  return p;
}

PredictionDataset LoadDataset(const std::string& given, const StudyArgs& args, const Study& study) {
  const fs::path path = FileIn(given, study, "dataset", "dataset.csv");
  if (!fs::exists(path)) {
    throw InputError({path.string(), 0, 0},
                     "no dataset here; make one with `throwcam dataset " + args.study + "`");
  }
  return ReadDataset(path, study);
}

std::vector<ModelKind> ModelList(const std::string& list) {
  std::vector<ModelKind> out;
  for (const std::string& m : SplitList(list)) {
    const std::optional<ModelKind> kind = ParseEnum<ModelKind>(m);
    if (!kind) {
      throw InputError({"--models", 0, 0},
                       "unknown model '" + m + "' (" + EnumChoices<ModelKind>() + ")");
    }
    out.push_back(*kind);
  }
  if (out.empty()) throw InputError({"--models", 0, 0}, "no model named");
  return out;
}

// The predictors asked for, with the dataset and model file they need.
struct Predictors {
  std::optional<PredictionDataset> data;
  PredictorSet set;
};
Predictors BuildPredictors(const std::vector<ModelKind>& kinds, const StudyArgs& args,
                           const Study& study, const std::string& dataset,
                           const std::string& model, std::optional<PredictionDataset> data) {
  Predictors p;
  std::optional<BiLstmPredictor> bilstm;
  for (ModelKind k : kinds) {
    if (NeedsDataset(k) && !data) data = LoadDataset(dataset, args, study);
    if (NeedsModelFile(k)) bilstm = LoadModel(FileIn(model, study, "train", "model.pt"), study);
  }
  p.data = std::move(data);
  p.set = MakePredictors(kinds, study, p.data ? &*p.data : nullptr, std::move(bilstm));
  return p;
}


// --- train ---

struct TrainArgs {
  StudyArgs study;
  std::string dataset;
  TrainOptions options;
};

int RunTrain(const TrainArgs& a) {
  const auto start = Clock::now();
  CommandRun run(a.study, "train");
  const Study& study = run.study();
  TrainOptions options = a.options;
  options.dataset_name = a.dataset.empty() ? "dataset" : a.dataset;
  options.checkpoint = run.CheckpointPath();
  if (!run.quiet()) {
    options.on_epoch = [](const TrainingEpoch& e) {
      if (e.epoch % 10 != 0) return;
      std::cerr << Format("train: epoch %d, loss %.5f, validation RMSE %.3f mm (%.0f s)\n",
                          e.epoch, e.train_loss, e.validation_rmse_mm, e.wall_s);
    };
  }
  const PredictionDataset data = LoadDataset(a.dataset, a.study, study);
  const Training t = TrainBiLstm(study, data, options);
  WriteTraining(run.out(), study, data, t, SecondsSince(start));
  run.Commit();
  if (!run.quiet()) {
    std::cout << Format(
        "trained the Bi-LSTM (%ld parameters) on %zu throws: %zu epochs, best validation RMSE "
        "%.3f mm at epoch %d (untrained %.1f mm), %.0f s\n",
        t.model.parameters(), data.Select(Split::kTrain).size(), t.result.history.size() - 1,
        t.result.best_validation_rmse_mm, t.result.best_epoch,
        t.result.history.front().validation_rmse_mm, SecondsSince(start));
  }
  run.SayWrote();
  return 0;
}

// --- evaluate ---

struct EvaluateArgs {
  StudyArgs study;
  std::string dataset, model;
  std::string models = "bilstm,physics,ekf,parabola,knn,mean";
};

int RunEvaluate(const EvaluateArgs& a) {
  const auto start = Clock::now();
  const std::vector<ModelKind> kinds = ModelList(a.models);
  CommandRun run(a.study, "evaluate");
  const Study& study = run.study();
  PredictionDataset data = LoadDataset(a.dataset, a.study, study);
  const Predictors p = BuildPredictors(kinds, a.study, study, a.dataset, a.model, std::move(data));
  const Evaluation e = EvaluatePredictors(study, *p.data, p.set);
  WriteEvaluation(run.out(), study, e, SecondsSince(start));
  run.Commit();
  if (!run.quiet()) {
    std::cout << "model     test throws  RMSE (mm)  MAE (mm)  final RMSE (mm)  final MAE (mm)  "
                 "latency (ms)\n";
    for (const ModelEvaluation& m : e.models) {
      for (const auto& [n, s] : m.test_sets) {
        std::cout << Format("%-9s %11d %10.3f %9.3f %16.3f %15.3f %13.3f\n",
                            std::string(ToString(m.model)).c_str(), n, s.pooled.rmse_mm,
                            s.pooled.mae_mm, s.pooled.final_rmse_mm, s.pooled.final_mae_mm,
                            m.latency_ms);
      }
    }
  }
  if (!run.quiet() && !e.by_decision_frame.empty()) {
    std::cout << "final point after fewer frames (all test throws): model, frames, RMSE (mm), "
                 "predicted (mm)\n";
    for (const DecisionFrameErrors& d : e.by_decision_frame) {
      std::cout << Format("%-9s %6d %10.3f %10s\n", std::string(ToString(d.model)).c_str(),
                          d.frames, d.final_rmse_mm,
                          d.predicted_final_rmse_mm ? Format("%.3f", *d.predicted_final_rmse_mm).c_str()
                                                    : "");
    }
  }
  run.SayWrote();
  return 0;
}

// --- predict ---

struct PredictArgs {
  StudyArgs study;
  std::string observed, detections, model, dataset;
  std::string models = "physics,ekf";
  int frames = 0;  // --frames: the first rows of --observed only (0: all)
};

// predict --detections: the online estimator on raw detections, frame by frame.
int RunPredictFromDetections(const PredictArgs& a) {
  CommandRun run(a.study, "predict");
  const Study& study = run.study();
  if (study.object.shape) {
    throw InputError({"--detections", 0, 0},
                     "a part's study (object.shape) predicts from its observed poses (--observed: "
                     "x_m, y_m, z_m, qw, qx, qy, qz); raw detections are the ball's");
  }
  const DetectionsFile file = ReadDetections(a.detections, study);
  const DetectionsEstimate e = EstimateFromDetections(study, file);
  run.out().WriteText("online.csv", OnlineCsv(e.frames, e.online, study.capture.fps, e.t_s));
  nlohmann::json summary;
  summary["command"] = "predict";
  summary["study"] = study.name;
  summary["detections"] = a.detections;
  summary["frames"] = e.frames.size();
  summary["cameras"] = file.cameras;
  int updated = 0;
  for (const OnlineFrame& o : e.online) updated += o.updated;
  summary["updated_frames"] = updated;
  summary["catch_plane_y_m"] = study.capture.catch_plane_y_m;
  summary["online"] = FinalCatchJson(e.online);
  if (!run.quiet()) {
    std::cout << Format("the online estimator on %zu frames of raw detections (%zu cameras), "
                        "%d taken:\n",
                        e.frames.size(), file.cameras.size(), updated)
              << FinalCatchLine(e.online);
  }
  run.Finish(summary);
  return 0;
}

// predict on a part's study: the rigid body's estimator on observed poses.
int RunPredictPart(const PredictArgs& a, CommandRun& run) {
  const Study& study = run.study();
  if (a.models != PredictArgs{}.models) {
    throw InputError({"--models", 0, 0},
                     "a part's poses are predicted by its rigid-body estimator alone; --models "
                     "chooses the ball's predictors");
  }
  const ObservedPosesFile observed = ReadObservedPoses(a.observed, study, a.frames);
  const PartPosePrediction p = PredictPartPoses(study, observed);
  CsvWriter frames("model,frame,t_s,x_m,y_m,z_m,qw,qx,qy,qz");
  for (size_t k = 0; k < p.frames.size(); ++k) {
    const RigidBodyState& x = p.states[k];
    frames.Text("part").Int(p.frames[k]).Fixed(p.t_s[k], 6);
    for (int c = 0; c < 3; ++c) frames.Fixed(x.position_m[c], 6);
    const Quat q = x.orientation.normalized();
    frames.Fixed(q.w(), 9).Fixed(q.x(), 9).Fixed(q.y(), 9).Fixed(q.z(), 9).EndRow();
  }
  run.out().WriteText("predictions.csv", frames.str());
  nlohmann::json summary;
  summary["command"] = "predict";
  summary["study"] = study.name;
  summary["shape"] = ToString(study.object.shape->kind);
  summary["observed"] = a.observed;
  summary["observed_frames"] = p.observed;
  summary["lost_frames"] = observed.positions.lost_frames;
  summary["position_sigma_m"] = p.position_sigma_m;
  summary["orientation_sigma_deg"] = p.orientation_sigma_deg;
  summary["catch_plane_y_m"] = study.capture.catch_plane_y_m;
  summary["latency_ms"] = p.latency_ms;
  if (p.catches) {
    const Quat q = p.catch_state.orientation.normalized();
    nlohmann::json axes = nlohmann::json::array();
    for (size_t i = 0; i < p.catch_axes.size(); ++i) {
      axes.push_back({{"axis", JsonVec(p.catch_axes[i])}, {"sigma_deg", p.catch_axis_sigma_deg[i]}});
    }
    summary["catch"] = {{"t_s", p.catch_t_s},
                        {"position_m", JsonVec(p.catch_state.position_m)},
                        {"sigma_x_m", p.catch_sigma_m.x()},
                        {"sigma_z_m", p.catch_sigma_m.y()},
                        {"orientation_wxyz", {q.w(), q.x(), q.y(), q.z()}},
                        {"orientation_axes", axes}};
  }
  if (!run.quiet()) {
    std::cout << Format("the %s part's estimator from %d observed poses (%d lost) of %s (%.1f ms):\n",
                        std::string(ToString(study.object.shape->kind)).c_str(), p.observed,
                        observed.positions.lost_frames, a.observed.c_str(), p.latency_ms);
    for (size_t k = 0; k < p.frames.size(); ++k) {
      const Vec3& x = p.states[k].position_m;
      std::cout << Format("  frame %lld  t = %.4f s  x = %.4f  y = %.4f  z = %.4f m\n", p.frames[k],
                          p.t_s[k], x.x(), x.y(), x.z());
    }
    if (p.catches) {
      const Quat q = p.catch_state.orientation.normalized();
      std::string turns;
      for (double s : p.catch_axis_sigma_deg) turns += (turns.empty() ? "" : ", ") + Format("%.3f", s);
      std::cout << Format("  catch pose (y = %.3f m, t = %.4f s): x = %.4f +- %.4f  z = %.4f +- %.4f m, "
                          "q = (%.4f, %.4f, %.4f, %.4f) +- %s deg about its body axes\n",
                          study.capture.catch_plane_y_m, p.catch_t_s, p.catch_state.position_m.x(),
                          p.catch_sigma_m.x(), p.catch_state.position_m.z(), p.catch_sigma_m.y(),
                          q.w(), q.x(), q.y(), q.z(), turns.c_str());
    } else {
      std::cout << "  the flight does not reach the catch plane\n";
    }
  }
  run.Finish(summary);
  return 0;
}

int RunPredict(const PredictArgs& a) {
  if (!a.detections.empty()) return RunPredictFromDetections(a);
  CommandRun run(a.study, "predict");
  if (run.study().object.shape) return RunPredictPart(a, run);
  const std::vector<ModelKind> kinds = ModelList(a.models);
  const Study& study = run.study();
  const ObservedTrackFile observed = ReadObservedTrack(a.observed, study, a.frames);
  const Predictors p = BuildPredictors(kinds, a.study, study, a.dataset, a.model, std::nullopt);
  const FlightPrediction f = PredictFlight(study, observed, p.set, {a.observed, 0, 0});
  CsvWriter frames("model,frame,t_s,x_m,y_m,z_m");
  nlohmann::json models = nlohmann::json::object();
  for (const ModelPrediction& m : f.models) {
    const std::string name(ToString(m.model));
    for (size_t k = 0; k < f.frames.size(); ++k) {
      frames.Text(name).Int(f.frames[k]).Fixed(f.t_s[k], 6);
      for (int c = 0; c < 3; ++c) frames.Fixed(m.track.future_m[k][c], 6);
      frames.EndRow();
    }
    models[name] = {{"latency_ms", m.latency_ms}};
    if (m.track.catch_m) models[name]["catch_point_m"] = JsonVec(*m.track.catch_m);
  }
  run.out().WriteText("predictions.csv", frames.str());
  nlohmann::json summary;
  summary["command"] = "predict";
  summary["study"] = study.name;
  summary["observed"] = a.observed;
  summary["observed_frames"] = observed.track.frames();
  summary["lost_frames"] = observed.lost_frames;
  summary["observed_rows"] = observed.rows;
  summary["observed_t_s"] = {observed.first_t_s, observed.last_t_s};
  summary["on_frame_clock"] = observed.on_clock;
  summary["catch_plane_y_m"] = study.capture.catch_plane_y_m;
  summary["models"] = models;
  if (!run.quiet()) {
    std::cout << Format("from %d observed frames (%d lost%s) of %s:\n",
                        observed.track.frames(), observed.lost_frames,
                        observed.on_clock ? "" : "; stamps off the frame clock, taken as they are",
                        a.observed.c_str());
    for (const ModelPrediction& m : f.models) {
      std::cout << Format("%s (%.2f ms):\n", std::string(ToString(m.model)).c_str(), m.latency_ms);
      for (size_t k = 0; k < f.frames.size(); ++k) {
        const Vec3& x = m.track.future_m[k];
        std::cout << Format("  frame %lld  t = %.4f s  x = %.4f  y = %.4f  z = %.4f m\n",
                            f.frames[k], f.t_s[k], x.x(), x.y(), x.z());
      }
      if (m.track.catch_m) {
        std::cout << Format("  catch point (y = %.3f m): x = %.4f  z = %.4f m\n",
                            study.capture.catch_plane_y_m, m.track.catch_m->x(),
                            m.track.catch_m->z());
      }
    }
  }
  run.Finish(summary);
  return 0;
}

}  // namespace

void WriteTraining(OutputDir& out, const Study& study, const PredictionDataset& data,
                   const Training& t, double wall_s) {
  t.model.Save(out.Path("model.pt"));
  CsvWriter csv("epoch,train_loss,validation_rmse_mm");
  for (const TrainingEpoch& e : t.result.history)
    csv.Int(e.epoch).Fixed(e.train_loss, 8).Fixed(e.validation_rmse_mm, 4).EndRow();
  out.WriteText("training.csv", csv.str());
  nlohmann::json summary;
  summary["command"] = "train";
  summary["study"] = study.name;
  summary["train_throws"] = data.Select(Split::kTrain).size();
  summary["validation_throws"] = data.Select(Split::kValidation).size();
  summary["parameters"] = t.model.parameters();
  summary["epochs"] = t.result.history.size() - 1;
  summary["best_epoch"] = t.result.best_epoch;
  summary["stopped_early"] = t.result.stopped_early;
  summary["untrained_validation_rmse_mm"] = t.result.history.front().validation_rmse_mm;
  summary["best_validation_rmse_mm"] = t.result.best_validation_rmse_mm;
  summary["threads"] = study.prediction.bilstm.threads;
  summary["wall_s"] = wall_s;
  WriteStandardFiles(out, study, summary);
}

void WriteEvaluation(OutputDir& out, const Study& study, const Evaluation& e, double wall_s) {
  CsvWriter metrics(
      "model,test_throws,rmse_mm,mae_mm,final_rmse_mm,final_mae_mm,final_rmse_p95_mm,"
      "final_rmse_max_mm");
  CsvWriter predictions("model,throw,frame,t_s,x_m,y_m,z_m,true_x_m,true_y_m,true_z_m");
  nlohmann::json models;
  for (const ModelEvaluation& m : e.models) {
    const std::string name(ToString(m.model));
    nlohmann::json per_set;
    for (const auto& [n, s] : m.test_sets) {
      metrics.Text(name).Int(n).Fixed(s.pooled.rmse_mm, 4).Fixed(s.pooled.mae_mm, 4);
      metrics.Fixed(s.pooled.final_rmse_mm, 4).Fixed(s.pooled.final_mae_mm, 4);
      metrics.Fixed(s.final_rmse_p95_mm, 4).Fixed(s.final_rmse_max_mm, 4).EndRow();
      per_set[std::to_string(n)] = {{"rmse_mm", s.pooled.rmse_mm},
                                    {"mae_mm", s.pooled.mae_mm},
                                    {"final_rmse_mm", s.pooled.final_rmse_mm},
                                    {"final_mae_mm", s.pooled.final_mae_mm},
                                    {"final_rmse_p95_mm", s.final_rmse_p95_mm},
                                    {"latency_ms", m.latency_ms}};
    }
    models[name] = {{"test_sets", per_set}, {"latency_ms", m.latency_ms}};
    // The first test throws in full (the paper's Fig. 25).
    for (size_t i = 0; i < e.shown.size(); ++i) {
      const PredictionSample& s = e.shown[i];
      for (size_t k = 0; k < s.future_m.size(); ++k) {
        predictions.Text(name).Int(s.throw_index);
        predictions.Int(static_cast<long long>(s.observed.position_m.size() + k));
        predictions.Fixed(s.future_t_s[k], 6);
        for (int c = 0; c < 3; ++c) predictions.Fixed(m.shown[i][k][c], 6);
        for (int c = 0; c < 3; ++c) predictions.Fixed(s.future_m[k][c], 6);
        predictions.EndRow();
      }
    }
  }
  out.WriteText("metrics.csv", metrics.str());
  out.WriteText("predictions.csv", predictions.str());
  CsvWriter decision("model,observed_frames,test_throws,final_rmse_mm,predicted_final_rmse_mm");
  nlohmann::json by_frame = nlohmann::json::array();
  for (const DecisionFrameErrors& d : e.by_decision_frame) {
    decision.Text(std::string(ToString(d.model))).Int(d.frames).Int(d.throws);
    decision.Fixed(d.final_rmse_mm, 4);
    if (d.predicted_final_rmse_mm) {
      decision.Fixed(*d.predicted_final_rmse_mm, 4);
    } else {
      decision.Text("");
    }
    decision.EndRow();
    nlohmann::json row = {{"model", ToString(d.model)},
                          {"observed_frames", d.frames},
                          {"test_throws", d.throws},
                          {"final_rmse_mm", d.final_rmse_mm}};
    if (d.predicted_final_rmse_mm) row["predicted_final_rmse_mm"] = *d.predicted_final_rmse_mm;
    by_frame.push_back(row);
  }
  out.WriteText("decision_frames.csv", decision.str());
  nlohmann::json summary;
  summary["command"] = "evaluate";
  summary["study"] = study.name;
  summary["test_throws"] = e.test_throws;
  summary["models"] = models;
  summary["by_decision_frame"] = by_frame;
  summary["wall_s"] = wall_s;
  WriteStandardFiles(out, study, summary);
}

Command TrainCommand() {
  return {"train", std::string(PredictionHelp("train")),
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<TrainArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--dataset", a->dataset,
                           "dataset.csv or its folder (default: runs/<study name>/dataset)");
            AddCheckpointEvery(cmd, a->options.checkpoint_every, "epochs");
            AddResume(cmd, a->options.resume);
            return [a] { return RunTrain(*a); };
          }};
}

Command EvaluateCommand() {
  return {"evaluate", std::string(PredictionHelp("evaluate")),
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<EvaluateArgs>();
            AddStudyArgs(cmd, a->study);
            cmd.add_option("--dataset", a->dataset,
                           "dataset.csv or its folder (default: runs/<study name>/dataset)");
            cmd.add_option("--model", a->model,
                           "model.pt or its folder (default: runs/<study name>/train)");
            cmd.add_option("--models", a->models, "predictors, comma-separated")
                ->capture_default_str();
            return [a] { return RunEvaluate(*a); };
          }};
}

Command PredictCommand() {
  return {"predict", std::string(PredictionHelp("predict")),
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<PredictArgs>();
            AddStudyArgs(cmd, a->study);
            auto* observed =
                cmd.add_option("--observed", a->observed,
                               "CSV of observed positions: [frame,][t_s,]x_m,y_m,z_m[,sigma_m] (a "
                               "track.csv will do; real stamps may jitter and skip frames); "
                               "every row is used");
            cmd.add_option("--frames", a->frames,
                           "use only the first N rows of --observed (default: all of them)")
                ->check(CLI::Range(3, 1000000))
                ->needs(observed);
            auto* detections = cmd.add_option(
                "--detections", a->detections,
                "instead: a detections.csv of track (frame,camera,status,u_px,v_px,radius_px); "
                "the online estimator takes every camera's raw measurement frame by frame and "
                "writes online.csv, the catch point after every frame");
            observed->excludes(detections);
            cmd.callback([observed, detections] {
              if (observed->count() == 0 && detections->count() == 0) {
                throw CLI::RequiredError("--observed or --detections");
              }
            });
            cmd.add_option("--model", a->model,
                           "model.pt or its folder, for bilstm (default: runs/<study name>/train)");
            cmd.add_option("--dataset", a->dataset,
                           "dataset for knn and mean (default: runs/<study name>/dataset)");
            cmd.add_option("--models", a->models, "predictors, comma-separated")
                ->capture_default_str();
            return [a] { return RunPredict(*a); };
          }};
}

}  // namespace throwcam
