#include "imaging/part_pose.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/check.h"
#include "core/random.h"
#include "imaging/blobs.h"
#include "imaging/foreground.h"
#include "imaging/plant_view.h"
#include "imaging/polygon_coverage.h"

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

// Each view's pixels about the part at a pose (over its exposure): its roi.
std::vector<cv::Rect> Rois(const std::vector<PartView>& views, const PartGeometry& part,
                           const PartPose& pose, int margin_px) {
  std::vector<cv::Rect> rois;
  for (const PartView& view : views) {
    cv::Rect b;
    for (const PartPose& at : view.exposure.Poses(pose)) {
      const cv::Rect r = PartPixelBounds(*view.camera, part, at);
      if (r.area() == 0) {
        b = cv::Rect();  // not wholly in front at some instant: not drawn
        break;
      }
      b = b.area() == 0 ? r : (b | r);
    }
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

// One view's noise per channel, 8-bit rounding included.
double SigmaOf(const PartView& view) {
  THROWCAM_CHECK(view.noise_sigma_dn >= 0, "noise_sigma_dn =", view.noise_sigma_dn);
  return std::sqrt(view.noise_sigma_dn * view.noise_sigma_dn + kRoundingVarianceDn2);
}

// The drawn pixels of every view's roi, channel by channel, in one vector, each over its view's
// noise (whitened).
Eigen::VectorXd Drawn(const std::vector<PartView>& views, const std::vector<cv::Rect>& rois,
                      const PartGeometry& part, const PartLook& look, const PartPose& pose) {
  Eigen::VectorXd out(Length(rois));
  Eigen::Index k = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    if (rois[v].area() == 0) continue;
    // The average over the exposure's instants, as the renderer draws a moving part (one
    // instant for a still frame).
    const std::vector<PartPose> instants = views[v].exposure.Poses(pose);
    PartRaster raster =
        RasterPart(*views[v].camera, part, look, instants[0], *views[v].background, rois[v]);
    for (size_t i = 1; i < instants.size(); ++i) {
      raster.value +=
          RasterPart(*views[v].camera, part, look, instants[i], *views[v].background, rois[v]).value;
    }
    if (instants.size() > 1) raster.value /= static_cast<double>(instants.size());
    const double w = 1.0 / SigmaOf(views[v]);
    for (int j = 0; j < raster.value.rows; ++j) {
      const auto* row = raster.value.ptr<cv::Vec3d>(j);
      for (int i = 0; i < raster.value.cols; ++i) {
        for (int c = 0; c < 3; ++c) out(k++) = w * row[i][c];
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
    const double w = 1.0 / SigmaOf(views[v]);
    for (int j = rois[v].y; j < rois[v].y + rois[v].height; ++j) {
      const auto* row = frame.ptr<cv::Vec3b>(j);
      for (int i = rois[v].x; i < rois[v].x + rois[v].width; ++i) {
        for (int c = 0; c < 3; ++c) out(k++) = w * row[i][c];
      }
    }
  }
  return out;
}

// The drawn (whitened) pixels' derivatives with respect to the parameters, by central
// differences.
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

PartPoseUncertainty Uncertainty(const Eigen::MatrixXd& jacobian, const std::vector<Vec3>& axes) {
  PartPoseUncertainty out;
  out.axes = axes;
  out.information = jacobian.transpose() * jacobian;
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

// The cube's 23 turns besides the identity: signed permutations with determinant +1.
std::vector<Mat3> CubeTurns() {
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::vector<Mat3> out;
  for (const auto& perm : perms) {
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 s = Mat3::Zero();
      for (int col = 0; col < 3; ++col) s(perm[col], col) = (signs >> col) & 1 ? -1.0 : 1.0;
      if (s.determinant() > 0 && !s.isIdentity()) out.push_back(s);
    }
  }
  return out;
}

// Whether p lies on one of the mesh's triangles of colour `rgb` (within `tolerance` of its plane,
// inside its edges).
bool OnSurfaceOfColour(const TriangleMesh& mesh, const PartLook& look, const Vec3& p,
                       const std::array<int, 3>& rgb, double tolerance) {
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (look.face_rgb[t] != rgb) continue;
    const Vec3& a = mesh.vertices[mesh.triangles[t][0]];
    const Vec3& b = mesh.vertices[mesh.triangles[t][1]];
    const Vec3& c = mesh.vertices[mesh.triangles[t][2]];
    const Vec3 n = (b - a).cross(c - a);
    const double area2 = n.norm();
    if (!(area2 > 0)) continue;
    if (std::abs(n.dot(p - a)) > tolerance * area2) continue;
    // Barycentric: each sub-triangle's signed area along n.
    const double u = (c - b).cross(p - b).dot(n);
    const double v = (a - c).cross(p - c).dot(n);
    const double w = (b - a).cross(p - a).dot(n);
    const double slack = -tolerance * area2 * (b - a).norm();
    if (u >= slack && v >= slack && w >= slack) return true;
  }
  return false;
}

}  // namespace

std::vector<PartPose> PartExposure::Poses(const PartPose& mid) const {
  if (!Blurs()) return {mid};
  std::vector<PartPose> out;
  for (int j = 0; j < samples; ++j) {
    const double dt = exposure_s * ((j + 0.5) / samples - 0.5);
    PartPose at = mid;
    at.position_m += dt * velocity_m_s;
    const Vec3 turn = dt * angular_velocity_rad_s;
    if (turn.norm() > 0) {
      at.orientation = (Quat(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * mid.orientation).normalized();
    }
    out.push_back(at);
  }
  return out;
}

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
  if (part.kind == PartKind::kMesh) {
    // A mesh in its principal axes: those of the cube's turns that map its vertices onto its
    // vertices and each triangle onto one of the same colour.
    const TriangleMesh& mesh = *part.mesh;
    const double tolerance = 1e-9 * std::max(part.BoundingRadiusM(), 1e-12);
    const auto is_vertex = [&](const Vec3& p) {
      return std::any_of(mesh.vertices.begin(), mesh.vertices.end(),
                         [&](const Vec3& v) { return (v - p).norm() <= tolerance; });
    };
    for (const Mat3& s : CubeTurns()) {
      bool same = std::all_of(mesh.vertices.begin(), mesh.vertices.end(),
                              [&](const Vec3& v) { return is_vertex(s * v); });
      // Each triangle's points (its centroid and towards its corners) land on the surface, on
      // a triangle of its colour in its plane (a face's triangulation may differ).
      for (size_t t = 0; t < mesh.triangles.size() && same; ++t) {
        const auto& tri = mesh.triangles[t];
        const Vec3 centroid =
            (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
        for (int k = -1; k < 3 && same; ++k) {
          const Vec3 p = k < 0 ? centroid
                               : Vec3(0.8 * centroid + 0.2 * mesh.vertices[tri[static_cast<size_t>(k)]]);
          same = OnSurfaceOfColour(mesh, look, s * p, look.face_rgb[t], tolerance);
        }
      }
      if (same) out.push_back(s);
    }
    return out;
  }
  // A box: the turns that map its edges onto equal edges and each face onto one of its colour.
  const auto face = [](int axis, double sign) { return 2 * axis + (sign > 0 ? 0 : 1); };
  for (const Mat3& s : CubeTurns()) {
    bool same = true;
    for (int col = 0; col < 3 && same; ++col) {
      int to_axis = 0;  // where body axis `col` lands
      s.col(col).cwiseAbs().maxCoeff(&to_axis);
      same = std::abs(part.edges_m[to_axis] - part.edges_m[col]) <= 1e-12 * part.edges_m.norm();
      for (double sign : {1.0, -1.0}) {
        // The face across body axis `col` lands across axis to_axis, signed.
        const int from = face(col, sign);
        const int to = face(to_axis, sign * s(to_axis, col));
        same = same && look.face_rgb[static_cast<size_t>(from)] == look.face_rgb[static_cast<size_t>(to)];
      }
    }
    if (same) out.push_back(s);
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

Quat NearestSymmetric(const PartGeometry& part, const PartLook& look, const Quat& reference,
                      const Quat& estimate) {
  Quat best = estimate;
  double nearest = std::numeric_limits<double>::infinity();
  for (const Mat3& s : PartSymmetries(part, look)) {
    const Quat q = (estimate * Quat(s)).normalized();
    // A cylinder's by its axis alone (its roll is anything).
    const double d = part.kind == PartKind::kCylinder
                         ? -(q * Vec3::UnitZ()).dot(reference * Vec3::UnitZ())
                         : reference.angularDistance(q);
    if (d < nearest) {
      nearest = d;
      best = q;
    }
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
                                        const PartPose& pose) {
  const PartPoseFitOptions options;
  const std::vector<Vec3> axes = ObservableRotationAxes(part, pose.orientation);
  const std::vector<cv::Rect> rois = Rois(views, part, pose, options.margin_px);
  return Uncertainty(Jacobian(views, rois, part, look, pose, axes, options), axes);
}

PartPoseFit FitPartPose(const std::vector<PartView>& views, const PartGeometry& part,
                        const PartLook& look, const PartPose& initial,
                        const PartPoseFitOptions& options) {
  THROWCAM_CHECK(!views.empty(), "no view to fit the part's pose to");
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
    fit.rms = std::sqrt(cost / static_cast<double>(residual.size()));
    const bool small = delta.head<3>().norm() < 1e-8 && delta.tail(delta.size() - 3).norm() < 1e-8;
    if (!accepted || small) {
      fit.converged = true;
      ++fit.iterations;
      break;
    }
  }
  const std::vector<cv::Rect> rois = Rois(views, part, fit.pose, options.margin_px);
  axes = ObservableRotationAxes(part, fit.pose.orientation);
  fit.uncertainty = Uncertainty(Jacobian(views, rois, part, look, fit.pose, axes, options), axes);
  return fit;
}

namespace {

// A view's silhouette: where the frame differs from the background by more than the noise.
struct Silhouette {
  cv::Mat mask;  // CV_8U, the frame's size, 1 inside
  Vec2 centroid = Vec2::Zero();
  Mat2 second_moments = Mat2::Zero();
  int pixels = 0;
};

std::optional<Silhouette> FindSilhouette(const PartView& view) {
  // The stages the ball's detector starts with: the changed pixels, then their largest blob.
  const cv::Mat& frame = *view.frame;
  const int threshold = static_cast<int>(std::floor(std::max(10.0, 5.0 * view.noise_sigma_dn)));
  cv::Rect changed;
  cv::Mat mask = ChangedPixels(frame, *view.background, cv::Rect(0, 0, frame.cols, frame.rows),
                               threshold, &changed);
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::Mat::ones(3, 3, CV_8U));
  cv::Mat labels;
  const std::vector<Blob> blobs = ConnectedBlobs(mask, &labels);
  const Blob* best = nullptr;
  for (const Blob& b : blobs) {
    if (best == nullptr || b.area > best->area) best = &b;
  }
  constexpr int kMinPixels = 12;
  if (best == nullptr || best->area < kMinPixels) return std::nullopt;
  Silhouette s;
  s.mask = labels == best->label;
  s.mask /= 255;
  s.pixels = best->area;
  s.centroid = best->centroid;
  for (int v = 0; v < s.mask.rows; ++v) {
    const auto* row = s.mask.ptr<unsigned char>(v);
    for (int u = 0; u < s.mask.cols; ++u) {
      if (!row[u]) continue;
      const Vec2 d = Vec2(u, v) - s.centroid;
      s.second_moments += d * d.transpose();
    }
  }
  s.second_moments /= s.pixels;
  return s;
}

// How badly a pose's drawn outline covers the silhouettes: the squared difference of coverage
// and mask over each silhouette's bounds and the pose's.
double OutlineMismatch(const std::vector<PartView>& views, const std::vector<Silhouette>& silhouettes,
                       const PartGeometry& part, const PartPose& pose) {
  double cost = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    const Intrinsics& in = views[v].camera->intrinsics;
    const cv::Rect bounds = cv::boundingRect(silhouettes[v].mask);
    const cv::Rect drawn = PartPixelBounds(*views[v].camera, part, pose);
    if (drawn.area() == 0) return std::numeric_limits<double>::infinity();
    const cv::Rect roi = (bounds | drawn) & cv::Rect(0, 0, in.width_px, in.height_px);
    const cv::Mat coverage = PartCoverage(*views[v].camera, part, pose, roi);
    for (int j = 0; j < roi.height; ++j) {
      const auto* m = silhouettes[v].mask.ptr<unsigned char>(roi.y + j);
      const double* c = coverage.ptr<double>(j);
      for (int i = 0; i < roi.width; ++i) {
        const double d = c[i] - m[roi.x + i];
        cost += d * d;
      }
    }
    // The part's outline beyond the image counts as missed.
    cost += drawn.area() - (drawn & cv::Rect(0, 0, in.width_px, in.height_px)).area();
  }
  return cost;
}

}  // namespace

std::optional<PartPoseFit> InitialPartPose(const std::vector<PartView>& views,
                                           const PartGeometry& part, const PartLook& look) {
  std::vector<PartView> seeing;
  std::vector<Silhouette> silhouettes;
  for (const PartView& view : views) {
    std::optional<Silhouette> s = FindSilhouette(view);
    if (!s) continue;
    seeing.push_back(view);
    silhouettes.push_back(std::move(*s));
  }
  if (seeing.size() < 2) return std::nullopt;
  // The centre: the point nearest every centroid's ray (least squares).
  Mat3 a = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  for (size_t v = 0; v < seeing.size(); ++v) {
    const Vec3 d = PixelRay(*seeing[v].camera, silhouettes[v].centroid.x(), silhouettes[v].centroid.y());
    const Mat3 p = Mat3::Identity() - d * d.transpose();
    a += p;
    b += p * seeing[v].camera->pose.Center();
  }
  PartPose start;
  start.position_m = a.ldlt().solve(b);
  std::vector<Quat> candidates;
  if (part.kind == PartKind::kCylinder) {
    // Each silhouette's long axis and the camera's centre span a plane that holds the
    // cylinder's axis: the axis is the direction across all their normals.
    Mat3 normals = Mat3::Zero();
    for (size_t v = 0; v < seeing.size(); ++v) {
      const Eigen::SelfAdjointEigenSolver<Mat2> e(silhouettes[v].second_moments);
      const double elongation = (e.eigenvalues()(1) - e.eigenvalues()(0)) /
                                std::max(1e-12, e.eigenvalues().sum());
      const Vec2 m = silhouettes[v].centroid;
      const Vec2 along = m + 10.0 * e.eigenvectors().col(1);
      const Vec3 n = PixelRay(*seeing[v].camera, m.x(), m.y())
                         .cross(PixelRay(*seeing[v].camera, along.x(), along.y()))
                         .normalized();
      normals += elongation * n * n.transpose();
    }
    const Vec3 axis = Eigen::SelfAdjointEigenSolver<Mat3>(normals).eigenvectors().col(0);
    candidates.push_back(Quat::FromTwoVectors(Vec3::UnitZ(), axis));
    candidates.push_back(Quat::FromTwoVectors(Vec3::UnitZ(), -axis));
  }
  // A fixed spread of turns (the same for every call).
  Rng rng(0x7061727473ULL, 0);  // "parts"
  const int spread = part.kind == PartKind::kCylinder ? 60 : 400;
  for (int i = 0; i < spread; ++i) {
    candidates.push_back(Quat(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()).normalized());
  }
  std::vector<std::pair<double, Quat>> scored;
  for (const Quat& q : candidates) {
    PartPose pose = start;
    pose.orientation = q;
    scored.emplace_back(OutlineMismatch(seeing, silhouettes, part, pose), q);
  }
  std::sort(scored.begin(), scored.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::optional<PartPoseFit> best;
  constexpr int kRefined = 4;
  for (size_t i = 0; i < scored.size() && i < kRefined; ++i) {
    if (!std::isfinite(scored[i].first)) break;
    PartPose pose = start;
    pose.orientation = scored[i].second;
    PartPoseFit fit = FitPartPose(seeing, part, look, pose);
    if (!best || fit.rms < best->rms) best = std::move(fit);
  }
  // A start far off can need more steps than a tracked frame: the best on to convergence.
  PartPoseFitOptions longer;
  longer.max_iterations = 200;
  if (best && !best->converged) best = FitPartPose(seeing, part, look, best->pose, longer);
  // A silhouette seen from few sides can look nearly the same turned half about one of the
  // part's axes (an L-shaped bracket's legs swapped front for back): the best fit's half turns
  // that are not symmetries of the part are fitted too, and the best of all kept.
  if (best && part.kind != PartKind::kCylinder) {
    const std::vector<Mat3> symmetries = PartSymmetries(part, look);
    const PartPose found = best->pose;
    for (int axis = 0; axis < 3; ++axis) {
      const Mat3 half = Eigen::AngleAxisd(kPi, Vec3::Unit(axis)).toRotationMatrix();
      const bool symmetric = std::any_of(symmetries.begin(), symmetries.end(), [&](const Mat3& m) {
        return (m - half).norm() < 1e-9;
      });
      if (symmetric) continue;
      PartPose flipped = found;
      flipped.orientation = (found.orientation * Quat(half)).normalized();
      PartPoseFit fit = FitPartPose(seeing, part, look, flipped, longer);
      if (fit.rms < best->rms) best = std::move(fit);
    }
  }
  return best;
}

}  // namespace throwcam
