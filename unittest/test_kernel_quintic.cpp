// Unit tests of the quintic spline kernel (MODEL.md sec. 1) against independent references:
// normalisation by quadrature, the gradient against finite differences of W, compact support
// and the smoothness of the spline pieces at the knots R = 1 and R = 2.

#include "physics/sphdem_kernel_quintic.h"

#include <gtest/gtest.h>

#include <cmath>

using SPHDEM::QuinticKernel;

namespace {

// composite Gauss-Legendre quadrature (5 points) of f over [a,b] in n panels
template <typename F> double gauss5(F f, double a, double b, int n)
{
  static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                              0.9061798459386640};
  static const double wt[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                               0.2369268850561891, 0.2369268850561891};
  double sum = 0.0;
  const double dx = (b - a) / n;
  for (int p = 0; p < n; ++p) {
    const double lo = a + p * dx, mid = lo + 0.5 * dx;
    for (int k = 0; k < 5; ++k) sum += wt[k] * f(mid + 0.5 * dx * x[k]);
  }
  return sum * 0.5 * dx;
}

// integral of a radial function over d-dimensional space, panels aligned with the knots
template <typename F> double radial_integral(F f, int dim, double h)
{
  double sum = 0.0;
  for (int piece = 0; piece < 3; ++piece) {
    sum += gauss5(
        [&](double r) {
          const double shell = dim == 1 ? 2.0 : (dim == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r);
          return shell * f(r);
        },
        piece * h, (piece + 1) * h, 64);
  }
  return sum;
}

// the spline pieces written the way MODEL.md prints them, as the independent reference
double w_reference(double R)
{
  auto p5 = [](double t) {
    return t > 0.0 ? t * t * t * t * t : 0.0;
  };
  return p5(3.0 - R) - 6.0 * p5(2.0 - R) + 15.0 * p5(1.0 - R);
}

}    // namespace

class KernelNormalisation : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(KernelNormalisation, IntegratesToOne)
{
  const int dim = std::get<0>(GetParam());
  const double h = std::get<1>(GetParam());
  QuinticKernel k(h, dim);
  const double integral = radial_integral(
      [&](double r) {
        return k.W(r);
      },
      dim, h);
  EXPECT_NEAR(integral, 1.0, 1e-10) << "dim " << dim << " h " << h;
}

INSTANTIATE_TEST_SUITE_P(AllDims, KernelNormalisation,
                         ::testing::Combine(::testing::Values(1, 2, 3),
                                            ::testing::Values(1.0, 1.3e-3, 0.25)));

TEST(KernelQuintic, ShapeMatchesPrintedPieces)
{
  for (int i = 0; i <= 3100; ++i) {
    const double R = i * 1e-3;
    EXPECT_NEAR(QuinticKernel::w(R), w_reference(R), 1e-11 * 66.0) << "R " << R;
  }
}

TEST(KernelQuintic, GradientMatchesFiniteDifference)
{
  for (int dim = 1; dim <= 3; ++dim) {
    const double h = 2.0e-3;
    QuinticKernel k(h, dim);
    for (int i = 1; i < 300; ++i) {
      const double r = i * 0.01 * h;
      const double eps = 1e-6 * h;
      const double fd = (k.W(r + eps) - k.W(r - eps)) / (2.0 * eps);
      const double analytic = k.dW_over_r(r) * r;
      const double scale = k.wfac * 120.0 / h;    // |dW/dr| is at most of this order
      EXPECT_NEAR(analytic, fd, 1e-7 * scale) << "dim " << dim << " R " << r / h;
    }
  }
}

TEST(KernelQuintic, GradientFiniteAtOrigin)
{
  // (1/R) dw/dR -> w''(0) = 20 (27 - 48 + 15) = -120
  EXPECT_DOUBLE_EQ(QuinticKernel::dw_over_R(0.0), -120.0);
  EXPECT_NEAR(QuinticKernel::dw_over_R(1e-8), -120.0, 1e-12);
}

TEST(KernelQuintic, CompactSupport)
{
  QuinticKernel k(1.5, 2);
  EXPECT_EQ(k.cut, 4.5);
  EXPECT_EQ(QuinticKernel::w(3.0), 0.0);
  EXPECT_EQ(QuinticKernel::dw_over_R(3.0), 0.0);
  EXPECT_EQ(k.W(4.5), 0.0);
  EXPECT_EQ(k.W(10.0), 0.0);
  EXPECT_EQ(k.dW_over_r(4.5), 0.0);
  // positive and decreasing inside the support
  double prev = QuinticKernel::w(0.0);
  for (int i = 1; i < 300; ++i) {
    const double R = i * 0.01;
    const double cur = QuinticKernel::w(R);
    EXPECT_GT(cur, 0.0);
    EXPECT_LT(cur, prev);
    EXPECT_LE(QuinticKernel::dw_over_R(R), 0.0);
    prev = cur;
  }
}

// One-sided derivatives of order 0..4 of each spline piece at a knot, from the piece's
// polynomial: (d/dR)^n (a - R)^5 = (-1)^n 5!/(5-n)! (a - R)^(5-n).
static double piece_derivative(int pieces, double R, int n)
{
  static const double fall[6] = {1.0, 5.0, 20.0, 60.0, 120.0, 120.0};
  const double a[3] = {3.0, 2.0, 1.0}, c[3] = {1.0, -6.0, 15.0};
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p)
    sum += c[p] * ((n % 2) ? -1.0 : 1.0) * fall[n] * std::pow(a[p] - R, 5 - n);
  return sum;
}

TEST(KernelQuintic, SmoothUpToFourthDerivativeAtKnots)
{
  // inner side of knot R = 1 uses 3 pieces, outer side 2; at R = 2 inner 2, outer 1; at R = 3
  // the last piece meets zero.
  for (int n = 0; n <= 4; ++n) {
    EXPECT_NEAR(piece_derivative(3, 1.0, n), piece_derivative(2, 1.0, n), 1e-9) << "R=1 n=" << n;
    EXPECT_NEAR(piece_derivative(2, 2.0, n), piece_derivative(1, 2.0, n), 1e-9) << "R=2 n=" << n;
    EXPECT_NEAR(piece_derivative(1, 3.0, n), 0.0, 1e-9) << "R=3 n=" << n;
  }
  // the fifth derivative jumps (it is a quintic spline, not C5)
  EXPECT_GT(std::fabs(piece_derivative(3, 1.0, 5) - piece_derivative(2, 1.0, 5)), 1.0);

  // and the implemented w is continuous across each knot, as are its finite-difference slopes
  for (double knot : {1.0, 2.0}) {
    const double e = 1e-9;
    EXPECT_NEAR(QuinticKernel::w(knot - e), QuinticKernel::w(knot + e), 1e-6);
    EXPECT_NEAR(QuinticKernel::dw_over_R(knot - e), QuinticKernel::dw_over_R(knot + e), 1e-6);
  }
}
