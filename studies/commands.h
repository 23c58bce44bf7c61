// The throwcam subcommands. Each is a study driver: load the study, run, write one output
// folder atomically. They return the process exit code.
#pragma once

#include <string>
#include <vector>

namespace throwcam {

struct CommonArgs {
  std::string study_path;
  std::string out_dir;  // empty: runs/<study name>/<command>
  bool quiet = false;
};

struct ObserveArgs {
  std::string pipeline = "image";
  std::string cameras;  // comma-separated names; empty: all
  int threads = 2;
};

struct RenderArgs {
  std::string camera;
  int throw_index = 0;
};

struct CalibrateArgs {
  int samples = 4000;
  double min_distance_m = 0.3;
  double max_distance_m = 6.0;
  int threads = 2;
};

struct TrackArgs {
  std::string images;
  int threads = 2;
};

struct CheckModelArgs {
  int poses = 30;
  int throws = 10;
  int threads = 2;
};

struct GridArgs {
  int spacing_mm = 0;  // 0: the paper's 500 -> 250 -> 100 mm stages
  int threads = 2;
};

int RunSimulate(const CommonArgs& args);
int RunGrid(const CommonArgs& args, const GridArgs& grid);
int RunCheckModel(const CommonArgs& args, const CheckModelArgs& check);
int RunTrack(const CommonArgs& args, const TrackArgs& track);
int RunCalibrateNoise(const CommonArgs& args, const CalibrateArgs& calibrate);
int RunRender(const CommonArgs& args, const RenderArgs& render);
int RunObserve(const CommonArgs& args, const ObserveArgs& observe);
// Prints the table of every study parameter (Markdown).
int RunParams();

}  // namespace throwcam
