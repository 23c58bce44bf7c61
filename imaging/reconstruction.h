// 3-D ball centre from one or more cameras' measurements.
//   fused (default): one weighted least-squares problem on the centre X over every camera's
//     (u, v, r) with weights 1/sigma^2, solved by Gauss-Newton on the exact sphere model
//     (sphere_model.h): triangulation of the centres and the size cue in one. Its Fisher
//     information J^T W J at the solution gives the covariance.
//   paper: the paper's method: one camera, depth from the on-axis formula
//     d = f R / (r pitch) = f_px R / r_px along the optical axis and the detected centre
//     back-projected at that depth; two or more cameras, linear (DLT) triangulation of the
//     centres, without the size cue.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/types.h"
#include "imaging/camera.h"
#include "imaging/measurement.h"
#include "imaging/rig.h"

namespace throwcam {

enum class ReconstructionMethod { kFused, kPaper };
template <>
struct EnumNames<ReconstructionMethod> {
  static constexpr std::array<std::pair<ReconstructionMethod, std::string_view>, 2> kNames = {
      {{ReconstructionMethod::kFused, "fused"}, {ReconstructionMethod::kPaper, "paper"}}};
};

enum class ReconstructionStatus {
  kOk,
  kNoMeasurement,  // no camera saw the ball
  kDegenerate,     // e.g. centres only, from parallel rays
  kNotConverged,
};
const char* ToString(ReconstructionStatus s);

struct Reconstruction {
  ReconstructionStatus status = ReconstructionStatus::kNoMeasurement;
  Vec3 position_m = Vec3::Zero();
  Mat3 covariance_m2 = Mat3::Zero();  // fused only
  int cameras_used = 0;
  int iterations = 0;

  bool ok() const { return status == ReconstructionStatus::kOk; }
};

// Measurements whose `visible` is false are ignored; `camera` indexes `cameras`.
Reconstruction ReconstructFused(const std::vector<Camera>& cameras,
                                const std::vector<Measurement>& measurements, double radius_m);
Reconstruction ReconstructPaper(const std::vector<Camera>& cameras,
                                const std::vector<Measurement>& measurements, double radius_m);
Reconstruction Reconstruct(ReconstructionMethod method, const std::vector<Camera>& cameras,
                           const std::vector<Measurement>& measurements, double radius_m);

// A throw's frames reconstructed together under a real rig's budget (error_budget.h): each
// measurement weighted by its covariance under the budget (pixel noise, the cameras'
// calibration tolerances, the frames' time-stamp jitter and the ball's roundness, at the
// velocity a quadratic through the frames gives) and predicted where the ball was when its
// camera exposed its row (a rolling shutter's row time); the ball's radius and each camera's
// clock offset estimated from all the frames, with the study's radius_m and the trigger's sync
// as priors (one camera's size-only depth then carries the radius tolerance in its
// covariance). Each frame's covariance is its block of the joint problem's inverse. An ideal
// budget reconstructs each frame alone, exactly as ReconstructFused. `t_s`: the frames' times.
struct ThrowReconstruction {
  std::vector<Reconstruction> frames;
  double radius_m = 0.0;        // as estimated (the study's where nothing determines it)
  double radius_sigma_m = 0.0;  // its sigma (0 for an ideal budget)
  std::vector<double> clock_offset_s;  // each camera's, as estimated (0: none estimated)
};
ThrowReconstruction ReconstructThrow(const std::vector<Camera>& cameras, const RigBudget& budget,
                                     const std::vector<std::vector<Measurement>>& frames,
                                     const std::vector<double>& t_s, double radius_m);

// The paper's on-axis size formula for one camera (Algorithm 3, steps 6-9).
std::optional<Vec3> OnAxisSizeEstimate(const Camera& camera, const Measurement& m, double radius_m);
// Linear triangulation of the centres (DLT, as cv::triangulatePoints), two or more cameras.
std::optional<Vec3> TriangulateCentres(const std::vector<Camera>& cameras,
                                       const std::vector<Measurement>& measurements);

}  // namespace throwcam
