// The error budget of a throw's reconstruction under a real rig's tolerances (rig.h).
//
// Each camera's measurement z = (u, v, r) of frame k, in the believed camera's ideal pixels,
// errs by its pixel noise, a frame's own time-stamp jitter (J v dt, and what a rolling
// shutter's first-order outline leaves of the detector's circle: RowShapeResidualPx) and the
// ball's out-of-roundness (dr/dR dR_view), all random from frame to frame; by the camera's deviation
// from its believed self H d (extrinsics, intrinsics), the same in every frame of a trial; by
// the camera's clock offset, also the same in every frame; and by the ball's true radius. The
// reconstruction weights each measurement by the inverse of its covariance under the random
// and systematic parts, W = C^-1, and estimates the radius and each camera's clock offset
// from the throw's frames (nuisances, each with its tolerance as the prior): the ball's size
// then no longer pulls every depth, and a camera's late exposure is a shift along the flight
// the throw's other cameras see, not an error its weight would have to hide (a weight that
// projected J v out would need J and v exactly: a millimetre's error in the ball's position
// turns the direction enough to let a late camera's shift back in).
//
// With the nuisances n (p of them) and a view's d z / d n = G, frame k's information is
// [A B; B^T C] = sum_i [J G]^T W [J G]; S_k = C - B^T A^-1 B, m_k = A^-1 B, U_k = [-m_k; I].
// A measurement error dz enters through its score s = [J G]^T W dz; the nuisances' error is
//   e_n = g (sum_k U_k^T s_k - Lambda dn),  g = (sum_k S_k + Lambda)^-1,  Lambda = prior^-1,
// and frame k's error e_k = A_k^-1 [I 0] s_k - m_k e_n. Everything is linear in the
// independent sources, so each one's covariance of e_k follows in closed form: the random ones
// frame by frame (and through the nuisances from every frame), the systematic ones per camera
// through all the frames it sees, the nuisances' through their priors. ErrorFusion sums them
// per source: the budget that plans report.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "core/enum_names.h"
#include "core/types.h"
#include "imaging/rig.h"

namespace throwcam {

enum class ErrorSource { kPixelNoise, kExtrinsics, kIntrinsics, kTime, kObject };
constexpr int kErrorSources = 5;
template <>
struct EnumNames<ErrorSource> {
  static constexpr std::array<std::pair<ErrorSource, std::string_view>, kErrorSources> kNames = {
      {{ErrorSource::kPixelNoise, "pixel_noise"},
       {ErrorSource::kExtrinsics, "extrinsics"},
       {ErrorSource::kIntrinsics, "intrinsics"},
       {ErrorSource::kTime, "time"},
       {ErrorSource::kObject, "object"}}};
};
// The source a camera deviation belongs to.
ErrorSource SourceOf(RigParam param);

using Mat4 = Eigen::Matrix4d;
using Vec4d = Eigen::Vector4d;
using Mat34 = Eigen::Matrix<double, 3, 4>;

// A measurement's covariance (ideal pixels) under the budget, by part; the clock offset is not
// in it (the reconstruction estimates it).
struct MeasurementCovariance {
  Mat3 pixel = Mat3::Zero();       // the detector's noise
  Mat3 jitter = Mat3::Zero();      // the frame's time-stamp jitter and rolling-shutter residual
  Mat3 roundness = Mat3::Zero();   // the ball's out-of-roundness
  Mat3 systematic = Mat3::Zero();  // H diag(variances) H^T, the clock's left out
  Mat3 Total() const { return pixel + jitter + roundness + systematic; }
};
// `pixel`: the detector's covariance in ideal pixels.
MeasurementCovariance BudgetCovariance(const MeasurementSensitivity& s, const Mat3& pixel,
                                       const CameraTolerance& tolerance,
                                       const RigVector& variances, double out_of_roundness_m,
                                       const Vec3& velocity_m_s);
// The variances of the deviations that stay systematic errors: all but the clock's.
RigVector SystematicVariances(const RigVector& variances);

// What one camera's measurement of one frame brings to the throw.
struct BudgetedView {
  Eigen::Matrix<double, 3, 5> jacobian = Eigen::Matrix<double, 3, 5>::Zero();  // d z / d (X, R,
                                                                              // its clock)
  Mat3 weight = Mat3::Zero();  // C^-1
  std::array<Mat3, 3> random{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};  // pixel, jitter,
                                                                         // roundness
  RigJacobian systematic = RigJacobian::Zero();  // d z / d deviation
  RigVector variances = RigVector::Zero();       // SystematicVariances
};
BudgetedView MakeBudgetedView(const MeasurementSensitivity& s, const Vec3& velocity_m_s,
                              const MeasurementCovariance& c, const RigVector& variances);

// A frame's predicted error: its covariance (m^2) in all and by source.
struct FrameErrorBudget {
  Mat3 total = Mat3::Zero();
  std::array<Mat3, kErrorSources> by_source{Mat3::Zero(), Mat3::Zero(), Mat3::Zero(), Mat3::Zero(),
                                            Mat3::Zero()};
};

// A camera set's error budget: the expected error of each source's part alone (ErrorSource
// order; over a flight: each frame's E|e| summed over its frames; of the catch point: its
// E|e|), and each source's share of the error's variance (summing to 1 over the sources and,
// for the catch, the launch's own spread: `flight`).
struct ErrorBreakdown {
  std::array<double, kErrorSources> mm{};
  std::array<double, kErrorSources> share{};
  double flight_mm = 0.0;     // the catch only: what the launch distribution leaves unknown
  double flight_share = 0.0;
};
// The breakdown of flights' frames (empty: not reconstructed), `weight` times each flight's sum
// (1 / flights: the mean over them).
void AddToBreakdown(const std::vector<std::optional<FrameErrorBudget>>& frames, double weight,
                    ErrorBreakdown& breakdown, std::array<double, kErrorSources>& variance);
// The shares from the summed variances.
void FinishBreakdown(const std::array<double, kErrorSources>& variance, ErrorBreakdown& breakdown);

// The frames of one throw, fused under the budget (above): the nuisances the radius (where
// radius_sigma_m > 0) and each camera's clock (where its clock_sigma_s > 0, of the cameras
// that see the throw). Views are held by pointer: they must outlive Solve().
class ErrorFusion {
 public:
  ErrorFusion(int frames, double radius_sigma_m, std::vector<double> clock_sigma_s);
  void Add(int frame, int camera, const BudgetedView* view);
  // Per frame: its error's covariance by source; empty where the frame cannot be reconstructed
  // (no camera, or too little information).
  std::vector<std::optional<FrameErrorBudget>> Solve() const;

 private:
  struct Entry {
    int camera;
    const BudgetedView* view;
  };
  std::vector<std::vector<Entry>> frames_;
  double radius_sigma_m_;
  std::vector<double> clock_sigma_s_;
};

}  // namespace throwcam
