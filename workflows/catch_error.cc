#include "workflows/catch_error.h"

#include <algorithm>

#include "prediction/catch_filter.h"
#include "workflows/dataset.h"
#include "workflows/observed_camera.h"

namespace throwcam {

std::vector<std::optional<double>> MeasuredCatchErrors(
    const Study& study, const std::vector<Camera>& cameras,
    const std::vector<ThrowObservation>& throws) {
  const FlightPrior prior = FlightPriorOf(study);
  const RigBudget budget = BudgetFor(study, cameras);
  std::vector<std::optional<double>> out;
  out.reserve(throws.size());
  for (const ThrowObservation& t : throws) {
    CatchFilter filter(cameras, prior);
    filter.SetBudget(budget);
    const int n = std::min<int>(study.planner.decision_frame, static_cast<int>(t.frames.size()));
    for (int k = 0; k < n; ++k) {
      const auto i = static_cast<size_t>(k);
      filter.Update(t.truth.t_s[i], t.frames[i].measurements);
    }
    std::optional<double> error;
    if (filter.initialised() && t.truth.catch_event) {
      const CatchEstimate e = filter.Estimate();
      if (e.catch_m) error = 1000.0 * (*e.catch_m - t.truth.catch_event->position_m).norm();
    }
    out.push_back(error);
  }
  return out;
}

ObjectiveValue ObservedCatchObjective(const Study& study, const std::vector<Camera>& cameras,
                                      const std::vector<ThrowObservation>& throws) {
  return ObservedCatchObjective(study, throws, MeasuredCatchErrors(study, cameras, throws));
}

ObjectiveValue ObservedCatchObjective(const Study& study,
                                      const std::vector<ThrowObservation>& throws,
                                      const std::vector<std::optional<double>>& errors) {
  ObjectiveValue v;
  if (throws.empty()) return v;
  const double n = static_cast<double>(throws.size());
  for (size_t i = 0; i < throws.size(); ++i) {
    v.total_mm += errors[i].value_or(study.planner.lost_frame_penalty_mm) / n;
    const auto& frames = throws[i].frames;
    const size_t decision =
        std::min(frames.size(), static_cast<size_t>(study.planner.decision_frame));
    for (size_t k = 0; k < decision; ++k) {
      if (!frames[k].reconstruction.ok()) v.lost_frames += 1.0 / n;
    }
  }
  v.sub_mm.fill(v.total_mm);
  v.sub_lost_frames.fill(v.lost_frames);
  return v;
}

ObjectiveValue ObservedStudyObjective(const Study& study, const std::vector<Camera>& cameras,
                                      const std::vector<ThrowObservation>& throws) {
  if (study.planner.objective == PlanObjective::kCatch) {
    return ObservedCatchObjective(study, cameras, throws);
  }
  return ObservedObjective(throws, study.planner.lost_frame_penalty_mm);
}

}  // namespace throwcam
