// throwcam: plans camera networks for catching robots. See README.md.
// The table of commands: each adds its options to its subcommand and returns its run.
#include <CLI/CLI.hpp>
#include <iostream>
#include <opencv2/core/utility.hpp>

#include "app/commands.h"
#include "dynamics/cvode_integrator.h"
#include "prediction/bilstm.h"
#include "studies/study_error.h"

namespace {

constexpr int kExitBadInput = 2;

std::vector<throwcam::Command> CommandTable() {
  using namespace throwcam;
  return {SimulateCommand(),     RenderCommand(),   ObserveCommand(),  TrackCommand(),
          CalibrateNoiseCommand(), CheckModelCommand(), GridCommand(),   MergeCommand(),
          PlanCommand(),         SubsetsCommand(),  DatasetCommand(),  TrainCommand(),
          EvaluateCommand(),     PredictCommand(),  ReportCommand(),   ParamsCommand(),
          ViewCommand(),         ExportCommand()};
}

// Runs a command; its errors end in one line and the exit code for their kind.
int Guarded(const throwcam::RunFn& run) {
  try {
    return run();
  } catch (const throwcam::InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const throwcam::ModelFileError& e) {
    std::cerr << e.what() << "\n";
  } catch (const throwcam::FlightError& e) {
    std::cerr << "throwcam: the study's throws cannot be flown with its object, environment and "
                 "launch values ("
              << e.what() << ")\n";
  } catch (const std::exception& e) {
    std::cerr << "throwcam: error: " << e.what() << "\n";
    return 1;
  }
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  // throwcam parallelises over throws, frames and grid points itself; OpenCV's own thread pool
  // would only oversubscribe the cores (and hides its synchronisation from ThreadSanitizer).
  cv::setNumThreads(0);
  CLI::App app{
      "throwcam plans camera networks that watch a thrown ball for a catching robot.\n"
      "Each command reads a study file and writes one output folder (CSV, summary.json,\n"
      "study.resolved.yaml)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "throwcam 0.1.0");
  std::vector<std::pair<CLI::App*, throwcam::RunFn>> commands;
  for (const throwcam::Command& c : CommandTable()) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    commands.emplace_back(sub, c.setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "throwcam: " << e.what() << "\n(run 'throwcam --help' for usage)\n";
    return kExitBadInput;
  }
  for (const auto& [sub, run] : commands) {
    if (sub->parsed()) return Guarded(run);
  }
  return 1;
}
