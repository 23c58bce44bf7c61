#include "planner/network.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/check.h"

namespace throwcam {

NetworkObjective::NetworkObjective(std::vector<std::unique_ptr<Objective>> lanes,
                                   std::vector<double> weights, LaneCombination combine)
    : lanes_(std::move(lanes)), weights_(std::move(weights)), combine_(combine) {
  THROWCAM_CHECK(!lanes_.empty() && weights_.size() == lanes_.size(), "lanes", lanes_.size(),
                 "weights", weights_.size());
}

std::vector<ObjectiveValue> NetworkObjective::Lanes(const std::vector<Camera>& cameras) const {
  std::vector<ObjectiveValue> out;
  for (const auto& lane : lanes_) {
    ObjectiveValue v = lane->Evaluate(cameras);
    // Per frame: lanes of different lengths compare, and a target reads as a frame's error.
    const double n = std::max(1, lane->frames());
    v.total_mm /= n;
    for (double& s : v.sub_mm) s /= n;
    out.push_back(v);
  }
  return out;
}

ObjectiveValue NetworkObjective::Combine(const std::vector<ObjectiveValue>& lanes) const {
  if (combine_ == LaneCombination::kWorst) {
    size_t worst = 0;
    for (size_t i = 1; i < lanes.size(); ++i) {
      if (lanes[i].total_mm > lanes[worst].total_mm) worst = i;
    }
    return lanes[worst];
  }
  ObjectiveValue out;
  double sum = 0.0;
  for (double w : weights_) sum += w;
  for (size_t i = 0; i < lanes.size(); ++i) {
    const double w = weights_[i] / sum;
    out.total_mm += w * lanes[i].total_mm;
    out.lost_frames += w * lanes[i].lost_frames;
    for (size_t s = 0; s < 4; ++s) {
      out.sub_mm[s] += w * lanes[i].sub_mm[s];
      out.sub_lost_frames[s] += w * lanes[i].sub_lost_frames[s];
    }
  }
  return out;
}

ObjectiveValue NetworkObjective::Evaluate(const std::vector<Camera>& cameras) const {
  // One lane: its own objective, to the last bit (the plan's search, for one lane).
  if (lanes_.size() == 1) return lanes_[0]->Evaluate(cameras);
  return Combine(Lanes(cameras));
}

ErrorBreakdown NetworkObjective::Breakdown(const std::vector<Camera>& cameras) const {
  const std::vector<ObjectiveValue> values = Lanes(cameras);
  size_t worst = 0;
  for (size_t i = 1; i < values.size(); ++i) {
    if (values[i].total_mm > values[worst].total_mm) worst = i;
  }
  return lanes_[worst]->Breakdown(cameras);
}

int NetworkObjective::frames() const {
  return lanes_.size() == 1 ? lanes_[0]->frames() : 1;  // several: Evaluate is per frame
}

std::vector<size_t> ParetoFront(const std::vector<NetworkPoint>& points) {
  std::vector<size_t> order(points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (points[a].price != points[b].price) return points[a].price < points[b].price;
    return points[a].error_mm < points[b].error_mm;
  });
  std::vector<size_t> front;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i : order) {
    if (points[i].error_mm < best) {
      front.push_back(i);
      best = points[i].error_mm;
    }
  }
  return front;
}

namespace {

class Search {
 public:
  Search(const NetworkObjective& objective, const PlanningConstraints& constraints,
         const HardwareCatalogue& catalogue, const NetworkSearchOptions& options,
         NetworkSearchResult& result)
      : objective_(objective),
        constraints_(constraints),
        catalogue_(catalogue),
        options_(options),
        result_(result) {}

  double Target(size_t lane) const {
    return lane < options_.lane_targets_mm.size() ? options_.lane_targets_mm[lane] : 0.0;
  }
  bool HasTarget() const {
    for (size_t l = 0; l < objective_.lane_count(); ++l) {
      if (Target(l) > 0 && std::isfinite(Target(l))) return true;
    }
    return false;
  }

