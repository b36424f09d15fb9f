// LAMMPS-in-the-loop tests of pair sph/quintic/viscous and fix sph/predcorr (issue 3):
// SPH operators on a lattice against the analytic strain rate, conservation laws, newton
// on/off invariance, and clear errors for bad input.

#include "lammps_fixture.h"

#include "physics/sphdem_kernel_quintic.h"

#include "atom.h"
#include "domain.h"
#include "force.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using SPHDEMTest::error_of;
using SPHDEMTest::Lammps;

namespace {

// a 2D square lattice of SPH particles, spacing dx = 1 mm, rho0 = 1000, h = hfac dx
std::vector<std::string> lattice_2d(int n, const std::string &bound, double hfac = 1.0,
                                    const std::string &pairstyle = "sph/quintic/viscous",
                                    double mu = 1.0)
{
  const double dx = 1.0e-3;
  return {"units si",
          "dimension 2",
          "atom_style sph",
          "boundary " + bound,
          "comm_modify vel yes",
          "neighbor 3.0e-4 bin",
          fmt::format("region box block 0 {} 0 {} -5e-4 5e-4", n * dx, n * dx),
          "create_box 1 box",
          fmt::format("lattice sq {} origin 0.5 0.5 0", dx),
          "create_atoms 1 box",
          fmt::format("mass 1 {}", 1000.0 * dx * dx),
          "set group all sph/rho 1000.0",
          "pair_style " + pairstyle,
          fmt::format("pair_coeff 1 1 1000.0 10.0 {} {}", mu, hfac * dx)};
}

// lattice moment m0 = sum_j dA (x_j - x_i)_x (grad_i W_ij)_x on the infinite square lattice:
// the SPH gradient of a linear field is m0 times the exact one (m0 -> 1 in the continuum)
double lattice_moment(double hfac)
{
  SPHDEM::QuinticKernel k(hfac, 2);
  double m0 = 0.0;
  for (int a = -10; a <= 10; a++)
    for (int b = -10; b <= 10; b++) {
      const double r = std::sqrt(double(a * a + b * b));
      if (r == 0.0) continue;
      // x_ji = (a, b), grad_i W = x_ij dW/r = -(a, b) dW/r
      m0 += -double(a) * double(a) * k.dW_over_r(r);
    }
  return m0;
}

}    // namespace

TEST(SPHPair, LinearVelocityGivesExactStrainRate)
{
  const double G[2][2] = {{0.7, -1.3}, {0.4, -0.2}};    // G[a][b] = dv^b/dx^a, 1/s
  for (double hfac : {1.0, 1.3}) {
    Lammps L;
    L.cmds(lattice_2d(24, "f f p", hfac));
    L.cmd(fmt::format("variable vx atom {}*x+{}*y+0.01", G[0][0], G[1][0]));
    L.cmd(fmt::format("variable vy atom {}*x+{}*y-0.02", G[0][1], G[1][1]));
    L.cmd("velocity all set v_vx v_vy 0.0");
    L.cmd("run 0 post no");
    int ncol = -1;
    auto eps = (double **) L.lmp->force->pair->extract_peratom("strain_rate", ncol);
    ASSERT_NE(eps, nullptr);
    ASSERT_EQ(ncol, 3);

    const double m0 = lattice_moment(hfac);
    EXPECT_NEAR(m0, 1.0, 1e-3) << "lattice moment at h/dx " << hfac;
    const double tf = 2.0 / 3.0, div = G[0][0] + G[1][1];
    // exact on the lattice (round-off), and within the moment error of the continuum tensor
    const double ref[3] = {m0 * (2 * G[0][0] - tf * div), m0 * (2 * G[1][1] - tf * div),
                           m0 * (G[0][1] + G[1][0])};
    const double cont[3] = {2 * G[0][0] - tf * div, 2 * G[1][1] - tf * div, G[0][1] + G[1][0]};
    int checked = 0;
    double **x = L.atom()->x;
    const double margin = 3.0 * hfac * 1e-3 + 1e-6, hi = 24e-3 - margin;
    for (int i = 0; i < L.atom()->nlocal; i++) {
      if (x[i][0] < margin || x[i][0] > hi || x[i][1] < margin || x[i][1] > hi) continue;
      for (int c = 0; c < 3; c++) {
        EXPECT_NEAR(eps[i][c], ref[c], 1e-10) << "atom " << i << " comp " << c;
        EXPECT_NEAR(eps[i][c], cont[c], 2e-3 * 2.0) << "atom " << i << " comp " << c;
      }
      checked++;
    }
    EXPECT_GT(checked, 100);
  }
}

