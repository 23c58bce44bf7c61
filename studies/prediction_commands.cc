// throwcam dataset / train / evaluate / predict: the catch-point prediction of Section 4.2 of
// the paper, and the predictors that compete with its Bi-LSTM.
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "prediction/bilstm.h"
#include "prediction/knn_predictor.h"
#include "prediction/physics_predictor.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/csv_reader.h"
#include "studies/prediction_data.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A file given as itself or as the run folder that holds it; the default run folder when empty.
std::filesystem::path FileIn(const std::string& given, const CommonArgs& args, const Study& study,
                             const std::string& command, const std::string& file) {
  std::filesystem::path p = given;
  if (given.empty()) {
    CommonArgs defaults = args;
    defaults.out_dir.clear();
    p = OutputPathFor(defaults, study, command);
  }
  if (std::filesystem::is_directory(p)) p /= file;
  return p;
}

PredictionDataset LoadDataset(const std::string& given, const CommonArgs& args,
                              const Study& study) {
  const std::filesystem::path path = FileIn(given, args, study, "dataset", "dataset.csv");
  if (!std::filesystem::exists(path)) {
    throw InputError(SourceLocation{path.string(), 0, 0},
                     "no dataset here; make one with `throwcam dataset " + args.study_path + "`");
  }
  return ReadDataset(path, study);
}

BiLstmPredictor LoadModel(const std::string& given, const CommonArgs& args, const Study& study) {
  const std::filesystem::path path = FileIn(given, args, study, "train", "model.pt");
  BiLstmPredictor model = BiLstmPredictor::Load(path);
  if (model.observed_frames() != study.prediction.observed_frames ||
      model.predicted_frames() != study.prediction.predicted_frames) {
    throw InputError(SourceLocation{path.string(), 0, 0},
                     "the model maps " + std::to_string(model.observed_frames()) + " -> " +
                         std::to_string(model.predicted_frames()) +
                         " frames; the study's prediction section asks for " +
                         std::to_string(study.prediction.observed_frames) + " -> " +
                         std::to_string(study.prediction.predicted_frames));
  }
  return model;
}

std::vector<std::string> ModelList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string m; std::getline(in, m, ',');) {
    if (m != "bilstm" && m != "physics" && m != "parabola" && m != "knn" && m != "mean") {
      throw InputError(SourceLocation{"--models", 0, 0},
                       "unknown model '" + m + "' (bilstm, physics, parabola, knn, mean)");
    }
    out.push_back(m);
  }
  if (out.empty()) throw InputError(SourceLocation{"--models", 0, 0}, "no model named");
  return out;
}

// The predictors by name, built for the study (k-NN from the dataset's non-test throws).
struct Predictors {
  std::map<std::string, std::unique_ptr<Predictor>> by_name;
  BiLstmPredictor* bilstm = nullptr;
};

Predictors MakePredictors(const std::vector<std::string>& names, const Study& study,
                          const PredictionDataset* data, const std::string& model_path,
                          const CommonArgs& args) {
  Predictors p;
  for (const std::string& name : names) {
    if (name == "bilstm") {
      auto m = std::make_unique<BiLstmPredictor>(LoadModel(model_path, args, study));
      p.bilstm = m.get();
      p.by_name[name] = std::move(m);
    } else if (name == "physics") {
      p.by_name[name] =
          std::make_unique<PhysicsPredictor>(FlightPriorOf(study), study.prediction.physics);
    } else if (name == "parabola") {
      p.by_name[name] = std::make_unique<ParabolaPredictor>(FlightPriorOf(study));
    } else {  // knn, mean: built from every throw that is not a test throw
      THROWCAM_CHECK(data != nullptr, "the " + name + " baseline needs the dataset");
      std::vector<const PredictionSample*> train = data->Select(Split::kTrain);
      for (const PredictionSample* s : data->Select(Split::kValidation)) train.push_back(s);
      if (name == "knn") {
        p.by_name[name] = std::make_unique<KnnPredictor>(train, study.prediction.knn_neighbours);
      } else {
        p.by_name[name] = std::make_unique<MeanFuturePredictor>(train);
      }
    }
  }
  return p;
}

}  // namespace

