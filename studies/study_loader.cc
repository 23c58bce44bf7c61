#include "studies/study_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "dynamics/cvode_integrator.h"
#include "dynamics/lane_frame.h"
#include "dynamics/rigid_body.h"
#include "imaging/sphere_projection.h"
#include "studies/backgrounds.h"
#include "studies/calibration_file.h"
#include "studies/plant_loader.h"
#include "studies/recorded_flights.h"
#include "studies/text_file.h"
#include "world/mesh_file.h"

namespace throwcam {
namespace {


std::string FixedText(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
  return buffer;
}

void CheckKeepOut(const CameraSpec& c, const std::vector<KeepOutBox>& keep_out,
                  const SourceLocation& where) {
  for (size_t k = 0; k < keep_out.size(); ++k) {
    const KeepOutBox& box = keep_out[k];
    if (box.Contains(c.position_m)) {
      throw InputError(where, "camera " + Quote(c.name) + " is inside keep-out " +
                                  Quote(box.name.empty() ? "planner.keep_out[" + std::to_string(k) + "]"
                                                         : box.name));
    }
  }
}

void ValidateCameras(LoadedStudy& loaded) {
  CheckCameraSpecs(loaded.study.cameras, loaded.study.planner.keep_out, "cameras",
                   [&](const std::string& path) { return loaded.study.Where(path); });
}

void ValidateFlightAndViews(LoadedStudy& loaded) {
  const Study& s = loaded.study;
  const Launch& l = s.launch.nominal;
  if (!(l.position_m.y() < s.capture.catch_plane_y_m)) {
    throw InputError(
        loaded.study.Where("capture.catch_plane_y_m"),
        "the catch plane y = " + FormatDouble(s.capture.catch_plane_y_m) +
            " m is not ahead of the launch point (y = " + FormatDouble(l.position_m.y()) + " m)");
  }
  if (!(l.speed_m_s - s.launch.jitter.speed_m_s > 0)) {
    throw InputError(loaded.study.Where("launch.jitter.speed_m_s"),
                     "jitter of the launch speed would allow speeds <= 0");
  }
  if (l.VelocityMS().y() <= 0) {
    throw InputError(loaded.study.Where("launch.azimuth_deg"),
                     "the launch does not head toward the catch plane (+Y)");
  }
  // Finely enough sampled to tell whether a camera sits in the ball's path. Values each in
  // range can still make a flight the integrator cannot follow (a feather-light ball in thick
  // air): that is the study's fault, reported as such.
  Trajectory flight;
  try {
    flight = NominalFlight(s, 10);
  } catch (const FlightError& e) {
    throw InputError(loaded.study.Where("launch"),
                     std::string("the nominal throw cannot be flown with these object, "
                                 "environment and launch values (") +
                         e.what() + ")");
  }
  if (!flight.catch_event) {
    loaded.warnings.push_back(loaded.study.Where("capture.catch_plane_y_m").ToString() +
                              ": warning: the nominal throw never reaches the catch plane");
  }
  std::vector<Vec3> path = flight.position_m;
  if (flight.catch_event) path.push_back(flight.catch_event->position_m);
  // Each network lane's nominal flight, in the plant: clear of its solids too.
  std::vector<LanePath> lanes;
  for (size_t i = 0; i < s.network.lanes.size(); ++i) {
    const Lane& lane = s.network.lanes[i];
    LanePath lp;
    lp.field = "network.lanes[" + std::to_string(i) + "]";
    lp.name = lane.name;
    Trajectory t;
    try {
      t = InPlant(lane.frame, NominalFlight(LaneStudy(s, lane), 10));
    } catch (const FlightError& e) {
      throw InputError(loaded.study.Where(lp.field),
                       "lane " + Quote(lane.name) + "'s nominal throw cannot be flown (" +
                           e.what() + ")");
    }
    lp.points = t.position_m;
    if (t.catch_event) lp.points.push_back(t.catch_event->position_m);
    lanes.push_back(std::move(lp));
  }
  BuildPlant(loaded, path, lanes);

  // The object's size: a sphere's radius, or the radius of the sphere that holds a part.
  double size = s.object.radius_m;
  if (s.object.shape) {
    const ShapeSpec& shape = *s.object.shape;
    size = shape.kind == ShapeKind::kCylinder ? std::hypot(shape.radius_m, 0.5 * shape.length_m)
           : shape.kind == ShapeKind::kBox    ? 0.5 * shape.edges_m.norm()
                                              : 0.0;
    if (s.part_mesh) {
      for (const Vec3& v : s.part_mesh->vertices) size = std::max(size, v.norm());
    }
  }
  const std::vector<Camera> cameras = s.MakeCameras();
  for (size_t i = 0; i < cameras.size(); ++i) {
    const std::string at = "cameras[" + std::to_string(i) + "]";
    const Vec3 centre = cameras[i].pose.Center();
    double nearest = INFINITY;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const Vec3 a = path[k];
      const Vec3 ab = path[k + 1] - a;
      const double t =
          std::clamp((centre - a).dot(ab) / std::max(ab.squaredNorm(), 1e-30), 0.0, 1.0);
      nearest = std::min(nearest, (a + t * ab - centre).norm());
    }
    if (nearest <= size) {
      throw InputError(loaded.study.Where(at + ".position_m"),
                       "camera " + Quote(cameras[i].name) + " is inside the " +
                           (s.object.shape ? "part's" : "ball's") + " path (" +
                           FixedText(nearest * 1000, 1) +
                           " mm from the nominal flight's centre line)");
    }
    // A camera that sees none of the flight is legal (planning studies list candidates).
    int seen = 0;
    for (int k = 0; k < flight.frames(); k += 10) {
      if (ProjectSphere(cameras[i], flight.position_m[static_cast<size_t>(k)], size)
              .Visible()) {
        ++seen;
      }
    }
    if (seen == 0) {
      loaded.warnings.push_back(loaded.study.Where(at).ToString() + ": warning: camera " +
                                Quote(cameras[i].name) + " sees none of the nominal flight");
    }
  }
}

// The plant section from its own file; its fields' places (in that file) join the study's.
void ReadPlantFile(Study& study, SourceMap& source) {
  if (source.fields.count("plant")) {
    throw InputError(source.At("plant_file"), "give either 'plant' or 'plant_file', not both");
  }
  const std::string path = study.PathInStudy(study.plant_file);
  SourceMap plant_source;
  plant_source.file = path;
  YAML::Node root;
  try {
    root = YAML::Load(ReadTextFile(path, "plant file"));
  } catch (const YAML::ParserException& e) {
    throw InputError(Locate(plant_source, e.mark), "YAML syntax error: " + e.msg);
  } catch (const InputError& e) {
    throw InputError(source.At("plant_file"), e.what());
  }
  PlantOptions plant;
  YamlReader::Load(root, plant, &plant_source);
  for (const auto& [field, where] : plant_source.fields) source.fields["plant." + field] = where;
  source.fields["plant"] = SourceLocation{path, 1, 1};
  study.plant = std::move(plant);
}

// The network's hardware catalogue from its file (its fields' places join the study's as
// "catalogue.*"), checked, with the study's prices in place.
void ReadCatalogueFile(Study& study, SourceMap& source) {
  const std::string path = study.PathInStudy(study.network.catalogue);
  SourceMap catalogue_source;
  catalogue_source.file = path;
  YAML::Node root;
  try {
    root = YAML::Load(ReadTextFile(path, "hardware catalogue"));
  } catch (const YAML::ParserException& e) {
    throw InputError(Locate(catalogue_source, e.mark), "YAML syntax error: " + e.msg);
  } catch (const InputError& e) {
    throw InputError(source.At("network.catalogue"), e.what());
  }
  auto catalogue = std::make_shared<HardwareCatalogue>();
  YamlReader::Load(root, *catalogue, &catalogue_source);
  const auto at = [&](const std::string& field) { return catalogue_source.At(field); };
  const auto unique = [&](const auto& items, const std::string& section) {
    std::set<std::string> names;
    for (size_t i = 0; i < items.size(); ++i) {
      if (!names.insert(items[i].name).second) {
        throw InputError(at(section + "[" + std::to_string(i) + "].name"),
                         Quote(items[i].name) + " is in the catalogue twice");
      }
    }
  };
  unique(catalogue->bodies, "bodies");
  unique(catalogue->lenses, "lenses");
  unique(catalogue->interfaces, "interfaces");
  const std::set<std::string> mounts = {"c", "cs", "s"};
  for (size_t i = 0; i < catalogue->bodies.size(); ++i) {
    const CameraBody& b = catalogue->bodies[i];
    const std::string p = "bodies[" + std::to_string(i) + "].";
    if (!catalogue->Interface(b.interface)) {
      throw InputError(at(p + "interface"), "body " + Quote(b.name) + " has interface " +
                                                Quote(b.interface) + ", which the catalogue's "
                                                "interfaces do not list");
    }
    if (!mounts.count(b.mount)) {
      throw InputError(at(p + "mount"), "mount " + Quote(b.mount) + " is not one of c, cs, s");
    }
    if (b.shutter == Shutter::kRolling && !(b.readout_s > 0)) {
      throw InputError(at(p + "readout_s"),
                       "body " + Quote(b.name) + " has a rolling shutter: give its readout_s");
    }
    if (b.shutter == Shutter::kGlobal && b.readout_s > 0) {
      throw InputError(at(p + "readout_s"),
                       "body " + Quote(b.name) + " has a global shutter, which has no readout");
    }
  }
  for (size_t i = 0; i < catalogue->lenses.size(); ++i) {
    if (!mounts.count(catalogue->lenses[i].mount)) {
      throw InputError(at("lenses[" + std::to_string(i) + "].mount"),
                       "mount " + Quote(catalogue->lenses[i].mount) + " is not one of c, cs, s");
    }
  }
  for (size_t i = 0; i < study.network.prices.size(); ++i) {
    std::string unknown;
    if (!catalogue->Override(study.network.prices[i], &unknown)) {
      throw InputError(source.At("network.prices[" + std::to_string(i) + "].name"),
                       Quote(unknown) + " is not a body, lens or interface of " + path);
    }
  }
  for (const auto& [field, where] : catalogue_source.fields) source.fields["catalogue." + field] = where;
  study.catalogue = std::move(catalogue);
}

LoadedStudy Parse(const std::string& text, const std::string& file_name,
                  const std::string& directory) {
  LoadedStudy loaded;
  auto source = std::make_shared<SourceMap>();
  source->file = file_name;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(Locate(*source, e.mark), "YAML syntax error: " + e.msg);
  }
  YamlReader::Load(root, loaded.study, source.get());
  loaded.study.directory = directory;
  if (!loaded.study.plant_file.empty()) ReadPlantFile(loaded.study, *source);
  if (!loaded.study.network.catalogue.empty()) ReadCatalogueFile(loaded.study, *source);
  if (const std::optional<std::string>& file = loaded.study.prediction.model_error) {
    // A file that is not there is the study's field's mistake; one that is wrong, its own.
    const std::string path = loaded.study.PathInStudy(*file);
    if (!std::filesystem::is_regular_file(path)) {
      throw InputError(source->At("prediction.model_error"), path + ": cannot read this file");
    }
    loaded.study.model_error = std::make_shared<const FlightModelError>(ReadModelError(path));
  }