// gradient_correction mean (SPHDEM extension, sphdem_kernel_quintic.h GradientMoment): measured
// over interior particles of a square lattice, c is 1 / m0 of the infinite lattice, and the
// strain rate of a linear velocity field is then the continuum tensor itself (the paper's
// kernel gives m0 times it, 8e-4 off at h = dx: the test above)
TEST(SPHPair, GradientCorrectionMakesTheLatticeGradientExact)
{
  const double G[2][2] = {{0.7, -1.3}, {0.4, -0.2}};
  for (double hfac : {1.0, 1.3}) {
    for (const char *newton : {"on", "off"}) {
      Lammps L;
      auto cmds =
          lattice_2d(24, "f f p", hfac, "sph/quintic/viscous gradient_correction mean inner");
      cmds.insert(cmds.begin() + 2, std::string("newton ") + newton);
      L.cmds(cmds);
      // the particles with full support (3 h from every edge)
      const double margin = 3.0 * hfac * 1e-3 + 1e-6, hi = 24e-3 - margin;
      L.cmd(
          fmt::format("region inner block {} {} {} {} INF INF units box", margin, hi, margin, hi));
      L.cmd("group inner region inner");
      L.cmd(fmt::format("variable vx atom {}*x+{}*y+0.01", G[0][0], G[1][0]));
      L.cmd(fmt::format("variable vy atom {}*x+{}*y-0.02", G[0][1], G[1][1]));
      L.cmd("velocity all set v_vx v_vy 0.0");
      L.cmd("run 0 post no");
      int dim = -1;
      auto *c = (double *) L.lmp->force->pair->extract("gradient_scale", dim);
      ASSERT_NE(c, nullptr);
      EXPECT_EQ(dim, 1);
      const double m0 = lattice_moment(hfac);
      EXPECT_NEAR(c[1], 1.0 / m0, 1e-12) << "h/dx " << hfac << " newton " << newton;
      EXPECT_GT(std::fabs(m0 - 1.0), 1e-4) << "the lattice moment is not 1 at h/dx " << hfac;

      int ncol = -1;
      auto eps = (double **) L.lmp->force->pair->extract_peratom("strain_rate", ncol);
      ASSERT_NE(eps, nullptr);
      const double tf = 2.0 / 3.0, div = G[0][0] + G[1][1];
      const double cont[3] = {2 * G[0][0] - tf * div, 2 * G[1][1] - tf * div, G[0][1] + G[1][0]};
      int checked = 0;
      double **x = L.atom()->x;
      for (int i = 0; i < L.atom()->nlocal; i++) {
        if (x[i][0] < margin || x[i][0] > hi || x[i][1] < margin || x[i][1] > hi) continue;
        for (int k = 0; k < 3; k++) EXPECT_NEAR(eps[i][k], cont[k], 1e-10) << "atom " << i;
        checked++;
      }
      EXPECT_GT(checked, 100);
    }
  }
  // bad input
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"gradient_correction sharp", "gradient_correction sharp: use none or mean group-ID"},
      {"gradient_correction mean", "gradient_correction mean group-ID"},
      {"gradient_correction mean nogroup", "gradient_correction mean: group nogroup does not"},
      {"gradient_correction mean empty", "group empty has no SPH particle to measure"}};
  for (const auto &b : bad) {
    auto cmds = lattice_2d(4, "p p p", 1.0, "sph/quintic/viscous " + b.first);
    cmds.push_back("group empty empty");
    cmds.push_back("run 0 post no");
    const std::string err = error_of(cmds);
    EXPECT_NE(err.find(b.second), std::string::npos) << b.first << ": got '" << err << "'";
  }
}

TEST(SPHPair, UniformStateHasNoRatesAndNoForces)
{
  Lammps L;
  L.cmds(lattice_2d(16, "p p p"));
  L.cmd("velocity all set 0.3 -0.1 0.0");
  L.cmd("run 0 post no");
  double **f = L.atom()->f;
  const double *drho = L.atom()->drho;
  // scale: one neighbour's pressure force at p = B ~ rho0 c0^2/7 is ~ m^2 B/rho^2 / h
  const double fscale = 1.0 * 1.0 * (1000.0 * 100.0 / 7.0) / 1e6 / 1e-3;
  for (int i = 0; i < L.atom()->nlocal; i++) {
    EXPECT_NEAR(drho[i], 0.0, 1e-10);
    EXPECT_NEAR(f[i][0], 0.0, 1e-12 * fscale);
    EXPECT_NEAR(f[i][1], 0.0, 1e-12 * fscale);
  }
}

// total momentum of a periodic box with random velocities and density noise
static void momentum_check(const std::string &visc, const std::string &newton,
                           const std::string &extra = "")
{
  Lammps L;
  auto cmds = lattice_2d(16, "p p p", 1.0, "sph/quintic/viscous viscosity " + visc + extra);
  cmds.insert(cmds.begin() + 2, "newton " + newton);
  L.cmds(cmds);
  L.cmd("velocity all create 1.0e20 4928459 dist gaussian mom yes");    // ~ 0.05 m/s
  L.cmd("variable rnoise atom 1000.0*(1.0+1.0e-3*normal(0.0,1.0,1234))");
  L.cmd("set group all sph/rho v_rnoise");
  L.cmd("fix int all sph/predcorr check none");
  L.cmd("timestep 2.0e-5");
  L.cmd("variable px equal mass(all)*vcm(all,x)");
  L.cmd("variable py equal mass(all)*vcm(all,y)");
  L.cmd("variable vrms equal sqrt(2*ke(all)/mass(all))");
  L.cmd("run 0 post no");
  const double p0x = L.var("px"), p0y = L.var("py");
  const double pscale = L.eval("mass(all)") * L.var("vrms");
  L.cmd("run 1000 post no");
  EXPECT_NEAR(L.var("px"), p0x, 1e-12 * pscale) << visc << " newton " << newton;
  EXPECT_NEAR(L.var("py"), p0y, 1e-12 * pscale) << visc << " newton " << newton;
  EXPECT_GT(L.var("vrms"), 0.0);
}

