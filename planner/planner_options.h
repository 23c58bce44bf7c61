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

struct PlannerOptions {
  // The paper's search box (Algorithm 1): X in [-1.5, 1.5], Y in [-0.5, 3.5], Z in [-0.5, 1.5].
  Vec3 box_min_m = Vec3(-1.5, -0.5, -0.5);
  Vec3 box_max_m = Vec3(1.5, 3.5, 1.5);
  std::vector<KeepOutBox> keep_out;
  double flight_clearance_m = 0.15;       // camera centre to the nominal flight path, at least
  double catch_clearance_m = 0.3;         // camera centre to the nominal catch point, at least
  int min_visible_frames = 1;             // a camera must see at least this many frames whole
  Aim aim = Aim::kLaunch;
  double lost_frame_penalty_mm = 1000.0;  // added per frame no camera set can reconstruct
  int objective_throws = 10;              // throws the objective averages over (the first ones)
  double view_margin_px = 8.0;            // a plan keeps the ball this far inside the image

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("box_min_m", box_min_m, Spec(), "search box, lower corner");
    a.Field("box_max_m", box_max_m, Spec(), "search box, upper corner");
    a.Field("keep_out", keep_out, Spec(), "boxes no camera may be in");
    a.Field("flight_clearance_m", flight_clearance_m, Spec().NonNegative(),
            "least distance from a camera to the nominal flight path");
    a.Field("catch_clearance_m", catch_clearance_m, Spec().NonNegative(),
            "least distance from a camera to the nominal catch point");
    a.Field("min_visible_frames", min_visible_frames, Spec().InRange(0, 100000),
            "frames each camera must see whole");
    a.Field("aim", aim, Spec(), "'launch' (aimed at the launch point) or 'free' (yaw, pitch)");
    a.Field("lost_frame_penalty_mm", lost_frame_penalty_mm, Spec().NonNegative(),
            "error counted for a frame the cameras cannot reconstruct");
    a.Field("objective_throws", objective_throws, Spec().InRange(1, 100000),
            "throws the objective averages over");
    a.Field("view_margin_px", view_margin_px, Spec().NonNegative(),
            "a frame counts as seen only with the ball this far inside the image, so that "
            "plans do not rest on a ball grazing the border");
  }
};

}  // namespace throwcam
