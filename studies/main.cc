// throwcam: plans camera networks for catching robots. See README.md.
#include <CLI/CLI.hpp>
#include <iostream>

#include "studies/commands.h"
#include "studies/study_error.h"

namespace {

constexpr int kExitBadInput = 2;

void AddCommon(CLI::App* command, throwcam::CommonArgs& args) {
  command->add_option("study", args.study_path, "study file (YAML)")->required();
  command->add_option("--out", args.out_dir,
                      "output folder (default: runs/<study name>/<command>)");
  command->add_flag("--quiet", args.quiet, "print nothing but errors");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "throwcam plans camera networks that watch a thrown ball for a catching robot.\n"
      "Each command reads a study file and writes one output folder (CSV, summary.json,\n"
      "study.resolved.yaml)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "throwcam 0.1.0");

  throwcam::CommonArgs simulate_args;
  CLI::App* simulate = app.add_subcommand(
      "simulate", "fly the study's throws (CVODE) and write trajectory.csv and catch.csv");
  AddCommon(simulate, simulate_args);

  app.add_subcommand("params", "print the table of every study-file parameter (Markdown)");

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

  try {
    if (simulate->parsed()) return throwcam::RunSimulate(simulate_args);
    if (app.got_subcommand("params")) return throwcam::RunParams();
  } catch (const throwcam::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "throwcam: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