TEST(SPHPair, MomentumConservedFull)
{
  momentum_check("full", "on");
}
TEST(SPHPair, MomentumConservedFullNewtonOff)
{
  momentum_check("full", "off");
}
TEST(SPHPair, MomentumConservedMorris)
{
  momentum_check("morris", "on");
}
// one scale per type pair keeps the pair forces antisymmetric
TEST(SPHPair, MomentumConservedWithGradientCorrection)
{
  momentum_check("full", "on", " gradient_correction mean all");
  momentum_check("full", "off", " gradient_correction mean all");
  momentum_check("morris", "on", " gradient_correction mean all");
}

TEST(SPHPair, MassIsConstantAndRestStaysAtRest)
{
  Lammps L;
  L.cmds(lattice_2d(16, "p p p"));
  L.cmd("fix int all sph/predcorr");
  L.cmd("timestep 2.0e-5");
  const double m0 = L.eval("mass(all)");
  EXPECT_NEAR(m0, 16 * 16 * 1.0e-3, 1e-15);
  L.cmd("run 200 post no");
  EXPECT_EQ(L.eval("mass(all)"), m0);    // exactly constant
  EXPECT_LT(L.eval("ke(all)"), 1e-30);
}

// the same deck with newton on and off gives the same trajectory (to round-off)
TEST(SPHPair, NewtonOnOffAgree)
{
  std::vector<double> xs[2];
  int k = 0;
  for (const char *newton : {"on", "off"}) {
    Lammps L;
    auto cmds = lattice_2d(12, "p p p");
    cmds.insert(cmds.begin() + 2, std::string("newton ") + newton);
    L.cmds(cmds);
    L.cmd("velocity all create 1.0e20 87287 dist gaussian mom yes");
    L.cmd("fix int all sph/predcorr check none");
    L.cmd("timestep 2.0e-5");
    L.cmd("run 100 post no");
    const auto *tag = L.atom()->tag;
    xs[k].assign(2 * L.atom()->natoms, 0.0);
    for (int i = 0; i < L.atom()->nlocal; i++) {
      xs[k][2 * (tag[i] - 1)] = L.atom()->x[i][0];
      xs[k][2 * (tag[i] - 1) + 1] = L.atom()->rho[i];
    }
    k++;
  }
  for (size_t i = 0; i < xs[0].size(); i++)
    EXPECT_NEAR(xs[0][i], xs[1][i], 1e-10 * std::fabs(xs[0][i]) + 1e-18) << i;
}

// density_diffusion delta (delta-SPH, Molteni & Colagrossi 2009): at rest, a sinusoidal density
// gets the rate delta h c0 d^2rho/dx^2 (the continuum limit of the pair term; kh = 0.16 here, so
// the discrete sum is within a few percent of it), and no rate without the keyword
TEST(SPHPair, DensityDiffusionIsALaplacianAtRest)
{
  const int n = 40;
  const double dx = 1.0e-3, rho0 = 1000.0, c0 = 10.0, a = 1.0e-3, delta = 0.1;
  const double k = 2.0 * M_PI / (n * dx);
  for (double d : {0.0, delta}) {
    Lammps L;
    L.cmds(lattice_2d(n, "p p p", 1.0, fmt::format("sph/quintic/viscous density_diffusion {}", d),
                      1.0));
    L.cmd(fmt::format("variable r atom {}*(1+{}*sin({}*x))", rho0, a, k));
    L.cmd("set group all sph/rho v_r");
    L.cmd("run 0 post no");
    auto *atom = L.atom();
    double worst = 0.0;
    for (int i = 0; i < atom->nlocal; i++) {
      const double expect = -d * dx * c0 * k * k * a * rho0 * std::sin(k * atom->x[i][0]);
      const double scale = delta * dx * c0 * k * k * a * rho0;
      worst = std::max(worst, std::fabs(atom->drho[i] - expect) / scale);
    }
    if (d == 0.0)
      EXPECT_LT(worst, 1e-12) << "no diffusion without the keyword";
    else
      EXPECT_LT(worst, 0.03) << "delta h c0 rho'' against the discrete sum";
  }
}

struct BadInput {
  const char *what;
  std::vector<std::string> extra;
  const char *expect;
};

