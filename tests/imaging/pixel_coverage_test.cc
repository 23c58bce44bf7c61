#include "imaging/pixel_coverage.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/random.h"

namespace throwcam {
namespace {

constexpr int kRows = 32;

// The ellipse |A (p - m)| <= rho as the conic Q = rho^2 - (p - m)^T A^T A (p - m) >= 0 in the
// pixel's offsets p = (a, b).
Mat3 EllipseConic(const Mat2& A, const Vec2& m, double rho) {
  const Mat2 M = A.transpose() * A;
  Mat3 S;
  S.topLeftCorner<2, 2>() = -M;
  S.topRightCorner<2, 1>() = M * m;
  S.bottomLeftCorner<1, 2>() = (M * m).transpose();
  S(2, 2) = rho * rho - m.dot(M * m);
  return S;
}

// Brute force: the share of an n x n grid of points in the pixel inside the ellipse.
double Sampled(const Mat2& A, const Vec2& m, double rho, int n) {
  int inside = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec2 p((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5);
      inside += (A * (p - m)).squaredNorm() <= rho * rho ? 1 : 0;
    }
  }
  return static_cast<double>(inside) / (static_cast<double>(n) * n);
}

TEST(PixelCoverage, ADiscInsideThePixelCoversItsArea) {
  for (double r : {0.1, 0.25, 0.4}) {
    const double c = ConicPixelCoverage(EllipseConic(Mat2::Identity(), Vec2(0.03, -0.02), r), 256);
    EXPECT_NEAR(c, kPi * r * r, 2e-4) << r;
  }
}

TEST(PixelCoverage, AStraightEdgeCutsTheAreaOfTheClosedForm) {
  // A circle of radius 1e4 px is a straight edge across one pixel: the covered share of a unit
  // square below the line b = t a + h is 1/2 + h where the line stays inside the square.
  for (double h : {-0.3, -0.1, 0.0, 0.2, 0.35}) {
    const double big = 1e4;
    const double t = 0.1;
    const Vec2 normal = Vec2(-t, 1.0).normalized();
    // The circle's edge passes through (0, h) with the line's slope; its inside is below.
    const Vec2 m = Vec2(0.0, h) - big * normal;
    const double c = ConicPixelCoverage(EllipseConic(Mat2::Identity(), m, big), kRows);
    EXPECT_NEAR(c, 0.5 + h, 1e-4) << h;
  }
}

TEST(PixelCoverage, MatchesDenseSamplingForRandomEllipses) {
  Rng rng(71, 1);
  double worst = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Mat2 A;
    const double angle = rng.Uniform(0, kPi);
    Mat2 R;
    R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    A = R * Vec2(1.0, rng.Uniform(0.8, 1.3)).asDiagonal() * R.transpose();
    const double rho = rng.Uniform(0.4, 20.0);
    // Centre so that the outline passes near the pixel centre.
    const double phi = rng.Uniform(0, 2 * kPi);
    const Vec2 m = -A.inverse() * (rho + rng.Symmetric(0.6)) * Vec2(std::cos(phi), std::sin(phi));
    const double exact = Sampled(A, m, rho, 2000);
    worst = std::max(worst, std::abs(ConicPixelCoverage(EllipseConic(A, m, rho), kRows) - exact));
  }
  // 32 rows: the quadrature's error, plus 2000 x 2000 sampling's.
  EXPECT_LT(worst, 3e-4);
}

TEST(PixelCoverage, GradientEqualsCentralDifferences) {
  Rng rng(72, 1);
  const Mat2 A = (Mat2() << 1.05, 0.1, 0.1, 0.95).finished();
  for (int trial = 0; trial < 40; ++trial) {
    const double rho = rng.Uniform(2.0, 30.0);
    const double phi = rng.Uniform(0, 2 * kPi);
    const Vec2 m = -A.inverse() * (rho + rng.Symmetric(0.5)) * Vec2(std::cos(phi), std::sin(phi));
    const Vec3 theta(m.x(), m.y(), rho);
    auto conic = [&](const Vec3& t) { return EllipseConic(A, t.head<2>(), t.z()); };
    // dS / dtheta, by hand as the detector builds it.
    const Mat2 M = A.transpose() * A;
    std::array<Mat3, 3> dS;
    for (int k = 0; k < 2; ++k) {
      dS[static_cast<size_t>(k)].setZero();
      dS[static_cast<size_t>(k)].topRightCorner<2, 1>() = M.col(k);
      dS[static_cast<size_t>(k)].bottomLeftCorner<1, 2>() = M.col(k).transpose();
      dS[static_cast<size_t>(k)](2, 2) = -2.0 * m.dot(M.col(k));
    }
    dS[2].setZero();
    dS[2](2, 2) = 2.0 * rho;
    Vec3 gradient;
    const double c = ConicPixelCoverage(conic(theta), kRows, dS, &gradient);
    EXPECT_NEAR(c, ConicPixelCoverage(conic(theta), kRows), 1e-15);
    for (int i = 0; i < 3; ++i) {
      const double h = 1e-6;
      const Vec3 e = Vec3::Unit(i) * h;
      const double numeric = (ConicPixelCoverage(conic(theta + e), kRows) -
                              ConicPixelCoverage(conic(theta - e), kRows)) /
                             (2 * h);
      EXPECT_NEAR(gradient[i], numeric, 1e-5 + 1e-4 * std::abs(numeric)) << trial << " " << i;
    }
  }
}

