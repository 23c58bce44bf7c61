// Where a camera may be: inside the search box, outside every keep-out box, clear of the
// flight path and of the catch point (a robot, or the ball, would hit it), and seeing enough
// of the nominal flight. Keep-outs and the plant's solids are kept clear of by the mounting
// tolerance (planner.pose_tolerance.position_m): a camera mounted a little off must not end up
// inside one.
#pragma once

#include <memory>
#include <optional>

#include "dynamics/trajectory.h"
#include "imaging/camera.h"
#include "planner/planner_options.h"
#include "world/world.h"

namespace throwcam {

enum class Feasibility {
  kOk,
  kOutsideBox,
  kInKeepOut,
  kTooCloseToFlight,
  kTooCloseToCatch,
  kSeesTooLittle,
  kTooCloseToPlant,  // within the mounting tolerance of a solid of the plant
};
const char* ToString(Feasibility f);

class PlanningConstraints {
 public:
  // `nominal`: the nominal flight, finely sampled (used for clearance and visibility);
  // `world`: the plant, if any (cameras in the search box keep clear of its solids).
  PlanningConstraints(PlannerOptions options, Trajectory nominal, double radius_m,
                      std::shared_ptr<const World> world = nullptr);
  // Several flights (a plant's lanes, in the plant's frame): a camera keeps clear of every one
  // and of every catch, and must see planner.min_visible_frames of at least one.
  PlanningConstraints(PlannerOptions options, std::vector<Trajectory> nominals, double radius_m,
                      std::shared_ptr<const World> world = nullptr);

  // Position-only checks (box, keep-outs, clearances).
  Feasibility CheckPosition(const Vec3& position_m) const;
  // All checks for a camera.
  Feasibility Check(const Camera& camera) const;
  double FlightDistanceM(const Vec3& position_m) const;

  const PlannerOptions& options() const { return options_; }

 private:
  PlannerOptions options_;
  std::vector<Trajectory> nominals_;
  double radius_m_;
  std::shared_ptr<const World> world_;
};

}  // namespace throwcam
