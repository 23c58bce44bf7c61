// The user's workflow on real flights, measured: identify the flight model on half of the
// recorded launches, predict the other half from their first frames, and swap.
//
// Each held-out flight is observed for `horizon` seconds from its first sample; the predictors
// then give where it crosses a plane y = const (the catch plane's orientation in throwcam's
// frame) 0.2, 0.25 and 0.3 s after its last observed sample, the plane through the recorded
// position there. The error is the distance from the recorded position to the predicted
// crossing. The predictors:
//   physics   the physics predictor with the identified half's prior (drag and spin from the
//             whole-flight fits, their mean and spread; the gravity the capture implies);
//   ekf       the online filter with the same prior;
// and the baselines, fitted to the same points:
//   quadratic a free quadratic per axis;
//   ballistic the vacuum parabola with the study's gravity;
//   drag-spin-ls the drag-and-spin flight with neither prior (unconstrained least squares);
//   drag-spin-map the same with a Gaussian prior on (drag, spin) from the other half's
//             whole-flight fits, the study's gravity (a MAP fit, as a script would do it).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "prediction/physics_predictor.h"
#include "workflows/identify.h"

namespace throwcam {

struct CrossValidationOptions {
  std::vector<double> horizons_s = {0.05, 0.1, 0.15, 0.2};
  std::vector<double> ahead_s = {0.2, 0.25, 0.3};
  IdentifyOptions identify;  // how each half is identified (its align is not used)
};

// One predictor at one horizon, over every held-out prediction.
struct CrossValidationRow {
  std::string predictor;
  double horizon_s = 0.0;
  int predictions = 0;
  double rmse_mm = 0.0, median_mm = 0.0, p90_mm = 0.0, max_mm = 0.0;
};

struct HeldOutPrediction {
  int flight = 0;  // index into the launches
  int half = 0;    // 0: even launches held out, 1: odd
  double horizon_s = 0.0, ahead_s = 0.0;
  std::string predictor;
  double error_mm = 0.0;
  Vec3 error_m = Vec3::Zero();  // predicted - recorded crossing
};

struct CrossValidation {
  int launches = 0;
  std::vector<std::string> predictors;  // in the rows' order
  std::vector<CrossValidationRow> rows;
  std::vector<HeldOutPrediction> predictions;
};

// The prior the physics predictor and the filter take from an identification: its mean drag
// and lift, their spread (drag as a uniform jitter of the same sd, the spin state's mean and
// covariance from the fits), the recording's frame rate, no catch plane; with `gravity`, the
// gravity the flights imply (their median) in place of the study's; the identification's model
// error field.
FlightPrior IdentifiedFlightPrior(const Study& study, const Identification& id, double fps,
                                  bool gravity);

// `flights`: in throwcam's frame (aligned). Only launches lasting the longest horizon plus the
// longest look ahead are used; InputError (at `where`) with fewer than 4 of them.
CrossValidation CrossValidateFlights(const Study& study, const std::vector<RecordedFlight>& flights,
                                     const CrossValidationOptions& options,
                                     const SourceLocation& where);

// identify on recordings as the command, the report and the Python module run it: the files
// read and cut into flights (at the study's gravity), the flights identified and, with
// cross_validate, cross-validated (in throwcam's frame where identify aligns them).
struct IdentifyRecordingsOptions {
  IdentifyOptions identify;
  double min_duration_s = 0.3;  // the shortest free flight taken
  bool keep_bounces = false;
  bool cross_validate = false;
};
struct IdentifiedRecordings {
  LoadedFlights loaded;
  Identification id;
  std::optional<CrossValidation> cross_validation;
};
IdentifiedRecordings IdentifyRecordings(const Study& study, const std::vector<std::string>& files,
                                        const IdentifyRecordingsOptions& options);

// As CSV: the rows (cross_validation.csv) and every held-out prediction (held_out.csv, with
// its error vector, predicted - recorded).
std::string CrossValidationCsv(const CrossValidation& cv);
std::string HeldOutCsv(const CrossValidation& cv);

}  // namespace throwcam