TEST(SPHPair, BadInputGivesClearErrors)
{
  const std::vector<BadInput> cases = {
      {"h zero", {"pair_coeff 1 1 1000 10 1 0.0"}, "smoothing length h must be > 0"},
      {"h negative", {"pair_coeff 1 1 1000 10 1 -1e-3"}, "smoothing length h must be > 0"},
      {"rho0 negative", {"pair_coeff 1 1 -1000 10 1 1e-3"}, "rho0 must be > 0"},
      {"c0 zero", {"pair_coeff 1 1 1000 0 1 1e-3"}, "c0 must be > 0"},
      {"mu negative", {"pair_coeff 1 1 1000 10 -1 1e-3"}, "viscosity mu must be >= 0"},
      {"gamma bad", {"pair_coeff 1 1 1000 10 1 1e-3 gamma 0"}, "gamma must be an integer"},
      {"gamma keyword", {"pair_coeff 1 1 1000 10 1 1e-3 gama 7"}, "Unknown pair_coeff"},
      {"arg count", {"pair_coeff 1 1 1000 10"}, "Incorrect args for pair_coeff"},
      {"non numeric", {"pair_coeff 1 1 1000 abc 1 1e-3"}, "Expected floating point"},
      {"keyword", {"pair_style sph/quintic/viscous viscosity fast"}, "viscosity form fast"},
      {"trace", {"pair_style sph/quintic/viscous trace 2"}, "trace must be in [0,1]"},
      {"unknown kw", {"pair_style sph/quintic/viscous foo"}, "Unknown pair_style"},
      {"interface form",
       {"pair_style sph/quintic/viscous interface sharp"},
       "interface form sharp"},
      {"diffusion negative",
       {"pair_style sph/quintic/viscous density_diffusion -0.1"},
       "density_diffusion delta must be >= 0"},
      {"interface morris",
       {"pair_style sph/quintic/viscous viscosity morris interface onesided",
        "pair_coeff 1 1 1000 10 1 1e-3"},
       "interface onesided needs viscosity full"},
      // issue 17: an h far larger than the periodic box (the run hung in the ghost set-up)
      {"h huge", {"pair_coeff 1 1 1000 10 1 1e3"}, "is longer than the periodic box edge 0.004"},
      {"h above box/3",
       {"pair_coeff 1 1 1000 10 1 1.4e-3"},
       "kernel support 0.0042 of type pair 1 1"},
      // issue 17: a density of 0 or below ran with a viscous limit of 0 and a warning
      {"rho zero",
       {"pair_coeff 1 1 1000 10 1 1e-3", "set group all sph/rho 0", "fix int all sph/predcorr"},
       "16 SPH particles of group all have a density rho <= 0 (atom 1: rho = 0)"},
      {"rho negative",
       {"pair_coeff 1 1 1000 10 1 1e-3", "set atom 5 sph/rho -2", "fix int all sph/predcorr"},
       "1 SPH particles of group all have a density rho <= 0 (atom 5: rho = -2)"},
  };
  for (const auto &c : cases) {
    auto cmds = lattice_2d(4, "p p p");
    cmds.pop_back();
    if (c.extra[0].rfind("pair_style", 0) == 0) cmds.pop_back();
    for (const auto &e : c.extra) cmds.push_back(e);
    cmds.push_back("run 0 post no");
    const std::string err = error_of(cmds);
    EXPECT_NE(err.find(c.expect), std::string::npos) << c.what << ": got '" << err << "'";
  }

  // missing ghost velocities
  {
    auto cmds = lattice_2d(4, "p p p");
    cmds.erase(cmds.begin() + 4);    // comm_modify vel yes
    cmds.push_back("run 0 post no");
    EXPECT_NE(error_of(cmds).find("comm_modify vel yes"), std::string::npos);
  }
  // wrong atom style
  {
    auto cmds = lattice_2d(4, "p p p");
    cmds[2] = "atom_style atomic";
    cmds[11] = "print skip";
    cmds.push_back("run 0 post no");
    EXPECT_NE(error_of(cmds).find("atom_style sph"), std::string::npos);
  }
  // a type with no material
  {
    auto cmds = lattice_2d(4, "p p p");
    cmds[7] = "create_box 2 box";
    cmds[10] = "mass * 1e-3";
    cmds.push_back("run 0 post no");
    std::string err = error_of(cmds);
    EXPECT_NE(err.find("All pair coeffs are not set"), std::string::npos) << err;
    cmds.insert(cmds.end() - 1, "pair_coeff 2 2 1e-3");    // h only: still no material
    err = error_of(cmds);
    EXPECT_NE(err.find("type 2 has no material"), std::string::npos) << err;
  }
  // fix without the pair style
  {
    auto cmds = lattice_2d(4, "p p p");
    cmds[12] = "pair_style zero 1e-3";
    cmds[13] = "pair_coeff * *";
    cmds.push_back("fix int all sph/predcorr");
    cmds.push_back("run 0 post no");
    EXPECT_NE(error_of(cmds).find("needs pair_style sph/quintic/viscous"), std::string::npos);
  }
}

TEST(SPHPredCorr, WarnsAboveTheTimestepLimit)
{
  // viscous limit 0.125 h^2 rho/mu = 0.125 * 1e-6 * 1000 / 10 = 1.25e-5 s, below the CFL
  // limit 0.25 h / c0 = 2.5e-5 s
  for (double dt : {1.0e-5, 1.5e-5}) {
    Lammps L;
    L.cmds(lattice_2d(8, "p p p", 1.0, "sph/quintic/viscous", 10.0));
    L.cmd("fix int all sph/predcorr check error");
    L.cmd(fmt::format("timestep {}", dt));
    std::string err;
    try {
      L.cmd("run 0 post no");
    } catch (LAMMPS_NS::LAMMPSException &e) {
      err = e.what();
    }
    if (dt < 1.25e-5) {
      EXPECT_EQ(err, "");
      EXPECT_NEAR(L.eval("f_int[2]"), 1.25e-5, 1e-15);
      EXPECT_NEAR(L.eval("f_int[1]"), 2.5e-5, 1e-15);
    } else {
      EXPECT_NE(err.find("exceeds the stability limit"), std::string::npos) << err;
    }
  }
}

