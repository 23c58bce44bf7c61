#include "workflows/train.h"

#include "studies/study_loader.h"
#include "workflows/checkpoint.h"

namespace throwcam {

Training TrainBiLstm(const Study& study, const PredictionDataset& data,
                     const TrainOptions& options) {
  if (data.Select(Split::kTrain).size() < 2 || data.Select(Split::kValidation).empty()) {
    throw InputError(SourceLocation{options.dataset_name, 0, 0},
                     "the dataset needs at least 2 training and 1 validation throw");
  }
  const CheckpointDir checkpoint(options.checkpoint, ResolvedStudyYaml(study), options.resume);
  TrainingCheckpoint state;
  if (checkpoint.enabled()) state.path = checkpoint.path() / "training.pt";
  state.every = options.checkpoint_every;
  state.resume = options.resume;
  TrainingResult result;
  BiLstmPredictor model =
      BiLstmPredictor::Train(data, study.prediction.bilstm, static_cast<std::uint64_t>(study.seed),
                             &result, options.on_epoch, state);
  return {std::move(model), std::move(result)};
}

}  // namespace throwcam
