// Unit tests of the header-only SPH physics (MODEL.md sec. 1) against independent references:
// the Shepard sum on a lattice, the Tait equation of state, the strain-rate and stress algebra.

#include "physics/sphdem_eos_tait.h"
#include "physics/sphdem_kernel_quintic.h"
#include "physics/sphdem_lanczos.h"
#include "physics/sphdem_predcorr.h"
#include "physics/sphdem_sph_stress.h"
#include "physics/sphdem_viscosity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace SPHDEM;

// Shepard sum  sum_j (m_j/rho_j) W_ij = sum_j dA W_ij  on a lattice at h = dx (MODEL.md, issue 3)
static double shepard_2d(bool triangular, double dx, double h)
{
  QuinticKernel k(h, 2);
  const double dy = triangular ? dx * std::sqrt(3.0) / 2.0 : dx;
  const double area = dx * dy;
  double sum = 0.0;
  for (int iy = -20; iy <= 20; iy++)
    for (int ix = -20; ix <= 20; ix++) {
      const double x = ix * dx + ((triangular && (iy & 1)) ? 0.5 * dx : 0.0);
      const double y = iy * dy;
      sum += area * k.W(std::sqrt(x * x + y * y));
    }
  return sum;
}

TEST(SPHOperators, ShepardSumIsOneOnLattices)
{
  for (double hr : {1.0, 1.2, 1.5}) {
    EXPECT_NEAR(shepard_2d(false, 1e-3, hr * 1e-3), 1.0, 1e-3) << "square h/dx " << hr;
    EXPECT_NEAR(shepard_2d(true, 1e-3, hr * 1e-3), 1.0, 1e-3) << "triangular h/dx " << hr;
  }
  // 3D simple cubic at h = dx
  QuinticKernel k(1.0, 3);
  double sum = 0.0;
  for (int a = -4; a <= 4; a++)
    for (int b = -4; b <= 4; b++)
      for (int c = -4; c <= 4; c++) sum += k.W(std::sqrt(double(a * a + b * b + c * c)));
  EXPECT_NEAR(sum, 1.0, 1e-3);
}

TEST(TaitEOS, MatchesClosedForm)
{
  // KAU13: gamma 7, B = 1.013e5 Pa, rho0 = 1000 -> c0 = sqrt(7 B / rho0) = 26.63 m/s
  const double c0 = std::sqrt(7.0 * 1.013e5 / 1000.0);
  TaitEOS eos(1000.0, c0, 7);
  EXPECT_NEAR(eos.B, 1.013e5, 1e-9 * 1.013e5);
  EXPECT_NEAR(c0, 26.6, 0.05);
  EXPECT_EQ(eos.pressure(1000.0), 0.0);
  for (double r : {900.0, 990.0, 1001.0, 1100.0}) {
    const double ref = 1.013e5 * (std::pow(r / 1000.0, 7.0) - 1.0);
    EXPECT_NEAR(eos.pressure(r), ref, 1e-12 * 1.013e5) << r;
  }
  // other integer exponents go through ipow
  TaitEOS e1(1.0, 1.0, 1), e3(2.0, 3.0, 3);
  EXPECT_NEAR(e1.pressure(1.5), 1.0 * 1.0 / 1.0 * 0.5, 1e-15);
  EXPECT_NEAR(e3.pressure(3.0), 2.0 * 9.0 / 3.0 * (std::pow(1.5, 3.0) - 1.0), 1e-12);
  // dp/drho at rho0 is c0^2
  const double d = 1e-3;
  EXPECT_NEAR((eos.pressure(1000.0 + d) - eos.pressure(1000.0 - d)) / (2 * d), c0 * c0,
              1e-5 * c0 * c0);
  EXPECT_NEAR(eos.soundspeed_sq(1000.0), c0 * c0, 1e-9);
}

