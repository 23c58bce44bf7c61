// What every command shares: loading the study with its warnings, the output folder's name,
// and summary.json writing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "studies/commands.h"
#include "studies/output_dir.h"
#include "studies/study_loader.h"

namespace throwcam {

// Loads the study and prints its warnings to stderr (unless quiet).
LoadedStudy LoadForCommand(const CommonArgs& args);
std::filesystem::path OutputPathFor(const CommonArgs& args, const Study& study,
                                    const std::string& command);
// Study camera indices from a comma-separated list of names ("" = all); InputError naming
// the unknown name and the known ones.
std::vector<int> SelectCameras(const Study& study, const std::string& names);
// Writes study.resolved.yaml and summary.json (pretty, with a trailing newline).
void WriteStandardFiles(const OutputDir& out, const Study& study, const nlohmann::json& summary);

}  // namespace throwcam
