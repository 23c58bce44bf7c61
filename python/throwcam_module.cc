// The throwcam Python module: the workflows with numpy at the edge, the way pycolmap sits over
// COLMAP (docs/architecture.md). Every function takes a Study (load_study) and plain values,
// releases the GIL while it works, and returns dicts of numpy arrays and numbers. Bad input
// raises throwcam.InputError (a ValueError) with the one-line message the command line prints.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>

#include "app/version.h"
#include "dynamics/cvode_integrator.h"
#include "prediction/bilstm.h"
#include "studies/plan_file.h"
#include "studies/study_loader.h"
#include "studies/study_work.h"
#include "studies/detections_file.h"
#include "workflows/cross_validate.h"
#include "workflows/calibrate_rig.h"
#include "studies/recorded_flights.h"
#include "workflows/identify.h"
#include "workflows/network.h"
#include "workflows/track.h"
#include "workflows/grid_run.h"
#include "workflows/observe.h"
#include "workflows/parts.h"
#include "workflows/plan.h"
#include "workflows/planning.h"
#include "workflows/predict.h"
#include "workflows/scene_view.h"
#include "workflows/simulate.h"
#include "workflows/subsets.h"

namespace py = pybind11;
using namespace throwcam;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A loaded study and the warnings the loader gave.
struct PyStudy {
  LoadedStudy loaded;
  const Study& study() const { return loaded.study; }
};

template <NamedEnum E>
E EnumArg(const std::string& text, const char* argument) {
  const std::optional<E> value = ParseEnum<E>(text);
  if (!value) {
    throw InputError({argument, 0, 0}, "must be " + EnumChoices<E>() + ", found '" + text + "'");
  }
  return *value;
}

py::array_t<double> Matrix(const std::vector<double>& values, size_t rows, size_t cols) {
  py::array_t<double> out({rows, cols});
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> Vector(const std::vector<double>& values) {
  py::array_t<double> out(values.size());
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::list VecList(const Vec3& v) { return py::cast(std::vector<double>{v.x(), v.y(), v.z()}); }

Vec3 VecArg(const py::handle& h, const char* what) {
  const std::vector<double> v = py::cast<std::vector<double>>(h);
  if (v.size() != 3) throw InputError({what, 0, 0}, "must be a list of 3 values");
  return Vec3(v[0], v[1], v[2]);
}

// A Python dict / list / scalar as YAML, for a study given as a dict.
YAML::Node ToYaml(const py::handle& h) {
  if (py::isinstance<py::dict>(h)) {
    YAML::Node node(YAML::NodeType::Map);
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(h)) {
      node[py::str(k).cast<std::string>()] = ToYaml(v);
    }
    return node;
  }
  if (py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {
    YAML::Node node(YAML::NodeType::Sequence);
    for (const py::handle& v : h) node.push_back(ToYaml(v));
    return node;
  }
  if (py::isinstance<py::bool_>(h)) return YAML::Node(h.cast<bool>());
  if (py::isinstance<py::int_>(h)) return YAML::Node(h.cast<long long>());
  if (py::isinstance<py::float_>(h)) return YAML::Node(FormatDouble(h.cast<double>()));
  if (h.is_none()) return YAML::Node(YAML::NodeType::Null);
  YAML::Node node(py::str(h).cast<std::string>());
  node.SetTag("!");  // a Python string stays a string, even one that looks like a number
  return node;
}

py::object FromYaml(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.Scalar())] = FromYaml(kv.second);
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& v : n) l.append(FromYaml(v));
    return l;
  }
  if (!n.IsScalar()) return py::none();
  const std::string s = n.Scalar();
  if (n.Tag() != "!") {
    if (s == "true" || s == "false") return py::bool_(s == "true");
    try {
      size_t used = 0;
      const long long i = std::stoll(s, &used);
      if (used == s.size()) return py::int_(i);
      const double d = std::stod(s, &used);
      if (used == s.size()) return py::float_(d);
    } catch (const std::exception&) {
    }
  }
  return py::str(s);
}

PyStudy LoadStudyArg(const py::object& source, double max_work) {
  LoadedStudy loaded;
  if (py::isinstance<py::dict>(source)) {
    YAML::Emitter out;
    out << ToYaml(source);
    loaded = LoadStudyFromString(std::string(out.c_str()) + "\n", "<study dict>");
  } else {
    loaded = LoadStudy(py::str(source).cast<std::string>());
  }
  CheckWork(loaded.study, max_work, "max_work=");
  return {std::move(loaded)};
}

std::vector<ObservedCamera> CamerasArg(const Study& study, const py::object& cameras) {
  if (cameras.is_none()) return StudyCameras(study);
  const std::vector<std::string> names = py::cast<std::vector<std::string>>(cameras);
  return SelectCameras(study, names, [](size_t i) {
    return SourceLocation{"cameras[" + std::to_string(i) + "]", 0, 0};
  });
}

// A camera given as a dict: position_m and look_at_m, or yaw_deg and pitch_deg (roll_deg).
CameraSpec SpecArg(const py::dict& d, size_t i) {
  CameraSpec spec;
  spec.name = d.contains("name") ? d["name"].cast<std::string>() : "P" + std::to_string(i + 1);
  spec.position_m = VecArg(d["position_m"], "position_m");
  if (d.contains("look_at_m")) spec.look_at_m = VecArg(d["look_at_m"], "look_at_m");
  if (d.contains("yaw_deg")) spec.yaw_deg = d["yaw_deg"].cast<double>();
  if (d.contains("pitch_deg")) spec.pitch_deg = d["pitch_deg"].cast<double>();
  if (d.contains("roll_deg")) spec.roll_deg = d["roll_deg"].cast<double>();
  if (!spec.look_at_m && !(spec.yaw_deg && spec.pitch_deg)) {
    throw InputError({"cameras[" + std::to_string(i) + "]", 0, 0},
                     "needs look_at_m, or yaw_deg and pitch_deg");
  }
  return spec;
}

py::dict ObjectiveDict(const ObjectiveValue& v) {
  py::dict d;
  d["total_error_mm"] = v.total_mm;
  d["sub_trajectory_error_mm"] = py::cast(std::vector<double>(v.sub_mm.begin(), v.sub_mm.end()));
  d["lost_frames"] = v.lost_frames;
  return d;
}

// --- the module's functions ---

