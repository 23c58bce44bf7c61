// throwcam dataset: the prediction dataset of Section 4.2 of the paper (throws whose first
// frames the cameras observe and whose last frames are actual), and the merge of its shards.
// It predicts nothing, so it runs in the throwcam executable, without LibTorch.
#include <chrono>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "studies/dataset_file.h"

namespace throwcam {
namespace {

using Clock = std::chrono::steady_clock;

struct DatasetArgs {
  StudyArgs study;
  DatasetOptions options;
  std::string shard;
};

void PrintDataset(const DatasetSummary& s) {
  const DatasetCounts& c = s.counts;
  std::cout << Format(
      "dataset: %ld training, %ld validation, %ld test throws observed by %s (%s); excluded %d "
      "with lost frames, %d short flights; observed frames' mean error %.3f mm%s\n",
      c.train, c.validation, c.test, nlohmann::json(s.cameras).dump().c_str(),
      std::string(ToString(s.sensor)).c_str(), c.excluded_lost, c.excluded_short,
      c.ObservedMeanErrorMm(),
      s.reused_chunks
          ? (" (" + std::to_string(s.reused_chunks) + " chunks from the checkpoint)").c_str()
          : "");
}

// The options every shard of a dataset run shares.
std::string DatasetShardOptions(SensorKind sensor, int every, const std::string& rigs) {
  return "sensor=" + std::string(ToString(sensor)) + "; chunk_throws=" + std::to_string(every) +
         "; rigs=" + rigs;
}

int RunDataset(const DatasetArgs& a) {
  const ShardSpec shard = ParseShard(a.shard);
  CommandRun run(a.study, shard.split() ? shard.FolderName("dataset") : "dataset");
  const Study& study = run.study();
  DatasetOptions options = a.options;
  options.checkpoint = run.CheckpointPath();
  options.progress = run.progress();
  options.shard = shard;
  const int chunks = DatasetChunks(study, options.checkpoint_every);
  if (shard.split()) {
    CheckShardItems(shard, chunks, "chunks of --checkpoint-every " +
                                       std::to_string(options.checkpoint_every) + " throws");
  }
  const DatasetSummary s = WriteDataset(run.out(), study, options, true);
  if (shard.split()) {
    run.out().WriteText("shard.csv", DatasetShardTable(s));
    const SensorKind sensor = options.sensor.value_or(study.prediction.sensor);
    const auto [first, last] = shard.Block(chunks);
    WriteShardInfo(run.out(),
                   {"dataset", shard.index, shard.count, DatasetThrows(study),
                    DatasetShardOptions(sensor, options.checkpoint_every,
                                        options.rigs > 0 ? std::to_string(options.rigs) : "study"),
                    options.threads},
                   run.quiet(),
                   Format("chunks %lld-%lld of %d (throws %d-%d of %d)",
                          static_cast<long long>(first), static_cast<long long>(last) - 1, chunks,
                          s.chunks.empty() ? 0 : s.chunks.front().first,
                          s.chunks.empty() ? -1 : s.chunks.back().first + s.chunks.back().count - 1,
                          DatasetThrows(study)));
  }
  run.Commit();
  if (!run.quiet() && !shard.split()) PrintDataset(s);
  run.SayWrote();
  return 0;
}

}  // namespace

void MergeDataset(const ShardSet& set, OutputDir& out, bool quiet) {
  const auto start = Clock::now();
  const Study& study = set.study.study;
  const std::optional<SensorKind> sensor = ParseEnum<SensorKind>(set.Option("sensor"));
  if (!sensor) throw InputError(set.Where(), "unknown sensor '" + set.Option("sensor") + "'");
  const long long every = set.IntegerOption("chunk_throws");
  if (every < 1 || every > 10000000) throw InputError(set.Where(), "chunk_throws must be 1 to 10^7");
  set.RequireOptions(DatasetShardOptions(*sensor, static_cast<int>(every), set.Option("rigs")));
  {
    std::ofstream joined(out.Path("dataset.csv"), std::ios::binary);
    JoinShardCsv(set, "dataset.csv", joined);
  }
  const DatasetSummary s = MergeDatasetShards(set, *sensor, static_cast<int>(every));
  WriteDatasetSummary(out, study, s, set.info.threads, SecondsSince(start));
  if (!quiet) PrintDataset(s);
}

DatasetSummary WriteDataset(OutputDir& out, const Study& study, const DatasetOptions& options,
                            bool rows) {
  const auto start = Clock::now();
  std::optional<std::ofstream> csv;
  if (rows) {
    csv.emplace(out.Path("dataset.csv"), std::ios::binary);
    *csv << DatasetCsv(PredictionDataset{});
  }
  const DatasetSummary s =
      MakeDataset(study, options, [&](const std::string& text) { if (csv) *csv << text; });
  if (csv) {
    csv->close();
    if (!*csv) throw Error("cannot write " + out.Path("dataset.csv").string());
  }
  WriteDatasetSummary(out, study, s, options.threads, SecondsSince(start));
  return s;
}

void WriteDatasetSummary(OutputDir& out, const Study& study, const DatasetSummary& s, int threads,
                         double wall_s) {
  const DatasetCounts& c = s.counts;
  nlohmann::json summary;
  summary["command"] = "dataset";
  summary["study"] = study.name;
  summary["sensor"] = ToString(s.sensor);
  summary["cameras"] = s.cameras;
  summary["observed_frames"] = study.prediction.observed_frames;
  summary["predicted_frames"] = study.prediction.predicted_frames;
  summary["train_throws"] = c.train;
  summary["validation_throws"] = c.validation;
  summary["test_throws"] = c.test;
  summary["excluded_lost_frames"] = c.excluded_lost;
  summary["excluded_short_flights"] = c.excluded_short;
  summary["observed_mean_error_mm"] = c.ObservedMeanErrorMm();
  summary["threads"] = threads;
  summary["wall_s"] = wall_s;
  WriteStandardFiles(out, study, summary);
}

Command DatasetCommand() {
  return {"dataset",
          "make the prediction dataset: throws whose first frames the cameras observe and whose "
          "last frames are actual (the paper's Section 4.2)",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<DatasetArgs>();
            AddStudyArgs(cmd, a->study);
            AddSensor(cmd, a->options.sensor);
            AddThreads(cmd, a->options.threads);
            AddRigs(cmd, a->options.rigs);
            AddCheckpointEvery(cmd, a->options.checkpoint_every, "throws");
            AddResume(cmd, a->options.resume);
            AddShard(cmd, a->shard, "chunks of --checkpoint-every throws");
            return [a] { return RunDataset(*a); };
          }};
}

}  // namespace throwcam