// The largest decay rate of the viscous operator on a periodic n x n square lattice (spacing
// 1 mm, h = hfac dx, kinematic viscosity nu): the operator is circulant, so its eigenvalues are
// its Fourier symbol at the box's wave vectors (doc/Howto_stability.rst sec. 6), summed here
// over the lattice offsets, apart from the code's passes. With F = (1/r) dW/dr, V = dx^2 and
// g(k) = sum_j V F r_j sin(k.r_j): Morris nu 2 sum_j V |F| (1 - cos k.r_j); full tensor with
// trace factor tf and stabiliser beta the larger of nu |g|^2 - beta S and nu (2 - tf) |g|^2 -
// beta S, S = sum_j 2 nu V F [(1 - cos k.r_j) + sin(k.r_j) (g.r_j)] (both of its eigenvalues).
double lattice_viscous_rate(int n, double hfac, double nu, bool morris, double tf, double beta)
{
  const double dx = 1.0e-3, V = dx * dx;
  const SPHDEM::QuinticKernel kern(hfac * dx, 2);
  struct Off {
    double x, y, F;
  };
  std::vector<Off> offs;
  const int m = (int) std::ceil(3.0 * hfac) + 1;
  for (int a = -m; a <= m; a++)
    for (int b = -m; b <= m; b++) {
      const double r = dx * std::sqrt(double(a * a + b * b));
      if (r > 0.0 && r < 3.0 * hfac * dx) offs.push_back({a * dx, b * dx, kern.dW_over_r(r)});
    }
  double best = 0.0;
  const double L = n * dx, twopi = 2.0 * std::acos(-1.0);
  for (int p = 0; p < n; p++)
    for (int q = 0; q < n; q++) {
      const double kx = twopi * p / L, ky = twopi * q / L;
      double lm = 0.0, gx = 0.0, gy = 0.0;
      for (const auto &o : offs) {
        const double kr = kx * o.x + ky * o.y;
        lm += 2.0 * V * std::fabs(o.F) * (1.0 - std::cos(kr));
        gx += V * o.F * o.x * std::sin(kr);
        gy += V * o.F * o.y * std::sin(kr);
      }
      if (morris) {
        best = std::max(best, nu * lm);
        continue;
      }
      double S = 0.0;
      for (const auto &o : offs) {
        const double kr = kx * o.x + ky * o.y;
        S += 2.0 * nu * V * o.F * ((1.0 - std::cos(kr)) + std::sin(kr) * (gx * o.x + gy * o.y));
      }
      const double g2 = gx * gx + gy * gy;
      best = std::max(best, std::max(nu * g2 - beta * S, nu * (2.0 - tf) * g2 - beta * S));
    }
  return best;
}