// The functions that handle the sphere only refuse a part's study (object.shape), as the CLI's
// commands do, rather than fly or watch it as a ball.
void RequireSphere(const PyStudy& s, const std::string& function) {
  if (const auto& shape = s.study().object.shape) {
    throw InputError(s.study().Where("object.shape"),
                     "throwcam." + function + " handles the sphere only; a " +
                         std::string(ToString(shape->kind)) +
                         " part (object.shape) runs in throwcam.simulate, throwcam.subsets and "
                         "throwcam.scene_view here, and in the command line's simulate, "
                         "check-model, plan, subsets, view, export and predict");
  }
}

// A part's throws as rigid bodies: the ball's columns and each frame's orientation and body
// rates.
py::dict PySimulatePart(const PyStudy& s) {
  const Study& study = s.study();
  std::vector<double> throw_i, frame, t, pos, vel, quat, rates, catch_p, catch_t;
  int caught = 0;
  {
    py::gil_scoped_release release;
    const StudyPart part = PartOfStudy(study);
    for (int i = 0; i < study.launch.throws; ++i) {
      const RigidTrajectory f = FlyPart(study, part.model, part.attitude, i);
      for (size_t k = 0; k < f.states.size(); ++k) {
        const RigidBodyState& x = f.states[k];
        throw_i.push_back(i);
        frame.push_back(static_cast<double>(k));
        t.push_back(f.t_s[k]);
        for (int c = 0; c < 3; ++c) pos.push_back(x.position_m[c]);
        for (int c = 0; c < 3; ++c) vel.push_back(x.velocity_m_s[c]);
        const Quat q = x.orientation.normalized();
        quat.insert(quat.end(), {q.w(), q.x(), q.y(), q.z()});
        for (int c = 0; c < 3; ++c) rates.push_back(x.angular_velocity_body_rad_s[c]);
      }
      caught += f.catch_state ? 1 : 0;
      for (int c = 0; c < 3; ++c) catch_p.push_back(f.catch_state ? f.catch_state->position_m[c] : kNaN);
      catch_t.push_back(f.catch_time_s ? *f.catch_time_s : kNaN);
    }
  }
  py::dict d;
  d["throw"] = Vector(throw_i);
  d["frame"] = Vector(frame);
  d["t_s"] = Vector(t);
  d["position_m"] = Matrix(pos, t.size(), 3);
  d["velocity_m_s"] = Matrix(vel, t.size(), 3);
  d["orientation_wxyz"] = Matrix(quat, t.size(), 4);
  d["angular_velocity_body_rad_s"] = Matrix(rates, t.size(), 3);
  d["catch_t_s"] = Vector(catch_t);
  d["catch_m"] = Matrix(catch_p, catch_t.size(), 3);
  d["throws_reaching_catch_plane"] = caught;
  return d;
}

py::dict PySimulate(const PyStudy& s) {
  if (s.study().object.shape) return PySimulatePart(s);
  std::vector<double> throw_i, frame, t, pos, vel, catch_p, catch_t;
  SimulateSummary summary;
  {
    py::gil_scoped_release release;
    summary = Simulate(s.study(), [&](const Throw& th, const Trajectory& f) {
      for (int k = 0; k < f.frames(); ++k) {
        const auto i = static_cast<size_t>(k);
        throw_i.push_back(th.index);
        frame.push_back(k);
        t.push_back(f.t_s[i]);
        for (int c = 0; c < 3; ++c) pos.push_back(f.position_m[i][c]);
        for (int c = 0; c < 3; ++c) vel.push_back(f.velocity_m_s[i][c]);
      }
      for (int c = 0; c < 3; ++c) catch_p.push_back(f.catch_event ? f.catch_event->position_m[c] : kNaN);
      catch_t.push_back(f.catch_event ? f.catch_event->t_s : kNaN);
    });
  }
  py::dict d;
  d["throw"] = Vector(throw_i);
  d["frame"] = Vector(frame);
  d["t_s"] = Vector(t);
  d["position_m"] = Matrix(pos, t.size(), 3);
  d["velocity_m_s"] = Matrix(vel, t.size(), 3);
  d["catch_t_s"] = Vector(catch_t);
  d["catch_m"] = Matrix(catch_p, catch_t.size(), 3);
  d["throws_reaching_catch_plane"] = summary.caught;
  return d;
}

// An error budget as a dict: {source: {"mm": ..., "share": ...}} (and the launch's own spread
// for the catch point).
py::dict BudgetDict(const ErrorBreakdown& b, bool catch_point) {
  py::dict d;
  for (int s = 0; s < kErrorSources; ++s) {
    py::dict e;
    e["mm"] = b.mm[static_cast<size_t>(s)];
    e["share"] = b.share[static_cast<size_t>(s)];
    d[py::str(std::string(ToString(static_cast<ErrorSource>(s))))] = e;
  }
  if (catch_point) {
    py::dict e;
    e["mm"] = b.flight_mm;
    e["share"] = b.flight_share;
    d["flight"] = e;
  }
  return d;
}

py::dict PyObserve(const PyStudy& s, const py::object& cameras, const std::string& sensor,
                 int threads, int throws, int first_throw, int rigs) {
  RequireSphere(s, "observe");
  ObserveOptions options;
  if (rigs == 0 || rigs < -1) throw InputError({"rigs", 0, 0}, "must be at least 1");
  options.rigs = rigs;
  options.sensor = EnumArg<SensorKind>(sensor, "sensor");
  options.threads = threads;
  options.throws = throws;
  if (first_throw < 0) throw InputError({"first_throw", 0, 0}, "must be >= 0");
  options.first_throw = first_throw;
  const std::vector<ObservedCamera> observed = CamerasArg(s.study(), cameras);
  std::vector<double> throw_i, frame, truth, estimate, error, predicted, lost_p;
  ObserveSummary summary;
  {
    py::gil_scoped_release release;
    summary = ObserveThrows(s.study(), observed, options, [&](const ThrowObservation& t) {
      for (size_t k = 0; k < t.frames.size(); ++k) {
        const FrameObservation& f = t.frames[k];
        throw_i.push_back(t.throw_index);
        frame.push_back(static_cast<double>(k));
        for (int c = 0; c < 3; ++c) truth.push_back(t.truth.position_m[k][c]);
        for (int c = 0; c < 3; ++c) estimate.push_back(f.error_mm ? f.reconstruction.position_m[c] : kNaN);
        error.push_back(f.error_mm.value_or(kNaN));
        predicted.push_back(f.predicted_error_mm.value_or(kNaN));
        lost_p.push_back(f.predicted_lost_probability);
      }
    });
  }
  py::dict d;
  d["throw"] = Vector(throw_i);
  d["frame"] = Vector(frame);
  d["position_m"] = Matrix(truth, frame.size(), 3);
  d["estimate_m"] = Matrix(estimate, frame.size(), 3);
  d["error_mm"] = Vector(error);
  if (options.sensor == SensorKind::kAnalytic) {
    d["predicted_error_mm"] = Vector(predicted);
    d["predicted_lost_probability"] = Vector(lost_p);
  }
  d["total_error_mm"] = summary.mean.total_mm;
  d["sub_trajectory_error_mm"] =
      py::cast(std::vector<double>(summary.mean.sub_mm.begin(), summary.mean.sub_mm.end()));
  d["lost_frames"] = summary.mean.lost_frames;
  std::vector<double> per_frame;
  for (const auto& e : summary.mean_error_mm_per_frame) per_frame.push_back(e.value_or(kNaN));
  d["mean_error_mm_per_frame"] = Vector(per_frame);
  if (summary.predicted_total_error_mm) d["predicted_total_error_mm"] = *summary.predicted_total_error_mm;
  return d;
}

