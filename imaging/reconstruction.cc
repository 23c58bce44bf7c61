#include "imaging/reconstruction.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "imaging/error_budget.h"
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

// Gauss-Newton on the weighted least-squares problem over the given measurements, each
// weighted by weight(measurement, x).
template <class WeightFn>
Reconstruction SolveFused(const std::vector<Camera>& cameras, const std::vector<Measurement>& ms,
                          const Vec3& start, double radius_m, std::vector<double>* chi2,
                          const WeightFn& weight) {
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
      const Mat3 w = weight(m, x);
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

// The fused reconstruction of the visible measurements `ms` (in ideal pixels), dropping
// outliers from `ms` (unless `keep_all`).
template <class WeightFn>
Reconstruction FuseVisible(const std::vector<Camera>& cameras, std::vector<Measurement>& ms,
                           const std::vector<Measurement>& measurements, double radius_m,
                           const WeightFn& weight, bool keep_all = false) {
  Reconstruction out;
  out.cameras_used = static_cast<int>(ms.size());
  if (ms.empty()) return out;

  // Start: triangulated centres if the rays allow, else the size cue of the nearest camera
  // (ms are in ideal pixels already).
  // Centres alone need two cameras' rays.
  const bool any_size = std::any_of(ms.begin(), ms.end(),
                                    [](const Measurement& m) { return !m.centre_only; });
  if (!any_size && ms.size() < 2) {
    out.status = ReconstructionStatus::kDegenerate;
    return out;
  }
  std::optional<Vec3> start = TriangulateCentres(cameras, measurements);
  if (!start && any_size) {
    const Measurement* largest = nullptr;
    for (const Measurement& m : ms) {
      if (!m.centre_only && (!largest || m.radius_px > largest->radius_px)) largest = &m;
    }
    start = SizeCueStart(cameras[static_cast<size_t>(largest->camera)], *largest, radius_m);
  }
  if (!start) {
    out.status = ReconstructionStatus::kDegenerate;
    return out;
  }
  std::vector<double> chi2;
  out = SolveFused(cameras, ms, *start, radius_m, &chi2, weight);
  // Robust fusion: with two or more cameras, drop the worst one while it is an outlier.
  while (!keep_all && out.ok() && ms.size() >= 2) {
    const auto worst = std::max_element(chi2.begin(), chi2.end());
    if (*worst < kOutlierChi2) break;
    const Vec3 previous = out.position_m;
    ms.erase(ms.begin() + (worst - chi2.begin()));
    out = SolveFused(cameras, ms, previous, radius_m, &chi2, weight);
  }
  return out;
}

}  // namespace

Reconstruction ReconstructFused(const std::vector<Camera>& cameras,
                                const std::vector<Measurement>& measurements, double radius_m) {
  std::vector<Measurement> ms = IdealVisible(cameras, measurements);
  return FuseVisible(cameras, ms, measurements, radius_m, [&](const Measurement& m, const Vec3&) {
    return MeasurementWeight(cameras[static_cast<size_t>(m.camera)], m);
  });
}

