// The command line of both executables (throwcam, throwcam-predict): the command table's
// subcommands, the help, the version, a command that does not exist named with its nearest, and
// each command's errors as one line with the exit code of their kind.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "app/command.h"
#include "app/prediction_commands.h"
#include "app/version.h"

namespace throwcam {

// Exit codes: 0 done, 1 an internal error or a failed write, 2 bad input (the command line, a
// study, a file).
constexpr int kExitBadInput = 2;

// Parses and runs one of `commands`. A command without a setup is the other executable's
// (Elsewhere): listed in the help, never run here.
int RunCommandLine(int argc, char** argv, const std::vector<Command>& commands);
// The table's entry for a command of throwcam-predict.
Command Elsewhere(const CommandInfo& info);

// The name among `names` nearest to `given` by edit distance, when near enough to be a typo
// (or `given` starts it); empty otherwise.
std::string NearestName(std::string_view given, const std::vector<std::string>& names);

}  // namespace throwcam
