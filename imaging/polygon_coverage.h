// The exact share of each pixel that a polygon covers: what a camera's pixels integrate where a
// part's straight edges cross them. The signed-area accumulation of anti-aliased font
// rasterisers: every edge adds, to the cells of each row it crosses, the part of its height
// that lies left of each cell's right side, with the trapezoid's exact area in the cells it
// passes through; a running sum along the row gives each cell's covered area. O(perimeter +
// area), no quadrature.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/types.h"

namespace throwcam {

// Pixel (u, v) is the unit square centred at (u, v). `coverage` (CV_64F, roi's size) gets, for
// each pixel of `roi`, the share the closed polygon (its vertices in order, either winding; the
// polygon may leave the roi) covers, added to what it holds, or written if it is empty. A
// polygon that crosses itself counts its winding number's magnitude, clamped to 1.
void AddPolygonCoverage(const std::vector<Vec2>& polygon, const cv::Rect& roi, cv::Mat& coverage);

// The smallest pixel rectangle that holds every pixel the polygon touches.
cv::Rect PolygonPixelBounds(const std::vector<Vec2>& polygon);

}  // namespace throwcam
