#include "planner/pose_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>

#include "core/check.h"
#include "core/random.h"
#include "planner/mounting_tolerance.h"

namespace throwcam {
namespace {

// A freely aimed camera turns this far from the direction to the middle of the flight: well
// past the half field of view of any lens the planner would choose, so nothing worth seeing
// is out of reach, while the search does not spend itself on views of the floor.
constexpr double kFreeYawRad = 75.0 * kPi / 180.0;
constexpr double kFreePitchRad = 60.0 * kPi / 180.0;

// Yaw (from +Y toward +X) and pitch (above the X-Y plane) of a direction.
double YawOf(const Vec3& d) { return std::atan2(d.x(), d.y()); }
double PitchOf(const Vec3& d) { return std::atan2(d.z(), std::hypot(d.x(), d.y())); }

nlopt::algorithm GlobalAlgorithm(GlobalSearch search) {
  switch (search) {
    case GlobalSearch::kDirectL:
      return nlopt::GN_DIRECT_L;
    case GlobalSearch::kCrs2:
      return nlopt::GN_CRS2_LM;
    case GlobalSearch::kMlsl:
      return nlopt::G_MLSL_LDS;
    case GlobalSearch::kIsres:
      break;
  }
  return nlopt::GN_ISRES;
}

nlopt::algorithm LocalAlgorithm(LocalSearch search) {
  switch (search) {
    case LocalSearch::kBobyqa:
      return nlopt::LN_BOBYQA;
    case LocalSearch::kCobyla:
      return nlopt::LN_COBYLA;
    case LocalSearch::kSbplx:
      break;
  }
  return nlopt::LN_SBPLX;
}

const char* ResultText(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stop value reached";
    case nlopt::FTOL_REACHED:
      return "converged (objective tolerance)";
    case nlopt::XTOL_REACHED:
      return "converged (pose tolerance)";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation budget used";
    case nlopt::MAXTIME_REACHED:
      return "time budget used";
    default:
      return "stopped";
  }
}

// The search over the poses of `count` cameras added to `fixed`.
class Problem {
 public:
  Problem(const Objective& objective, const PlanningConstraints& constraints,
          const PoseSearchOptions& options, std::vector<Camera> fixed, int count,
          PoseSearchSummary* summary, int first = 0)
      : objective_(objective),
        constraints_(constraints),
        options_(options),
        fixed_(std::move(fixed)),
        count_(count),
        first_(first),
        summary_(summary) {
    // An infeasible pose costs more than the worst feasible set: every frame lost, twice.
    worst_mm_ = 2.0 * constraints.options().lost_frame_penalty_mm * objective.frames() + 1.0;
  }

  int per_camera() const { return options_.aim == Aim::kFree ? 5 : 3; }
  int dimension() const { return per_camera() * count_; }

  std::vector<double> Lower() const {
    std::vector<double> lb;
    for (int c = 0; c < count_; ++c) {
      const PlannerOptions& o = constraints_.options();
      for (int k = 0; k < 3; ++k) lb.push_back(o.mounts.empty() ? o.box_min_m[k] : 0.0);
      if (per_camera() == 5) {
        lb.push_back(-kFreeYawRad);
        lb.push_back(-kFreePitchRad);
      }
    }
    return lb;
  }
  std::vector<double> Upper() const {
    std::vector<double> ub;
    for (int c = 0; c < count_; ++c) {
      const PlannerOptions& o = constraints_.options();
      if (o.mounts.empty()) {
        for (int k = 0; k < 3; ++k) ub.push_back(o.box_max_m[k]);
      } else {
        // The first parameter picks the mount; just short of the count keeps the last one's.
        ub.insert(ub.end(), {static_cast<double>(o.mounts.size()) - 1e-9, 1.0, 1.0});
      }
      if (per_camera() == 5) {
        ub.push_back(kFreeYawRad);
        ub.push_back(kFreePitchRad);
      }
    }
    return ub;
  }