py::dict PyGrid(const PyStudy& s, int spacing_mm, const std::string& sensor, int threads,
               double max_work) {
  RequireSphere(s, "grid");
  GridRunOptions options;
  options.spacing_mm = spacing_mm;
  options.sensor = EnumArg<SensorKind>(sensor, "sensor");
  options.threads = threads;
  if (spacing_mm != 0 && spacing_mm < 10) {
    throw InputError({"spacing_mm", 0, 0}, "must be 0 (the paper's stages) or at least 10");
  }
  if (spacing_mm != 0) CheckDenseGridWork(s.study(), spacing_mm, max_work, "spacing_mm", "max_work=");
  GridRun run;
  {
    py::gil_scoped_release release;
    run = RunGrid(s.study(), options);
  }
  std::vector<double> pos, total, sub;
  std::vector<std::string> feasibility;
  for (const GridRecord& r : run.result.records) {
    for (int c = 0; c < 3; ++c) pos.push_back(r.position_m[c]);
    feasibility.push_back(ToString(r.feasibility));
    const bool ok = r.feasibility == Feasibility::kOk;
    total.push_back(ok ? r.value.total_mm : kNaN);
    for (double e : r.value.sub_mm) sub.push_back(ok ? e : kNaN);
  }
  py::dict d;
  d["position_m"] = Matrix(pos, total.size(), 3);
  d["feasibility"] = feasibility;
  d["total_error_mm"] = Vector(total);
  d["sub_trajectory_error_mm"] = Matrix(sub, total.size(), 4);
  d["best_per_sub_trajectory"] =
      py::cast(std::vector<int>(run.result.best.begin(), run.result.best.end()));
  d["best_total"] = run.best_total;
  d["evaluations"] = run.result.evaluations;
  return d;
}

// throwcam network as data: the options, the search's front, each placed network with its
// cameras and lanes, the chosen one's index (None: no network met the target or the budget,
// 'unmet' says why).
py::dict PyNetwork(const PyStudy& s, const py::object& target_mm, const py::object& budget,
                   int max_cameras, int validate_points, int validate_throws, int validate_rigs,
                   int global_evaluations, int local_evaluations, bool exhaustive,
                   const std::vector<std::string>& hardware, const std::vector<std::string>& lanes,
                   int threads) {
  RequireSphere(s, "network");
  NetworkPlanOptions o;
  if (!target_mm.is_none()) o.target_mm = target_mm.cast<double>();
  if (!budget.is_none()) o.budget = budget.cast<double>();
  if (o.target_mm && !(*o.target_mm > 0)) throw InputError({"target_mm", 0, 0}, "must be positive");
  if (o.budget && !(*o.budget > 0)) throw InputError({"budget", 0, 0}, "must be positive");
  if (max_cameras != -1 && (max_cameras < 1 || max_cameras > 32)) {
    throw InputError({"max_cameras", 0, 0}, "must be 1-32 (or -1: the study's)");
  }
  if (validate_points < -1 || validate_points > 100) {
    throw InputError({"validate_points", 0, 0}, "must be 0-100 (or -1: the study's)");
  }
  if (validate_throws < 0 || validate_throws > 100000) {
    throw InputError({"validate_throws", 0, 0}, "must be 0-100000");
  }
  if (validate_rigs == 0 || validate_rigs < -1) {
    throw InputError({"validate_rigs", 0, 0}, "must be at least 1 (or -1: the study's)");
  }
  if (global_evaluations < 10 || local_evaluations < 0) {
    throw InputError({"global_evaluations", 0, 0}, "at least 10 global and 0 local evaluations");
  }
  o.max_cameras = max_cameras;
  o.validate_points = validate_points;
  o.validate_throws = validate_throws;
  o.validate_rigs = validate_rigs;
  o.global_evaluations = global_evaluations;
  o.local_evaluations = local_evaluations;
  o.exhaustive = exhaustive;
  o.hardware = hardware;
  o.lanes = lanes;
  o.threads = threads;
  NetworkPlan plan;
  {
    py::gil_scoped_release release;
    plan = PlanNetwork(s.study(), o);
  }
  const auto keys = [&](const NetworkPoint& p) {
    py::list out;
    for (int i : p.options) out.append(plan.search.options[static_cast<size_t>(i)].key);
    return out;
  };
  py::list front;
  for (size_t i : plan.search.front) {
    const NetworkPoint& p = plan.search.visited[i];
    py::dict f;
    f["price"] = p.price;
    f["error_mm"] = p.error_mm;
    f["lane_error_mm"] = p.lane_mm;
    f["hardware"] = keys(p);
    f["how"] = p.how;
    front.append(f);
  }
  py::list networks;
  for (const PlacedNetwork& n : plan.placed) {
    py::dict d;
    d["role"] = n.role;
    d["price"] = n.point.price;
    d["error_mm"] = n.point.error_mm;
    d["lane_error_mm"] = n.point.lane_mm;
    d["validated"] = n.validated;
    d["hardware"] = keys(n.point);
    py::list cameras;
    for (size_t i = 0; i < n.cameras.size(); ++i) {
      py::dict c;
      c["name"] = n.cameras[i].name;
      c["hardware"] = n.option_keys[i];
      c["position_m"] = VecList(n.cameras[i].position_m);
      c["yaw_deg"] = *n.cameras[i].yaw_deg;
      c["pitch_deg"] = *n.cameras[i].pitch_deg;
      c["serves"] = n.serves[i];
      cameras.append(c);
    }
    d["cameras"] = cameras;
    py::list checks;
    for (const LaneCheck& c : n.lanes) {
      py::dict l;
      l["lane"] = c.lane;
      l["frames"] = c.frames;
      l["throws"] = c.validation.throws;
      l["predicted_error_mm"] = c.validation.predicted_error_mm;
      l["measured_error_mm"] = c.validation.measured_error_mm;
      l["ratio"] = c.validation.Ratio();
      l["measured_lost_frames"] = c.validation.measured_lost_frames;
      l["validated"] = c.validated;
      checks.append(l);
    }
    d["lanes"] = checks;
    networks.append(d);
  }
  py::list refused;
  for (const auto& [option, why] : plan.refused) refused.append(py::make_tuple(option, why));
  py::list lane_names;
  for (const Lane& l : plan.lanes) lane_names.append(l.name);
  py::dict out;
  out["lanes"] = lane_names;
  out["currency"] = plan.catalogue.currency;
  out["options"] = static_cast<int>(plan.search.options.size());
  out["refused"] = refused;
  out["evaluations"] = plan.search.evaluations;
  out["searches"] = plan.search.searches;
  out["visited"] = static_cast<int>(plan.search.visited.size());
  out["search_wall_s"] = plan.search.wall_s;
  out["front"] = front;
  out["networks"] = networks;
  out["chosen"] = plan.chosen ? py::object(py::int_(*plan.chosen)) : py::object(py::none());
  out["unmet"] = plan.unmet;
  return out;
}

