// The throwcam subcommands. Each is a study driver: load the study, run, write one output
// folder atomically. They return the process exit code.
#pragma once

#include <string>

namespace throwcam {

struct CommonArgs {
  std::string study_path;
  std::string out_dir;  // empty: runs/<study name>/<command>
  bool quiet = false;
};

int RunSimulate(const CommonArgs& args);
// Prints the table of every study parameter (Markdown).
int RunParams();

}  // namespace throwcam
