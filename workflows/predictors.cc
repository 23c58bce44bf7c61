#include "workflows/predictors.h"

#include "prediction/catch_filter.h"
#include "prediction/knn_predictor.h"
#include "prediction/physics_predictor.h"
#include "workflows/dataset.h"

namespace throwcam {

bool NeedsModelFile(ModelKind kind) { return kind == ModelKind::kBilstm; }
bool NeedsDataset(ModelKind kind) { return kind == ModelKind::kKnn || kind == ModelKind::kMean; }

BiLstmPredictor LoadModel(const std::filesystem::path& path, const Study& study) {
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

PredictorSet MakePredictors(const std::vector<ModelKind>& kinds, const Study& study,
                            const PredictionDataset* data, std::optional<BiLstmPredictor> model) {
  PredictorSet set;
  for (ModelKind kind : kinds) {
    std::unique_ptr<Predictor> p;
    switch (kind) {
      case ModelKind::kBilstm: {
        THROWCAM_CHECK(model.has_value(), "the bilstm model needs a trained model");
        auto m = std::make_unique<BiLstmPredictor>(std::move(*model));
        model.reset();
        set.bilstm = m.get();
        p = std::move(m);
        break;
      }
      case ModelKind::kPhysics:
        p = std::make_unique<PhysicsPredictor>(FlightPriorOf(study), study.prediction.physics);
        break;
      case ModelKind::kEkf:
        p = std::make_unique<EkfPredictor>(FlightPriorOf(study));
        break;
      case ModelKind::kParabola:
        p = std::make_unique<ParabolaPredictor>(FlightPriorOf(study));
        break;
      case ModelKind::kKnn:
      case ModelKind::kMean: {
        // Built from every throw that is not a test throw.
        THROWCAM_CHECK(data != nullptr, "the", ToString(kind), "baseline needs the dataset");
        std::vector<const PredictionSample*> train = data->Select(Split::kTrain);
        for (const PredictionSample* s : data->Select(Split::kValidation)) train.push_back(s);
        if (kind == ModelKind::kKnn) {
          p = std::make_unique<KnnPredictor>(train, study.prediction.knn_neighbours);
        } else {
          p = std::make_unique<MeanFuturePredictor>(train);
        }
        break;
      }
    }
    set.models.emplace_back(kind, std::move(p));
  }
  return set;
}

}  // namespace throwcam
