#include "imaging/part_pose.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace throwcam {
namespace {

// 8-bit rounding's variance, DN^2 per channel.
constexpr double kRoundingVarianceDn2 = 1.0 / 12.0;

Vec3 Axis(const Quat& orientation) { return orientation.normalized() * Vec3::UnitZ(); }

// Two unit vectors across `axis`, right-handed with it.
std::pair<Vec3, Vec3> Across(const Vec3& axis) {
  const Vec3 a = axis.normalized();
  const Vec3 helper = std::abs(a.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 b1 = a.cross(helper).normalized();
  return {b1, a.cross(b1)};
}

Vec3 RotationVector(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// The pose moved by the parameters: position, then turns about `axes` (world).
PartPose Moved(const PartPose& pose, const std::vector<Vec3>& axes, const Eigen::VectorXd& delta) {
  PartPose out = pose;
  out.position_m += delta.head<3>();
  Vec3 turn = Vec3::Zero();
  for (size_t i = 0; i < axes.size(); ++i) turn += delta(3 + static_cast<Eigen::Index>(i)) * axes[i];
  const double angle = turn.norm();
  if (angle > 0) {
    out.orientation = (Quat(Eigen::AngleAxisd(angle, turn / angle)) * pose.orientation).normalized();
  }
  return out;
}

// Each view's pixels about the part at a pose: its roi.
std::vector<cv::Rect> Rois(const std::vector<PartView>& views, const PartGeometry& part,
                           const PartPose& pose, int margin_px) {
  std::vector<cv::Rect> rois;
  for (const PartView& view : views) {
    cv::Rect b = PartPixelBounds(*view.camera, part, pose);
    if (b.area() > 0) {
      b = cv::Rect(b.x - margin_px, b.y - margin_px, b.width + 2 * margin_px,
                   b.height + 2 * margin_px);
    }
    const Intrinsics& in = view.camera->intrinsics;
    rois.push_back(b & cv::Rect(0, 0, in.width_px, in.height_px));
  }
  return rois;
}

Eigen::Index Length(const std::vector<cv::Rect>& rois) {
  Eigen::Index n = 0;
  for (const cv::Rect& r : rois) n += 3 * static_cast<Eigen::Index>(r.area());
  return n;
}

// The drawn pixels of every view's roi, channel by channel, in one vector.
Eigen::VectorXd Drawn(const std::vector<PartView>& views, const std::vector<cv::Rect>& rois,
                      const PartGeometry& part, const PartLook& look, const PartPose& pose) {
  Eigen::VectorXd out(Length(rois));
  Eigen::Index k = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    if (rois[v].area() == 0) continue;
    const PartRaster raster =
        RasterPart(*views[v].camera, part, look, pose, *views[v].background, rois[v]);
    for (int j = 0; j < raster.value.rows; ++j) {
      const auto* row = raster.value.ptr<cv::Vec3d>(j);
      for (int i = 0; i < raster.value.cols; ++i) {
        for (int c = 0; c < 3; ++c) out(k++) = row[i][c];
      }
    }
  }
  return out;
}

Eigen::VectorXd Recorded(const std::vector<PartView>& views, const std::vector<cv::Rect>& rois) {
  Eigen::VectorXd out(Length(rois));
  Eigen::Index k = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    if (rois[v].area() == 0) continue;
    const cv::Mat& frame = *views[v].frame;
    THROWCAM_CHECK(frame.type() == CV_8UC3 && frame.size() == views[v].background->size(),
                   "a view's frame must be 8-bit BGR of its background's size");
    for (int j = rois[v].y; j < rois[v].y + rois[v].height; ++j) {
      const auto* row = frame.ptr<cv::Vec3b>(j);
      for (int i = rois[v].x; i < rois[v].x + rois[v].width; ++i) {
        for (int c = 0; c < 3; ++c) out(k++) = row[i][c];
      }
    }
  }
  return out;
}

// The drawn pixels' derivatives with respect to the parameters, by central differences.
Eigen::MatrixXd Jacobian(const std::vector<PartView>& views, const std::vector<cv::Rect>& rois,
                         const PartGeometry& part, const PartLook& look, const PartPose& pose,
                         const std::vector<Vec3>& axes, const PartPoseFitOptions& options) {
  const Eigen::Index k = 3 + static_cast<Eigen::Index>(axes.size());
  Eigen::MatrixXd jacobian(Length(rois), k);
  for (Eigen::Index p = 0; p < k; ++p) {
    const double h = p < 3 ? options.position_step_m : options.rotation_step_rad;
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(k);
    delta(p) = h;
    const Eigen::VectorXd plus = Drawn(views, rois, part, look, Moved(pose, axes, delta));
    const Eigen::VectorXd minus = Drawn(views, rois, part, look, Moved(pose, axes, -delta));
    jacobian.col(p) = (plus - minus) / (2.0 * h);
  }
  return jacobian;
}

PartPoseUncertainty Uncertainty(const Eigen::MatrixXd& jacobian, const std::vector<Vec3>& axes,
                                double variance_dn2) {
  PartPoseUncertainty out;
  out.axes = axes;
  out.information = jacobian.transpose() * jacobian / variance_dn2;
  for (Eigen::Index i = 0; i < jacobian.rows(); ++i) {
    if (jacobian.row(i).squaredNorm() > 0) ++out.pixels;
  }
  out.pixels /= 3;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(out.information);
  const double largest = eigen.eigenvalues().maxCoeff();
  if (largest > 0 && eigen.eigenvalues().minCoeff() > 1e-12 * largest) {
    out.covariance = out.information.inverse();
  }
  return out;
}

}  // namespace