  // Cameras of a point; false when any is infeasible (`violation` says how much).
  bool Cameras(const std::vector<double>& x, std::vector<PlannedCamera>* out,
               double* violation) const {
    out->clear();
    *violation = 0.0;
    bool ok = true;
    for (int c = 0; c < count_; ++c) {
      const double* v = &x[static_cast<size_t>(c * per_camera())];
      PlannedCamera p;
      p.parameters.assign(v, v + per_camera());
      const PlannerOptions& o = constraints_.options();
      int mount = -1;
      p.position_m =
          PositionFromParameters(o.mounts, o.box_min_m, o.box_max_m, Vec3(v[0], v[1], v[2]), &mount);
      if (mount >= 0) {
        const std::string& name = o.mounts[static_cast<size_t>(mount)].name;
        p.mount = name.empty() ? "mounts[" + std::to_string(mount) + "]" : name;
      }
      const size_t searched = static_cast<size_t>(first_ + c);
      p.camera.name = searched < options_.names.size() ? options_.names[searched] : "plan";
      p.camera.intrinsics = Intrinsics::Ideal(
          searched < options_.sensors.size() ? options_.sensors[searched] : options_.sensor);
      if (per_camera() == 5) {
        // Yaw and pitch are searched as offsets from the direction to the middle of the flight.
        const Vec3 d = (searched < options_.view_centers_m.size() ? options_.view_centers_m[searched]
                                                                   : options_.view_center_m) -
                       p.position_m;
        p.yaw_rad = std::remainder(YawOf(d) + v[3], 2.0 * kPi);
        p.pitch_rad = std::clamp(PitchOf(d) + v[4], -0.5 * kPi + 0.05, 0.5 * kPi - 0.05);
        p.camera.pose = CameraPose::FromYawPitch(p.position_m, p.yaw_rad, p.pitch_rad);
      } else {
        const Vec3 d = options_.aim_point_m - p.position_m;
        if (d.norm() < 1e-6) {
          ok = false;
          *violation += 1.0;
          out->push_back(p);
          continue;
        }
        p.yaw_rad = YawOf(d);
        p.pitch_rad = PitchOf(d);
        p.camera.pose = CameraPose::LookAt(p.position_m, options_.aim_point_m);
      }
      const Feasibility f = constraints_.CheckPosition(p.position_m);
      const Feasibility g = f == Feasibility::kOk ? constraints_.Check(p.camera) : f;
      if (g != Feasibility::kOk) {
        ok = false;
        // Guide local searches back: distance short of the flight clearance, else a unit.
        const double gap =
            constraints_.options().flight_clearance_m - constraints_.FlightDistanceM(p.position_m);
        *violation += gap > 0 ? 1.0 + gap : 1.0;
      }
      out->push_back(p);
    }
    // Apart from each other and from the cameras held.
    const double spacing = constraints_.options().camera_spacing_m;
    if (spacing > 0) {
      for (size_t a = 0; a < out->size(); ++a) {
        const Vec3& pa = (*out)[a].position_m;
        const auto near = [&](const Vec3& pb) {
          const double d = (pa - pb).norm();
          if (d >= spacing) return;
          ok = false;
          *violation += 1.0 + (spacing - d);
        };
        for (size_t b = a + 1; b < out->size(); ++b) near((*out)[b].position_m);
        for (const Camera& f : fixed_) near(f.pose.Center());
      }
    }
    return ok;
  }

  double Value(const std::vector<double>& x) {
    std::vector<PlannedCamera> planned;
    double violation = 0.0;
    double value = 0.0;
    ObjectiveValue v;
    const bool ok = Cameras(x, &planned, &violation);
    if (ok) {
      std::vector<Camera> all = fixed_;
      for (const PlannedCamera& p : planned) all.push_back(p.camera);
      v = objective_.Evaluate(all);
      value = v.total_mm;
    } else {
      value = worst_mm_ * (1.0 + violation);
    }
    ++summary_->evaluations;
    if (ok && record_) visited_.emplace_back(value, x);
    if (ok && run_ && value < run_->total_error_mm) {
      run_->total_error_mm = value;
      run_->cameras = planned;
      run_->value = v;
    }
    if (ok && (!summary_->feasible || value < summary_->total_error_mm)) {
      summary_->feasible = true;
      summary_->total_error_mm = value;
      summary_->value = v;
      summary_->cameras = planned;
      best_x_ = x;
      summary_->convergence.emplace_back(summary_->evaluations, value);
    }
    return value;
  }