// limits derived: the viscous limit from Lanczos on the code's own operator is 1/lambda_max of
// the lattice spectrum (Morris and full tensor, two smoothing lengths), is printed and checked,
// and leaves the state and the setup's forces and virial as they were
TEST(SPHPredCorr, DerivedViscousLimitIsTheLatticeSpectrum)
{
  struct Case {
    const char *visc;
    double hfac;
    bool morris;
  };
  const double mu = 10.0, nu = mu / 1000.0;
  for (const Case &c : {Case{"morris", 1.0, true}, Case{"full", 1.0, false},
                        Case{"morris", 1.5, true}, Case{"full", 1.3, false}}) {
    const double lambda = lattice_viscous_rate(12, c.hfac, nu, c.morris, 2.0 / 3.0, 1.0);
    Lammps L;
    L.cmds(lattice_2d(12, "p p p", c.hfac, std::string("sph/quintic/viscous viscosity ") + c.visc,
                      mu));
    L.cmd("fix int all sph/predcorr limits derived lanczos 200");
    L.cmd("timestep 1e-6");
    L.cmd("run 0 post no");
    const double rule = 0.125 * std::pow(c.hfac * 1e-3, 2) / nu;
    EXPECT_NEAR(L.eval("f_int[2]"), rule, 1e-12 * rule);
    EXPECT_NEAR(L.eval("f_int[10]") * lambda, 1.0, 1e-6) << c.visc << " h/dx " << c.hfac;
    EXPECT_GT(L.eval("f_int[10]"), 1.5 * rule);    // the rule of thumb is about half of it
  }
  // the check uses the derived limit (below CFL 2.5e-5 s at mu = 20): above it is an error,
  // between the rule of thumb and it is not
  const double derived = 1.0 / lattice_viscous_rate(8, 1.0, 2.0 * nu, false, 2.0 / 3.0, 1.0);
  for (double f : {0.98, 1.02}) {
    auto cmds = lattice_2d(8, "p p p", 1.0, "sph/quintic/viscous", 2.0 * mu);
    cmds.push_back("fix int all sph/predcorr limits derived check error");
    cmds.push_back(fmt::format("timestep {}", f * derived));
    cmds.push_back("run 0 post no");
    const std::string err = error_of(cmds);
    if (f < 1.0)
      EXPECT_EQ(err, "");
    else
      EXPECT_NE(err.find("viscous " + fmt::format("{:.4g}", derived) + " derived"),
                std::string::npos)
          << err;
  }
  // nothing of the state changes: a moving, compressed fluid, newton off and on
  for (const char *newton : {"off", "on"}) {
    std::vector<std::vector<double>> out[2];
    double press[2] = {0.0, 0.0};
    for (int derive = 0; derive < 2; derive++) {
      Lammps L;
      auto cmds = lattice_2d(10, "p p p", 1.0, "sph/quintic/viscous", mu);
      cmds.insert(cmds.begin() + 2, std::string("newton ") + newton);
      L.cmds(cmds);
      L.cmd("velocity all create 1.0e20 4928459 dist gaussian mom yes");
      L.cmd("variable rnoise atom 1000.0*(1.0+1.0e-3*normal(0.0,1.0,1234))");
      L.cmd("set group all sph/rho v_rnoise");
      L.cmd(std::string("fix int all sph/predcorr check none limits ") +
            (derive ? "derived" : "rule"));
      L.cmd("compute p all pressure NULL virial");
      L.cmd("thermo_style custom step c_p");
      L.cmd("timestep 1e-6");
      L.cmd("run 0 post no");
      press[derive] = L.eval("c_p");
      for (int i = 0; i < L.atom()->nlocal; i++)
        out[derive].push_back({L.atom()->x[i][0], L.atom()->v[i][0], L.atom()->v[i][1],
                               L.atom()->f[i][0], L.atom()->f[i][1], L.atom()->rho[i],
                               L.atom()->drho[i]});
      if (derive) EXPECT_GT(L.eval("f_int[10]"), 0.0);
    }
    EXPECT_EQ(out[0], out[1]) << "newton " << newton;
    EXPECT_EQ(press[0], press[1]) << "newton " << newton;
  }
}

// a run split by write_restart/read_restart continues as the unbroken run (issue 3, item 8)
static void restart_check(const std::string &fixargs,
                          const std::string &pairstyle = "sph/quintic/viscous")
{
  const std::string file = "sphdem_test_restart.bin";
  auto setup = [&fixargs, &pairstyle](Lammps &L) {
    L.cmds(lattice_2d(12, "p p p", 1.0, pairstyle));
    L.cmd("velocity all create 1.0e20 87287 dist gaussian mom yes");
    L.cmd("fix int all sph/predcorr check none" + fixargs);
    L.cmd("timestep 2.0e-5");
  };
  auto state = [](Lammps &L) {
    std::vector<double> s(5 * L.atom()->natoms, 0.0);
    for (int i = 0; i < L.atom()->nlocal; i++) {
      const int t = L.atom()->tag[i] - 1;
      s[5 * t] = L.atom()->x[i][0];
      s[5 * t + 1] = L.atom()->x[i][1];
      s[5 * t + 2] = L.atom()->v[i][0];
      s[5 * t + 3] = L.atom()->v[i][1];
      s[5 * t + 4] = L.atom()->rho[i];
    }
    return s;
  };
  std::vector<double> whole, split;
  double twhole = 0.0, tsplit = 0.0, dtwhole = 0.0, dtsplit = 0.0;
  {
    Lammps L;
    setup(L);
    L.cmd("run 100 post no");
    whole = state(L);
    twhole = L.eval("time");
    dtwhole = L.eval("dt");
  }
  {
    Lammps L;
    setup(L);
    L.cmd("run 50 post no");
    L.cmd("write_restart " + file);
  }
  {
    Lammps L;
    L.cmd("read_restart " + file);
    L.cmd("comm_modify vel yes");
    L.cmd("neighbor 3.0e-4 bin");
    L.cmd("fix int all sph/predcorr check none" + fixargs);
    L.cmd("run 50 post no");
    split = state(L);
    tsplit = L.eval("time");
    dtsplit = L.eval("dt");
  }
  std::remove(file.c_str());
  ASSERT_EQ(whole.size(), split.size());
  double worst = 0.0;
  for (size_t k = 0; k < whole.size(); k++) {
    const double scale = (k % 5 < 2) ? 1e-3 : ((k % 5 == 4) ? 1000.0 : 0.05);
    double d = whole[k] - split[k];
    if (k % 5 < 2) d -= 12.0e-3 * std::round(d / 12.0e-3);    // the restart remapped into the box
    worst = std::max(worst, std::fabs(d) / scale);
  }
  EXPECT_LT(worst, 1e-12) << "largest scaled difference " << worst << fixargs;
  EXPECT_EQ(twhole, tsplit) << fixargs;
  EXPECT_EQ(dtwhole, dtsplit) << fixargs;
}

