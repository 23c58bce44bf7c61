#include "studies/observed_track_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "studies/csv_table.h"

namespace throwcam {

namespace {

std::string Short(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}
std::string Seconds(double t) { return Short(t) + " s"; }

constexpr double kMaxSpeedM_S = 100.0;

// A pose row's orientation and its sigma (ReadObservedPoses).
struct PoseColumns {
  size_t q[4] = {0, 0, 0, 0};  // qw, qx, qy, qz
  bool has_sigma = false;
  size_t sigma = 0;
};

ObservedTrackFile ReadRows(CsvReader& csv, const Study& study, int first_rows,
                           std::vector<ObservedOrientation>* orientations = nullptr) {
  const bool has_frame = csv.HasColumn("frame"), has_t = csv.HasColumn("t_s");
  if (!has_frame && !has_t) {
    throw InputError(SourceLocation{csv.file(), 1, 1},
                     "needs a frame or a t_s column (or both) beside x_m,y_m,z_m");
  }
  const size_t c_x[3] = {csv.Column("x_m"), csv.Column("y_m"), csv.Column("z_m")};
  const size_t c_frame = has_frame ? csv.Column("frame") : 0;
  const size_t c_t = has_t ? csv.Column("t_s") : 0;
  // Each position's sigma (track.csv's, from the fused reconstruction's covariance): empty or
  // absent, the predictors take it as unknown.
  const bool has_sigma = csv.HasColumn("sigma_m");
  const size_t c_sigma = has_sigma ? csv.Column("sigma_m") : 0;
  PoseColumns pose;
  if (orientations) {
    const char* names[4] = {"qw", "qx", "qy", "qz"};
    for (int i = 0; i < 4; ++i) pose.q[i] = csv.Column(names[i]);
    pose.has_sigma = csv.HasColumn("sigma_deg");
    if (pose.has_sigma) pose.sigma = csv.Column("sigma_deg");
  }
  std::vector<ObservedRow> rows;
  std::vector<ObservedOrientation> row_orientations;
  // The table is in memory whole (CsvLimits bounds it), so is this.
  int read = 0;
  while ((first_rows <= 0 || read < first_rows) && csv.Next()) {
    ++read;
    ObservedRow row;
    row.where = csv.At(has_t ? c_t : c_frame);
    if (has_frame) row.frame = csv.Integer(c_frame);
    const int given = !csv.Empty(c_x[0]) + !csv.Empty(c_x[1]) + !csv.Empty(c_x[2]);
    if (given != 0 && given != 3) {
      throw InputError(csv.At(c_x[csv.Empty(c_x[0]) ? 0 : csv.Empty(c_x[1]) ? 1 : 2]),
                       "a position has all of x_m, y_m and z_m, or none (a lost frame)");
    }
    if (given == 3) {
      row.position_m = Vec3(csv.Number(c_x[0]), csv.Number(c_x[1]), csv.Number(c_x[2]));
    }
    if (has_t) {
      if (!csv.Empty(c_t)) {
        row.t_s = csv.Number(c_t);
      } else if (row.position_m) {
        throw InputError(csv.At(c_t), "a position needs its time stamp (t_s is empty; without "
                                       "the column, frame k is at k / fps)");
      } else if (!row.frame) {
        continue;  // a lost row with neither: nothing to number it by
      }
    }
    if (has_sigma && !csv.Empty(c_sigma)) {
      row.sigma_m = csv.Number(c_sigma);
      if (!(row.sigma_m > 0.0)) {
        throw InputError(csv.At(c_sigma),
                         "sigma_m must be positive (or empty: unknown), got " + csv.Text(c_sigma));
      }
    }
    if (orientations && row.position_m) {
      // A position's orientation: a unit quaternion, body to world (w first).
      ObservedOrientation o;
      double q[4];
      for (int i = 0; i < 4; ++i) {
        if (csv.Empty(pose.q[i])) {
          throw InputError(csv.At(pose.q[i]), "a pose needs its orientation (qw, qx, qy, qz)");
        }
        q[i] = csv.Number(pose.q[i]);
      }
      const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      if (!(std::abs(norm - 1.0) < 1e-3)) {
        throw InputError(csv.At(pose.q[0]), "qw, qx, qy, qz must be a unit quaternion (its norm "
                                            "is " + Short(norm) + ")");
      }
      o.orientation = Quat(q[0], q[1], q[2], q[3]).normalized();
      if (pose.has_sigma && !csv.Empty(pose.sigma)) {
        o.sigma_deg = csv.Number(pose.sigma);
        if (!(o.sigma_deg > 0.0 && o.sigma_deg < 180.0)) {
          throw InputError(csv.At(pose.sigma), "sigma_deg must be in (0, 180) (or empty: "
                                               "unknown), got " + csv.Text(pose.sigma));
        }
      }
      row_orientations.push_back(o);
    }
    rows.push_back(row);
  }
  ObservedTrackFile out = ObservedTrackOf(rows, study, SourceLocation{csv.file(), 0, 0});
  if (orientations) *orientations = std::move(row_orientations);
  return out;
}

}  // namespace

ObservedTrackFile ObservedTrackOf(const std::vector<ObservedRow>& rows, const Study& study,
                                  const SourceLocation& input) {
  const double fps = study.capture.fps;
  // The flight lasts at most the capture's frames; a stamp later than that from the first is
  // not of this flight (half a frame's leeway for jitter).
  const double longest_s = (study.capture.frames - 0.5) / fps;
  ObservedTrackFile out;
  bool first = true;
  long long previous_frame = 0;
  double previous_t = 0.0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const ObservedRow& r = rows[i];
    const long long frame = r.frame ? *r.frame : static_cast<long long>(i);
    if (frame < 0) throw InputError(r.where, "a frame number is 0 or more, got " + std::to_string(frame));
    const double t = r.t_s ? *r.t_s : static_cast<double>(frame) / fps;
    // Seconds since any epoch (a Unix time is 1.8e9); past 1e12 a microsecond is lost.
    if (!(std::abs(t) <= 1e12)) {
      throw InputError(r.where, "a time stamp is a finite number of seconds, at most 1e12");
    }
    if (!first) {
      if (frame <= previous_frame) {
        throw InputError(r.where, "frames must increase: frame " + std::to_string(frame) +
                                      " after frame " + std::to_string(previous_frame));
      }
      if (t == previous_t) {
        throw InputError(r.where, "time stamp " + Seconds(t) + " repeats the previous row's");
      }
      if (t < previous_t) {
        throw InputError(r.where, "time stamps must increase: " + Seconds(t) + " after " +
                                      Seconds(previous_t) + " (rows out of order?)");
      }
      if (t - out.first_t_s > longest_s) {
        throw InputError(r.where, "time stamp " + Seconds(t) + " is " + Seconds(t - out.first_t_s) +
                                      " after the first row's, beyond the study's flight (" +
                                      std::to_string(study.capture.frames) + " frames at " +
                                      Short(fps) +
                                      " fps: capture.frames, capture.fps)");
      }
    } else {
      out.first_frame = frame;
      out.first_t_s = t;
      first = false;
    }
    const double frames_since = (t - out.first_t_s) * fps;
    out.on_clock = out.on_clock && std::abs(frames_since - std::round(frames_since)) < 1e-4;
    previous_frame = frame;
    previous_t = t;
    out.last_frame = frame;
    out.last_t_s = t;
    ++out.rows;
    if (!r.position_m) {
      ++out.lost_frames;
      continue;
    }
    // A plant is not 10 km across: a position beyond it is a unit or a column mistaken.
    if (!(r.position_m->array().abs() <= 1e4).all()) {
      throw InputError(r.where, "a position is a finite number of metres, at most 1e4 from the "
                                "origin per axis (millimetres in an _m column?)");
    }
    // A thrown part, not a bullet: a faster motion between two rows is a unit or an order
    // mistaken, and would cost the predictors' flights out of all proportion.
    if (!out.track.t_s.empty()) {
      const double speed = (*r.position_m - out.track.position_m.back()).norm() /
                           (t - out.track.t_s.back());
      if (!(speed <= kMaxSpeedM_S)) {
        throw InputError(r.where, "this position is " + Short(speed) +
                                      " m/s from the last one, over the 100 m/s a thrown part "
                                      "moves (millimetres in an _m column, or rows mixed up?)");
      }
    }
    out.track.t_s.push_back(t);
    out.track.position_m.push_back(*r.position_m);
    out.track.sigma_m.push_back(r.sigma_m);
    out.frames.push_back(frame);
  }
  if (out.track.frames() < 3) {
    throw InputError(input, "at least 3 observed positions are needed, found " +
                                std::to_string(out.track.frames()));
  }
  const int m = study.prediction.observed_frames;
  out.complete = out.on_clock && out.lost_frames == 0 && out.rows == m &&
                 out.last_frame - out.first_frame == m - 1 &&
                 std::abs((out.last_t_s - out.first_t_s) * fps - (m - 1)) < 1e-4;
  return out;
}

