// Where a camera may be: inside the search box, outside every keep-out box, clear of the
// flight path and of the catch point (a robot, or the ball, would hit it), and seeing enough
// of the nominal flight.
#pragma once

#include <optional>

#include "dynamics/trajectory.h"
#include "imaging/camera.h"
#include "planner/planner_options.h"

namespace throwcam {

enum class Feasibility {
  kOk,
  kOutsideBox,
  kInKeepOut,
  kTooCloseToFlight,
  kTooCloseToCatch,
  kSeesTooLittle,
};
const char* ToString(Feasibility f);

class PlanningConstraints {
 public:
  // `nominal`: the nominal flight, finely sampled (used for clearance and visibility).
  PlanningConstraints(PlannerOptions options, Trajectory nominal, double radius_m);

  // Position-only checks (box, keep-outs, clearances).
  Feasibility CheckPosition(const Vec3& position_m) const;
  // All checks for a camera.
  Feasibility Check(const Camera& camera) const;
  double FlightDistanceM(const Vec3& position_m) const;

  const PlannerOptions& options() const { return options_; }

 private:
  PlannerOptions options_;
  Trajectory nominal_;
  double radius_m_;
};

}  // namespace throwcam
