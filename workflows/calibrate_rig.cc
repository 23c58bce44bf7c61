#include "workflows/calibrate_rig.h"

// Ceres' own headers one by one (ceres.h brings its automatic differentiation too: a minute of
// compiling on two cores for nothing used here).
#include <ceres/cost_function.h>
#include <ceres/sized_cost_function.h>
#include <ceres/covariance.h>
#include <ceres/evaluation_callback.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <tuple>

#include "core/check.h"
#include "dynamics/flight_sensitivity.h"
#include "imaging/image_pipeline.h"
#include "imaging/reconstruction.h"
#include "imaging/sphere_model.h"
#include "prediction/physics_predictor.h"
#include "studies/study_error.h"
#include "workflows/dataset.h"
#include "studies/csv_writer.h"
#include "workflows/observe.h"

namespace throwcam {

const char* CameraParamName(int index) {
  static constexpr std::array<const char*, kCalParams> kNames = {
      "position_x_m", "position_y_m", "position_z_m", "angle_x_rad", "angle_y_rad",
      "angle_z_rad",  "focal_scale",  "cx_px",        "cy_px",       "k1",
      "p1",           "p2",           "clock_s",     "clock_rate"};
  THROWCAM_CHECK(index >= 0 && index < kCalParams, "camera parameter", index);
  return kNames[static_cast<size_t>(index)];
}

namespace {

std::string Fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string Fmt(const char* format, ...) {
  va_list args;
  va_start(args, format);
  char buffer[1024];
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

Mat3 RotationOf(const Vec3& w) {
  const double a = w.norm();
  if (a < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

Vec3 LogOf(const Mat3& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// Distortion coefficients refined: k1, p1, p2 in OpenCV's order (a fisheye's k1, k3, k4).
constexpr std::array<int, 3> kRefinedDistortion = {0, 2, 3};

}  // namespace

Camera RefinedCamera(const Camera& believed, const CameraVector& d) {
  Camera c = believed;
  const Mat3 rw = RotationOf(d.segment<3>(kCalAngle));
  const Vec3 centre = believed.pose.Center() + d.segment<3>(kCalPosition);
  c.pose.rotation = believed.pose.rotation * rw.transpose();
  c.pose.translation = -c.pose.rotation * centre;
  c.intrinsics.fx_px *= 1.0 + d[kCalFocal];
  c.intrinsics.fy_px *= 1.0 + d[kCalFocal];
  c.intrinsics.cx_px += d[kCalPrincipal];
  c.intrinsics.cy_px += d[kCalPrincipal + 1];
  for (size_t i = 0; i < kRefinedDistortion.size(); ++i) {
    c.intrinsics.distortion[static_cast<size_t>(kRefinedDistortion[i])] +=
        d[kCalK1 + static_cast<int>(i)];
  }
  return c;
}

CameraVector RefinementBetween(const Camera& believed, const Camera& truth) {
  CameraVector d = CameraVector::Zero();
  d.segment<3>(kCalPosition) = truth.pose.Center() - believed.pose.Center();
  d.segment<3>(kCalAngle) = LogOf(truth.pose.rotation.transpose() * believed.pose.rotation);
  d[kCalFocal] = truth.intrinsics.fx_px / believed.intrinsics.fx_px - 1.0;
  d[kCalPrincipal] = truth.intrinsics.cx_px - believed.intrinsics.cx_px;
  d[kCalPrincipal + 1] = truth.intrinsics.cy_px - believed.intrinsics.cy_px;
  for (size_t i = 0; i < kRefinedDistortion.size(); ++i) {
    const auto k = static_cast<size_t>(kRefinedDistortion[i]);
    d[kCalK1 + static_cast<int>(i)] = truth.intrinsics.distortion[k] - believed.intrinsics.distortion[k];
  }
  return d;
}

namespace {

}  // namespace

Eigen::Matrix<double, 3, 2> AnchorPrincipalTurn(const Camera& camera) {
  // A body turn w_b moves the image by (-fx w_by, fy w_bx) near the axis: a principal point's
  // move (dcx, dcy) is the turn w_b = (dcy / fy, -dcx / fx, 0), about the world's axes R^T w_b.
  Eigen::Matrix<double, 3, 2> body = Eigen::Matrix<double, 3, 2>::Zero();
  body(0, 1) = 1.0 / camera.intrinsics.fy_px;
  body(1, 0) = -1.0 / camera.intrinsics.fx_px;
  return camera.pose.rotation.transpose() * body;
}

namespace {

// (u, v, r) of the ball in the camera's own (distorted) pixels.
std::optional<Vec3> PredictOwnPixels(const Camera& camera, const Vec3& x, double radius_m) {
  const auto ideal = PredictSphere(camera, x, radius_m);
  if (!ideal) return std::nullopt;
  Measurement m;
  m.visible = true;
  m.center_px = ideal->center_px;
  m.radius_px = ideal->radius_px;
  const Measurement own = FromIdealPixels(camera, m);
  return Vec3(own.center_px.x(), own.center_px.y(), own.radius_px);
}

// d (u, v, r) / d x of PredictOwnPixels by central differences (empty where a step leaves the
// ball behind the camera).
std::optional<Mat3> OwnPixelsJacobian(const Camera& camera, const Vec3& x, double radius_m) {
  Mat3 j;
  for (int i = 0; i < 3; ++i) {
    Vec3 e = Vec3::Zero();
    e[i] = 1e-6;
    const auto hp = PredictOwnPixels(camera, x + e, radius_m);
    const auto hm = PredictOwnPixels(camera, x - e, radius_m);
    if (!hp || !hm) return std::nullopt;
    j.col(i) = (*hp - *hm) / 2e-6;
  }
  return j;
}

// The throw's parameter block: position and velocity at its reference time, C_d, spin state.
constexpr int kThrowParams = 10;
constexpr int kThrowDrag = 6;
constexpr int kThrowSpin = 7;

struct Observation {
  int throw_index = 0, frame = 0, camera = 0;
  Vec3 z = Vec3::Zero();  // measured u, v, r (own pixels)
  bool centre_only = false;
  double stamp_s = 0.0;     // since the throw's reference time
  double session_s = 0.0;   // its stamp since the session's middle (a clock rate's lever)
  double row_time_s = 0.0;  // a rolling shutter's row, after the frame's stamp
  Mat3 whiten = Mat3::Identity();  // residual = whiten (h - z)
  Mat3 per_view = Mat3::Zero();    // the covariance's per-view part (roundness, jitter)
  double sigma_center_px = 0.0, sigma_radius_px = 0.0;  // the detector's, as weighted
  // The flight where the camera saw it, at the current parameters (the callback's).
  Vec3 x = Vec3::Zero(), v = Vec3::Zero();
  Eigen::Matrix<double, 3, kThrowParams> dx = Eigen::Matrix<double, 3, kThrowParams>::Zero();
  bool flown = false;
};

// Everything the cost functions read: the observations, the believed cameras and the current
// parameters (owned here; Ceres changes them in place). The parameters are kept in scaled
// units, each value divided by its scale (a prior sigma, or a typical size), so that the
// problem's columns are alike in size: Ceres' steps and the covariance's condition number
// depend on it (the clocks are microseconds, the principal points pixels).
using ThrowVector = Eigen::Matrix<double, kThrowParams, 1>;
using CameraMatrix = Eigen::Matrix<double, kCalParams, kCalParams>;
struct Adjustment {
  std::vector<Camera> believed;
  std::vector<std::array<double, kThrowParams>> throws;  // scaled
  std::vector<std::array<double, kCalParams>> cameras;   // scaled
  double radius = 0.0;                                   // scaled, about the study's
  ThrowVector throw_scale = ThrowVector::Ones();
  std::vector<CameraVector> camera_scale;
  double radius_scale = 1.0;
  double radius0 = 0.0;
  // Each camera's detector bias: a constant offset of its centres and sizes (the ball's shading,
  // the outline's edge model), scaled by its prior sigma bias_scale (0: none).
  std::vector<std::array<double, 3>> bias;
  double bias_scale = 0.0;

  ThrowVector Throw(int k) const {
    return Eigen::Map<const ThrowVector>(throws[static_cast<size_t>(k)].data()).cwiseProduct(throw_scale);
  }
  void SetThrow(int k, const ThrowVector& v) {
    Eigen::Map<ThrowVector>(throws[static_cast<size_t>(k)].data()) = v.cwiseQuotient(throw_scale);
  }
  // A camera's values as stored (unscaled), and as the camera's refinement: the anchor stores
  // its effective heading (its turn about the vertical with its principal point's) in place of
  // its turn about the vertical, which the map turns back.
  std::vector<CameraMatrix> camera_map;
  CameraVector Stored(int c) const {
    return Eigen::Map<const CameraVector>(cameras[static_cast<size_t>(c)].data())
        .cwiseProduct(camera_scale[static_cast<size_t>(c)]);
  }
  CameraVector Delta(int c) const { return camera_map[static_cast<size_t>(c)] * Stored(c); }
  double Radius() const { return radius0 + radius_scale * radius; }
  std::vector<Observation> obs;
  std::vector<std::vector<int>> obs_of_throw;
  Vec3 gravity = Vec3(0, 0, -9.81);
  double drag_per_cd = 0.0;
  double lift_per_m = 0.0;
  std::unique_ptr<SensitivityIntegrator> integrator = std::make_unique<SensitivityIntegrator>();
  bool flight_failed = false;

  LiftingFlight Flight(int k) const {
    const ThrowVector p = Throw(k);
    LiftingFlight f;
    f.gravity_m_s2 = gravity;
    f.drag_per_m = drag_per_cd * p[kThrowDrag];
    f.lift_per_m = lift_per_m;
    f.spin_state = Vec3(p[kThrowSpin], p[kThrowSpin + 1], p[kThrowSpin + 2]);
    return f;
  }

  double QueryTime(const Observation& o) const {
    const CameraVector d = Delta(o.camera);
    return o.stamp_s + o.row_time_s + d[kCalClock] + d[kCalRate] * o.session_s;
  }

  // Flies every throw to each of its observations' times (each camera's clock applied).
  void FlyAll() {
    flight_failed = false;
    for (size_t k = 0; k < throws.size(); ++k) {
      const std::vector<int>& ids = obs_of_throw[k];
      std::vector<int> order = ids;
      std::vector<double> t(ids.size());
      for (size_t i = 0; i < ids.size(); ++i) t[i] = QueryTime(obs[static_cast<size_t>(ids[i])]);
      std::vector<size_t> idx(ids.size());
      std::iota(idx.begin(), idx.end(), 0);
      std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return t[a] < t[b]; });
      std::vector<double> times;
      std::vector<int> slot(ids.size());
      for (size_t i : idx) {
        const double ti = std::max(t[i], 1e-9);
        if (times.empty() || ti > times.back() + 1e-12) times.push_back(ti);
        slot[i] = static_cast<int>(times.size()) - 1;
      }
      const ThrowVector p = Throw(static_cast<int>(k));
      try {
        const SensitiveTrajectory f = integrator->Fly(Flight(static_cast<int>(k)),
                                                      Vec3(p[0], p[1], p[2]),
                                                      Vec3(p[3], p[4], p[5]), times, true);
        for (size_t i = 0; i < ids.size(); ++i) {
          Observation& o = obs[static_cast<size_t>(ids[i])];
          const auto s = static_cast<size_t>(slot[i]);
          o.x = f.position_m[s];
          o.v = f.velocity_m_s[s];
          o.dx.setZero();
          o.dx.leftCols<3>() = Mat3::Identity();
          o.dx.middleCols<3>(3) = f.d_position[s].leftCols<3>();
          o.dx.col(kThrowDrag) = f.d_position[s].col(3) * drag_per_cd;
          o.dx.rightCols<3>() = f.d_position[s].rightCols<3>();
          o.flown = true;
        }
      } catch (const Error&) {
        flight_failed = true;
        for (int id : ids) obs[static_cast<size_t>(id)].flown = false;
      }
    }
  }
};

class FlightCallback : public ceres::EvaluationCallback {
 public:
  explicit FlightCallback(Adjustment* a) : a_(a) {}
  void PrepareForEvaluation(bool /*jacobians*/, bool new_point) override {
    if (new_point) a_->FlyAll();
  }

 private:
  Adjustment* a_;
};

// One detection: blocks throw (10), camera (13), radius (1); residuals whitened (u, v, r).
class DetectionCost : public ceres::CostFunction {
 public:
  DetectionCost(const Adjustment* a, int id) : a_(a), id_(id) {
    set_num_residuals(3);
    mutable_parameter_block_sizes()->push_back(kThrowParams);
    mutable_parameter_block_sizes()->push_back(kCalParams);
    mutable_parameter_block_sizes()->push_back(1);
    mutable_parameter_block_sizes()->push_back(3);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Observation& o = a_->obs[static_cast<size_t>(id_)];
    if (!o.flown) return false;
    const Camera& believed = a_->believed[static_cast<size_t>(o.camera)];
    const CameraVector& scale = a_->camera_scale[static_cast<size_t>(o.camera)];
    const CameraMatrix& map = a_->camera_map[static_cast<size_t>(o.camera)];
    const CameraVector d = map * Eigen::Map<const CameraVector>(parameters[1]).cwiseProduct(scale);
    const double radius = a_->radius0 + a_->radius_scale * parameters[2][0];
    const Camera camera = RefinedCamera(believed, d);
    const auto h = PredictOwnPixels(camera, o.x, radius);
    if (!h) return false;
    // The camera's detector bias (scaled: in units of its prior sigma).
    const Vec3 bias = a_->bias_scale * Eigen::Map<const Vec3>(parameters[3]);
    Eigen::Map<Vec3> res(residuals);
    res = o.whiten * (*h + bias - o.z);
    if (jacobians != nullptr && jacobians[3] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> jb(jacobians[3]);
      jb = o.whiten * a_->bias_scale;
    }
    if (jacobians == nullptr) return true;

    // d h / d x, d h / d R and d h / d (camera) by central differences of the exact model.
    const std::optional<Mat3> dh_dx = OwnPixelsJacobian(camera, o.x, radius);
    if (!dh_dx) return false;
    const Mat3& hx = *dh_dx;
    if (jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, kThrowParams, Eigen::RowMajor>> j(jacobians[0]);
      j = o.whiten * hx * o.dx * a_->throw_scale.asDiagonal();
    }
    if (jacobians[1] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 3, kCalParams, Eigen::RowMajor>> j(jacobians[1]);
      static constexpr std::array<double, kCalClock> kStep = {
          1e-6, 1e-6, 1e-6, 1e-7, 1e-7, 1e-7, 1e-7, 1e-4, 1e-4, 1e-6, 1e-7, 1e-7};
      for (int i = 0; i < kCalClock; ++i) {
        CameraVector dp = d, dm = d;
        dp[i] += kStep[static_cast<size_t>(i)];
        dm[i] -= kStep[static_cast<size_t>(i)];
        const auto hp = PredictOwnPixels(RefinedCamera(believed, dp), o.x, radius);
        const auto hm = PredictOwnPixels(RefinedCamera(believed, dm), o.x, radius);
        if (!hp || !hm) return false;
        j.col(i) = o.whiten * (*hp - *hm) / (2 * kStep[static_cast<size_t>(i)]);
      }
      j.col(kCalClock) = o.whiten * hx * o.v;
      j.col(kCalRate) = j.col(kCalClock) * o.session_s;
      j = j * map * scale.asDiagonal();
    }
    if (jacobians[2] != nullptr) {
      const auto hp = PredictOwnPixels(camera, o.x, radius + 1e-7);
      const auto hm = PredictOwnPixels(camera, o.x, radius - 1e-7);
      if (!hp || !hm) return false;
      Eigen::Map<Vec3> jr(jacobians[2]);
      jr = o.whiten * (*hp - *hm) / 2e-7 * a_->radius_scale;
    }
    return true;
  }

 private:
  const Adjustment* a_;
  int id_;
};

// A linear Gaussian prior over several blocks: residual = root (x - mean), x the free values
// gathered from the blocks (block b's value i at entry index[b][i], -1: not in the prior).
class LinearPrior : public ceres::CostFunction {
 public:
  LinearPrior(std::vector<int> sizes, std::vector<std::vector<int>> index, Eigen::MatrixXd root,
              Eigen::VectorXd mean)
      : index_(std::move(index)), root_(std::move(root)), mean_(std::move(mean)) {
    set_num_residuals(static_cast<int>(root_.rows()));
    for (int s : sizes) mutable_parameter_block_sizes()->push_back(s);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Eigen::VectorXd x(mean_.size());
    for (size_t b = 0; b < index_.size(); ++b) {
      for (size_t i = 0; i < index_[b].size(); ++i) {
        if (index_[b][i] >= 0) x[index_[b][i]] = parameters[b][i];
      }
    }
    Eigen::Map<Eigen::VectorXd> res(residuals, root_.rows());
    res = root_ * (x - mean_);
    if (jacobians == nullptr) return true;
    for (size_t b = 0; b < index_.size(); ++b) {
      if (jacobians[b] == nullptr) continue;
      const auto cols = static_cast<int>(index_[b].size());
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> j(
          jacobians[b], root_.rows(), cols);
      j.setZero();
      for (int i = 0; i < cols; ++i) {
        if (index_[b][static_cast<size_t>(i)] >= 0) j.col(i) = root_.col(index_[b][static_cast<size_t>(i)]);
      }
    }
    return true;
  }

 private:
  std::vector<std::vector<int>> index_;
  Eigen::MatrixXd root_;
  Eigen::VectorXd mean_;
};

// A measured distance between two cameras' centres: (|c_a - c_b| - d) / sigma over their
// blocks (scaled: the centre's move is scale * u).
class BaselineCost : public ceres::SizedCostFunction<1, kCalParams, kCalParams> {
 public:
  BaselineCost(Vec3 a0, Vec3 b0, Vec3 scale_a, Vec3 scale_b, double distance, double sigma)
      : a0_(a0), b0_(b0), sa_(scale_a), sb_(scale_b), d_(distance), sigma_(sigma) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Vec3 a = a0_ + sa_.cwiseProduct(Eigen::Map<const Vec3>(parameters[0] + kCalPosition));
    const Vec3 b = b0_ + sb_.cwiseProduct(Eigen::Map<const Vec3>(parameters[1] + kCalPosition));
    const double n = (a - b).norm();
    residuals[0] = (n - d_) / sigma_;
    if (jacobians == nullptr) return true;
    const Vec3 u = n > 0 ? Vec3((a - b) / n) : Vec3::Zero();
    for (int k = 0; k < 2; ++k) {
      if (jacobians[k] == nullptr) continue;
      std::fill(jacobians[k], jacobians[k] + kCalParams, 0.0);
      const Vec3 g = (k == 0 ? 1.0 : -1.0) * u.cwiseProduct(k == 0 ? sa_ : sb_) / sigma_;
      for (int i = 0; i < 3; ++i) jacobians[k][kCalPosition + i] = g[i];
    }
    return true;
  }

 private:
  Vec3 a0_, b0_, sa_, sb_;
  double d_, sigma_;
};

// The upper-triangular root of an information matrix: R^T R = information.
Eigen::MatrixXd InformationRoot(const Eigen::MatrixXd& covariance) {
  const Eigen::MatrixXd information = covariance.inverse();
  Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (information + information.transpose()));
  return llt.matrixU();
}

double MedianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The chi-square distribution's p-quantile for k degrees of freedom (Wilson-Hilferty; within
// 1 % of the exact one from k = 3 on).
double Chi2Quantile(double p, int k) {
  // The standard normal's quantile (Acklam's rational approximation, 1e-9).
  const auto z = [](double q) {
    static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,
                               -2.759285104469687e+02, 1.383577518672690e+02,
                               -3.066479806614716e+01, 2.506628277459239e+00};
    static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02,
                               -1.556989798598866e+02, 6.680131188771972e+01,
                               -1.328068155288572e+01};
    static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01,
                               -2.400758277161838e+00, -2.549732539343734e+00,
                               4.374664141464968e+00,  2.938163982698783e+00};
    static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01,
                               2.445134137142996e+00, 3.754408661907416e+00};
    if (q < 0.02425) {
      const double r = std::sqrt(-2 * std::log(q));
      return (((((c[0] * r + c[1]) * r + c[2]) * r + c[3]) * r + c[4]) * r + c[5]) /
             ((((d[0] * r + d[1]) * r + d[2]) * r + d[3]) * r + 1);
    }
    if (q > 1 - 0.02425) {
      const double r = std::sqrt(-2 * std::log(1 - q));
      return -(((((c[0] * r + c[1]) * r + c[2]) * r + c[3]) * r + c[4]) * r + c[5]) /
             ((((d[0] * r + d[1]) * r + d[2]) * r + d[3]) * r + 1);
    }
    const double r = q - 0.5, s = r * r;
    return (((((a[0] * s + a[1]) * s + a[2]) * s + a[3]) * s + a[4]) * s + a[5]) * r /
           (((((b[0] * s + b[1]) * s + b[2]) * s + b[3]) * s + b[4]) * s + 1);
  };
  const double h = 2.0 / (9.0 * k);
  const double w = 1 - h + z(p) * std::sqrt(h);
  return k * w * w * w;
}

}  // namespace