TEST(SPHStress, StrainRateAlgebraOfALinearField)
{
  // velocity gradient G[a][b] = dv^b/dx^a; eps = G + G^T - tf delta tr G
  const double G[3][3] = {{0.3, -0.7, 0.2}, {1.1, -0.4, 0.5}, {0.05, 0.6, 0.9}};
  {
    const double G2[4] = {G[0][0], G[0][1], G[1][0], G[1][1]};
    double e[3];
    strain_from_velgrad<2>(e, G2, 2.0 / 3.0);
    const double div = G[0][0] + G[1][1];
    EXPECT_NEAR(e[0], 2 * G[0][0] - 2.0 / 3.0 * div, 1e-15);
    EXPECT_NEAR(e[1], 2 * G[1][1] - 2.0 / 3.0 * div, 1e-15);
    EXPECT_NEAR(e[2], G[0][1] + G[1][0], 1e-15);
  }
  {
    double G3[9], e[6];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) G3[a * 3 + b] = G[a][b];
    strain_from_velgrad<3>(e, G3, 2.0 / 3.0);
    EXPECT_NEAR(e[0] + e[1] + e[2], 0.0, 1e-15);    // deviatoric in 3D
    EXPECT_NEAR(e[3], G[0][1] + G[1][0], 1e-15);
    EXPECT_NEAR(e[4], G[0][2] + G[2][0], 1e-15);
    EXPECT_NEAR(e[5], G[1][2] + G[2][1], 1e-15);
  }
  // the pair term g (x) v_ji
  const double v[3] = {1.0, 2.0, 3.0}, g[3] = {-0.5, 0.25, 2.0};
  double p[9] = {0};
  add_velgrad_pair<3>(p, 2.0, v, g);
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) EXPECT_DOUBLE_EQ(p[a * 3 + b], 2.0 * g[a] * v[b]);
}

// interface onesided: the gradient summed over one side of a plane only (the same-viscosity
// neighbours of a particle at a material interface) and renormalised with the moment matrix
// recovers a linear field exactly, where the plain one-sided sum is off by about half; 2D and 3D
template <int DIM> static void onesided_gradient_case(double offset)
{
  constexpr int NG = DIM * DIM;
  const double dx = 1.0e-3, h = dx;
  QuinticKernel k(h, DIM);
  // the exact gradient A[a][b] = dv^b/dx^a of v = A^T x (any constant part drops out of v_ji)
  const double A3[9] = {0.3, -0.7, 0.2, 1.1, -0.4, 0.5, 0.05, 0.6, 0.9};
  double A[NG];
  for (int a = 0; a < DIM; a++)
    for (int b = 0; b < DIM; b++) A[a * DIM + b] = A3[a * 3 + b];
  // particle i at the origin, shifted by offset dx off the lattice; neighbours with y >= 0 only
  const double xi[3] = {0.0, offset * dx, 0.0};
  double G[NG] = {0.0}, M[NG] = {0.0};
  const double vol = std::pow(dx, DIM);
  const int nz = (DIM == 3) ? 4 : 0;
  for (int iz = -nz; iz <= nz; iz++)
    for (int iy = 0; iy <= 4; iy++)
      for (int ix = -4; ix <= 4; ix++) {
        const double xj[3] = {ix * dx, (iy + 0.5) * dx, iz * dx};
        double xji[3], vji[3] = {0.0, 0.0, 0.0}, g[3];
        double rsq = 0.0;
        for (int d = 0; d < 3; d++) {
          xji[d] = (d < DIM) ? xj[d] - xi[d] : 0.0;
          rsq += xji[d] * xji[d];
        }
        if (rsq >= k.cutsq || rsq == 0.0) continue;
        const double dWr = k.dW_over_r(std::sqrt(rsq));
        for (int d = 0; d < 3; d++) g[d] = -xji[d] * dWr;    // grad_i W_ij = x_ij (1/r) dW/dr
        for (int b = 0; b < DIM; b++)
          for (int a = 0; a < DIM; a++) vji[b] += A[a * DIM + b] * xji[a];
        add_velgrad_pair<DIM>(G, vol, vji, g);
        add_moment_pair<DIM>(M, vol, xji, g);
      }
  // the plain one-sided sum misses about half of the gradient
  EXPECT_GT(std::fabs(G[0] - A[0]), 0.2 * std::fabs(A[0]));
  ASSERT_TRUE(renormalise_velgrad<DIM>(G, M));
  for (int c = 0; c < NG; c++) EXPECT_NEAR(G[c], A[c], 1e-12) << "component " << c;
}

