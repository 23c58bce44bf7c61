#include "studies/plan_file.h"

#include <filesystem>

#include "studies/study_loader.h"
#include "studies/text_file.h"
#include "studies/yaml_archive.h"

namespace throwcam {
std::vector<CameraSpec> LoadPlanCameras(const std::string& plan_dir, const Study& study) {
  namespace fs = std::filesystem;
  const fs::path path = fs::is_directory(plan_dir) ? fs::path(plan_dir) / "plan.yaml"
                                                   : fs::path(plan_dir);
  return ParsePlanCameras(ReadTextFile(path, "plan file", 1u << 20), path.string(), study);
}

std::vector<CameraSpec> ParsePlanCameras(const std::string& text, const std::string& name,
                                         const Study& study) {
  SourceMap source;
  source.file = name;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(Locate(source, e.mark), "YAML syntax error: " + e.msg);
  }
  PlanCamerasSection plan;
  YamlReader::Load(root, plan, &source);
  if (plan.cameras.empty()) throw InputError(source.At("cameras"), "the plan has no cameras");
  CheckCameraSpecs(plan.cameras, study.planner.keep_out, "cameras",
                   [&](const std::string& field) { return source.At(field); });
  for (size_t i = 0; i < plan.cameras.size(); ++i) {
    for (const CameraSpec& s : study.cameras) {
      if (s.name == plan.cameras[i].name) {
        throw InputError(source.At("cameras[" + std::to_string(i) + "].name"),
                         "camera name " + Quote(s.name) + " is also a camera of the study " +
                             Quote(study.name));
      }
    }
    if (plan.cameras[i].calibration_file) {
      throw InputError(source.At("cameras[" + std::to_string(i) + "].calibration_file"),
                       "a plan's cameras take the study's sensor; give no calibration_file");
    }
  }
  return plan.cameras;
}

}  // namespace throwcam
