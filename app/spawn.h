// Runs another program without a shell: an argument vector, a working folder, its standard
// output captured. Nothing in a path can be read as shell syntax (a quote, a space, a `$`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace throwcam {

struct ProgramRun {
  bool started = false;  // false: the program was not found or could not be run
  int exit_code = -1;    // its exit status (-1 when a signal ended it)
  std::string out;       // its standard output
};

// Runs argv[0] (looked up in PATH) with argv, in `folder` (empty: this process's), and waits.
// Its standard error goes to this process's unless `quiet`.
ProgramRun RunProgram(const std::vector<std::string>& argv, const std::filesystem::path& folder,
                      bool quiet);

}  // namespace throwcam
