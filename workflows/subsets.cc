#include "workflows/subsets.h"

#include <cmath>

#include "planner/subset_search.h"
#include "workflows/catch_error.h"
#include "workflows/observe.h"
#include "workflows/parts.h"
#include "workflows/planning.h"

namespace throwcam {

SubsetsResult ScoreSubsets(const Study& study, const SubsetsOptions& options) {
  const int n = static_cast<int>(study.cameras.size());
  if (n < 2) throw InputError(study.Where("cameras"), "subsets needs at least two cameras");
  THROWCAM_CHECK(options.min_size >= 1 && options.min_size <= options.max_size, "sizes",
                 options.min_size, options.max_size);
  const std::vector<ObservedCamera> cameras = StudyCameras(study);
  // A part that is not a sphere: its catch pose's objective (as plan's), and its measurement
  // through the image pipeline and the online estimator on fresh throws.
  const bool part = study.object.shape.has_value();
  if (part && !study.rig.IsIdeal()) {
    throw InputError(study.Where("rig"),
                     "a part's subsets draw no true rigs yet (its pose model has no rig budget): "
                     "give 'rig: ideal'");
  }
  const PartPlanOptions part_plan;
  const std::unique_ptr<Objective> objective =
      part ? std::unique_ptr<Objective>(std::make_unique<PartCatchObjective>(
                 MakePartObjective(study, PartOfStudy(study), part_plan.objective_throws)))
           : MakeObjective(study);
  auto select = [&](const std::vector<int>& s) {
    std::vector<ObservedCamera> c;
    for (int i : s) c.push_back(cameras[static_cast<size_t>(i)]);
    return c;
  };
  auto names = [&](const std::vector<int>& s) {
    std::string text;
    for (int i : s) text += (text.empty() ? "" : "+") + cameras[static_cast<size_t>(i)].camera.name;
    return text;
  };
  const SubsetScoreFn score = [&](const std::vector<int>& s) {
    return objective->Evaluate(CamerasOf(select(s))).total_mm;
  };
  SubsetsResult result;
  result.candidates = n;
  result.objective_throws = static_cast<int>(objective->throws().size());
  const int max_size = std::min(options.max_size, n);
  for (int size = options.min_size; size <= max_size; ++size) {
    const std::vector<std::vector<int>> all = AllSubsets(n, size);
    const SubsetResult greedy = GreedySwapSubset(n, size, score);
    SubsetSizeBest best;
    best.size = size;
    if (options.exhaustive_limit > 0 && static_cast<int>(all.size()) > options.exhaustive_limit) {
      best.names = names(greedy.best);
      best.total_error_mm = greedy.value;
      best.exhaustive = false;
      best.evaluations = greedy.evaluations;
      result.best.push_back(best);
      continue;
    }
    best.total_error_mm = INFINITY;
    ProgressCounter progress(options.progress, "subsets of " + std::to_string(size),
                             static_cast<long>(all.size()));
    for (const std::vector<int>& s : all) {
      SubsetScore row;
      row.cameras = s;
      row.names = names(s);
      row.value = objective->Evaluate(CamerasOf(select(s)));
      if (options.measure && part) {
        std::vector<CameraSpec> subset;
        for (int i : s) subset.push_back(study.cameras[static_cast<size_t>(i)]);
        PartPlanOptions validate = part_plan;
        validate.threads = options.threads;
        const PartValidation measured =
            ValidatePartCameras(study, subset, result.objective_throws, validate);
        ObjectiveValue value;
        value.total_mm = measured.check.measured_catch_weighted_mm;
        row.measured = value;
        row.measured_lost_frames = measured.lost_frames;
      } else if (options.measure) {
        ObserveOptions observe;
        observe.threads = options.threads;
        observe.throws = study.planner.objective_throws;
        const auto measured = ObserveAll(study, select(s), observe);
        row.measured = ObservedStudyObjective(study, CamerasOf(select(s)), measured);
        row.measured_lost_frames =
            std::lround(row.measured->lost_frames * static_cast<double>(measured.size()));
      }
      if (row.value.total_mm < best.total_error_mm) {
        best.total_error_mm = row.value.total_mm;
        best.names = row.names;
      }
      result.subsets.push_back(std::move(row));
      progress.Tick();
    }
    best.evaluations = static_cast<long>(all.size());
    best.greedy_names = names(greedy.best);
    best.greedy_total_error_mm = greedy.value;
    best.greedy_evaluations = greedy.evaluations;
    result.best.push_back(best);
  }
  return result;
}

}  // namespace throwcam
