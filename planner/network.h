// Planning a whole camera network: several throwing lanes in one plant sharing cameras, each
// camera a body and a lens from a hardware catalogue (hardware.h), the network priced. The
// search is greedy addition over catalogue options x poses, twice (by gain per price, and by
// gain): each step screens every option at the poses found so far and places the best few by
// the pose search with the cameras so far fixed; then removals and swaps toward cheaper options
// that keep the target. Every network it visits is a point of cost against error, and the
// front is what no other point beats on both.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "planner/hardware.h"
#include "planner/network_options.h"
#include "planner/objective.h"
#include "planner/pose_search.h"

namespace throwcam {

// The lanes' objectives combined: each lane's total trajectory error (Eq. 3.2, lost frames
// penalised) per frame of the lane (its total over its frames() frames), then the worst lane's
// or their weighted mean. Evaluate (what the pose search minimises) is that, except for one
// lane: its own objective's total, to the last bit (Lanes and Combine stay per frame).
class NetworkObjective : public Objective {
 public:
  NetworkObjective(std::vector<std::unique_ptr<Objective>> lanes, std::vector<double> weights,
                   LaneCombination combine);
  ObjectiveValue Evaluate(const std::vector<Camera>& cameras) const override;
  // Each lane's value.
  std::vector<ObjectiveValue> Lanes(const std::vector<Camera>& cameras) const;
  // The worst lane's budget (worst) or the first lane's.
  ErrorBreakdown Breakdown(const std::vector<Camera>& cameras) const override;
  const std::vector<Trajectory>& throws() const override { return lanes_.front()->throws(); }
  int frames() const override;
  const Objective& lane(size_t i) const { return *lanes_[i]; }
  size_t lane_count() const { return lanes_.size(); }
  ObjectiveValue Combine(const std::vector<ObjectiveValue>& lanes) const;

 private:
  std::vector<std::unique_ptr<Objective>> lanes_;
  std::vector<double> weights_;
  LaneCombination combine_;
};

// One network the search visited.
struct NetworkPoint {
  std::vector<int> options;  // each camera's hardware option, in placement order
  std::vector<PlannedCamera> cameras;
  std::vector<Vec3> view_centers_m;  // each camera's aim offsets are from (aim = free)
  double price = 0.0;
  double error_mm = 0.0;            // the combined objective: per frame
  double lost_frames = 0.0;         // the most of any lane's, expected per throw
  std::vector<double> lane_mm;      // each lane's total per frame
  bool meets_target = false;        // every lane at or under its target
  std::string how;                  // "add", "swap", "remove", "polish"
};

struct NetworkSearchOptions {
  int max_cameras = 6;
  PoseSearchOptions pose;  // aim, budgets, seed (sensors and names are set per option)
  // Per lane: its view centre (the middle of its nominal flight) and the starts on its line.
  std::vector<Vec3> lane_centers_m;
  std::vector<std::vector<Vec3>> lane_starts_m;
  std::vector<double> lane_targets_mm;  // empty or infinite: no target
  // Each greedy step screens every option at the poses found so far (a few evaluations each)
  // and searches the poses of this many of the best screened in full (0: a third of the
  // options, 1 to 4).
  int searched_per_step = 0;
  std::optional<double> budget;
  // Called after each pose search: searches done, an estimate of the total, what it did.
  std::function<void(int, int, const std::string&)> progress;
};

struct NetworkSearchResult {
  std::vector<HardwareOption> options;
  std::vector<NetworkPoint> visited;  // every network evaluated, in order
  std::vector<size_t> front;          // indices into visited: cheapest first, none dominated
  std::optional<size_t> cheapest_meeting_target;
  std::optional<size_t> best_within_budget;
  int evaluations = 0;
  int searches = 0;
  double wall_s = 0.0;
};

// The points no other beats in both price and error (ties: the earlier), cheapest first.
std::vector<size_t> ParetoFront(const std::vector<NetworkPoint>& points);

NetworkSearchResult SearchNetwork(const NetworkObjective& objective,
                                  const PlanningConstraints& constraints,
                                  const HardwareCatalogue& catalogue,
                                  std::vector<HardwareOption> options,
                                  const NetworkSearchOptions& search);

// Every multiset of at most search.max_cameras options, each placed twice (by PlaceOptions in
// option order, and as the plan places k cameras: PlaceNetwork) and the better kept: the
// reference the greedy search is measured against on small catalogues. Its evaluations grow as
// the multisets do: (options + cameras choose cameras).
NetworkSearchResult SearchNetworkExhaustively(const NetworkObjective& objective,
                                              const PlanningConstraints& constraints,
                                              const HardwareCatalogue& catalogue,
                                              std::vector<HardwareOption> options,
                                              const NetworkSearchOptions& search);

// A given list of options placed as the search places its additions, one by one in order (each
// toward the lane then furthest over its target), then polished jointly: the network of that
// hardware, for comparing with the search's own (and for an exhaustive search over lists).
NetworkPoint PlaceOptions(const NetworkObjective& objective, const PlanningConstraints& constraints,
                          const HardwareCatalogue& catalogue,
                          const std::vector<HardwareOption>& options,
                          const std::vector<int>& chosen, const NetworkSearchOptions& search,
                          int* evaluations = nullptr);

// The greedy pose search of a fixed list of options (in order), with a joint polish: the same
// as the plan's search for k cameras of one sensor.
PoseSearchSummary PlaceNetwork(const Objective& objective, const PlanningConstraints& constraints,
                               const std::vector<HardwareOption>& options,
                               const std::vector<int>& chosen, PoseSearchOptions pose);
// The joint polish of a visited network's cameras from where the search put them.
PoseSearchSummary PolishNetwork(const Objective& objective, const PlanningConstraints& constraints,
                                const std::vector<HardwareOption>& options,
                                const NetworkPoint& point, PoseSearchOptions pose);
// The options, names and view centres of a network's cameras in a pose search's options.
void SetNetworkCameras(const std::vector<HardwareOption>& options, const std::vector<int>& chosen,
                       const std::vector<Vec3>& view_centers_m, PoseSearchOptions& pose);

}  // namespace throwcam
