// The study's `planner` section: where cameras may go, what they must keep clear of, and how
// a camera set is scored.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "core/types.h"

namespace throwcam {

// How a camera is aimed: at the launch point (the paper's choice; its position is the pose) or
// freely (yaw and pitch are searched too).
enum class Aim { kLaunch, kFree };
template <>
struct EnumNames<Aim> {
  static constexpr std::array<std::pair<Aim, std::string_view>, 2> kNames = {
      {{Aim::kLaunch, "launch"}, {Aim::kFree, "free"}}};
};

// What a camera set is scored by: the paper's trajectory error (the sum over the frames and
// sub-trajectories) or the catch point's expected error at the decision frame.
enum class PlanObjective { kTrajectory, kCatch };
template <>
struct EnumNames<PlanObjective> {
  static constexpr std::array<std::pair<PlanObjective, std::string_view>, 2> kNames = {
      {{PlanObjective::kTrajectory, "trajectory"}, {PlanObjective::kCatch, "catch"}}};
};

struct KeepOutBox {
  std::string name;
  Vec3 min_m = Vec3::Zero();
  Vec3 max_m = Vec3::Zero();
  bool occludes = true;  // a solid thing (a robot, a conveyor): it also blocks the view

  bool Contains(const Vec3& p) const {
    return (p.array() >= min_m.array()).all() && (p.array() <= max_m.array()).all();
  }

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec(), "what is there (a robot, a conveyor)");
    a.Field("min_m", min_m, Spec().Required(), "lower corner");
    a.Field("max_m", max_m, Spec().Required(), "upper corner");
    a.Field("occludes", occludes, Spec(),
            "whether it is solid: it is part of the plant, seen by the cameras and blocking "
            "their view (false: a zone only cameras must keep out of)");
  }
};

// Where a camera may be mounted, when not anywhere in the search box: a rectangle of a wall or
// a ceiling (a corner and two edges), or a pole (a segment, base to top).
enum class MountKind { kRect, kPole };
template <>
struct EnumNames<MountKind> {
  static constexpr std::array<std::pair<MountKind, std::string_view>, 2> kNames = {
      {{MountKind::kRect, "rect"}, {MountKind::kPole, "pole"}}};
};

struct Mount {
  std::string name;
  MountKind kind = MountKind::kRect;
  Vec3 corner_m = Vec3::Zero();  // rect
  Vec3 edge_u_m = Vec3::Zero();
  Vec3 edge_v_m = Vec3::Zero();
  Vec3 base_m = Vec3::Zero();  // pole
  Vec3 top_m = Vec3::Zero();

  // The point at (s, t) in [0, 1]^2 of the mount (a pole ignores t).
  Vec3 At(double s, double t) const {
    if (kind == MountKind::kPole) return base_m + s * (top_m - base_m);
    return corner_m + s * edge_u_m + t * edge_v_m;
  }

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec(), "where it is (a wall, the ceiling, a pole)");
    a.Field("kind", kind, Spec(), "'rect' (a wall or ceiling rectangle) or 'pole' (a segment)");
    a.Field("corner_m", corner_m, Spec(), "rect: a corner");
    a.Field("edge_u_m", edge_u_m, Spec(), "rect: the edge from the corner along one side");
    a.Field("edge_v_m", edge_v_m, Spec(), "rect: the edge from the corner along the other side");
    a.Field("base_m", base_m, Spec(), "pole: the lowest point a camera may be at");
    a.Field("top_m", top_m, Spec(), "pole: the highest point a camera may be at");
  }
};

// A camera's position from its three search parameters: the position itself in the box (metres),
// or, with mounts, on mount floor(p0) (p0 in [0, mounts)) at (p1, p2) in [0, 1]^2.
Vec3 PositionFromParameters(const std::vector<Mount>& mounts, const Vec3& box_min_m,
                            const Vec3& box_max_m, const Vec3& p, int* mount = nullptr);

// How accurately a camera can be mounted: its centre within position_m of the plan along each
// axis, its orientation within angle_deg about each of its axes.
struct PoseTolerance {
  double position_m = 0.01;
  double angle_deg = 0.5;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("position_m", position_m, Spec().NonNegative().Below(1.0),
            "a camera's centre is mounted within this of the plan, along each axis");
    a.Field("angle_deg", angle_deg, Spec().NonNegative().Below(30.0),
            "its orientation within this, about each of its axes");
  }
};