TEST(SPHStress, OnesidedRenormalisedGradientIsExactForLinearFields)
{
  onesided_gradient_case<2>(0.0);
  onesided_gradient_case<2>(0.37);
  onesided_gradient_case<3>(0.0);
  onesided_gradient_case<3>(0.21);
  // a (nearly) singular moment matrix: no renormalisation, G left as it was
  double G[4] = {1.0, 2.0, 3.0, 4.0};
  const double M[4] = {1.0, 0.0, 0.0, 1.0e-6};
  EXPECT_FALSE(renormalise_velgrad<2>(G, M));
  EXPECT_DOUBLE_EQ(G[3], 4.0);
}

TEST(SPHStress, StabiliserResidualVanishesForLinearFields)
{
  // v(x) = v0 + G^T x: the residual v_ij - (G_i + G_j)^T x_ij / 2 is zero
  const double G[4] = {0.3, -0.7, 1.1, -0.4};
  const double xi[2] = {0.2, -0.1}, xj[2] = {-0.3, 0.4};
  auto vel = [&](const double *x, double *v) {
    v[0] = 5.0 + G[0] * x[0] + G[2] * x[1];
    v[1] = -1.0 + G[1] * x[0] + G[3] * x[1];
  };
  double vi[2], vj[2];
  vel(xi, vi);
  vel(xj, vj);
  const double vij[3] = {vi[0] - vj[0], vi[1] - vj[1], 0.0};
  const double xij[3] = {xi[0] - xj[0], xi[1] - xj[1], 0.0};
  double res[3];
  velgrad_residual<2>(res, vij, G, G, xij);
  EXPECT_NEAR(res[0], 0.0, 1e-14);    // round-off of O(1) velocities
  EXPECT_NEAR(res[1], 0.0, 1e-14);
  // with no gradient information (the Nyquist mode) the residual is the whole v_ij
  const double Z[4] = {0, 0, 0, 0};
  velgrad_residual<2>(res, vij, Z, Z, xij);
  EXPECT_DOUBLE_EQ(res[0], vij[0]);
  EXPECT_DOUBLE_EQ(res[1], vij[1]);
}

TEST(SPHStress, StressOverRhoSquared)
{
  const double eps[3] = {0.1, -0.1, 0.4};
  double S[3];
  stress_over_rhosq<2>(S, 50.0, 2.0, eps, 10.0);
  EXPECT_DOUBLE_EQ(S[0], (-50.0 + 0.2) / 100.0);
  EXPECT_DOUBLE_EQ(S[1], (-50.0 - 0.2) / 100.0);
  EXPECT_DOUBLE_EQ(S[2], 0.8 / 100.0);
  double t[3];
  const double g[3] = {1.0, 2.0, 0.0};
  sym_dot<2>(t, S, g);
  EXPECT_DOUBLE_EQ(t[0], S[0] * 1.0 + S[2] * 2.0);
  EXPECT_DOUBLE_EQ(t[1], S[2] * 1.0 + S[1] * 2.0);
}

TEST(PredictorCorrector, IsSecondOrderForAHarmonicOscillator)
{
  // x'' = -x from x = 1, v = 0; exact x(t) = cos t. Error at t = 1 must fall ~4x per halving.
  auto run = [](int nsteps) {
    const double dt = 1.0 / nsteps;
    double x = 1.0, v = 0.0, vn = 0.0, aprev = -x;
    for (int n = 0; n < nsteps; n++) {
      PredictorCorrector::predict_position(x, v, dt);
      PredictorCorrector::predict(v, vn, aprev, dt);
      const double a = -x;    // force at the predicted state
      PredictorCorrector::correct_position(x, v, vn, dt);
      PredictorCorrector::correct(v, vn, a, dt);
      aprev = a;
    }
    return std::fabs(x - std::cos(1.0));
  };
  const double e1 = run(100), e2 = run(200), e3 = run(400);
  const double order = std::log2(e2 / e3);
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.2);
  EXPECT_LT(e1, 1e-4);
}