  loaded.study.source = std::move(source);
  ValidateStudy(loaded);
  return loaded;
}

}  // namespace

namespace {

// Camera i's pose from its Kalibr chain: T_ci_c0 = T_ci_ci-1 ... T_c1_c0 after the pose of the
// study's camera that takes the chain's cam0. Written back as position and yaw/pitch/roll, so
// that the resolved study says where the camera is.
void PoseFromChain(LoadedStudy& loaded, size_t i) {
  Study& s = loaded.study;
  CameraSpec& c = s.cameras[i];
  const std::string at = "cameras[" + std::to_string(i) + "]";
  const std::string path = s.PathInStudy(*c.calibration_file);
  const std::vector<Calibration> chain = LoadKalibrChain(path);
  const Calibration& mine = ChainCamera(chain, c.calibration_camera.value_or(""), path);
  if (mine.index == 0) {
    throw InputError(s.Where(at + ".pose_from"),
                     "camera " + Quote(c.name) + " is the chain's cam0: its pose is the study's; "
                     "give it position_m and its aim instead of pose_from: chain");
  }
  const CameraSpec* anchor = nullptr;
  for (const CameraSpec& other : s.cameras) {
    if (&other == &c || other.pose_from == PoseFrom::kChain || !other.calibration_file) continue;
    if (s.PathInStudy(*other.calibration_file) != path) continue;
    const std::string which = other.calibration_camera.value_or("");
    if (which == "cam0" || which == "0") anchor = &other;
  }
  if (!anchor) {
    throw InputError(s.Where(at + ".pose_from"),
                     "camera " + Quote(c.name) + " takes its pose from the chain " + Quote(path) +
                         ", and no camera of the study takes its cam0 (calibration_camera: cam0)");
  }
  const CameraPose base = MakeCamera(*anchor, s.sensor).pose;
  Mat3 r = base.rotation;
  Vec3 t = base.translation;
  for (int k = 1; k <= mine.index; ++k) {
    const Calibration& link = chain[static_cast<size_t>(k)];
    if (!link.rotation_from_previous) {
      throw InputError({path, 0, 0}, Quote(link.camera + ".T_cn_cnm1") +
                                         " is missing: the chain cannot place " + Quote(c.name));
    }
    t = *link.rotation_from_previous * t + *link.translation_from_previous;
    r = *link.rotation_from_previous * r;
  }
  CameraPose pose;
  pose.rotation = r;
  pose.translation = t;
  const Vec3 angles = pose.YawPitchRollRad();
  c.position_m = pose.Center();
  c.look_at_m.reset();
  c.yaw_deg = RadToDeg(angles.x());
  c.pitch_deg = RadToDeg(angles.y());
  c.roll_deg = RadToDeg(angles.z());
  c.pose_from.reset();
  CheckKeepOut(c, s.planner.keep_out, s.Where(at + ".pose_from"));
}

void LoadCalibrations(LoadedStudy& loaded) {
  Study& s = loaded.study;
  for (size_t i = 0; i < s.cameras.size(); ++i) {
    CameraSpec& c = s.cameras[i];
    if (!c.calibration_file) {
      if (c.calibration_camera) {
        throw InputError(loaded.study.Where("cameras[" + std::to_string(i) + "].calibration_camera"),
                         "camera " + Quote(c.name) + " gives a calibration_camera but no calibration_file");
      }
      continue;
    }
    const std::string at = "cameras[" + std::to_string(i) + "].calibration_file";
    if (c.sensor) {
      throw InputError(loaded.study.Where(at),
                       "camera " + Quote(c.name) + " gives both a sensor and a calibration_file");
    }
    // Its errors name the calibration file, its line and field.
    const Calibration calibration =
        LoadCalibration(s.PathInStudy(*c.calibration_file), c.calibration_camera.value_or(""));
    c.calibrated = calibration.intrinsics;
    c.calibrated_sigma = calibration.sigma;
    for (const std::string& w : calibration.warnings) loaded.warnings.push_back(w);
  }
  for (size_t i = 0; i < s.cameras.size(); ++i) {
    if (s.cameras[i].pose_from == PoseFrom::kChain) PoseFromChain(loaded, i);
  }
}

void ValidateImaging(LoadedStudy& loaded) {
  const ImagingOptions& im = loaded.study.imaging;
  if (im.detector.median_kernel_px % 2 == 0) {
    throw InputError(loaded.study.Where("imaging.detector.median_kernel_px"),
                     "'imaging.detector.median_kernel_px' must be odd");
  }
  const NoiseModel& n = im.noise_model;
  if (n.radius_px.empty() || n.radius_px.size() != n.sigma_center_px.size() ||
      n.radius_px.size() != n.sigma_radius_px.size() ||
      (!n.bias_radius_px.empty() && n.bias_radius_px.size() != n.radius_px.size())) {
    throw InputError(loaded.study.Where("imaging.noise_model"),
                     "'imaging.noise_model' lists must be non-empty and of equal length");
  }
  for (size_t i = 1; i < n.radius_px.size(); ++i) {
    if (!(n.radius_px[i] > n.radius_px[i - 1])) {
      throw InputError(loaded.study.Where("imaging.noise_model.radius_px[" + std::to_string(i) + "]"),
                       "'imaging.noise_model.radius_px' must increase");
    }
  }
  if (n.off_axis_deg.size() != n.off_axis_factor.size()) {
    throw InputError(loaded.study.Where("imaging.noise_model.off_axis_factor"),
                     "'imaging.noise_model.off_axis_factor' must have one row per off_axis_deg (" +
                         std::to_string(n.off_axis_deg.size()) + "), got " +
                         std::to_string(n.off_axis_factor.size()));
  }
  for (size_t i = 1; i < n.off_axis_deg.size(); ++i) {
    if (!(n.off_axis_deg[i] > n.off_axis_deg[i - 1])) {
      throw InputError(
          loaded.study.Where("imaging.noise_model.off_axis_deg[" + std::to_string(i) + "]"),
          "'imaging.noise_model.off_axis_deg' must increase");
    }
  }
  // Background images must be there before any work (their content is read when used).
  if (!SeesThePlant(loaded.study)) {
    for (const CameraSpec& c : loaded.study.cameras) {
      const std::string path = BackgroundPath(loaded.study, c.name);
      if (!std::filesystem::is_regular_file(path)) {
        throw InputError(loaded.study.Where("imaging.render.background"),
                         "no background image " + path + " for camera " + Quote(c.name) +
                             " (give 'plant' or an image file per camera, {camera} standing "
                             "for its name)");
      }
    }
  }
  if (im.render.light_direction.norm() < 1e-9) {
    throw InputError(loaded.study.Where("imaging.render.light_direction"),
                     "'imaging.render.light_direction' must not be zero");
  }
}

void ValidateNetwork(LoadedStudy& loaded) {
  const Study& study = loaded.study;
  const NetworkOptions& n = study.network;
  std::set<std::string> names;
  for (size_t i = 0; i < n.lanes.size(); ++i) {
    const Lane& lane = n.lanes[i];
    const std::string path = "network.lanes[" + std::to_string(i) + "]";
    if (!names.insert(lane.name).second) {
      throw InputError(study.Where(path + ".name"), "lane name " + Quote(lane.name) + " is used twice");
    }
    const LaunchOptions& launch = lane.launch ? *lane.launch : study.launch;
    const double plane = lane.catch_plane_y_m.value_or(study.capture.catch_plane_y_m);
    if (!(launch.nominal.position_m.y() < plane)) {
      throw InputError(study.Where(path + (lane.catch_plane_y_m ? ".catch_plane_y_m" : ".launch")),
                       "lane " + Quote(lane.name) + " launches at y = " +
                           std::to_string(launch.nominal.position_m.y()) +
                           " m of its own frame, not before its catch plane y = " +
                           std::to_string(plane) + " m");
    }
  }
  if (!n.lanes.empty() && n.catalogue.empty()) {
    throw InputError(study.Where("network.lanes"),
                     "a network's lanes need its hardware: give 'network.catalogue'");
  }
}

void ValidatePlanner(LoadedStudy& loaded) {
  const PlannerOptions& p = loaded.study.planner;
  if (p.decision_frame > loaded.study.capture.frames) {
    throw InputError(loaded.study.Where("planner.decision_frame"),
                     "'planner.decision_frame' (" + std::to_string(p.decision_frame) +
                         ") is beyond the throw's last frame ('capture.frames' is " +
                         std::to_string(loaded.study.capture.frames) + ")");
  }
  if (!((p.box_max_m - p.box_min_m).array() > 0).all()) {
    throw InputError(loaded.study.Where("planner.box_max_m"),
                     "'planner.box_max_m' must exceed 'planner.box_min_m' on every axis");
  }
  for (size_t i = 0; i < p.keep_out.size(); ++i) {
    if (!((p.keep_out[i].max_m - p.keep_out[i].min_m).array() >= 0).all()) {
      throw InputError(loaded.study.Where("planner.keep_out[" + std::to_string(i) + "].max_m"),
                       "a keep-out box's max_m must not be below its min_m");
    }
  }
  for (size_t i = 0; i < p.mounts.size(); ++i) {
    const Mount& m = p.mounts[i];
    const std::string at = "planner.mounts[" + std::to_string(i) + "]";
    if (m.kind == MountKind::kPole) {
      if ((m.top_m - m.base_m).norm() < 1e-6) {
        throw InputError(loaded.study.Where(at + ".top_m"),
                         "a pole mount needs 'base_m' and a different 'top_m'");
      }
    } else if (m.edge_u_m.cross(m.edge_v_m).norm() < 1e-9) {
      throw InputError(loaded.study.Where(at + ".edge_v_m"),
                       "a rect mount needs 'corner_m' and two edges, 'edge_u_m' and 'edge_v_m', "
                       "that are not zero nor parallel");
    }
  }
}

// The prediction cameras are study cameras: a name that is not one is the field's error.
void ValidatePrediction(LoadedStudy& loaded) {
  const Study& s = loaded.study;
  const std::vector<std::string>& names = s.prediction.cameras;
  for (size_t i = 0; i < names.size(); ++i) {
    const bool known = std::any_of(s.cameras.begin(), s.cameras.end(),
                                   [&](const CameraSpec& c) { return c.name == names[i]; });
    if (!known) {
      throw InputError(s.Where("prediction.cameras[" + std::to_string(i) + "]"),
                       UnknownCameraMessage(s, names[i]));
    }
  }
}

}  // namespace

