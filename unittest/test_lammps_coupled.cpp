// LAMMPS-in-the-loop tests of pair sph-dem/coupled (issue 5): momentum of a closed mixed
// SPH + DEM system in a periodic box, in both coupling modes, and its bad-input errors.

#include "lammps_fixture.h"

#include "physics/sphdem_kernel_quintic.h"

#include "atom.h"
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
// fluid (type 1) on a square lattice with a block of DEM disks (type 2) inside, periodic
std::vector<std::string> mixed_box(const std::string &coupling, const std::string &newton)
{
  return {"units si",
          "dimension 2",
          "atom_style hybrid sphere sph",
          "atom_modify map array",
          "newton " + newton,
          "boundary p p p",
          "comm_modify vel yes",
          "neighbor 3e-4 bin",
          "region box block 0 16e-3 0 16e-3 -5e-4 5e-4",
          "create_box 2 box",
          "lattice sq 1e-3 origin 0.5 0.5 0",
          "create_atoms 1 box",
          "region blk block 5e-3 11e-3 5e-3 11e-3 INF INF units box",
          "set region blk type 2",
          "group fluid type 1",
          "group dem type 2",
          "set group all diameter 1e-3",
          "set group fluid mass 1e-3",
          "set group dem density/disc 2700",
          "set group all sph/rho 1000",
          "pair_style hybrid/overlay sph-dem/coupled dem/latticebond",
          "pair_coeff 1 1 sph-dem/coupled 1000 10 1.0 1e-3",
          "pair_coeff 2 2 sph-dem/coupled 1000 10 1.0 1e-3 virtual mass 1e-3",
          "pair_coeff 1 2 sph-dem/coupled " + coupling,
          "pair_coeff 2 2 dem/latticebond 1e6 0.5 zeta 0.3"};
}

void momentum(const std::string &coupling, const std::string &newton)
{
  Lammps L;
  L.cmds(mixed_box(coupling, newton));
  // one integrator for every particle: then the pairwise forces conserve momentum exactly
  L.cmds({"velocity all create 1e18 4928459 dist gaussian mom yes",
          "variable rn atom 1000*(1+1e-3*normal(0,1,77))", "set group fluid sph/rho v_rn",
          "fix int all sph/predcorr check none", "timestep 2e-6",
          "variable px equal mass(all)*vcm(all,x)", "variable py equal mass(all)*vcm(all,y)"});
  L.cmd("run 0 post no");
  const double p0x = L.var("px"), p0y = L.var("py");
  const double pscale = L.eval("mass(all)") * std::sqrt(2.0 * L.eval("ke") / L.eval("mass(all)"));
  ASSERT_GT(pscale, 0.0);
  L.cmd("run 1000 post no");
  EXPECT_NEAR(L.var("px"), p0x, 1e-12 * pscale) << coupling << " newton " << newton;
  EXPECT_NEAR(L.var("py"), p0y, 1e-12 * pscale) << coupling << " newton " << newton;
}
}    // namespace

TEST(Coupled, MomentumSPHType)
{
  momentum("sph", "on");
}
TEST(Coupled, MomentumSPHTypeNewtonOff)
{
  momentum("sph", "off");
}
TEST(Coupled, MomentumDEMType)
{
  momentum("dem 1e6 zeta 0.3", "on");
}
TEST(Coupled, MomentumDEMTypeNewtonOff)
{
  momentum("dem 1e6 zeta 0.3", "off");
}