TEST(SPHPredCorr, RestartMatchesUnbrokenRun)
{
  restart_check("");
  // the adaptive step: the restart file carries the step, the schedule follows the step number
  restart_check(" adapt 7 0.5");
  // gradient_correction mean: the restart file carries c of the first run's start; measured
  // again at the restart's state it would differ (the particles have moved)
  restart_check("", "sph/quintic/viscous gradient_correction mean all");
}

// adapt N S: every N steps dt becomes S times the smallest limit at the current state, the CFL
// one from the largest speed now (checked against 0.25 h / (c0 + v_max) from the group's speed,
// f_int[9]); time is the sum of the steps taken; dtmax bounds it; bad input is an ERROR
TEST(SPHPredCorr, AdaptiveStepFollowsTheLimitAndKeepsTime)
{
  Lammps L;
  L.cmds(lattice_2d(10, "p p p", 1.0, "sph/quintic/viscous", 1.0e-3));
  L.cmd("velocity all create 1.0e20 4928459 dist gaussian mom yes");    // ~ 1 m/s, 4.6 largest
  L.cmd("fix int all sph/predcorr adapt 5 0.5");
  L.cmd("timestep 1e-6");
  double t = 0.0;
  int changes = 0;
  for (int n = 1; n <= 40; n++) {
    const double dt = L.eval("dt");
    L.cmd("run 1 post no");
    t += dt;
    EXPECT_NEAR(L.eval("time"), t, 1e-12 * t) << "step " << n;
    if (n % 5 == 0) {
      const double cfl = 0.25 * 1e-3 / (10.0 + L.eval("f_int[9]"));
      EXPECT_NEAR(L.eval("f_int[1]"), cfl, 1e-12 * cfl) << "step " << n;
      EXPECT_EQ(L.eval("dt"), 0.5 * std::min(L.eval("f_int[1]"), L.eval("f_int[3]")));
      EXPECT_EQ(L.eval("dt"), L.eval("f_int[5]"));
    } else {
      EXPECT_EQ(L.eval("dt"), dt) << "step " << n;    // only on the steps divisible by N
    }
    if (L.eval("dt") != dt) changes++;
  }
  EXPECT_GE(changes, 4);    // the speeds change, so does the step
  EXPECT_GT(L.eval("f_int[9]"), 0.3);
  L.cmd("unfix int");
  L.cmd("fix int all sph/predcorr adapt 1 0.5 dtmax 1e-6");
  L.cmd("run 1 post no");
  EXPECT_EQ(L.eval("dt"), 1e-6);

  auto cmds = lattice_2d(4, "p p p");
  // rederive M: on a lattice at rest the limit derived again equals the setup's
  {
    Lammps R;
    R.cmds(lattice_2d(8, "p p p", 1.0, "sph/quintic/viscous", 10.0));
    R.cmd("fix int all sph/predcorr limits derived rederive 5");
    R.cmd("timestep 1e-6");
    R.cmd("run 0 post no");
    const double at_setup = R.eval("f_int[10]");
    R.cmd("run 10 post no");
    EXPECT_NEAR(R.eval("f_int[10]"), at_setup, 1e-12 * at_setup);
    EXPECT_GT(at_setup, 0.0);
  }
  for (const char *bad :
       {"adapt 0 0.5", "adapt 5 1.5", "adapt 5 0", "dtmax 1e-6", "adapt 5", "adapt 5 0.5 dtmax -1",
        "move no adapt 5 0.5", "rederive 10", "limits derived rederive -1"}) {
    auto c = cmds;
    c.push_back(std::string("fix int all sph/predcorr ") + bad);
    const std::string err = error_of(c);
    EXPECT_EQ(err.rfind("ERROR", 0), 0U) << bad << " -> " << err;
  }
}

// the optional boundary repulsion against its formula: at rho = rho0 (p = 0), mu = 0 and
// rest, the only force between a fluid and a boundary particle is m_f D [(r0/r)^12 - (r0/r)^4]/r
TEST(SPHPair, BoundaryRepulsionForce)
{
  const double D = 4.0, r0 = 1.0e-3, m = 1.0e-3;
  for (double r : {0.6e-3, 0.9e-3, 0.99e-3, 1.01e-3}) {
    Lammps L;
    L.cmds({"units si", "dimension 2", "atom_style sph", "boundary f f p", "comm_modify vel yes",
            "region box block -5e-3 5e-3 -5e-3 5e-3 -5e-4 5e-4", "create_box 2 box",
            "create_atoms 1 single 0 0 0 units box",
            fmt::format("create_atoms 2 single {} 0 0 units box", r), fmt::format("mass * {}", m),
            "set group all sph/rho 1000.0", "group wall type 2",
            fmt::format("pair_style sph/quintic/viscous repulsion wall {} {}", D, r0),
            "pair_coeff * * 1000.0 10.0 0.0 1.0e-3", "run 0 post no"});
    const double q = r0 / r;
    const double expect = r < r0 ? m * D * (std::pow(q, 12) - std::pow(q, 4)) / r : 0.0;
    double **f = L.atom()->f;
    const int ifl = (L.atom()->type[0] == 1) ? 0 : 1;
    // the fluid particle at the origin is pushed to -x, the wall particle to +x
    EXPECT_NEAR(-f[ifl][0], expect, 1e-12 * std::fabs(expect) + 1e-300) << "r " << r;
    EXPECT_NEAR(f[1 - ifl][0], expect, 1e-12 * std::fabs(expect) + 1e-300) << "r " << r;
    EXPECT_EQ(f[ifl][1], 0.0);
  }
}

