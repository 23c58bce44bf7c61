// What the planning workflows (grid, plan, subsets) build from a study: the throws the
// objective averages over, the analytic objective with the plan's view margin, and the
// placement constraints around the nominal flight.
#pragma once

#include <memory>
#include <vector>

#include "dynamics/trajectory.h"
#include "planner/catch_objective.h"
#include "planner/constraints.h"
#include "planner/objective.h"
#include "studies/study.h"

namespace throwcam {

// The study's first planner.objective_throws throws (at most launch.throws).
std::vector<Trajectory> ObjectiveThrows(const Study& study);
int ObjectiveThrowCount(const Study& study);
// The throws at the edges of the launch's spread (SpreadThrows), flown; none where they stay
// within 1 mm of the nominal flight (the objective's own throws then span the spread).
std::vector<Trajectory> LaunchSpread(const Study& study);
// The detector's noise as the planner counts it: the view margin, and the radius limits, held
// with the camera anywhere within planner.pose_tolerance.
NoiseModel PlanningNoise(const Study& study);
// The analytic objective over the objective's throws. A frame counts as seen only
// planner.view_margin_px inside the image and with the ball under 90 % of the detector's
// largest radius, with the camera mounted anywhere within planner.pose_tolerance (first order
// in the pose: see MountingShift), and (planner.plan_for_spread) only where every throw at the
// edges of the launch's spread has it seen too (SetSpread). A plan that keeps them does not
// lose a frame when mounted a little off, nor on a throw at the end of the jitter.
TrajectoryObjective MakeTrajectoryObjective(const Study& study);
// The catch point's at planner.decision_frame over `throws` (the objective's, by default); with
// `planning` the frames count as above, without it as the image pipeline sees them (what a
// validation predicts).
CatchObjective MakeCatchObjective(const Study& study, std::vector<Trajectory> throws,
                                  bool planning = true);
// The study's planner.objective: one of the two.
std::unique_ptr<Objective> MakeObjective(const Study& study);
PlanningConstraints MakeConstraints(const Study& study);
// The study with no pose tolerance: objectives of the cameras as placed, which the mounting
// check moves them from (holding the tolerance there too would count it twice).
Study AtNominalMounting(const Study& study);

}  // namespace throwcam