// gradient_correction mean in sph-dem/coupled: measured over the fluid only (the virtual DEM type
// is not sampled, though the group holds it), so that c of the fluid is 1/m0 of the infinite
// square lattice (the block's virtual particles fill the fluid's support as fluid would: same
// spacing, mass and density), and the virtual type takes no factor of its own
TEST(Coupled, GradientCorrectionSamplesTheFluidOnly)
{
  SPHDEM::QuinticKernel k(1.0, 2);
  double m0 = 0.0;
  for (int a = -10; a <= 10; a++)
    for (int b = -10; b <= 10; b++)
      if (a || b) m0 += -double(a) * double(a) * k.dW_over_r(std::sqrt(double(a * a + b * b)));
  for (const char *newton : {"on", "off"}) {
    Lammps L;
    auto cmds = mixed_box("sph", newton);
    for (auto &c : cmds)
      if (c == "pair_style hybrid/overlay sph-dem/coupled dem/latticebond")
        c = "pair_style hybrid/overlay sph-dem/coupled gradient_correction mean all "
            "dem/latticebond";
    L.cmds(cmds);
    L.cmd("fix int fluid sph/predcorr check none");
    L.cmd("run 0 post no");
    auto *p = L.lmp->force->pair_match("^sph-dem/coupled", 0);
    ASSERT_NE(p, nullptr);
    int dim = -1;
    auto *c = (double *) p->extract("gradient_scale", dim);
    ASSERT_NE(c, nullptr);
    EXPECT_NEAR(c[1], 1.0 / m0, 1e-12) << "newton " << newton;
    EXPECT_EQ(c[2], 0.0) << "the virtual DEM type is not measured";
  }
  // a group of DEM particles only: nothing to measure
  auto cmds = mixed_box("sph", "on");
  for (auto &c : cmds)
    if (c == "pair_style hybrid/overlay sph-dem/coupled dem/latticebond")
      c = "pair_style hybrid/overlay sph-dem/coupled gradient_correction mean dem dem/latticebond";
  cmds.push_back("run 0 post no");
  const std::string err = SPHDEMTest::error_of(cmds);
  EXPECT_NE(err.find("group dem has no SPH particle to measure"), std::string::npos) << err;
}

TEST(Coupled, BadInputGivesClearErrors)
{
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"dem 0", "contact stiffness k must be > 0"},
      {"dem 1e6 zeta -1", "must be >= 0"},
      {"dem 1e6 spring 1", "Unknown pair_coeff sph-dem/coupled keyword"},
      {"dem", "expected 'I J dem k"},
      {"sph -1", "smoothing length h must be > 0"},
      {"sph 1 2", "expected 'I J sph [h]'"},
  };
  for (const auto &c : cases) {
    auto cmds = mixed_box(c.first, "on");
    cmds.push_back("run 0 post no");
    const std::string err = error_of(cmds);
    EXPECT_NE(err.find(c.second), std::string::npos) << c.first << ": got '" << err << "'";
  }
  auto cmds = mixed_box("sph", "on");
  cmds[22] = "pair_coeff 2 2 sph-dem/coupled 1000 10 1.0 1e-3 virtual mass -1";
  EXPECT_NE(error_of(cmds).find("SPH mass must be > 0"), std::string::npos);
}

// boundary adami ... motion linear (the SPHDEM extension for moving solids): fluid and a solid
// disk of boundary particles in one rigid rotation. The mirror about the solid's own linear
// velocity field gives the fluid's neighbours of the disk exactly the rigid field, so the
// fluid next to the disk has no strain rate; Adami's mirror about each particle's own velocity
// (motion particle) gives it a spurious shear of the order of omega. (The fit's regularisation,
// 1e-9 of the trace, biases the linear case by a few 1e-9 omega.)
namespace {
double rotation_strain(const std::string &style, const std::string &motion,
                       const std::string &newton, bool restart = false)
{
  const bool coupled = (style == "coupled");
  const double omega = 10.0, R = 5e-3, dx = 1e-3;
  Lammps L;
  L.cmds({"units si", "dimension 2", coupled ? "atom_style hybrid sphere sph" : "atom_style sph",
          "atom_modify map array", "newton " + newton, "boundary f f p", "comm_modify vel yes",
          "neighbor 3e-4 bin", "region box block -16e-3 16e-3 -16e-3 16e-3 -5e-4 5e-4",
          "create_box 2 box", "lattice sq 1e-3 origin 0.5 0.5 0", "create_atoms 1 box",
          fmt::format("variable in atom x*x+y*y<{}", R * R), "group disk variable in",
          "set group disk type 2", "group fluid type 1", "set group all sph/rho 1000",
          fmt::format("variable vx atom {}*y", -omega),
          fmt::format("variable vy atom {}*x", omega)});
  const std::string bnd = "boundary adami disk motion " + motion;
  if (coupled) {
    L.cmds({"set group all diameter 1e-3", "set group all mass 1e-3",
            "pair_style sph-dem/coupled viscosity full " + bnd, "pair_coeff 1 1 1000 10 1.0 1e-3",
            "pair_coeff 2 2 1000 10 1.0 1e-3 virtual mass 1e-3", "pair_coeff 1 2 sph"});
  } else {
    L.cmds({"mass * 1e-3", "pair_style sph/quintic/viscous viscosity full " + bnd,
            "pair_coeff * * 1000 10 1.0 1e-3"});
  }
  L.cmd("velocity all set v_vx v_vy 0.0");
  if (restart) {
    // the option travels with the pair style's restart settings
    const std::string file = "sphdem_motion_linear_" + style + ".restart";
    L.cmd("write_restart " + file);
    L.cmd("clear");
    L.cmd("read_restart " + file);
    std::remove(file.c_str());
  }
  L.cmd("run 0 post no");
  int ncol = -1;
  auto eps = (double **) L.lmp->force->pair->extract_peratom("strain_rate", ncol);
  EXPECT_NE(eps, nullptr);
  if (!eps) return -1.0;
  double **x = L.atom()->x;
  const int *type = L.atom()->type;
  double worst = 0.0;
  int n = 0;
  for (int i = 0; i < L.atom()->nlocal; i++) {
    const double r = std::sqrt(x[i][0] * x[i][0] + x[i][1] * x[i][1]);
    if (type[i] != 1 || r > R + 3 * dx) continue;    // the fluid within a cutoff of the disk
    for (int c = 0; c < ncol; c++) worst = std::max(worst, std::fabs(eps[i][c]));
    n++;
  }
  EXPECT_GT(n, 60);
  return worst / omega;
}
}    // namespace

