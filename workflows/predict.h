// The predict workflow: from observed positions, the next frames and the catch point by each
// predictor asked for.
#pragma once

#include <vector>

#include "studies/observed_track_file.h"
#include "workflows/predictors.h"

namespace throwcam {

struct ModelPrediction {
  ModelKind model = ModelKind::kPhysics;
  PredictedTrack track;
  double latency_ms = 0.0;
};

struct FlightPrediction {
  std::vector<long long> frames;  // the predicted frames' numbers
  std::vector<double> t_s;        // and times
  std::vector<ModelPrediction> models;
};

// InputError at `where` when a model that takes every frame (bilstm, knn) is given a track with
// gaps or lost frames.
FlightPrediction PredictFlight(const Study& study, const ObservedTrackFile& observed,
                               const PredictorSet& predictors, const SourceLocation& where);

}  // namespace throwcam
