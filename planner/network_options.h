// The study's `network` section: the hardware catalogue it buys from, the plant's lanes, how
// their errors combine, the target and the budget (planner/network.h plans with them).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "dynamics/lane_frame.h"
#include "dynamics/launch.h"
#include "planner/hardware.h"

namespace throwcam {

// One thrower-catcher pair of the plant.
struct Lane {
  std::string name;
  LaneFrame frame;                      // where it is in the plant
  std::optional<LaunchOptions> launch;  // in its own frame; empty: the study's launch
  std::optional<double> catch_plane_y_m;  // in its own frame; empty: the study's
  std::optional<int> frames;              // empty: the study's capture.frames
  std::optional<double> target_mm;        // its target error; empty: network.target_mm
  double weight = 1.0;                    // in a weighted combination
  std::array<int, 3> color_rgb = {230, 80, 60};  // how the 3-D page draws it

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec().Required(), "the lane's name");
    a.Field("frame", frame, Spec(), "where the lane's own frame is in the plant");
    a.Field("launch", launch, Spec(), "its launch, in its own frame (default: the study's)");
    a.Field("catch_plane_y_m", catch_plane_y_m, Spec(),
            "its catch plane, in its own frame (default: the study's)");
    a.Field("frames", frames, Spec().InRange(1, 100000), "its frames at most (default: the study's)");
    a.Field("target_mm", target_mm, Spec().Positive(),
            "its target error per frame: the total trajectory error over its frames, lost "
            "frames penalised, divided by their count (default: network.target_mm)");
    a.Field("weight", weight, Spec().Positive(), "its weight in a weighted combination");
    a.Field("color_rgb", color_rgb, Spec().InRange(0, 255), "its colour on the 3-D page");
  }
};

// How the lanes' errors make the network's.
enum class LaneCombination { kWorst, kWeighted };
template <>
struct EnumNames<LaneCombination> {
  static constexpr std::array<std::pair<LaneCombination, std::string_view>, 2> kNames = {
      {{LaneCombination::kWorst, "worst"}, {LaneCombination::kWeighted, "weighted"}}};
};

// The study's `network` section.
struct NetworkOptions {
  std::string catalogue;  // a catalogue file, relative to the study (empty: none)
  std::vector<PriceOverride> prices;
  std::vector<Lane> lanes;  // empty: one lane, the study's own launch
  LaneCombination combine = LaneCombination::kWorst;
  int max_cameras = 6;
  std::optional<double> target_mm;  // every lane's, unless it gives its own
  std::optional<double> budget;     // the most one network may cost
  int validate_points = 5;          // front points validated through the image pipeline

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("catalogue", catalogue, Spec(),
            "the hardware catalogue file (bodies, lenses, interfaces), relative to the study");
    a.Field("prices", prices, Spec(), "prices that replace the catalogue's list prices");
    a.Field("lanes", lanes, Spec(), "the plant's throwing lanes (default: the study's own launch)");
    a.Field("combine", combine, Spec(),
            "the network's error: the worst lane's, or the lanes' weighted mean");
    a.Field("max_cameras", max_cameras, Spec().InRange(1, 32), "cameras in a network at most");
    a.Field("target_mm", target_mm, Spec().Positive(),
            "the error per frame every lane must reach (the cheapest network that does)");
    a.Field("budget", budget, Spec().Positive(),
            "the most a network may cost (the most accurate network within it)");
    a.Field("validate_points", validate_points, Spec().InRange(0, 100),
            "front points validated through the image pipeline");
  }
};

}  // namespace throwcam