  static double Callback(unsigned n, const double* x, double* /*grad*/, void* data) {
    auto* self = static_cast<Problem*>(data);
    return self->Value(std::vector<double>(x, x + n));
  }

  const std::vector<double>& best_x() const { return best_x_; }

  // Points of the start positions: camera c of seed j at position (c + j) mod their count.
  std::vector<std::vector<double>> StartSeeds() const {
    std::vector<std::vector<double>> out;
    const std::vector<Vec3>& starts = options_.start_positions_m;
    if (starts.empty() || !constraints_.options().mounts.empty()) return out;
    const std::vector<double> lb = Lower(), ub = Upper();
    for (size_t j = 0; j < starts.size(); ++j) {
      std::vector<double> x;
      for (int c = 0; c < count_; ++c) {
        const Vec3& p = starts[(static_cast<size_t>(c) + j) % starts.size()];
        for (int k = 0; k < 3; ++k) x.push_back(p[k]);
        if (per_camera() == 5) x.insert(x.end(), {0.0, 0.0});
      }
      for (size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lb[i], ub[i]);
      out.push_back(x);
    }
    return out;
  }
  // Feasible points the global stage visited, with their values.
  void Record(bool on) { record_ = on; }
  // The best feasible point from now on into *run (nullptr: stop).
  void TrackRun(PolishRecord* run) { run_ = run; }
  const std::vector<Camera>& fixed() const { return fixed_; }
  const Objective& objective() const { return objective_; }
  const std::vector<std::pair<double, std::vector<double>>>& visited() const { return visited_; }

