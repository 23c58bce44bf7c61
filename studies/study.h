// The study file as plain structs. Each section's fields are declared once, in Serialize().
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "core/params.h"
#include "core/types.h"
#include "dynamics/launch.h"
#include "dynamics/model_error.h"
#include "dynamics/object.h"
#include "dynamics/trajectory.h"
#include "imaging/camera.h"
#include "imaging/imaging_options.h"
#include "imaging/rig.h"
#include "imaging/sensor.h"
#include "planner/gripper.h"
#include "planner/hardware.h"
#include "planner/network_options.h"
#include "planner/planner_options.h"
#include "prediction/prediction_options.h"
#include "world/plant.h"
#include "world/world.h"
#include "studies/study_error.h"

namespace throwcam {

// Where a camera's pose comes from: the study's position and aim, or a Kalibr chain's
// extrinsics relative to the chain's camera 0 (whose pose is the study's).
enum class PoseFrom { kStudy, kChain };
template <>
struct EnumNames<PoseFrom> {
  static constexpr std::array<std::pair<PoseFrom, std::string_view>, 2> kNames = {
      {{PoseFrom::kStudy, "study"}, {PoseFrom::kChain, "chain"}}};
};

// A camera as the study file gives it: a position and either a look-at point or yaw/pitch.
struct CameraSpec {
  std::string name;
  Vec3 position_m = Vec3::Zero();
  std::optional<Vec3> look_at_m;
  std::optional<double> yaw_deg;    // from +Y toward +X
  std::optional<double> pitch_deg;  // above the X-Y plane
  double roll_deg = 0.0;
  std::optional<SensorOptions> sensor;  // default: the study's sensor
  // A calibration file (OpenCV, ROS camera_info or a Kalibr camchain: calibration_file.h):
  // its intrinsics and lens replace the sensor's ideal ones.
  std::optional<std::string> calibration_file;
  std::optional<std::string> calibration_camera;  // a Kalibr chain's camera: cam1, or 1
  // chain: the pose from the Kalibr chain (T_cn_cnm1 ... T_c1_c0) after the pose of the study's
  // camera that takes the chain's cam0. The loader turns it into position and yaw/pitch/roll.
  std::optional<PoseFrom> pose_from;
  // The intrinsics read from calibration_file by the loader (not a field of the study file).
  std::optional<Intrinsics> calibrated;
  // What that file reports of its intrinsics' own uncertainty, where it does (not a field).
  std::optional<ReportedIntrinsicSigma> calibrated_sigma;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec().Required(), "unique camera name");
    a.Field("position_m", position_m, Spec(),
            "camera centre in the world frame (required, unless pose_from: chain)");
    a.Field("look_at_m", look_at_m, Spec(), "point the optical axis goes through");
    a.Field("yaw_deg", yaw_deg, Spec().InRange(-360, 360),
            "heading of the optical axis from +Y toward +X (instead of look_at_m)");
    a.Field("pitch_deg", pitch_deg, Spec().InRange(-90, 90),
            "elevation of the optical axis (instead of look_at_m)");
    a.Field("roll_deg", roll_deg, Spec().InRange(-360, 360), "roll about the optical axis");
    a.Field("sensor", sensor, Spec(), "this camera's own sensor");
    a.Field("calibration_file", calibration_file, Spec(),
            "this camera's intrinsics and lens: an OpenCV calibration, a ROS camera_info YAML "
            "or a Kalibr camchain (relative to the study file)");
    a.Field("calibration_camera", calibration_camera, Spec(),
            "the camera of a Kalibr camchain, by name (cam1) or index (1)");
    a.Field("pose_from", pose_from, Spec(),
            "study (default) or chain: the pose from the Kalibr camchain's extrinsics, relative "
            "to the study's camera that takes the chain's cam0");
  }
};