TEST(Coupled, AdamiMotionLinearFollowsRigidRotation)
{
  for (const char *style : {"coupled", "sph"})
    for (const char *newton : {"on", "off"}) {
      EXPECT_LT(rotation_strain(style, "linear", newton), 1e-7) << style << " newton " << newton;
      EXPECT_GT(rotation_strain(style, "particle", newton), 1e-2) << style << " newton " << newton;
    }
  EXPECT_LT(rotation_strain("coupled", "linear", "on", true), 1e-7) << "after read_restart";
  EXPECT_GT(rotation_strain("coupled", "particle", "on", true), 1e-2) << "after read_restart";
}

// fix sph/predcorr adapt takes the DEM limit of pair dem/latticebond as well: with bonds so stiff
// that it lies below the fluid's limits (k 1e10: the rule 0.2 sqrt(m/k_ij) (sqrt(1 + z^2) - z),
// m = 2700 pi (0.5 mm)^2 kg/m, k_ij = k 1e-3/2 N/m, zeta 0.3), the adapted step is S times it
// (the rule, or the derived limit with limits derived); with soft bonds the fluid's limit sets it
TEST(Coupled, AdaptiveStepTakesTheDEMLimit)
{
  const double m = 2700.0 * M_PI * 0.25e-6;
  for (const std::string &kw : {std::string(""), std::string(" limits derived")}) {
    for (const double k : {1.0e10, 1.0e6}) {
      Lammps L;
      auto c = mixed_box("sph", "on");
      c[c.size() - 1] = fmt::format("pair_coeff 2 2 dem/latticebond {} 0.5 zeta 0.3", k);
      c[c.size() - 5] = "pair_style hybrid/overlay sph-dem/coupled dem/latticebond" + kw;
      L.cmds(c);
      L.cmds({"fix int fluid sph/predcorr adapt 1 0.5 check none", "fix dem dem nve",
              "timestep 1e-7", "run 2 post no"});
      int dim = 0;
      auto *dem = L.lmp->force->pair_match("dem/latticebond", 1, 0);
      ASSERT_NE(dem, nullptr);
      const double demlim = *(double *) dem->extract("dem_limit", dim);
      const double rule = 0.2 * std::sqrt(m / (k * 0.5e-3)) * (std::sqrt(1.09) - 0.3);
      if (kw.empty()) EXPECT_NEAR(demlim, rule, 1e-12 * rule);
      const double fluid = L.eval("f_int[4]");
      EXPECT_DOUBLE_EQ(L.eval("dt"), 0.5 * std::min(fluid, demlim)) << kw << " k " << k;
      if (k > 1.0e9) {
        EXPECT_LT(demlim, fluid);
      } else {
        EXPECT_GT(demlim, fluid);
      }
    }
  }
}