namespace {

// One checkpointed chunk of a dataset: its CSV rows and its counts.
struct DatasetChunk {
  std::string rows;
  long train = 0, validation = 0, test = 0;
  int excluded_lost = 0, excluded_short = 0;
  double error_sum_mm = 0.0;
  long error_count = 0;
};

constexpr const char* kChunkMagic = "# throwcam dataset checkpoint 1";

void WriteChunk(const fs::path& path, const DatasetChunk& c) {
  char counts[256];
  std::snprintf(counts, sizeof(counts), "counts %ld %ld %ld %d %d %.17g %ld\n", c.train,
                c.validation, c.test, c.excluded_lost, c.excluded_short, c.error_sum_mm,
                c.error_count);
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << kChunkMagic << "\n" << counts << c.rows;
    out.flush();
    THROWCAM_CHECK(out.good(), "cannot write the checkpoint", tmp.string());
  }
  fs::rename(tmp, path);  // a chunk exists whole or not at all
}

std::optional<DatasetChunk> ReadChunk(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string magic, counts;
  if (!std::getline(in, magic) || magic != kChunkMagic || !std::getline(in, counts)) {
    return std::nullopt;
  }
  DatasetChunk c;
  std::istringstream f(counts);
  std::string word;
  f >> word >> c.train >> c.validation >> c.test >> c.excluded_lost >> c.excluded_short >>
      c.error_sum_mm >> c.error_count;
  if (!f || word != "counts") return std::nullopt;
  std::ostringstream rest;
  rest << in.rdbuf();
  c.rows = rest.str();
  return c;
}


}  // namespace

int RunDataset(const CommonArgs& args, const DatasetArgs& dataset) {
  const auto start = Clock::now();
  if (!dataset.sensor.empty() && dataset.sensor != "image" && dataset.sensor != "analytic") {
    throw InputError(SourceLocation{"--sensor", 0, 0},
                     "must be 'image' or 'analytic', found '" + dataset.sensor + "'");
  }
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  const std::string sensor = dataset.sensor.empty() ? study.prediction.sensor : dataset.sensor;
  OutputDir out(OutputPathFor(args, study, "dataset"));

  // Checkpoints: one file per chunk of throws, beside the output folder, kept until the
  // dataset is whole. --resume reuses the chunks of an interrupted run of the same study.
  const fs::path checkpoint = PrepareCheckpoint(
      out, ResolvedStudyYaml(study) + "# sensor: " + sensor + "\n", dataset.resume);

  const int total = study.prediction.throws + study.prediction.TestThrows();
  const int every = dataset.checkpoint_every;
  DatasetChunk all;
  std::vector<std::string> cameras;
  int reused = 0;
  for (int first = 0; first < total; first += every) {
    const int count = std::min(every, total - first);
    const fs::path file =
        checkpoint / ("chunk-" + std::to_string(first) + "-" + std::to_string(count) + ".csv");
    std::optional<DatasetChunk> chunk;
    if (dataset.resume) chunk = ReadChunk(file);
    if (chunk) {
      ++reused;
    } else {
      DatasetOptions options;
      options.sensor = sensor;
      options.threads = dataset.threads;
      options.show_progress = !args.quiet;
      options.first_throw = first;
      options.throws = count;
      const DatasetBuild build = BuildDataset(study, options);
      cameras = build.cameras;
      chunk = DatasetChunk{};
      chunk->rows = DatasetCsv(build.data, /*header=*/false);
      chunk->train = static_cast<long>(build.data.Select(Split::kTrain).size());
      chunk->validation = static_cast<long>(build.data.Select(Split::kValidation).size());
      chunk->test = static_cast<long>(build.data.Select(Split::kTest).size());
      chunk->excluded_lost = build.excluded_lost;
      chunk->excluded_short = build.excluded_short;
      chunk->error_sum_mm = build.observed_error_sum_mm;
      chunk->error_count = build.observed_error_count;
      WriteChunk(file, *chunk);
    }
    all.rows += chunk->rows;
    all.train += chunk->train;
    all.validation += chunk->validation;
    all.test += chunk->test;
    all.excluded_lost += chunk->excluded_lost;
    all.excluded_short += chunk->excluded_short;
    all.error_sum_mm += chunk->error_sum_mm;
    all.error_count += chunk->error_count;
    if (!args.quiet && isatty(2)) {
      std::fprintf(stderr, "\rdataset: %d/%d throws", first + count, total);
      std::fflush(stderr);
    }
  }
  if (!args.quiet && isatty(2)) std::fprintf(stderr, "\n");
  if (cameras.empty()) {
    std::string names;
    for (const std::string& n : study.prediction.cameras) names += (names.empty() ? "" : ",") + n;
    for (int i : SelectCameras(study, names)) cameras.push_back(study.cameras[static_cast<size_t>(i)].name);
  }
  PredictionDataset empty;
  out.WriteText("dataset.csv", DatasetCsv(empty) + all.rows);
  const double mean_error =
      all.error_count ? all.error_sum_mm / static_cast<double>(all.error_count) : 0.0;

  nlohmann::json summary;
  summary["command"] = "dataset";
  summary["study"] = study.name;
  summary["sensor"] = sensor;
  summary["cameras"] = cameras;
  summary["observed_frames"] = study.prediction.observed_frames;
  summary["predicted_frames"] = study.prediction.predicted_frames;
  summary["train_throws"] = all.train;
  summary["validation_throws"] = all.validation;
  summary["test_throws"] = all.test;
  summary["excluded_lost_frames"] = all.excluded_lost;
  summary["excluded_short_flights"] = all.excluded_short;
  summary["observed_mean_error_mm"] = mean_error;
  summary["threads"] = dataset.threads;
  summary["wall_s"] = SecondsSince(start);
  WriteStandardFiles(out, study, summary);
  out.Commit();
  fs::remove_all(checkpoint);
  if (!args.quiet) {
    std::printf("dataset: %ld training, %ld validation, %ld test throws observed by %s (%s); "
                "excluded %d with lost frames, %d short flights; observed frames' mean error "
                "%.3f mm%s\nwrote %s/{dataset.csv, summary.json, study.resolved.yaml}\n",
                all.train, all.validation, all.test, summary["cameras"].dump().c_str(),
                sensor.c_str(), all.excluded_lost, all.excluded_short, mean_error,
                reused ? (" (" + std::to_string(reused) + " chunks from the checkpoint)").c_str()
                       : "",
                out.final_path().c_str());
  }
  return 0;
}

