#include "planner/constraints.h"

#include <algorithm>
#include <cmath>

#include "imaging/sphere_projection.h"

namespace throwcam {

const char* ToString(Feasibility f) {
  switch (f) {
    case Feasibility::kOk:
      return "ok";
    case Feasibility::kOutsideBox:
      return "outside_box";
    case Feasibility::kInKeepOut:
      return "in_keep_out";
    case Feasibility::kTooCloseToFlight:
      return "too_close_to_flight";
    case Feasibility::kTooCloseToCatch:
      return "too_close_to_catch";
    case Feasibility::kSeesTooLittle:
      return "sees_too_little";
    case Feasibility::kTooCloseToPlant:
      return "too_close_to_plant";
  }
  return "unknown";
}

Vec3 PositionFromParameters(const std::vector<Mount>& mounts, const Vec3& box_min_m,
                            const Vec3& box_max_m, const Vec3& p, int* mount) {
  if (mounts.empty()) {
    if (mount) *mount = -1;
    return p.cwiseMax(box_min_m).cwiseMin(box_max_m);
  }
  const int m = std::clamp(static_cast<int>(std::floor(p[0])), 0,
                           static_cast<int>(mounts.size()) - 1);
  if (mount) *mount = m;
  return mounts[static_cast<size_t>(m)].At(std::clamp(p[1], 0.0, 1.0), std::clamp(p[2], 0.0, 1.0));
}

PlanningConstraints::PlanningConstraints(PlannerOptions options, Trajectory nominal,
                                         double radius_m, std::shared_ptr<const World> world)
    : PlanningConstraints(std::move(options), std::vector<Trajectory>{std::move(nominal)},
                          radius_m, std::move(world)) {}

PlanningConstraints::PlanningConstraints(PlannerOptions options, std::vector<Trajectory> nominals,
                                         double radius_m, std::shared_ptr<const World> world)
    : options_(std::move(options)),
      nominals_(std::move(nominals)),
      radius_m_(radius_m),
      world_(std::move(world)) {}

double PlanningConstraints::FlightDistanceM(const Vec3& p) const {
  double nearest = INFINITY;
  for (const Trajectory& nominal : nominals_) {
    std::vector<Vec3> path = nominal.position_m;
    if (nominal.catch_event) path.push_back(nominal.catch_event->position_m);
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const Vec3 ab = path[k + 1] - path[k];
      const double t =
          std::clamp((p - path[k]).dot(ab) / std::max(ab.squaredNorm(), 1e-30), 0.0, 1.0);
      nearest = std::min(nearest, (path[k] + t * ab - p).norm());
    }
    if (path.size() == 1) nearest = std::min(nearest, (path[0] - p).norm());
  }
  return nearest;
}

Feasibility PlanningConstraints::CheckPosition(const Vec3& p) const {
  const double eps = 1e-9;
  // On a mount the mount is where a camera may be; the search box is not used.
  if (options_.mounts.empty() && ((p.array() < options_.box_min_m.array() - eps).any() ||
      (p.array() > options_.box_max_m.array() + eps).any())) {
    return Feasibility::kOutsideBox;
  }
  // The whole box of the mounting tolerance outside every keep-out.
  const double tol = options_.pose_tolerance.position_m;
  for (const KeepOutBox& box : options_.keep_out) {
    if ((p.array() >= box.min_m.array() - tol).all() &&
        (p.array() <= box.max_m.array() + tol).all()) {
      return Feasibility::kInKeepOut;
    }
  }
  // And clear of the plant's solids (a camera in the search box; a mount is on a surface by
  // design): no surface along the 6 axes and 8 diagonals of that box, from its centre to its
  // faces and corners.
  if (world_ && tol > 0 && options_.mounts.empty()) {
    for (int dir = 0; dir < 26; ++dir) {
      const Vec3 d(dir % 3 - 1.0, (dir / 3) % 3 - 1.0, dir / 9 - 1.0);
      const int axes = static_cast<int>(d.cwiseAbs().sum());
      if (axes == 0 || axes == 2) continue;  // the centre; the edges' midpoints
      if (world_->Occluded(p, d.normalized(), tol * d.norm())) return Feasibility::kTooCloseToPlant;
    }
  }
  if (FlightDistanceM(p) < options_.flight_clearance_m) return Feasibility::kTooCloseToFlight;
  for (const Trajectory& nominal : nominals_) {
    if (nominal.catch_event &&
        (nominal.catch_event->position_m - p).norm() < options_.catch_clearance_m) {
      return Feasibility::kTooCloseToCatch;
    }
  }
  return Feasibility::kOk;
}

Feasibility PlanningConstraints::Check(const Camera& camera) const {
  const Feasibility f = CheckPosition(camera.pose.Center());
  if (f != Feasibility::kOk) return f;
  if (options_.min_visible_frames > 0) {
    int most = 0;
    for (const Trajectory& nominal : nominals_) {
      int seen = 0;
      for (const Vec3& x : nominal.position_m) {
        seen += ProjectSphere(camera, x, radius_m_).visibility == Visibility::kInImage ? 1 : 0;
      }
      most = std::max(most, seen);
    }
    if (most < options_.min_visible_frames) return Feasibility::kSeesTooLittle;
  }
  return Feasibility::kOk;
}

}  // namespace throwcam
