#include "workflows/dataset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/random.h"
#include "imaging/error_model.h"
#include "studies/csv_writer.h"
#include "studies/dataset_file.h"
#include "studies/study_loader.h"
#include "workflows/checkpoint.h"
#include "workflows/observe.h"

namespace throwcam {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kSplitTag = 0x73706c6974ULL;  // "split"
constexpr const char* kChunkMagic = "# throwcam dataset checkpoint 1";

std::vector<ObservedCamera> PredictionCameras(const Study& study) {
  if (study.prediction.cameras.empty()) return StudyCameras(study);
  return SelectCameras(study, study.prediction.cameras, [&](size_t i) {
    return study.Where("prediction.cameras[" + std::to_string(i) + "]");
  });
}

// A finished chunk: its rows and counts, written whole or not at all.
struct Chunk {
  std::string rows;
  DatasetCounts counts;
};

void WriteChunk(const fs::path& path, const Chunk& c) {
  char counts[256];
  std::snprintf(counts, sizeof(counts), "counts %ld %ld %ld %d %d %.17g %ld\n", c.counts.train,
                c.counts.validation, c.counts.test, c.counts.excluded_lost,
                c.counts.excluded_short, c.counts.error_sum_mm, c.counts.error_count);
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << kChunkMagic << "\n" << counts << c.rows;
    out.flush();
    THROWCAM_CHECK(out.good(), "cannot write the checkpoint", tmp.string());
  }
  fs::rename(tmp, path);
}

std::optional<Chunk> ReadChunk(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string magic, counts;
  if (!std::getline(in, magic) || magic != kChunkMagic || !std::getline(in, counts)) {
    return std::nullopt;
  }
  Chunk c;
  std::istringstream f(counts);
  std::string word;
  f >> word >> c.counts.train >> c.counts.validation >> c.counts.test >> c.counts.excluded_lost >>
      c.counts.excluded_short >> c.counts.error_sum_mm >> c.counts.error_count;
  if (!f || word != "counts") return std::nullopt;
  std::ostringstream rest;
  rest << in.rdbuf();
  c.rows = rest.str();
  return c;
}

}  // namespace

void DatasetCounts::Add(const DatasetCounts& o) {
  train += o.train;
  validation += o.validation;
  test += o.test;
  excluded_lost += o.excluded_lost;
  excluded_short += o.excluded_short;
  error_sum_mm += o.error_sum_mm;
  error_count += o.error_count;
}

FlightPrior FlightPriorOf(const Study& study) {
  FlightPrior p;
  p.object = study.object;
  p.environment = study.environment;
  p.capture = study.capture;
  p.drag_jitter = study.launch.jitter.drag_coefficient;
  p.spin_rad_s = study.launch.nominal.spin_rad_s;
  p.spin_jitter_rad_s = study.launch.jitter.spin_rad_s;
  if (study.model_error) p.model_error = *study.model_error;
  return p;
}