int RunTrain(const CommonArgs& args, const TrainArgs& train) {
  const auto start = Clock::now();
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  const PredictionDataset data = LoadDataset(train.dataset, args, study);
  if (data.Select(Split::kTrain).size() < 2 || data.Select(Split::kValidation).empty()) {
    throw InputError(SourceLocation{train.dataset.empty() ? "dataset" : train.dataset, 0, 0},
                     "the dataset needs at least 2 training and 1 validation throw");
  }
  OutputDir out(OutputPathFor(args, study, "train"));
  const BiLstmOptions& options = study.prediction.bilstm;
  const bool show = !args.quiet;
  // The training state is checkpointed beside the output folder until the model is saved.
  const fs::path checkpoint = PrepareCheckpoint(out, ResolvedStudyYaml(study), train.resume);
  TrainingCheckpoint checkpointing;
  checkpointing.path = checkpoint / "training.pt";
  checkpointing.every = train.checkpoint_every;
  checkpointing.resume = train.resume;
  TrainingResult result;
  const BiLstmPredictor model = BiLstmPredictor::Train(
      data, options, static_cast<std::uint64_t>(study.seed), &result,
      [&](const TrainingEpoch& e) {
        if (show && (e.epoch % 10 == 0)) {
          std::fprintf(stderr, "train: epoch %d, loss %.5f, validation RMSE %.3f mm (%.0f s)\n",
                       e.epoch, e.train_loss, e.validation_rmse_mm, e.wall_s);
        }
      },
      checkpointing);
  model.Save(out.File("model.pt"));
  CsvWriter csv("epoch,train_loss,validation_rmse_mm");
  for (const TrainingEpoch& e : result.history)
    csv.Int(e.epoch).Fixed(e.train_loss, 8).Fixed(e.validation_rmse_mm, 4).EndRow();
  out.WriteText("training.csv", csv.str());

  nlohmann::json summary;
  summary["command"] = "train";
  summary["study"] = study.name;
  summary["train_throws"] = data.Select(Split::kTrain).size();
  summary["validation_throws"] = data.Select(Split::kValidation).size();
  summary["parameters"] = model.parameters();
  summary["epochs"] = result.history.size() - 1;
  summary["best_epoch"] = result.best_epoch;
  summary["stopped_early"] = result.stopped_early;
  summary["untrained_validation_rmse_mm"] = result.history.front().validation_rmse_mm;
  summary["best_validation_rmse_mm"] = result.best_validation_rmse_mm;
  summary["threads"] = options.threads;
  summary["wall_s"] = SecondsSince(start);
  WriteStandardFiles(out, study, summary);
  out.Commit();
  fs::remove_all(checkpoint);
  if (show) {
    std::printf("trained the Bi-LSTM (%ld parameters) on %zu throws: %zu epochs, best validation "
                "RMSE %.3f mm at epoch %d (untrained %.1f mm), %.0f s\n"
                "wrote %s/{model.pt, training.csv, summary.json, study.resolved.yaml}\n",
                model.parameters(), data.Select(Split::kTrain).size(), result.history.size() - 1,
                result.best_validation_rmse_mm, result.best_epoch,
                result.history.front().validation_rmse_mm, SecondsSince(start),
                out.final_path().c_str());
  }
  return 0;
}

