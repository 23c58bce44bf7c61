// throwcam subsets: every 2-4 camera subset of the study's cameras scored by the analytic
// objective (the paper's Table 4), optionally measured through the image pipeline too; and,
// for one size k, the greedy-plus-swaps choice against the exhaustive answer.
#include <cstdio>
#include <iostream>

#include "planner/objective.h"
#include "planner/subset_search.h"
#include "studies/command_support.h"
#include "studies/csv.h"
#include "studies/observation.h"

namespace throwcam {

int RunSubsets(const CommonArgs& args, const SubsetsArgs& subsets) {
  const LoadedStudy loaded = LoadForCommand(args);
  const Study& study = loaded.study;
  const int n = static_cast<int>(study.cameras.size());
  if (n < 2) throw InputError(loaded.source.At("cameras"), "subsets needs at least two cameras");
  if (subsets.min_size < 1 || subsets.max_size < subsets.min_size) {
    throw InputError({"--sizes", 0, 0}, "give sizes as MIN-MAX with 1 <= MIN <= MAX");
  }
  OutputDir out(OutputPathFor(args, study, "subsets"));
  const std::vector<Camera> cameras = study.MakeCameras();
  const TrajectoryObjective objective = MakeObjective(study);
  auto select = [&](const std::vector<int>& s) {
    std::vector<Camera> c;
    for (int i : s) c.push_back(cameras[static_cast<size_t>(i)]);
    return c;
  };
  auto names = [&](const std::vector<int>& s) {
    std::string text;
    for (int i : s) text += (text.empty() ? "" : "+") + cameras[static_cast<size_t>(i)].name;
    return text;
  };
  const SubsetScore score = [&](const std::vector<int>& s) {
    return objective.Evaluate(select(s)).total_mm;
  };

  const bool measure = subsets.pipeline == "image";
  CsvWriter table(measure ? "cameras,size,total_error_mm,sub1_error_mm,sub2_error_mm,"
                            "sub3_error_mm,sub4_error_mm,lost_frames,measured_total_error_mm,"
                            "measured_lost_frames"
                          : "cameras,size,total_error_mm,sub1_error_mm,sub2_error_mm,"
                            "sub3_error_mm,sub4_error_mm,lost_frames");
  nlohmann::json rows = nlohmann::json::array();
  nlohmann::json best_by_size = nlohmann::json::object();
  const int max_size = std::min(subsets.max_size, n);
  for (int size = subsets.min_size; size <= max_size; ++size) {
    if (subsets.exhaustive_limit > 0 &&
        static_cast<int>(AllSubsets(n, size).size()) > subsets.exhaustive_limit) {
      const SubsetResult g = GreedySwapSubset(n, size, score);
      best_by_size[std::to_string(size)] = {{"cameras", names(g.best)},
                                            {"total_error_mm", g.value},
                                            {"method", "greedy + swaps"},
                                            {"evaluations", g.evaluations}};
      continue;
    }
    double best = INFINITY;
    std::string best_names;
    for (const std::vector<int>& s : AllSubsets(n, size)) {
      const ObjectiveValue v = objective.Evaluate(select(s));
      table.Text(names(s)).Int(size).Fixed(v.total_mm, 3);
      for (double e : v.sub_mm) table.Fixed(e, 3);
      table.Fixed(v.lost_frames, 2);
      nlohmann::json row = {
          {"cameras", names(s)}, {"total_error_mm", v.total_mm}, {"lost_frames", v.lost_frames}};
      if (measure) {
        ObserveOptions observe;
        observe.threads = subsets.threads;
        observe.throws = study.planner.objective_throws;
        const auto measured = ObserveThrows(study, select(s), s, observe);
        const ObjectiveValue v_measured =
            ObservedObjective(measured, study.planner.lost_frame_penalty_mm);
        const double total = v_measured.total_mm;
        const long lost =
            std::lround(v_measured.lost_frames * static_cast<double>(measured.size()));
        table.Fixed(total, 3).Int(lost);
        row["measured_total_error_mm"] = total;
      }
      table.EndRow();
      rows.push_back(row);
      if (v.total_mm < best) {
        best = v.total_mm;
        best_names = names(s);
      }
    }
    const SubsetResult g = GreedySwapSubset(n, size, score);
    best_by_size[std::to_string(size)] = {{"cameras", best_names},
                                          {"total_error_mm", best},
                                          {"method", "exhaustive"},
                                          {"evaluations", AllSubsets(n, size).size()},
                                          {"greedy_cameras", names(g.best)},
                                          {"greedy_total_error_mm", g.value},
                                          {"greedy_evaluations", g.evaluations}};
  }
  out.WriteText("subsets.csv", table.str());
  nlohmann::json summary;
  summary["command"] = "subsets";
  summary["study"] = study.name;
  summary["candidates"] = n;
  summary["objective_throws"] = objective.throws().size();
  summary["subsets"] = rows;
  summary["best_by_size"] = best_by_size;
  WriteStandardFiles(out, study, summary);
  out.Commit();
  if (!args.quiet) {
    for (const auto& row : rows) {
      char line[160];
      std::snprintf(line, sizeof(line), "%-16s %10.2f mm%s\n",
                    row["cameras"].get<std::string>().c_str(), row["total_error_mm"].get<double>(),
                    row.contains("measured_total_error_mm")
                        ? (" (image pipeline " +
                           std::to_string(row["measured_total_error_mm"].get<double>()) + " mm)")
                              .c_str()
                        : "");
      std::cout << line;
    }
    for (const auto& [size, b] : best_by_size.items()) {
      std::cout << "best of size " << size << ": " << b["cameras"].get<std::string>() << " ("
                << b["method"].get<std::string>() << ")\n";
    }
    std::cout << "wrote " << out.final_path().string()
              << "/{subsets.csv, summary.json, study.resolved.yaml}\n";
  }
  return 0;
}

}  // namespace throwcam