  // What the greedy step lowers: each lane's error where it is above its target (the target
  // where it is met), so that a camera for a lane short of its target counts even when another
  // lane is the worst; with every target met, the combined error.
  double Shortfall(const NetworkPoint& p) const {
    double sum = 0.0;
    bool all_met = true;
    for (size_t l = 0; l < p.lane_mm.size(); ++l) {
      const double t = std::isfinite(Target(l)) ? Target(l) : 0.0;
      sum += std::max(p.lane_mm[l], t);
      all_met &= p.lane_mm[l] <= t;
    }
    return all_met ? p.error_mm : sum;
  }

  // The lane a new camera should look at: the one furthest over its target (or the worst).
  size_t NeediestLane(const NetworkPoint& p) const {
    size_t pick = 0;
    double most = -std::numeric_limits<double>::infinity();
    for (size_t l = 0; l < p.lane_mm.size(); ++l) {
      const double t = Target(l) > 0 && std::isfinite(Target(l)) ? Target(l) : 1.0;
      const double over = p.lane_mm[l] / t;
      if (over > most) {
        most = over;
        pick = l;
      }
    }
    return pick;
  }

  NetworkPoint Point(std::vector<int> chosen, std::vector<PlannedCamera> cameras,
                     std::vector<Vec3> centers, const std::string& how) {
    NetworkPoint p;
    p.options = std::move(chosen);
    p.cameras = std::move(cameras);
    p.view_centers_m = std::move(centers);
    p.how = how;
    std::vector<HardwareOption> bought;
    for (int o : p.options) bought.push_back(result_.options[static_cast<size_t>(o)]);
    p.price = NetworkPrice(catalogue_, bought);
    std::vector<Camera> all;
    for (const PlannedCamera& c : p.cameras) all.push_back(c.camera);
    const std::vector<ObjectiveValue> lanes = objective_.Lanes(all);
    p.error_mm = objective_.Combine(lanes).total_mm;
    p.meets_target = HasTarget();
    for (size_t l = 0; l < lanes.size(); ++l) {
      p.lane_mm.push_back(lanes[l].total_mm);
      p.lost_frames = std::max(p.lost_frames, lanes[l].lost_frames);
      if (Target(l) > 0 && std::isfinite(Target(l))) p.meets_target &= lanes[l].total_mm <= Target(l);
    }
    ++result_.evaluations;
    return p;
  }

  // One more camera of option `o` placed by the pose search, `fixed` held.
  std::optional<NetworkPoint> Add(const NetworkPoint& base, int o, size_t lane,
                                  const std::string& how, int skip = -1) {
    PoseSearchOptions pose = options_.pose;
    pose.cameras = 1;
    pose.strategy = Strategy::kJoint;
    // Holding the polishes within the mounting tolerance is for the networks placed at the end.
    pose.tolerance = PoseTolerance{};
    pose.tolerance.position_m = 0.0;
    pose.tolerance.angle_deg = 0.0;
    const HardwareOption& option = result_.options[static_cast<size_t>(o)];
    pose.sensors = {option.sensor};
    pose.names = {option.key};
    const Vec3 center =
        lane < options_.lane_centers_m.size() ? options_.lane_centers_m[lane] : pose.view_center_m;
    pose.view_centers_m = {center};
    if (lane < options_.lane_starts_m.size()) pose.start_positions_m = options_.lane_starts_m[lane];
    std::vector<Camera> fixed;
    std::vector<int> chosen;
    std::vector<PlannedCamera> cameras;
    std::vector<Vec3> centers;
    for (size_t i = 0; i < base.cameras.size(); ++i) {
      if (static_cast<int>(i) == skip) continue;
      fixed.push_back(base.cameras[i].camera);
      cameras.push_back(base.cameras[i]);
      chosen.push_back(base.options[i]);
      centers.push_back(base.view_centers_m[i]);
    }
    const PoseSearchSummary s = SearchPoses(objective_, constraints_, pose, fixed);
    result_.evaluations += s.evaluations;
    ++result_.searches;
    Report(how + " " + option.key);
    if (!s.feasible) return std::nullopt;
    cameras.push_back(s.cameras[0]);
    chosen.push_back(o);
    centers.push_back(center);
    NetworkPoint p = Point(std::move(chosen), std::move(cameras), std::move(centers), how);
    result_.visited.push_back(p);
    return p;
  }

