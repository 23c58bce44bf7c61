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

// The exact share of a pixel inside the disc |w| <= rho, the pixel mapped affinely onto the
// disc's plane: its point at offsets o in [-1/2, 1/2]^2 lands at w = q + A o (A invertible).
// The mapped pixel is a parallelogram; its area inside the disc is the signed sum, over its
// four edges, of the triangle (disc centre, edge) inside the disc: triangles where the edge is
// inside, circular sectors where it is outside. No quadrature. `gradient`, when given, is
// d share / d (the disc's centre, 2 components in w) and d share / d rho: the arc of the
// circle inside the parallelogram (its normals' integral and its length) over its area.
double AffinePixelDiscCoverage(const Vec2& q, const Mat2& A, double rho, Vec3* gradient = nullptr);

}  // namespace throwcam
