#include "imaging/error_budget.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>

#include "core/check.h"
#include "imaging/error_model.h"

namespace throwcam {

ErrorSource SourceOf(RigParam param) {
  if (param < kRigFocal) return ErrorSource::kExtrinsics;
  if (param < kRigClock) return ErrorSource::kIntrinsics;
  return ErrorSource::kTime;
}

RigVector SystematicVariances(const RigVector& variances) {
  RigVector v = variances;
  v[kRigClock] = 0.0;
  return v;
}

MeasurementCovariance BudgetCovariance(const MeasurementSensitivity& s, const Mat3& pixel,
                                       const CameraTolerance& tolerance,
                                       const RigVector& variances, double out_of_roundness_m,
                                       const Vec3& velocity_m_s) {
  MeasurementCovariance c;
  c.pixel = pixel;
  const Vec3 moving = s.position * velocity_m_s;  // dz / dt
  c.jitter = tolerance.jitter_sigma_s * tolerance.jitter_sigma_s * moving * moving.transpose();
  // What the rolling shutter's first-order outline leaves: the frame's own, like its jitter.
  const Vec3 rows = RowShapeResidualPx(s, tolerance.readout_s, velocity_m_s);
  c.jitter += rows.cwiseProduct(rows).asDiagonal();
  c.roundness = out_of_roundness_m * out_of_roundness_m * s.radius * s.radius.transpose();
  c.systematic = s.rig * SystematicVariances(variances).asDiagonal() * s.rig.transpose();
  return c;
}

BudgetedView MakeBudgetedView(const MeasurementSensitivity& s, const Vec3& velocity_m_s,
                              const MeasurementCovariance& c, const RigVector& variances) {
  BudgetedView v;
  v.jacobian.leftCols<3>() = s.position;
  v.jacobian.col(3) = s.radius;
  v.jacobian.col(4) = s.position * velocity_m_s;
  v.weight = c.Total().inverse();
  v.random = {c.pixel, c.jitter, c.roundness};
  v.systematic = s.rig;
  v.variances = SystematicVariances(variances);
  return v;
}

void AddToBreakdown(const std::vector<std::optional<FrameErrorBudget>>& frames, double weight,
                    ErrorBreakdown& breakdown, std::array<double, kErrorSources>& variance) {
  for (const std::optional<FrameErrorBudget>& b : frames) {
    if (!b) continue;
    for (size_t s = 0; s < static_cast<size_t>(kErrorSources); ++s) {
      breakdown.mm[s] += weight * 1000.0 * ExpectedErrorNorm(b->by_source[s]);
      variance[s] += b->by_source[s].trace();
    }
  }
}

void FinishBreakdown(const std::array<double, kErrorSources>& variance, ErrorBreakdown& breakdown) {
  double total = 0.0;
  for (double v : variance) total += v;
  for (size_t s = 0; s < static_cast<size_t>(kErrorSources); ++s) {
    breakdown.share[s] = total > 0 ? variance[s] / total : 0.0;
  }
}

ErrorFusion::ErrorFusion(int frames, double radius_sigma_m, std::vector<double> clock_sigma_s)
    : frames_(static_cast<size_t>(frames)),
      radius_sigma_m_(radius_sigma_m),
      clock_sigma_s_(std::move(clock_sigma_s)) {
  THROWCAM_CHECK(frames >= 0 && radius_sigma_m >= 0, "frames =", frames, "radius_sigma_m =",
                 radius_sigma_m);
}

void ErrorFusion::Add(int frame, int camera, const BudgetedView* view) {
  THROWCAM_CHECK(frame >= 0 && static_cast<size_t>(frame) < frames_.size() && camera >= 0 &&
                     static_cast<size_t>(camera) < clock_sigma_s_.size(),
                 "view of frame", frame, "camera", camera);
  frames_[static_cast<size_t>(frame)].push_back({camera, view});
}

namespace {

// The fusion's linear algebra on matrices of type M (q x q at most) and S (q x kRigParams at
// most): of fixed greatest size where the nuisances are few (no allocation), else dynamic.
template <class M, class S, class Entry>
std::vector<std::optional<FrameErrorBudget>> SolveFusion(
    const std::vector<std::vector<Entry>>& frames_, int cameras, int radius,
    const std::vector<int>& clock_of, const std::vector<double>& prior,
    const std::vector<ErrorSource>& prior_source, const std::vector<const RigVector*>& variances) {
  const size_t n = frames_.size();
  const auto p = static_cast<Eigen::Index>(prior.size());
  const Eigen::Index q = 3 + p;  // a frame's unknowns: X and the nuisances
  // A view's d z / d (X, nuisances).
  const auto jacobian_of = [&](const Entry& e) {
    M j = M::Zero(3, q);
    j.leftCols(3) = e.view->jacobian.leftCols(3);
    if (radius >= 0) j.col(3 + radius) = e.view->jacobian.col(3);
    const int c = clock_of[static_cast<size_t>(e.camera)];
    if (c >= 0) j.col(3 + c) = e.view->jacobian.col(4);
    return j;
  };
  struct Frame {
    bool ok = false;
    Mat3 a_inv = Mat3::Zero();
    M m;  // A^-1 B, 3 x p
    M u;  // [-m; I], q x p
    std::array<M, 3> noise;             // sum J^T W C W J by random source, q x q
    std::vector<std::pair<int, S>> systematic;  // per camera: J^T W H, q x kRigParams
  };
  std::vector<Frame> f(n);
  M schur = M::Zero(p, p);
  std::vector<S> q_of(static_cast<size_t>(cameras), S::Zero(p, kRigParams));
  std::array<M, 3> random_n{M::Zero(p, p), M::Zero(p, p), M::Zero(p, p)};
  for (size_t k = 0; k < n; ++k) {
    if (frames_[k].empty()) continue;
    Frame& fr = f[k];
    M info = M::Zero(q, q);
    for (size_t s = 0; s < 3; ++s) fr.noise[s] = M::Zero(q, q);
    for (const Entry& e : frames_[k]) {
      const M j = jacobian_of(e);
      const M jtw = j.transpose().lazyProduct(e.view->weight);
      info += jtw.lazyProduct(j);
      for (size_t s = 0; s < 3; ++s) {
        fr.noise[s] += jtw.lazyProduct(e.view->random[s]).lazyProduct(jtw.transpose());
      }
      fr.systematic.push_back({e.camera, jtw.lazyProduct(e.view->systematic)});
    }
    const Mat3 a = info.topLeftCorner(3, 3);
    Eigen::SelfAdjointEigenSolver<Mat3> eig;
    eig.computeDirect(a, Eigen::EigenvaluesOnly);
    if (eig.eigenvalues()[0] <= 1e-12 * std::max(1.0, eig.eigenvalues()[2])) continue;
    fr.ok = true;
    fr.a_inv = a.inverse();
    fr.m = fr.a_inv * info.topRightCorner(3, p);
    fr.u = M::Zero(q, p);
    fr.u.topRows(3) = -fr.m;
    fr.u.bottomRows(p).setIdentity();
    if (p == 0) continue;
    schur += info.bottomRightCorner(p, p) - info.topRightCorner(3, p).transpose() * fr.m;
    for (const auto& [camera, sys] : fr.systematic) {
      q_of[static_cast<size_t>(camera)] += fr.u.transpose().lazyProduct(sys);
    }
    for (size_t s = 0; s < 3; ++s) {
      random_n[s] += fr.u.transpose().lazyProduct(fr.noise[s]).lazyProduct(fr.u);
    }
  }
  M g = M::Zero(p, p);
  if (p > 0) {
    M lambda = M::Zero(p, p);
    for (Eigen::Index i = 0; i < p; ++i) lambda(i, i) = 1.0 / prior[static_cast<size_t>(i)];
    g = (schur + lambda).inverse();
  }
  constexpr std::array<ErrorSource, 3> kRandomSource = {ErrorSource::kPixelNoise, ErrorSource::kTime,
                                                        ErrorSource::kObject};
  std::vector<std::optional<FrameErrorBudget>> out(n);
  for (size_t k = 0; k < n; ++k) {
    const Frame& fr = f[k];
    if (!fr.ok) continue;
    FrameErrorBudget b;
    // (t = A^-1 [I 0]: its products take the first three rows.)
    const M mg = p > 0 ? M(fr.m.lazyProduct(g)) : M::Zero(3, 0);
    // Random sources: this frame's own, and every frame's through the nuisances.
    for (size_t s = 0; s < 3; ++s) {
      Mat3 c = fr.a_inv * fr.noise[s].topLeftCorner(3, 3) * fr.a_inv.transpose();
      if (p > 0) {
        const Mat3 through =
            fr.a_inv * (fr.noise[s].topRows(3).lazyProduct(fr.u)).lazyProduct(mg.transpose());
        c -= through + through.transpose();
        c += mg.lazyProduct(random_n[s]).lazyProduct(mg.transpose());
      }
      b.by_source[static_cast<size_t>(kRandomSource[s])] += c;
    }
    // Systematic: each camera's deviation, through this frame's views and through the
    // nuisances (a camera that does not see this frame still moves the clock's and R's).
    std::vector<RigJacobian> d(static_cast<size_t>(cameras));
    for (int c = 0; c < cameras; ++c) {
      d[static_cast<size_t>(c)] =
          p > 0 ? RigJacobian(-mg.lazyProduct(q_of[static_cast<size_t>(c)])) : RigJacobian::Zero();
    }
    for (const auto& [camera, sys] : fr.systematic) {
      d[static_cast<size_t>(camera)] += fr.a_inv * sys.topRows(3);
    }
    for (int c = 0; c < cameras; ++c) {
      const RigVector* var = variances[static_cast<size_t>(c)];
      if (var == nullptr) continue;
      // Sum over the deviations of var D D^T, by source (SourceOf: extrinsics, intrinsics,
      // time are consecutive columns).
      const RigJacobian& dc = d[static_cast<size_t>(c)];
      const RigJacobian scaled = dc * var->asDiagonal();
      b.by_source[static_cast<size_t>(ErrorSource::kExtrinsics)] +=
          scaled.leftCols(kRigFocal) * dc.leftCols(kRigFocal).transpose();
      b.by_source[static_cast<size_t>(ErrorSource::kIntrinsics)] +=
          scaled.middleCols(kRigFocal, kRigClock - kRigFocal) *
          dc.middleCols(kRigFocal, kRigClock - kRigFocal).transpose();
      b.by_source[static_cast<size_t>(ErrorSource::kTime)] +=
          scaled.rightCols(kRigParams - kRigClock) * dc.rightCols(kRigParams - kRigClock).transpose();
    }
    // The nuisances' own deviations from their priors: e_k gains m g Lambda dn.
    for (Eigen::Index i = 0; i < p; ++i) {
      const Vec3 col = mg.col(i) / prior[static_cast<size_t>(i)];
      b.by_source[static_cast<size_t>(prior_source[static_cast<size_t>(i)])] +=
          prior[static_cast<size_t>(i)] * col * col.transpose();
    }
    for (const Mat3& c : b.by_source) b.total += c;
    out[k] = b;
  }
  return out;
}

}  // namespace

std::vector<std::optional<FrameErrorBudget>> ErrorFusion::Solve() const {
  const auto cameras = static_cast<int>(clock_sigma_s_.size());
  // The nuisances: the radius, then each clock of a camera that sees the throw; their priors.
  std::vector<int> clock_of(static_cast<size_t>(cameras), -1);
  std::vector<double> prior;            // variances
  std::vector<ErrorSource> prior_source;
  int radius = -1;
  if (radius_sigma_m_ > 0) {
    radius = 0;
    prior.push_back(radius_sigma_m_ * radius_sigma_m_);
    prior_source.push_back(ErrorSource::kObject);
  }
  std::vector<const RigVector*> variances(static_cast<size_t>(cameras), nullptr);
  for (const std::vector<Entry>& frame : frames_) {
    for (const Entry& e : frame) {
      variances[static_cast<size_t>(e.camera)] = &e.view->variances;
      const double sc = clock_sigma_s_[static_cast<size_t>(e.camera)];
      if (sc > 0 && clock_of[static_cast<size_t>(e.camera)] < 0) {
        clock_of[static_cast<size_t>(e.camera)] = static_cast<int>(prior.size());
        prior.push_back(sc * sc);
        prior_source.push_back(ErrorSource::kTime);
      }
    }
  }
  // Radius, clocks and X: within kSmall the fixed-size path (four clocks, or three and R).
  constexpr int kSmall = 8;
  using SmallM = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kSmall, kSmall>;
  using SmallS = Eigen::Matrix<double, Eigen::Dynamic, kRigParams, 0, kSmall, kRigParams>;
  using BigS = Eigen::Matrix<double, Eigen::Dynamic, kRigParams>;
  if (3 + static_cast<int>(prior.size()) <= kSmall) {
    return SolveFusion<SmallM, SmallS>(frames_, cameras, radius, clock_of, prior, prior_source,
                                       variances);
  }
  return SolveFusion<Eigen::MatrixXd, BigS>(frames_, cameras, radius, clock_of, prior,
                                            prior_source, variances);
}

}  // namespace throwcam
