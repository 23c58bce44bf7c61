#include "studies/observed_track_file.h"

#include "studies/csv_table.h"

namespace throwcam {

ObservedTrackFile ReadObservedTrack(const std::filesystem::path& path, const Study& study) {
  const int m = study.prediction.observed_frames;
  const CsvTable csv = CsvTable::Read(path);
  const size_t c_frame = csv.Column("frame");
  const size_t c_x[3] = {csv.Column("x_m"), csv.Column("y_m"), csv.Column("z_m")};
  const bool has_t = csv.HasColumn("t_s");
  // Each position's sigma (track.csv's, from the fused reconstruction's covariance): empty or
  // absent, the predictors take it as unknown.
  const bool has_sigma = csv.HasColumn("sigma_m");
  ObservedTrackFile out;
  long long first = -1;
  for (size_t r = 0; r < csv.rows(); ++r) {
    const long long frame = csv.Integer(r, c_frame);
    if (first < 0) first = frame;
    if (frame - first >= m) break;
    if (csv.Empty(r, c_x[0]) || csv.Empty(r, c_x[1]) || csv.Empty(r, c_x[2])) {
      ++out.lost_frames;
      continue;
    }
    out.track.t_s.push_back(has_t ? csv.Number(r, csv.Column("t_s"))
                                  : static_cast<double>(frame) / study.capture.fps);
    out.track.position_m.emplace_back(csv.Number(r, c_x[0]), csv.Number(r, c_x[1]),
                                      csv.Number(r, c_x[2]));
    double sigma = 0.0;
    if (has_sigma && !csv.Empty(r, csv.Column("sigma_m"))) {
      sigma = csv.Number(r, csv.Column("sigma_m"));
      if (!(sigma > 0.0)) {
        throw InputError(csv.At(r, csv.Column("sigma_m")),
                         "sigma_m must be positive (or empty: unknown), got " +
                             csv.Text(r, csv.Column("sigma_m")));
      }
    }
    out.track.sigma_m.push_back(sigma);
  }
  out.first_frame = first < 0 ? 0 : first;
  out.complete = out.track.frames() == m && out.lost_frames == 0;
  if (out.track.frames() < 3) {
    throw InputError(
        SourceLocation{path.string(), 0, 0},
        "at least 3 observed positions are needed, found " + std::to_string(out.track.frames()));
  }
  return out;
}

}  // namespace throwcam
