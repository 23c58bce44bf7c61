// Studies for the workflow tests: the paper's scene as committed, with a few throws.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "studies/study_loader.h"
#include "tests/ideal_rig.h"

namespace throwcam {

// With the ideal rig unless `real_rig` (the scene's own).
inline std::string PaperSceneText(int throws, bool real_rig = false) {
  std::ifstream in(std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/scene.yaml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("throws: 50"), 10, "throws: " + std::to_string(throws));
  const std::string lab = "plant_file: lab.yaml";
  text.replace(text.find(lab), lab.size(),
               "plant_file: " + std::string(THROWCAM_SOURCE_DIR) + "/studies/paper/lab.yaml");
  return real_rig ? text : WithIdealRig(text);
}

inline Study PaperScene(int throws, const std::string& extra = "") {
  return LoadStudyFromString(PaperSceneText(throws) + extra, "scene.yaml").study;
}

}  // namespace throwcam