// fix sph/predcorr adapt changes dt between steps, the stored rates (not rate x dt) unchanged:
// the scheme stays second order when the step jumps by a factor 2 every 20 steps (x'' = -x to
// t = 1, h halved twice). A predictor that rescaled its stored increment at a jump would be
// first order here (orders 1.08, 0.97 measured).
TEST(PredictorCorrector, StaysSecondOrderWhenTheStepChanges)
{
  auto run = [](double h) {
    double x = 1.0, v = 0.0, vn = 0.0, aprev = -x, t = 0.0;
    while (t < 1.0) {
      const double dt = std::min(h * ((int) std::floor(t / (20.0 * h)) % 2 ? 2.0 : 1.0), 1.0 - t);
      PredictorCorrector::predict_position(x, v, dt);
      PredictorCorrector::predict(v, vn, aprev, dt);
      const double a = -x;
      PredictorCorrector::correct_position(x, v, vn, dt);
      PredictorCorrector::correct(v, vn, a, dt);
      aprev = a;
      t += dt;
    }
    return std::fabs(x - std::cos(1.0)) + std::fabs(v + std::sin(1.0));
  };
  const double e1 = run(0.005), e2 = run(0.0025), e3 = run(0.00125);    // orders 2.03, 2.00
  EXPECT_GT(std::log2(e1 / e2), 1.8);
  EXPECT_GT(std::log2(e2 / e3), 1.8);
  EXPECT_LT(std::log2(e2 / e3), 2.2);
}

TEST(TimestepLimits, Formulas)
{
  // MODEL.md sec. 5: at c0 = 26.6 m/s the CFL step is 9.4e-3 h
  EXPECT_NEAR(TimestepLimits::cfl(1.0, 26.6, 0.0), 9.4e-3, 1e-4);
  // viscous limit 0.125 h^2 rho/mu: h = 1 mm, mu = 500 Pa s, rho = 1000 -> 2.5e-7 s
  EXPECT_NEAR(TimestepLimits::viscous(1e-3, 500.0 / 1000.0), 2.5e-7, 1e-12);
  EXPECT_NEAR(TimestepLimits::viscous(1e-3, 3000.0 / 1000.0), 4.1667e-8, 1e-11);
  EXPECT_GE(TimestepLimits::viscous(1e-3, 0.0), TimestepLimits::NONE);
  EXPECT_NEAR(TimestepLimits::force(1.0, 16.0), 0.0625, 1e-15);
  EXPECT_NEAR(TimestepLimits::dem(4.0, 1.0), 0.4, 1e-15);
}

// The decay limit dt <= 1/lambda of the single-evaluation predictor-corrector on y' = -lambda y
// (physics/sphdem_predcorr.h): the scheme's own steps, run long, stay bounded just below it and
// grow just above it; and velocity Verlet's, 2/lambda
TEST(TimestepLimits, DecayLimitIsTheSchemesEdge)
{
  const double lambda = 250.0;
  EXPECT_DOUBLE_EQ(TimestepLimits::decay(lambda), 1.0 / lambda);
  EXPECT_GE(TimestepLimits::decay(0.0), TimestepLimits::NONE);
  auto amplitude = [&](double dt) {
    double y = 1.0, yn = 0.0, rprev = -lambda * y;
    for (int n = 0; n < 20000; n++) {
      PredictorCorrector::predict(y, yn, rprev, dt);
      const double r = -lambda * y;    // rate at the predicted state
      PredictorCorrector::correct(y, yn, r, dt);
      rprev = r;
    }
    return std::fabs(y);
  };
  EXPECT_LT(amplitude(0.995 * TimestepLimits::decay(lambda)), 1.0);
  EXPECT_GT(amplitude(1.005 * TimestepLimits::decay(lambda)), 1.0);
  // velocity Verlet as fix nve runs it, the force taken at the half-kick velocity: edge
  // DECAY_VERLET / lambda
  auto verlet = [&](double dt) {
    double v = 1.0, a = -lambda * v;
    for (int n = 0; n < 20000; n++) {
      v += 0.5 * dt * a;
      a = -lambda * v;
      v += 0.5 * dt * a;
    }
    return std::fabs(v);
  };
  const double edge = TimestepLimits::DECAY_VERLET / lambda;
  EXPECT_LT(verlet(0.995 * edge), 1.0);
  EXPECT_GT(verlet(1.005 * edge), 1.0);
}

