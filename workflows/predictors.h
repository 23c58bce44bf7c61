// The catch-point predictors by name, built for a study: the paper's Bi-LSTM (a trained
// model file), the physics predictor, the drag-free parabola, and the k-NN and mean-future
// baselines (from a dataset's non-test throws). The only workflows that use LibTorch: this
// file and those that include it (train, evaluate, predict) build into their own library.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "prediction/bilstm.h"
#include "prediction/dataset.h"
#include "studies/study.h"

namespace throwcam {

enum class ModelKind { kBilstm, kPhysics, kParabola, kKnn, kMean, kEkf };
template <>
struct EnumNames<ModelKind> {
  static constexpr std::array<std::pair<ModelKind, std::string_view>, 6> kNames = {
      {{ModelKind::kBilstm, "bilstm"},
       {ModelKind::kPhysics, "physics"},
       {ModelKind::kParabola, "parabola"},
       {ModelKind::kKnn, "knn"},
       {ModelKind::kMean, "mean"},
       {ModelKind::kEkf, "ekf"}}};
};

// Whether a model needs a trained model file or a dataset to be built.
bool NeedsModelFile(ModelKind kind);
bool NeedsDataset(ModelKind kind);

// Loads a trained Bi-LSTM and checks that it maps the study's observed frames to its predicted
// ones; InputError naming the file otherwise.
BiLstmPredictor LoadModel(const std::filesystem::path& path, const Study& study);

struct PredictorSet {
  std::vector<std::pair<ModelKind, std::unique_ptr<Predictor>>> models;  // in the order asked
  const BiLstmPredictor* bilstm = nullptr;  // among them, if asked: it predicts in batches
};

// `data` is needed for knn and mean, `model` (moved in) for bilstm.
PredictorSet MakePredictors(const std::vector<ModelKind>& kinds, const Study& study,
                            const PredictionDataset* data, std::optional<BiLstmPredictor> model);

}  // namespace throwcam