  // A camera of option `o` at a pose (position, yaw, pitch) as the pose search would have
  // placed it, its parameters from `center`; empty where the constraints refuse it.
  std::optional<PlannedCamera> AtPose(int o, const Vec3& position, double yaw, double pitch,
                                      const Vec3& center) const {
    const HardwareOption& option = result_.options[static_cast<size_t>(o)];
    const PoseSearchOptions& pose = options_.pose;
    PlannedCamera p;
    p.position_m = position;
    p.camera.name = option.key;
    p.camera.intrinsics = Intrinsics::Ideal(option.sensor);
    p.parameters = {position.x(), position.y(), position.z()};
    if (pose.aim == Aim::kFree) {
      const Vec3 d = center - position;
      p.yaw_rad = yaw;
      p.pitch_rad = pitch;
      p.parameters.push_back(std::remainder(yaw - std::atan2(d.x(), d.y()), 2.0 * kPi));
      p.parameters.push_back(pitch - std::atan2(d.z(), std::hypot(d.x(), d.y())));
      p.camera.pose = CameraPose::FromYawPitch(position, yaw, pitch);
    } else {
      const Vec3 d = pose.aim_point_m - position;
      if (d.norm() < 1e-6) return std::nullopt;
      p.yaw_rad = std::atan2(d.x(), d.y());
      p.pitch_rad = std::atan2(d.z(), std::hypot(d.x(), d.y()));
      p.camera.pose = CameraPose::LookAt(position, pose.aim_point_m);
    }
    if (!constraints_.options().mounts.empty()) return std::nullopt;  // mounts: searched only
    if (constraints_.CheckPosition(position) != Feasibility::kOk) return std::nullopt;
    if (constraints_.Check(p.camera) != Feasibility::kOk) return std::nullopt;
    return p;
  }

  // Option `o` added at the best of `poses` (position, yaw, pitch), or toward the lane's centre
  // from its flight line's starts.
  std::optional<NetworkPoint> Screen(const NetworkPoint& base, int o, size_t lane,
                                     const std::vector<PlannedCamera>& poses) {
    const Vec3 center =
        lane < options_.lane_centers_m.size() ? options_.lane_centers_m[lane] : options_.pose.view_center_m;
    // The first and the latest few of the poses (the full searches' newest).
    constexpr size_t kScreenPoses = 8;
    std::vector<std::tuple<Vec3, double, double>> tries;
    for (size_t i = 0; i < poses.size(); ++i) {
      if (i > 0 && i + kScreenPoses < poses.size()) continue;
      tries.emplace_back(poses[i].position_m, poses[i].yaw_rad, poses[i].pitch_rad);
    }
    if (lane < options_.lane_starts_m.size()) {
      for (const Vec3& s : options_.lane_starts_m[lane]) {
        const Vec3 d = center - s;
        tries.emplace_back(s, std::atan2(d.x(), d.y()), std::atan2(d.z(), std::hypot(d.x(), d.y())));
      }
    }
    std::optional<NetworkPoint> best;
    const double spacing = constraints_.options().camera_spacing_m;
    for (const auto& [position, yaw, pitch] : tries) {
      bool apart = true;
      for (const PlannedCamera& c : base.cameras) apart &= (c.position_m - position).norm() >= spacing;
      if (!apart) continue;  // where a camera already is
      const std::optional<PlannedCamera> camera = AtPose(o, position, yaw, pitch, center);
      if (!camera) continue;
      std::vector<int> chosen = base.options;
      std::vector<PlannedCamera> cameras = base.cameras;
      std::vector<Vec3> centers = base.view_centers_m;
      chosen.push_back(o);
      cameras.push_back(*camera);
      centers.push_back(center);
      NetworkPoint p = Point(std::move(chosen), std::move(cameras), std::move(centers), "screen");
      if (!best || Shortfall(p) < Shortfall(*best)) best = std::move(p);
    }
    return best;
  }

