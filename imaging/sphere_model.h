// The measurement function of the whole project: h(X) = (u, v, r), the centre and equivalent
// radius sqrt(a b) of the image of a sphere of radius R centred at X, in ideal (undistorted)
// pixels, with its analytic Jacobian. In the camera frame, C = R_cw X + t,
// s = C_z^2 - R^2, k = |C|^2 - R^2, the outline ellipse (normalised coordinates) has
//   centre    (C_x, C_y) C_z / s
//   semi-axes a = R sqrt(k) / s (radial), b = R / sqrt(s)
// so sqrt(a b) = R k^(1/4) s^(-3/4). Pixels: u = f_x x + c_x, v = f_y y + c_y,
// r = sqrt(f_x f_y) sqrt(a b) (an affine map keeps centres and scales areas by f_x f_y).
// The same function and Jacobian serve reconstruction (Gauss-Newton) and the analytic error
// model (Fisher information J^T W J).
#pragma once

#include <optional>

#include "core/types.h"
#include "imaging/camera.h"
#include "imaging/measurement.h"

namespace throwcam {

struct SphereObservation {
  Vec2 center_px = Vec2::Zero();  // ideal pixels
  double radius_px = 0.0;
};

// Empty when the sphere is not wholly in front of the camera (C_z <= R). `jacobian`, when
// given, receives d(u, v, r) / d(X in world); `d_radius`, d(u, v, r) / dR.
std::optional<SphereObservation> PredictSphere(const Camera& camera, const Vec3& center_in_world,
                                               double radius_m, Mat3* jacobian = nullptr,
                                               Vec3* d_radius = nullptr);

// A measurement in the camera's distorted pixels, moved to ideal pixels: the centre is
// undistorted and the radius divided by the local linear scale of the distortion,
// sqrt(det dD/dx). Sigmas are scaled alike. Identity for a lens without distortion.
Measurement ToIdealPixels(const Camera& camera, const Measurement& m);
// The inverse, for the analytic sensor: an ideal observation as the distorted sensor sees it.
Measurement FromIdealPixels(const Camera& camera, const Measurement& ideal);

// The weight (inverse covariance) of an ideal-pixel measurement's residual (u, v, r). The
// detector's centre noise is the same along both axes of the camera's own pixels; the lens
// maps it to ideal pixels unevenly: a fisheye 70 degrees off its axis magnifies the radial
// direction 3 times more than the tangential one. So the centre's 2 x 2 block is
// J^T J / sigma^2, J = d(pixel) / d(ideal pixel) and sigma the camera's own, and not the
// isotropic 1 / sigma_ideal^2 (the identity for a lens without distortion).
Mat3 MeasurementWeight(const Camera& camera, const Measurement& ideal);

// The angle (degrees) of a point off the camera's optical axis; of the ray through a pixel.
double OffAxisDeg(const Camera& camera, const Vec3& point_in_world);
double OffAxisDegOfPixel(const Intrinsics& intrinsics, const Vec2& pixel);

}  // namespace throwcam
