#include "studies/study.h"

#include "core/check.h"
#include "dynamics/cvode_integrator.h"

namespace throwcam {

Camera MakeCamera(const CameraSpec& spec, const SensorOptions& shared_sensor) {
  Camera camera;
  camera.name = spec.name;
  camera.intrinsics =
      spec.calibrated ? *spec.calibrated
                      : Intrinsics::Ideal(spec.sensor ? *spec.sensor : shared_sensor);
  const double roll = DegToRad(spec.roll_deg);
  if (spec.look_at_m) {
    camera.pose = CameraPose::LookAt(spec.position_m, *spec.look_at_m, roll);
  } else {
    THROWCAM_CHECK(spec.yaw_deg && spec.pitch_deg, "camera", spec.name,
                   "needs look_at_m or yaw_deg and pitch_deg");
    camera.pose = CameraPose::FromYawPitch(spec.position_m, DegToRad(*spec.yaw_deg),
                                           DegToRad(*spec.pitch_deg), roll);
  }
  return camera;
}

std::vector<Camera> Study::MakeCameras() const {
  std::vector<Camera> out;
  out.reserve(cameras.size());
  for (const CameraSpec& spec : cameras) out.push_back(MakeCamera(spec, sensor));
  return out;
}

SourceLocation Study::Where(const std::string& path) const {
  if (!source) return SourceLocation{"study '" + name + "'", 0, 0};
  return source->At(path);
}

Trajectory NominalFlight(const Study& study, int oversample) {
  CaptureOptions dense = study.capture;
  dense.fps = study.capture.fps * oversample;
  dense.frames = (study.capture.frames - 1) * oversample + 1;
  CvodeIntegrator integrator;
  Throw nominal;
  nominal.launch = study.launch.nominal;
  nominal.object = study.object;
  return integrator.Fly(nominal, study.environment, dense);
}

Study LaneStudy(const Study& study, const Lane& lane) {
  Study s = study;
  if (lane.launch) s.launch = *lane.launch;
  if (lane.catch_plane_y_m) s.capture.catch_plane_y_m = *lane.catch_plane_y_m;
  if (lane.frames) s.capture.frames = *lane.frames;
  return s;
}

std::string Study::PathInStudy(const std::string& path) const {
  if (path.empty() || path[0] == '/' || directory.empty()) return path;
  return directory + "/" + path;
}

}  // namespace throwcam