 private:
  const Objective& objective_;
  const PlanningConstraints& constraints_;
  const PoseSearchOptions& options_;
  std::vector<Camera> fixed_;
  int count_;
  int first_;  // the first of these cameras' place among the searched (sensors, names)
  PoseSearchSummary* summary_;
  double worst_mm_ = 0.0;
  std::vector<double> best_x_;
  bool record_ = false;
  PolishRecord* run_ = nullptr;
  std::vector<std::pair<double, std::vector<double>>> visited_;
};

// Seeds for the local polishes: the best visited point, then the best ones at least
// `separation` (in the box-normalised pose space) from every seed taken, one per basin.
std::vector<std::vector<double>> DistinctSeeds(
    std::vector<std::pair<double, std::vector<double>>> visited, const std::vector<double>& lb,
    const std::vector<double>& ub, int count, double separation) {
  std::stable_sort(visited.begin(), visited.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<double>> seeds;
  for (const auto& [value, x] : visited) {
    if (static_cast<int>(seeds.size()) >= count) break;
    bool far = true;
    for (const auto& s : seeds) {
      double d2 = 0;
      for (size_t i = 0; i < x.size(); ++i) {
        const double d = (x[i] - s[i]) / (ub[i] - lb[i]);
        d2 += d * d;
      }
      far &= std::sqrt(d2) >= separation;
    }
    if (far) seeds.push_back(x);
  }
  return seeds;
}

nlopt::result Run(nlopt::opt& opt, std::vector<double>& x) {
  double value = 0.0;
  try {
    return opt.optimize(x, value);
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::FTOL_REACHED;  // as good as the objective allows
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("NLopt rejected the problem: ") + e.what());
  }
}

// Of the polishes that reached within kTolerantShare of the best, the one whose worst case
// within the planner's pose tolerance is least becomes the search's answer: a plan that holds
// when mounted a little off beats one a little better on paper.
constexpr double kTolerantShare = 1.25;

void PreferTolerant(const Problem& problem, const PoseSearchOptions& options,
                    PoseSearchSummary* summary) {
  if (!summary->feasible) return;
  const PoseTolerance& tolerance = options.tolerance;
  if (tolerance.position_m <= 0 && tolerance.angle_deg <= 0) return;
  const PolishRecord* chosen = nullptr;
  for (PolishRecord& r : summary->polishes) {
    if (r.cameras.empty() || !(r.total_error_mm <= kTolerantShare * summary->total_error_mm)) {
      continue;
    }
    std::vector<Camera> all = problem.fixed();
    for (const PlannedCamera& p : r.cameras) all.push_back(p.camera);
    const Objective& judge =
        options.tolerance_objective ? *options.tolerance_objective : problem.objective();
    r.worst_mm = CheckMountingTolerance(judge, all, tolerance, options.seed, 16,
                                        problem.fixed().size())
                     .worst.total_mm;
    if (!chosen || r.worst_mm < chosen->worst_mm) chosen = &r;
  }
  if (!chosen) return;
  summary->total_error_mm = chosen->total_error_mm;
  summary->value = chosen->value;
  summary->cameras = chosen->cameras;
}

// Global search, then local polishes; the best point is kept in the problem.
void Optimise(Problem& problem, const PoseSearchOptions& options, std::uint64_t stream,
              PoseSearchSummary* summary) {
  const unsigned n = static_cast<unsigned>(problem.dimension());
  const std::vector<double> lb = problem.Lower();
  const std::vector<double> ub = problem.Upper();
  nlopt::srand(MixSeed(options.seed, stream));
  std::vector<double> x(n);
  for (unsigned i = 0; i < n; ++i) x[i] = 0.5 * (lb[i] + ub[i]);
  problem.Record(true);
  {
    nlopt::opt global(GlobalAlgorithm(options.global), n);
    global.set_lower_bounds(lb);
    global.set_upper_bounds(ub);
    global.set_min_objective(&Problem::Callback, &problem);
    global.set_maxeval(options.global_evaluations);
    if (options.global == GlobalSearch::kMlsl) {
      nlopt::opt local(LocalAlgorithm(options.local), n);
      local.set_xtol_abs(1e-3);
      local.set_maxeval(std::max(20, options.local_evaluations / 4));
      global.set_local_optimizer(local);
    }
    summary->termination = ResultText(Run(global, x));
  }
  // Local polishes from the given start positions, from distinct basins of the global stage,
  // then from seeded random points.
  std::vector<std::vector<double>> seeds = problem.StartSeeds();
  const size_t flight_line = seeds.size();
  std::vector<std::string> from(flight_line, "flight line");
  for (std::vector<double>& s :
       DistinctSeeds(problem.visited(), lb, ub, std::max(0, options.starts), 0.4)) {
    seeds.push_back(std::move(s));
    from.emplace_back("global stage");
  }
  Rng rng(options.seed, stream + 1000);
  while (static_cast<int>(seeds.size() - flight_line) < options.starts) {
    std::vector<double> r(n);
    for (unsigned i = 0; i < n; ++i) r[i] = rng.Uniform(lb[i], ub[i]);
    seeds.push_back(r);
    from.emplace_back("random");
  }
  problem.Record(false);
  for (size_t j = 0; j < seeds.size(); ++j) {
    x = seeds[j];
    PolishRecord record;
    record.from = from[j];
    record.start = x;
    record.total_error_mm = INFINITY;
    record.evaluations = summary->evaluations;
    problem.TrackRun(&record);
    nlopt::opt local(LocalAlgorithm(options.local), n);
    local.set_lower_bounds(lb);
    local.set_upper_bounds(ub);
    local.set_min_objective(&Problem::Callback, &problem);
    local.set_maxeval(options.local_evaluations);
    local.set_xtol_abs(1e-4);  // 0.1 mm
    local.set_ftol_rel(1e-6);
    summary->termination = ResultText(Run(local, x));
    problem.TrackRun(nullptr);
    record.evaluations = summary->evaluations - record.evaluations;
    summary->polishes.push_back(std::move(record));
  }
  PreferTolerant(problem, options, summary);
}

}  // namespace

