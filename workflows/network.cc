#include "workflows/network.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <iomanip>
#include <sstream>

#include "dynamics/lane_frame.h"
#include "imaging/sphere_projection.h"
#include "workflows/observed_camera.h"
#include "workflows/planning.h"

namespace throwcam {

std::vector<Lane> LanesOf(const Study& study) {
  if (!study.network.lanes.empty()) return study.network.lanes;
  Lane lane;
  lane.name = "lane";
  return {lane};
}

namespace {

constexpr double kServesShare = 0.25;

// The rig's tolerances of each option's cameras, by the option's key.
RigBudget OptionsBudget(const Study& study, const HardwareCatalogue& catalogue,
                        const std::vector<HardwareOption>& options) {
  const double fps = study.capture.fps;
  RigBudget budget;
  budget.fallback = ToleranceOf(study.rig, "", fps);
  budget.radius_sigma_m = study.rig.object.radius_sigma_m;
  budget.out_of_roundness_m = study.rig.object.out_of_roundness_m;
  for (const HardwareOption& o : options) {
    RigOptions rig = study.rig;
    if (auto over = OptionOverride(catalogue, o, rig, o.key)) rig.cameras.push_back(*over);
    budget.cameras.push_back(ToleranceOf(rig, o.key, fps));
    budget.names.push_back(o.key);
  }
  return budget;
}

std::unique_ptr<NetworkObjective> MakeNetworkObjective(const Study& study,
                                                       const std::vector<Lane>& lanes,
                                                       const RigBudget& budget,
                                                       const std::vector<HardwareOption>& options) {
  std::vector<std::pair<std::string, double>> noise;
  for (const HardwareOption& o : options) noise.emplace_back(o.key, o.noise_dn);
  std::vector<std::unique_ptr<Objective>> objectives;
  std::vector<double> weights;
  for (const Lane& lane : lanes) {
    const Study s = LaneStudy(study, lane);
    std::vector<Trajectory> throws;
    for (Trajectory& t : ObjectiveThrows(s)) throws.push_back(InPlant(lane.frame, std::move(t)));
    auto objective = std::make_unique<TrajectoryObjective>(
        std::move(throws), s.object.radius_m, PlanningNoise(s), s.planner.lost_frame_penalty_mm,
        StudyScene(s));
    if (s.planner.plan_for_spread) {
      std::vector<Trajectory> spread;
      for (Trajectory& t : LaunchSpread(s)) spread.push_back(InPlant(lane.frame, std::move(t)));
      objective->SetSpread(std::move(spread));
    }
    objective->SetBudget(budget);
    objective->SetCameraNoise(noise);
    objectives.push_back(std::move(objective));
    weights.push_back(lane.weight);
  }
  return std::make_unique<NetworkObjective>(std::move(objectives), std::move(weights),
                                            study.network.combine);
}

std::string RefusedList(const std::vector<std::pair<std::string, std::string>>& refused) {
  std::ostringstream out;
  for (size_t i = 0; i < refused.size() && i < 6; ++i) {
    out << (i ? "; " : "") << refused[i].first << ": " << refused[i].second;
  }
  if (refused.size() > 6) out << "; and " << refused.size() - 6 << " more";
  return out.str();
}

// Up to `count` points of the front spread over it, among those that lose no frame: the
// cheapest, the most accurate and between them evenly in price.
std::vector<size_t> FrontSpread(const NetworkSearchResult& search, int count) {
  std::vector<size_t> feasible;
  for (size_t i : search.front) {
    if (search.visited[i].lost_frames < 0.01) feasible.push_back(i);
  }
  if (count <= 0 || feasible.empty()) return {};
  if (static_cast<int>(feasible.size()) <= count) return feasible;
  std::vector<size_t> out;
  for (int k = 0; k < count; ++k) {
    const size_t at = static_cast<size_t>(
        std::lround(static_cast<double>(k) * static_cast<double>(feasible.size() - 1) / std::max(1, count - 1)));
    if (out.empty() || out.back() != feasible[at]) out.push_back(feasible[at]);
  }
  return out;
}

}  // namespace

NetworkPlan PlanNetwork(const Study& study, const NetworkPlanOptions& options) {
  if (!study.catalogue) {
    throw InputError(study.Where("network.catalogue"),
                     "the study names no hardware catalogue: give 'network.catalogue' (throwcam "
                     "ships data/hardware/catalogue.yaml)");
  }
  NetworkPlan plan;
  plan.catalogue = *study.catalogue;
  plan.lanes = LanesOf(study);
  if (!options.lanes.empty()) {
    std::vector<Lane> kept;
    for (const std::string& name : options.lanes) {
      bool found = false;
      for (const Lane& lane : plan.lanes) {
        if (lane.name == name) {
          kept.push_back(lane);
          found = true;
        }
      }
      if (!found) {
        throw InputError(study.Where("network.lanes"), "the study has no lane " + Quote(name));
      }
    }
    plan.lanes = std::move(kept);
  }
  const double fps = study.capture.fps;
  std::vector<HardwareOption> hardware =
      HardwareOptions(plan.catalogue, fps, study.sensor.noise_sigma_dn, &plan.refused);
  if (hardware.empty()) {
    throw InputError(study.Where("network.catalogue"),
                     "no body and lens of the catalogue makes a camera for this study (" +
                         RefusedList(plan.refused) + ")");
  }
  const std::optional<double> target = options.target_mm ? options.target_mm : study.network.target_mm;
  const std::optional<double> budget = options.budget ? options.budget : study.network.budget;
  for (const Lane& lane : plan.lanes) {
    const std::optional<double> t = lane.target_mm ? lane.target_mm : target;
    plan.lane_targets_mm.push_back(t.value_or(std::numeric_limits<double>::infinity()));
  }

  const RigBudget rig_budget = OptionsBudget(study, plan.catalogue, hardware);
  const std::unique_ptr<NetworkObjective> objective =
      MakeNetworkObjective(study, plan.lanes, rig_budget, hardware);
  const std::unique_ptr<NetworkObjective> nominal =
      MakeNetworkObjective(AtNominalMounting(study), plan.lanes, rig_budget, hardware);
  std::vector<Trajectory> flights;
  NetworkSearchOptions search;
  search.max_cameras = options.max_cameras > 0 ? options.max_cameras : study.network.max_cameras;
  search.budget = budget;
  search.lane_targets_mm = plan.lane_targets_mm;
  for (const Lane& lane : plan.lanes) {
    const Study s = LaneStudy(study, lane);
    const Trajectory path = InPlant(lane.frame, NominalFlight(s, 1));
    search.lane_centers_m.push_back(path.position_m[path.position_m.size() / 2]);
    search.lane_starts_m.push_back(FlightLineStarts(path));
    flights.push_back(InPlant(lane.frame, NominalFlight(s, 10)));
  }
  const PlanningConstraints constraints(study.planner, flights, study.object.radius_m, study.world);
  // A study without lanes (its own launch the one lane): the plan's search, aimed as the study
  // says. With lanes (all, or one of them alone): free aim, each camera toward the lane it was
  // placed for, so that a lane alone is planned as it is among the others.
  const bool one_lane = study.network.lanes.empty();
  plan.aim = one_lane ? study.planner.aim : Aim::kFree;
  PoseSearchOptions& pose = search.pose;
  pose.aim = plan.aim;
  pose.global_evaluations = options.global_evaluations;
  pose.local_evaluations = options.local_evaluations;
  pose.starts = options.starts;
  pose.seed = static_cast<std::uint64_t>(study.seed);
  pose.aim_point_m = LaneStudy(study, plan.lanes[0]).launch.nominal.position_m;
  pose.view_center_m = search.lane_centers_m[0];
  pose.start_positions_m = search.lane_starts_m[0];
  pose.sensor = study.sensor;
  pose.tolerance = study.planner.pose_tolerance;
  pose.tolerance_objective = nominal.get();
  if (options.progress) {
    search.progress = [&](int done, int total, const std::string&) {
      options.progress({"network search", done, std::max(done, total)});
    };
  }
  if (!options.hardware.empty()) {
    std::vector<int> chosen;
    for (const std::string& key : options.hardware) {
      int found = -1;
      for (size_t o = 0; o < hardware.size(); ++o) {
        if (hardware[o].key == key) found = static_cast<int>(o);
      }
      if (found < 0) {
        std::string known;
        for (const HardwareOption& o : hardware) known += (known.empty() ? "" : ", ") + o.key;
        throw InputError(study.Where("network.catalogue"),
                         Quote(key) + " is not a camera of the catalogue for this study (body+lens; " +
                             "its cameras: " + known + ")");
      }
      chosen.push_back(found);
    }
    plan.search.options = hardware;
    const auto start = std::chrono::steady_clock::now();
    plan.search.visited.push_back(PlaceOptions(*objective, constraints, plan.catalogue, hardware,
                                               chosen, search, &plan.search.evaluations));
    plan.search.searches = static_cast<int>(chosen.size());
    plan.search.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    plan.search.visited.back().how = "given";
    plan.search.front = ParetoFront(plan.search.visited);
    if (plan.search.visited.back().meets_target) plan.search.cheapest_meeting_target = 0;
    plan.search.best_within_budget = 0;
  } else if (options.exhaustive) {
    plan.search = SearchNetworkExhaustively(*objective, constraints, plan.catalogue, hardware, search);
  } else {
    plan.search = SearchNetwork(*objective, constraints, plan.catalogue, hardware, search);
  }

  // The network asked for, then a spread of the front.
  std::vector<std::pair<size_t, std::string>> picks;
  if (!options.hardware.empty()) {
    picks.emplace_back(0, "given");
  } else if (target) {
    if (!plan.search.cheapest_meeting_target) {
      double best = std::numeric_limits<double>::infinity();
      for (const NetworkPoint& p : plan.search.visited) best = std::min(best, p.error_mm);
      std::ostringstream why;
      why << "no network of at most " << search.max_cameras << " cameras from the catalogue "
          << "meets the target of " << *target << " mm per frame on every lane (the best "
          << "reached " << best << " mm): raise network.max_cameras or the target";
      plan.unmet = why.str();
    } else {
      picks.emplace_back(*plan.search.cheapest_meeting_target, "target");
    }
  } else if (budget) {
    if (!plan.search.best_within_budget) {
      plan.unmet = "no network of the catalogue costs at most the budget";
    } else {
      picks.emplace_back(*plan.search.best_within_budget, "budget");
    }
  }
  const int points = options.validate_points >= 0 ? options.validate_points
                                                  : study.network.validate_points;
  for (size_t i : FrontSpread(plan.search, points)) {
    bool have = false;
    for (const auto& [j, role] : picks) have |= j == i;
    if (!have) picks.emplace_back(i, "front");
  }

  // Each lane's nominal flight at the frames, in the plant: what a camera serves is judged on.
  std::vector<Trajectory> lane_paths;
  for (const Lane& lane : plan.lanes) {
    lane_paths.push_back(InPlant(lane.frame, NominalFlight(LaneStudy(study, lane), 1)));
  }
  int next_throw = study.planner.objective_throws;
  for (const auto& [index, role] : picks) {
    const NetworkPoint& visited = plan.search.visited[index];
    PlacedNetwork placed;
    placed.role = role;
    placed.point = visited;
    const PoseSearchSummary s =
        one_lane ? PlaceNetwork(*objective, constraints, hardware, visited.options, pose)
                 : PolishNetwork(*objective, constraints, hardware, visited, pose);
    if (s.feasible) {
      std::vector<Camera> cameras;
      for (const PlannedCamera& c : s.cameras) cameras.push_back(c.camera);
      const std::vector<ObjectiveValue> lanes = objective->Lanes(cameras);
      const double error = objective->Combine(lanes).total_mm;
      // The polished network, unless a lane loses what the visited one met.
      bool holds = true;
      for (size_t l = 0; l < lanes.size(); ++l) {
        holds &= !(visited.lane_mm[l] <= plan.lane_targets_mm[l]) ||
                 lanes[l].total_mm <= plan.lane_targets_mm[l];
      }
      if (holds && error <= visited.error_mm * 1.0000001) {
        placed.point.cameras = s.cameras;
        placed.point.error_mm = error;
        placed.point.lane_mm.clear();
        placed.point.lost_frames = 0;
        placed.point.meets_target = target.has_value();
        for (size_t l = 0; l < lanes.size(); ++l) {
          placed.point.lane_mm.push_back(lanes[l].total_mm);
          placed.point.lost_frames = std::max(placed.point.lost_frames, lanes[l].lost_frames);
          placed.point.meets_target &= lanes[l].total_mm <= plan.lane_targets_mm[l];
        }
      }
    }
    for (size_t i = 0; i < placed.point.cameras.size(); ++i) {
      const PlannedCamera& p = placed.point.cameras[i];
      CameraSpec spec;
      spec.name = "N" + std::to_string(i + 1);
      spec.position_m = p.position_m;
      spec.yaw_deg = RadToDeg(p.yaw_rad);
      spec.pitch_deg = RadToDeg(p.pitch_rad);
      spec.sensor = hardware[static_cast<size_t>(placed.point.options[i])].sensor;
      placed.cameras.push_back(spec);
      placed.option_keys.push_back(hardware[static_cast<size_t>(placed.point.options[i])].key);
      std::vector<std::string> serves;
      for (size_t l = 0; l < plan.lanes.size(); ++l) {
        int seen = 0;
        const Trajectory& path = lane_paths[l];
        for (const Vec3& x : path.position_m) {
          seen += ProjectSphere(p.camera, x, study.object.radius_m).visibility == Visibility::kInImage;
        }
        if (seen >= kServesShare * path.frames()) serves.push_back(plan.lanes[l].name);
      }
      placed.serves.push_back(serves);
    }
    plan.placed.push_back(std::move(placed));
  }
  if (!plan.placed.empty() && plan.placed[0].role != "front") plan.chosen = 0;
  // Placed again, a front network may meet the target for less than the one chosen among the
  // visited: the cheapest placed network that meets it is the target's.
  if (target && plan.chosen && plan.placed[*plan.chosen].role == "target") {
    size_t best = *plan.chosen;
    for (size_t i = 0; i < plan.placed.size(); ++i) {
      const NetworkPoint& p = plan.placed[i].point;
      const NetworkPoint& b = plan.placed[best].point;
      if (p.meets_target && p.lost_frames < 0.01 &&
          (p.price < b.price - 1e-9 || (p.price <= b.price + 1e-9 && p.error_mm < b.error_mm))) {
        best = i;
      }
    }
    if (best != *plan.chosen) {
      plan.placed[*plan.chosen].role = "front";
      plan.placed[best].role = "target";
      plan.chosen = best;
    }
  }

  // Each placed network through the image pipeline, lane by lane, on fresh throws.
  if (options.validate_throws > 0) {
    for (PlacedNetwork& placed : plan.placed) {
      const Study network = NetworkStudy(study, plan, placed);
      for (const Lane& lane : plan.lanes) {
        const Study s = LaneStudy(network, lane);
        LaneCheck check;
        check.lane = lane.name;
        check.frames = s.capture.frames;
        check.validation = ValidateCameras(s, placed.cameras, next_throw, options.validate_throws,
                                           options.threads, options.progress, options.validate_rigs,
                                           lane.frame);
        // Trajectory error is what the lanes are planned for.
        check.validation.objective = PlanObjective::kTrajectory;
        check.validated = Validates(check.validation);
        placed.validated &= check.validated;
        placed.lanes.push_back(check);
      }
      next_throw += options.validate_throws;
    }
  }
  return plan;
}

namespace {

// The rig's tolerances of the camera `name`, of catalogue option `key`, added to `out`'s rig.
void AddOptionTolerance(const Study& study, const NetworkPlan& plan, const std::string& key,
                        const std::string& name, Study& out) {
  for (const HardwareOption& o : plan.search.options) {
    if (o.key != key) continue;
    if (auto over = OptionOverride(plan.catalogue, o, study.rig, name)) out.rig.cameras.push_back(*over);
  }
}

}  // namespace

Study NetworkStudy(const Study& study, const NetworkPlan& plan, const PlacedNetwork& network) {
  Study out = study;
  out.cameras = network.cameras;
  for (size_t i = 0; i < network.cameras.size(); ++i) {
    AddOptionTolerance(study, plan, network.option_keys[i], network.cameras[i].name, out);
  }
  return out;
}

Study NetworkViewStudy(const Study& study, const NetworkPlan& plan,
                       std::vector<SceneNetwork>* networks) {
  Study out = study;
  out.cameras.clear();  // a network replaces the study's cameras (as NetworkStudy does)
  std::vector<size_t> order;
  if (plan.chosen) order.push_back(*plan.chosen);
  for (size_t i = 0; i < plan.placed.size(); ++i) {
    if (!plan.chosen || i != *plan.chosen) order.push_back(i);
  }
  networks->clear();
  for (size_t i : order) {
    const PlacedNetwork& n = plan.placed[i];
    const std::string prefix = plan.chosen && i == *plan.chosen ? "" : "F" + std::to_string(i + 1) + "-";
    SceneNetwork view;
    std::ostringstream name;
    name << n.role << " " << std::llround(n.point.price) << " " << plan.catalogue.currency << ", "
         << std::fixed << std::setprecision(3) << n.point.error_mm << " mm";
    if (!n.lanes.empty()) name << (n.validated ? ", validated" : ", not validated");
    view.name = name.str();
    for (size_t c = 0; c < n.cameras.size(); ++c) {
      CameraSpec spec = n.cameras[c];
      spec.name = prefix + spec.name;
      AddOptionTolerance(study, plan, n.option_keys[c], spec.name, out);
      view.cameras.push_back(spec);
    }
    networks->push_back(std::move(view));
  }
  return out;
}

}  // namespace throwcam