namespace {

// Each reconstructed frame's velocity and acceleration: from a quadratic in time fitted to the
// reconstructed frames (three or more; drag bends a flight from it by far less than the
// frames' errors), else the velocity from its neighbours (zero for a frame alone). The time
// terms need the flight's motion, not a noisy difference's.
struct FrameMotion {
  std::vector<Vec3> velocity;
  std::vector<Vec3> acceleration;
};
FrameMotion MotionOf(const std::vector<Reconstruction>& frames, const std::vector<double>& t_s) {
  const int n = static_cast<int>(frames.size());
  FrameMotion out;
  out.velocity.assign(frames.size(), Vec3::Zero());
  out.acceleration.assign(frames.size(), Vec3::Zero());
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d atb = Eigen::Matrix3d::Zero();  // columns: x, y, z
  int fitted = 0;
  const double t0 = t_s.empty() ? 0.0 : t_s.front();
  for (int k = 0; k < n; ++k) {
    if (!frames[static_cast<size_t>(k)].ok()) continue;
    const double t = t_s[static_cast<size_t>(k)] - t0;
    const Vec3 row(1.0, t, t * t);
    ata += row * row.transpose();
    atb += row * frames[static_cast<size_t>(k)].position_m.transpose();
    ++fitted;
  }
  if (fitted >= 3) {
    Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
    if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() > 1e-18) {
      const Eigen::Matrix3d coefficients = ldlt.solve(atb);  // rows: 1, t, t^2
      for (int k = 0; k < n; ++k) {
        const double t = t_s[static_cast<size_t>(k)] - t0;
        out.velocity[static_cast<size_t>(k)] =
            (coefficients.row(1) + 2.0 * t * coefficients.row(2)).transpose();
        out.acceleration[static_cast<size_t>(k)] = 2.0 * coefficients.row(2).transpose();
      }
      return out;
    }
  }
  for (int k = 0; k < n; ++k) {
    if (!frames[static_cast<size_t>(k)].ok()) continue;
    int lo = k - 1;
    while (lo >= 0 && !frames[static_cast<size_t>(lo)].ok()) --lo;
    int hi = k + 1;
    while (hi < n && !frames[static_cast<size_t>(hi)].ok()) ++hi;
    const int a = lo >= 0 ? lo : k;
    const int b = hi < n ? hi : k;
    const double dt = t_s[static_cast<size_t>(b)] - t_s[static_cast<size_t>(a)];
    if (a == b || !(dt > 0)) continue;
    out.velocity[static_cast<size_t>(k)] =
        (frames[static_cast<size_t>(b)].position_m - frames[static_cast<size_t>(a)].position_m) / dt;
  }
  return out;
}

// Each camera's own image motion at each frame, d(u, v, r) / dt in ideal pixels: from its
// measurements of the nearest frames before and after (either alone at an end), within two
// frames; empty where it has none. A camera's clock offset moves its measurements along the
// flight, not this.
std::vector<std::vector<std::optional<Vec3>>> OwnImageMotion(
    const std::vector<Camera>& cameras, const std::vector<std::vector<Measurement>>& frames,
    const std::vector<double>& t_s) {
  const size_t n = frames.size();
  std::vector<std::vector<std::optional<Vec3>>> z(n, std::vector<std::optional<Vec3>>(cameras.size()));
  for (size_t k = 0; k < n; ++k) {
    for (const Measurement& m : IdealVisible(cameras, frames[k])) {
      z[k][static_cast<size_t>(m.camera)] = Vec3(m.center_px.x(), m.center_px.y(), m.radius_px);
    }
  }
  std::vector<std::vector<std::optional<Vec3>>> out(n, std::vector<std::optional<Vec3>>(cameras.size()));
  for (size_t k = 0; k < n; ++k) {
    for (size_t c = 0; c < cameras.size(); ++c) {
      if (!z[k][c]) continue;
      size_t before = k;
      size_t after = k;
      for (size_t j = k; j-- > 0 && k - j <= 2;) {
        if (z[j][c]) {
          before = j;
          break;
        }
      }
      for (size_t j = k + 1; j < n && j - k <= 2; ++j) {
        if (z[j][c]) {
          after = j;
          break;
        }
      }
      if (before == after || t_s[after] <= t_s[before]) continue;
      out[k][c] = (*z[after][c] - *z[before][c]) / (t_s[after] - t_s[before]);
    }
  }
  return out;
}

}  // namespace

