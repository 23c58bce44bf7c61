#include "imaging/polygon_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace throwcam {
namespace {

// Adds the edge (x0, y0) -> (x1, y1), in cell units of the buffer (cell (i, j) is the square
// [i, i+1) x [j, j+1)), to the rows' accumulators: the cells' signed area contributions.
void AccumulateEdge(double x0, double y0, double x1, double y1, int width, int height,
                    std::vector<double>& acc) {
  if (y0 == y1) return;
  const double dir = y0 < y1 ? 1.0 : -1.0;
  if (y0 > y1) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  const double dxdy = (x1 - x0) / (y1 - y0);
  const int stride = width + 2;
  double x = x0;
  int row0 = static_cast<int>(std::floor(y0));
  if (row0 < 0) {
    x -= y0 * dxdy;
    row0 = 0;
  }
  const int row1 = std::min(height, static_cast<int>(std::ceil(y1)));
  for (int y = row0; y < row1; ++y) {
    double* line = &acc[static_cast<size_t>(y) * stride];
    const double dy = std::min(static_cast<double>(y + 1), y1) - std::max(static_cast<double>(y), y0);
    const double xnext = x + dxdy * dy;
    const double d = dy * dir;
    const double xa = std::min(x, xnext);
    const double xb = std::max(x, xnext);
    const double xa_floor = std::floor(xa);
    const int ia = static_cast<int>(xa_floor);
    const int ib = static_cast<int>(std::ceil(xb));
    if (ib <= ia + 1) {
      // Within one cell: the part right of the edge's mean x.
      const double xmf = 0.5 * (x + xnext) - xa_floor;
      line[ia] += d - d * xmf;
      line[ia + 1] += d * xmf;
    } else {
      const double s = 1.0 / (xb - xa);
      const double fa = xa - xa_floor;
      const double a0 = 0.5 * s * (1.0 - fa) * (1.0 - fa);
      const double fb = xb - std::ceil(xb) + 1.0;
      const double am = 0.5 * s * fb * fb;
      line[ia] += d * a0;
      if (ib == ia + 2) {
        line[ia + 1] += d * (1.0 - a0 - am);
      } else {
        const double a1 = s * (1.5 - fa);
        line[ia + 1] += d * (a1 - a0);
        for (int i = ia + 2; i < ib - 1; ++i) line[i] += d * s;
        const double a2 = a1 + (ib - ia - 3) * s;
        line[ib - 1] += d * (1.0 - a2 - am);
      }
      line[ib] += d * am;
    }
    x = xnext;
  }
}

}  // namespace

cv::Rect PolygonPixelBounds(const std::vector<Vec2>& polygon) {
  if (polygon.empty()) return {};
  double u0 = std::numeric_limits<double>::infinity();
  double v0 = u0;
  double u1 = -u0;
  double v1 = -u0;
  for (const Vec2& p : polygon) {
    u0 = std::min(u0, p.x());
    u1 = std::max(u1, p.x());
    v0 = std::min(v0, p.y());
    v1 = std::max(v1, p.y());
  }
  // Pixel u spans [u - 1/2, u + 1/2).
  const int iu0 = static_cast<int>(std::floor(u0 + 0.5));
  const int iv0 = static_cast<int>(std::floor(v0 + 0.5));
  const int iu1 = static_cast<int>(std::floor(u1 + 0.5));
  const int iv1 = static_cast<int>(std::floor(v1 + 0.5));
  return {iu0, iv0, iu1 - iu0 + 1, iv1 - iv0 + 1};
}

void AddPolygonCoverage(const std::vector<Vec2>& polygon, const cv::Rect& roi, cv::Mat& coverage) {
  if (coverage.empty()) coverage = cv::Mat::zeros(roi.size(), CV_64F);
  THROWCAM_CHECK(coverage.type() == CV_64F && coverage.size() == roi.size(),
                 "the coverage must be CV_64F of the roi's size");
  if (polygon.size() < 3 || roi.area() == 0) return;
  for (const Vec2& p : polygon) {
    THROWCAM_CHECK(std::isfinite(p.x()) && std::isfinite(p.y()), "a polygon's vertex is not finite");
  }
  // The buffer holds every row of the roi and every column the polygon reaches in them, so that
  // each row's accumulators sum to zero past the polygon.
  const cv::Rect bounds = PolygonPixelBounds(polygon);
  const cv::Rect rows = bounds & roi;
  if (rows.height <= 0 || bounds.x >= roi.x + roi.width || bounds.x + bounds.width <= roi.x) return;
  const int x_origin = std::min(bounds.x, roi.x);
  const int width = std::max(bounds.x + bounds.width, roi.x + roi.width) - x_origin;
  const int y_origin = rows.y;
  const int height = rows.height;
  std::vector<double> acc(static_cast<size_t>(height) * (width + 2), 0.0);
  const auto cell_x = [&](double u) { return u - x_origin + 0.5; };
  const auto cell_y = [&](double v) { return v - y_origin + 0.5; };
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    AccumulateEdge(cell_x(a.x()), cell_y(a.y()), cell_x(b.x()), cell_y(b.y()), width, height, acc);
  }
  for (int j = 0; j < height; ++j) {
    const double* line = &acc[static_cast<size_t>(j) * (width + 2)];
    double* out = coverage.ptr<double>(y_origin + j - roi.y);
    double sum = 0.0;
    for (int i = 0; i < width; ++i) {
      sum += line[i];
      const int u = x_origin + i - roi.x;
      if (u < 0 || u >= roi.width) continue;
      out[u] += std::min(1.0, std::abs(sum));
    }
  }
}

}  // namespace throwcam