struct PlannerOptions {
  // The paper's search box (Algorithm 1): X in [-1.5, 1.5], Y in [-0.5, 3.5], Z in [-0.5, 1.5].
  Vec3 box_min_m = Vec3(-1.5, -0.5, -0.5);
  Vec3 box_max_m = Vec3(1.5, 3.5, 1.5);
  std::vector<KeepOutBox> keep_out;
  double flight_clearance_m = 0.15;       // camera centre to the nominal flight path, at least
  double catch_clearance_m = 0.3;         // camera centre to the nominal catch point, at least
  double camera_spacing_m = 0.1;          // between two planned cameras' centres, at least
  int min_visible_frames = 1;             // a camera must see at least this many frames whole
  Aim aim = Aim::kLaunch;
  double lost_frame_penalty_mm = 1000.0;  // added per frame no camera set can reconstruct
  int objective_throws = 10;              // throws the objective averages over (the first ones)
  bool plan_for_spread = true;            // frames count as seen only if seen at the jitter's edges
  double view_margin_px = 8.0;            // a plan keeps the ball this far inside the image
  std::vector<Mount> mounts;              // if any, cameras go on these instead of the box
  PoseTolerance pose_tolerance;           // views count only where they hold within it
  PlanObjective objective = PlanObjective::kTrajectory;
  int decision_frame = 8;                 // frames observed when the robot commits (catch)

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("box_min_m", box_min_m, Spec(), "search box, lower corner");
    a.Field("box_max_m", box_max_m, Spec(), "search box, upper corner");
    a.Field("keep_out", keep_out, Spec(), "boxes no camera may be in");
    a.Field("flight_clearance_m", flight_clearance_m, Spec().NonNegative(),
            "least distance from a camera to the nominal flight path");
    a.Field("catch_clearance_m", catch_clearance_m, Spec().NonNegative(),
            "least distance from a camera to the nominal catch point");
    a.Field("camera_spacing_m", camera_spacing_m, Spec().NonNegative().Below(10.0),
            "least distance between the centres of two cameras a search places (each beside "
            "the others it places and those it holds): a body with its bracket; two cameras "
            "cannot share a place");
    a.Field("min_visible_frames", min_visible_frames, Spec().InRange(0, 100000),
            "frames each camera must see whole");
    a.Field("aim", aim, Spec(), "'launch' (aimed at the launch point) or 'free' (yaw, pitch)");
    a.Field("lost_frame_penalty_mm", lost_frame_penalty_mm, Spec().NonNegative(),
            "error counted for a frame the cameras cannot reconstruct");
    a.Field("objective_throws", objective_throws, Spec().InRange(1, 100000),
            "throws the objective averages over");
    a.Field("plan_for_spread", plan_for_spread, Spec(),
            "a frame counts as seen only if it is seen in the throws at the edges of the "
            "launch jitter too (every corner of the jitter box), not only in the objective's");
    a.Field("view_margin_px", view_margin_px, Spec().NonNegative(),
            "a frame counts as seen only with the ball this far inside the image, so that "
            "plans do not rest on a ball grazing the border");
    a.Field("objective", objective, Spec(),
            "'trajectory' (the paper's error summed over the frames) or 'catch' (the catch "
            "point's expected error after decision_frame frames, through the flight)");
    a.Field("decision_frame", decision_frame, Spec().InRange(2, 100000),
            "frames observed when the robot must commit to a catch point (objective: catch; "
            "and the catch-point error every validation reports)");
    a.Field("pose_tolerance", pose_tolerance, Spec(),
            "how accurately cameras can be mounted: a frame counts as seen by a camera only "
            "if it stays seen, with the view margin, mounted anywhere within it; every plan "
            "reports its worst case within it");
    a.Field("mounts", mounts, Spec(),
            "walls, ceilings and poles cameras may be mounted on; when given, plans and "
            "check-model place cameras on them instead of in the search box");
  }
};

}  // namespace throwcam