ThrowReconstruction ReconstructThrow(const std::vector<Camera>& cameras, const RigBudget& budget,
                                     const std::vector<std::vector<Measurement>>& frames,
                                     const std::vector<double>& t_s, double radius_m) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  THROWCAM_CHECK(frames.size() == t_s.size(), "frames", frames.size(), "times", t_s.size());
  ThrowReconstruction out;
  out.radius_m = radius_m;
  out.clock_offset_s.assign(cameras.size(), 0.0);
  const size_t n = frames.size();
  if (budget.IsIdeal()) {
    for (const std::vector<Measurement>& f : frames) {
      out.frames.push_back(ReconstructFused(cameras, f, radius_m));
    }
    return out;
  }
  std::vector<RigVector> variances;
  for (size_t c = 0; c < cameras.size(); ++c) {
    variances.push_back(DeviationVariances(budget.Of(static_cast<int>(c))));
  }
  const double sr = budget.radius_sigma_m;
  // The weight of an ideal-pixel measurement under the budget, the ball at x moving at v with
  // radius R; with `alone`, R's and the clock's own tolerances and the rolling shutter's row
  // time and outline added (a frame alone neither estimates the first nor corrects for the
  // others).
  const auto weight = [&](const Measurement& m, const Vec3& x, const Vec3& v, double radius,
                          bool alone, const std::optional<Vec3>& own_motion = {}) -> Mat3 {
    const Camera& camera = cameras[static_cast<size_t>(m.camera)];
    const Mat3 pixel_weight = MeasurementWeight(camera, m);
    const std::optional<MeasurementSensitivity> sens =
        SensitivityOf(camera, x, radius, v, variances[static_cast<size_t>(m.camera)]);
    if (!sens) return pixel_weight;
    MeasurementCovariance c =
        BudgetCovariance(*sens, pixel_weight.inverse(), budget.Of(m.camera),
                         variances[static_cast<size_t>(m.camera)], budget.out_of_roundness_m, v);
    Mat3 total = c.Total();
    if (alone) {
      const CameraTolerance& tol = budget.Of(m.camera);
      const double row = tol.readout_s > 0 ? RowTimeS(camera.intrinsics, tol.readout_s,
                                                      FromIdealPixels(camera, m).center_px.y())
                                           : 0.0;
      const double late2 = tol.clock_sigma_s * tol.clock_sigma_s + row * row;
      const Vec3 moving = own_motion ? *own_motion : Vec3(sens->position * v);
      const Vec2 off = RollingShutterOutlineOffset(*sens, tol.readout_s, v);
      const Vec3 shape(0.0, off.x(), off.y());
      total += sr * sr * sens->radius * sens->radius.transpose() +
               late2 * moving * moving.transpose() + shape * shape.transpose();
    }
    return total.inverse();
  };
  // Each frame alone, R at the study's: first every measurement (no velocity yet), then with
  // the clocks' tolerance along each camera's own image motion, dropping the outliers (a late
  // camera is no outlier).
  std::vector<std::vector<Measurement>> kept(n);
  out.frames.resize(n);
  for (size_t k = 0; k < n; ++k) {
    kept[k] = IdealVisible(cameras, frames[k]);
    out.frames[k] = FuseVisible(
        cameras, kept[k], frames[k], radius_m,
        [&](const Measurement& m, const Vec3& x) {
          return weight(m, x, Vec3::Zero(), radius_m, true);
        },
        /*keep_all=*/true);
  }
  // (The weights at the first estimate: taken afresh at every step, the direction of a late
  // camera's shift turns with it, and the steps need not settle. The direction is the
  // camera's own image motion, from its measurements of the neighbouring frames, where it has
  // them: J v at the first estimate's velocity errs by the first estimate's compromise between
  // late cameras, and a degree's error lets a shift of tens of millimetres into the
  // directions the pixel noise weights.)
  const std::vector<Vec3> first_velocity = MotionOf(out.frames, t_s).velocity;
  const std::vector<std::vector<std::optional<Vec3>>> own = OwnImageMotion(cameras, frames, t_s);
  for (size_t k = 0; k < n; ++k) {
    if (!out.frames[k].ok()) continue;
    const Vec3 first = out.frames[k].position_m;
    std::vector<Measurement> visible = IdealVisible(cameras, frames[k]);
    const Reconstruction judged = FuseVisible(
        cameras, visible, frames[k], radius_m, [&](const Measurement& m, const Vec3&) {
          return weight(m, first, first_velocity[k], radius_m, true,
                        own[k][static_cast<size_t>(m.camera)]);
        });
    // (Where the judged fix does not settle, the throw's fit starts from the first.)
    if (judged.ok()) {
      out.frames[k] = judged;
      kept[k] = visible;
    }
  }
  // Then all frames together with the nuisances: R, and the clock offset of every camera that
  // has one (error_budget.h); each measurement predicted where the ball was when its camera
  // exposed its row (its clock, and its rolling shutter's row time, which the believed rig
  // knows), its outline as that row's shutter deformed it (RollingShutterOutlineOffset).
  // Gauss-Newton on the block-arrow normal equations.
  std::vector<int> clock_of(cameras.size(), -1);
  std::vector<double> prior;
  int radius = -1;
  if (sr > 0) {
    radius = 0;
    prior.push_back(sr * sr);
  }
  for (size_t k = 0; k < n; ++k) {
    if (!out.frames[k].ok()) continue;
    for (const Measurement& m : kept[k]) {
      const double sc = budget.Of(m.camera).clock_sigma_s;
      if (sc > 0 && clock_of[static_cast<size_t>(m.camera)] < 0) {
        clock_of[static_cast<size_t>(m.camera)] = static_cast<int>(prior.size());
        prior.push_back(sc * sc);
      }
    }
  }
  const auto p = static_cast<Eigen::Index>(prior.size());
  MatrixXd lambda = MatrixXd::Zero(p, p);
  for (Eigen::Index i = 0; i < p; ++i) lambda(i, i) = 1.0 / prior[static_cast<size_t>(i)];
  // Each kept measurement's row time after the frame's stamp.
  std::vector<std::vector<double>> row_time(n);
  for (size_t k = 0; k < n; ++k) {
    for (const Measurement& m : kept[k]) {
      const Camera& camera = cameras[static_cast<size_t>(m.camera)];
      const double readout = budget.Of(m.camera).readout_s;
      row_time[k].push_back(readout > 0 ? RowTimeS(camera.intrinsics, readout,
                                                   FromIdealPixels(camera, m).center_px.y())
                                        : 0.0);
    }
  }
  VectorXd nuisance = VectorXd::Zero(p);  // R - the study's, and the clocks' offsets
  std::vector<Mat3> a_inv(n, Mat3::Zero());
  std::vector<MatrixXd> m_k(n, MatrixXd::Zero(3, p));
  MatrixXd g = MatrixXd::Zero(p, p);
  // The flight's motion from the frames, again from the frames the clocks and rows corrected
  // (uncorrected, a camera's late rows bend the fitted velocity).
  FrameMotion motion = MotionOf(out.frames, t_s);
  const std::vector<Vec3>& velocity = motion.velocity;
  for (int iter = 0, refit = 0; iter < 40; ++iter) {
    const double r_now = radius >= 0 ? radius_m + nuisance[radius] : radius_m;
    std::vector<Vec3> score_x(n, Vec3::Zero());
    MatrixXd schur = MatrixXd::Zero(p, p);
    VectorXd rhs = -lambda * nuisance;
    bool any = false;
    for (size_t k = 0; k < n; ++k) {
      Reconstruction& f = out.frames[k];
      if (!f.ok()) continue;
      Mat3 a = Mat3::Zero();
      MatrixXd b = MatrixXd::Zero(3, p);
      MatrixXd c = MatrixXd::Zero(p, p);
      Vec3 sx = Vec3::Zero();
      VectorXd sn = VectorXd::Zero(p);
      bool seen = true;
      for (size_t i = 0; i < kept[k].size(); ++i) {
        const Measurement& m = kept[k][i];
        const int clock = clock_of[static_cast<size_t>(m.camera)];
        const double late = row_time[k][i] + (clock >= 0 ? nuisance[clock] : 0.0);
        const Vec3 at =
            f.position_m + velocity[k] * late + 0.5 * late * late * motion.acceleration[k];
        Mat3 j;
        Vec3 jr;
        const auto predicted =
            PredictSphere(cameras[static_cast<size_t>(m.camera)], at, r_now, &j, &jr);
        if (!predicted) {
          seen = false;
          break;
        }
        MeasurementSensitivity shape;
        shape.position = j;
        shape.radius_px = predicted->radius_px;
        shape.rows = cameras[static_cast<size_t>(m.camera)].intrinsics.height_px;
        const Vec2 off =
            RollingShutterOutlineOffset(shape, budget.Of(m.camera).readout_s, velocity[k]);
        const Vec3 residual(m.center_px.x() - predicted->center_px.x(),
                            m.center_px.y() - predicted->center_px.y() - off.x(),
                            m.radius_px - predicted->radius_px - off.y());
        MatrixXd gn = MatrixXd::Zero(3, p);  // d z / d nuisances
        if (radius >= 0) gn.col(radius) = jr;
        if (clock >= 0) gn.col(clock) = j * velocity[k];
        const Mat3 w = weight(m, at, velocity[k], r_now, false);
        a += j.transpose() * w * j;
        b += j.transpose() * w * gn;
        c += gn.transpose() * w * gn;
        sx += j.transpose() * w * residual;
        sn += gn.transpose() * w * residual;
      }
      if (!seen) {
        f.status = ReconstructionStatus::kNotConverged;
        continue;
      }
      a_inv[k] = a.inverse();
      m_k[k] = a_inv[k] * b;
      score_x[k] = sx;
      schur += c - b.transpose() * m_k[k];
      rhs += sn - m_k[k].transpose() * sx;
      any = true;
    }
    if (!any) break;
    g = p > 0 ? MatrixXd((schur + lambda).inverse()) : MatrixXd::Zero(0, 0);
    const VectorXd dn = p > 0 ? VectorXd(g * rhs) : VectorXd::Zero(0);
    double largest = dn.size() > 0 ? dn.cwiseAbs().maxCoeff() : 0.0;
    for (size_t k = 0; k < n; ++k) {
      Reconstruction& f = out.frames[k];
      if (!f.ok()) continue;
      const Vec3 dx = a_inv[k] * score_x[k] - (p > 0 ? Vec3(m_k[k] * dn) : Vec3::Zero());
      f.position_m += dx;
      largest = std::max(largest, dx.norm());
    }
    nuisance += dn;
    for (Reconstruction& f : out.frames) f.iterations = iter + 1;
    if (largest < 1e-10 || iter == 19) {
      if (++refit == 6) break;
      motion = MotionOf(out.frames, t_s);
    }
  }
  for (size_t k = 0; k < n; ++k) {
    Reconstruction& f = out.frames[k];
    if (!f.ok()) continue;
    f.covariance_m2 = a_inv[k] + (p > 0 ? Mat3(m_k[k] * g * m_k[k].transpose()) : Mat3::Zero());
  }
  if (radius >= 0) {
    out.radius_m = radius_m + nuisance[radius];
    out.radius_sigma_m = std::sqrt(std::max(0.0, g(radius, radius)));
  }
  for (size_t c = 0; c < cameras.size(); ++c) {
    if (clock_of[c] >= 0) out.clock_offset_s[c] = nuisance[clock_of[c]];
  }
  return out;
}

Reconstruction ReconstructPaper(const std::vector<Camera>& cameras,
                                const std::vector<Measurement>& measurements, double radius_m) {
  Reconstruction out;
  // The paper's method sizes the ball in every camera: a centre alone is not one of its.
  std::vector<Measurement> sized;
  for (const Measurement& m : measurements) {
    if (!m.centre_only) sized.push_back(m);
  }
  const std::vector<Measurement> ms = IdealVisible(cameras, sized);
  out.cameras_used = static_cast<int>(ms.size());
  if (ms.empty()) return out;
  std::optional<Vec3> x;
  if (ms.size() == 1) {
    for (const Measurement& m : sized) {
      if (m.visible) x = OnAxisSizeEstimate(cameras[static_cast<size_t>(m.camera)], m, radius_m);
    }
  } else {
    x = TriangulateCentres(cameras, sized);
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
