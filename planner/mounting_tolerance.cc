#include "planner/mounting_tolerance.h"

#include <Eigen/Geometry>

#include "core/random.h"

namespace throwcam {

Camera Mounted(const Camera& camera, const Vec3& offset_m, const Vec3& angles_rad) {
  Camera out = camera;
  const Vec3 center = camera.pose.Center() + offset_m;
  const Mat3 turn = (Eigen::AngleAxisd(angles_rad.x(), Vec3::UnitX()) *
                     Eigen::AngleAxisd(angles_rad.y(), Vec3::UnitY()) *
                     Eigen::AngleAxisd(angles_rad.z(), Vec3::UnitZ()))
                        .toRotationMatrix();
  // A turn about the camera's own axes: cam' = turn^T cam.
  out.pose.rotation = turn.transpose() * camera.pose.rotation;
  out.pose.translation = -out.pose.rotation * center;
  return out;
}

ToleranceCheck CheckMountingTolerance(const Objective& objective,
                                      const std::vector<Camera>& cameras,
                                      const PoseTolerance& tolerance, std::uint64_t seed,
                                      int joint, size_t fixed) {
  ToleranceCheck out;
  out.nominal = objective.Evaluate(cameras);
  out.worst = out.nominal;
  const double p = tolerance.position_m;
  const double a = DegToRad(tolerance.angle_deg);
  if (p <= 0 && a <= 0) return out;
  const auto consider = [&](const std::vector<Camera>& mounted) {
    const ObjectiveValue v = objective.Evaluate(mounted);
    ++out.mountings;
    if (v.total_mm > out.worst.total_mm) out.worst = v;
  };
  // Each camera alone, to each extreme of each of its six degrees of freedom.
  for (size_t c = fixed; c < cameras.size(); ++c) {
    for (int dof = 0; dof < 6; ++dof) {
      for (double sign : {-1.0, 1.0}) {
        Vec3 offset = Vec3::Zero(), angles = Vec3::Zero();
        if (dof < 3) {
          offset[dof] = sign * p;
        } else {
          angles[dof - 3] = sign * a;
        }
        std::vector<Camera> mounted = cameras;
        mounted[c] = Mounted(cameras[c], offset, angles);
        consider(mounted);
      }
    }
  }
  // Every camera at once, each at a random corner of its tolerance.
  Rng rng(seed, 0x746f6cULL);  // "tol"
  for (int j = 0; j < joint; ++j) {
    std::vector<Camera> mounted = cameras;
    for (size_t c = fixed; c < cameras.size(); ++c) {
      Vec3 offset, angles;
      for (int k = 0; k < 3; ++k) offset[k] = (rng.Bits() & 1) ? p : -p;
      for (int k = 0; k < 3; ++k) angles[k] = (rng.Bits() & 1) ? a : -a;
      mounted[c] = Mounted(cameras[c], offset, angles);
    }
    consider(mounted);
  }
  return out;
}

}  // namespace throwcam
