#include "imaging/pixel_coverage.h"

#include <algorithm>
#include <cmath>

namespace throwcam {
namespace {

// Swaps the pixel's two axes in a conic: (a, b) -> (b, a).
Mat3 Swapped(const Mat3& S) {
  Mat3 P;
  P << 0, 1, 0, 1, 0, 0, 0, 0, 1;
  return P * S * P;
}

// Rows run along a. They must cross the edge, not run along it: a row parallel to the edge
// is wholly in or out, which would quantise the coverage to 1 / rows. With the edge at 45
// degrees or more to the rows, the chord length changes no faster than the row moves. Q's
// gradient at the pixel centre, 2 (S(0, 2), S(1, 2)), is the edge's normal: when it is
// nearer to b than to a, the axes are swapped.
bool RowsAlongTheEdge(const Mat3& S) { return std::abs(S(1, 2)) > std::abs(S(0, 2)); }

template <bool kGradient>
double RowCoverage(const Mat3& S, int rows, const std::array<Mat3, 3>* dS, Vec3* gradient) {
  const double alpha = S(0, 0);
  if constexpr (kGradient) gradient->setZero();
  if (!(alpha < 0.0)) return 0.0;
  double covered = 0.0;
  for (int row = 0; row < rows; ++row) {
    const double b = (row + 0.5) / rows - 0.5;
    // Q(a) = alpha a^2 + beta a + gamma along the row.
    const double beta = 2.0 * (S(0, 1) * b + S(0, 2));
    const double gamma = S(1, 1) * b * b + 2.0 * S(1, 2) * b + S(2, 2);
    const double disc = beta * beta - 4.0 * alpha * gamma;
    if (disc <= 0.0) continue;
    const double root = std::sqrt(disc);
    const double a1 = (-beta + root) / (2.0 * alpha);  // alpha < 0: a1 < a2
    const double a2 = (-beta - root) / (2.0 * alpha);
    const double lo = std::max(a1, -0.5);
    const double hi = std::min(a2, 0.5);
    if (hi <= lo) continue;
    covered += hi - lo;
    if constexpr (kGradient) {
      // A chord end a_e inside the pixel moves by da_e = -dQ / (dQ/da); dQ/da = +-root there.
      for (int end = 0; end < 2; ++end) {
        const bool inside = end == 0 ? a1 > -0.5 : a2 < 0.5;
        if (!inside) continue;
        const double a = end == 0 ? a1 : a2;
        const double slope = end == 0 ? root : -root;  // dQ/da at a1 (rising) and a2 (falling)
        const Vec3 p(a, b, 1.0);
        for (int i = 0; i < 3; ++i) {
          const double da = -p.dot((*dS)[static_cast<size_t>(i)] * p) / slope;
          (*gradient)[i] += end == 0 ? -da : da;
        }
      }
    }
  }
  if constexpr (kGradient) *gradient /= rows;
  return covered / rows;
}

}  // namespace

double ConicPixelCoverage(const Mat3& S, int rows) {
  return RowsAlongTheEdge(S) ? RowCoverage<false>(Swapped(S), rows, nullptr, nullptr)
                             : RowCoverage<false>(S, rows, nullptr, nullptr);
}

double ConicPixelCoverage(const Mat3& S, int rows, const std::array<Mat3, 3>& dS,
                          Vec3* gradient) {
  if (!RowsAlongTheEdge(S)) return RowCoverage<true>(S, rows, &dS, gradient);
  std::array<Mat3, 3> swapped;
  for (size_t i = 0; i < 3; ++i) swapped[i] = Swapped(dS[i]);
  return RowCoverage<true>(Swapped(S), rows, &swapped, gradient);
}

}  // namespace throwcam
