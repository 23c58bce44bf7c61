#include "workflows/shard.h"

#include <cstdio>
#include <fstream>

#include "studies/text_file.h"
#include "studies/yaml_archive.h"

namespace throwcam {

namespace fs = std::filesystem;

template <class Archive>
void ShardInfo::Serialize(Archive& a) {
  a.Field("command", command, Spec().Required(), "the command that ran the shard");
  a.Field("shard_index", shard_index, Spec().Required().InRange(0, 1e6), "this shard");
  a.Field("shard_count", shard_count, Spec().Required().InRange(1, 1e6), "shards in all");
  a.Field("items", items, Spec().Required().InRange(0, 1e15), "items of the whole job");
  a.Field("options", options, Spec(), "options every shard shares");
  a.Field("threads", threads, Spec().InRange(1, 4096), "this shard's threads");
}

std::string ShardSpec::FolderName(const std::string& command) const {
  return command + "-shard-" + std::to_string(index) + "-of-" + std::to_string(count);
}

ShardSpec ParseShard(const std::string& text) {
  ShardSpec s;
  if (text.empty()) return s;
  const size_t slash = text.find('/');
  bool ok = slash != std::string::npos && slash > 0 && slash + 1 < text.size() &&
            text.size() <= 16 && text.find_first_not_of("0123456789/") == std::string::npos &&
            text.find('/', slash + 1) == std::string::npos;
  ok = ok && slash <= 7 && text.size() - slash - 1 <= 7;  // each part at most 7 digits
  if (ok) {
    s.index = std::stoi(text.substr(0, slash));
    s.count = std::stoi(text.substr(slash + 1));
    ok = s.count >= 1 && s.count <= 1000000 && s.index < s.count;
  }
  if (!ok) {
    throw InputError({"--shard", 0, 0}, "give i/N with 0 <= i < N <= 1000000, found '" + text + "'");
  }
  return s;
}

void CheckShardItems(const ShardSpec& shard, std::int64_t items, const std::string& unit) {
  if (shard.count > items) {
    throw InputError({"--shard", 0, 0}, std::to_string(shard.count) + " shards of " +
                                            std::to_string(items) + " " + unit +
                                            ": give at most " + std::to_string(items));
  }
}

SourceLocation ShardSet::Where() const {
  return {(folders.front() / "shard.yaml").string(), 0, 0};
}

std::string ShardSet::Option(const std::string& key) const {
  const std::string& options = info.options;
  const std::string tag = key + "=";
  size_t at = 0;
  while (at < options.size()) {
    size_t end = options.find("; ", at);
    if (end == std::string::npos) end = options.size();
    if (options.compare(at, tag.size(), tag) == 0) {
      return options.substr(at + tag.size(), end - at - tag.size());
    }
    at = end + 2;
  }
  throw InputError(Where(), "options has no '" + key + "': not a shard of " + info.command);
}

long long ShardSet::IntegerOption(const std::string& key) const {
  const std::string text = Option(key);
  const std::optional<long long> v = ParseInteger(text);
  if (!v) throw InputError(Where(), "option '" + key + "' must be an integer, found '" + text + "'");
  return *v;
}

double ShardSet::NumberOption(const std::string& key) const {
  const std::string text = Option(key);
  const std::optional<double> v = ParseFiniteNumber(text);
  if (!v) throw InputError(Where(), "option '" + key + "' must be a number, found '" + text + "'");
  return *v;
}

void ShardSet::RequireItems(std::int64_t items, const std::string& what) const {
  if (info.items != items) throw InputError(Where(), "items must be " + what);
}

void ShardSet::ForEachRow(
    const std::vector<std::string>& names,
    const std::function<void(const CsvReader& csv, const std::vector<size_t>& c)>& row) const {
  for (const fs::path& d : folders) {
    CsvReader csv(d / "shard.csv");
    std::vector<size_t> columns;
    for (const std::string& name : names) columns.push_back(csv.Column(name));
    while (csv.Next()) row(csv, columns);
  }
}

void ShardSet::RequireAll(std::int64_t held, std::int64_t items, const std::string& unit) const {
  if (held != items) {
    throw InputError({folders.back().string(), 0, 0}, "the shards hold " + std::to_string(held) +
                                                          " of " + std::to_string(items) + " " +
                                                          unit);
  }
}

void ShardSet::RequireOptions(const std::string& expected) const {
  if (info.options != expected) {
    throw InputError(Where(), "options must be '" + expected + "' for what they give, found '" +
                                  info.options + "'");
  }
}

std::string ShardInfoYaml(const ShardInfo& info) {
  ShardInfo copy = info;
  return "# One of " + std::to_string(info.shard_count) + " shards of throwcam " + info.command +
         "; join them with: throwcam merge FOLDER...\n" + YamlWriter::Write(copy);
}

ShardInfo ReadShardInfo(const fs::path& folder) {
  const fs::path file = folder / "shard.yaml";
  if (!fs::exists(file)) {
    throw InputError({folder.string(), 0, 0},
                     "no shard.yaml here: not the folder of a run with --shard i/N");
  }
  SourceMap source;
  source.file = file.string();
  YAML::Node root;
  try {
    root = YAML::Load(ReadTextFile(file, "shard description"));
  } catch (const YAML::ParserException& e) {
    throw InputError(Locate(source, e.mark), "YAML syntax error: " + e.msg);
  }
  ShardInfo info;
  YamlReader::Load(root, info, &source);
  if (info.shard_index >= info.shard_count) {
    throw InputError(source.fields.count("shard_index") ? source.fields.at("shard_index")
                                                        : SourceLocation{file.string(), 0, 0},
                     "shard_index must be less than shard_count");
  }
  return info;
}

ShardSet ReadShardSet(const std::vector<fs::path>& folders) {
  if (folders.empty()) throw InputError({"merge", 0, 0}, "give the shard folders to join");
  ShardSet set;
  std::vector<fs::path> by_index;
  for (const fs::path& d : folders) {
    const ShardInfo info = ReadShardInfo(d);
    const std::string resolved = ReadTextFile(d / "study.resolved.yaml", "resolved study");
    if (by_index.empty()) {
      set.info = info;
      set.resolved_study = resolved;
      by_index.assign(static_cast<size_t>(info.shard_count), fs::path());
    } else if (info.command != set.info.command) {
      throw InputError({d.string(), 0, 0}, "this shard is of throwcam " + info.command + ", the first of " +
                                               set.info.command);
    } else if (resolved != set.resolved_study) {
      throw InputError({d.string(), 0, 0}, "this shard ran another study (its study.resolved.yaml differs)");
    } else if (info.shard_count != set.info.shard_count || info.items != set.info.items ||
               info.options != set.info.options) {
      throw InputError({d.string(), 0, 0},
                       "this shard is of another split or other options: " +
                           std::to_string(info.shard_count) + " shards of " +
                           std::to_string(info.items) + " items, '" + info.options + "' against " +
                           std::to_string(set.info.shard_count) + " of " +
                           std::to_string(set.info.items) + ", '" + set.info.options + "'");
    }
    fs::path& slot = by_index[static_cast<size_t>(info.shard_index)];
    if (!slot.empty()) {
      throw InputError({d.string(), 0, 0}, "shard " + std::to_string(info.shard_index) +
                                               " given twice (also " + slot.string() + ")");
    }
    slot = d;
  }
  for (size_t i = 0; i < by_index.size(); ++i) {
    if (by_index[i].empty()) {
      throw InputError({folders.front().string(), 0, 0},
                       "shard " + std::to_string(i) + " of " + std::to_string(by_index.size()) +
                           " is missing");
    }
  }
  if (by_index.front() != folders.front()) {
    set.info = ReadShardInfo(by_index.front());
  }
  set.folders = by_index;
  set.study = LoadStudyFromString(set.resolved_study,
                                  (set.folders.front() / "study.resolved.yaml").string());
  return set;
}

std::string JoinShardCsv(const ShardSet& set, const std::string& name, std::ostream& out) {
  std::string header;
  for (const fs::path& d : set.folders) {
    const fs::path file = d / name;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError({file.string(), 0, 0}, "cannot read this file");
    const CsvReader reader(in, file.string());  // the header line, bounded
    std::string first;
    for (const std::string& h : reader.header()) first += (first.empty() ? "" : ",") + h;
    if (header.empty()) {
      header = first;
      out << header << "\n";
    } else if (first != header) {
      throw InputError({file.string(), 1, 1}, "its header differs from " +
                                                  (set.folders.front() / name).string() + "'s");
    }
    if (in.peek() != std::char_traits<char>::eof()) out << in.rdbuf();
  }
  if (!out) throw Error("cannot write the joined " + name);
  return header;
}

std::string ExactNumber(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

}  // namespace throwcam
