// What every throwcam command shares. A command is one entry of the command table (main.cc):
// its name, its help, and a setup that adds its options to its subcommand and returns the
// function that runs it. A run parses, calls a workflow, writes, prints (docs/architecture.md).
#pragma once

#include <CLI/CLI.hpp>
#include <array>
#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/output_dir.h"
#include "app/terminal_progress.h"
#include "core/enum_names.h"
#include "imaging/sensor_kind.h"
#include "planner/objective.h"
#include "studies/study_loader.h"
#include "studies/study_work.h"

namespace throwcam {

using RunFn = std::function<int()>;

struct Command {
  std::string name;
  std::string help;
  std::function<RunFn(CLI::App& sub)> setup;
};

// The study argument and the options every study command has.
struct StudyArgs {
  std::string study;
  std::string out;  // empty: runs/<study name>/<command>
  bool quiet = false;
  double max_work = kDefaultMaxWork;  // camera frames the study may ask for (--max-work)
  // The planning commands' overrides of the study's planner.objective and decision_frame.
  std::optional<PlanObjective> objective;
  std::optional<int> decision_frame;
};

// The common options, each registered here once.
void AddStudyArgs(CLI::App& cmd, StudyArgs& args);
// --objective and --decision-frame (plan, grid, subsets).
void AddObjectiveArgs(CLI::App& cmd, StudyArgs& args);
void AddOut(CLI::App& cmd, std::string& out);
void AddQuiet(CLI::App& cmd, bool& quiet);
void AddThreads(CLI::App& cmd, int& threads);
void AddResume(CLI::App& cmd, bool& resume);
// --rigs N: how many true rigs a simulating command draws (-1 unless given: the study's).
void AddRigs(CLI::App& cmd, int& rigs);
CLI::Option* AddCheckpointEvery(CLI::App& cmd, int& every, const std::string& unit);
// --shard i/N: this machine's part of a job split over N (its text, for ParseShard).
void AddShard(CLI::App& cmd, std::string& shard, const std::string& unit);

// An option that takes one of an enum's names.
template <NamedEnum E>
CLI::Option* AddEnum(CLI::App& cmd, const std::string& flag, E& value, const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          flag, [&value](const std::string& s) { value = *ParseEnum<E>(s); }, help)
      ->check(CLI::IsMember(EnumNameList<E>()))
      ->default_str(std::string(ToString(value)));
}
template <NamedEnum E>
CLI::Option* AddEnum(CLI::App& cmd, const std::string& flag, std::optional<E>& value,
                     const std::string& help) {
  return cmd
      .add_option_function<std::string>(
          flag, [&value](const std::string& s) { value = *ParseEnum<E>(s); }, help)
      ->check(CLI::IsMember(EnumNameList<E>()));
}
void AddSensor(CLI::App& cmd, SensorKind& sensor);
void AddSensor(CLI::App& cmd, std::optional<SensorKind>& sensor);  // empty: the study's

// "a,b,c" -> {"a", "b", "c"}.
std::vector<std::string> SplitList(const std::string& list);
// The study cameras named by a --cameras flag ("" = all); InputError at the flag.
std::vector<std::string> CameraNames(const Study& study, const std::string& list);

// Loads the study (its warnings to stderr unless quiet).
LoadedStudy LoadForCommand(const StudyArgs& args, const std::string& command);
std::filesystem::path DefaultOutput(const Study& study, const std::string& command);

// The skeleton of a study command's run: the study loaded, the output folder under way, the
// terminal's progress display; Finish writes the standard files, commits and says what it
// wrote.
class CommandRun {
 public:
  CommandRun(const StudyArgs& args, const std::string& command);
  const Study& study() const { return loaded_.study; }
  OutputDir& out() { return out_; }
  bool quiet() const { return quiet_; }
  ProgressFn progress() { return progress_.Fn(); }
  // The checkpoint folder beside the output folder.
  std::filesystem::path CheckpointPath() const;
  // The standard files, Commit() and SayWrote().
  void Finish(const nlohmann::json& summary);
  void Commit() { out_.Commit(); }
  // "wrote DIR/{...}" on stdout, unless quiet.
  void SayWrote() const;

 private:
  bool quiet_;
  LoadedStudy loaded_;
  OutputDir out_;
  TerminalProgress progress_;
};

// study.resolved.yaml and summary.json (pretty, with a trailing newline).
void WriteStandardFiles(OutputDir& out, const Study& study, const nlohmann::json& summary);
// [x, y, z] as a JSON array.
nlohmann::json JsonVec(const Vec3& v);
// An error budget as JSON ({source: {mm, share}}, the flight's for the catch), and as one line
// of text ("pixel noise 0.16 mm (1 %), extrinsics ...").
nlohmann::json BudgetJson(const ErrorBreakdown& budget, bool catch_point);
std::string BudgetText(const ErrorBreakdown& budget, bool catch_point, int decimals);
// Seconds of the steady clock since `start` (a run's wall time).
double SecondsSince(std::chrono::steady_clock::time_point start);
// A position in whole millimetres (the paper's tables give positions so).
std::array<long, 3> Millimetres(const Vec3& p);
// printf into a std::string.
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace throwcam
