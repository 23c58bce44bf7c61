// Observed positions from a CSV with [frame,][t_s,]x_m,y_m,z_m[,sigma_m] (a track.csv of
// `throwcam track`, or a real tracker's output): every row is used, in order. Rows without a
// position are lost frames. Either column may be missing, not both: without t_s frame k is at
// k / fps; without frame the rows are numbered 0, 1, ... . Real stamps may jitter and skip
// frames; they must increase, and lie within the study's flight (capture.frames at
// capture.fps) of the first. sigma_m, each position's error per axis, weights the frames
// against the launch distribution's priors; without it they are taken as good to 1 mm, which
// lets the priors on drag and spin hold a fit the positions would correct.
#pragma once

#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "prediction/dataset.h"
#include "studies/study.h"

namespace throwcam {

struct ObservedTrackFile {
  ObservedTrack track;              // the rows with a position
  std::vector<long long> frames;    // each position's frame number
  long long first_frame = 0;        // the first row's frame number (lost or not)
  long long last_frame = 0;         // the last row's
  double first_t_s = 0.0;           // the first row's time
  double last_t_s = 0.0;            // the last row's (lost rows have theirs too)
  int rows = 0;                     // rows given, lost ones included
  int lost_frames = 0;              // rows without a position
  // Every stamp on the study's frame clock (to 1e-4 of a frame) from the first row's.
  bool on_clock = true;
  // The study's observed_frames consecutive frames, on its clock, none lost: what the models
  // that take a fixed window (bilstm, knn) need.
  bool complete = false;
};

// One row of observed input, wherever it comes from (a file, a Python array).
struct ObservedRow {
  std::optional<long long> frame;   // absent: the row's index
  std::optional<double> t_s;        // absent: frame / fps
  std::optional<Vec3> position_m;   // absent: lost
  double sigma_m = 0.0;             // 0: unknown
  SourceLocation where;             // the row (its time field where there is one)
};

// The checks every observed input gets, whatever it came from: InputError at the row for a
// frame or stamp that does not increase, a stamp beyond the flight, fewer than 3 positions.
ObservedTrackFile ObservedTrackOf(const std::vector<ObservedRow>& rows, const Study& study,
                                  const SourceLocation& input);

// The `count` frames after the observed ones, on the study's frame clock: on it, from the
// first row's (and past the study's observed window at least); off it, from the last stamp.
struct FramesAfter {
  std::vector<long long> frames;
  std::vector<double> t_s;
};
FramesAfter FramesAfterObserved(const ObservedTrackFile& observed, const Study& study, int count);

// InputError at file:line:col for a malformed file, or one the checks above refuse.
// `first_rows` > 0 reads only the file's first that many rows (predict --frames).
ObservedTrackFile ReadObservedTrack(const std::filesystem::path& path, const Study& study,
                                    int first_rows = 0);
ObservedTrackFile ReadObservedTrack(std::istream& in, const std::string& name, const Study& study,
                                    int first_rows = 0);

// A part's observed poses (a study with object.shape): the same rows with the orientation too,
// [frame,][t_s,]x_m,y_m,z_m,qw,qx,qy,qz[,sigma_m][,sigma_deg] (a simulate trajectory.csv's
// columns will do): a unit quaternion, body to world, w first; sigma_deg each orientation's
// error about each axis the images can turn it about. On the study's frame clock.
struct ObservedOrientation {
  Quat orientation = Quat::Identity();
  double sigma_deg = 0.0;  // 0: unknown
};
struct ObservedPosesFile {
  ObservedTrackFile positions;
  std::vector<ObservedOrientation> orientations;  // one per position
};
ObservedPosesFile ReadObservedPoses(const std::filesystem::path& path, const Study& study,
                                    int first_rows = 0);

}  // namespace throwcam
