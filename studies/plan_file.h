// The cameras of a plan folder (plan.yaml, as `throwcam plan` writes it), for the commands that
// show or export a plan beside its study.
#pragma once

#include <string>
#include <vector>

#include "studies/study.h"

namespace throwcam {

// plan.yaml: a study's cameras section on its own (written by plan, read by view and export).
struct PlanCamerasSection {
  std::vector<CameraSpec> cameras;
  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("cameras", cameras, Spec().Required(), "the planned cameras");
  }
};

// The cameras section of `plan_dir`/plan.yaml (or of that file when `plan_dir` is one), checked
// as a study's cameras are. InputError "plan.yaml:line:col: message" for a bad file or field, a
// plan without cameras, or a camera whose name the study's cameras already use.
std::vector<CameraSpec> LoadPlanCameras(const std::string& plan_dir, const Study& study);
// The same from text (for tests and fuzzing); `name` names the file in messages.
std::vector<CameraSpec> ParsePlanCameras(const std::string& text, const std::string& name,
                                         const Study& study);

}  // namespace throwcam
