// Measured 3-D tracks of a thrown ball, recorded by others (motion capture, a tracker), and
// the free flights in them: what `throwcam identify` fits the flight model to.
//
// Formats, by the file's extension:
//   .json  a Qualisys QTM JSON export: each marker's parts (Range, Values [x, y, z, residual]
//          in mm) at Timebase.Frequency;
//   .tsv   a Qualisys QTM TSV export: its header lines (FREQUENCY, MARKER_NAMES, ...), then
//          Frame, Time and X Y Z (mm) per marker slot; the ball is in the unlabelled slots
//          (0.000 = empty) and may move between them, so the points of those slots are joined
//          into tracks by nearest prediction (several balls at once included);
//   .csv   t_s and x_m,y_m,z_m (or x_mm,y_mm,z_mm), optional sigma_m, optional flight (an id:
//          one track per id); an empty position is a gap.
// Every problem is an InputError at file:line:col (or the JSON field); a file over 1 GiB is
// refused before it is read.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/types.h"
#include "dynamics/model_error.h"
#include "studies/study_error.h"

namespace throwcam {

// One ball's samples without a gap longer than the recording's own (a QTM part, a TSV track,
// a CSV flight id): times increasing.
struct RecordedTrack {
  std::string name;  // "session4.json: b3 frames 5215-6520"
  std::vector<double> t_s;
  std::vector<Vec3> position_m;
  std::vector<double> sigma_m;  // per sample; 0: unknown
};

std::vector<RecordedTrack> ReadRecording(const std::filesystem::path& path);

// A free flight within a track: where the ball's acceleration is gravity's (the drag of a
// slow ball is within the tolerance), between its launch, a catch, a bounce or a gap.
struct RecordedFlight {
  std::string name;  // the track's, with the flight's times
  std::vector<double> t_s;
  std::vector<Vec3> position_m;
  std::vector<double> sigma_m;
  bool after_impact = false;     // it starts just after another flight of the track ended: a bounce
  bool seen_from_start = false;  // the track shows the ball before it (at rest or in a hand)
};

struct FlightSplitOptions {
  double gravity_m_s2 = 9.81;
  // A sample is in free flight when its acceleration, from second differences over
  // `window_s` either side, is within `tolerance_m_s2` of gravity's per axis (z) and across.
  double window_s = 1.0 / 30.0;
  double tolerance_m_s2 = 2.5;
  double min_duration_s = 0.15;  // shorter free runs are not flights
  double max_gap_s = 0.02;       // a longer gap between samples splits a track
  // A flight that starts sooner than this after another ended is a bounce off what stopped it
  // (a hand that catches and throws again holds the ball longer).
  double rebound_s = 0.25;
};

// The flights of a track, in time order (each trimmed by half a window at either end, where
// the second differences see the launch or the impact).
std::vector<RecordedFlight> SplitFlights(const RecordedTrack& track,
                                         const FlightSplitOptions& options = {});

// The flight model's error field as identify writes it (model_error.csv): one row per residual,
// x_m, y_m, z_m where it was recorded and dx_mm, dy_mm, dz_mm the model's position minus the
// recorded one. InputError at the file's line for a missing column, a bad number, a residual
// over 100 mm (no capture is that far off: the file is not one), more than 100000 rows or none.
FlightModelError ReadModelError(const std::filesystem::path& path);
std::string ModelErrorCsv(const FlightModelError& e);

}  // namespace throwcam
