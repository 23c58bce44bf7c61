// Camera placement by NLopt: a global search (DIRECT-L, CRS2, MLSL or ISRES) over the poses of
// k cameras, then a local polish (SBPLX, BOBYQA or COBYLA) from the best point and from seeded
// random starts. Poses are positions in the search box (or on the study's mounts), aimed at the
// launch point (the paper's choice) or freely (yaw and pitch, as offsets from the direction to
// the middle of the flight). "joint" searches all k cameras at once; "greedy" places them one
// at a time with the earlier ones fixed, then polishes all jointly.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"

#include "planner/constraints.h"
#include "planner/objective.h"

namespace throwcam {

enum class Strategy { kJoint, kGreedy };
enum class GlobalSearch { kDirectL, kCrs2, kMlsl, kIsres };
enum class LocalSearch { kSbplx, kBobyqa, kCobyla };
template <>
struct EnumNames<Strategy> {
  static constexpr std::array<std::pair<Strategy, std::string_view>, 2> kNames = {
      {{Strategy::kJoint, "joint"}, {Strategy::kGreedy, "greedy"}}};
};
template <>
struct EnumNames<GlobalSearch> {
  static constexpr std::array<std::pair<GlobalSearch, std::string_view>, 4> kNames = {
      {{GlobalSearch::kDirectL, "DIRECT_L"},
       {GlobalSearch::kCrs2, "CRS2"},
       {GlobalSearch::kMlsl, "MLSL"},
       {GlobalSearch::kIsres, "ISRES"}}};
};
template <>
struct EnumNames<LocalSearch> {
  static constexpr std::array<std::pair<LocalSearch, std::string_view>, 3> kNames = {
      {{LocalSearch::kSbplx, "SBPLX"}, {LocalSearch::kBobyqa, "BOBYQA"}, {LocalSearch::kCobyla, "COBYLA"}}};
};

struct PoseSearchOptions {
  int cameras = 1;
  Aim aim = Aim::kLaunch;
  GlobalSearch global = GlobalSearch::kIsres;  // ISRES: measured best
  LocalSearch local = LocalSearch::kSbplx;
  Strategy strategy = Strategy::kJoint;
  int global_evaluations = 75;     // per global search
  int local_evaluations = 80;      // per local polish
  int starts = 1;                  // polishes from distinct basins of the global stage (and
                                   // random points), beside those from start_positions_m
  std::uint64_t seed = 0;
  Vec3 aim_point_m = Vec3::Zero();  // for aim = launch
  Vec3 view_center_m = Vec3(0, 1.5, 0.3);  // for aim = free: yaw, pitch are offsets from it
  SensorOptions sensor;
  // Per searched camera, in order (a network of mixed hardware): its sensor and the name its
  // cameras carry (what the objective's rig budget knows it by). Empty, or shorter than the
  // cameras: `sensor` and "plan" for the rest.
  std::vector<SensorOptions> sensors;
  std::vector<std::string> names;
  // And (aim = free) the point its yaw and pitch are offsets from; empty: view_center_m.
  std::vector<Vec3> view_centers_m;
  // Camera positions worth a local polish whatever the global stage finds (the planner gives
  // the line of the flight, behind the launch and beyond the catch: the views that see a whole
  // throw lie along it). Used for cameras in the search box; ignored on mounts.
  std::vector<Vec3> start_positions_m;
  // Of the polishes near the best, the search keeps the one that holds best within this,
  // judged by tolerance_objective (empty: the search's own). An objective that already holds
  // its views within the tolerance needs the nominal one here, or it counts the tolerance twice.
  PoseTolerance tolerance;
  const Objective* tolerance_objective = nullptr;
};

struct PlannedCamera {
  Vec3 position_m = Vec3::Zero();
  std::vector<double> parameters;  // the search's: position (or mount, s, t), aim offsets
  std::string mount;               // the planner.mounts name it is on; empty: the search box
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  Camera camera;
};

// One local polish of a search: where it started and what it reached.
struct PolishRecord {
  std::string from;  // "flight line", "global stage" or "random"
  std::vector<double> start;  // the search's parameters
  double total_error_mm = 0.0;  // the best feasible value it reached (infinity: none)
  int evaluations = 0;
  // Where it reached that, and its worst case within planner.pose_tolerance (NaN: not checked,
  // for polishes far from the best).
  std::vector<PlannedCamera> cameras;
  ObjectiveValue value;
  double worst_mm = NAN;
};

struct PoseSearchSummary {
  std::string termination;  // NLopt's result of the last stage, in words
  int evaluations = 0;
  double wall_s = 0.0;
  double total_error_mm = 0.0;
  ObjectiveValue value;
  std::vector<PlannedCamera> cameras;
  bool feasible = false;
  std::vector<std::pair<int, double>> convergence;  // (evaluation, best total so far)
  std::vector<PolishRecord> polishes;  // of the last search (greedy: of each camera's, then
                                       // the joint polish)
};

PoseSearchSummary SearchPoses(const Objective& objective,
                              const PlanningConstraints& constraints,
                              const PoseSearchOptions& options,
                              const std::vector<Camera>& fixed = {});

// The joint local polish of cameras already placed (their search parameters under `options`,
// which sensors, names and view centres are per camera): greedy's last stage, from any start.
// Never worse than the start, which it evaluates first.
PoseSearchSummary PolishPoses(const Objective& objective, const PlanningConstraints& constraints,
                              const PoseSearchOptions& options,
                              const std::vector<PlannedCamera>& start,
                              const std::vector<Camera>& fixed = {});

}  // namespace throwcam
