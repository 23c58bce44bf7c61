// The prediction dataset of a study (Section 4.2 of the paper): the study's throws, the first
// frames observed by the prediction cameras (image pipeline or analytic sensor), the last
// frames as flown; split into training, validation and test throws by the seed alone. And
// dataset.csv, the file `dataset` writes and `train` / `evaluate` read.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "prediction/dataset.h"
#include "prediction/physics_predictor.h"
#include "studies/study.h"

namespace throwcam {

struct DatasetBuild {
  PredictionDataset data;
  std::vector<std::string> cameras;
  int excluded_lost = 0;   // throws with an observed frame the cameras could not reconstruct
  int excluded_short = 0;  // throws that reach the catch plane before their last frame
  double observed_error_sum_mm = 0.0;  // reconstruction errors of the observed frames
  long observed_error_count = 0;
  double ObservedMeanErrorMm() const {
    return observed_error_count ? observed_error_sum_mm / static_cast<double>(observed_error_count)
                                : 0.0;
  }
};

struct DatasetOptions {
  std::string sensor;  // empty: the study's prediction.sensor
  int threads = 2;
  bool show_progress = false;
  int first_throw = 0;  // a range of the dataset's throws (checkpoints): first_throw ..
  int throws = -1;      // first_throw + throws - 1; -1: to the end
};

// Throws 0 .. prediction.throws - 1 are training and validation (validation_fraction of them,
// chosen by the seed), the next max(test_sets) are the test throws.
DatasetBuild BuildDataset(const Study& study, const DatasetOptions& options);

// throw,split,frame,t_s,role,x_m,y_m,z_m,sigma_mm,true_x_m,true_y_m,true_z_m: role 'observed'
// rows carry the reconstruction (x_m...) beside the truth, 'actual' rows the truth only.
std::string DatasetCsv(const PredictionDataset& data, bool header = true);
// Reads dataset.csv; InputError at file:line when it is malformed or does not have the study's
// observed and predicted frame counts.
PredictionDataset ReadDataset(const std::filesystem::path& path, const Study& study);

// What the physics predictors know about the study's world.
FlightPrior FlightPriorOf(const Study& study);

}  // namespace throwcam