py::dict PyPlan(const PyStudy& s, int cameras, const py::object& aim, const std::string& global,
              const std::string& local, const py::object& strategy, int global_evaluations,
              int local_evaluations, int starts, int validate_throws, int rounds, int threads) {
  RequireSphere(s, "plan");
  PlanOptions options;
  if (rounds < 1 || rounds > 20) throw InputError({"rounds", 0, 0}, "must be 1-20");
  options.rounds = rounds;
  options.cameras = cameras;
  if (!aim.is_none()) options.aim = EnumArg<Aim>(aim.cast<std::string>(), "aim");
  options.global = EnumArg<GlobalSearch>(global, "global_search");
  options.local = EnumArg<LocalSearch>(local, "local_search");
  if (!strategy.is_none()) options.strategy = EnumArg<Strategy>(strategy.cast<std::string>(), "strategy");
  options.global_evaluations = global_evaluations;
  options.local_evaluations = local_evaluations;
  options.starts = starts;
  options.validate_throws = validate_throws;
  options.threads = threads;
  if (cameras < 1 || cameras > 8) throw InputError({"cameras", 0, 0}, "must be 1-8");
  PlanResult plan;
  {
    py::gil_scoped_release release;
    plan = PlanCameras(s.study(), options);
  }
  py::list poses;
  for (size_t i = 0; i < plan.cameras.size(); ++i) {
    const CameraSpec& spec = plan.cameras[i];
    py::dict p;
    p["name"] = spec.name;
    if (!plan.search.cameras[i].mount.empty()) p["mount"] = plan.search.cameras[i].mount;
    p["position_m"] = VecList(spec.position_m);
    p["yaw_deg"] = *spec.yaw_deg;
    p["pitch_deg"] = *spec.pitch_deg;
    poses.append(p);
  }
  py::dict d = ObjectiveDict(plan.search.value);
  d["total_error_mm"] = plan.search.total_error_mm;
  d["cameras"] = poses;
  d["evaluations"] = plan.search.evaluations;
  d["termination"] = plan.search.termination;
  d["aim"] = std::string(ToString(plan.search_options.aim));
  if (const auto& v = plan.validation) {
    py::dict vd;
    vd["throws"] = v->throws;
    vd["first_throw"] = v->first_throw;
    vd["predicted_total_error_mm"] = v->predicted_total_error_mm;
    vd["measured_total_error_mm"] = v->measured_total_error_mm;
    vd["predicted_error_mm"] = v->predicted_error_mm;
    vd["measured_error_mm"] = v->measured_error_mm;
    vd["predicted_lost_frames"] = v->predicted_lost_frames;
    vd["measured_lost_frames"] = v->measured_lost_frames;
    vd["objective"] = std::string(ToString(v->objective));
    vd["decision_frame"] = v->decision_frame;
    vd["measured_catch_error_mm"] = v->measured_catch_error_mm;
    vd["measured_catch_rmse_mm"] = v->measured_catch_rmse_mm;
    vd["predicted_catch_error_mm"] = v->predicted_catch_error_mm;
    vd["catch_estimated"] = v->catch_estimated;
    vd["measured_lost_decision_frames"] = v->measured_lost_decision_frames;
    d["validation"] = vd;
  }
  d["validated"] = plan.validated;
  if (!s.study().rig.IsIdeal()) {
    d["error_budget"] =
        BudgetDict(plan.budget, s.study().planner.objective == PlanObjective::kCatch);
  }
  py::dict tolerance;
  tolerance["position_m"] = s.study().planner.pose_tolerance.position_m;
  tolerance["angle_deg"] = s.study().planner.pose_tolerance.angle_deg;
  tolerance["mountings"] = plan.tolerance.mountings;
  tolerance["nominal_total_error_mm"] = plan.tolerance.nominal.total_mm;
  tolerance["worst_total_error_mm"] = plan.tolerance.worst.total_mm;
  tolerance["worst_lost_frames"] = plan.tolerance.worst.lost_frames;
  d["mounting_tolerance"] = tolerance;
  py::list rounds_list;
  for (const PlanRound& r : plan.rounds) {
    py::dict rd;
    rd["round"] = r.round;
    rd["view_margin_px"] = r.view_margin_px;
    rd["validated"] = r.validated;
    if (r.validation) {
      rd["measured_total_error_mm"] = r.validation->measured_total_error_mm;
      rd["predicted_total_error_mm"] = r.validation->predicted_total_error_mm;
      rd["predicted_error_mm"] = r.validation->predicted_error_mm;
      rd["measured_error_mm"] = r.validation->measured_error_mm;
      rd["measured_lost_frames"] = r.validation->measured_lost_frames;
    }
    rounds_list.append(rd);
  }
  d["rounds"] = rounds_list;
  return d;
}

py::object Optional(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::object(py::none());
}

