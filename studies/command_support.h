// What every command shares: loading the study with its warnings, the output folder's name,
// and summary.json writing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planner/objective.h"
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
// The throws the planner's objective averages over (the study's first
// planner.objective_throws), and that objective, with the plan's view margin.
std::vector<Trajectory> ObjectiveThrows(const Study& study);
TrajectoryObjective MakeObjective(const Study& study);
// The checkpoint folder of a long run, beside its output folder (OUT.checkpoint), kept until
// the run is complete. With `resume`, an existing checkpoint must be of the same study (its
// resolved text; InputError otherwise) and is kept; without, it is emptied.
std::filesystem::path PrepareCheckpoint(const OutputDir& out, const std::string& resolved,
                                        bool resume);
// Writes study.resolved.yaml and summary.json (pretty, with a trailing newline).
void WriteStandardFiles(const OutputDir& out, const Study& study, const nlohmann::json& summary);

}  // namespace throwcam