// ------------------------------------------------------------------------------------------

CalibrationThrow CalibrationThrowFrom(const Study& study, const TrackResult& track,
                                      const std::vector<Camera>& cameras, std::string source) {
  CalibrationThrow t;
  t.source = std::move(source);
  for (const TrackedFrame& f : track.frames) {
    std::vector<Measurement> ms;
    std::vector<double> stamps;
    for (size_t c = 0; c < cameras.size(); ++c) {
      Measurement m;
      m.camera = static_cast<int>(c);
      if (c < f.detections.size() && (c >= f.present.size() || f.present[c])) {
        m = MeasurementFromDetection(static_cast<int>(c), f.detections[c],
                                     study.imaging.noise_model, cameras[c].intrinsics);
      }
      ms.push_back(m);
      stamps.push_back(c < f.stamps_s.size() && !std::isnan(f.stamps_s[c]) ? f.stamps_s[c] : f.t_s);
    }
    t.frames.push_back(std::move(ms));
    t.stamps_s.push_back(std::move(stamps));
  }
  return t;
}

std::vector<CalibrationThrow> CalibrationThrowsOf(const std::vector<ThrowObservation>& observed,
                                                 size_t cameras) {
  std::vector<CalibrationThrow> throws;
  for (const ThrowObservation& t : observed) {
    CalibrationThrow ct;
    ct.source = Fmt("throw %d", t.throw_index);
    for (size_t k = 0; k < t.frames.size(); ++k) {
      ct.frames.push_back(t.frames[k].measurements);
      ct.stamps_s.emplace_back(cameras, t.truth.t_s[k]);
    }
    throws.push_back(std::move(ct));
  }
  return throws;
}

CalibrationThrow CalibrationThrowFrom(const Study& study, const DetectionsFile& file,
                                      const std::vector<Camera>& cameras, std::string source) {
  CalibrationThrow t;
  t.source = std::move(source);
  for (size_t k = 0; k < file.frames.size(); ++k) {
    std::vector<Measurement> ms;
    std::vector<double> stamps;
    const double nominal = static_cast<double>(file.frames[k]) / study.capture.fps;
    for (size_t c = 0; c < cameras.size(); ++c) {
      ms.push_back(MeasurementFromDetection(static_cast<int>(c), file.detections[k][c],
                                            study.imaging.noise_model, cameras[c].intrinsics));
      const double s = file.t_s.empty() ? nominal : file.t_s[k][c];
      stamps.push_back(std::isnan(s) ? nominal : s);
    }
    t.frames.push_back(std::move(ms));
    t.stamps_s.push_back(std::move(stamps));
  }
  return t;
}