// The scene of the 3-D page (throwcam view) as data: each camera's pose and what it sees of
// each frame of the nominal flight, and each set's predicted error per frame.
py::dict PySceneView(const PyStudy& s, const py::object& plan) {
  SceneViewOptions options;
  options.images = false;
  if (!plan.is_none()) options.plan = LoadPlanCameras(plan.cast<std::string>(), s.study());
  SceneView view;
  {
    py::gil_scoped_release release;
    view = BuildSceneView(s.study(), options);
  }
  py::list cameras;
  for (const SceneCameraView& c : view.cameras) {
    py::list frames;
    for (const CameraFrameView& f : c.frames) {
      py::dict fd;
      fd["visibility"] = f.visibility;
      fd["seen"] = f.seen;
      fd["hidden"] = f.hidden;
      fd["hidden_by"] = f.hidden_by;
      fd["detect_probability"] = f.detect_probability;
      fd["error_mm"] = Optional(f.error_mm);
      frames.append(fd);
    }
    py::dict cd;
    cd["name"] = c.name;
    cd["group"] = c.group;
    cd["position_m"] = VecList(c.position_m);
    cd["yaw_deg"] = c.yaw_deg;
    cd["pitch_deg"] = c.pitch_deg;
    cd["roll_deg"] = c.roll_deg;
    cd["frames"] = frames;
    if (c.budget) cd["error_budget"] = BudgetDict(*c.budget, false);
    cameras.append(cd);
  }
  py::list sets;
  for (const SceneSet& set : view.sets) {
    py::list frames;
    for (const SetFrameView& f : set.frames) {
      py::dict fd;
      fd["seen_by"] = f.seen_by;
      fd["error_mm"] = Optional(f.error_mm);
      fd["lost_probability"] = f.lost_probability;
      frames.append(fd);
    }
    py::dict sd;
    sd["name"] = set.name;
    sd["cameras"] = set.cameras;
    sd["total_error_mm"] = set.total_error_mm;
    sd["lost_frames"] = set.lost_frames;
    sd["frames"] = frames;
    if (set.budget) sd["error_budget"] = BudgetDict(*set.budget, false);
    sets.append(sd);
  }
  py::list flight;
  for (const Vec3& p : view.frames_m) flight.append(VecList(p));
  py::dict d;
  d["cameras"] = cameras;
  d["sets"] = sets;
  d["frames_m"] = flight;
  d["t_s"] = view.frame_t_s;
  d["catch_point_m"] = view.catch_point_m ? py::object(VecList(*view.catch_point_m)) : py::object(py::none());
  return d;
}

py::dict PySubsets(const PyStudy& s, int min_size, int max_size, const std::string& sensor,
                 int exhaustive_limit, int threads) {
  if (min_size < 1 || max_size < min_size) {
    throw InputError({"max_size", 0, 0}, "give 1 <= min_size <= max_size");
  }
  SubsetsOptions options;
  options.min_size = min_size;
  options.max_size = max_size;
  options.measure = EnumArg<SensorKind>(sensor, "sensor") == SensorKind::kImage;
  options.exhaustive_limit = exhaustive_limit;
  options.threads = threads;
  SubsetsResult r;
  {
    py::gil_scoped_release release;
    r = ScoreSubsets(s.study(), options);
  }
  py::list rows;
  for (const SubsetScore& sc : r.subsets) {
    py::dict row = ObjectiveDict(sc.value);
    row["cameras"] = sc.names;
    if (sc.measured) {
      row["measured_total_error_mm"] = sc.measured->total_mm;
      row["measured_lost_frames"] = sc.measured_lost_frames;
    }
    rows.append(row);
  }
  py::dict best;
  for (const SubsetSizeBest& b : r.best) {
    py::dict entry;
    entry["cameras"] = b.names;
    entry["total_error_mm"] = b.total_error_mm;
    entry["method"] = b.exhaustive ? "exhaustive" : "greedy + swaps";
    entry["evaluations"] = b.evaluations;
    best[py::int_(b.size)] = entry;
  }
  py::dict d;
  d["subsets"] = rows;
  d["best_by_size"] = best;
  return d;
}

py::dict PyAnalyticError(const PyStudy& s, const py::list& cameras) {
  RequireSphere(s, "analytic_error");
  const Study& study = s.study();
  std::vector<Camera> chosen;
  for (size_t i = 0; i < cameras.size(); ++i) {
    if (py::isinstance<py::dict>(cameras[i])) {
      chosen.push_back(MakeCamera(SpecArg(cameras[i].cast<py::dict>(), i), study.sensor));
    } else {
      const std::string name = cameras[i].cast<std::string>();
      const auto observed = SelectCameras(study, {name}, [i](size_t) {
        return SourceLocation{"cameras[" + std::to_string(i) + "]", 0, 0};
      });
      chosen.push_back(observed.front().camera);
    }
  }
  if (chosen.empty()) throw InputError({"cameras", 0, 0}, "give at least one camera");
  ObjectiveValue v;
  {
    py::gil_scoped_release release;
    v = MakeObjective(study)->Evaluate(chosen);
  }
  return ObjectiveDict(v);
}

py::dict PyEstimate(const PyStudy& s, const std::string& detections) {
  RequireSphere(s, "estimate");
  const Study& study = s.study();
  DetectionsEstimate e;
  std::vector<std::string> cameras;
  {
    py::gil_scoped_release release;
    const DetectionsFile file = ReadDetections(detections, study);
    cameras = file.cameras;
    e = EstimateFromDetections(study, file);
  }
  const size_t n = e.frames.size();
  std::vector<double> frames, state, catch_m, sigma, catch_t, updated;
  for (size_t k = 0; k < n; ++k) {
    const OnlineFrame& o = e.online[k];
    frames.push_back(static_cast<double>(e.frames[k]));
    updated.push_back(o.updated ? 1.0 : 0.0);
    const bool has = o.estimate && o.estimate->catch_m;
    for (int i = 0; i < 6; ++i) state.push_back(o.estimate ? o.estimate->state[i] : NAN);
    for (int i = 0; i < 3; ++i) catch_m.push_back(has ? (*o.estimate->catch_m)[i] : NAN);
    sigma.push_back(has ? std::sqrt(o.estimate->catch_covariance_m2(0, 0)) : NAN);
    sigma.push_back(has ? std::sqrt(o.estimate->catch_covariance_m2(2, 2)) : NAN);
    catch_t.push_back(has ? o.estimate->catch_t_s : NAN);
  }
  py::dict d;
  d["cameras"] = cameras;
  d["frame"] = Vector(frames);
  d["t_s"] = Vector(e.t_s);
  d["updated"] = Vector(updated);
  d["state"] = Matrix(state, n, 6);
  d["catch_m"] = Matrix(catch_m, n, 3);
  d["catch_sigma_m"] = Matrix(sigma, n, 2);
  d["catch_t_s"] = Vector(catch_t);
  return d;
}