int RunEvaluate(const CommonArgs& args, const EvaluateArgs& evaluate) {
  const auto start = Clock::now();
  const std::vector<std::string> names = ModelList(evaluate.models);
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  const PredictionDataset data = LoadDataset(evaluate.dataset, args, study);
  const std::vector<const PredictionSample*> test = data.Select(Split::kTest);
  if (test.empty()) {
    throw InputError(SourceLocation{"dataset", 0, 0}, "the dataset has no test throws");
  }
  Predictors predictors = MakePredictors(names, study, &data, evaluate.model, args);
  OutputDir out(OutputPathFor(args, study, "evaluate"));

  CsvWriter metrics(
      "model,test_throws,rmse_mm,mae_mm,final_rmse_mm,final_mae_mm,final_rmse_p95_mm,"
      "final_rmse_max_mm");
  CsvWriter predictions("model,throw,frame,t_s,x_m,y_m,z_m,true_x_m,true_y_m,true_z_m");
  nlohmann::json models;
  std::string table;  // what is printed: one line per model and test set
  std::vector<int> sets;
  for (int n : study.prediction.test_sets) sets.push_back(std::min(n, static_cast<int>(test.size())));
  for (const std::string& name : names) {
    const Predictor& predictor = *predictors.by_name.at(name);
    // Every test throw (the test sets are nested prefixes of it).
    std::vector<std::vector<Vec3>> predicted;
    if (predictors.bilstm && name == "bilstm") {
      std::vector<const ObservedTrack*> observed;
      for (const PredictionSample* s : test) observed.push_back(&s->observed);
      predicted = predictors.bilstm->PredictMany(observed);
    } else {
      for (const PredictionSample* s : test)
        predicted.push_back(predictor.Predict(s->observed, s->future_t_s).future_m);
    }
    // Latency of one prediction, as the catching robot would call it.
    const int timed = std::min<int>(200, static_cast<int>(test.size()));
    const auto t0 = Clock::now();
    for (int i = 0; i < timed; ++i) {
      const PredictionSample* s = test[static_cast<size_t>(i)];
      (void)predictor.Predict(s->observed, s->future_t_s);
    }
    const double latency_ms = 1000.0 * SecondsSince(t0) / timed;

    nlohmann::json per_set;
    for (int n : sets) {
      std::vector<std::vector<Vec3>> p(predicted.begin(), predicted.begin() + n), a;
      for (int i = 0; i < n; ++i) a.push_back(test[static_cast<size_t>(i)]->future_m);
      const TestSetErrors e = Aggregate(p, a);
      metrics.Text(name).Int(n).Fixed(e.pooled.rmse_mm, 4).Fixed(e.pooled.mae_mm, 4);
      metrics.Fixed(e.pooled.final_rmse_mm, 4).Fixed(e.pooled.final_mae_mm, 4);
      metrics.Fixed(e.final_rmse_p95_mm, 4).Fixed(e.final_rmse_max_mm, 4).EndRow();
      char line[200];
      std::snprintf(line, sizeof(line), "%-9s %11d %10.3f %9.3f %16.3f %15.3f %13.3f\n",
                    name.c_str(), n, e.pooled.rmse_mm, e.pooled.mae_mm, e.pooled.final_rmse_mm,
                    e.pooled.final_mae_mm, latency_ms);
      table += line;
      per_set[std::to_string(n)] = {{"rmse_mm", e.pooled.rmse_mm},
                                    {"mae_mm", e.pooled.mae_mm},
                                    {"final_rmse_mm", e.pooled.final_rmse_mm},
                                    {"final_mae_mm", e.pooled.final_mae_mm},
                                    {"final_rmse_p95_mm", e.final_rmse_p95_mm},
                                    {"latency_ms", latency_ms}};
    }
    models[name] = {{"test_sets", per_set}, {"latency_ms", latency_ms}};
    // The first test throws in full (the paper's Fig. 25).
    for (size_t i = 0; i < std::min<size_t>(5, test.size()); ++i) {
      const PredictionSample& s = *test[i];
      for (size_t k = 0; k < s.future_m.size(); ++k) {
        predictions.Text(name).Int(s.throw_index).Int(static_cast<long long>(
            s.observed.position_m.size() + k));
        predictions.Fixed(s.future_t_s[k], 6);
        for (int c = 0; c < 3; ++c) predictions.Fixed(predicted[i][k][c], 6);
        for (int c = 0; c < 3; ++c) predictions.Fixed(s.future_m[k][c], 6);
        predictions.EndRow();
      }
    }
  }
  out.WriteText("metrics.csv", metrics.str());
  out.WriteText("predictions.csv", predictions.str());
  nlohmann::json summary;
  summary["command"] = "evaluate";
  summary["study"] = study.name;
  summary["test_throws"] = test.size();
  summary["models"] = models;
  summary["wall_s"] = SecondsSince(start);
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    std::cout << "model     test throws  RMSE (mm)  MAE (mm)  final RMSE (mm)  final MAE (mm)  "
                 "latency (ms)\n";
    std::cout << table;
    std::cout << "wrote " << out.final_path().string()
              << "/{metrics.csv, predictions.csv, summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

int RunPredict(const CommonArgs& args, const PredictArgs& predict) {
  const std::vector<std::string> names = ModelList(predict.models);
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  const int m = study.prediction.observed_frames, n = study.prediction.predicted_frames;
  if (predict.observed.empty()) {
    throw InputError(SourceLocation{"--observed", 0, 0}, "give the observed positions (CSV)");
  }
  const CsvTable csv = CsvTable::Read(predict.observed);
  const size_t c_frame = csv.Column("frame");
  const size_t c_x[3] = {csv.Column("x_m"), csv.Column("y_m"), csv.Column("z_m")};
  const bool has_t = csv.HasColumn("t_s");
  // Frames 0 .. m-1 after the first row's frame; rows without a position are lost frames.
  ObservedTrack observed;
  long long first = -1;
  int lost = 0;
  for (size_t r = 0; r < csv.rows(); ++r) {
    const long long frame = csv.Integer(r, c_frame);
    if (first < 0) first = frame;
    if (frame - first >= m) break;
    if (csv.Empty(r, c_x[0]) || csv.Empty(r, c_x[1]) || csv.Empty(r, c_x[2])) {
      ++lost;
      continue;
    }
    observed.t_s.push_back(has_t ? csv.Number(r, csv.Column("t_s"))
                                 : static_cast<double>(frame) / study.capture.fps);
    observed.position_m.emplace_back(csv.Number(r, c_x[0]), csv.Number(r, c_x[1]),
                                     csv.Number(r, c_x[2]));
    observed.sigma_m.push_back(0.0);
  }
  const bool complete = observed.frames() == m && lost == 0;
  for (const std::string& name : names) {
    if ((name == "bilstm" || name == "knn") && !complete) {  // they take every frame
      throw InputError(SourceLocation{predict.observed, 0, 0},
                       "the " + name + " model needs " + std::to_string(m) +
                           " consecutive observed frames; this file gives " +
                           std::to_string(observed.frames()) + " (" + std::to_string(lost) +
                           " lost)");
    }
  }
  if (observed.frames() < 3) {
    throw InputError(SourceLocation{predict.observed, 0, 0},
                     "at least 3 observed positions are needed, found " +
                         std::to_string(observed.frames()));
  }
  std::unique_ptr<PredictionDataset> data;
  for (const std::string& name : names)
    if ((name == "knn" || name == "mean") && !data)
      data = std::make_unique<PredictionDataset>(LoadDataset(predict.dataset, args, study));
  Predictors predictors = MakePredictors(names, study, data.get(), predict.model, args);
  std::vector<double> future_t;
  for (int k = 0; k < n; ++k)
    future_t.push_back(static_cast<double>(first + m + k) / study.capture.fps);
  std::printf("from %d observed frames (%d lost) of %s:\n", observed.frames(), lost,
              predict.observed.c_str());
  for (const std::string& name : names) {
    const auto t0 = Clock::now();
    const PredictedTrack p = predictors.by_name.at(name)->Predict(observed, future_t);
    const double ms = 1000.0 * SecondsSince(t0);
    std::printf("%s (%.2f ms):\n", name.c_str(), ms);
    for (int k = 0; k < n; ++k) {
      const Vec3& x = p.future_m[static_cast<size_t>(k)];
      std::printf("  frame %lld  t = %.4f s  x = %.4f  y = %.4f  z = %.4f m\n", first + m + k,
                  future_t[static_cast<size_t>(k)], x.x(), x.y(), x.z());
    }
    if (p.catch_m) {
      std::printf("  catch point (y = %.3f m): x = %.4f  z = %.4f m\n", study.capture.catch_plane_y_m,
                  p.catch_m->x(), p.catch_m->z());
    }
  }
  return 0;
}

}  // namespace throwcam