namespace {

struct Prepared {
  std::vector<std::array<bool, kCalParams>> free;  // per camera
  std::vector<std::vector<int>> index;             // per camera, per value: prior index or -1
  Eigen::MatrixXd prior_cov;                       // of the free camera values
  std::vector<CameraVector> prior_sigma;           // marginal, per camera
  int anchor = 0;
  double radius_sigma = 0.0;
  double drag_sigma = 0.0, drag_mean = 0.0;
  bool fit_spin = false;
  Vec3 spin_mean = Vec3::Zero();
  Mat3 spin_cov = Mat3::Identity();
  double clock_bound_s = 0.0;
  std::vector<std::tuple<int, int, double, double>> baselines;  // cameras, distance, sigma
};

// Builds and solves the problem on the throws `use` (all observations of those throws).
struct Solution {
  ceres::Solver::Summary summary;
  Eigen::MatrixXd covariance;  // of [free camera values..., radius (if free)]
  bool covariance_ok = false;
};

// The scale of each of the prior's free camera values.
Eigen::VectorXd PriorScale(const Adjustment& a, const Prepared& p) {
  Eigen::VectorXd scale(p.prior_cov.rows());
  for (size_t c = 0; c < p.index.size(); ++c) {
    for (int i = 0; i < kCalParams; ++i) {
      const int e = p.index[c][static_cast<size_t>(i)];
      if (e >= 0) scale[e] = a.camera_scale[c][i];
    }
  }
  return scale;
}

Solution Solve(Adjustment& a, const Prepared& p, const std::vector<int>& use, bool cameras_free,
               const CalibrateRigOptions& options, bool covariance) {
  FlightCallback callback(&a);
  ceres::Problem::Options po;
  po.evaluation_callback = &callback;
  ceres::Problem problem(po);
  const auto n_cameras = static_cast<int>(a.cameras.size());
  std::vector<bool> camera_seen(static_cast<size_t>(n_cameras), false);
  for (int k : use) {
    double* tp = a.throws[static_cast<size_t>(k)].data();
    for (int id : a.obs_of_throw[static_cast<size_t>(k)]) {
      const Observation& o = a.obs[static_cast<size_t>(id)];
      problem.AddResidualBlock(new DetectionCost(&a, id), new ceres::HuberLoss(options.huber_sigma),
                               tp, a.cameras[static_cast<size_t>(o.camera)].data(), &a.radius,
                               a.bias[static_cast<size_t>(o.camera)].data());
      camera_seen[static_cast<size_t>(o.camera)] = true;
    }
    // The throw's drag and spin: fixed or with their prior.
    std::vector<int> fixed;
    if (p.drag_sigma <= 0) fixed.push_back(kThrowDrag);
    if (!p.fit_spin) {
      for (int i = 0; i < 3; ++i) fixed.push_back(kThrowSpin + i);
    }
    if (!fixed.empty()) problem.SetManifold(tp, new ceres::SubsetManifold(kThrowParams, fixed));
    if (p.drag_sigma > 0 || p.fit_spin) {
      std::vector<int> idx(kThrowParams, -1);
      int n = 0;
      if (p.drag_sigma > 0) idx[kThrowDrag] = n++;
      if (p.fit_spin) {
        for (int i = 0; i < 3; ++i) idx[static_cast<size_t>(kThrowSpin + i)] = n++;
      }
      Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(n, n);
      Eigen::VectorXd mean(n);
      int at = 0;
      if (p.drag_sigma > 0) {
        cov(0, 0) = p.drag_sigma * p.drag_sigma;
        mean[0] = p.drag_mean;
        at = 1;
      }
      if (p.fit_spin) {
        cov.block<3, 3>(at, at) = p.spin_cov;
        mean.segment<3>(at) = p.spin_mean;
      }
      // In the block's scaled units.
      Eigen::VectorXd scale(n);
      for (int i = 0; i < kThrowParams; ++i) {
        if (idx[static_cast<size_t>(i)] >= 0) scale[idx[static_cast<size_t>(i)]] = a.throw_scale[i];
      }
      cov = scale.cwiseInverse().asDiagonal() * cov * scale.cwiseInverse().asDiagonal();
      mean = mean.cwiseQuotient(scale);
      problem.AddResidualBlock(new LinearPrior({kThrowParams}, {idx}, InformationRoot(cov), mean),
                               nullptr, tp);
    }
  }
  // The cameras: their free values and the joint prior (gauge-aware), or held.
  for (int c = 0; c < n_cameras; ++c) {
    if (!camera_seen[static_cast<size_t>(c)]) continue;
    double* cp = a.cameras[static_cast<size_t>(c)].data();
    std::vector<int> fixed;
    for (int i = 0; i < kCalParams; ++i) {
      if (!p.free[static_cast<size_t>(c)][static_cast<size_t>(i)]) fixed.push_back(i);
    }
    if (!cameras_free || static_cast<int>(fixed.size()) == kCalParams) {
      problem.SetParameterBlockConstant(cp);
    } else {
      if (!fixed.empty()) problem.SetManifold(cp, new ceres::SubsetManifold(kCalParams, fixed));
      if (p.free[static_cast<size_t>(c)][kCalClock]) {
        const double bound = p.clock_bound_s / a.camera_scale[static_cast<size_t>(c)][kCalClock];
        problem.SetParameterLowerBound(cp, kCalClock, -bound);
        problem.SetParameterUpperBound(cp, kCalClock, bound);
      }
    }
  }
  for (int c = 0; c < n_cameras; ++c) {
    double* bp = a.bias[static_cast<size_t>(c)].data();
    if (!problem.HasParameterBlock(bp)) continue;
    if (!cameras_free || a.bias_scale <= 0) {
      problem.SetParameterBlockConstant(bp);
    } else {
      problem.AddResidualBlock(new LinearPrior({3}, {{0, 1, 2}}, Eigen::MatrixXd::Identity(3, 3),
                                               Eigen::VectorXd::Zero(3)),
                               nullptr, bp);
    }
  }
  if (cameras_free) {
    for (const auto& [ia, ib, d, sigma] : p.baselines) {
      double* pa = a.cameras[static_cast<size_t>(ia)].data();
      double* pb = a.cameras[static_cast<size_t>(ib)].data();
      if (!problem.HasParameterBlock(pa) || !problem.HasParameterBlock(pb)) continue;
      problem.AddResidualBlock(
          new BaselineCost(a.believed[static_cast<size_t>(ia)].pose.Center(),
                           a.believed[static_cast<size_t>(ib)].pose.Center(),
                           a.camera_scale[static_cast<size_t>(ia)].segment<3>(kCalPosition),
                           a.camera_scale[static_cast<size_t>(ib)].segment<3>(kCalPosition), d,
                           sigma),
          nullptr, pa, pb);
    }
  }
  const bool radius_free = cameras_free && p.radius_sigma > 0;
  if (!radius_free) problem.SetParameterBlockConstant(&a.radius);
  if (cameras_free && p.prior_cov.rows() > 0) {
    // Every camera is in the prior's index even when the throws used do not see it.
    std::vector<double*> blocks;
    std::vector<int> all_sizes;
    std::vector<std::vector<int>> all_index;
    for (int c = 0; c < n_cameras; ++c) {
      double* cp = a.cameras[static_cast<size_t>(c)].data();
      if (!camera_seen[static_cast<size_t>(c)]) {
        problem.AddParameterBlock(cp, kCalParams);
        std::vector<int> fixed;
        for (int i = 0; i < kCalParams; ++i) {
          if (!p.free[static_cast<size_t>(c)][static_cast<size_t>(i)]) fixed.push_back(i);
        }
        if (static_cast<int>(fixed.size()) == kCalParams) {
          problem.SetParameterBlockConstant(cp);
        } else if (!fixed.empty()) {
          problem.SetManifold(cp, new ceres::SubsetManifold(kCalParams, fixed));
        }
      }
      blocks.push_back(cp);
      all_sizes.push_back(kCalParams);
      all_index.push_back(p.index[static_cast<size_t>(c)]);
    }
    const Eigen::VectorXd inv = PriorScale(a, p).cwiseInverse();
    problem.AddResidualBlock(
        new LinearPrior(all_sizes, all_index,
                        InformationRoot(inv.asDiagonal() * p.prior_cov * inv.asDiagonal()),
                        Eigen::VectorXd::Zero(p.prior_cov.rows())),
        nullptr, blocks);
  }
  if (radius_free) {
    problem.AddResidualBlock(
        new LinearPrior({1}, {{0}},
                        Eigen::MatrixXd::Constant(1, 1, a.radius_scale / p.radius_sigma),
                        Eigen::VectorXd::Zero(1)),
        nullptr, &a.radius);
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  // One thread: Ceres sums its threads' partial costs in the order they finish, and the last
  // bits of a cost decide steps at the tolerance's edge; one thread gives the same bytes on
  // every run (the problem is small: the tracking of the frames is what threads help).
  so.num_threads = 1;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-12;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  Solution s;
  ceres::Solve(so, &problem, &s.summary);
  if (!covariance || !cameras_free) return s;

  // The covariance of the free camera values and the radius, in the prior's order.
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.num_threads = so.num_threads;
  ceres::Covariance cov(co);
  std::vector<const double*> wanted;
  for (int c = 0; c < n_cameras; ++c) {
    const double* cp = a.cameras[static_cast<size_t>(c)].data();
    if (!problem.HasParameterBlock(cp) || problem.IsParameterBlockConstant(cp)) continue;
    wanted.push_back(cp);
  }
  if (radius_free) wanted.push_back(&a.radius);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 0; i < wanted.size(); ++i) {
    for (size_t j = i; j < wanted.size(); ++j) pairs.emplace_back(wanted[i], wanted[j]);
  }
  const auto n_free = static_cast<int>(p.prior_cov.rows()) + (radius_free ? 1 : 0);
  s.covariance = Eigen::MatrixXd::Zero(n_free, n_free);
  if (pairs.empty() || !cov.Compute(pairs, &problem)) return s;
  // Entry of block value (pointer, i) in the covariance's order.
  const auto entry = [&](const double* block, int i) {
    if (block == &a.radius) return n_free - 1;
    for (int c = 0; c < n_cameras; ++c) {
      if (a.cameras[static_cast<size_t>(c)].data() == block) return p.index[static_cast<size_t>(c)][static_cast<size_t>(i)];
    }
    return -1;
  };
  const auto size_of = [&](const double* block) { return block == &a.radius ? 1 : kCalParams; };
  Eigen::VectorXd scale(n_free);
  scale.head(p.prior_cov.rows()) = PriorScale(a, p);
  if (radius_free) scale[n_free - 1] = a.radius_scale;
  for (const auto& [b1, b2] : pairs) {
    const int n1 = size_of(b1), n2 = size_of(b2);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> block(n1, n2);
    if (!cov.GetCovarianceBlock(b1, b2, block.data())) return s;
    for (int i = 0; i < n1; ++i) {
      const int ei = entry(b1, i);
      if (ei < 0) continue;
      for (int j = 0; j < n2; ++j) {
        const int ej = entry(b2, j);
        if (ej < 0) continue;
        const double v = block(i, j) * scale[ei] * scale[ej];
        s.covariance(ei, ej) = v;
        s.covariance(ej, ei) = v;
      }
    }
  }
  s.covariance_ok = true;
  return s;
}

// Each observation's whitening from its covariance: the detector's sigmas, the ball's
// out-of-roundness on the size and each frame's time-stamp jitter along the ball's motion, at
// the current flights and cameras.
void Weigh(Adjustment& a, const RigBudget& budget) {
  for (Observation& o : a.obs) {
    if (!o.flown) continue;
    const Camera camera = RefinedCamera(a.believed[static_cast<size_t>(o.camera)], a.Delta(o.camera));
    const double radius = a.Radius();
    const Mat3 hx = OwnPixelsJacobian(camera, o.x, radius).value_or(Mat3::Zero());
    Vec3 hr = Vec3::Zero();
    const auto rp = PredictOwnPixels(camera, o.x, radius + 1e-7);
    const auto rm = PredictOwnPixels(camera, o.x, radius - 1e-7);
    if (rp && rm) hr = (*rp - *rm) / 2e-7;
    const CameraTolerance& tol = budget.Of(o.camera);
    const Vec3 motion = hx * o.v;
    o.per_view = hr * hr.transpose() * budget.out_of_roundness_m * budget.out_of_roundness_m +
                 motion * motion.transpose() * tol.jitter_sigma_s * tol.jitter_sigma_s;
    Mat3 cov = o.per_view;
    cov(0, 0) += o.sigma_center_px * o.sigma_center_px;
    cov(1, 1) += o.sigma_center_px * o.sigma_center_px;
    cov(2, 2) += o.sigma_radius_px * o.sigma_radius_px;
    if (o.centre_only) {
      const Eigen::Matrix2d c2 = cov.topLeftCorner<2, 2>();
      o.whiten.setZero();
      o.whiten.topLeftCorner<2, 2>() = Eigen::Matrix2d(Eigen::LLT<Eigen::Matrix2d>(c2).matrixL()).inverse();
    } else {
      o.whiten = Mat3(Eigen::LLT<Mat3>(cov).matrixL()).inverse();
    }
  }
}

// The residual (h - z) of every observation at the current parameters (NaN where none).
std::vector<Vec3> Residuals(const Adjustment& a) {
  std::vector<Vec3> out;
  for (const Observation& o : a.obs) {
    Vec3 r = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    if (o.flown) {
      const Camera camera = RefinedCamera(a.believed[static_cast<size_t>(o.camera)], a.Delta(o.camera));
      if (const auto h = PredictOwnPixels(camera, o.x, a.Radius())) {
        r = *h + a.bias_scale * Eigen::Map<const Vec3>(a.bias[static_cast<size_t>(o.camera)].data()) - o.z;
        if (o.centre_only) r[2] = std::numeric_limits<double>::quiet_NaN();
      }
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

RigCalibration CalibrateRig(const Study& study, const std::vector<ObservedCamera>& observed,
                            const std::vector<CalibrationThrow>& throws,
                            const CalibrateRigOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const SourceLocation here{"calibrate-rig", 0, 0};
  if (throws.empty()) throw InputError(here, "no throws to calibrate from");
  const std::vector<Camera> cameras = CamerasOf(observed);
  const auto n_cameras = static_cast<int>(cameras.size());
  if (n_cameras < 1) throw InputError(here, "no cameras");
  RigCalibration out;
  out.anchor = 0;
  if (!options.anchor.empty()) {
    out.anchor = -1;
    for (int c = 0; c < n_cameras; ++c) {
      if (observed[static_cast<size_t>(c)].camera.name == options.anchor) out.anchor = c;
    }
    if (out.anchor < 0) {
      throw InputError(here, "the anchor " + Quote(options.anchor) + " is not one of the cameras");
    }
  }
  const int anchor = out.anchor;
  const RigBudget budget = BudgetFor(study, observed);
  const double fps = study.capture.fps;

  Adjustment a;
  a.believed = cameras;
  a.gravity = Vec3(0, 0, -study.environment.gravity_m_s2);
  const FlightModel nominal = FlightModel::Make(study.object, study.environment, Vec3::Zero());
  a.drag_per_cd = study.object.drag_coefficient > 0
                      ? nominal.drag_per_m / study.object.drag_coefficient
                      : FlightModel::Make([&] {
                          ObjectProperties o = study.object;
                          o.drag_coefficient = 1.0;
                          return o;
                        }(), study.environment, Vec3::Zero()).drag_per_m;
  a.lift_per_m = FlightModel::Make(study.object, study.environment, Vec3(0, 0, 1)).lift_per_m;
  // A ball the study gives no lift, its Magnus lift fitted all the same: C_L 1 as the scale, the
  // spin state's size then the throw's C_L.
  const bool free_lift = options.fit_lift && a.lift_per_m == 0.0;
  if (free_lift) {
    ObjectProperties lifting = study.object;
    lifting.lift_coefficient = 1.0;
    a.lift_per_m = FlightModel::Make(lifting, study.environment, Vec3(0, 0, 1)).lift_per_m;
  }
  a.radius0 = study.object.radius_m;
  a.radius = 0.0;
  a.radius_scale = budget.radius_sigma_m > 0 ? budget.radius_sigma_m : 1e-4;
  a.cameras.assign(static_cast<size_t>(n_cameras), {});
  a.bias.assign(static_cast<size_t>(n_cameras), {});
  a.bias_scale = options.detector_bias_px;

  // The priors: clocks bounded well beyond their tolerance.
  Prepared p;
  p.anchor = anchor;
  for (const CameraBaseline& b : options.baselines) {
    int ia = -1, ib = -1;
    for (int c = 0; c < n_cameras; ++c) {
      if (cameras[static_cast<size_t>(c)].name == b.first) ia = c;
      if (cameras[static_cast<size_t>(c)].name == b.second) ib = c;
    }
    if (ia < 0 || ib < 0 || ia == ib) {
      throw InputError(here, "the baseline " + Quote(b.first + ":" + b.second) +
                                 " is not between two of the cameras");
    }
    if (!(b.distance_m > 0) || !(b.sigma_m > 0)) {
      throw InputError(here, "the baseline " + Quote(b.first + ":" + b.second) +
                                 " needs a distance and a sigma above 0");
    }
    p.baselines.emplace_back(ia, ib, b.distance_m, b.sigma_m);
  }
  p.radius_sigma = budget.radius_sigma_m;
  p.drag_mean = study.object.drag_coefficient;
  p.drag_sigma = study.launch.jitter.drag_coefficient / std::sqrt(3.0);
  if (options.fit_drag && !(p.drag_sigma > 0)) {
    p.drag_sigma = std::max(0.5 * study.object.drag_coefficient, 0.1);
  }
  FlightPrior flight_prior = FlightPriorOf(study);
  const Vec3 along = study.launch.nominal.VelocityMS().normalized();
  p.fit_spin = a.lift_per_m != 0.0 && (study.launch.jitter.spin_rad_s.norm() > 0 || free_lift);
  p.spin_mean = a.lift_per_m != 0.0 && !free_lift ? NominalSpinState(flight_prior, along)
                                                   : Vec3::Zero();
  p.spin_cov = free_lift ? Mat3(0.3 * 0.3 * Mat3::Identity()) : SpinPriorCovariance(flight_prior, along);
  double max_clock = 0.0;
  for (int c = 0; c < n_cameras; ++c) max_clock = std::max(max_clock, budget.Of(c).clock_sigma_s);
  p.clock_bound_s = std::max(8 * max_clock, 1e-3);

  // The session's span and middle: a clock's rate shows over a long one.
  double session_first = std::numeric_limits<double>::infinity();
  double session_last = -std::numeric_limits<double>::infinity();
  for (const CalibrationThrow& t : throws) {
    for (const auto& f : t.stamps_s) {
      for (double v : f) {
        if (!std::isfinite(v)) continue;
        session_first = std::min(session_first, v);
        session_last = std::max(session_last, v);
      }
    }
  }
  const double session_span = session_last - session_first;
  const double session_mid = 0.5 * (session_first + session_last);
  // The independent deviations z (14 per camera) and the gauge-frame values y = A z.
  p.free.assign(static_cast<size_t>(n_cameras), {});
  p.index.assign(static_cast<size_t>(n_cameras), std::vector<int>(kCalParams, -1));
  p.prior_sigma.assign(static_cast<size_t>(n_cameras), CameraVector::Zero());
  const int nz = kCalParams * n_cameras;
  Eigen::VectorXd z_var = Eigen::VectorXd::Zero(nz);
  for (int c = 0; c < n_cameras; ++c) {
    const CameraTolerance& t = budget.Of(c);
    CameraVector v = CameraVector::Zero();
    v.segment<3>(kCalPosition).setConstant(t.position_sigma_m * t.position_sigma_m);
    v.segment<3>(kCalAngle).setConstant(t.angle_sigma_rad * t.angle_sigma_rad);
    if (options.intrinsics) {
      v[kCalFocal] = t.focal_sigma * t.focal_sigma;
      v[kCalPrincipal] = t.principal_point_sigma_px.x() * t.principal_point_sigma_px.x();
      v[kCalPrincipal + 1] = t.principal_point_sigma_px.y() * t.principal_point_sigma_px.y();
      for (size_t i = 0; i < kRefinedDistortion.size(); ++i) {
        const double s = t.distortion_sigma[static_cast<size_t>(kRefinedDistortion[i])];
        v[kCalK1 + static_cast<int>(i)] = s * s;
      }
    }
    v[kCalClock] = t.clock_sigma_s * t.clock_sigma_s;
    if (session_span > options.drift_after_s) {
      v[kCalRate] = 1e-12 * options.clock_drift_ppm * options.clock_drift_ppm;
    }
    z_var.segment<kCalParams>(kCalParams * c) = v;
  }
  const Vec3 ez(0, 0, 1);
  const Vec3 anchor_centre = cameras[static_cast<size_t>(anchor)].pose.Center();
  // The anchor's effective heading: its principal point's move is, to first order, a turn of
  // its body (AnchorPrincipalTurn), which the images cannot tell from one, so the gauge holds
  // the heading of the two together. psi: that heading, as a row over z.
  const int anchor_row = kCalParams * anchor;
  const Eigen::Matrix<double, 3, 2> pp_turn = AnchorPrincipalTurn(cameras[static_cast<size_t>(anchor)]);
  Eigen::RowVectorXd psi = Eigen::RowVectorXd::Zero(nz);
  psi[anchor_row + kCalAngle + 2] = 1.0;
  psi[anchor_row + kCalPrincipal] += pp_turn(2, 0);
  psi[anchor_row + kCalPrincipal + 1] += pp_turn(2, 1);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nz, nz);
  for (int c = 0; c < n_cameras; ++c) {
    const int r = kCalParams * c;
    for (int i = 0; i < kCalParams; ++i) A(r + i, r + i) = 1.0;
    const Vec3 lever = cameras[static_cast<size_t>(c)].pose.Center() - anchor_centre;
    const Vec3 turn = ez.cross(lever);  // d position / d (anchor's turn about the vertical)
    for (int i = 0; i < 3; ++i) {
      A(r + kCalPosition + i, anchor_row + kCalPosition + i) -= 1.0;
      A.row(r + kCalPosition + i) -= turn[i] * psi;
    }
    A.row(r + kCalAngle + 2) -= psi;
    A(r + kCalClock, anchor_row + kCalClock) -= 1.0;
    A(r + kCalRate, anchor_row + kCalRate) -= 1.0;
  }
  // The anchor stores its effective heading, held at 0: its row is its turn about the vertical
  // with its principal point's.
  A(anchor_row + kCalAngle + 2, anchor_row + kCalPrincipal) += pp_turn(2, 0);
  A(anchor_row + kCalAngle + 2, anchor_row + kCalPrincipal + 1) += pp_turn(2, 1);
  const Eigen::MatrixXd y_cov = A * z_var.asDiagonal() * A.transpose();
  std::vector<int> free_rows;
  for (int c = 0; c < n_cameras; ++c) {
    for (int i = 0; i < kCalParams; ++i) {
      const int row = kCalParams * c + i;
      const bool gauge = c == anchor && ((i >= kCalPosition && i < kCalPosition + 3) ||
                                         i == kCalAngle + 2 || i == kCalClock ||
                                         i == kCalRate);
      const bool free = !gauge && y_cov(row, row) > 0;
      p.free[static_cast<size_t>(c)][static_cast<size_t>(i)] = free;
      p.prior_sigma[static_cast<size_t>(c)][i] = std::sqrt(std::max(0.0, y_cov(row, row)));
      if (free) {
        p.index[static_cast<size_t>(c)][static_cast<size_t>(i)] = static_cast<int>(free_rows.size());
        free_rows.push_back(row);
      }
    }
  }
  p.prior_cov.resize(static_cast<int>(free_rows.size()), static_cast<int>(free_rows.size()));
  for (size_t i = 0; i < free_rows.size(); ++i) {
    for (size_t j = 0; j < free_rows.size(); ++j) p.prior_cov(static_cast<int>(i), static_cast<int>(j)) = y_cov(free_rows[i], free_rows[j]);
  }

  // The scales: each value's prior sigma, or a typical size where it has none.
  {
    CameraVector typical;
    typical << 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1.0, 1.0, 1e-3, 1e-4, 1e-4, 1e-4, 1e-5;
    for (int c = 0; c < n_cameras; ++c) {
      CameraVector sc = p.prior_sigma[static_cast<size_t>(c)];
      for (int i = 0; i < kCalParams; ++i) {
        if (!(sc[i] > 0)) sc[i] = typical[i];
      }
      a.camera_scale.push_back(sc);
    }
    a.throw_scale << 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, std::max(p.drag_sigma, 0.01), 1.0, 1.0, 1.0;
    a.camera_map.assign(static_cast<size_t>(n_cameras), CameraMatrix::Identity());
    CameraMatrix& m = a.camera_map[static_cast<size_t>(anchor)];
    m(kCalAngle + 2, kCalPrincipal) = -pp_turn(2, 0);
    m(kCalAngle + 2, kCalPrincipal + 1) = -pp_turn(2, 1);
  }
  // The observations, and each throw's start from its frames reconstructed with the believed rig.
  PhysicsPredictor fitter(flight_prior, study.prediction.physics);
  std::vector<int> seen(static_cast<size_t>(n_cameras), 0);
  std::vector<int> frames_left_out(throws.size(), 0);
  a.throws.resize(throws.size());
  a.obs_of_throw.resize(throws.size());
  for (size_t k = 0; k < throws.size(); ++k) {
    const CalibrationThrow& t = throws[k];
    // Each frame set reconstructed with the believed rig, at its earliest stamp.
    ObservedTrack all_frames;
    std::vector<double> frame_stamp(t.frames.size(), std::numeric_limits<double>::quiet_NaN());
    for (size_t f = 0; f < t.frames.size(); ++f) {
      double stamp = std::numeric_limits<double>::infinity();
      std::vector<Measurement> usable;
      for (size_t c = 0; c < t.frames[f].size(); ++c) {
        const Measurement& m = t.frames[f][c];
        if (!m.visible || m.touches_border) continue;
        stamp = std::min(stamp, t.stamps_s[f][c]);
        usable.push_back(m);
      }
      if (!std::isfinite(stamp)) continue;
      frame_stamp[f] = stamp;
      // The start's fit needs increasing times: a frame set whose earliest stamp is not after
      // the last one's (cameras' stamps interleaving within a period) only gives observations.
      if (!all_frames.t_s.empty() && !(stamp > all_frames.t_s.back())) continue;
      const Reconstruction r = ReconstructFused(cameras, t.frames[f], study.object.radius_m);
      if (r.ok()) {
        all_frames.t_s.push_back(stamp);
        all_frames.position_m.push_back(r.position_m);
        all_frames.sigma_m.push_back(std::sqrt(std::max(r.covariance_m2.trace() / 3.0, 1e-12)));
      } else if (usable.size() >= 2) {
        // Centres alone from rays close to parallel: the linear triangulation, loosely weighted.
        if (const auto x = TriangulateCentres(cameras, usable)) {
          all_frames.t_s.push_back(stamp);
          all_frames.position_m.push_back(*x);
          all_frames.sigma_m.push_back(0.01);
        }
      }
    }
    // Its free flight: a recording may hold the ball at rest or in a hand before the launch
    // and after the catch, which the flight model does not fly. A thrown ball moves at its
    // speed; one at rest or carried, at a fraction of it. From either end, the frame sets whose
    // speed to the next is under a quarter of the recording's median are left out (the believed
    // rig's errors are centimetres a frame, a throw's motion tens of them).
    double t_lo = -std::numeric_limits<double>::infinity();
    double t_hi = std::numeric_limits<double>::infinity();
    if (all_frames.t_s.size() >= 3) {
      const size_t n = all_frames.t_s.size();
      std::vector<double> speed(n - 1);
      for (size_t i = 0; i + 1 < n; ++i) {
        speed[i] = (all_frames.position_m[i + 1] - all_frames.position_m[i]).norm() /
                   (all_frames.t_s[i + 1] - all_frames.t_s[i]);
      }
      const double slow = 0.25 * MedianOf(speed);
      size_t lo = 0, hi = n - 1;
      while (lo + 1 < n && speed[lo] < slow) ++lo;
      while (hi > lo && speed[hi - 1] < slow) --hi;
      if (lo > 0) t_lo = all_frames.t_s[lo] - 1e-9;
      if (hi < n - 1) t_hi = all_frames.t_s[hi] + 1e-9;
    }
    int left_out = 0;
    double first = std::numeric_limits<double>::infinity();
    for (size_t f = 0; f < t.frames.size(); ++f) {
      if (std::isnan(frame_stamp[f])) continue;
      if (frame_stamp[f] < t_lo || frame_stamp[f] > t_hi) {
        ++left_out;
        continue;
      }
      for (size_t c = 0; c < t.frames[f].size(); ++c) {
        if (t.frames[f][c].visible) first = std::min(first, t.stamps_s[f][c]);
      }
    }
    const double t_ref = first - p.clock_bound_s - 1.0 / fps;
    ObservedTrack track;
    for (size_t i = 0; i < all_frames.t_s.size(); ++i) {
      if (all_frames.t_s[i] < t_lo || all_frames.t_s[i] > t_hi) continue;
      track.t_s.push_back(all_frames.t_s[i]);
      track.position_m.push_back(all_frames.position_m[i]);
      track.sigma_m.push_back(all_frames.sigma_m[i]);
    }
    for (size_t f = 0; f < t.frames.size(); ++f) {
      if (std::isnan(frame_stamp[f]) || frame_stamp[f] < t_lo || frame_stamp[f] > t_hi) continue;
      for (size_t c = 0; c < t.frames[f].size(); ++c) {
        const Measurement& m = t.frames[f][c];
        if (!m.visible || m.touches_border) continue;
        Observation o;
        o.throw_index = static_cast<int>(k);
        o.frame = static_cast<int>(f);
        o.camera = static_cast<int>(c);
        o.z = Vec3(m.center_px.x(), m.center_px.y(), m.radius_px);
        o.centre_only = m.centre_only;
        o.stamp_s = t.stamps_s[f][c] - t_ref;
        o.session_s = t.stamps_s[f][c] - session_mid;
        o.row_time_s = RowTimeS(cameras[c].intrinsics, budget.Of(static_cast<int>(c)).readout_s,
                                m.center_px.y());
        o.sigma_center_px = m.sigma_center_px;
        o.sigma_radius_px = m.centre_only ? kCentreOnlySigmaRadiusPx : m.sigma_radius_px;
        a.obs_of_throw[k].push_back(static_cast<int>(a.obs.size()));
        a.obs.push_back(o);
        ++seen[c];
      }
    }
    frames_left_out[k] = left_out;
    if (left_out > 0) {
      out.warnings.push_back(Fmt("%s: %d frame set(s) outside the ball's free flight (at rest, "
                                 "in a hand, after an impact) left out",
                                 t.source.c_str(), left_out));
    }
    if (track.frames() < 4) {
      throw InputError(SourceLocation{t.source, 0, 0},
                       Fmt("throw %zu has %d frames that the believed rig reconstructs; a "
                              "calibration throw needs at least 4",
                              k + 1, track.frames()));
    }
    const double t_first = track.t_s.front();
    const LaunchFit fit = fitter.Fit(track);
    // Back from the first frame to the reference time (gravity and drag over a few ms).
    const double back = t_first - t_ref;
    const LiftingFlight nominal_flight = [&] {
      LiftingFlight f;
      f.gravity_m_s2 = a.gravity;
      f.drag_per_m = a.drag_per_cd * fit.drag_coefficient;
      return f;
    }();
    const Vec3 acc = nominal_flight.gravity_m_s2 -
                     nominal_flight.drag_per_m * fit.velocity_m_s.norm() * fit.velocity_m_s;
    const Vec3 v0 = fit.velocity_m_s - acc * back;
    const Vec3 p0 = fit.position_m - fit.velocity_m_s * back + 0.5 * acc * back * back;
    ThrowVector tp;
    tp.head<3>() = p0;
    tp.segment<3>(3) = v0;
    tp.tail<3>() = p.fit_spin ? fit.spin_state : p.spin_mean;
    tp[kThrowDrag] = p.drag_sigma > 0 ? fit.drag_coefficient : study.object.drag_coefficient;
    a.SetThrow(static_cast<int>(k), tp);
  }
  for (int c = 0; c < n_cameras; ++c) {
    if (seen[static_cast<size_t>(c)] == 0) {
      throw InputError(here, "camera " + Quote(cameras[static_cast<size_t>(c)].name) +
                                 " has no detections in the throws: it cannot be calibrated");
    }
  }

  std::vector<int> all(throws.size());
  std::iota(all.begin(), all.end(), 0);

  // 1. The flights alone with the believed rig: the residuals before.
  a.FlyAll();
  Weigh(a, budget);
  Solution s1 = Solve(a, p, all, false, options, false);
  a.FlyAll();
  Weigh(a, budget);
  s1 = Solve(a, p, all, false, options, false);
  a.FlyAll();
  const std::vector<Vec3> before = Residuals(a);
  std::vector<ThrowVector> throws_before;
  for (size_t k = 0; k < throws.size(); ++k) throws_before.push_back(a.Throw(static_cast<int>(k)));
  out.cost_before = s1.summary.final_cost;

  // 2. Everything together; 3. the detector's noise measured, and again.
  Solution s = Solve(a, p, all, true, options, !options.measure_noise);
  a.FlyAll();
  Weigh(a, budget);
  if (options.measure_noise) {
    // Size classes by quantile of the apparent radius (at most 4, at least 30 detections each).
    std::vector<double> radii;
    for (const Observation& o : a.obs) {
      if (!o.centre_only) radii.push_back(o.z[2]);
    }
    std::sort(radii.begin(), radii.end());
    const int classes = std::clamp(static_cast<int>(radii.size()) / 30, 1, 4);
    std::vector<double> edges;
    for (int i = 1; i < classes; ++i) {
      edges.push_back(radii[radii.size() * static_cast<size_t>(i) / static_cast<size_t>(classes)]);
    }
    const auto class_of = [&](double r) {
      return static_cast<int>(std::upper_bound(edges.begin(), edges.end(), r) - edges.begin());
    };
    // Each class's detector variances (centre a, size b) by maximum likelihood beside the
    // per-view parts, which are known: the EM iteration of variance components,
    //   a <- a + a^2 mean(tr_uv(S^-1 r r^T S^-1 - S^-1)) / 2,  b alike on the size,
    // S = diag(a, a, b) + per-view, over the detections the robust loss keeps whole.
    const std::vector<Vec3> res = Residuals(a);
    for (int cls = 0; cls < classes; ++cls) {
      std::vector<size_t> members;
      std::vector<double> rr, mc, mr;
      for (size_t i = 0; i < a.obs.size(); ++i) {
        const Observation& o = a.obs[i];
        if (class_of(o.z[2]) != cls) continue;
        Vec3 ri = res[i];
        if (o.centre_only) ri[2] = 0.0;
        if (!ri.allFinite()) continue;
        if ((o.whiten * ri).norm() > options.huber_sigma) continue;
        members.push_back(i);
        rr.push_back(o.z[2]);
        mc.push_back(o.sigma_center_px);
        mr.push_back(o.sigma_radius_px);
      }
      NoiseClass nc;
      nc.radius_px = MedianOf(rr);
      nc.detections = static_cast<int>(members.size());
      nc.model_sigma_center_px = MedianOf(mc);
      nc.model_sigma_radius_px = MedianOf(mr);
      double va = nc.model_sigma_center_px * nc.model_sigma_center_px;
      double vb = nc.model_sigma_radius_px * nc.model_sigma_radius_px;
      if (members.size() >= 10) {
        for (int iteration = 0; iteration < 100; ++iteration) {
          double ga = 0, gb = 0;
          int na = 0, nb = 0;
          for (size_t i : members) {
            const Observation& o = a.obs[i];
            if (o.centre_only) {
              Eigen::Matrix2d S = o.per_view.topLeftCorner<2, 2>() + va * Eigen::Matrix2d::Identity();
              const Eigen::Matrix2d Si = S.inverse();
              const Eigen::Vector2d q = Si * res[i].head<2>();
              const Eigen::Matrix2d G = q * q.transpose() - Si;
              ga += 0.5 * (G(0, 0) + G(1, 1));
              ++na;
              continue;
            }
            Mat3 S = o.per_view;
            S(0, 0) += va;
            S(1, 1) += va;
            S(2, 2) += vb;
            const Mat3 Si = S.inverse();
            const Vec3 q = Si * res[i];
            const Mat3 G = q * q.transpose() - Si;
            ga += 0.5 * (G(0, 0) + G(1, 1));
            gb += G(2, 2);
            ++na;
            ++nb;
          }
          const double na_new = std::max(va + va * va * ga / std::max(na, 1), 1e-3 * va);
          const double nb_new = nb ? std::max(vb + vb * vb * gb / nb, 1e-3 * vb) : vb;
          const bool done = std::abs(na_new - va) < 1e-6 * va && std::abs(nb_new - vb) < 1e-6 * vb;
          va = na_new;
          vb = nb_new;
          if (done) break;
        }
      }
      nc.sigma_center_px = std::sqrt(va);
      nc.sigma_radius_px = std::sqrt(vb);
      out.noise.push_back(nc);
      for (Observation& o : a.obs) {
        if (class_of(o.z[2]) != cls) continue;
        o.sigma_center_px = nc.sigma_center_px;
        if (!o.centre_only) o.sigma_radius_px = nc.sigma_radius_px;
      }
    }
    // Re-weighed with the measured sigmas, and solved again.
    Weigh(a, budget);
    s = Solve(a, p, all, true, options, true);
    a.FlyAll();
  }
  out.cost_after = s.summary.final_cost;
  // The a-posteriori variance factor: the residuals' scatter against their weights, through the
  // robust loss (a few wild detections must not widen every sigma). Where it exceeds 1 the
  // weights were optimistic (the detector's systematic errors, a model's) and the covariance is
  // widened by it.
  const int dof = s.summary.num_residuals - s.summary.num_effective_parameters;
  out.variance_factor = dof > 0 ? 2.0 * s.summary.final_cost / dof : 1.0;
  if (out.variance_factor > 1.0 && s.covariance_ok) s.covariance *= out.variance_factor;
  out.iterations = static_cast<int>(s.summary.iterations.size());
  out.termination = s.summary.BriefReport();
  const std::vector<Vec3> after = Residuals(a);

  // The values, their sigmas and whether the throws determined them.
  out.believed_radius_m = study.object.radius_m;
  out.radius_m = a.Radius();
  out.radius_prior_sigma_m = p.radius_sigma;
  const int n_free = static_cast<int>(p.prior_cov.rows());
  const bool radius_free = p.radius_sigma > 0;
  out.covariance = s.covariance;
  out.estimate = Eigen::VectorXd::Zero(n_free + (radius_free ? 1 : 0));
  if (!s.covariance_ok) {
    out.warnings.push_back(
        "the problem's covariance could not be computed: the throws leave part of the rig "
        "undetermined, and no value is written");
  }
  out.labels.resize(static_cast<size_t>(out.estimate.size()));
  for (int c = 0; c < n_cameras; ++c) {
    CalibratedCamera cc;
    cc.name = cameras[static_cast<size_t>(c)].name;
    cc.believed = cameras[static_cast<size_t>(c)];
    cc.delta = a.Delta(c);
    cc.prior_sigma = p.prior_sigma[static_cast<size_t>(c)];
    CameraVector written = CameraVector::Zero();
    for (int i = 0; i < kCalParams; ++i) {
      const int e = p.index[static_cast<size_t>(c)][static_cast<size_t>(i)];
      cc.estimated[static_cast<size_t>(i)] = e >= 0;
      if (e < 0) continue;
      out.labels[static_cast<size_t>(e)] = cc.name + "." + CameraParamName(i);
      out.estimate[e] = a.Stored(c)[i];
      if (s.covariance_ok) cc.sigma[i] = std::sqrt(std::max(0.0, s.covariance(e, e)));
      cc.determined[static_cast<size_t>(i)] =
          s.covariance_ok && cc.sigma[i] < options.determined_ratio * cc.prior_sigma[i];
      if (cc.determined[static_cast<size_t>(i)]) written[i] = a.Stored(c)[i];
    }
    // The extrinsics' move under their prior.
    std::vector<int> ext;
    for (int i = 0; i < 6; ++i) {
      if (p.index[static_cast<size_t>(c)][static_cast<size_t>(i)] >= 0) ext.push_back(p.index[static_cast<size_t>(c)][static_cast<size_t>(i)]);
    }
    if (!ext.empty()) {
      Eigen::MatrixXd pc(ext.size(), ext.size());
      Eigen::VectorXd d(ext.size());
      for (size_t i = 0; i < ext.size(); ++i) {
        d[static_cast<int>(i)] = out.estimate[ext[i]];
        for (size_t j = 0; j < ext.size(); ++j) pc(static_cast<int>(i), static_cast<int>(j)) = p.prior_cov(ext[i], ext[j]);
      }
      cc.move_chi2 = d.dot(pc.ldlt().solve(d));
      cc.outside_tolerance = cc.move_chi2 > Chi2Quantile(0.999, static_cast<int>(ext.size()));
      if (cc.outside_tolerance) {
        out.warnings.push_back(Fmt(
            "%s moved beyond its declared tolerance (chi-square %.1f over %zu values, 99.9 %% "
            "point %.1f): its extrinsics are not written; check its mount and the rig's "
            "tolerances",
            cc.name.c_str(), cc.move_chi2, ext.size(), Chi2Quantile(0.999, static_cast<int>(ext.size()))));
        for (int i = 0; i < 6; ++i) written[i] = 0.0;
      }
    }
    std::vector<std::string> undetermined;
    for (int i = 0; i < kCalParams; ++i) {
      if (cc.estimated[static_cast<size_t>(i)] && !cc.determined[static_cast<size_t>(i)]) undetermined.push_back(CameraParamName(i));
    }
    if (!undetermined.empty() && s.covariance_ok) {
      std::string list;
      for (const std::string& u : undetermined) list += (list.empty() ? "" : ", ") + u;
      out.warnings.push_back(Fmt("the throws do not determine %s of %s (posterior sigma not "
                                    "below %.0f %% of the prior's): left at the believed values",
                                    list.c_str(), cc.name.c_str(), 100 * options.determined_ratio));
    }
    cc.refined = RefinedCamera(cc.believed, a.camera_map[static_cast<size_t>(c)] * written);
    out.cameras.push_back(cc);
  }
  if (radius_free) {
    out.labels.back() = "radius_m";
    out.estimate[out.estimate.size() - 1] = a.Radius() - study.object.radius_m;
    if (s.covariance_ok) out.radius_sigma_m = std::sqrt(std::max(0.0, s.covariance(n_free, n_free)));
    out.radius_determined =
        s.covariance_ok && out.radius_sigma_m < options.determined_ratio * p.radius_sigma;
    if (!out.radius_determined && s.covariance_ok) {
      out.warnings.push_back("the throws do not determine the ball's radius: left at the study's");
    }
  }
  if (s.covariance_ok) {
    bool any = out.radius_determined;
    for (const CalibratedCamera& cc : out.cameras) {
      for (bool d : cc.determined) any = any || d;
    }
    if (!any) {
      throw InputError(here, Fmt("the throws determine none of the rig's values (every "
                                 "posterior sigma is at least %.0f %% of the prior's): record "
                                 "throws that cross every camera's view, in more than one plane",
                                 100 * options.determined_ratio));
    }
  }

  // Residuals per camera and throw, before and after.
  const auto rms = [](const std::vector<double>& v) {
    if (v.empty()) return 0.0;
    double s2 = 0;
    for (double x : v) s2 += x * x;
    return std::sqrt(s2 / static_cast<double>(v.size()));
  };
  std::vector<std::vector<double>> cb(static_cast<size_t>(n_cameras)), ca(static_cast<size_t>(n_cameras)),
      rb(static_cast<size_t>(n_cameras)), ra(static_cast<size_t>(n_cameras));
  std::vector<std::vector<double>> tb(throws.size()), ta(throws.size());
  for (size_t i = 0; i < a.obs.size(); ++i) {
    const Observation& o = a.obs[i];
    const auto c = static_cast<size_t>(o.camera);
    const auto k = static_cast<size_t>(o.throw_index);
    ++out.cameras[c].detections;
    if (std::isfinite(before[i][0])) {
      cb[c].push_back(before[i][0]);
      cb[c].push_back(before[i][1]);
      tb[k].push_back(before[i][0]);
      tb[k].push_back(before[i][1]);
      if (std::isfinite(before[i][2])) rb[c].push_back(before[i][2]);
    }
    if (std::isfinite(after[i][0])) {
      ca[c].push_back(after[i][0]);
      ca[c].push_back(after[i][1]);
      ta[k].push_back(after[i][0]);
      ta[k].push_back(after[i][1]);
      if (std::isfinite(after[i][2])) ra[c].push_back(after[i][2]);
    }
    DetectionResidual dr;
    dr.throw_index = o.throw_index;
    dr.frame = o.frame;
    dr.camera = o.camera;
    dr.radius_px = o.z[2];
    dr.before = before[i];
    dr.after = after[i];
    const Vec3 w = o.whiten * (std::isfinite(after[i][2]) ? after[i] : Vec3(after[i][0], after[i][1], 0));
    const double s2 = w.squaredNorm();
    const double d2 = options.huber_sigma * options.huber_sigma;
    dr.weight = s2 <= d2 ? 1.0 : options.huber_sigma / std::sqrt(s2);
    out.residuals.push_back(dr);
  }
  for (int c = 0; c < n_cameras; ++c) {
    const auto cs = static_cast<size_t>(c);
    out.cameras[cs].rms_before_px = rms(cb[cs]);
    out.cameras[cs].rms_after_px = rms(ca[cs]);
    out.cameras[cs].radius_rms_before_px = rms(rb[cs]);
    out.cameras[cs].radius_rms_after_px = rms(ra[cs]);
  }
  // Each throw's frames reconstructed alone against its fitted flight (the anchor's time).
  std::vector<Camera> refined_rig;
  for (const CalibratedCamera& cc : out.cameras) refined_rig.push_back(RefinedCamera(cc.believed, cc.delta));
  SensitivityIntegrator integrator;
  for (size_t k = 0; k < throws.size(); ++k) {
    CalibratedThrow ct;
    ct.source = throws[k].source;
    ct.detections = static_cast<int>(a.obs_of_throw[k].size());
    ct.rms_before_px = rms(tb[k]);
    ct.rms_after_px = rms(ta[k]);
    ct.drag_coefficient = a.Throw(static_cast<int>(k))[kThrowDrag];
    ct.frames_left_out = frames_left_out[k];
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<Camera>& rig = pass == 0 ? cameras : refined_rig;
      const double radius = pass == 0 ? study.object.radius_m : a.Radius();
      const ThrowVector tp = pass == 0 ? throws_before[k] : a.Throw(static_cast<int>(k));
      const double clock_anchor = a.Delta(anchor)[kCalClock];
      std::vector<double> times;
      std::vector<Vec3> positions;
      double t_ref = std::numeric_limits<double>::infinity();
      for (int id : a.obs_of_throw[k]) {
        const Observation& o = a.obs[static_cast<size_t>(id)];
        t_ref = std::min(t_ref, throws[k].stamps_s[static_cast<size_t>(o.frame)][static_cast<size_t>(o.camera)] - o.stamp_s);
      }
      for (size_t f = 0; f < throws[k].frames.size(); ++f) {
        const Reconstruction r = ReconstructFused(rig, throws[k].frames[f], radius);
        const double t = throws[k].stamps_s[f][static_cast<size_t>(anchor)] - t_ref + (pass ? clock_anchor : 0.0);
        if (!r.ok() || t <= 0 || (!times.empty() && t <= times.back())) continue;
        times.push_back(t);
        positions.push_back(r.position_m);
      }
      if (times.empty()) continue;
      LiftingFlight fl = a.Flight(static_cast<int>(k));
      fl.drag_per_m = a.drag_per_cd * tp[kThrowDrag];
      fl.spin_state = Vec3(tp[kThrowSpin], tp[kThrowSpin + 1], tp[kThrowSpin + 2]);
      try {
        const SensitiveTrajectory flown = integrator.Fly(fl, Vec3(tp[0], tp[1], tp[2]),
                                                         Vec3(tp[3], tp[4], tp[5]), times, false);
        double s2 = 0;
        for (size_t i = 0; i < times.size(); ++i) s2 += (flown.position_m[i] - positions[i]).squaredNorm();
        (pass == 0 ? ct.flight_rms_before_mm : ct.flight_rms_after_mm) =
            1000.0 * std::sqrt(s2 / static_cast<double>(times.size()));
      } catch (const Error&) {
      }
    }
    out.throws.push_back(ct);
  }

  // How many throws suffice: the covariance after the first n (n = 1 .. throws), from here.
  if (throws.size() > 1 && s.covariance_ok) {
    const Adjustment& full = a;
    for (size_t n = 1; n <= throws.size(); ++n) {
      std::vector<int> first(n);
      std::iota(first.begin(), first.end(), 0);
      ThrowCurvePoint point;
      point.throws = static_cast<int>(n);
      Eigen::MatrixXd cov;
      if (n == throws.size()) {
        cov = s.covariance;
      } else {
        Adjustment sub;
        sub.believed = full.believed;
        sub.throws = full.throws;
        sub.cameras = full.cameras;
        sub.radius = full.radius;
        sub.radius0 = full.radius0;
        sub.radius_scale = full.radius_scale;
        sub.throw_scale = full.throw_scale;
        sub.camera_scale = full.camera_scale;
        sub.camera_map = full.camera_map;
        sub.bias = full.bias;
        sub.bias_scale = full.bias_scale;
        sub.obs = full.obs;
        sub.obs_of_throw = full.obs_of_throw;
        sub.gravity = full.gravity;
        sub.drag_per_cd = full.drag_per_cd;
        sub.lift_per_m = full.lift_per_m;
        CalibrateRigOptions quick = options;
        quick.max_iterations = 0;  // the covariance at the full solution: the information of n
        const Solution sn = Solve(sub, p, first, true, quick, true);
        if (!sn.covariance_ok) continue;
        cov = sn.covariance;
      }
      std::vector<double> ps, as, cs;
      for (int c = 0; c < n_cameras; ++c) {
        for (int i = 0; i < kCalParams; ++i) {
          const int e = p.index[static_cast<size_t>(c)][static_cast<size_t>(i)];
          if (e < 0) continue;
          const double sd = std::sqrt(std::max(0.0, cov(e, e)));
          if (i < 3) ps.push_back(sd);
          else if (i < 6) as.push_back(sd);
          else if (i == kCalClock) cs.push_back(sd);
        }
      }
      point.median_position_sigma_mm = 1000.0 * MedianOf(ps);
      point.median_angle_sigma_deg = MedianOf(as) * 180.0 / kPi;
      point.median_clock_sigma_us = 1e6 * MedianOf(cs);
      if (radius_free) point.radius_sigma_mm = 1000.0 * std::sqrt(std::max(0.0, cov(n_free, n_free)));
      out.curve.push_back(point);
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

// ------------------------------------------------------------------------------------------

// The study cameras a set of recordings has, in the order of the first; InputError where a
// recording's cameras differ from the first's.
namespace {

std::vector<ObservedCamera> RecordedCameras(const Study& study,
                                            const std::vector<std::string>& names,
                                            const std::string& first) {
  return SelectCameras(study, names, [&](size_t) { return SourceLocation{first, 0, 0}; });
}

}  // namespace

std::vector<CalibrationThrow> LoadCalibrationThrows(const Study& study,
                                                    const std::vector<std::string>& images,
                                                    const std::vector<std::string>& detections,
                                                    int threads, const ProgressFn& progress,
                                                    std::vector<ObservedCamera>& cameras) {
  std::vector<CalibrationThrow> throws;
  std::vector<std::string> names;
  const auto same_cameras = [&](const std::vector<std::string>& these, const std::string& where) {
    if (names.empty()) {
      names = these;
      cameras = RecordedCameras(study, names, where);
      return;
    }
    std::vector<std::string> x = these, y = names;
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    if (x != y) {
      throw InputError(SourceLocation{where, 0, 0},
                       "its cameras differ from the first recording's: every calibration throw "
                       "must be seen by the same cameras");
    }
  };
  for (const std::string& dir : images) {
    TrackOptions t;
    t.images = dir;
    t.threads = threads;
    t.progress = progress;
    const TrackResult r = TrackRecordings(study, t);
    std::vector<std::string> these;
    for (const TrackedCamera& c : r.cameras) these.push_back(c.name);
    same_cameras(these, dir);
    if (these != names) {
      throw InputError(SourceLocation{dir, 0, 0},
                       "its camera folders come in another order than the first recording's");
    }
    throws.push_back(CalibrationThrowFrom(study, r, CamerasOf(cameras), dir));
  }
  for (const std::string& file : detections) {
    DetectionsFile d = ReadDetections(file, study);
    same_cameras(d.cameras, file);
    // In the order of the first recording.
    DetectionsFile ordered = d;
    for (size_t k = 0; k < d.frames.size(); ++k) {
      for (size_t c = 0; c < names.size(); ++c) {
        const auto at = std::find(d.cameras.begin(), d.cameras.end(), names[c]) - d.cameras.begin();
        ordered.detections[k][c] = d.detections[k][static_cast<size_t>(at)];
        if (!d.t_s.empty()) ordered.t_s[k][c] = d.t_s[k][static_cast<size_t>(at)];
      }
    }
    ordered.cameras = names;
    throws.push_back(CalibrationThrowFrom(study, ordered, CamerasOf(cameras), file));
  }
  return throws;
}


std::string CalibrationFragment(const Study& study, const RigCalibration& cal) {
  std::ostringstream y;
  y << "# The rig refined from throws by `throwcam calibrate-rig` (" << cal.throws.size()
    << " throws, anchor " << cal.cameras[static_cast<size_t>(cal.anchor)].name
    << "): values the throws determined, each with its sigma; the rest are the study's.\n";
  for (const std::string& w : cal.warnings) y << "# warning: " << w << "\n";
  y << "object:\n";
  if (cal.radius_determined) {
    y << Fmt("  radius_m: %.7f  # sigma %.4f mm (the study's %.7f)\n", cal.radius_m,
                1000 * cal.radius_sigma_m, cal.believed_radius_m);
  } else {
    y << Fmt("  radius_m: %.7f  # not determined by the throws: the study's\n",
                cal.believed_radius_m);
  }
  y << "cameras:\n";
  for (const CalibratedCamera& c : cal.cameras) {
    const Vec3 centre = c.refined.pose.Center();
    const Vec3 ypr = c.refined.pose.YawPitchRollRad() * 180.0 / kPi;
    const Vec3 ps = c.sigma.segment<3>(kCalPosition) * 1000.0;
    const Vec3 as = c.sigma.segment<3>(kCalAngle) * 180.0 / kPi;
    y << "  - name: " << c.name << "\n";
    y << Fmt("    position_m: [%.6f, %.6f, %.6f]  # sigma [%.3f, %.3f, %.3f] mm\n", centre.x(),
                centre.y(), centre.z(), ps.x(), ps.y(), ps.z());
    y << Fmt("    yaw_deg: %.5f\n    pitch_deg: %.5f\n    roll_deg: %.5f"
                "  # sigma [%.4f, %.4f, %.4f] deg about the world's axes\n",
                ypr.x(), ypr.y(), ypr.z(), as.x(), as.y(), as.z());
    if (c.determined[kCalClock]) {
      y << Fmt("    # clock: exposes %.1f us after its stamps, relative to %s (sigma %.1f us)\n",
                  1e6 * c.delta[kCalClock], cal.cameras[static_cast<size_t>(cal.anchor)].name.c_str(),
                  1e6 * c.sigma[kCalClock]);
    }
    if (c.determined[kCalRate]) {
      y << Fmt("    # clock rate: %.2f ppm fast against %s's (sigma %.2f ppm), at the session's "
               "middle\n",
               1e6 * c.delta[kCalRate], cal.cameras[static_cast<size_t>(cal.anchor)].name.c_str(),
               1e6 * c.sigma[kCalRate]);
    }
    bool intr = false;
    for (int i = kCalFocal; i < kCalClock; ++i) intr = intr || c.determined[static_cast<size_t>(i)];
    if (intr) {
      const Intrinsics& k = c.refined.intrinsics;
      y << Fmt("    # intrinsics: fx %.3f fy %.3f cx %.3f cy %.3f px, k1 %.6f p1 %.6f p2 %.6f "
                  "(sigma focal %.4f %%, principal point %.3f %.3f px)\n",
                  k.fx_px, k.fy_px, k.cx_px, k.cy_px, k.distortion[0], k.distortion[2],
                  k.distortion[3], 100 * c.sigma[kCalFocal], c.sigma[kCalPrincipal],
                  c.sigma[kCalPrincipal + 1]);
    }
  }
  // What remains of the tolerances: the posterior sigmas, as the rig's per-camera overrides.
  y << "rig:\n  cameras:\n";
  for (const CalibratedCamera& c : cal.cameras) {
    double pos = 0, ang = 0;
    for (int i = 0; i < 3; ++i) {
      pos = std::max(pos, c.estimated[static_cast<size_t>(i)] ? c.sigma[i] : c.prior_sigma[i]);
      ang = std::max(ang, c.estimated[static_cast<size_t>(3 + i)] ? c.sigma[3 + i] : c.prior_sigma[3 + i]);
    }
    y << "    - name: " << c.name << "\n";
    y << Fmt("      position_sigma_m: %.6f\n      angle_sigma_deg: %.5f\n", pos,
                ang * 180.0 / kPi);
    if (c.estimated[kCalClock]) y << Fmt("      sync_sigma_s: %.3g\n", c.sigma[kCalClock]);
  }
  if (cal.radius_determined) {
    y << Fmt("  object:\n    radius_sigma_m: %.3g\n", cal.radius_sigma_m);
  }
  (void)study;
  return y.str();
}

// ------------------------------------------------------------------------------------------

CalibrationNeed CalibrationThrowsNeeded(const Study& study, const std::vector<CameraSpec>& specs,
                                        double fraction) {
  CalibrationNeed need;
  need.fraction = fraction;
  Study planned = study;
  planned.cameras = specs;
  const std::vector<ObservedCamera> cameras = StudyCameras(planned);
  std::vector<Camera> rig = CamerasOf(cameras);
  // The error budget's size: its sources (each alone) added in variance.
  const auto objective_of = [&](const Study& s) {
    const ErrorBreakdown b = MakeObjective(AtNominalMounting(s))->Breakdown(rig);
    double v = b.flight_mm * b.flight_mm;
    for (double mm : b.mm) v += mm * mm;
    return std::sqrt(v);
  };
  CalibrationNeedPoint start;
  start.budget_mm = objective_of(study);
  need.curve.push_back(start);
  if (study.rig.IsIdeal()) return need;

  constexpr int kFirstThrow = 1000000;
  constexpr int kMost = 20;
  Study session = planned;
  session.launch.throws = kFirstThrow + kMost;
  ObserveOptions oo;
  oo.sensor = SensorKind::kAnalytic;
  oo.first_throw = kFirstThrow;
  oo.throws = kMost;
  oo.rigs = 1;
  const std::vector<CalibrationThrow> all =
      CalibrationThrowsOf(ObserveAll(session, cameras, oo), cameras.size());
  CalibrateRigOptions options;
  options.intrinsics = true;
  for (int n : {1, 2, 3, 5, 8, 13, 20}) {
    const std::vector<CalibrationThrow> first(all.begin(), all.begin() + n);
    RigCalibration cal;
    try {
      cal = CalibrateRig(session, cameras, first, options);
    } catch (const InputError&) {
      continue;  // too few frames seen yet
    }
    // The tolerances left: the medians over the cameras but the anchor, as the rig's own (a
    // plan's cameras take the rig's tolerances, not per-camera ones).
    std::vector<double> pos, ang, focal, pp, clock, k1, p1, p2;
    for (size_t c = 0; c < cal.cameras.size(); ++c) {
      if (static_cast<int>(c) == cal.anchor) continue;
      const CalibratedCamera& cc = cal.cameras[c];
      k1.push_back(cc.sigma[kCalK1]);
      p1.push_back(cc.sigma[kCalP1]);
      p2.push_back(cc.sigma[kCalP1 + 1]);
      for (int i = 0; i < 3; ++i) pos.push_back(cc.sigma[kCalPosition + i]);
      for (int i = 0; i < 3; ++i) ang.push_back(cc.sigma[kCalAngle + i]);
      focal.push_back(cc.sigma[kCalFocal]);
      pp.push_back(cc.sigma[kCalPrincipal]);
      pp.push_back(cc.sigma[kCalPrincipal + 1]);
      clock.push_back(cc.sigma[kCalClock]);
    }
    Study after = study;
    after.rig.extrinsics.position_sigma_m = MedianOf(pos);
    after.rig.extrinsics.angle_sigma_deg = MedianOf(ang) * 180.0 / kPi;
    after.rig.intrinsics.focal_sigma = MedianOf(focal);
    after.rig.intrinsics.principal_point_sigma_px = MedianOf(pp);
    after.rig.time.sync_sigma_s = MedianOf(clock);
    after.rig.intrinsics.distortion_sigma = {MedianOf(k1), 0.0, MedianOf(p1), MedianOf(p2), 0.0};
    if (cal.radius_sigma_m > 0) after.rig.object.radius_sigma_m = cal.radius_sigma_m;
    CalibrationNeedPoint point;
    point.throws = n;
    point.budget_mm = objective_of(after);
    point.position_sigma_mm = 1000 * MedianOf(pos);
    point.angle_sigma_deg = MedianOf(ang) * 180.0 / kPi;
    point.clock_sigma_us = 1e6 * MedianOf(clock);
    point.radius_sigma_mm = 1000 * cal.radius_sigma_m;
    need.curve.push_back(point);
    if (!need.throws && point.budget_mm <= fraction * start.budget_mm) need.throws = n;
  }
  return need;
}

// ------------------------------------------------------------------------------------------

std::vector<SelfCalibrationTrial> CheckSelfCalibration(const Study& study,
                                                       const std::vector<ObservedCamera>& cameras,
                                                       const SelfCalibrationCheckOptions& options) {
  std::vector<SelfCalibrationTrial> trials;
  const bool o_intrinsics = options.calibrate.intrinsics;
  const std::vector<Camera> believed = CamerasOf(cameras);
  const RigBudget budget = BudgetFor(study, cameras);
  RigBudget per_view = budget;
  per_view.radius_sigma_m = 0.0;
  for (CameraTolerance* t : [&] {
         std::vector<CameraTolerance*> all{&per_view.fallback};
         for (CameraTolerance& c : per_view.cameras) all.push_back(&c);
         return all;
       }()) {
    const CameraTolerance keep = *t;
    *t = CameraTolerance{};
    t->jitter_sigma_s = keep.jitter_sigma_s;
    t->readout_s = keep.readout_s;
  }
  std::vector<int> streams;
  for (const ObservedCamera& c : cameras) streams.push_back(c.study_index);
  const auto seed = static_cast<std::uint64_t>(study.seed);
  const int total = options.rigs * options.throws;
  ProgressCounter progress(options.progress, "calibrate-rig --check", options.rigs);
  for (int r = 0; r < options.rigs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    ObserveOptions oo;
    oo.sensor = options.analytic ? SensorKind::kAnalytic : SensorKind::kImage;
    oo.threads = options.threads;
    oo.first_throw = r * options.throws;
    oo.throws = options.throws;
    oo.rigs = options.rigs;
    oo.rig_first = 0;
    oo.rig_throws = total;
    const std::vector<ThrowObservation> observed = ObserveAll(study, cameras, oo);
    const TrueRig truth =
        DrawTrueRig(believed, streams, budget, study.object.radius_m, seed, RigOfThrow(r * options.throws, total, options.rigs));
    const std::vector<CalibrationThrow> throws = CalibrationThrowsOf(observed, believed.size());
    SelfCalibrationTrial trial;
    trial.rig = r;
    CalibrateRigOptions calibrate = options.calibrate;
    Rng tape(seed ^ 0x7a9e5ULL, static_cast<std::uint64_t>(r));
    for (CameraBaseline b : options.measured_baselines) {
      const auto at = [&](const std::string& name) {
        for (size_t c = 0; c < believed.size(); ++c) {
          if (believed[c].name == name) return static_cast<int>(c);
        }
        throw InputError(SourceLocation{"--baseline", 0, 0},
                         Quote(name) + " is not one of the cameras");
      };
      const Vec3 a = truth.cameras[static_cast<size_t>(at(b.first))].pose.Center();
      const Vec3 c = truth.cameras[static_cast<size_t>(at(b.second))].pose.Center();
      b.distance_m = (a - c).norm() + b.sigma_m * tape.Normal();
      calibrate.baselines.push_back(b);
    }
    RigCalibration cal;
    try {
      cal = CalibrateRig(study, cameras, throws, calibrate);
    } catch (const InputError& e) {
      trial.warnings = 1;
      trials.push_back(trial);
      continue;
    }
    trial.warnings = static_cast<int>(cal.warnings.size());
    trial.variance_factor = cal.variance_factor;
    // The truth in the anchor's gauge: moved so that the anchor's centre and its turn about
    // the vertical are the believed ones, the clocks relative to the anchor's.
    const int an = cal.anchor;
    const Camera& ta = truth.cameras[static_cast<size_t>(an)];
    const CameraVector anchor_dev = RefinementBetween(believed[static_cast<size_t>(an)], ta);
    // Its effective turn: its own and its principal point's (which the gauge holds).
    const Vec3 anchor_pp_turn =
        o_intrinsics ? Vec3(AnchorPrincipalTurn(believed[static_cast<size_t>(an)]) *
                            anchor_dev.segment<2>(kCalPrincipal))
                     : Vec3::Zero();
    const double psi = anchor_dev[kCalAngle + 2] + anchor_pp_turn.z();
    const Mat3 rz = RotationOf(Vec3(0, 0, -psi));
    const Vec3 ca_true = ta.pose.Center(), ca_believed = believed[static_cast<size_t>(an)].pose.Center();
    const auto gauge = [&](const Vec3& x) -> Vec3 { return rz * (x - ca_true) + ca_believed; };
    std::vector<Camera> truth_gauge;
    std::vector<CameraVector> truth_delta;
    for (size_t c = 0; c < believed.size(); ++c) {
      Camera t = truth.cameras[c];
      const Vec3 centre = gauge(t.pose.Center());
      t.pose.rotation = t.pose.rotation * rz.transpose();
      t.pose.translation = -t.pose.rotation * centre;
      truth_gauge.push_back(t);
      CameraVector d = RefinementBetween(believed[c], t);
      d[kCalClock] = truth.clock_offset_s[c] - truth.clock_offset_s[static_cast<size_t>(an)];
      truth_delta.push_back(d);
    }
    Eigen::VectorXd truth_vec = Eigen::VectorXd::Zero(cal.estimate.size());
    for (size_t c = 0; c < believed.size(); ++c) {
      const CalibratedCamera& cc = cal.cameras[c];
      if (static_cast<int>(c) != an) {
        trial.max_centre_error_mm = std::max(trial.max_centre_error_mm, 1000 * (cc.delta - truth_delta[c]).segment<3>(kCalPosition).norm());
        trial.max_centre_error_before_mm = std::max(trial.max_centre_error_before_mm, 1000 * truth_delta[c].segment<3>(kCalPosition).norm());
        trial.max_clock_error_us = std::max(trial.max_clock_error_us, 1e6 * std::abs(cc.delta[kCalClock] - truth_delta[c][kCalClock]));
        trial.max_clock_error_before_us = std::max(trial.max_clock_error_before_us, 1e6 * std::abs(truth_delta[c][kCalClock]));
      }
      trial.max_angle_error_deg = std::max(trial.max_angle_error_deg, (cc.delta - truth_delta[c]).segment<3>(kCalAngle).norm() * 180 / kPi);
      for (int i = 0; i < static_cast<int>(cal.labels.size()); ++i) {
        if (cal.labels[static_cast<size_t>(i)].rfind(cc.name + ".", 0) != 0) continue;
        for (int j = 0; j < kCalParams; ++j) {
          if (cal.labels[static_cast<size_t>(i)] == cc.name + "." + CameraParamName(j)) truth_vec[i] = truth_delta[c][j];
        }
      }
    }
    if (!cal.labels.empty() && cal.labels.back() == "radius_m") truth_vec[truth_vec.size() - 1] = truth.radius_m - study.object.radius_m;
    for (size_t c = 0; c < believed.size(); ++c) {
      if (static_cast<int>(c) == an) continue;
      trial.max_centre_sigma_mm = std::max(
          trial.max_centre_sigma_mm, 1000 * cal.cameras[c].sigma.segment<3>(kCalPosition).norm());
    }
    trial.radius_error_mm = 1000 * std::abs(cal.radius_m - truth.radius_m);
    trial.radius_error_before_mm = 1000 * std::abs(study.object.radius_m - truth.radius_m);
    trial.labels = cal.labels;
    for (int i = 0; i < static_cast<int>(cal.labels.size()); ++i) {
      trial.estimate.push_back(cal.estimate[i]);
      trial.truth.push_back(truth_vec[i]);
      trial.sigma.push_back(cal.covariance.rows() > i ? std::sqrt(std::max(0.0, cal.covariance(i, i))) : 0.0);
    }
    if (cal.covariance.rows() == cal.estimate.size() && cal.estimate.size() > 0) {
      const Eigen::VectorXd e = cal.estimate - truth_vec;
      trial.nees = e.dot(cal.covariance.ldlt().solve(e));
      trial.dof = static_cast<int>(e.size());
      trial.nees_in_band = trial.nees >= Chi2Quantile(0.025, trial.dof) &&
                           trial.nees <= Chi2Quantile(0.975, trial.dof);
    }
    // Per-frame error: each frame alone, its measurements moved to the frame's time by each
    // rig's own clocks (the true ones, none, the estimated ones).
    // As the user gets it: the values the throws determined.
    std::vector<Camera> refined;
    for (const CalibratedCamera& cc : cal.cameras) refined.push_back(cc.refined);
    double sum[3] = {0, 0, 0};
    int count[3] = {0, 0, 0};
    std::array<std::vector<std::vector<Measurement>>, 3> frames;
    std::vector<Vec3> truth_at;
    for (const ThrowObservation& t : observed) {
      for (size_t k = 0; k < t.frames.size(); ++k) {
        // At the anchor's exposure: the other rigs' clocks are relative to it.
        const double late_anchor = truth.clock_offset_s[static_cast<size_t>(an)];
        const Vec3 x = gauge(t.truth.position_m[k] + t.truth.velocity_m_s[k] * late_anchor);
        const Vec3 v = rz * t.truth.velocity_m_s[k];
        for (int which = 0; which < 3; ++which) {
          const std::vector<Camera>& rig = which == 0 ? truth_gauge : which == 1 ? believed : refined;
          const double radius = which == 0 ? truth.radius_m : which == 1 ? study.object.radius_m : cal.radius_m;
          std::vector<Measurement> ms = t.frames[k].measurements;
          for (size_t c = 0; c < ms.size(); ++c) {
            if (!ms[c].visible) continue;
            const double late = which == 0 ? truth_delta[c][kCalClock] : which == 1 ? 0.0 : cal.cameras[c].delta[kCalClock];
            if (late == 0.0) continue;
            // First order: the image moved back along the ball's motion over `late`.
            const Mat3 hx = OwnPixelsJacobian(rig[c], x, radius).value_or(Mat3::Zero());
            const Vec3 shift = hx * v * late;
            ms[c].center_px -= shift.head<2>();
            ms[c].radius_px -= shift[2];
          }
          frames[which].push_back(std::move(ms));
        }
        truth_at.push_back(x);
      }
      // The frames together, each weighted by what stays of the budget once the rig is known:
      // its per-view sources (the ball's roundness, the stamps' jitter).
      for (int which = 0; which < 3; ++which) {
        const std::vector<Camera>& rig = which == 0 ? truth_gauge : which == 1 ? believed : refined;
        const double radius = which == 0 ? truth.radius_m : which == 1 ? study.object.radius_m : cal.radius_m;
        const ThrowReconstruction rec =
            ReconstructThrow(rig, per_view, frames[which], t.truth.t_s, radius);
        for (size_t k = 0; k < rec.frames.size(); ++k) {
          if (!rec.frames[k].ok()) continue;
          sum[which] += 1000 * (rec.frames[k].position_m - truth_at[k]).norm();
          ++count[which];
        }
        frames[which].clear();
      }
      truth_at.clear();
    }
    trial.frame_error_ideal_mm = count[0] ? sum[0] / count[0] : 0;
    trial.frame_error_before_mm = count[1] ? sum[1] / count[1] : 0;
    trial.frame_error_after_mm = count[2] ? sum[2] / count[2] : 0;
    trial.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    trials.push_back(trial);
    progress.Tick();
  }
  return trials;
}

SelfCalibrationSummary SummariseSelfCalibration(const std::vector<SelfCalibrationTrial>& trials) {
  SelfCalibrationSummary s;
  s.rigs = static_cast<int>(trials.size());
  const auto spread = [&](auto get) {
    std::vector<double> v;
    for (const SelfCalibrationTrial& t : trials) v.push_back(get(t));
    CheckSpread c;
    if (v.empty()) return c;
    std::sort(v.begin(), v.end());
    c.median = MedianOf(v);
    c.min = v.front();
    c.max = v.back();
    return c;
  };
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  for (const SelfCalibrationTrial& t : trials) s.nees_in_band += t.nees_in_band ? 1 : 0;
  s.clock_us = spread([](const SelfCalibrationTrial& t) { return t.max_clock_error_us; });
  s.clock_before_us = spread([](const SelfCalibrationTrial& t) { return t.max_clock_error_before_us; });
  s.radius_mm = spread([](const SelfCalibrationTrial& t) { return t.radius_error_mm; });
  s.radius_before_mm = spread([](const SelfCalibrationTrial& t) { return t.radius_error_before_mm; });
  s.centre_mm = spread([](const SelfCalibrationTrial& t) { return t.max_centre_error_mm; });
  s.centre_before_mm = spread([](const SelfCalibrationTrial& t) { return t.max_centre_error_before_mm; });
  s.centre_sigma_mm = spread([](const SelfCalibrationTrial& t) { return t.max_centre_sigma_mm; });
  s.frame_ideal_mm = spread([](const SelfCalibrationTrial& t) { return t.frame_error_ideal_mm; });
  s.frame_before_mm = spread([](const SelfCalibrationTrial& t) { return t.frame_error_before_mm; });
  s.frame_after_mm = spread([](const SelfCalibrationTrial& t) { return t.frame_error_after_mm; });
  s.after_over_ideal = spread([&](const SelfCalibrationTrial& t) {
    return ratio(t.frame_error_after_mm, t.frame_error_ideal_mm);
  });
  s.before_over_ideal = spread([&](const SelfCalibrationTrial& t) {
    return ratio(t.frame_error_before_mm, t.frame_error_ideal_mm);
  });
  s.seconds = spread([](const SelfCalibrationTrial& t) { return t.seconds; });
  return s;
}

std::string SelfCalibrationCheckCsv(const std::vector<SelfCalibrationTrial>& trials) {
  CsvWriter csv(
      "rig,clock_error_us,clock_error_before_us,radius_error_mm,radius_error_before_mm,"
      "centre_error_mm,centre_error_before_mm,centre_sigma_mm,angle_error_deg,"
      "frame_error_ideal_mm,frame_error_before_mm,frame_error_after_mm,variance_factor,nees,"
      "dof,nees_in_band,warnings");
  for (const SelfCalibrationTrial& t : trials) {
    csv.Int(t.rig).Fixed(t.max_clock_error_us, 3).Fixed(t.max_clock_error_before_us, 3);
    csv.Fixed(t.radius_error_mm, 5).Fixed(t.radius_error_before_mm, 5);
    csv.Fixed(t.max_centre_error_mm, 5).Fixed(t.max_centre_error_before_mm, 5);
    csv.Fixed(t.max_centre_sigma_mm, 5).Fixed(t.max_angle_error_deg, 6);
    csv.Fixed(t.frame_error_ideal_mm, 5).Fixed(t.frame_error_before_mm, 5);
    csv.Fixed(t.frame_error_after_mm, 5).Fixed(t.variance_factor, 4).Fixed(t.nees, 3);
    csv.Int(t.dof).Int(t.nees_in_band ? 1 : 0).Int(t.warnings).EndRow();
  }
  return csv.str();
}

std::string SelfCalibrationValuesCsv(const std::vector<SelfCalibrationTrial>& trials) {
  CsvWriter values("rig,value,estimate,truth,sigma,error_over_sigma");
  for (const SelfCalibrationTrial& t : trials) {
    for (size_t i = 0; i < t.labels.size(); ++i) {
      values.Int(t.rig).Text(t.labels[i]).Sci(t.estimate[i], 6).Sci(t.truth[i], 6);
      values.Sci(t.sigma[i], 4);
      values.Fixed(t.sigma[i] > 0 ? (t.estimate[i] - t.truth[i]) / t.sigma[i] : 0.0, 3).EndRow();
    }
  }
  return values.str();
}

}  // namespace throwcam
