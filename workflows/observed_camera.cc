#include "workflows/observed_camera.h"

#include "studies/backgrounds.h"
#include "studies/study_loader.h"

namespace throwcam {

std::vector<ObservedCamera> StudyCameras(const Study& study) {
  const std::vector<Camera> cameras = study.MakeCameras();
  std::vector<ObservedCamera> out;
  for (size_t i = 0; i < cameras.size(); ++i) {
    out.push_back({cameras[i], static_cast<int>(i),
                   study.SensorOf(study.cameras[i]).noise_sigma_dn, PlantView()});
  }
  return out;
}

std::vector<ObservedCamera> SelectCameras(const Study& study, const std::vector<std::string>& names,
                                          const std::function<SourceLocation(size_t)>& where) {
  const std::vector<ObservedCamera> all = StudyCameras(study);
  std::vector<ObservedCamera> out;
  for (size_t n = 0; n < names.size(); ++n) {
    bool found = false;
    for (const ObservedCamera& c : all) {
      if (c.camera.name != names[n]) continue;
      out.push_back(c);
      found = true;
      break;
    }
    if (!found) throw InputError(where(n), UnknownCameraMessage(study, names[n]));
  }
  return out;
}

ObservedCamera CandidateCamera(const Study& study, Camera camera, int study_index) {
  return {std::move(camera), study_index, study.sensor.noise_sigma_dn, PlantView()};
}

void AttachViews(const Study& study, std::vector<ObservedCamera>& cameras) {
  for (ObservedCamera& c : cameras) {
    if (c.view.image.empty()) c.view = ViewFor(study, c.camera);
  }
}

std::vector<Camera> CamerasOf(const std::vector<ObservedCamera>& cameras) {
  std::vector<Camera> out;
  for (const ObservedCamera& c : cameras) out.push_back(c.camera);
  return out;
}

SceneModel StudyScene(const Study& study) {
  SceneModel scene;
  scene.world = study.world;
  scene.light_direction = study.imaging.render.light_direction;
  scene.ambient = study.imaging.render.ambient;
  const auto& rgb = study.object.color_rgb;
  scene.ball_rgb = Vec3(rgb[0], rgb[1], rgb[2]);
  scene.change_threshold_dn = study.imaging.detector.change_threshold_dn;
  scene.noise_sigma_dn = study.sensor.noise_sigma_dn;
  return scene;
}

SceneModel SceneFor(const Study& study, const std::vector<ObservedCamera>& cameras) {
  SceneModel scene = StudyScene(study);
  for (const ObservedCamera& c : cameras) scene.camera_noise_dn.push_back(c.noise_sigma_dn);
  return scene;
}

std::vector<std::string> NamesOf(const std::vector<ObservedCamera>& cameras) {
  std::vector<std::string> out;
  for (const ObservedCamera& c : cameras) out.push_back(c.camera.name);
  return out;
}

RigBudget BudgetFor(const Study& study, const std::vector<Camera>& cameras) {
  RigBudget budget;
  const double fps = study.capture.fps;
  for (const Camera& camera : cameras) {
    const CameraSpec* spec = nullptr;
    for (const CameraSpec& c : study.cameras) {
      if (c.name == camera.name) spec = &c;
    }
    const ReportedIntrinsicSigma* reported =
        spec && spec->calibrated_sigma ? &*spec->calibrated_sigma : nullptr;
    budget.cameras.push_back(
        ToleranceOf(study.rig, spec ? spec->name : "", fps, reported, &camera.intrinsics));
    budget.names.push_back(camera.name);
  }
  budget.fallback = ToleranceOf(study.rig, "", fps);
  budget.radius_sigma_m = study.rig.object.radius_sigma_m;
  budget.out_of_roundness_m = study.rig.object.out_of_roundness_m;
  return budget;
}

RigBudget BudgetFor(const Study& study, const std::vector<ObservedCamera>& cameras) {
  return BudgetFor(study, CamerasOf(cameras));
}

}  // namespace throwcam
