#include "studies/command_support.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "dynamics/cvode_integrator.h"

namespace throwcam {

LoadedStudy LoadForCommand(const CommonArgs& args) {
  LoadedStudy loaded = LoadStudy(args.study_path);
  if (!args.quiet) {
    for (const std::string& w : loaded.warnings) std::cerr << w << "\n";
  }
  return loaded;
}

std::filesystem::path OutputPathFor(const CommonArgs& args, const Study& study,
                                    const std::string& command) {
  if (!args.out_dir.empty()) return args.out_dir;
  return std::filesystem::path("runs") / study.name / command;
}

std::filesystem::path PrepareCheckpoint(const OutputDir& out, const std::string& resolved,
                                        bool resume) {
  namespace fs = std::filesystem;
  const fs::path dir = out.final_path().string() + ".checkpoint";
  const fs::path stamp = dir / "study.resolved.yaml";
  if (resume && fs::exists(stamp)) {
    std::ifstream in(stamp, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (text.str() != resolved) {
      throw InputError(SourceLocation{dir.string(), 0, 0},
                       "this checkpoint is of another study; remove it, or run without --resume "
                       "to start afresh");
    }
    return dir;
  }
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(stamp, std::ios::binary) << resolved;
  return dir;
}

void WriteStandardFiles(const OutputDir& out, const Study& study, const nlohmann::json& summary) {
  out.WriteText("study.resolved.yaml", ResolvedStudyYaml(study));
  out.WriteText("summary.json", summary.dump(2) + "\n");
}

std::vector<int> SelectCameras(const Study& study, const std::string& names) {
  std::vector<int> out;
  if (names.empty()) {
    for (size_t i = 0; i < study.cameras.size(); ++i) out.push_back(static_cast<int>(i));
  } else {
    std::stringstream list(names);
    for (std::string name; std::getline(list, name, ',');) {
      int found = -1;
      for (size_t i = 0; i < study.cameras.size(); ++i) {
        if (study.cameras[i].name == name) found = static_cast<int>(i);
      }
      if (found < 0) {
        std::string known;
        for (const CameraSpec& c : study.cameras) known += (known.empty() ? "" : ", ") + c.name;
        throw InputError(SourceLocation{"--cameras", 0, 0},
                         "no camera named '" + name + "' in the study (cameras: " + known + ")");
      }
      out.push_back(found);
    }
  }
  if (out.empty()) {
    throw InputError(SourceLocation{"--cameras", 0, 0}, "the study has no cameras to observe with");
  }
  return out;
}

std::vector<Trajectory> ObjectiveThrows(const Study& study) {
  CvodeIntegrator integrator;
  std::vector<Trajectory> out;
  const int n = std::min(study.planner.objective_throws, study.launch.throws);
  for (int i = 0; i < n; ++i) {
    out.push_back(integrator.Fly(
        DrawThrow(study.launch, study.object, static_cast<std::uint64_t>(study.seed), i),
        study.environment, study.capture));
  }
  return out;
}

TrajectoryObjective MakeObjective(const Study& study) {
  NoiseModel noise = study.imaging.noise_model;
  noise.border_margin_px = std::max(noise.border_margin_px, study.planner.view_margin_px);
  return TrajectoryObjective(ObjectiveThrows(study), study.object.radius_m, noise,
                             study.planner.lost_frame_penalty_mm);
}

}  // namespace throwcam