// the largest eigenvalue of a tridiagonal matrix: the 1D Dirichlet Laplacian tridiag(-1, 2, -1)
// of size n has eigenvalues 2 - 2 cos(j pi / (n + 1)), j = 1 .. n
TEST(LanczosTridiagonal, LargestEigenvalueOfTheLaplacian)
{
  for (int n : {1, 2, 7, 40}) {
    LanczosTridiagonal T;
    T.alpha.assign(n, 2.0);
    T.beta.assign(n - 1, -1.0);
    const double pi = std::acos(-1.0);
    EXPECT_NEAR(T.largest(), 2.0 - 2.0 * std::cos(n * pi / (n + 1)), 1e-12) << n;
    EXPECT_EQ(T.count_above(2.0 - 2.0 * std::cos((n - 0.5) * pi / (n + 1))), 1) << n;
    EXPECT_EQ(T.count_above(0.0), n) << n;
  }
  LanczosTridiagonal empty;
  EXPECT_EQ(empty.largest(), 0.0);
}

// the strain-rate invariant eII = sqrt(D':D'/2) from the code's eps = 2 D' (Voigt), against the
// tensor written out: pure shear gives |e|, simple shear |g|/2, in 2D plane strain and in 3D;
// a compressive 2D field keeps its out-of-plane deviatoric part
TEST(ViscosityLaw, StrainRateInvariantOfKnownFields)
{
  const double e = 0.7, g = -1.9, tf = 2.0 / 3.0;
  auto eps2 = [&](double gxx, double gxy, double gyx, double gyy, double *eps) {
    const double G[4] = {gxx, gxy, gyx, gyy};    // G[a][b] = dv^b/dx^a
    strain_from_velgrad<2>(eps, G, tf);
  };
  double eps[6];
  eps2(e, 0.0, 0.0, -e, eps);
  EXPECT_NEAR(std::sqrt(strain_rate_invariant_sq<2>(eps)), e, 1e-15);
  eps2(0.0, 0.0, g, 0.0, eps);    // v_x = g y: dv^x/dy = G[1][0]
  EXPECT_NEAR(std::sqrt(strain_rate_invariant_sq<2>(eps)), std::fabs(g) / 2.0, 1e-15);
  // uniform compression v = -c (x, y), plane strain: D' = -c diag(1/3, 1/3, -2/3)
  const double c = 0.4;
  eps2(-c, 0.0, 0.0, -c, eps);
  const double ref = std::sqrt(0.5 * c * c * (1.0 / 9 + 1.0 / 9 + 4.0 / 9));
  EXPECT_NEAR(std::sqrt(strain_rate_invariant_sq<2>(eps)), ref, 1e-15);
  // 3D: simple shear in xz and axisymmetric extension (e, -e/2, -e/2): eII = e sqrt(3)/2
  double G3[9] = {0, 0, 0, 0, 0, 0, g, 0, 0};    // v_x = g z
  strain_from_velgrad<3>(eps, G3, tf);
  EXPECT_NEAR(std::sqrt(strain_rate_invariant_sq<3>(eps)), std::fabs(g) / 2.0, 1e-15);
  double A3[9] = {e, 0, 0, 0, -e / 2, 0, 0, 0, -e / 2};
  strain_from_velgrad<3>(eps, A3, tf);
  EXPECT_NEAR(std::sqrt(strain_rate_invariant_sq<3>(eps)), e * std::sqrt(3.0) / 2.0, 1e-15);
}