FramesAfter FramesAfterObserved(const ObservedTrackFile& observed, const Study& study, int count) {
  const int m = study.prediction.observed_frames;
  const double fps = study.capture.fps;
  FramesAfter out;
  if (observed.on_clock) {
    const long long start = std::max(observed.first_frame + m, observed.last_frame + 1);
    // Frame k at k / fps exactly when the stamps are the frame numbers' (the simulation's).
    const bool frame_times = observed.first_t_s == static_cast<double>(observed.first_frame) / fps;
    for (int k = 0; k < count; ++k) {
      const long long frame = start + k;
      out.frames.push_back(frame);
      out.t_s.push_back(frame_times ? static_cast<double>(frame) / fps
                                    : observed.first_t_s +
                                          static_cast<double>(frame - observed.first_frame) / fps);
    }
  } else {
    for (int k = 1; k <= count; ++k) {
      out.frames.push_back(observed.last_frame + k);
      out.t_s.push_back(observed.last_t_s + k / fps);
    }
  }
  return out;
}

ObservedTrackFile ReadObservedTrack(const std::filesystem::path& path, const Study& study,
                                    int first_rows) {
  CsvReader csv(path);
  return ReadRows(csv, study, first_rows);
}

ObservedTrackFile ReadObservedTrack(std::istream& in, const std::string& name, const Study& study,
                                    int first_rows) {
  CsvReader csv(in, name);
  return ReadRows(csv, study, first_rows);
}

ObservedPosesFile ReadObservedPoses(const std::filesystem::path& path, const Study& study,
                                    int first_rows) {
  CsvReader csv(path);
  ObservedPosesFile out;
  out.positions = ReadRows(csv, study, first_rows, &out.orientations);
  if (!out.positions.on_clock) {
    throw InputError(SourceLocation{csv.file(), 0, 0},
                     "a part's observed poses must lie on the study's frame clock (frame k at "
                     "k / capture.fps from the first, to 1e-4 of a frame)");
  }
  return out;
}

}  // namespace throwcam
