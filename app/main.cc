// throwcam: plans camera networks for catching robots. See README.md.
// The table of commands: each adds its options to its subcommand and returns its run. The
// prediction commands are throwcam-predict's (app/prediction_commands.h): this executable runs
// it, with the same arguments, and so never loads LibTorch.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include "app/command_line.h"
#include "app/commands.h"
#include "studies/private_files.h"

namespace {

std::vector<throwcam::Command> CommandTable() {
  using namespace throwcam;
  return {SimulateCommand(),       RenderCommand(),       ObserveCommand(),
          TrackCommand(),          CalibrateNoiseCommand(), CheckModelCommand(),
          GridCommand(),           MergeCommand(),        PlanCommand(),
          SubsetsCommand(),        DatasetCommand(),      Elsewhere(kPredictionCommands[0]),
          Elsewhere(kPredictionCommands[1]), Elsewhere(kPredictionCommands[2]),
          Elsewhere(kPredictionCommands[3]), ParamsCommand(), ViewCommand(),
          ExportCommand(),         IdentifyCommand(),     CalibrateRigCommand(),
          NetworkCommand()};
}

// Replaces this process by throwcam-predict with the same arguments; returns only on failure.
int RunPrediction(char** argv) {
  const void* here = reinterpret_cast<const void*>(&RunPrediction);
  const std::string exe(throwcam::kPredictionExecutable);
  const std::filesystem::path path = throwcam::FindPrivateFile(exe, here);
  if (path.empty()) {
    std::cerr << "throwcam: '" << argv[1] << "' runs " << exe << ", which is in none of "
              << throwcam::PrivateFoldersText(here)
              << " (build the target throwcam, or reinstall throwcam)\n";
    return 1;
  }
  execv(path.c_str(), argv);
  std::cerr << "throwcam: cannot run " << path.string() << ": " << std::strerror(errno) << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && !throwcam::PredictionHelp(argv[1]).empty()) return RunPrediction(argv);
  return throwcam::RunCommandLine(argc, argv, CommandTable());
}