py::dict SpreadDict(const Spread& s) {
  py::dict d;
  d["mean"] = s.mean;
  d["sd"] = s.sd;
  d["median"] = s.median;
  d["min"] = s.min;
  d["max"] = s.max;
  return d;
}

py::dict PyIdentify(const PyStudy& s, const std::vector<std::string>& flights, bool align,
                    bool lift, bool gravity, bool bounces, double min_duration_s,
                    bool cross_validate) {
  RequireSphere(s, "identify");
  const Study& study = s.study();
  if (flights.empty()) throw InputError({"flights", 0, 0}, "give at least one recording");
  if (!(min_duration_s >= 0.05 && min_duration_s <= 100.0)) {
    throw InputError({"min_duration_s", 0, 0}, "must be within 0.05-100 s");
  }
  IdentifyRecordingsOptions options;
  options.identify.align = align;
  options.identify.lift = lift;
  options.identify.gravity = gravity;
  options.min_duration_s = min_duration_s;
  options.keep_bounces = bounces;
  options.cross_validate = cross_validate;
  IdentifiedRecordings identified;
  {
    py::gil_scoped_release release;
    identified = IdentifyRecordings(study, flights, options);
  }
  const Identification& id = identified.id;
  const LoadedFlights& loaded = identified.loaded;
  const std::optional<CrossValidation>& cv = identified.cross_validation;
  py::list fits;
  for (const FlightFit& f : id.flights) {
    py::dict d;
    d["name"] = f.name;
    d["kind"] = f.kind;
    d["samples"] = f.samples;
    d["duration_s"] = f.duration_s;
    d["position_m"] = Vector({f.position_m.x(), f.position_m.y(), f.position_m.z()});
    d["velocity_m_s"] = Vector({f.velocity_m_s.x(), f.velocity_m_s.y(), f.velocity_m_s.z()});
    d["speed_m_s"] = f.speed_m_s;
    d["azimuth_deg"] = f.azimuth_deg;
    d["inclination_deg"] = f.inclination_deg;
    d["drag_coefficient"] = f.drag_coefficient;
    d["lift_coefficient"] = f.lift_coefficient;
    d["spin_axis"] = Vector({f.spin_axis.x(), f.spin_axis.y(), f.spin_axis.z()});
    d["gravity_m_s2"] = f.gravity_m_s2;
    d["rms_mm"] = f.rms_mm;
    d["max_mm"] = f.max_mm;
    d["parabola_rms_mm"] = f.parabola_rms_mm;
    fits.append(d);
  }
  py::dict out;
  out["flights"] = fits;
  out["tracks"] = loaded.tracks;
  out["bounces_left_out"] = loaded.bounces_left_out;
  out["launches"] = id.launches;
  out["aligned_origin_m"] = Vector({id.origin_m.x(), id.origin_m.y(), id.origin_m.z()});
  out["aligned_yaw_deg"] = id.yaw_deg;
  out["rms_mm"] = SpreadDict(id.rms_mm);
  out["parabola_rms_mm"] = SpreadDict(id.parabola_rms_mm);
  out["speed_m_s"] = SpreadDict(id.speed_m_s);
  out["azimuth_deg"] = SpreadDict(id.azimuth_deg);
  out["inclination_deg"] = SpreadDict(id.inclination_deg);
  out["drag_coefficient"] = SpreadDict(id.drag_coefficient);
  out["lift_coefficient"] = SpreadDict(id.lift_coefficient);
  out["gravity_m_s2"] = SpreadDict(id.gravity_m_s2);
  out["gravity_scale"] = id.gravity_m_s2.median / study.environment.gravity_m_s2;
  out["identified_yaml"] = IdentifiedStudyYaml(study, id, flights);
  // The model error field: model_error_csv is the file identified_yaml names.
  out["model_error_csv"] = id.model_error.empty() ? std::string() : ModelErrorCsv(id.model_error);
  out["model_error_residual_rms_mm"] = id.residual_rms_mm;
  out["model_error_corrected_rms_mm"] = id.corrected_rms_mm;
  if (cv) {
    py::list rows;
    for (const CrossValidationRow& r : cv->rows) {
      py::dict d;
      d["predictor"] = r.predictor;
      d["horizon_s"] = r.horizon_s;
      d["predictions"] = r.predictions;
      d["rmse_mm"] = r.rmse_mm;
      d["median_mm"] = r.median_mm;
      d["p90_mm"] = r.p90_mm;
      d["max_mm"] = r.max_mm;
      rows.append(d);
    }
    out["cross_validation"] = rows;
  }
  return out;
}

py::dict PyCalibrateRig(const PyStudy& s, const std::vector<std::string>& images,
                        const std::vector<std::string>& detections, bool intrinsics,
                        const std::string& anchor, double detector_bias_px, int threads) {
  RequireSphere(s, "calibrate_rig");
  const Study& study = s.study();
  if (images.empty() && detections.empty()) {
    throw InputError({"images", 0, 0}, "give the throws: images (folders) or detections (files)");
  }
  if (!(detector_bias_px >= 0.0 && detector_bias_px <= 10.0)) {
    throw InputError({"detector_bias_px", 0, 0}, "must be within 0-10 px");
  }
  CalibrateRigOptions options;
  options.intrinsics = intrinsics;
  options.anchor = anchor;
  options.detector_bias_px = detector_bias_px;
  options.threads = std::max(1, threads);
  RigCalibration cal;
  {
    py::gil_scoped_release release;
    std::vector<ObservedCamera> cameras;
    const std::vector<CalibrationThrow> throws =
        LoadCalibrationThrows(study, images, detections, options.threads, {}, cameras);
    cal = CalibrateRig(study, cameras, throws, options);
  }
  py::list cams;
  for (const CalibratedCamera& c : cal.cameras) {
    py::dict d;
    d["name"] = c.name;
    py::dict values;
    for (int i = 0; i < kCalParams; ++i) {
      if (!c.estimated[static_cast<size_t>(i)]) continue;
      py::dict v;
      v["estimate"] = c.delta[i];
      v["sigma"] = c.sigma[i];
      v["prior_sigma"] = c.prior_sigma[i];
      v["determined"] = c.determined[static_cast<size_t>(i)];
      values[CameraParamName(i)] = v;
    }
    d["values"] = values;
    const Vec3 centre = c.refined.pose.Center();
    d["position_m"] = Vector({centre.x(), centre.y(), centre.z()});
    d["detections"] = c.detections;
    d["rms_before_px"] = c.rms_before_px;
    d["rms_after_px"] = c.rms_after_px;
    d["clock_s"] = c.delta[kCalClock];
    d["outside_tolerance"] = c.outside_tolerance;
    cams.append(d);
  }
  py::list noise;
  for (const NoiseClass& n : cal.noise) {
    py::dict d;
    d["radius_px"] = n.radius_px;
    d["detections"] = n.detections;
    d["sigma_center_px"] = n.sigma_center_px;
    d["sigma_radius_px"] = n.sigma_radius_px;
    d["model_sigma_center_px"] = n.model_sigma_center_px;
    d["model_sigma_radius_px"] = n.model_sigma_radius_px;
    noise.append(d);
  }
  py::list curve;
  for (const ThrowCurvePoint& p : cal.curve) {
    py::dict d;
    d["throws"] = p.throws;
    d["position_sigma_mm"] = p.median_position_sigma_mm;
    d["angle_sigma_deg"] = p.median_angle_sigma_deg;
    d["clock_sigma_us"] = p.median_clock_sigma_us;
    d["radius_sigma_mm"] = p.radius_sigma_mm;
    curve.append(d);
  }
  py::dict out;
  out["cameras"] = cams;
  out["anchor"] = cal.cameras[static_cast<size_t>(cal.anchor)].name;
  out["radius_m"] = cal.radius_m;
  out["radius_sigma_m"] = cal.radius_sigma_m;
  out["radius_determined"] = cal.radius_determined;
  out["variance_factor"] = cal.variance_factor;
  out["noise"] = noise;
  out["throws_curve"] = curve;
  out["warnings"] = cal.warnings;
  out["rig_yaml"] = CalibrationFragment(study, cal);
  return out;
}

