// The training workflow: the paper's encoder-decoder Bi-LSTM trained on a dataset's training
// throws (prediction.bilstm), its state checkpointed so that a killed training resumes to the
// model an uninterrupted one gives.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "prediction/bilstm.h"
#include "studies/study.h"

namespace throwcam {

struct TrainOptions {
  std::string dataset_name = "dataset";  // names the dataset in messages
  std::filesystem::path checkpoint;      // folder for the training state; empty: none
  int checkpoint_every = 5;              // epochs
  bool resume = false;
  std::function<void(const TrainingEpoch&)> on_epoch;  // progress
};

struct Training {
  BiLstmPredictor model;
  TrainingResult result;
};

// InputError at the dataset when it has fewer than 2 training or no validation throws.
Training TrainBiLstm(const Study& study, const PredictionDataset& data, const TrainOptions& options);

}  // namespace throwcam