struct Study {
  std::string name = "study";
  std::int64_t seed = 0;
  ObjectProperties object;
  Environment environment;
  LaunchOptions launch;
  CaptureOptions capture;
  SensorOptions sensor;
  std::vector<CameraSpec> cameras;
  ImagingOptions imaging;
  RigOptions rig;
  PlannerOptions planner;
  PredictionOptions prediction;
  PlantOptions plant;
  std::string plant_file;  // a YAML file of the plant section, relative to the study
  NetworkOptions network;
  std::optional<GripperSpec> gripper;  // a part's catch (object.shape); empty: none given
  // The network's hardware catalogue, read by the loader from network.catalogue with the
  // study's prices in place (not a field; empty without one).
  std::shared_ptr<const HardwareCatalogue> catalogue;
  // The flight model's error field, read by the loader from prediction.model_error (not a
  // field; empty without one).
  std::shared_ptr<const FlightModelError> model_error;
  std::string directory;  // of the study file: relative paths in it start here (not a field)
  // Where each field came from, for errors found after loading (not a field).
  std::shared_ptr<const SourceMap> source;
  // object.shape's mesh in metres about its centre of mass, read by the loader (not a field;
  // empty without a mesh part).
  std::shared_ptr<const TriangleMesh> part_mesh;
  // The plant as one 3-D world, built by the loader (not a field).
  std::shared_ptr<const World> world;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("name", name, Spec(), "study name (names the default output folder)");
    a.Field("seed", seed, Spec().InRange(0, 9.0e15), "seed of every random draw");
    a.Field("object", object, Spec().Required(), "the thrown sphere");
    a.Field("environment", environment, Spec(), "gravity and air");
    a.Field("launch", launch, Spec().Required(), "nominal launch, jitter, number of throws");
    a.Field("capture", capture, Spec().Required(), "frame rate, frames, catch plane");
    a.Field("sensor", sensor, Spec().Required(), "sensor shared by all cameras");
    a.Field("cameras", cameras, Spec(), "the cameras");
    a.Field("imaging", imaging, Spec(), "rendering, detection, reconstruction, noise model");
    a.Field("rig", rig, Spec(),
            "the real rig's tolerances: calibration, clocks, the object (or 'ideal': none, the "
            "true rig the believed one)");
    a.Field("planner", planner, Spec(), "search box, keep-outs, clearances, objective");
    a.Field("prediction", prediction, Spec(), "catch-point prediction: dataset and models");
    a.Field("plant", plant, Spec(),
            "the 3-D plant the cameras see and that blocks their view: floor, walls, boxes, "
            "cylinders, meshes");
    a.Field("plant_file", plant_file, Spec(),
            "a YAML file holding the plant section instead (shared by several studies)");
    a.Field("network", network, Spec(),
            "a whole network: the hardware catalogue, the plant's lanes, target and budget");
    a.Field("gripper", gripper, Spec(),
            "a part's catch (object.shape): the gripper's position and orientation tolerances");
  }

  // Cameras built from their specs (look-at or yaw/pitch pose, own or shared sensor, or the
  // intrinsics of their calibration file, which must have been loaded: see study_loader.h).
  std::vector<Camera> MakeCameras() const;
  // The file:line:col of a field by its dotted path ("prediction.cameras[1]"), for errors
  // about it found after loading; the study's file alone for a field it does not give.
  SourceLocation Where(const std::string& path) const;
  const SensorOptions& SensorOf(const CameraSpec& spec) const {
    return spec.sensor ? *spec.sensor : sensor;
  }
  // Resolves a path given in the study file.
  std::string PathInStudy(const std::string& path) const;
};

// The nominal throw (no jitter), sampled `oversample` times per frame interval: for
// clearances, visibility checks and candidate filters.
Trajectory NominalFlight(const Study& study, int oversample);

// The study as one of its network lanes sees it: the lane's launch, catch plane and frames (its
// flights flown in the lane's own frame).
Study LaneStudy(const Study& study, const Lane& lane);

Camera MakeCamera(const CameraSpec& spec, const SensorOptions& shared_sensor);

}  // namespace throwcam
