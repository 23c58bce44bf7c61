#include "app/command.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace throwcam {

void AddStudyArgs(CLI::App& cmd, StudyArgs& args) {
  cmd.add_option("study", args.study, "study file (YAML)")->required();
  AddOut(cmd, args.out);
  AddQuiet(cmd, args.quiet);
  cmd.add_option("--max-work", args.max_work,
                 "camera frames (throws x frames x cameras) the study may ask for; a study "
                 "asking for more is refused before it starts")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

void AddObjectiveArgs(CLI::App& cmd, StudyArgs& args) {
  cmd.add_option_function<std::string>(
         "--objective",
         [&args](const std::string& s) { args.objective = *ParseEnum<PlanObjective>(s); },
         "trajectory (the paper's error over all frames) or catch (the catch point's after the "
         "decision frame); default: the study's planner.objective")
      ->check(CLI::IsMember(EnumNameList<PlanObjective>()));
  cmd.add_option_function<int>(
         "--decision-frame", [&args](int frame) { args.decision_frame = frame; },
         "frames observed when the robot commits (objective catch); default: the study's "
         "planner.decision_frame")
      ->check(CLI::Range(2, 100000));
}

void AddOut(CLI::App& cmd, std::string& out) {
  cmd.add_option("--out", out, "output folder (default: runs/<study name>/<command>)");
}

void AddQuiet(CLI::App& cmd, bool& quiet) {
  cmd.add_flag("--quiet", quiet, "print nothing but errors");
}

void AddThreads(CLI::App& cmd, int& threads) {
  cmd.add_option("--threads", threads, "worker threads (results do not depend on them)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
}

void AddRigs(CLI::App& cmd, int& rigs) {
  cmd.add_option("--rigs", rigs,
                 "true rigs drawn within the study's rig tolerances, the throws split among them "
                 "(default: the study's rig.draws; an ideal rig has one, the believed)")
      ->check(CLI::Range(1, 100000));
}

void AddResume(CLI::App& cmd, bool& resume) {
  cmd.add_flag("--resume", resume,
               "continue an interrupted run from its checkpoint (<out>.checkpoint): the same "
               "result as an uninterrupted run");
}

CLI::Option* AddCheckpointEvery(CLI::App& cmd, int& every, const std::string& unit) {
  return cmd
      .add_option("--checkpoint-every", every,
                  unit + " per checkpoint (kept in <out>.checkpoint until the run is done)")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
}

void AddShard(CLI::App& cmd, std::string& shard, const std::string& unit) {
  cmd.add_option("--shard", shard,
                 "i/N: run only the i-th of N parts of the " + unit +
                     " (0 <= i < N), into <command>-shard-i-of-N; join the N folders with "
                     "'throwcam merge'");
}

void AddSensor(CLI::App& cmd, SensorKind& sensor) {
  AddEnum(cmd, "--sensor", sensor,
          "image (render + detect every frame) or analytic (the calibrated noise model)");
}

void AddSensor(CLI::App& cmd, std::optional<SensorKind>& sensor) {
  AddEnum(cmd, "--sensor", sensor,
          "image (render + detect every frame) or analytic (the calibrated noise model); "
          "default: the study's");
}

std::vector<std::string> SplitList(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

std::vector<std::string> CameraNames(const Study& study, const std::string& list) {
  if (!list.empty()) {
    std::vector<std::string> names = SplitList(list);
    for (const std::string& name : names) {
      bool known = false;
      for (const CameraSpec& c : study.cameras) known = known || c.name == name;
      if (!known) throw InputError({"--cameras", 0, 0}, UnknownCameraMessage(study, name));
    }
    if (!names.empty()) return names;
  }
  std::vector<std::string> all;
  for (const CameraSpec& c : study.cameras) all.push_back(c.name);
  if (all.empty()) throw InputError(study.Where("cameras"), "the study has no cameras");
  return all;
}

LoadedStudy LoadForCommand(const StudyArgs& args, const std::string& command) {
  LoadedStudy loaded = LoadStudy(args.study);
  PlannerOptions& planner = loaded.study.planner;
  if (args.objective) planner.objective = *args.objective;
  if (args.decision_frame) {
    if (*args.decision_frame > loaded.study.capture.frames) {
      throw InputError(loaded.study.Where("capture.frames"),
                       "--decision-frame " + std::to_string(*args.decision_frame) +
                           " is beyond the throw's last frame (capture.frames is " +
                           std::to_string(loaded.study.capture.frames) + ")");
    }
    planner.decision_frame = *args.decision_frame;
  }
  // A part that is not a sphere: the commands that handle one, and a clear refusal elsewhere.
  const std::string name = command.substr(0, command.find("-shard-"));
  if (const auto& shape = loaded.study.object.shape;
      shape && name != "check-model" && name != "simulate" && name != "plan" &&
      name != "subsets" && name != "export" && name != "view" && name != "predict") {
    throw InputError(loaded.study.Where("object.shape"),
                     "'" + name + "' handles the sphere only; a " +
                         std::string(ToString(shape->kind)) +
                         " part (object.shape) runs in 'simulate' (its rigid-body flights), "
                         "'check-model' (its pose from the cameras' images against the model), "
                         "'plan' and 'subsets' (cameras for its catch pose), 'view' (its flight "
                         "and cameras in 3-D), 'export' (those cameras for the robot) and "
                         "'predict' (its catch pose from observed poses)");
  }
  // simulate flies the throws; no camera watches them.
  CheckWork(loaded.study, args.max_work, "--max-work ", command != "simulate");
  if (!args.quiet) {
    for (const std::string& w : loaded.warnings) std::cerr << w << "\n";
  }
  return loaded;
}

std::filesystem::path DefaultOutput(const Study& study, const std::string& command) {
  return std::filesystem::path("runs") / study.name / command;
}

CommandRun::CommandRun(const StudyArgs& args, const std::string& command)
    : quiet_(args.quiet),
      loaded_(LoadForCommand(args, command)),
      out_(args.out.empty() ? DefaultOutput(loaded_.study, command)
                            : std::filesystem::path(args.out)),
      progress_(args.quiet) {}

std::filesystem::path CommandRun::CheckpointPath() const {
  return out_.final_path().string() + ".checkpoint";
}

void CommandRun::Finish(const nlohmann::json& summary) {
  WriteStandardFiles(out_, study(), summary);
  Commit();
  SayWrote();
}

void CommandRun::SayWrote() const {
  if (!quiet_) std::cout << out_.WroteLine() << "\n";
}

void WriteStandardFiles(OutputDir& out, const Study& study, const nlohmann::json& summary) {
  out.WriteText("summary.json", summary.dump(2) + "\n");
  out.WriteText("study.resolved.yaml", ResolvedStudyYaml(study));
}

nlohmann::json JsonVec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json BudgetJson(const ErrorBreakdown& budget, bool catch_point) {
  nlohmann::json j = nlohmann::json::object();
  for (int s = 0; s < kErrorSources; ++s) {
    j[std::string(ToString(static_cast<ErrorSource>(s)))] = {
        {"mm", budget.mm[static_cast<size_t>(s)]}, {"share", budget.share[static_cast<size_t>(s)]}};
  }
  if (catch_point) j["flight"] = {{"mm", budget.flight_mm}, {"share", budget.flight_share}};
  return j;
}

std::string BudgetText(const ErrorBreakdown& budget, bool catch_point, int decimals) {
  static const char* const kNames[kErrorSources] = {"pixel noise", "extrinsics", "intrinsics",
                                                    "time", "object"};
  std::string out;
  for (int s = 0; s < kErrorSources; ++s) {
    out += Format("%s%s %.*f mm (%.0f %%)", s ? ", " : "", kNames[s], decimals,
                  budget.mm[static_cast<size_t>(s)], 100.0 * budget.share[static_cast<size_t>(s)]);
  }
  if (catch_point) {
    out += Format(", the launch's own spread %.*f mm (%.0f %%)", decimals, budget.flight_mm,
                  100.0 * budget.flight_share);
  }
  return out;
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::array<long, 3> Millimetres(const Vec3& p) {
  return {std::lround(p.x() * 1000), std::lround(p.y() * 1000), std::lround(p.z() * 1000)};
}

std::string Format(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, format, copy);
  va_end(copy);
  std::string out(static_cast<size_t>(std::max(n, 0)), '\0');
  std::vsnprintf(out.data(), out.size() + 1, format, args);
  va_end(args);
  return out;
}

}  // namespace throwcam