std::string UnknownCameraMessage(const Study& study, const std::string& name) {
  std::string known;
  for (const CameraSpec& c : study.cameras) known += (known.empty() ? "" : ", ") + c.name;
  return "no camera named " + Quote(name) + " in the study (cameras: " +
         (known.empty() ? "none" : known) + ")";
}

// The rig's per-camera tolerances name study cameras, each once; the ball's radius tolerance
// leaves it a radius.
void ValidateRig(const LoadedStudy& loaded) {
  const Study& s = loaded.study;
  std::set<std::string> named;
  for (size_t i = 0; i < s.rig.cameras.size(); ++i) {
    const std::string& name = s.rig.cameras[i].name;
    const std::string at = "rig.cameras[" + std::to_string(i) + "].name";
    if (!named.insert(name).second) {
      throw InputError(s.Where(at), "camera " + Quote(name) + " has two entries in rig.cameras");
    }
    if (std::none_of(s.cameras.begin(), s.cameras.end(),
                     [&](const CameraSpec& c) { return c.name == name; })) {
      throw InputError(s.Where(at), UnknownCameraMessage(s, name));
    }
    const std::optional<std::vector<double>>& d = s.rig.cameras[i].distortion_sigma;
    if (d && d->size() > 8) {
      throw InputError(s.Where("rig.cameras[" + std::to_string(i) + "].distortion_sigma"),
                       "at most 8 distortion coefficients (OpenCV's), found " +
                           std::to_string(d->size()));
    }
  }
  if (s.rig.intrinsics.distortion_sigma.size() > 8) {
    throw InputError(s.Where("rig.intrinsics.distortion_sigma"),
                     "at most 8 distortion coefficients (OpenCV's), found " +
                         std::to_string(s.rig.intrinsics.distortion_sigma.size()));
  }
  if (!(4.0 * s.rig.object.radius_sigma_m < s.object.radius_m)) {
    throw InputError(s.Where("rig.object.radius_sigma_m"),
                     "a radius sigma of " + FormatDouble(s.rig.object.radius_sigma_m) +
                         " m leaves the ball of " + FormatDouble(s.object.radius_m) +
                         " m no radius in drawn rigs: give less than a quarter of it");
  }
}

