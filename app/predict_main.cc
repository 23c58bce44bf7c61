// throwcam-predict: the prediction commands (app/prediction_commands.h), the only ones that
// link LibTorch. `throwcam train|evaluate|predict|report ...` runs it with its own arguments.
#include "app/command_line.h"
#include "app/commands.h"

int main(int argc, char** argv) {
  using namespace throwcam;
  return RunCommandLine(argc, argv,
                        {TrainCommand(), EvaluateCommand(), PredictCommand(), ReportCommand()});
}