// the law: Newtonian returns mu, n = 1 returns K, the bounds at rest and at high rate, and the
// tangent of tau(e) = mu(e) e along e is n mu (finite differences), which tangent_factor bounds
TEST(ViscosityLaw, PowerLawValuesBoundsAndTangent)
{
  ViscosityLaw newt;
  newt.set_newtonian(3.5);
  EXPECT_EQ(newt.mu(0.0), 3.5);
  EXPECT_EQ(newt.mu(1e6), 3.5);
  EXPECT_EQ(newt.tangent_factor(), 1.0);
  ViscosityLaw one;
  one.set_power(3.5, 1.0, 1.0, 10.0);
  EXPECT_EQ(one.mu(0.0), 3.5);
  EXPECT_EQ(one.mu(0.37), 3.5);
  for (double n : {0.3, 0.5, 3.0, 5.0}) {
    ViscosityLaw law;
    law.set_power(2.0, n, 1e-3, 1e3);
    EXPECT_EQ(law.mu(0.0), n < 1.0 ? 1e3 : 1e-3) << n;
    EXPECT_EQ(law.mu(1e30), n < 1.0 ? 1e-3 : 1e3) << n;
    const double e = 0.8;
    EXPECT_NEAR(law.mu(e * e), 2.0 * std::pow(e, n - 1.0), 1e-14) << n;
    const double de = 1e-6 * e;
    const double dtau =
        ((e + de) * law.mu((e + de) * (e + de)) - (e - de) * law.mu((e - de) * (e - de))) /
        (2.0 * de);
    EXPECT_NEAR(dtau / law.mu(e * e), n, 1e-8) << n;
    EXPECT_EQ(law.tangent_factor(), std::max(1.0, n)) << n;
  }
}

// Herschel-Bulkley (yield tau_y m on a power law): tau_II = 2 mu e = 2 K e^n + tau_y (1 - exp(-m e))
// written out, its finite limit K + tau_y m / 2 at rest (n = 1, Bingham), and a tangent along e
// that stays within max(1, n) mu_eff (the factor the time-step limits use)
TEST(ViscosityLaw, YieldStressRegularised)
{
  const double K = 0.5, tauy = 3.0, m = 40.0;
  for (double n : {0.5, 1.0, 2.0}) {
    ViscosityLaw law;
    law.set_power(K, n, 0.0, 1e9);
    law.set_yield(tauy, m);
    for (double e : {1e-3, 0.05, 0.7, 9.0}) {
      const double tau = 2.0 * K * std::pow(e, n) + tauy * (1.0 - std::exp(-m * e));
      EXPECT_NEAR(2.0 * law.mu(e * e) * e / tau, 1.0, 1e-12) << "n " << n << " e " << e;
      const double de = 1e-6 * e;
      const double dtau =
          ((e + de) * law.mu((e + de) * (e + de)) - (e - de) * law.mu((e - de) * (e - de))) /
          (2.0 * de);
      EXPECT_LE(dtau, law.tangent_factor() * law.mu(e * e) * (1.0 + 1e-6)) << n << " " << e;
    }
  }
  ViscosityLaw bingham;
  bingham.set_power(K, 1.0, 0.0, 1e9);
  bingham.set_yield(tauy, m);
  EXPECT_NEAR(bingham.mu(0.0), K + 0.5 * tauy * m, 1e-12);
  EXPECT_NEAR(bingham.mu(1e-30), K + 0.5 * tauy * m, 1e-9);
  ViscosityLaw a, b;
  a.set_power(K, 1.0, 0.0, 1.0);
  b = a;
  b.set_yield(tauy, m);
  EXPECT_NE(a, b) << "the yield stress makes another material";
}
