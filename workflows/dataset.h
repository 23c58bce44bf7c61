// The prediction dataset of a study (Section 4.2 of the paper): the study's throws, the first
// frames observed by the prediction cameras (image pipeline or analytic sensor), the last
// frames as flown; split into training, validation and test throws by the seed alone.
// Made in chunks of throws, each checkpointed, so that a killed run resumes to the same bytes.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "imaging/sensor_kind.h"
#include "prediction/dataset.h"
#include "prediction/physics_predictor.h"
#include "studies/study.h"
#include "workflows/progress.h"
#include "workflows/shard.h"

namespace throwcam {

// What a range of throws gave.
struct DatasetCounts {
  long train = 0, validation = 0, test = 0;
  int excluded_lost = 0;   // throws with an observed frame the cameras could not reconstruct
  int excluded_short = 0;  // throws that reach the catch plane before their last frame
  double error_sum_mm = 0.0;  // reconstruction errors of the observed frames
  long error_count = 0;
  void Add(const DatasetCounts& other);
  double ObservedMeanErrorMm() const {
    return error_count ? error_sum_mm / static_cast<double>(error_count) : 0.0;
  }
};

struct DatasetBuild {
  PredictionDataset data;
  std::vector<std::string> cameras;
  DatasetCounts counts;
};

// Throws first_throw .. first_throw + throws - 1 (-1: to the end) of the dataset's
// prediction.throws + max(test_sets); the training range's validation throws are chosen by the
// seed.
// `rigs`: the true rigs the whole dataset's throws are split among (-1: the study's rig.draws).
DatasetBuild BuildDataset(const Study& study, SensorKind sensor, int first_throw, int throws,
                          int threads, const ProgressFn& progress = {}, int rigs = -1);

struct DatasetOptions {
  std::optional<SensorKind> sensor;  // empty: the study's prediction.sensor
  int threads = 2;
  int rigs = -1;                     // true rigs (-1: the study's rig.draws)
  int checkpoint_every = 250;        // throws per chunk
  std::filesystem::path checkpoint;  // folder for finished chunks; empty: none
  bool resume = false;               // reuse the chunks in the checkpoint
  ShardSpec shard;                   // split: this shard's block of the chunks only
  ProgressFn progress;
};

// One chunk's throws and what they gave.
struct DatasetChunk {
  int first = 0;
  int count = 0;
  DatasetCounts counts;
};

struct DatasetSummary {
  SensorKind sensor = SensorKind::kImage;
  std::vector<std::string> cameras;
  DatasetCounts counts;  // of the chunks made, added in chunk order
  std::vector<DatasetChunk> chunks;
  int reused_chunks = 0;
};

// The dataset's throws (prediction.throws + its test sets) and its chunks of `every` throws.
int DatasetThrows(const Study& study);
int DatasetChunks(const Study& study, int every);

// The whole dataset: `on_rows` receives dataset.csv's rows (DatasetCsv, without the header)
// chunk by chunk, in throw order.
DatasetSummary MakeDataset(const Study& study, const DatasetOptions& options,
                           const std::function<void(const std::string& rows)>& on_rows);

// shard.csv of a split dataset run: one row per chunk, its counts at full precision.
std::string DatasetShardTable(const DatasetSummary& summary);
// The whole run's summary from the shard folders (their shard.csv, in chunk order); the
// chunks must tile the dataset's throws. InputError at the row at fault otherwise.
DatasetSummary MergeDatasetShards(const ShardSet& set, SensorKind sensor, int every);

// What the physics predictors know about the study's world.
FlightPrior FlightPriorOf(const Study& study);

}  // namespace throwcam
