#include "app/command_line.h"

#include <algorithm>
#include <iostream>
#include <opencv2/core/utility.hpp>

#include "dynamics/cvode_integrator.h"
#include "prediction/bilstm.h"
#include "studies/study_error.h"

namespace throwcam {
namespace {

// Runs a command; its errors end in one line and the exit code for their kind.
int Guarded(const RunFn& run) {
  try {
    return run();
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const ModelFileError& e) {
    std::cerr << e.what() << "\n";
  } catch (const FlightError& e) {
    std::cerr << "throwcam: the study's throws cannot be flown with its object, environment and "
                 "launch values ("
              << e.what() << ")\n";
  } catch (const std::exception& e) {
    std::cerr << "throwcam: error: " << e.what() << "\n";
    return 1;
  }
  return kExitBadInput;
}

size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string NearestName(std::string_view given, const std::vector<std::string>& names) {
  std::string best;
  size_t best_distance = 0;
  for (const std::string& name : names) {
    const size_t d = name.starts_with(given) && !given.empty() ? 0 : EditDistance(given, name);
    if (best.empty() || d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  // Near enough to be a slip of the fingers or a half-remembered name: at most half its length.
  if (best.empty() || best_distance > std::max<size_t>(2, given.size() / 2)) return {};
  return best;
}

Command Elsewhere(const CommandInfo& info) {
  return {std::string(info.name), std::string(info.help), nullptr};
}

int RunCommandLine(int argc, char** argv, const std::vector<Command>& commands) {
  // throwcam parallelises over throws, frames and grid points itself; OpenCV's own thread pool
  // would only oversubscribe the cores (and hides its synchronisation from ThreadSanitizer).
  cv::setNumThreads(0);
  std::vector<std::string> names;
  for (const Command& c : commands) names.push_back(c.name);
  // A first word that names no command: CLI11 would answer "A subcommand is required" (and
  // `throwcam typo --help` with the general help and exit 0).
  if (argc >= 2 && argv[1][0] != '-' &&
      std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    const std::string nearest = NearestName(argv[1], names);
    std::cerr << "throwcam: no command '" << argv[1] << "'"
              << (nearest.empty() ? "" : "; did you mean '" + nearest + "'?")
              << "\n(run 'throwcam --help' for the commands)\n";
    return kExitBadInput;
  }
  CLI::App app{
      "throwcam plans camera networks that watch a thrown ball for a catching robot.\n"
      "Each command reads a study file and writes one output folder (CSV, summary.json,\n"
      "study.resolved.yaml).",
      "throwcam"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "throwcam " + std::string(Version()));
  std::vector<std::pair<CLI::App*, RunFn>> runs;
  for (const Command& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.help);
    if (c.setup) {
      runs.emplace_back(sub, c.setup(*sub));
    } else {
      sub->allow_extras();
    }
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
  for (const auto& [sub, run] : runs) {
    if (sub->parsed()) return Guarded(run);
  }
  std::cerr << "throwcam: this executable does not run '" << app.get_subcommands().front()->get_name()
            << "'\n";
  return 1;
}

}  // namespace throwcam
