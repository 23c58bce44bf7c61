// throwcam merge: the folders of a job split with --shard i/N (grid, observe, dataset,
// check-model, calibrate-noise) joined into exactly the output of one run.
#include <chrono>
#include <iostream>

#include "app/commands.h"

namespace throwcam {
namespace {

struct MergeArgs {
  std::vector<std::string> shards;
  std::string out;
  bool quiet = false;
};

using MergeFn = void (*)(const ShardSet&, OutputDir&, bool);

struct Joiner {
  const char* command;
  MergeFn merge;
};

constexpr Joiner kJoiners[] = {{"grid", MergeGrid},
                               {"observe", MergeObserve},
                               {"dataset", MergeDataset},
                               {"check-model", MergeCheckModel},
                               {"calibrate-noise", MergeCalibrateNoise}};

int RunMerge(const MergeArgs& a) {
  const std::vector<std::filesystem::path> folders(a.shards.begin(), a.shards.end());
  const ShardSet set = ReadShardSet(folders);
  MergeFn merge = nullptr;
  std::string known;
  for (const Joiner& j : kJoiners) {
    if (set.info.command == j.command) merge = j.merge;
    known += std::string(known.empty() ? "" : ", ") + j.command;
  }
  if (!merge) {
    throw InputError({(set.folders.front() / "shard.yaml").string(), 0, 0},
                     "'" + set.info.command + "' cannot be merged; merge joins " + known);
  }
  OutputDir out(a.out.empty() ? DefaultOutput(set.study.study, set.info.command)
                              : std::filesystem::path(a.out));
  merge(set, out, a.quiet);
  out.Commit();
  if (!a.quiet) std::cout << out.WroteLine() << "\n";
  return 0;
}

}  // namespace

void WriteShardInfo(OutputDir& out, const ShardInfo& info, bool quiet, const std::string& items) {
  out.WriteText("shard.yaml", ShardInfoYaml(info));
  if (!quiet) {
    std::cout << "shard " << info.shard_index << "/" << info.shard_count << " of "
              << info.command << ": " << items << " (join the " << info.shard_count
              << " shards with 'throwcam merge')\n";
  }
}

Command MergeCommand() {
  return {"merge",
          "join the folders of a job split with --shard i/N (grid, observe, dataset, "
          "check-model, calibrate-noise) into the result of one run",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<MergeArgs>();
            cmd.add_option("shards", a->shards, "the shard folders, in any order")->required();
            AddOut(cmd, a->out);
            AddQuiet(cmd, a->quiet);
            return [a] { return RunMerge(*a); };
          }};
}

}  // namespace throwcam
