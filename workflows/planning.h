// What the planning workflows (grid, plan, subsets) build from a study: the throws the
// objective averages over, the analytic objective with the plan's view margin, and the
// placement constraints around the nominal flight.
#pragma once

#include <vector>

#include "dynamics/trajectory.h"
#include "planner/constraints.h"
#include "planner/objective.h"
#include "studies/study.h"

namespace throwcam {

// The study's first planner.objective_throws throws (at most launch.throws).
std::vector<Trajectory> ObjectiveThrows(const Study& study);
int ObjectiveThrowCount(const Study& study);
// The analytic objective over them; a frame counts as seen only planner.view_margin_px inside
// the image, and with the ball under 90 % of the detector's largest radius.
TrajectoryObjective MakeObjective(const Study& study);
PlanningConstraints MakeConstraints(const Study& study);

}  // namespace throwcam