DatasetBuild BuildDataset(const Study& study, SensorKind sensor, int first_throw, int throws,
                          int threads, const ProgressFn& progress, int rigs) {
  const PredictionOptions& po = study.prediction;
  const std::vector<ObservedCamera> cameras = PredictionCameras(study);
  DatasetBuild out;
  out.cameras = NamesOf(cameras);
  const int total = po.throws + po.TestThrows();
  THROWCAM_CHECK(first_throw >= 0 && first_throw <= total, "first throw", first_throw);
  ObserveOptions observe;
  observe.sensor = sensor;
  observe.threads = threads;
  observe.first_throw = first_throw;
  observe.throws = throws < 0 ? total - first_throw : std::min(throws, total - first_throw);
  // The true rigs spread over the whole dataset, whichever part of it this run makes.
  observe.rig_first = 0;
  observe.rig_throws = total;
  observe.rigs = rigs;
  observe.progress = progress;

  // Validation throws: a seeded shuffle of the training range, the first share of it.
  std::vector<int> order(static_cast<size_t>(po.throws));
  std::iota(order.begin(), order.end(), 0);
  Rng rng(static_cast<std::uint64_t>(study.seed), kSplitTag);
  rng.Shuffle(order);
  const auto validation_count =
      static_cast<size_t>(std::max(1.0, std::round(po.validation_fraction * po.throws)));
  std::vector<bool> is_validation(static_cast<size_t>(po.throws), false);
  for (size_t i = 0; i < validation_count && i < order.size(); ++i)
    is_validation[static_cast<size_t>(order[i])] = true;

  PredictionDataset& data = out.data;
  data.observed_frames = po.observed_frames;
  data.predicted_frames = po.predicted_frames;
  data.fps = study.capture.fps;
  const int needed = po.observed_frames + po.predicted_frames;
  const std::vector<Camera> plain = CamerasOf(cameras);
  ObserveThrows(study, cameras, observe, [&](const ThrowObservation& t) {
    const auto i = static_cast<size_t>(t.throw_index);
    if (t.truth.frames() < needed) {
      ++out.counts.excluded_short;
      return;
    }
    PredictionSample s;
    s.throw_index = t.throw_index;
    s.split = t.throw_index >= po.throws ? Split::kTest
              : is_validation[i]         ? Split::kValidation
                                         : Split::kTrain;
    for (int k = 0; k < po.observed_frames; ++k) {
      const FrameObservation& f = t.frames[static_cast<size_t>(k)];
      if (!f.reconstruction.ok()) {
        ++out.counts.excluded_lost;
        return;
      }
      const Vec3& x = f.reconstruction.position_m;
      // The estimate's own covariance (fused); the analytic model's where it has none.
      Mat3 cov = f.reconstruction.covariance_m2;
      if (!(cov.trace() > 0)) {
        const auto predicted =
            PredictCovariance(plain, x, study.object.radius_m, study.imaging.noise_model);
        if (predicted) cov = *predicted;
      }
      s.observed.t_s.push_back(t.truth.t_s[static_cast<size_t>(k)]);
      s.observed.position_m.push_back(x);
      s.observed.sigma_m.push_back(cov.trace() > 0 ? std::sqrt(cov.trace() / 3.0) : 0.0);
      s.observed_truth_m.push_back(t.truth.position_m[static_cast<size_t>(k)]);
    }
    for (int k = 0; k < po.observed_frames; ++k) {
      out.counts.error_sum_mm += 1000.0 * (s.observed.position_m[static_cast<size_t>(k)] -
                                           s.observed_truth_m[static_cast<size_t>(k)])
                                              .norm();
      ++out.counts.error_count;
    }
    for (int k = po.observed_frames; k < needed; ++k) {
      s.future_t_s.push_back(t.truth.t_s[static_cast<size_t>(k)]);
      s.future_m.push_back(t.truth.position_m[static_cast<size_t>(k)]);
    }
    (s.split == Split::kTest ? out.counts.test
     : s.split == Split::kValidation ? out.counts.validation
                                     : out.counts.train)++;
    data.samples.push_back(std::move(s));
  });
  return out;
}

int DatasetThrows(const Study& study) {
  return study.prediction.throws + study.prediction.TestThrows();
}

int DatasetChunks(const Study& study, int every) {
  const int e = std::max(1, every);
  return (DatasetThrows(study) + e - 1) / e;
}