py::dict PyPredict(const PyStudy& s, const py::array_t<double>& observed, const py::object& t_s,
                 const std::vector<std::string>& models, const py::object& model_file) {
  RequireSphere(s, "predict");
  const Study& study = s.study();
  const auto x = observed.unchecked<2>();
  if (observed.ndim() != 2 || x.shape(1) != 3) {
    throw InputError({"observed", 0, 0}, "must be an (n, 3) array of positions in metres");
  }
  std::vector<double> times;
  if (!t_s.is_none()) {
    times = t_s.cast<std::vector<double>>();
    if (static_cast<py::ssize_t>(times.size()) != x.shape(0)) {
      throw InputError({"t_s", 0, 0}, "has " + std::to_string(times.size()) +
                                          " stamps for " + std::to_string(x.shape(0)) +
                                          " observed rows");
    }
  }
  // Every row, as predict --observed takes a file's: NaN rows are lost frames.
  std::vector<ObservedRow> rows;
  for (py::ssize_t k = 0; k < x.shape(0); ++k) {
    ObservedRow row;
    const Vec3 p(x(k, 0), x(k, 1), x(k, 2));
    if (!p.array().isNaN().any()) row.position_m = p;
    if (!times.empty()) row.t_s = times[static_cast<size_t>(k)];
    row.where = {(times.empty() ? "observed[" : "t_s[") + std::to_string(k) + "]", 0, 0};
    rows.push_back(row);
  }
  const ObservedTrackFile track = ObservedTrackOf(rows, study, {"observed", 0, 0});
  std::vector<ModelKind> kinds;
  for (const std::string& name : models) kinds.push_back(EnumArg<ModelKind>(name, "models"));
  std::optional<BiLstmPredictor> bilstm;
  for (ModelKind k : kinds) {
    if (NeedsDataset(k)) {
      throw InputError({"models", 0, 0}, "the " + std::string(ToString(k)) +
                                             " baseline needs a dataset: use the command line");
    }
    if (NeedsModelFile(k)) {
      if (model_file.is_none()) throw InputError({"model_file", 0, 0}, "bilstm needs model_file");
      bilstm = LoadModel(py::str(model_file).cast<std::string>(), study);
    }
  }
  const PredictorSet predictors = MakePredictors(kinds, study, nullptr, std::move(bilstm));
  FlightPrediction f;
  {
    py::gil_scoped_release release;
    f = PredictFlight(study, track, predictors, {"observed", 0, 0});
  }
  py::dict d;
  d["frames"] = f.frames;
  d["t_s"] = Vector(f.t_s);
  for (const ModelPrediction& p : f.models) {
    py::dict md;
    std::vector<double> future;
    for (const Vec3& v : p.track.future_m) future.insert(future.end(), {v.x(), v.y(), v.z()});
    md["future_m"] = Matrix(future, p.track.future_m.size(), 3);
    if (p.track.catch_m) md["catch_m"] = VecList(*p.track.catch_m);
    md["latency_ms"] = p.latency_ms;
    d[py::str(std::string(ToString(p.model)))] = md;
  }
  return d;
}

}  // namespace

