// Observed positions from a CSV with frame[,t_s],x_m,y_m,z_m[,sigma_m] (a track.csv from your
// own recordings will do): the study's observed_frames frames from the first row's frame on;
// rows without a position are lost frames. sigma_m, each position's error per axis, weights
// the frames against the launch distribution's priors; without it they are taken as good to
// 1 mm, which lets the priors on drag and spin hold a fit the positions would correct.
#pragma once

#include <filesystem>

#include "prediction/dataset.h"
#include "studies/study.h"

namespace throwcam {

struct ObservedTrackFile {
  ObservedTrack track;
  long long first_frame = 0;  // the first row's frame number
  int lost_frames = 0;        // rows in the window without a position
  // Every frame of the window observed, in order, none lost.
  bool complete = false;
};

// InputError at file:line:col for a malformed file, or one with fewer than 3 positions.
ObservedTrackFile ReadObservedTrack(const std::filesystem::path& path, const Study& study);

}  // namespace throwcam