PoseSearchSummary SearchPoses(const Objective& objective,
                              const PlanningConstraints& constraints,
                              const PoseSearchOptions& options, const std::vector<Camera>& fixed) {
  THROWCAM_CHECK(options.cameras >= 1, "cameras =", options.cameras);
  const auto start = std::chrono::steady_clock::now();
  PoseSearchSummary summary;
  if (options.strategy == Strategy::kJoint) {
    Problem problem(objective, constraints, options, fixed, options.cameras, &summary);
    Optimise(problem, options, 0, &summary);
  } else {
    // Greedy: one camera at a time, the earlier ones fixed; then a joint polish.
    std::vector<Camera> placed = fixed;
    std::vector<PlannedCamera> chosen;
    for (int c = 0; c < options.cameras; ++c) {
      PoseSearchSummary step;
      Problem problem(objective, constraints, options, placed, 1, &step, c);
      Optimise(problem, options, static_cast<std::uint64_t>(c + 1), &step);
      summary.evaluations += step.evaluations;
      for (PolishRecord& r : step.polishes) {
        r.from = "camera " + std::to_string(c + 1) + ", " + r.from;
        summary.polishes.push_back(std::move(r));
      }
      for (const auto& [e, v] : step.convergence) {
        if (c == options.cameras - 1)
          summary.convergence.emplace_back(summary.evaluations - step.evaluations + e, v);
      }
      if (!step.feasible) break;
      placed.push_back(step.cameras[0].camera);
      chosen.push_back(step.cameras[0]);
    }
    if (static_cast<int>(chosen.size()) == options.cameras) {
      PoseSearchSummary polish = PolishPoses(objective, constraints, options, chosen, fixed);
      for (auto& [e, v] : polish.convergence) e += summary.evaluations;
      polish.evaluations += summary.evaluations;
      polish.polishes.insert(polish.polishes.begin(), summary.polishes.begin(),
                             summary.polishes.end());
      polish.convergence.insert(polish.convergence.begin(), summary.convergence.begin(),
                                summary.convergence.end());
      summary = polish;
    }
  }
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

PoseSearchSummary PolishPoses(const Objective& objective, const PlanningConstraints& constraints,
                              const PoseSearchOptions& options,
                              const std::vector<PlannedCamera>& start,
                              const std::vector<Camera>& fixed) {
  const auto began = std::chrono::steady_clock::now();
  const int count = static_cast<int>(start.size());
  THROWCAM_CHECK(count >= 1, "nothing to polish");
  PoseSearchSummary polish;
  Problem problem(objective, constraints, options, fixed, count, &polish);
  std::vector<double> x;
  for (const PlannedCamera& p : start) x.insert(x.end(), p.parameters.begin(), p.parameters.end());
  THROWCAM_CHECK(static_cast<int>(x.size()) == problem.dimension(), "parameters", x.size(),
                 "for", problem.dimension());
  const std::vector<double> start_x = x;
  problem.Value(x);
  nlopt::opt local(LocalAlgorithm(options.local), static_cast<unsigned>(x.size()));
  local.set_lower_bounds(problem.Lower());
  local.set_upper_bounds(problem.Upper());
  local.set_min_objective(&Problem::Callback, &problem);
  local.set_maxeval(options.local_evaluations * count);
  local.set_xtol_abs(1e-4);
  local.set_ftol_rel(1e-6);
  polish.termination = ResultText(Run(local, x));
  PolishRecord joint;
  joint.from = "joint polish";
  joint.start = start_x;
  joint.total_error_mm = polish.total_error_mm;
  joint.evaluations = polish.evaluations;
  joint.cameras = polish.cameras;
  joint.value = polish.value;
  polish.polishes.push_back(std::move(joint));
  polish.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return polish;
}

}  // namespace throwcam