PYBIND11_MODULE(throwcam, m) {
  m.doc() = "throwcam: camera networks for catching robots (the workflows of the throwcam tool)";
  m.attr("__version__") = std::string(Version());
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  error.attr("__doc__") =
      "A failure inside throwcam that is not the input's fault (a RuntimeError).";
  static py::object input_error = [&] {
    py::object base = py::reinterpret_borrow<py::object>(PyExc_ValueError);
    py::object e = py::reinterpret_steal<py::object>(
        PyErr_NewException("throwcam.InputError", py::make_tuple(error, base).ptr(), nullptr));
    e.attr("__doc__") =
        "Bad input: a study, calibration, plan, model or data file, or an argument. The message "
        "is the one line the command line prints (file:line:col and the field at fault). A "
        "ValueError and a throwcam.Error.";
    m.attr("InputError") = e;
    return e;
  }();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const ModelFileError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const FlightError& e) {
      PyErr_SetString(input_error.ptr(),
                      (std::string("the study's throws cannot be flown with its object, "
                                   "environment and launch values (") + e.what() + ")").c_str());
    } catch (const Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  py::class_<PyStudy>(m, "Study", "A loaded, validated study (load_study).")
      .def_property_readonly("name", [](const PyStudy& s) { return s.study().name; },
                             "the study's name (names its default output folder)")
      .def_property_readonly("seed", [](const PyStudy& s) { return s.study().seed; },
                             "the seed of every random draw")
      .def_property_readonly("cameras",
                             [](const PyStudy& s) {
                               std::vector<std::string> names;
                               for (const CameraSpec& c : s.study().cameras) names.push_back(c.name);
                               return names;
                             },
                             "the names of the study's cameras, in order")
      .def_property_readonly("warnings", [](const PyStudy& s) { return s.loaded.warnings; },
                             "what loading the study and its calibration files warned about")
      .def("to_yaml", [](const PyStudy& s) { return ResolvedStudyYaml(s.study()); },
           "every parameter after defaults, as study.resolved.yaml holds it")
      .def("to_dict", [](const PyStudy& s) { return FromYaml(YAML::Load(ResolvedStudyYaml(s.study()))); },
           "every parameter after defaults, as a dict load_study accepts")
      .def("__repr__", [](const PyStudy& s) { return "<throwcam.Study '" + s.study().name + "'>"; });

  m.def("load_study", &LoadStudyArg, py::arg("source"), py::arg("max_work") = kDefaultMaxWork,
        "A study from a YAML file's path or from a dict of its sections; InputError with "
        "file:line:col and the field at fault otherwise, or when it asks for more than max_work "
        "camera frames (throws x frames x cameras).");
  m.def("simulate", &PySimulate, py::arg("study"),
        "Fly the study's throws: one row per frame (throw, frame, t_s, position_m, "
        "velocity_m_s) and each throw's catch-plane crossing.");
  m.def("observe", &PyObserve, py::arg("study"), py::arg("cameras") = py::none(),
        py::arg("sensor") = "image", py::arg("threads") = 2, py::arg("throws") = -1,
        py::arg("first_throw") = 0, py::arg("rigs") = -1,
        "Watch the throws with the cameras (names; default all) through the image pipeline or "
        "the analytic sensor: the error of every frame and the paper's sums (Eq. 3.1-3.6); the "
        "analytic sensor also gives each frame's probability that the detector loses it. Where "
        "the study's rig is not ideal the throws are watched by `rigs` true rigs drawn within "
        "its tolerances (-1: its rig.draws) and reconstructed with the believed one.");
  m.def("grid", &PyGrid, py::arg("study"), py::arg("spacing_mm") = 0,
        py::arg("sensor") = "analytic", py::arg("threads") = 2,
        py::arg("max_work") = kDefaultMaxWork,
        "The paper's single-camera grid search (spacing_mm 0) or a dense grid; a dense grid of "
        "more than max_work camera frames (points x objective throws x frames) is refused.");
  m.def("plan", &PyPlan, py::arg("study"), py::arg("cameras") = 1, py::arg("aim") = py::none(),
        py::arg("global_search") = "ISRES", py::arg("local_search") = "SBPLX",
        py::arg("strategy") = py::none(), py::arg("global_evaluations") = 75,
        py::arg("local_evaluations") = 80, py::arg("starts") = 1,
        py::arg("validate_throws") = 20, py::arg("rounds") = 3, py::arg("threads") = 2,
        "Place cameras with NLopt on the analytic model, then validate through the image "
        "pipeline on fresh throws, searching again with a wider view margin when a frame is "
        "lost (as throwcam plan); 'validated' says whether the plan held.");
  m.def("network", &PyNetwork, py::arg("study"), py::arg("target_mm") = py::none(),
        py::arg("budget") = py::none(), py::arg("max_cameras") = -1,
        py::arg("validate_points") = -1, py::arg("validate_throws") = 10,
        py::arg("validate_rigs") = -1, py::arg("global_evaluations") = 75,
        py::arg("local_evaluations") = 80, py::arg("exhaustive") = false,
        py::arg("hardware") = std::vector<std::string>{},
        py::arg("lanes") = std::vector<std::string>{}, py::arg("threads") = 2,
        "throwcam network: the cheapest network of the study's catalogue that meets target_mm "
        "per frame on every lane (or the most accurate within budget), the front of price "
        "against error and each placed network validated lane by lane; -1: the study's.");
  m.def("scene_view", &PySceneView, py::arg("study"), py::arg("plan") = py::none(),
        "The scene of throwcam view as data: each camera's pose and, per frame of the nominal "
        "flight, whether the analytic model expects it to measure the ball (and why not), and "
        "each set's (the study's, a plan folder's) predicted error per frame.");
  m.def("subsets", &PySubsets, py::arg("study"), py::arg("min_size") = 2, py::arg("max_size") = 4,
        py::arg("sensor") = "analytic", py::arg("exhaustive_limit") = 5000,
        py::arg("threads") = 2, "Score the subsets of the study's cameras (the paper's Table 4).");
  m.def("analytic_error", &PyAnalyticError, py::arg("study"), py::arg("cameras"),
        "The analytic objective of a camera set: study camera names, or dicts with position_m "
        "and look_at_m (or yaw_deg, pitch_deg).");
  m.def("estimate", &PyEstimate, py::arg("study"), py::arg("detections"),
        "The online estimator (the ekf) on a detections.csv of track, frame by frame: after "
        "every frame its time t_s, its state (position, velocity), the catch point, its sigma in "
        "x and z (metres) and the catch time (NaN before it has an estimate). A t_s column in "
        "the file gives each camera's exposure stamp (jittered, per camera, frames dropped).");
  m.def("identify", &PyIdentify, py::arg("study"), py::arg("flights"), py::arg("align") = false,
        py::arg("lift") = true, py::arg("gravity") = true, py::arg("bounces") = false,
        py::arg("min_duration_s") = 0.3, py::arg("cross_validate") = false,
        "throwcam identify: the flight model fitted to recorded flights (Qualisys .json/.tsv, "
        "or .csv of t_s, x_m, y_m, z_m): each flight's fit (kind, start, launch, C_d, C_L, spin "
        "axis, gravity, residuals), the spreads across the launches, the study fragment "
        "(identified_yaml) and, with cross_validate, the predictors against the baselines on "
        "held-out halves of the launches.");
  m.def("calibrate_rig", &PyCalibrateRig, py::arg("study"), py::arg("images") = std::vector<std::string>{},
        py::arg("detections") = std::vector<std::string>{}, py::arg("intrinsics") = false,
        py::arg("anchor") = "", py::arg("detector_bias_px") = 0.01, py::arg("threads") = 2,
        "throwcam calibrate-rig: the rig refined from recorded throws (folders in track's "
        "layout, or track's detections.csv files): per camera each value refined with its "
        "sigma, whether the throws determined it, the residuals before and after; the ball's "
        "radius; the detector's noise measured; the sigmas after 1..n throws; the study "
        "fragment (rig_yaml) and the warnings.");
  m.def("predict", &PyPredict, py::arg("study"), py::arg("observed"), py::arg("t_s") = py::none(),
        py::arg("models") = std::vector<std::string>{"physics"},
        py::arg("model_file") = py::none(),
        "The next frames and the catch point from observed positions ((n, 3) metres; NaN rows "
        "are lost frames), every row used; t_s: each row's time stamp (default frame k at "
        "k / fps), which may jitter and skip frames but must increase.");
}
