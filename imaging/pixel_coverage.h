// The share of one pixel inside a conic outline, and its derivatives: what a camera's pixel
// integrates where the ball's edge crosses it. The renderer draws with it; the refined
// detector fits its outline model with it.
#pragma once

#include <array>

#include "core/types.h"

namespace throwcam {

// The pixel is the unit square of local offsets (a, b) in [-1/2, 1/2]^2 about its centre;
// the region is Q(a, b) = [a b 1] S [a b 1]^T >= 0 for a symmetric S with S(0, 0) < 0 and
// S(1, 1) < 0 (an ellipse). Along each of `rows` sub-rows across the edge (along a or b,
// whichever is nearer the edge's normal) the covered part is the exact chord between the
// roots of Q, clipped to the pixel; the rows are summed by the midpoint rule.
double ConicPixelCoverage(const Mat3& S, int rows);

// The same, with the gradient of the coverage with respect to three parameters on which S
// depends through dS[i] = dS / dtheta_i (by implicit differentiation at the chord ends).
double ConicPixelCoverage(const Mat3& S, int rows, const std::array<Mat3, 3>& dS, Vec3* gradient);

}  // namespace throwcam
