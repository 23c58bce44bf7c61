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

// The paper's on-axis size formula for one camera (Algorithm 3, steps 6-9).
std::optional<Vec3> OnAxisSizeEstimate(const Camera& camera, const Measurement& m, double radius_m);
// Linear triangulation of the centres (DLT, as cv::triangulatePoints), two or more cameras.
std::optional<Vec3> TriangulateCentres(const std::vector<Camera>& cameras,
                                       const std::vector<Measurement>& measurements);

}  // namespace throwcam
