// The network workflow: which cameras to buy, how many and where, for every lane of a plant.
// The study's lanes become one objective (planner/network.h) over cameras of the catalogue's
// options, priced; the search visits networks of cost against error; the cheapest that meets
// the target (or the most accurate within the budget) and a spread of the front are placed
// again with a joint polish and validated lane by lane through the image pipeline.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/network.h"
#include "studies/study.h"
#include "workflows/plan.h"
#include "workflows/progress.h"
#include "workflows/scene_view.h"

namespace throwcam {

// The study's lanes, or its own launch as the one lane "lane".
std::vector<Lane> LanesOf(const Study& study);
// LaneStudy (studies/study.h): the study as one lane sees it.

struct NetworkPlanOptions {
  std::optional<double> target_mm;  // empty: the study's network.target_mm (and lanes' own)
  std::optional<double> budget;     // empty: the study's network.budget
  int max_cameras = -1;             // -1: the study's network.max_cameras
  int validate_points = -1;         // -1: the study's network.validate_points
  int validate_throws = 10;         // per lane and point; 0: no validation
  int validate_rigs = -1;
  int global_evaluations = 75;
  int local_evaluations = 80;
  int starts = 1;
  int threads = 2;
  // Instead of the greedy search: every multiset of options up to max_cameras (a reference for
  // small catalogues), or the one network of these options (body+lens keys, in order).
  bool exhaustive = false;
  std::vector<std::string> hardware;
  // Plan for these of the study's lanes only (empty: all): a lane's own cheapest network.
  std::vector<std::string> lanes;
  ProgressFn progress;
};

struct LaneCheck {
  std::string lane;
  int frames = 0;  // the lane's capture.frames: its errors per frame are the totals over these
  PlanValidation validation;
  bool validated = true;
};

// A network placed again with the joint polish, as a study's cameras (N1, N2, ...), and how it
// held on each lane.
struct PlacedNetwork {
  NetworkPoint point;  // its price, options and poses after the polish; error_mm the polished
  std::vector<CameraSpec> cameras;
  std::vector<std::string> option_keys;  // per camera
  // Per camera, the lanes it serves: those of whose nominal frames it sees at least a quarter.
  std::vector<std::vector<std::string>> serves;
  std::vector<LaneCheck> lanes;
  bool validated = true;  // every lane validated (or no validation)
  std::string role;       // "target", "budget" or "front"
};

struct NetworkPlan {
  HardwareCatalogue catalogue;  // prices as the study set them
  std::vector<Lane> lanes;
  std::vector<double> lane_targets_mm;  // infinity: none
  NetworkSearchResult search;
  std::vector<std::pair<std::string, std::string>> refused;  // option, why
  std::vector<PlacedNetwork> placed;  // the chosen first (if any), then the front's spread
  std::optional<size_t> chosen;       // into placed
  Aim aim = Aim::kFree;
  // Why no network was chosen (the target unmet by every network visited, nothing within the
  // budget); empty when one was, or none was asked for.
  std::string unmet;
};

// InputError at network.catalogue when the study has none or no catalogue option fits it (or
// a given hardware key is not one of the options). A
// target no network meets, or a budget none keeps, is a result (NetworkPlan::unmet) with the
// front as it stands.
NetworkPlan PlanNetwork(const Study& study, const NetworkPlanOptions& options);

// The study with its cameras the network's and each one's hardware in the rig's tolerances: what
// observe, validation and export take.
Study NetworkStudy(const Study& study, const NetworkPlan& plan, const PlacedNetwork& network);

// Every placed network as one of the 3-D page's alternatives, the chosen first (its cameras
// N1, N2, ... as in network.yaml; the others' F2-N1, F2-N2, ... by their place in
// plan.placed), each named by its role, price and error; and the study with each of their
// cameras' hardware in the rig's tolerances, for the page's error budgets.
Study NetworkViewStudy(const Study& study, const NetworkPlan& plan,
                       std::vector<SceneNetwork>* networks);

}  // namespace throwcam
