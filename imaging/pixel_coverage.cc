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

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// A stretch of the mapped pixel's boundary, wholly inside or wholly outside the disc.
struct Piece {
  Vec2 from;
  Vec2 to;
  bool inside;
};

// Splits the edge p -> r where it crosses the circle |w| = rho.
void SplitEdge(const Vec2& p, const Vec2& r, double rho, std::array<Piece, 12>& pieces, size_t& n) {
  const Vec2 d = r - p;
  const double a = d.squaredNorm();
  const double b = p.dot(d);
  const double c = p.squaredNorm() - rho * rho;
  // The edge p + t d meets the circle where a t^2 + 2 b t + c = 0.
  std::array<double, 4> t = {0.0, 0.0, 0.0, 1.0};
  size_t k = 1;
  const double disc = b * b - a * c;
  if (disc > 0.0 && a > 0.0) {
    const double root = std::sqrt(disc);
    for (const double ti : {(-b - root) / a, (-b + root) / a}) {
      if (ti > 0.0 && ti < 1.0) t[k++] = ti;
    }
  }
  t[k++] = 1.0;
  for (size_t i = 0; i + 1 < k; ++i) {
    const bool inside = (p + 0.5 * (t[i] + t[i + 1]) * d).squaredNorm() <= rho * rho;
    pieces[n++] = {p + t[i] * d, p + t[i + 1] * d, inside};
  }
}

// The sector of the disc between the directions of x and y (signed, less than half a turn):
// its area, and into `arc` the integral of the circle's normals over it and its length.
double Sector(const Vec2& x, const Vec2& y, double rho, Vec3* arc) {
  const double angle = std::atan2(Cross(x, y), x.dot(y));
  if (arc != nullptr) {
    const Vec2 u = x / x.norm();
    const Vec2 v = y / y.norm();
    // Integral of (cos phi, sin phi) rho dphi from u to v.
    arc->x() += rho * (v.y() - u.y());
    arc->y() += rho * (u.x() - v.x());
    arc->z() += rho * angle;
  }
  return 0.5 * rho * rho * angle;
}

}  // namespace

double AffinePixelDiscCoverage(const Vec2& q, const Mat2& A, double rho, Vec3* gradient) {
  const double det = A.determinant();
  const std::array<Vec2, 4> corner = {q + A * Vec2(-0.5, -0.5), q + A * Vec2(0.5, -0.5),
                                      q + A * Vec2(0.5, 0.5), q + A * Vec2(-0.5, 0.5)};
  std::array<Piece, 12> pieces;
  size_t n = 0;
  // The disc's centre inside the mapped pixel: every edge turns the same way about it.
  int turns = 0;
  for (size_t i = 0; i < 4; ++i) {
    const Vec2& p = corner[i];
    const Vec2& r = corner[(i + 1) % 4];
    SplitEdge(p, r, rho, pieces, n);
    turns += Cross(p, r) > 0.0 ? 1 : -1;
  }
  const bool centre_inside = std::abs(turns) == 4;
  Vec3 arc = Vec3::Zero();
  Vec3* arc_out = gradient != nullptr ? &arc : nullptr;
  // The area inside the disc is the signed sum, over the boundary's pieces, of the triangle
  // (disc centre, piece) inside the disc: the triangle itself for a piece inside, the sector
  // it spans for a piece outside.
  double area = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (pieces[i].inside) area += 0.5 * Cross(pieces[i].from, pieces[i].to);
  }
  if (centre_inside) {
    // A small disc: the pixel surrounds its centre and a run of pieces outside may span more
    // than half a turn, so each piece's sector is taken alone.
    for (size_t i = 0; i < n; ++i) {
      if (!pieces[i].inside) area += Sector(pieces[i].from, pieces[i].to, rho, arc_out);
    }
  } else {
    // The pixel subtends less than half a turn: the sectors of consecutive pieces outside add
    // up to the sector between the run's ends. A run through the first corner is one run.
    size_t first = 0;
    while (first < n && !pieces[first].inside) ++first;
    if (first == n) {
      area += Sector(pieces[0].from, pieces[n - 1].to, rho, arc_out);  // all outside: 0
    } else {
      // Walk from the first inside piece around to it again.
      for (size_t k = 0; k < n;) {
        const size_t i = (first + k) % n;
        if (pieces[i].inside) {
          ++k;
          continue;
        }
        const Vec2 from = pieces[i].from;
        size_t j = i;
        while (k < n && !pieces[(first + k) % n].inside) {
          j = (first + k) % n;
          ++k;
        }
        area += Sector(from, pieces[j].to, rho, arc_out);
      }
    }
  }
  // Corners in the other turning sense (det < 0) give the area and arc with the other sign.
  if (gradient != nullptr) *gradient = arc / det;
  return area / det;
}

double ConicPixelCoverage(const Mat3& S, int rows) {
  return RowsAlongTheEdge(S) ? RowCoverage<false>(Swapped(S), rows, nullptr, nullptr)
                             : RowCoverage<false>(S, rows, nullptr, nullptr);
}

double ConicPixelCoverage(const Mat3& S, int rows, const std::array<Mat3, 3>& dS, Vec3* gradient) {
  if (!RowsAlongTheEdge(S)) return RowCoverage<true>(S, rows, &dS, gradient);
  std::array<Mat3, 3> swapped;
  for (size_t i = 0; i < 3; ++i) swapped[i] = Swapped(dS[i]);
  return RowCoverage<true>(Swapped(S), rows, &swapped, gradient);
}

}  // namespace throwcam
