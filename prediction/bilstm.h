// The paper's encoder-decoder Bi-LSTM (Sect. 3.2, Fig. 10) in LibTorch, CPU:
//   observed (m x 3) -> encoder Bi-LSTM (units each way, final states) -> ReLU
//   -> repeated n times -> decoder Bi-LSTM (units each way, every step) -> ReLU
//   -> time-distributed dense -> predicted (n x 3).
// Inputs and outputs are standardised per (frame, coordinate) over the training throws; the
// standardisation is saved with the weights. LibTorch stays inside bilstm.cc: this header
// does not include it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/check.h"
#include "prediction/prediction_options.h"
#include "prediction/predictor.h"

namespace throwcam {

// A model file that cannot be read, or that does not fit the study.
class ModelFileError : public Error {
 public:
  using Error::Error;
};

struct TrainingEpoch {
  int epoch = 0;                     // 0: before training
  double train_loss = 0.0;           // mean squared error of the standardised outputs
  double validation_rmse_mm = 0.0;   // Eq. 4.1 pooled over the validation throws
  double wall_s = 0.0;               // since training started
};

struct TrainingResult {
  std::vector<TrainingEpoch> history;  // history[0] is the untrained model
  int best_epoch = 0;
  double best_validation_rmse_mm = 0.0;
  bool stopped_early = false;
};

// With a path, the state of training (weights, best weights, Adam's moments, history) is saved
// there after every `every` epochs, and with `resume` an existing checkpoint is continued: an
// interrupted and resumed training gives the model an uninterrupted one gives.
struct TrainingCheckpoint {
  std::filesystem::path path;  // empty: none
  int every = 5;               // epochs
  bool resume = false;
};

class BiLstmPredictor : public Predictor {
 public:
  ~BiLstmPredictor() override;
  BiLstmPredictor(BiLstmPredictor&&) noexcept;
  BiLstmPredictor& operator=(BiLstmPredictor&&) noexcept;

  // Trains on the dataset's training throws, stopping early on its validation throws, and
  // keeps the weights of the best validation epoch. Seeded: the same dataset, options and seed
  // give the same model. `on_epoch` sees every epoch (progress).
  static BiLstmPredictor Train(const PredictionDataset& data, const BiLstmOptions& options,
                               std::uint64_t seed, TrainingResult* result,
                               const std::function<void(const TrainingEpoch&)>& on_epoch = {},
                               const TrainingCheckpoint& checkpointing = {});
  // Throws ModelFileError naming the file when it cannot be read or is not such a model.
  static BiLstmPredictor Load(const std::filesystem::path& path);
  void Save(const std::filesystem::path& path) const;

  std::string name() const override { return "bilstm"; }
  int observed_frames() const;
  int predicted_frames() const;
  int units() const;
  long parameters() const;
  // The future frames (as many as the model predicts; `future_t_s` only sets how many are
  // wanted, and must match); no catch-plane point.
  PredictedTrack Predict(const ObservedTrack& observed,
                         const std::vector<double>& future_t_s) const override;
  // Many throws at once (evaluation).
  std::vector<std::vector<Vec3>> PredictMany(const std::vector<const ObservedTrack*>& observed) const;

 private:
  struct Impl;
  explicit BiLstmPredictor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace throwcam
