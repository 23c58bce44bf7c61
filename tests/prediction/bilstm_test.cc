// The encoder-decoder Bi-LSTM: it learns, it saves and loads exactly, and it refuses files
// that are not its models.
#include "prediction/bilstm.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "dynamics/cvode_integrator.h"
#include "dynamics/flight_model.h"

namespace throwcam {
namespace {

// Noise-free flights whose speed and heading vary: a small version of the paper's dataset.
PredictionDataset SmallDataset(int throws) {
  PredictionDataset data;
  CvodeIntegrator integrator;
  const FlightModel model = FlightModel::Make(ObjectProperties{}, Environment{}, Vec3::Zero());
  CaptureOptions capture;
  capture.catch_plane_y_m = 4.0;
  for (int i = 0; i < throws; ++i) {
    const double speed = 10.5 + 1.0 * ((i * 37) % throws) / throws;
    const double azimuth = 0.05 * (((i * 11) % 7) - 3) / 3.0;
    const Vec3 v = speed * Vec3(std::sin(azimuth), std::cos(azimuth), 0.14);
    const Trajectory t = integrator.Fly(model, Vec3::Zero(), v, capture);
    PredictionSample s;
    s.throw_index = i;
    s.split = i % 5 == 0 ? Split::kValidation : Split::kTrain;
    for (int k = 0; k < 12; ++k) {
      s.observed.t_s.push_back(t.t_s[static_cast<size_t>(k)]);
      s.observed.position_m.push_back(t.position_m[static_cast<size_t>(k)]);
      s.observed.sigma_m.push_back(0.0);
    }
    for (int k = 12; k < 17; ++k) {
      s.future_t_s.push_back(t.t_s[static_cast<size_t>(k)]);
      s.future_m.push_back(t.position_m[static_cast<size_t>(k)]);
    }
    data.samples.push_back(s);
  }
  return data;
}

BiLstmOptions TinyOptions() {
  BiLstmOptions o;
  o.units = 8;
  o.max_epochs = 60;
  o.patience = 60;
  o.batch_size = 8;
  o.learning_rate = 5e-3;
  o.threads = 1;
  return o;
}

TEST(BiLstm, HasThePapersShapeAndLearns) {
  const PredictionDataset data = SmallDataset(60);
  TrainingResult result;
  const BiLstmPredictor model = BiLstmPredictor::Train(data, TinyOptions(), 7, &result);
  EXPECT_EQ(model.observed_frames(), 12);
  EXPECT_EQ(model.predicted_frames(), 5);
  // Encoder LSTM(3 -> 8) and decoder LSTM(16 -> 8), both ways, and the dense layer 16 -> 3.
  const long encoder = 2 * 4 * 8 * (3 + 8 + 2), decoder = 2 * 4 * 8 * (16 + 8 + 2);
  EXPECT_EQ(model.parameters(), encoder + decoder + 16 * 3 + 3);
  ASSERT_GE(result.history.size(), 2u);
  const double untrained = result.history.front().validation_rmse_mm;
  EXPECT_LT(result.best_validation_rmse_mm, 0.2 * untrained)
      << "untrained " << untrained << " mm, best " << result.best_validation_rmse_mm << " mm";
  EXPECT_LT(result.history.back().train_loss, 0.2 * result.history[1].train_loss);
}

TEST(BiLstm, TrainingIsSeeded) {
  const PredictionDataset data = SmallDataset(30);
  BiLstmOptions o = TinyOptions();
  o.max_epochs = 5;
  TrainingResult a, b;
  const BiLstmPredictor ma = BiLstmPredictor::Train(data, o, 3, &a);
  const BiLstmPredictor mb = BiLstmPredictor::Train(data, o, 3, &b);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i)
    EXPECT_EQ(a.history[i].validation_rmse_mm, b.history[i].validation_rmse_mm);
}

TEST(BiLstm, SaveAndLoadGiveIdenticalPredictions) {
  const PredictionDataset data = SmallDataset(30);
  BiLstmOptions o = TinyOptions();
  o.max_epochs = 5;
  const BiLstmPredictor model = BiLstmPredictor::Train(data, o, 1, nullptr);
  const auto path = std::filesystem::temp_directory_path() / "throwcam_bilstm_test.pt";
  model.Save(path);
  const BiLstmPredictor loaded = BiLstmPredictor::Load(path);
  EXPECT_EQ(loaded.units(), 8);
  for (const PredictionSample& s : data.samples) {
    const PredictedTrack a = model.Predict(s.observed, s.future_t_s);
    const PredictedTrack b = loaded.Predict(s.observed, s.future_t_s);
    for (size_t k = 0; k < 5; ++k) EXPECT_EQ(a.future_m[k], b.future_m[k]);
  }
  std::filesystem::remove(path);
}

TEST(BiLstm, RefusesFilesThatAreNotItsModels) {
  const auto dir = std::filesystem::temp_directory_path() / "throwcam_bilstm_bad";
  std::filesystem::create_directories(dir);
  EXPECT_THROW(BiLstmPredictor::Load(dir / "missing.pt"), ModelFileError);
  {
    std::ofstream(dir / "text.pt") << "not a model\n";
  }
  EXPECT_THROW(BiLstmPredictor::Load(dir / "text.pt"), ModelFileError);
  // A real model, truncated.
  const PredictionDataset data = SmallDataset(20);
  BiLstmOptions o = TinyOptions();
  o.max_epochs = 1;
  BiLstmPredictor::Train(data, o, 1, nullptr).Save(dir / "whole.pt");
  const auto size = std::filesystem::file_size(dir / "whole.pt");
  std::filesystem::copy_file(dir / "whole.pt", dir / "cut.pt",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(dir / "cut.pt", size / 2);
  try {
    BiLstmPredictor::Load(dir / "cut.pt");
    ADD_FAILURE() << "a truncated model loaded";
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.pt"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace throwcam

namespace throwcam {
namespace {

// Training stopped after 3 epochs (its last checkpoint at epoch 2) and resumed to 6 gives the
// model of 6 epochs without a stop.
TEST(BiLstm, ResumedTrainingGivesTheUninterruptedModel) {
  const PredictionDataset data = SmallDataset(30);
  BiLstmOptions o = TinyOptions();
  o.max_epochs = 6;
  TrainingResult whole;
  const BiLstmPredictor uninterrupted = BiLstmPredictor::Train(data, o, 5, &whole);

  const auto path = std::filesystem::temp_directory_path() / "throwcam_bilstm_resume.pt";
  std::filesystem::remove(path);
  TrainingCheckpoint checkpoint{path, 2, false};
  BiLstmOptions first = o;
  first.max_epochs = 3;
  BiLstmPredictor::Train(data, first, 5, nullptr, {}, checkpoint);
  ASSERT_TRUE(std::filesystem::exists(path));
  checkpoint.resume = true;
  TrainingResult resumed_result;
  const BiLstmPredictor resumed = BiLstmPredictor::Train(data, o, 5, &resumed_result, {}, checkpoint);
  ASSERT_EQ(resumed_result.history.size(), whole.history.size());
  for (size_t i = 0; i < whole.history.size(); ++i)
    EXPECT_EQ(resumed_result.history[i].validation_rmse_mm, whole.history[i].validation_rmse_mm) << i;
  for (const PredictionSample& s : data.samples) {
    const PredictedTrack a = uninterrupted.Predict(s.observed, s.future_t_s);
    const PredictedTrack b = resumed.Predict(s.observed, s.future_t_s);
    for (size_t k = 0; k < 5; ++k) EXPECT_EQ(a.future_m[k], b.future_m[k]);
  }
  // A checkpoint of another model is refused.
  BiLstmOptions other = o;
  other.units = 4;
  EXPECT_THROW(BiLstmPredictor::Train(data, other, 5, nullptr, {}, checkpoint), ModelFileError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace throwcam