  int Searched() const {
    const int n = static_cast<int>(result_.options.size());
    return options_.searched_per_step > 0 ? std::clamp(options_.searched_per_step, 1, std::max(1, n))
                                          : std::clamp(n / 6, 1, 4);
  }

  void Report(const std::string& what) const {
    if (options_.progress) options_.progress(result_.searches, planned_searches_, what);
  }

  void Run() {
    const int searched = Searched();
    // Two greedy passes' searches, then some for the swaps.
    planned_searches_ = 2 * searched * options_.max_cameras + 2 * searched;
    std::vector<PlannedCamera> found;  // every camera a full search placed: poses to screen at
    // By value for price (what a cheap network is made of), then by gain alone (the most
    // accurate, which meets a target the cheap path may not reach within max_cameras).
    Greedy(/*by_price=*/true, found);
    Greedy(/*by_price=*/false, found);
    Swaps(found);
  }

  // Cameras added one by one from none: each step screens every option within the budget at
  // the poses found so far, searches the best screened in full, and buys the one that lowers
  // the shortfall most per unit of price (by_price) or most.
  void Greedy(bool by_price, std::vector<PlannedCamera>& found) {
    const int n = static_cast<int>(result_.options.size());
    const int searched = Searched();
    NetworkPoint current = Point({}, {}, {}, "none");
    const auto rate_of = [&](const NetworkPoint& p) {
      const double gain = Shortfall(current) - Shortfall(p);
      return by_price ? gain / std::max(p.price - current.price, 1e-9) : gain;
    };
    for (int step = 0; step < options_.max_cameras; ++step) {
      const size_t lane = NeediestLane(current);
      std::vector<std::pair<double, int>> screened;
      for (int o = 0; o < n; ++o) {
        if (options_.budget &&
            NetworkPrice(catalogue_, Bought(current, o)) > *options_.budget + 1e-9) {
          continue;  // past the budget: not worth a look
        }
        std::optional<NetworkPoint> p = Screen(current, o, lane, found);
        const double rate = p ? rate_of(*p) : -std::numeric_limits<double>::infinity();
        if (p) result_.visited.push_back(std::move(*p));
        screened.emplace_back(rate, o);
      }
      std::stable_sort(screened.begin(), screened.end(),
                       [](const auto& a, const auto& b) { return a.first > b.first; });
      std::optional<NetworkPoint> pick;
      double best_rate = -std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < screened.size() && static_cast<int>(i) < searched; ++i) {
        const std::optional<NetworkPoint> p = Add(current, screened[i].second, lane, "add");
        if (!p) continue;
        found.push_back(p->cameras.back());
        const double rate = rate_of(*p);
        if (rate > best_rate) {
          best_rate = rate;
          pick = p;
        }
      }
      if (!pick || !(best_rate > 0)) break;  // nothing left to gain
      current = *pick;
      // In target mode, a network that meets the target is as far as the additions need go,
      // unless a budget asks for the most accurate within it.
      if (current.meets_target && !options_.budget) break;
    }
  }

  std::vector<HardwareOption> Bought(const NetworkPoint& p, int extra) const {
    std::vector<HardwareOption> out;
    for (int o : p.options) out.push_back(result_.options[static_cast<size_t>(o)]);
    if (extra >= 0) out.push_back(result_.options[static_cast<size_t>(extra)]);
    return out;
  }

