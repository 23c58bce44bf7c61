// The noise calibration workflow: the image pipeline's measurement noise by apparent radius,
// contrast and sensor noise, for the analytic error model. The ball is rendered at random
// places in front of the study's cameras (log-uniform distances, anywhere wholly in view and
// not hidden by the plant), detected, and compared with the exact outline. Each error is
// brought to the reference contrast (the median) and noise by the model's own scaling, then
// binned by radius into the NoiseModel table; the detector's refusals give the probability of
// a measurement by the share of the outline that stands out from the plant.
#pragma once

#include <vector>

#include "imaging/error_model.h"
#include "studies/study.h"
#include "workflows/progress.h"
#include "workflows/shard.h"

namespace throwcam {

struct CalibrateNoiseOptions {
  int samples = 4000;
  double min_distance_m = 0.3;
  double max_distance_m = 6.0;
  int threads = 2;
  ProgressFn progress;
};

struct NoiseSample {
  double true_radius_px = 0.0;
  double off_axis_deg = 0.0;    // the ball's centre from the camera's optical axis
  double contrast_dn = 0.0;     // the model's, over the plant behind the outline
  double distinct_share = 1.0;  // of the outline, as the model sees it
  double brightness_share = 0.0;  // of that, told apart by brightness alone
  double noise_dn = 2.0;        // the camera's sensor noise
  bool changes = true;          // the model expects the detector's blob (the plant differs)
  bool found = false;
  Vec2 center_error_px = Vec2::Zero();  // the raw detection against the exact outline
  double radius_error_px = 0.0;
};

// One row of the table: the samples whose true radius falls in a log-spaced bin.
struct NoiseBin {
  double radius_px = 0.0;  // geometric mean of the bin's detected samples
  double sigma_center_px = 0.0;
  double sigma_radius_px = 0.0;
  double rms_center_px = 0.0;
  double rms_radius_px = 0.0;
  double bias_radius_px = 0.0;
  int detected = 0;
  int samples = 0;
};

// The scaling checked: by contrast, the measured error against the model's prediction.
struct ContrastBin {
  double contrast_dn = 0.0;        // geometric mean of the bin
  double measured_over_model = 0;  // mean |e| over the mean predicted |e| (1: the law holds)
  double detected = 0.0;           // share of the bin's samples measured
  int samples = 0;
};

struct DetectionBin {
  double distinct_share = 0.0;
  double detected = 0.0;  // share of these samples the detector measured
  int samples = 0;
};

// One row of the off-axis table: the samples beyond the table's core angle whose angle off
// the optical axis falls in a bin, their mean absolute error against the radius table's.
struct OffAxisBin {
  double off_axis_deg = 0.0;  // the bin's edges
  double upper_deg = 0.0;
  double center_factor = 1.0;
  double radius_factor = 1.0;
  double detection = 1.0;  // of the balls the detector had every chance at
  int detected = 0;
  int samples = 0;
};

struct NoiseCalibration {
  std::vector<NoiseSample> samples;
  std::vector<NoiseBin> bins;  // of the errors brought to the reference contrast and noise
  std::vector<OffAxisBin> off_axis;  // empty when every sample lies within the core angle
  std::vector<ContrastBin> contrast;
  std::vector<DetectionBin> detection;
  int brightness_samples = 0;  // measured with most of the outline by brightness alone
  NoiseModel fitted;  // the bins as the analytic model's table
};

// InputError at the study's cameras when it has none; Error when no bin has 10 detections.
NoiseCalibration CalibrateNoise(const Study& study, const CalibrateNoiseOptions& options);

// The parts of CalibrateNoise, for a calibration split over machines.
// Samples [first, last) of options.samples (each its own random stream).
std::vector<NoiseSample> DrawNoiseSamples(const Study& study, const CalibrateNoiseOptions& options,
                                          int first, int last);
// The tables fitted to every sample, in order.
NoiseCalibration FitNoiseCalibration(const Study& study, std::vector<NoiseSample> samples);
// shard.csv: the samples at full precision; and every sample back from the shard folders.
std::string NoiseShardTable(int first, const std::vector<NoiseSample>& samples);
std::vector<NoiseSample> MergeNoiseShards(const ShardSet& set, int samples);
// The table from samples (bins with fewer than 10 detections are left out). sigma is matched
// to the mean absolute error (sigma = sqrt(pi / 2) E|e| for a Gaussian): the paper's objective
// sums Euclidean errors, and rare gross errors would make an RMS sigma overstate every typical
// one.
std::vector<NoiseBin> BinNoiseSamples(const std::vector<NoiseSample>& samples);

}  // namespace throwcam
