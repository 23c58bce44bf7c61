// The commands that run the predictors, LibTorch's Bi-LSTM among them: train, evaluate, predict
// and report (whose Table 5 trains and scores them). They live in a second executable,
// throwcam-predict (lib/throwcam/, studies/private_files.h), so that every other command starts
// without loading LibTorch's 150 shared libraries; `throwcam predict ...` runs it with the same
// arguments. Their names and help are here, for both executables' command tables.
#pragma once

#include <array>
#include <string_view>

namespace throwcam {

struct CommandInfo {
  std::string_view name;
  std::string_view help;
};

inline constexpr std::array<CommandInfo, 4> kPredictionCommands = {{
    {"train", "train the encoder-decoder Bi-LSTM on the dataset (LibTorch, CPU)"},
    {"evaluate", "score the predictors on the test throws (the paper's Eq. 4.1-4.4)"},
    {"predict",
     "predict the last frames and the catch point from observed positions (or the online "
     "estimator's from raw detections)"},
    {"report",
     "regenerate results/ from the paper's study files: tables beside the paper's, CSV, figures"},
}};

// The executable that runs them, in lib/throwcam/.
inline constexpr std::string_view kPredictionExecutable = "throwcam-predict";

// The help of one of them (empty when `name` is not one).
constexpr std::string_view PredictionHelp(std::string_view name) {
  for (const CommandInfo& c : kPredictionCommands) {
    if (c.name == name) return c.help;
  }
  return {};
}

}  // namespace throwcam
