// throwcam subsets: camera sets of the study's cameras scored by the analytic objective (the
// paper's Table 4), optionally through the image pipeline too.
#include <iostream>

#include "app/commands.h"
#include "studies/csv_writer.h"

namespace throwcam {
namespace {

struct SubsetsArgs {
  StudyArgs study;
  SubsetsOptions options;
  SensorKind sensor = SensorKind::kAnalytic;
};

void Print(const Study& study, const SubsetsResult& r) {
  // The catch point's error is micrometres where the trajectory's is tenths of a millimetre.
  const int digits = study.planner.objective == PlanObjective::kCatch ? 4 : 2;
  for (const SubsetScore& s : r.subsets) {
    std::cout << Format("%-16s %10.*f mm", s.names.c_str(), digits, s.value.total_mm);
    if (s.measured) std::cout << Format(" (image pipeline %.*f mm)", digits, s.measured->total_mm);
    std::cout << "\n";
  }
  for (const SubsetSizeBest& b : r.best) {
    std::cout << "best of size " << b.size << ": " << b.names << " ("
              << (b.exhaustive ? "exhaustive" : "greedy + swaps") << ")\n";
  }
}

nlohmann::json BestBySize(const SubsetsResult& r) {
  nlohmann::json best = nlohmann::json::object();
  for (const SubsetSizeBest& b : r.best) {
    nlohmann::json entry = {{"cameras", b.names},
                            {"total_error_mm", b.total_error_mm},
                            {"method", b.exhaustive ? "exhaustive" : "greedy + swaps"},
                            {"evaluations", b.evaluations}};
    if (b.exhaustive) {
      entry["greedy_cameras"] = b.greedy_names;
      entry["greedy_total_error_mm"] = b.greedy_total_error_mm;
      entry["greedy_evaluations"] = b.greedy_evaluations;
    }
    best[std::to_string(b.size)] = entry;
  }
  return best;
}

int Run(const SubsetsArgs& a) {
  if (a.options.max_size < a.options.min_size) {
    throw InputError({"--max-size", 0, 0},
                     "must be at least --min-size (" + std::to_string(a.options.min_size) + ")");
  }
  CommandRun run(a.study, "subsets");
  const Study& study = run.study();
  SubsetsOptions options = a.options;
  options.measure = a.sensor == SensorKind::kImage;
  options.progress = run.progress();
  const SubsetsResult r = ScoreSubsets(study, options);
  CsvWriter table(std::string("cameras,size,total_error_mm,sub1_error_mm,sub2_error_mm,"
                              "sub3_error_mm,sub4_error_mm,lost_frames") +
                  (options.measure ? ",measured_total_error_mm,measured_lost_frames" : ""));
  nlohmann::json rows = nlohmann::json::array();
  for (const SubsetScore& s : r.subsets) {
    // The catch's micrometres keep their digits.
    const int digits = study.planner.objective == PlanObjective::kCatch ? 6 : 3;
    table.Text(s.names).Int(static_cast<long long>(s.cameras.size())).Fixed(s.value.total_mm, digits);
    for (double e : s.value.sub_mm) table.Fixed(e, digits);
    table.Fixed(s.value.lost_frames, 2);
    nlohmann::json row = {{"cameras", s.names},
                          {"total_error_mm", s.value.total_mm},
                          {"lost_frames", s.value.lost_frames}};
    if (s.measured) {
      table.Fixed(s.measured->total_mm, 3).Int(s.measured_lost_frames);
      row["measured_total_error_mm"] = s.measured->total_mm;
    }
    table.EndRow();
    rows.push_back(row);
  }
  run.out().WriteText("subsets.csv", table.str());
  nlohmann::json summary;
  summary["command"] = "subsets";
  summary["study"] = study.name;
  if (study.object.shape) {
    summary["shape"] = ToString(study.object.shape->kind);
    summary["objective"] = "catch pose at the decision frame, weighed by the gripper";
  }
  summary["candidates"] = r.candidates;
  summary["objective_throws"] = r.objective_throws;
  summary["subsets"] = rows;
  summary["best_by_size"] = BestBySize(r);
  if (!run.quiet()) Print(run.study(), r);
  run.Finish(summary);
  return 0;
}

}  // namespace

Command SubsetsCommand() {
  return {"subsets", "score the camera subsets of the study's cameras (the paper's Table 4)",
          [](CLI::App& cmd) -> RunFn {
            auto a = std::make_shared<SubsetsArgs>();
            AddStudyArgs(cmd, a->study);
            AddObjectiveArgs(cmd, a->study);
            cmd.add_option("--min-size", a->options.min_size, "smallest subset")
                ->check(CLI::Range(1, 64))
                ->capture_default_str();
            cmd.add_option("--max-size", a->options.max_size, "largest subset")
                ->check(CLI::Range(1, 64))
                ->capture_default_str();
            AddEnum(cmd, "--sensor", a->sensor,
                    "analytic (the error model), or image to measure every subset through the "
                    "image pipeline too");
            cmd.add_option("--exhaustive-limit", a->options.exhaustive_limit,
                           "above this many subsets of a size, greedy + swaps instead")
                ->check(CLI::Range(0, 100000000))
                ->capture_default_str();
            AddThreads(cmd, a->options.threads);
            return [a] { return Run(*a); };
          }};
}

}  // namespace throwcam
