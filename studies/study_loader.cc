#include "studies/study_loader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "dynamics/cvode_integrator.h"
#include "imaging/sphere_projection.h"

namespace throwcam {
namespace {

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::string FixedText(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, v);
  return buffer;
}

void ValidateCameras(LoadedStudy& loaded) {
  const Study& s = loaded.study;
  std::set<std::string> names;
  for (size_t i = 0; i < s.cameras.size(); ++i) {
    const CameraSpec& c = s.cameras[i];
    const std::string path = "cameras[" + std::to_string(i) + "]";
    if (!names.insert(c.name).second) {
      throw InputError(loaded.source.At(path + ".name"),
                       "camera name " + Quote(c.name) + " is used twice");
    }
    const bool has_angles = c.yaw_deg.has_value() || c.pitch_deg.has_value();
    if (c.look_at_m && has_angles) {
      throw InputError(
          loaded.source.At(path + ".look_at_m"),
          "camera " + Quote(c.name) + " gives both look_at_m and yaw_deg/pitch_deg; give one");
    }
    if (!c.look_at_m && !(c.yaw_deg && c.pitch_deg)) {
      throw InputError(loaded.source.At(path),
                       "camera " + Quote(c.name) + " needs look_at_m, or yaw_deg and pitch_deg");
    }
    if (c.look_at_m && (*c.look_at_m - c.position_m).norm() < 1e-9) {
      throw InputError(loaded.source.At(path + ".look_at_m"),
                       "camera " + Quote(c.name) + " is placed at its own look-at point");
    }
  }
}

// The nominal flight, sampled finely enough to tell whether a camera sits in the ball's path.
Trajectory DenseNominalFlight(const Study& s) {
  CaptureOptions dense = s.capture;
  const int oversample = 10;
  dense.fps = s.capture.fps * oversample;
  dense.frames = (s.capture.frames - 1) * oversample + 1;
  CvodeIntegrator integrator;
  Throw nominal;
  nominal.launch = s.launch.nominal;
  nominal.object = s.object;
  return integrator.Fly(nominal, s.environment, dense);
}

void ValidateFlightAndViews(LoadedStudy& loaded) {
  const Study& s = loaded.study;
  const Launch& l = s.launch.nominal;
  if (!(l.position_m.y() < s.capture.catch_plane_y_m)) {
    throw InputError(
        loaded.source.At("capture.catch_plane_y_m"),
        "the catch plane y = " + FormatDouble(s.capture.catch_plane_y_m) +
            " m is not ahead of the launch point (y = " + FormatDouble(l.position_m.y()) + " m)");
  }
  if (!(l.speed_m_s - s.launch.jitter.speed_m_s > 0)) {
    throw InputError(loaded.source.At("launch.jitter.speed_m_s"),
                     "jitter of the launch speed would allow speeds <= 0");
  }
  if (l.VelocityMS().y() <= 0) {
    throw InputError(loaded.source.At("launch.azimuth_deg"),
                     "the launch does not head toward the catch plane (+Y)");
  }
  const Trajectory flight = DenseNominalFlight(s);
  if (!flight.catch_event) {
    loaded.warnings.push_back(loaded.source.At("capture.catch_plane_y_m").ToString() +
                              ": warning: the nominal throw never reaches the catch plane");
  }
  std::vector<Vec3> path = flight.position_m;
  if (flight.catch_event) path.push_back(flight.catch_event->position_m);

  const std::vector<Camera> cameras = s.MakeCameras();
  for (size_t i = 0; i < cameras.size(); ++i) {
    const std::string at = "cameras[" + std::to_string(i) + "]";
    const Vec3 centre = cameras[i].pose.Center();
    double nearest = INFINITY;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const Vec3 a = path[k];
      const Vec3 ab = path[k + 1] - a;
      const double t =
          std::clamp((centre - a).dot(ab) / std::max(ab.squaredNorm(), 1e-30), 0.0, 1.0);
      nearest = std::min(nearest, (a + t * ab - centre).norm());
    }
    if (nearest <= s.object.radius_m) {
      throw InputError(loaded.source.At(at + ".position_m"),
                       "camera " + Quote(cameras[i].name) + " is inside the ball's path (" +
                           FixedText(nearest * 1000, 1) +
                           " mm from the nominal flight's centre line)");
    }
    // A camera that sees none of the flight is legal (planning studies list candidates).
    int seen = 0;
    for (int k = 0; k < flight.frames(); k += 10) {
      if (ProjectSphere(cameras[i], flight.position_m[static_cast<size_t>(k)], s.object.radius_m)
              .Visible()) {
        ++seen;
      }
    }
    if (seen == 0) {
      loaded.warnings.push_back(loaded.source.At(at).ToString() + ": warning: camera " +
                                Quote(cameras[i].name) + " sees none of the nominal flight");
    }
  }
}

LoadedStudy Parse(const std::string& text, const std::string& file_name) {
  LoadedStudy loaded;
  loaded.source.file = file_name;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(loaded.source.Locate(e.mark), "YAML syntax error: " + e.msg);
  }
  YamlReader::Load(root, loaded.study, &loaded.source);
  ValidateStudy(loaded);
  return loaded;
}

}  // namespace

void ValidateStudy(LoadedStudy& loaded) {
  ValidateCameras(loaded);
  ValidateFlightAndViews(loaded);
}

LoadedStudy LoadStudy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLocation{path, 0, 0}, "cannot open the study file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(SourceLocation{path, 0, 0}, "cannot read the study file");
  return Parse(text.str(), path);
}

LoadedStudy LoadStudyFromString(const std::string& text, const std::string& file_name) {
  return Parse(text, file_name);
}

std::string ResolvedStudyYaml(const Study& study) {
  Study copy = study;
  return "# Every parameter of the study after defaults, as throwcam ran it.\n" +
         YamlWriter::Write(copy);
}

}  // namespace throwcam