std::vector<Vec3> ObservableRotationAxes(const PartGeometry& part, const Quat& orientation) {
  if (part.kind == PartKind::kCylinder) {
    const auto [b1, b2] = Across(Axis(orientation));
    return {b1, b2};
  }
  return {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
}

std::optional<Vec3> UnobservableRotationAxis(const PartGeometry& part, const Quat& orientation) {
  if (part.kind == PartKind::kCylinder) return Axis(orientation);
  return std::nullopt;
}

std::vector<Mat3> PartSymmetries(const PartGeometry& part, const PartLook& look) {
  THROWCAM_CHECK(static_cast<int>(look.face_rgb.size()) == part.FaceCount(), "the look has",
                 look.face_rgb.size(), "face colours for", part.FaceCount(), "faces");
  std::vector<Mat3> out = {Mat3::Identity()};
  if (part.kind == PartKind::kCylinder) {
    if (look.face_rgb[1] == look.face_rgb[2]) out.push_back(Eigen::AngleAxisd(kPi, Vec3::UnitX()).toRotationMatrix());
    return out;
  }
  // The cube's 24 turns: signed permutations with determinant +1.
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const auto face = [](int axis, double sign) { return 2 * axis + (sign > 0 ? 0 : 1); };
  for (const auto& perm : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 s = Mat3::Zero();
      for (int col = 0; col < 3; ++col) s(perm[col], col) = (signs >> col) & 1 ? -1.0 : 1.0;
      if (s.determinant() < 0 || s.isIdentity()) continue;
      bool same = true;
      for (int col = 0; col < 3 && same; ++col) {
        same = std::abs(part.edges_m[perm[col]] - part.edges_m[col]) <= 1e-12 * part.edges_m.norm();
        for (double sign : {1.0, -1.0}) {
          // The face across body axis `col` lands across axis perm[col], signed.
          const int from = face(col, sign);
          const int to = face(perm[col], sign * s(perm[col], col));
          same = same && look.face_rgb[static_cast<size_t>(from)] == look.face_rgb[static_cast<size_t>(to)];
        }
      }
      if (same) out.push_back(s);
    }
  }
  return out;
}

Vec3 OrientationError(const PartGeometry& part, const PartLook& look, const Quat& truth,
                      const Quat& estimate) {
  const std::vector<Mat3> symmetries = PartSymmetries(part, look);
  if (part.kind == PartKind::kCylinder) {
    // The turn of the axis alone: the roll is not part of the estimate.
    const Vec3 a = Axis(truth);
    Vec3 b = Axis(estimate);
    if (symmetries.size() > 1 && a.dot(b) < 0) b = -b;
    const Vec3 n = a.cross(b);
    const double s = n.norm();
    if (s > 0) return std::atan2(s, a.dot(b)) * n / s;
    return a.dot(b) < 0 ? Vec3(kPi * Across(a).first) : Vec3(Vec3::Zero());
  }
  const Mat3 rt = truth.normalized().toRotationMatrix();
  const Mat3 re = estimate.normalized().toRotationMatrix();
  Vec3 best = Vec3::Constant(std::numeric_limits<double>::infinity());
  for (const Mat3& s : symmetries) {
    const Vec3 e = RotationVector(re * s * rt.transpose());
    if (e.norm() < best.norm()) best = e;
  }
  return best;
}

