// Splitting a long job over machines: `--shard i/N` runs the i-th of N parts of a job's items
// (throws, chunks of throws, poses, samples, grid points) into a shard folder, and `merge`
// joins the N folders into exactly the files one run would have written. Each shard folder
// holds, beside the command's own files, shard.yaml (the split, and the options every shard
// must share), shard.csv (its items at full precision) and the study it ran, resolved; merge
// checks that the folders make one whole split of one study before it reads any item.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "studies/csv_table.h"
#include "studies/study_loader.h"

namespace throwcam {

struct ShardSpec {
  int index = 0;
  int count = 1;
  bool split() const { return count > 1; }
  // This shard's block of `items`: [first, last).
  std::pair<std::int64_t, std::int64_t> Block(std::int64_t items) const {
    return {items * index / count, items * (index + 1) / count};
  }
  // "grid-shard-0-of-2": the default folder of a shard of `command`.
  std::string FolderName(const std::string& command) const;
};

// "i/N" with 0 <= i < N <= 10^6; InputError at --shard otherwise. Empty text: no split.
ShardSpec ParseShard(const std::string& text);

// InputError at --shard when the job has fewer `unit` than shards.
void CheckShardItems(const ShardSpec& shard, std::int64_t items, const std::string& unit);

// shard.yaml.
struct ShardInfo {
  std::string command;     // the command that ran the shard
  int shard_index = 0;
  int shard_count = 1;
  std::int64_t items = 0;  // in the whole job
  std::string options;     // "key=value; ...": what every shard of the job must share
  int threads = 1;         // this shard's (not compared)
  template <class Archive>
  void Serialize(Archive& a);
};

// shard.yaml's text, with a comment that says how to join the shards.
std::string ShardInfoYaml(const ShardInfo& info);
// `folder`/shard.yaml; InputError at its field when it is malformed.
ShardInfo ReadShardInfo(const std::filesystem::path& folder);

// The folders of one whole split: the same command, study, options and count, each index
// once. InputError naming the folder that breaks it.
struct ShardSet {
  ShardInfo info;                             // shard 0's
  std::vector<std::filesystem::path> folders;  // in shard order
  std::string resolved_study;                  // their study.resolved.yaml
  LoadedStudy study;                           // loaded from it

  // The value of `key` in the shards' options, as text or as a number; InputError at shard 0's
  // shard.yaml when it is missing or not a number.
  std::string Option(const std::string& key) const;
  long long IntegerOption(const std::string& key) const;
  double NumberOption(const std::string& key) const;
  // InputError unless the options are `expected` (the text their values give back).
  void RequireOptions(const std::string& expected) const;
  // Shard 0's shard.yaml, for messages.
  SourceLocation Where() const;
  // InputError at it unless the split is of `items` (`what` says what they are).
  void RequireItems(std::int64_t items, const std::string& what) const;
  // Every row of the shards' shard.csv, in shard order, to `row` with the indices of the
  // columns `names` in its header (InputError when a table lacks one).
  void ForEachRow(const std::vector<std::string>& names,
                  const std::function<void(const CsvReader& csv, const std::vector<size_t>& c)>&
                      row) const;
  // InputError at the last shard unless its rows gave all `items` `unit`.
  void RequireAll(std::int64_t held, std::int64_t items, const std::string& unit) const;
};
ShardSet ReadShardSet(const std::vector<std::filesystem::path>& folders);

// The rows of `name` (a CSV file in every shard folder) after their header, in shard order,
// to `out`, streamed; InputError when the shards' headers differ. Returns the header line.
std::string JoinShardCsv(const ShardSet& set, const std::string& name, std::ostream& out);

// %.17g: the text that reads back as the same double.
std::string ExactNumber(double v);

}  // namespace throwcam
