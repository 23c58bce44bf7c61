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

// The predicted frames follow the observed ones on the study's frame clock. InputError at
// `where` when a model that takes a fixed window (bilstm, knn) is given anything else: gaps,
// lost frames, more or fewer rows, stamps off the clock.
FlightPrediction PredictFlight(const Study& study, const ObservedTrackFile& observed,
                               const PredictorSet& predictors, const SourceLocation& where);

}  // namespace throwcam