// the runtime guard stops an unstable run with the atom, step and quantity, before the state
// turns non-finite; a stable run passes it
TEST(SPHGuard, CatchesAnUnstableRunAndPassesAStableOne)
{
  for (double dt : {2.0e-5, 5.0e-4}) {    // viscous limit 1.25e-4 s
    Lammps L;
    L.cmds(lattice_2d(12, "p p p"));
    // ~0.04 m/s against c0 = 10 m/s: density stays within 1e-3 of rho0 while stable
    L.cmds({"velocity all create 1.0e17 87287 dist gaussian mom yes",
            "fix int all sph/predcorr check none", "fix g all stability/guard 1 density 0.05",
            fmt::format("timestep {}", dt)});
    std::string err;
    try {
      L.cmd("run 2000 post no");
    } catch (LAMMPS_NS::LAMMPSException &e) {
      err = e.what();
    }
    if (dt < 1.25e-4) {
      EXPECT_EQ(err, "");
    } else {
      EXPECT_NE(err.find("Fix stability/guard: atom"), std::string::npos) << err;
      EXPECT_NE(err.find("at step"), std::string::npos) << err;
      // caught while every position, velocity and density is still finite
      bool finite = true;
      for (int i = 0; i < L.atom()->nlocal; i++)
        finite &= std::isfinite(L.atom()->x[i][0]) && std::isfinite(L.atom()->v[i][0]) &&
            std::isfinite(L.atom()->rho[i]);
      EXPECT_TRUE(finite);
    }
  }
  // bad arguments
  auto cmds = lattice_2d(4, "p p p");
  cmds.push_back("fix g all stability/guard 0");
  EXPECT_NE(error_of(cmds).find("N must be >= 1"), std::string::npos);
  cmds.back() = "fix g all stability/guard 1 density -1";
  EXPECT_NE(error_of(cmds).find("density ratio must be > 0"), std::string::npos);
  cmds.back() = "fix g all stability/guard 1 region nothere";
  cmds.push_back("run 0 post no");
  EXPECT_NE(error_of(cmds).find("region nothere does not exist"), std::string::npos);
}

// fix deform remap v adds the box's velocity to an atom that crosses a periodic boundary between
// the predictor and the corrector: the corrector must keep it. A viscous fluid in periodic simple
// shear (fix deform xy erate, remap v) that also translates uniformly across the shear planes
// feels no force (a uniform velocity gradient), so each atom keeps its velocity except for the
// remap: v_x + gdot Ly iy (iy its image count in y) stays the initial v_x. Without the fix's
// correction an atom that crossed came back with the velocity of the side it left (an error of
// gdot Ly)
TEST(SPHPredCorr, DeformRemapVelocityKeptAcrossBoundaries)
{
  const double gdot = 1.0, L = 16e-3, u = 0.01;
  Lammps lmp;
  lmp.cmds({"units si",
            "dimension 2",
            "atom_style sph",
            "atom_modify map array",
            "boundary p p p",
            "comm_modify vel yes",
            "neighbor 3.0e-4 bin",
            fmt::format("region box prism 0 {} 0 {} -5e-4 5e-4 0 0 0", L, L),
            "create_box 1 box",
            "lattice sq 1e-3 origin 0.5 0.5 0",
            "create_atoms 1 box",
            "mass 1 1e-3",
            "set group all sph/rho 1000.0",
            "pair_style sph/quintic/viscous",
            "pair_coeff 1 1 1000.0 10.0 1.0 1e-3",
            fmt::format("variable vx atom {}*(y-{})", gdot, 0.5 * L),
            fmt::format("velocity all set v_vx {} 0.0 units box", u),
            "fix int all sph/predcorr check none",
            fmt::format("fix def all deform 1 xy erate {} remap v", gdot),
            "timestep 5.0e-5"});
  auto *atom = lmp.atom();
  std::vector<double> v0(atom->natoms + 1, 0.0);
  for (int i = 0; i < atom->nlocal; i++) v0[atom->tag[i]] = atom->v[i][0];
  lmp.cmd("run 2000 post no");
  double worst = 0.0, worsty = 0.0;
  int crossed = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int iy = (int) ((atom->image[i] >> IMGBITS) & IMGMASK) - IMGMAX;
    if (iy != 0) crossed++;
    worst = std::max(worst, std::fabs(atom->v[i][0] + gdot * L * iy - v0[atom->tag[i]]));
    worsty = std::max(worsty, std::fabs(atom->v[i][1] - u));
  }
  EXPECT_GT(crossed, 10) << "atoms that crossed a periodic boundary in y";
  EXPECT_LT(worst, 1e-6 * gdot * L) << "largest change of v_x besides the remap";
  EXPECT_LT(worsty, 1e-6 * u);
}
