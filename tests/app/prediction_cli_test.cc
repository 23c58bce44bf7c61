// dataset, train, evaluate and predict end to end, and what they do with bad models and
// datasets.
#include <gtest/gtest.h>

#include <map>

#include <nlohmann/json.hpp>

#include "tests/app/cli_support.h"

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

// The realistic prediction study, small: 60 training throws, test sets of 10 and 20, the
// analytic sensor, a tiny Bi-LSTM trained for a few epochs.
std::string SmallPredictionStudy(const fs::path& dir, int observed_frames = 12) {
  std::string text =
      ReadFile(std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/prediction-realistic.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("throws: 3000", "throws: 60");
  replace("test_sets: [100, 200, 500, 1000]", "test_sets: [10, 20]");
  replace("sensor: image", "sensor: analytic");
  replace("observed_frames: 12", "observed_frames: " + std::to_string(observed_frames));
  replace("plant_file: lab.yaml",
          "plant_file: " + std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/lab.yaml");
  text += "  bilstm: {units: 8, max_epochs: 3, batch_size: 16}\n";
  text = throwcam::WithIdealRig(text);
  const fs::path path = dir / ("prediction-" + std::to_string(observed_frames) + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

TEST_F(Cli, DatasetIsTheSameOnOneAndTwoThreads) {
  const std::string study = SmallPredictionStudy(work_);
  for (int threads : {1, 2}) {
    const RunResult r = RunThrowcam("dataset " + study + " --quiet --threads " +
                                    std::to_string(threads) + " --out " +
                                    (work_ / std::to_string(threads)).string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(ReadFile(work_ / "1" / "dataset.csv"), ReadFile(work_ / "2" / "dataset.csv"));
  const auto rows = ReadCsv(work_ / "1" / "dataset.csv");
  EXPECT_EQ(rows[0].size(), 12u);
  EXPECT_EQ(rows.size(), 1u + 80u * 17u);  // 60 training/validation + 20 test throws
}

class PredictionCommands : public Cli {};

TEST_F(PredictionCommands, DatasetTrainEvaluatePredict) {
  const std::string study = SmallPredictionStudy(work_);
  const std::string data = (work_ / "data").string(), model = (work_ / "model").string();
  ASSERT_EQ(RunThrowcam("dataset " + study + " --quiet --out " + data).exit_code, 0);
  RunResult r = RunThrowcam("train " + study + " --dataset " + data + " --out " + model);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(work_ / "model" / "model.pt"));
  EXPECT_EQ(ReadCsv(work_ / "model" / "training.csv").size(), 1u + 4u);  // epochs 0-3

  r = RunThrowcam("evaluate " + study + " --dataset " + data + " --model " + model + " --out " +
                  (work_ / "eval").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto metrics = ReadCsv(work_ / "eval" / "metrics.csv");
  EXPECT_EQ(metrics.size(), 1u + 6u * 2u);  // 6 models x 2 test sets
  const nlohmann::json summary =
      nlohmann::json::parse(ReadFile(work_ / "eval" / "summary.json"));
  for (const char* m : {"bilstm", "physics", "ekf", "parabola", "knn", "mean"}) {
    for (const char* n : {"10", "20"}) {
      const auto& e = summary["models"][m]["test_sets"][n];
      for (const char* key : {"rmse_mm", "mae_mm", "final_rmse_mm", "final_mae_mm", "latency_ms"})
        EXPECT_TRUE(e.contains(key)) << m << " " << n << " " << key;
    }
  }
  // The physics predictor on realistic throws, 3 cameras: millimetres (issue's goal: 3 mm).
  EXPECT_LT(summary["models"]["physics"]["test_sets"]["20"]["final_rmse_mm"].get<double>(), 3.0);
  EXPECT_LT(summary["models"]["ekf"]["test_sets"]["20"]["final_rmse_mm"].get<double>(), 3.0);
  // The final point after fewer frames, for the models that take any number: the ekf's
  // predicted error beside its measured one, and both sharpen as frames come in.
  const auto decision = ReadCsv(work_ / "eval" / "decision_frames.csv");
  ASSERT_EQ(decision.front(), (std::vector<std::string>{"model", "observed_frames", "test_throws",
                                                         "final_rmse_mm",
                                                         "predicted_final_rmse_mm"}));
  std::map<std::string, std::vector<double>> rmse;
  for (size_t i = 1; i < decision.size(); ++i) {
    rmse[decision[i][0]].push_back(std::stod(decision[i][3]));
    // (a trailing empty field ends the row early here)
    const bool predicted = decision[i].size() == 5 && !decision[i][4].empty();
    EXPECT_EQ(predicted, decision[i][0] == "ekf") << i;
  }
  ASSERT_EQ(rmse.size(), 2u);  // ekf and physics
  for (const auto& [name, v] : rmse) {
    ASSERT_GE(v.size(), 2u) << name;
    EXPECT_LT(v.back(), v.front()) << name;
  }

  // predict from a track-like CSV: the first test throw's observed frames.
  const auto rows = ReadCsv(work_ / "data" / "dataset.csv");
  std::ofstream observed(work_ / "observed.csv");
  observed << "frame,t_s,x_m,y_m,z_m\n";
  std::vector<std::string> last_actual;
  for (size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][1] != "test") continue;
    if (rows[i][4] == "observed") {
      observed << rows[i][2] << "," << rows[i][3] << "," << rows[i][5] << "," << rows[i][6] << ","
               << rows[i][7] << "\n";
    } else if (rows[i][2] == "16") {
      last_actual = rows[i];
      break;
    }
  }
  observed.close();
  r = RunThrowcam("predict " + study + " --observed " + (work_ / "observed.csv").string() +
                  " --models physics,ekf,bilstm,knn,parabola --model " + model + " --dataset " +
                  data);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("catch point"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ekf"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frame 16"), std::string::npos) << r.out;
  ASSERT_FALSE(last_actual.empty());
}

TEST_F(PredictionCommands, BadModelsAndDatasetsExitTwoWithOneMessage) {
  const std::string study = SmallPredictionStudy(work_);
  const std::string data = (work_ / "data").string();
  // No dataset yet.
  RunResult r = RunThrowcam("train " + study + " --dataset " + data + " --out " +
                            (work_ / "m").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("throwcam dataset"), std::string::npos) << r.err;
  ASSERT_EQ(RunThrowcam("dataset " + study + " --quiet --out " + data).exit_code, 0);
  // A corrupt model file.
  std::ofstream(work_ / "bad.pt") << "PK\x03\x04 this is not a model";
  r = RunThrowcam("evaluate " + study + " --dataset " + data + " --model " +
                  (work_ / "bad.pt").string() + " --out " + (work_ / "e").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.pt"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "e"));
  // A model trained for 12 observed frames, asked to serve a study that observes 10.
  ASSERT_EQ(RunThrowcam("train " + study + " --quiet --dataset " + data + " --out " +
                        (work_ / "m").string())
                .exit_code,
            0);
  const std::string ten = SmallPredictionStudy(work_, 10);
  r = RunThrowcam("predict " + ten + " --observed " + (work_ / "none.csv").string() +
                  " --models physics");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.csv"), std::string::npos) << r.err;
  // The 12-frame dataset read for the 10-frame study: file:line and what is wrong.
  r = RunThrowcam("evaluate " + ten + " --dataset " + data + " --models physics --out " +
                  (work_ / "e").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("dataset.csv:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("observes 10 frames"), std::string::npos) << r.err;
  r = RunThrowcam("evaluate " + ten + " --dataset " + data + " --models bilstm --model " +
                  (work_ / "m").string() + " --out " + (work_ / "e").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(work_ / "e"));
  // Unknown model names.
  r = RunThrowcam("evaluate " + study + " --dataset " + data + " --models physics,magic");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("magic"), std::string::npos) << r.err;
}

}  // namespace

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

// Kill -9 a dataset run once it has checkpointed some chunks: nothing appears under the final
// name, and --resume finishes it into exactly the files of an uninterrupted run.
class Resume : public Cli {};

TEST_F(Resume, KilledDatasetResumesToTheUninterruptedResult) {
  std::string study = SmallPredictionStudy(work_);
  {
    // 10 + 5 throws in 5 chunks, through the image pipeline: slow enough to kill mid-way.
    std::string text = ReadFile(study);
    text.replace(text.find("sensor: analytic"), 16, "sensor: image");
    text.replace(text.find("throws: 60"), 10, "throws: 10");
    text.replace(text.find("test_sets: [10, 20]"), 19, "test_sets: [5]");
    std::ofstream(study) << text;
  }
  const std::string common = "dataset " + study + " --quiet --threads 1 --checkpoint-every 3";
  ASSERT_EQ(RunThrowcam(common + " --out " + (work_ / "whole").string()).exit_code, 0);

  const fs::path out = work_ / "killed", checkpoint = work_ / "killed.checkpoint";
  auto chunks = [&]() {
    int n = 0;
    if (fs::exists(checkpoint))
      for (const auto& e : fs::directory_iterator(checkpoint))
        n += e.path().extension() == ".csv" ? 1 : 0;
    return n;
  };
  RunThrowcamAndKillWhen(common + " --out " + out.string(), work_, [&] { return chunks() >= 2; });
  ASSERT_GE(chunks(), 2) << "the run never checkpointed";
  EXPECT_FALSE(fs::exists(out)) << "a killed run left output under the final name";
  const int kept = chunks();
  EXPECT_LT(kept, 5) << "the run finished before it was killed";

  const RunResult r = RunThrowcam(common + " --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(out / "dataset.csv"), ReadFile(work_ / "whole" / "dataset.csv"));
  auto without_timing = [](nlohmann::json j) {
    j.erase("wall_s");
    return j.dump();
  };
  EXPECT_EQ(without_timing(nlohmann::json::parse(ReadFile(out / "summary.json"))),
            without_timing(nlohmann::json::parse(ReadFile(work_ / "whole" / "summary.json"))));
  EXPECT_FALSE(fs::exists(checkpoint)) << "the checkpoint outlived the finished dataset";

  // A checkpoint of another study is refused, not mixed in.
  RunThrowcamAndKillWhen(common + " --out " + out.string(), work_, [&] { return chunks() >= 1; });
  const std::string other = SmallPredictionStudy(work_, 10);
  const RunResult refused = RunThrowcam("dataset " + other + " --quiet --resume --checkpoint-every 3 --out " + out.string());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("another study"), std::string::npos) << refused.err;
}

}  // namespace

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

// Same study and seed: the same CSV and JSON bytes on 1 and 2 threads and on a rerun, but for
// the fields that say how long the run took or how many threads it had.
TEST_F(Cli, OutputsAreTheSameOnOneAndTwoThreadsAndOnARerun) {
  const std::string scene = SmallScene(work_, 3);
  const std::string prediction = SmallPredictionStudy(work_);
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs = {
      {"observe " + scene + " --sensor analytic", {"errors.csv", "measurements.csv"}},
      {"grid " + scene, {"grid.csv", "best.csv"}},
      {"dataset " + prediction, {"dataset.csv"}}};
  auto summary = [](const fs::path& p) {
    nlohmann::json j = nlohmann::json::parse(ReadFile(p / "summary.json"));
    j.erase("wall_s");
    j.erase("threads");
    return j.dump();
  };
  for (const auto& [command, files] : runs) {
    std::vector<fs::path> outs;
    for (const char* threads : {"1", "2", "2"}) {
      outs.push_back(work_ / ("run" + std::to_string(outs.size())));
      const RunResult r = RunThrowcam(command + " --quiet --threads " + threads + " --out " +
                                      outs.back().string());
      ASSERT_EQ(r.exit_code, 0) << command << ": " << r.err;
    }
    for (size_t i = 1; i < outs.size(); ++i) {
      for (const std::string& f : files)
        EXPECT_EQ(ReadFile(outs[0] / f), ReadFile(outs[i] / f)) << command << " " << f;
      EXPECT_EQ(summary(outs[0]), summary(outs[i])) << command;
      EXPECT_EQ(ReadFile(outs[0] / "study.resolved.yaml"),
                ReadFile(outs[i] / "study.resolved.yaml"));
    }
    for (const fs::path& o : outs) fs::remove_all(o);
  }
}

}  // namespace

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

// Kill -9 a training once it has checkpointed: --resume finishes it into the model and the
// training history of an uninterrupted run.
TEST_F(Resume, KilledTrainingResumesToTheUninterruptedModel) {
  std::string study = SmallPredictionStudy(work_);
  {
    std::string text = ReadFile(study);
    text.replace(text.find("max_epochs: 3"), 13, "max_epochs: 150, patience: 150");
    std::ofstream(study) << text;
  }
  const std::string data = (work_ / "data").string();
  ASSERT_EQ(RunThrowcam("dataset " + study + " --quiet --out " + data).exit_code, 0);
  const std::string common = "train " + study + " --quiet --dataset " + data + " --checkpoint-every 5";
  ASSERT_EQ(RunThrowcam(common + " --out " + (work_ / "whole").string()).exit_code, 0);

  const fs::path out = work_ / "killed", checkpoint = work_ / "killed.checkpoint" / "training.pt";
  RunThrowcamAndKillWhen(common + " --out " + out.string(), work_,
                         [&] { return fs::exists(checkpoint); });
  ASSERT_TRUE(fs::exists(checkpoint)) << "the training never checkpointed";
  EXPECT_FALSE(fs::exists(out)) << "a killed training left output under the final name";

  const RunResult r = RunThrowcam(common + " --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(out / "training.csv"), ReadFile(work_ / "whole" / "training.csv"));
  EXPECT_FALSE(fs::exists(work_ / "killed.checkpoint"));
  // The same weights: the same predictions.
  const std::string eval = "evaluate " + study + " --quiet --models bilstm --dataset " + data;
  ASSERT_EQ(RunThrowcam(eval + " --model " + out.string() + " --out " + (work_ / "e1").string()).exit_code, 0);
  ASSERT_EQ(RunThrowcam(eval + " --model " + (work_ / "whole").string() + " --out " + (work_ / "e2").string()).exit_code, 0);
  EXPECT_EQ(ReadFile(work_ / "e1" / "metrics.csv"), ReadFile(work_ / "e2" / "metrics.csv"));
  EXPECT_EQ(ReadFile(work_ / "e1" / "predictions.csv"), ReadFile(work_ / "e2" / "predictions.csv"));
}

}  // namespace

namespace {

using namespace throwcam_cli;  // NOLINT(google-build-using-namespace): test helpers

int LinesIn(const fs::path& p) {
  std::ifstream in(p);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Kill -9 a grid through the image pipeline once it has scored some points: --resume scores
// the rest and writes exactly the files of an uninterrupted run.
TEST_F(Resume, KilledGridResumesToTheUninterruptedResult) {
  const std::string study = SmallScene(work_, 1);  // one throw per placement
  // 24 placements through the image pipeline.
  const std::string common = "grid " + study + " --quiet --threads 1 --spacing-mm 1250 --sensor image";
  ASSERT_EQ(RunThrowcam(common + " --out " + (work_ / "whole").string()).exit_code, 0);

  const fs::path out = work_ / "killed", points = work_ / "killed.checkpoint" / "points.csv";
  RunThrowcamAndKillWhen(common + " --out " + out.string(), work_,
                         [&] { return LinesIn(points) >= 8; });
  ASSERT_GE(LinesIn(points), 8) << "the grid never checkpointed";
  EXPECT_FALSE(fs::exists(out));
  EXPECT_LT(LinesIn(points), 25) << "the grid finished before it was killed";

  const RunResult r = RunThrowcam(common + " --resume --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(ReadFile(out / "grid.csv"), ReadFile(work_ / "whole" / "grid.csv"));
  EXPECT_EQ(ReadFile(out / "best.csv"), ReadFile(work_ / "whole" / "best.csv"));
  EXPECT_FALSE(fs::exists(work_ / "killed.checkpoint"));
}

}  // namespace