Mat3 PartPoseUncertainty::PositionCovariance() const {
  if (covariance.size() == 0) return Mat3::Constant(std::numeric_limits<double>::infinity());
  return covariance.topLeftCorner<3, 3>();
}

Mat3 PartPoseUncertainty::RotationCovariance() const {
  if (covariance.size() == 0) return Mat3::Constant(std::numeric_limits<double>::infinity());
  Eigen::Matrix<double, 3, Eigen::Dynamic> basis(3, static_cast<Eigen::Index>(axes.size()));
  for (size_t i = 0; i < axes.size(); ++i) basis.col(static_cast<Eigen::Index>(i)) = axes[i];
  const Eigen::Index k = static_cast<Eigen::Index>(axes.size());
  return basis * covariance.bottomRightCorner(k, k) * basis.transpose();
}

PartPoseUncertainty PartPoseInformation(const std::vector<PartView>& views,
                                        const PartGeometry& part, const PartLook& look,
                                        const PartPose& pose, double noise_sigma_dn) {
  THROWCAM_CHECK(noise_sigma_dn >= 0, "noise_sigma_dn =", noise_sigma_dn);
  const PartPoseFitOptions options;
  const std::vector<Vec3> axes = ObservableRotationAxes(part, pose.orientation);
  const std::vector<cv::Rect> rois = Rois(views, part, pose, options.margin_px);
  return Uncertainty(Jacobian(views, rois, part, look, pose, axes, options), axes,
                     noise_sigma_dn * noise_sigma_dn + kRoundingVarianceDn2);
}

PartPoseFit FitPartPose(const std::vector<PartView>& views, const PartGeometry& part,
                        const PartLook& look, const PartPose& initial, double noise_sigma_dn,
                        const PartPoseFitOptions& options) {
  THROWCAM_CHECK(!views.empty() && noise_sigma_dn >= 0, "views =", views.size(),
                 "noise_sigma_dn =", noise_sigma_dn);
  const double variance = noise_sigma_dn * noise_sigma_dn + kRoundingVarianceDn2;
  PartPoseFit fit;
  fit.pose = initial;
  double lambda = 1e-3;
  Eigen::MatrixXd jacobian;
  std::vector<Vec3> axes;
  for (fit.iterations = 0; fit.iterations < options.max_iterations; ++fit.iterations) {
    axes = ObservableRotationAxes(part, fit.pose.orientation);
    const std::vector<cv::Rect> rois = Rois(views, part, fit.pose, options.margin_px);
    if (Length(rois) == 0) break;
    const Eigen::VectorXd recorded = Recorded(views, rois);
    const Eigen::VectorXd residual = recorded - Drawn(views, rois, part, look, fit.pose);
    const double cost = residual.squaredNorm();
    jacobian = Jacobian(views, rois, part, look, fit.pose, axes, options);
    const Eigen::MatrixXd h = jacobian.transpose() * jacobian;
    const Eigen::VectorXd g = jacobian.transpose() * residual;
    bool accepted = false;
    Eigen::VectorXd delta;
    for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
      Eigen::MatrixXd damped = h;
      damped.diagonal() *= 1.0 + lambda;
      delta = damped.ldlt().solve(g);
      const PartPose moved = Moved(fit.pose, axes, delta);
      const double moved_cost = (recorded - Drawn(views, rois, part, look, moved)).squaredNorm();
      if (moved_cost <= cost) {
        fit.pose = moved;
        accepted = true;
        lambda = std::max(1e-9, lambda / 10.0);
      } else {
        lambda *= 10.0;
      }
    }
    fit.rms_dn = std::sqrt(cost / static_cast<double>(residual.size()));
    const bool small = delta.head<3>().norm() < 1e-8 && delta.tail(delta.size() - 3).norm() < 1e-8;
    if (!accepted || small) {
      fit.converged = true;
      ++fit.iterations;
      break;
    }
  }
  const std::vector<cv::Rect> rois = Rois(views, part, fit.pose, options.margin_px);
  axes = ObservableRotationAxes(part, fit.pose.orientation);
  fit.uncertainty = Uncertainty(Jacobian(views, rois, part, look, fit.pose, axes, options), axes, variance);
  return fit;
}

}  // namespace throwcam