DatasetSummary MakeDataset(const Study& study, const DatasetOptions& options,
                           const std::function<void(const std::string& rows)>& on_rows) {
  DatasetSummary summary;
  summary.sensor = options.sensor.value_or(study.prediction.sensor);
  summary.cameras = NamesOf(PredictionCameras(study));
  const CheckpointDir checkpoint(
      options.checkpoint,
      ResolvedStudyYaml(study) + "# sensor: " + std::string(ToString(summary.sensor)) + "\n",
      options.resume);
  const int total = DatasetThrows(study);
  const int every = std::max(1, options.checkpoint_every);
  const auto [first_chunk, last_chunk] = options.shard.Block(DatasetChunks(study, every));
  const int begin = static_cast<int>(first_chunk) * every;
  const int end = std::min(total, static_cast<int>(last_chunk) * every);
  ProgressCounter progress(options.progress, "dataset", std::max(0, end - begin));
  for (int first = begin; first < end; first += every) {
    const int count = std::min(every, total - first);
    const fs::path file = checkpoint.enabled()
                              ? checkpoint.path() / ("chunk-" + std::to_string(first) + "-" +
                                                     std::to_string(count) + ".csv")
                              : fs::path();
    std::optional<Chunk> chunk;
    if (checkpoint.resumed()) chunk = ReadChunk(file);
    if (chunk) {
      ++summary.reused_chunks;
      for (int i = 0; i < count; ++i) progress.Tick();
    } else {
      const DatasetBuild build = BuildDataset(study, summary.sensor, first, count, options.threads,
                                              [&](const ProgressUpdate&) { progress.Tick(); },
                                              options.rigs);
      chunk = Chunk{DatasetCsv(build.data, /*header=*/false), build.counts};
      if (checkpoint.enabled()) WriteChunk(file, *chunk);
    }
    summary.counts.Add(chunk->counts);
    summary.chunks.push_back({first, count, chunk->counts});
    if (on_rows) on_rows(chunk->rows);
  }
  return summary;
}

namespace {

constexpr const char* kDatasetShardHeader =
    "first,count,train,validation,test,excluded_lost,excluded_short,error_sum_mm,error_count";

}  // namespace

std::string DatasetShardTable(const DatasetSummary& summary) {
  CsvWriter csv(kDatasetShardHeader);
  for (const DatasetChunk& c : summary.chunks) {
    csv.Int(c.first).Int(c.count).Int(c.counts.train).Int(c.counts.validation).Int(c.counts.test);
    csv.Int(c.counts.excluded_lost).Int(c.counts.excluded_short);
    csv.Text(ExactNumber(c.counts.error_sum_mm)).Int(c.counts.error_count).EndRow();
  }
  return csv.str();
}

DatasetSummary MergeDatasetShards(const ShardSet& set, SensorKind sensor, int every) {
  const Study& study = set.study.study;
  const int total = DatasetThrows(study);
  set.RequireItems(total, "the dataset's " + std::to_string(total) + " throws");
  DatasetSummary summary;
  summary.sensor = sensor;
  summary.cameras = NamesOf(PredictionCameras(study));
  int next = 0;  // the first throw of the chunk expected next
  set.ForEachRow({"first", "count", "train", "validation", "test", "excluded_lost",
                  "excluded_short", "error_sum_mm", "error_count"},
                 [&](const CsvReader& csv, const std::vector<size_t>& c) {
                   if (next >= total || csv.Integer(c[0]) != next) {
                     throw InputError(csv.At(c[0]),
                                      "the chunk from throw " + std::to_string(next) +
                                          " expected here (chunks in order, each once)");
                   }
                   DatasetChunk chunk;
                   chunk.first = next;
                   chunk.count = static_cast<int>(csv.Integer(c[1]));
                   const int expected = std::min(every, total - next);
                   if (chunk.count != expected) {
                     throw InputError(csv.At(c[1]), "a chunk of " + std::to_string(expected) +
                                                        " throws expected");
                   }
                   chunk.counts.train = csv.Integer(c[2]);
                   chunk.counts.validation = csv.Integer(c[3]);
                   chunk.counts.test = csv.Integer(c[4]);
                   chunk.counts.excluded_lost = static_cast<int>(csv.Integer(c[5]));
                   chunk.counts.excluded_short = static_cast<int>(csv.Integer(c[6]));
                   chunk.counts.error_sum_mm = csv.Number(c[7]);
                   chunk.counts.error_count = csv.Integer(c[8]);
                   summary.counts.Add(chunk.counts);
                   summary.chunks.push_back(chunk);
                   next += chunk.count;
                 });
  set.RequireAll(next, total, "throws");
  return summary;
}

}  // namespace throwcam
