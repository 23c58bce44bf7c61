#include "studies/command_support.h"

#include <iostream>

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

void WriteStandardFiles(const OutputDir& out, const Study& study, const nlohmann::json& summary) {
  out.WriteText("study.resolved.yaml", ResolvedStudyYaml(study));
  out.WriteText("summary.json", summary.dump(2) + "\n");
}

}  // namespace throwcam
