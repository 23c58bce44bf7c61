#include "imaging/reconstruction.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "imaging/sphere_model.h"

namespace throwcam {

const char* ToString(ReconstructionStatus s) {
  switch (s) {
    case ReconstructionStatus::kOk:
      return "ok";
    case ReconstructionStatus::kNoMeasurement:
      return "no_measurement";
    case ReconstructionStatus::kDegenerate:
      return "degenerate";
    case ReconstructionStatus::kNotConverged:
      return "not_converged";
  }
  return "unknown";
}

namespace {

std::vector<Measurement> IdealVisible(const std::vector<Camera>& cameras,
                                      const std::vector<Measurement>& measurements) {
  std::vector<Measurement> out;
  for (const Measurement& m : measurements) {
    if (!m.visible) continue;
    THROWCAM_CHECK(m.camera >= 0 && m.camera < static_cast<int>(cameras.size()),
                   "measurement of camera", m.camera, "of", cameras.size());
    out.push_back(ToIdealPixels(cameras[static_cast<size_t>(m.camera)], m));
  }
  return out;
}

}  // namespace

std::optional<Vec3> OnAxisSizeEstimate(const Camera& camera, const Measurement& m,
                                       double radius_m) {
  if (!m.visible || !(m.radius_px > 0)) return std::nullopt;
  const Measurement ideal = ToIdealPixels(camera, m);
  const Intrinsics& in = camera.intrinsics;
  // d = f R / (r_px pitch) with f / pitch = f_px: the distance along the optical axis.
  const double depth = std::sqrt(in.fx_px * in.fy_px) * radius_m / ideal.radius_px;
  const Vec3 ray((ideal.center_px.x() - in.cx_px) / in.fx_px,
                 (ideal.center_px.y() - in.cy_px) / in.fy_px, 1.0);
  return camera.pose.WorldFromCam(depth * ray);
}

std::optional<Vec3> TriangulateCentres(const std::vector<Camera>& cameras,
                                       const std::vector<Measurement>& measurements) {
  const std::vector<Measurement> ms = IdealVisible(cameras, measurements);
  if (ms.size() < 2) return std::nullopt;
  Eigen::MatrixXd a(2 * ms.size(), 4);
  for (size_t i = 0; i < ms.size(); ++i) {
    const Camera& c = cameras[static_cast<size_t>(ms[i].camera)];
    Eigen::Matrix<double, 3, 4> p;
    p.leftCols<3>() = c.pose.rotation;
    p.col(3) = c.pose.translation;
    p = c.intrinsics.K() * p;
    a.row(static_cast<Eigen::Index>(2 * i)) = ms[i].center_px.x() * p.row(2) - p.row(0);
    a.row(static_cast<Eigen::Index>(2 * i + 1)) = ms[i].center_px.y() * p.row(2) - p.row(1);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Vec4 x = svd.matrixV().col(3);
  const Eigen::VectorXd s = svd.singularValues();
  if (std::abs(x[3]) < 1e-12 || s[2] < 1e-9 * s[0]) return std::nullopt;  // parallel rays
  return Vec3(x.head<3>() / x[3]);
}

namespace {

// Gauss-Newton on the weighted least-squares problem over the given measurements.
Reconstruction SolveFused(const std::vector<Camera>& cameras, const std::vector<Measurement>& ms,
                          const Vec3& start, double radius_m, std::vector<double>* chi2) {
  Reconstruction out;
  out.cameras_used = static_cast<int>(ms.size());
  Vec3 x = start;
  Mat3 information = Mat3::Zero();
  for (int iter = 0; iter < 30; ++iter) {
    Mat3 jtj = Mat3::Zero();
    Vec3 jtr = Vec3::Zero();
    chi2->assign(ms.size(), 0.0);
    for (size_t i = 0; i < ms.size(); ++i) {
      const Measurement& m = ms[i];
      Mat3 j;
      const auto predicted = PredictSphere(cameras[static_cast<size_t>(m.camera)], x, radius_m, &j);
      if (!predicted) {
        out.status = ReconstructionStatus::kNotConverged;
        return out;
      }
      const Vec3 residual(m.center_px.x() - predicted->center_px.x(),
                          m.center_px.y() - predicted->center_px.y(),
                          m.radius_px - predicted->radius_px);
      const Mat3 w = MeasurementWeight(cameras[static_cast<size_t>(m.camera)], m);
      jtj += j.transpose() * w * j;
      jtr += j.transpose() * w * residual;
      (*chi2)[i] = residual.dot(w * residual);
    }
    information = jtj;
    Eigen::SelfAdjointEigenSolver<Mat3> eig(jtj);
    if (eig.eigenvalues()[0] <= 1e-12 * std::max(1.0, eig.eigenvalues()[2])) {
      out.status = ReconstructionStatus::kDegenerate;
      return out;
    }
    const Vec3 step = jtj.ldlt().solve(jtr);
    // Keep the sphere in front of every camera: halve steps that would leave it.
    double scale = 1.0;
    for (int k = 0; k < 20; ++k) {
      bool ok = true;
      for (const Measurement& m : ms) {
        ok &= cameras[static_cast<size_t>(m.camera)].pose.CamFromWorld(x + scale * step).z() >
              radius_m;
      }
      if (ok) break;
      scale *= 0.5;
    }
    x += scale * step;
    out.iterations = iter + 1;
    if ((scale * step).norm() < 1e-10) {
      out.status = ReconstructionStatus::kOk;
      break;
    }
  }
  if (out.status != ReconstructionStatus::kOk) {
    out.status = ReconstructionStatus::kNotConverged;
    return out;
  }
  out.position_m = x;
  out.covariance_m2 = information.inverse();
  return out;
}

// The start of one camera's fused solution from its measurement in ideal pixels: along the
// ray of the centre, at the distance that gives the measured size off the axis as well. A
// sphere at distance D whose centre ray makes the angle theta with the axis images with the
// normalised radius R / (D cos^1.5 theta) to O(R^2 / D^2) (PredictSphere), where the on-axis
// formula assumes R / (D cos theta): a start a quarter too near at 55 degrees.
std::optional<Vec3> SizeCueStart(const Camera& camera, const Measurement& ideal,
                                 double radius_m) {
  if (!(ideal.radius_px > 0)) return std::nullopt;
  const Intrinsics& in = camera.intrinsics;
  const Vec3 ray((ideal.center_px.x() - in.cx_px) / in.fx_px,
                 (ideal.center_px.y() - in.cy_px) / in.fy_px, 1.0);
  const double cos_theta = 1.0 / ray.norm();
  const double rn = ideal.radius_px / std::sqrt(in.fx_px * in.fy_px);
  return camera.pose.WorldFromCam(radius_m / (rn * std::pow(cos_theta, 1.5)) * ray.normalized());
}

// A camera whose measurement disagrees with the others by more than this (chi-square of its
// three residuals, about 7 sigma) is taken for a gross detection error and left out.
constexpr double kOutlierChi2 = 50.0;

}  // namespace

Reconstruction ReconstructFused(const std::vector<Camera>& cameras,
                                const std::vector<Measurement>& measurements, double radius_m) {
  Reconstruction out;
  std::vector<Measurement> ms = IdealVisible(cameras, measurements);
  out.cameras_used = static_cast<int>(ms.size());
  if (ms.empty()) return out;

  // Start: triangulated centres if the rays allow, else the size cue of the nearest camera
  // (ms are in ideal pixels already).
  std::optional<Vec3> start = TriangulateCentres(cameras, measurements);
  if (!start) {
    const Measurement* largest = &ms[0];
    for (const Measurement& m : ms) {
      if (m.radius_px > largest->radius_px) largest = &m;
    }
    start = SizeCueStart(cameras[static_cast<size_t>(largest->camera)], *largest, radius_m);
  }
  if (!start) {
    out.status = ReconstructionStatus::kDegenerate;
    return out;
  }
  std::vector<double> chi2;
  out = SolveFused(cameras, ms, *start, radius_m, &chi2);
  // Robust fusion: with two or more cameras, drop the worst one while it is an outlier.
  while (out.ok() && ms.size() >= 2) {
    const auto worst = std::max_element(chi2.begin(), chi2.end());
    if (*worst < kOutlierChi2) break;
    const Vec3 previous = out.position_m;
    ms.erase(ms.begin() + (worst - chi2.begin()));
    out = SolveFused(cameras, ms, previous, radius_m, &chi2);
  }
  return out;
}

Reconstruction ReconstructPaper(const std::vector<Camera>& cameras,
                                const std::vector<Measurement>& measurements, double radius_m) {
  Reconstruction out;
  const std::vector<Measurement> ms = IdealVisible(cameras, measurements);
  out.cameras_used = static_cast<int>(ms.size());
  if (ms.empty()) return out;
  std::optional<Vec3> x;
  if (ms.size() == 1) {
    for (const Measurement& m : measurements) {
      if (m.visible) x = OnAxisSizeEstimate(cameras[static_cast<size_t>(m.camera)], m, radius_m);
    }
  } else {
    x = TriangulateCentres(cameras, measurements);
  }
  if (!x) {
    out.status = ReconstructionStatus::kDegenerate;
    return out;
  }
  out.status = ReconstructionStatus::kOk;
  out.position_m = *x;
  return out;
}

Reconstruction Reconstruct(ReconstructionMethod method, const std::vector<Camera>& cameras,
                           const std::vector<Measurement>& measurements, double radius_m) {
  if (method == ReconstructionMethod::kPaper) {
    return ReconstructPaper(cameras, measurements, radius_m);
  }
  return ReconstructFused(cameras, measurements, radius_m);
}

}  // namespace throwcam