  // From the cheapest network that meets the target: drop a camera, or move one to a cheaper
  // option (its pose searched again, the others held), while the target holds; first
  // improvement, cheapest option first.
  void Swaps(const std::vector<PlannedCamera>& found) {
    if (!HasTarget()) return;
    std::optional<size_t> best = CheapestMeeting();
    if (!best) return;
    NetworkPoint current = result_.visited[*best];
    int budget = 2 * Searched();
    std::vector<int> by_price(result_.options.size());
    for (size_t o = 0; o < by_price.size(); ++o) by_price[o] = static_cast<int>(o);
    std::stable_sort(by_price.begin(), by_price.end(), [&](int a, int b) {
      return result_.options[static_cast<size_t>(a)].price < result_.options[static_cast<size_t>(b)].price;
    });
    bool improved = true;
    while (improved) {
      improved = false;
      // Removals first: they cost no search.
      for (size_t i = 0; i < current.cameras.size() && current.cameras.size() > 1; ++i) {
        std::vector<int> chosen;
        std::vector<PlannedCamera> cameras;
        std::vector<Vec3> centers;
        for (size_t j = 0; j < current.cameras.size(); ++j) {
          if (j == i) continue;
          chosen.push_back(current.options[j]);
          cameras.push_back(current.cameras[j]);
          centers.push_back(current.view_centers_m[j]);
        }
        NetworkPoint p = Point(std::move(chosen), std::move(cameras), std::move(centers), "remove");
        result_.visited.push_back(p);
        if (p.meets_target) {
          current = p;
          improved = true;
          break;
        }
      }
      if (improved) continue;
      for (size_t i = 0; i < current.cameras.size() && !improved; ++i) {
        const double own = result_.options[static_cast<size_t>(current.options[i])].price;
        NetworkPoint without;
        for (size_t j = 0; j < current.cameras.size(); ++j) {
          if (j == i) continue;
          without.options.push_back(current.options[j]);
          without.cameras.push_back(current.cameras[j]);
          without.view_centers_m.push_back(current.view_centers_m[j]);
        }
        std::vector<PlannedCamera> poses = found;
        poses.insert(poses.begin(), current.cameras[i]);
        for (int o : by_price) {
          if (result_.options[static_cast<size_t>(o)].price >= own) break;
          // Screened at its own pose and those found, then (within the budget) searched.
          std::optional<NetworkPoint> p = Screen(without, o, NeediestLane(current), poses);
          if (p) result_.visited.push_back(*p);
          if (!(p && p->meets_target) && budget > 0) {
            --budget;
            p = Add(current, o, NeediestLane(current), "swap", static_cast<int>(i));
          }
          if (p && p->meets_target && p->price < current.price) {
            p->how = "swap";
            current = *p;
            improved = true;
            break;
          }
        }
      }
    }
  }

  // The options in order, each added by a full search toward the neediest lane, then the
  // joint polish (kept where it is better).
  NetworkPoint Place(const std::vector<int>& chosen) {
    NetworkPoint current = Point({}, {}, {}, "none");
    for (int o : chosen) {
      std::optional<NetworkPoint> p = Add(current, o, NeediestLane(current), "add");
      if (!p) return current;  // no feasible pose: the network so far
      current = std::move(*p);
    }
    if (current.cameras.empty()) return current;
    const PoseSearchSummary polish =
        PolishNetwork(objective_, constraints_, result_.options, current, options_.pose);
    result_.evaluations += polish.evaluations;
    if (polish.feasible && polish.total_error_mm < current.error_mm) {
      NetworkPoint p = Point(current.options, polish.cameras, current.view_centers_m, "polish");
      if (p.error_mm < current.error_mm) current = std::move(p);
    }
    return current;
  }

  // The options placed as the plan places k cameras (its greedy search, with the mounting
  // tolerance's preference, then the joint polish), toward the first lane.
  std::optional<NetworkPoint> PlaceAsPlan(const std::vector<int>& chosen) {
    PoseSearchOptions pose = options_.pose;
    if (!options_.lane_centers_m.empty()) pose.view_center_m = options_.lane_centers_m[0];
    if (!options_.lane_starts_m.empty()) pose.start_positions_m = options_.lane_starts_m[0];
    const PoseSearchSummary s = PlaceNetwork(objective_, constraints_, result_.options, chosen, pose);
    result_.evaluations += s.evaluations;
    if (!s.feasible || s.cameras.size() != chosen.size()) return std::nullopt;
    return Point(chosen, s.cameras, std::vector<Vec3>(chosen.size(), pose.view_center_m), "plan");
  }