// The exact parallelogram-disc share. Its frame: the pixel's offsets o land at q + A o, the
// disc at the origin. ConicPixelCoverage's frame: offsets, the ellipse |A (o - m)| <= rho with
// m = -A^-1 q.
Mat3 ConicOfAffine(const Vec2& q, const Mat2& A, double rho) {
  return EllipseConic(A, Vec2(-A.inverse() * q), rho);
}

Mat2 RandomStretch(Rng& rng) {
  const double angle = rng.Uniform(0, kPi);
  Mat2 R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R * Vec2(rng.Uniform(0.7, 1.4), rng.Uniform(0.7, 1.4)).asDiagonal() * R.transpose();
}

TEST(PixelCoverage, TheExactShareHasTheClosedFormsOfWholeEmptyAndInnerDiscs) {
  const Mat2 A = (Mat2() << 1.1, 0.2, -0.1, 0.9).finished();
  EXPECT_NEAR(AffinePixelDiscCoverage(Vec2(0.1, -0.2), A, 5.0), 1.0, 1e-14);
  EXPECT_NEAR(AffinePixelDiscCoverage(Vec2(7.0, 1.0), A, 5.0), 0.0, 1e-14);
  // A disc wholly inside the pixel covers its area over the pixel's.
  EXPECT_NEAR(AffinePixelDiscCoverage(Vec2(0.02, 0.03), A, 0.2), kPi * 0.04 / A.determinant(),
              1e-14);
  // A nearly straight edge through (0, h): 1/2 + h below it, less the circle's sag below the
  // line, the integral of a^2 / 2R over the pixel: 1 / 24R (and O(R^-3)).
  const double big = 1e5;
  for (double h : {-0.3, 0.0, 0.25}) {
    EXPECT_NEAR(AffinePixelDiscCoverage(Vec2(0.0, big - h), Mat2::Identity(), big),
                0.5 + h - 1.0 / (24.0 * big), 1e-9)
        << h;
  }
  // A mirrored pixel (det < 0) is the same set.
  const Mat2 mirror = A * Vec2(-1.0, 1.0).asDiagonal();
  EXPECT_NEAR(AffinePixelDiscCoverage(Vec2(2.9, 0.4), mirror, 3.0),
              AffinePixelDiscCoverage(Vec2(2.9, 0.4), A, 3.0), 1e-14);
}

TEST(PixelCoverage, TheExactShareMatchesTheQuadratureInTheLimitOfManyRows) {
  Rng rng(73, 1);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Mat2 A = RandomStretch(rng);
    const double rho = rng.Uniform(0.3, 40.0);
    const double phi = rng.Uniform(0, 2 * kPi);
    const Vec2 q = (rho + rng.Symmetric(0.9)) * Vec2(std::cos(phi), std::sin(phi));
    const double exact = AffinePixelDiscCoverage(q, A, rho);
    worst = std::max(worst, std::abs(exact - ConicPixelCoverage(ConicOfAffine(q, A, rho), 4096)));
    EXPECT_GE(exact, -1e-12);
    EXPECT_LE(exact, 1.0 + 1e-12);
  }
  // 4096 rows' quadrature error (kinks where the outline leaves the pixel).
  EXPECT_LT(worst, 2e-6);
  EXPECT_NEAR(AffinePixelDiscCoverage(Vec2(0.3, 0.1), Mat2::Identity(), 0.35),
              Sampled(Mat2::Identity(), Vec2(-0.3, -0.1), 0.35, 2000), 2e-6);
}

TEST(PixelCoverage, TheExactSharesGradientEqualsCentralDifferences) {
  Rng rng(74, 1);
  for (int trial = 0; trial < 100; ++trial) {
    const Mat2 A = RandomStretch(rng);
    const double rho = rng.Uniform(0.3, 30.0);
    const double phi = rng.Uniform(0, 2 * kPi);
    const Vec2 q = (rho + rng.Symmetric(0.8)) * Vec2(std::cos(phi), std::sin(phi));
    Vec3 gradient;
    const double c = AffinePixelDiscCoverage(q, A, rho, &gradient);
    EXPECT_EQ(c, AffinePixelDiscCoverage(q, A, rho));
    // Moving the disc by d is moving the pixel by -d.
    auto share = [&](const Vec3& e) {
      return AffinePixelDiscCoverage(q - e.head<2>(), A, rho + e.z());
    };
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = Vec3::Unit(i) * 1e-6;
      const double numeric = (share(e) - share(-e)) / 2e-6;
      EXPECT_NEAR(gradient[i], numeric, 1e-7 + 1e-6 * std::abs(numeric)) << trial << " " << i;
    }
  }
}

}  // namespace
}  // namespace throwcam