// object.shape: the fields its kind needs, none it does not, its colours, and a mesh that is
// a closed solid.
void ValidateShape(LoadedStudy& loaded) {
  Study& s = loaded.study;
  if (!s.object.shape) return;
  const ShapeSpec& shape = *s.object.shape;
  const std::string at = "object.shape";
  const auto given = [&](const std::string& field) {
    return s.source && s.source->fields.count(at + "." + field) > 0;
  };
  // A field of another kind, given with a value of its own (a resolved study writes every
  // field at its default: those are no one's).
  const ShapeSpec defaults;
  const std::map<std::string, bool> set = {
      {"radius_m", shape.radius_m != defaults.radius_m},
      {"length_m", shape.length_m != defaults.length_m},
      {"edges_m", shape.edges_m != defaults.edges_m},
      {"file", shape.file != defaults.file},
      {"scale", shape.scale != defaults.scale}};
  const auto refuse_fields = [&](std::initializer_list<const char*> fields, const char* kind) {
    for (const char* f : fields) {
      if (given(f) && set.at(f)) {
        throw InputError(s.Where(at + "." + f), Quote(at + "." + f) + " is not a field of a " +
                                                    std::string(kind) + " part");
      }
    }
  };
  const auto positive = [&](double value, const char* field, const char* what) {
    if (!(value > 0)) {
      throw InputError(given(field) ? s.Where(at + "." + field) : s.Where(at),
                       "a " + std::string(ToString(shape.kind)) + " part needs " + what + " > 0" +
                           (given(field) ? "" : std::string(" ('") + field + "' is missing)"));
    }
  };
  int faces = 1;
  switch (shape.kind) {
    case ShapeKind::kCylinder:
      refuse_fields({"edges_m", "file", "scale"}, "cylinder");
      positive(shape.radius_m, "radius_m", "its radius_m");
      positive(shape.length_m, "length_m", "its length_m");
      faces = 3;
      break;
    case ShapeKind::kBox:
      refuse_fields({"radius_m", "length_m", "file", "scale"}, "box");
      positive(shape.edges_m.minCoeff(), "edges_m", "every one of its edges_m");
      faces = 6;
      break;
    case ShapeKind::kMesh: {
      refuse_fields({"radius_m", "length_m", "edges_m"}, "mesh");
      if (shape.file.empty()) throw InputError(s.Where(at), "a mesh part needs its 'file'");
      TriangleMesh mesh;
      try {
        mesh = LoadMeshFile(s.PathInStudy(shape.file));
      } catch (const MeshError& e) {
        throw InputError(s.Where(at + ".file"), e.what());
      }
      for (Vec3& v : mesh.vertices) v *= shape.scale;
      MeshMassProperties mass;
      try {
        mass = MeshMass(mesh.vertices, mesh.triangles, 1.0);
      } catch (const Error& e) {
        throw InputError(s.Where(at + ".file"),
                         "the mesh " + Quote(shape.file) + " is not a closed solid: " + e.what());
      }
      // The body frame: the centre of mass, the principal axes.
      for (Vec3& v : mesh.vertices) v = mass.principal_axes.transpose() * (v - mass.centre_of_mass_m);
      faces = static_cast<int>(mesh.triangles.size());
      s.part_mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
      break;
    }
  }
  const bool one_for_all = shape.kind == ShapeKind::kMesh && shape.face_colors_rgb.size() == 1;
  if (!shape.face_colors_rgb.empty() && !one_for_all &&
      static_cast<int>(shape.face_colors_rgb.size()) != faces) {
    throw InputError(s.Where(at + ".face_colors_rgb"),
                     "a " + std::string(ToString(shape.kind)) + " part takes " +
                         std::to_string(faces) + (faces == 1 ? " colour" : " colours") +
                         (shape.kind == ShapeKind::kMesh ? " (one per triangle of its file) or one"
                                                         : "") +
                         " (found " + std::to_string(shape.face_colors_rgb.size()) + ")");
  }
}