  std::optional<size_t> CheapestMeeting() const {
    std::optional<size_t> best;
    for (size_t i = 0; i < result_.visited.size(); ++i) {
      const NetworkPoint& p = result_.visited[i];
      if (!p.meets_target) continue;
      if (!best || p.price < result_.visited[*best].price ||
          (p.price == result_.visited[*best].price && p.error_mm < result_.visited[*best].error_mm)) {
        best = i;
      }
    }
    return best;
  }

 private:
  const NetworkObjective& objective_;
  const PlanningConstraints& constraints_;
  const HardwareCatalogue& catalogue_;
  const NetworkSearchOptions& options_;
  NetworkSearchResult& result_;
  int planned_searches_ = 0;
};

}  // namespace

namespace {

// The result's front and picks from its visited networks.
void Conclude(NetworkSearchResult& result, const NetworkSearchOptions& search) {
  result.front = ParetoFront(result.visited);
  result.cheapest_meeting_target.reset();
  result.best_within_budget.reset();
  for (size_t i = 0; i < result.visited.size(); ++i) {
    const NetworkPoint& p = result.visited[i];
    if (p.meets_target) {
      const auto& best = result.cheapest_meeting_target;
      if (!best || p.price < result.visited[*best].price ||
          (p.price == result.visited[*best].price && p.error_mm < result.visited[*best].error_mm)) {
        result.cheapest_meeting_target = i;
      }
    }
    if (search.budget && p.price > *search.budget + 1e-9) continue;
    if (!result.best_within_budget || p.error_mm < result.visited[*result.best_within_budget].error_mm) {
      result.best_within_budget = i;
    }
  }
}

}  // namespace

