#include "studies/detections_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "studies/csv_table.h"

namespace throwcam {

namespace {

constexpr DetectionStatus kStatuses[] = {
    DetectionStatus::kFound,      DetectionStatus::kTouchesBorder, DetectionStatus::kAmbiguous,
    DetectionStatus::kLowContrast, DetectionStatus::kOccluded,     DetectionStatus::kNotFound};

}  // namespace

DetectionsFile ReadDetections(const std::filesystem::path& path, const Study& study) {
  CsvReader csv(path);
  const size_t c_frame = csv.Column("frame"), c_camera = csv.Column("camera"),
               c_status = csv.Column("status"), c_u = csv.Column("u_px"),
               c_v = csv.Column("v_px"), c_r = csv.Column("radius_px");
  const bool has_t = csv.HasColumn("t_s");
  const size_t c_t = has_t ? csv.Column("t_s") : 0;
  const bool has_sigma = csv.HasColumn("sigma_px");
  const size_t c_sigma = has_sigma ? csv.Column("sigma_px") : 0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double period_s = 1.0 / study.capture.fps;
  // The study's frames, and half a period either end for stamps that jitter about them.
  const double longest_s = static_cast<double>(study.capture.frames) * period_s;
  auto seconds = [](double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g s", t);
    return std::string(text);
  };
  std::vector<double> last_t;  // per camera, its last stamp
  double first_t = nan;
  DetectionsFile out;
  while (csv.Next()) {
    const long long frame = csv.Integer(c_frame);
    if (frame < 0) throw InputError(csv.At(c_frame), "a frame number is 0 or more");
    if (!out.frames.empty() && frame < out.frames.back()) {
      throw InputError(csv.At(c_frame), "frames must come in order (frame " +
                                            std::to_string(frame) + " after " +
                                            std::to_string(out.frames.back()) + ")");
    }
    const std::string& name = csv.Text(c_camera);
    if (std::none_of(study.cameras.begin(), study.cameras.end(),
                     [&](const CameraSpec& c) { return c.name == name; })) {
      throw InputError(csv.At(c_camera), "the study has no camera named '" + name + "'");
    }
    auto camera = std::find(out.cameras.begin(), out.cameras.end(), name);
    if (camera == out.cameras.end()) {
      out.cameras.push_back(name);
      for (auto& f : out.detections) f.emplace_back();
      for (auto& f : out.t_s) f.push_back(nan);
      last_t.push_back(nan);
      camera = out.cameras.end() - 1;
    }
    if (out.frames.empty() || frame != out.frames.back()) {
      out.frames.push_back(frame);
      out.detections.emplace_back(out.cameras.size());
      if (has_t) out.t_s.emplace_back(out.cameras.size(), nan);
    }
    const auto c = static_cast<size_t>(camera - out.cameras.begin());
    Detection& d = out.detections.back()[c];
    const std::string& status = csv.Text(c_status);
    const auto* known = std::find_if(std::begin(kStatuses), std::end(kStatuses),
                                     [&](DetectionStatus s) { return status == ToString(s); });
    if (known == std::end(kStatuses)) {
      throw InputError(csv.At(c_status), "unknown detection status '" + status + "'");
    }
    if (d.status != DetectionStatus::kNotFound || d.radius_px != 0.0) {
      throw InputError(csv.At(c_camera), "camera '" + name + "' twice in frame " +
                                             std::to_string(frame));
    }
    d.status = *known;
    if (has_t) {
      const double t = csv.Number(c_t);
      if (std::isnan(first_t)) first_t = t;
      if (!std::isnan(last_t[c]) && !(t > last_t[c])) {
        throw InputError(csv.At(c_t), "camera '" + name + "': time stamp " + seconds(t) +
                                          (t == last_t[c] ? " repeats its previous frame's"
                                                          : " comes before its previous frame's (" +
                                                                seconds(last_t[c]) + ")"));
      }
      for (double other : out.t_s.back()) {
        if (!std::isnan(other) && std::abs(t - other) > period_s) {
          throw InputError(csv.At(c_t), "time stamp " + seconds(t) + " is more than a frame period (" +
                                            seconds(period_s) + ") from another camera's " +
                                            seconds(other) + " in frame " + std::to_string(frame));
        }
      }
      if (t - first_t > longest_s) {
        throw InputError(csv.At(c_t), "time stamp " + seconds(t) + " is " + seconds(t - first_t) +
                                          " after the first, beyond the study's flight (" +
                                          std::to_string(study.capture.frames) +
                                          " frames: capture.frames, capture.fps)");
      }
      last_t[c] = t;
      out.t_s.back()[c] = t;
    }
    if (d.status == DetectionStatus::kNotFound) {
      d.radius_px = -1.0;  // seen in this frame (for the duplicate check)
      continue;
    }
    d.center_px = Vec2(csv.Number(c_u), csv.Number(c_v));
    if (!(d.center_px.array().abs() <= 1e6).all()) {
      throw InputError(csv.At(c_u), "a centre more than 1e6 px off the image");
    }
    if (has_sigma && !csv.Empty(c_sigma)) {
      d.sigma_center_px = csv.Number(c_sigma);
      if (!(d.sigma_center_px > 0 && d.sigma_center_px <= 1e4)) {
        throw InputError(csv.At(c_sigma), "a centre's sigma is > 0 px and at most 1e4 px");
      }
    }
    if (csv.Empty(c_r)) {
      // A centre-only detector (a box's centre): no size.
      d.has_radius = false;
      d.radius_px = -1.0;  // seen in this frame (for the duplicate check)
      continue;
    }
    d.radius_px = csv.Number(c_r);
    if (!(d.radius_px > 0)) throw InputError(csv.At(c_r), "a detection's radius is > 0");
  }
  for (auto& f : out.detections) {
    for (Detection& d : f) {
      if (d.status == DetectionStatus::kNotFound || !d.has_radius) d.radius_px = 0.0;
    }
  }
  if (out.frames.empty()) {
    throw InputError(SourceLocation{path.string(), 0, 0}, "no detections (an empty table)");
  }
  return out;
}

}  // namespace throwcam