void ValidateStudy(LoadedStudy& loaded) {
  // The model knows the detector's largest radius: a ball nearer than that is not measured.
  loaded.study.imaging.noise_model.max_radius_px = loaded.study.imaging.detector.max_radius_px;
  ValidateShape(loaded);
  ValidateCameras(loaded);
  ValidateRig(loaded);
  LoadCalibrations(loaded);
  ValidateImaging(loaded);
  ValidatePlanner(loaded);
  ValidateNetwork(loaded);
  ValidatePrediction(loaded);
  ValidateFlightAndViews(loaded);
}

void CheckCameraSpecs(const std::vector<CameraSpec>& cameras,
                      const std::vector<KeepOutBox>& keep_out, const std::string& section,
                      const std::function<SourceLocation(const std::string&)>& where) {
  std::set<std::string> names;
  for (size_t i = 0; i < cameras.size(); ++i) {
    const CameraSpec& c = cameras[i];
    const std::string path = section + "[" + std::to_string(i) + "]";
    if (!names.insert(c.name).second) {
      throw InputError(where(path + ".name"), "camera name " + Quote(c.name) + " is used twice");
    }
    auto given = [&](const char* field) { return where(path + "." + field).line > 0; };
    if (c.pose_from == PoseFrom::kChain) {
      if (!c.calibration_file) {
        throw InputError(where(path + ".pose_from"),
                         "camera " + Quote(c.name) + " takes its pose from a chain: give the Kalibr "
                         "camchain as its calibration_file");
      }
      for (const char* field : {"position_m", "look_at_m", "yaw_deg", "pitch_deg", "roll_deg"}) {
        if (given(field)) {
          throw InputError(where(path + "." + field),
                           "camera " + Quote(c.name) + " takes its pose from the chain (pose_from: "
                           "chain): give no " + field);
        }
      }
      continue;
    }
    if (!given("position_m")) {
      throw InputError(where(path), "camera " + Quote(c.name) + " needs position_m");
    }
    const bool has_angles = c.yaw_deg.has_value() || c.pitch_deg.has_value();
    if (c.look_at_m && has_angles) {
      throw InputError(
          where(path + ".look_at_m"),
          "camera " + Quote(c.name) + " gives both look_at_m and yaw_deg/pitch_deg; give one");
    }
    if (!c.look_at_m && !(c.yaw_deg && c.pitch_deg)) {
      throw InputError(where(path),
                       "camera " + Quote(c.name) + " needs look_at_m, or yaw_deg and pitch_deg");
    }
    CheckKeepOut(c, keep_out, where(path + ".position_m"));
    if (c.look_at_m && (*c.look_at_m - c.position_m).norm() < 1e-9) {
      throw InputError(where(path + ".look_at_m"),
                       "camera " + Quote(c.name) + " is placed at its own look-at point");
    }
  }
}

LoadedStudy LoadStudy(const std::string& path) {
  const std::string text = ReadTextFile(path, "study file");
  const std::string directory = std::filesystem::path(path).parent_path().string();
  return Parse(text, path, directory.empty() ? "." : directory);
}

LoadedStudy LoadStudyFromString(const std::string& text, const std::string& file_name) {
  return Parse(text, file_name, ".");
}

std::string ResolvedStudyYaml(const Study& study) {
  Study copy = study;
  copy.plant_file.clear();  // the plant is written out in full
  return "# Every parameter of the study after defaults, as throwcam ran it.\n" +
         YamlWriter::Write(copy);
}

}  // namespace throwcam