NetworkSearchResult SearchNetworkExhaustively(const NetworkObjective& objective,
                                              const PlanningConstraints& constraints,
                                              const HardwareCatalogue& catalogue,
                                              std::vector<HardwareOption> options,
                                              const NetworkSearchOptions& search) {
  const auto start = std::chrono::steady_clock::now();
  NetworkSearchResult result;
  result.options = std::move(options);
  const int n = static_cast<int>(result.options.size());
  // Multisets as non-decreasing index lists, in order of size.
  std::vector<std::vector<int>> lists;
  std::vector<std::vector<int>> last = {{}};
  for (int k = 1; k <= search.max_cameras && n > 0; ++k) {
    std::vector<std::vector<int>> next;
    for (const std::vector<int>& l : last) {
      for (int o = l.empty() ? 0 : l.back(); o < n; ++o) {
        std::vector<int> m = l;
        m.push_back(o);
        next.push_back(m);
      }
    }
    lists.insert(lists.end(), next.begin(), next.end());
    last = std::move(next);
  }
  Search s(objective, constraints, catalogue, search, result);
  // Each list placed twice, the network search's way and the plan's; the better is its point.
  std::vector<std::optional<size_t>> point_of(lists.size());
  for (size_t i = 0; i < lists.size(); ++i) {
    const std::vector<int>& l = lists[i];
    std::optional<NetworkPoint> best;
    NetworkPoint p = s.Place(l);
    if (p.options.size() == l.size()) best = std::move(p);
    std::optional<NetworkPoint> q = s.PlaceAsPlan(l);
    if (q && (!best || q->error_mm < best->error_mm)) best = std::move(q);
    if (best) {
      best->how = "exhaustive";
      point_of[i] = result.visited.size();
      result.visited.push_back(std::move(*best));
    }
  }
  Conclude(result, search);
  // The lists that could be the answer (at most the cheapest meeting network's price) placed
  // again harder: in every other order of their cameras, and in their own with three times the
  // starts; the best placement of each is its point.
  if (result.cheapest_meeting_target) {
    const double ceiling = result.visited[*result.cheapest_meeting_target].price;
    NetworkSearchOptions harder = search;
    harder.pose.starts = 3 * std::max(1, search.pose.starts);
    Search h(objective, constraints, catalogue, harder, result);
    for (size_t i = 0; i < lists.size(); ++i) {
      const std::vector<int>& l = lists[i];
      std::vector<HardwareOption> bought;
      for (int o : l) bought.push_back(result.options[static_cast<size_t>(o)]);
      if (NetworkPrice(catalogue, bought) > ceiling + 1e-9) continue;
      std::vector<NetworkPoint> tries;
      std::vector<int> order = l;
      while (std::next_permutation(order.begin(), order.end())) tries.push_back(s.Place(order));
      tries.push_back(h.Place(l));
      for (NetworkPoint& p : tries) {
        if (p.options.size() != l.size()) continue;
        if (point_of[i] && !(p.error_mm < result.visited[*point_of[i]].error_mm)) continue;
        p.how = "exhaustive";
        if (point_of[i]) {
          result.visited[*point_of[i]] = std::move(p);
        } else {
          point_of[i] = result.visited.size();
          result.visited.push_back(std::move(p));
        }
      }
    }
    Conclude(result, search);
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

NetworkSearchResult SearchNetwork(const NetworkObjective& objective,
                                  const PlanningConstraints& constraints,
                                  const HardwareCatalogue& catalogue,
                                  std::vector<HardwareOption> options,
                                  const NetworkSearchOptions& search) {
  const auto start = std::chrono::steady_clock::now();
  NetworkSearchResult result;
  result.options = std::move(options);
  Search s(objective, constraints, catalogue, search, result);
  if (!result.options.empty()) s.Run();
  Conclude(result, search);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

NetworkPoint PlaceOptions(const NetworkObjective& objective, const PlanningConstraints& constraints,
                          const HardwareCatalogue& catalogue,
                          const std::vector<HardwareOption>& options,
                          const std::vector<int>& chosen, const NetworkSearchOptions& search,
                          int* evaluations) {
  NetworkSearchResult result;
  result.options = options;
  Search s(objective, constraints, catalogue, search, result);
  NetworkPoint current = s.Place(chosen);
  if (evaluations) *evaluations = result.evaluations;
  return current;
}

PoseSearchSummary PlaceNetwork(const Objective& objective, const PlanningConstraints& constraints,
                               const std::vector<HardwareOption>& options,
                               const std::vector<int>& chosen, PoseSearchOptions pose) {
  THROWCAM_CHECK(!chosen.empty(), "a network of no cameras");
  pose.cameras = static_cast<int>(chosen.size());
  pose.strategy = chosen.size() > 1 ? Strategy::kGreedy : Strategy::kJoint;
  SetNetworkCameras(options, chosen, {}, pose);
  return SearchPoses(objective, constraints, pose);
}

void SetNetworkCameras(const std::vector<HardwareOption>& options, const std::vector<int>& chosen,
                       const std::vector<Vec3>& view_centers_m, PoseSearchOptions& pose) {
  pose.sensors.clear();
  pose.names.clear();
  for (int o : chosen) {
    pose.sensors.push_back(options[static_cast<size_t>(o)].sensor);
    pose.names.push_back(options[static_cast<size_t>(o)].key);
  }
  pose.view_centers_m = view_centers_m;
}

PoseSearchSummary PolishNetwork(const Objective& objective, const PlanningConstraints& constraints,
                                const std::vector<HardwareOption>& options,
                                const NetworkPoint& point, PoseSearchOptions pose) {
  SetNetworkCameras(options, point.options, point.view_centers_m, pose);
  pose.cameras = static_cast<int>(point.options.size());
  return PolishPoses(objective, constraints, pose, point.cameras);
}

}  // namespace throwcam
