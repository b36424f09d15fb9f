// LAMMPS-in-the-loop tests of the thermo outputs of fix sph/predcorr (issue 9): the fluid mass,
// kinetic energy, largest density error and largest speed of the fix's global vector (f_ID[6]
// to f_ID[9]) against independent computations: the masses the deck sets, compute ke of the
// group, compute reduce over per-atom variables, and a density field with a known largest
// error. The reductions are LAMMPS's own, so the test means the same on any number of ranks
// (ctest runs it on 1 and 2).

#include "lammps_fixture.h"

#include "fix.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using SPHDEMTest::error_of;
using SPHDEMTest::Lammps;

namespace {

constexpr double DX = 1.0e-3;
constexpr int N = 12;    // N x N lattice
constexpr double RHO1 = 1000.0, RHO2 = 2500.0;
constexpr double M1 = RHO1 * DX * DX, M2 = 1.7 * RHO2 * DX * DX, M3 = 3.0e-4;

// a 2D periodic square lattice: type 2 in the columns x < 4 dx, type 3 (not in the fix's group)
// in the rows y > 10 dx, type 1 elsewhere; three per-type masses and two SPH materials
std::vector<std::string> scene()
{
  return {"units si", "dimension 2", "atom_style sph", "atom_modify map array", "boundary p p p",
          "comm_modify vel yes", "neighbor 3.0e-4 bin",
          fmt::format("region box block 0 {} 0 {} -5e-4 5e-4", N * DX, N * DX), "create_box 3 box",
          fmt::format("lattice sq {} origin 0.5 0.5 0", DX), "create_atoms 1 box",
          fmt::format("region r2 block INF {} INF INF INF INF units box", 4 * DX),
          fmt::format("region r3 block INF INF {} INF INF INF units box", 10 * DX),
          "set region r2 type 2", "set region r3 type 3", fmt::format("mass 1 {}", M1),
          fmt::format("mass 2 {}", M2), fmt::format("mass 3 {}", M3), "group fluid type 1 2",
          "group type3 type 3",
          // densities with a known largest error: type 1 at +0.3 %, type 2 at -1 %, one
          // type-1 atom (at 6.5 dx, 5.5 dx) at -2 %; type 3 (not in the group) at +50 %
          fmt::format("set type 1 sph/rho {}", RHO1 * 1.003),
          fmt::format("set type 2 sph/rho {}", RHO2 * 0.99),
          fmt::format("set type 3 sph/rho {}", RHO1 * 1.5),
          fmt::format("region rlow block {} {} {} {} INF INF units box", 6 * DX, 7 * DX, 5 * DX,
                      6 * DX),
          fmt::format("set region rlow sph/rho {}", RHO1 * 0.98),
          // a shear flow plus a vortex-like part, so that no velocity component is trivial
          "variable vx atom 0.3+40.0*y", "variable vy atom -0.1+25.0*x",
          "velocity all set v_vx v_vy 0.0", "pair_style sph/quintic/viscous",
          fmt::format("pair_coeff 1 1 {} 10.0 1.0e-3 {}", RHO1, DX),
          fmt::format("pair_coeff 2 2 {} 10.0 1.0e-3 {}", RHO2, DX),
          fmt::format("pair_coeff 3 3 {} 10.0 1.0e-3 {}", RHO1, DX),
          "fix flow fluid sph/predcorr check none", "fix bnd type3 sph/predcorr move no check none",
          "timestep 1.0e-6"};
}

// the independent computations: compute ke of the group, per-atom variables reduced by LAMMPS
void add_references(Lammps &L)
{
  L.cmds({"compute kef fluid ke", "compute rho fluid sph/rho/atom",
          "variable rho0 atom (type==1)*1000.0+(type==2)*2500.0+(type==3)*1000.0",
          "variable derr atom abs(c_rho/v_rho0-1.0)", "variable speed atom sqrt(vx*vx+vy*vy+vz*vz)",
          "variable kea atom 0.5*mass*(vx*vx+vy*vy+vz*vz)",
          "compute red fluid reduce max v_derr v_speed", "compute sumke fluid reduce sum v_kea"});
}

}    // namespace

TEST(Outputs, FluidStateMatchesIndependentValues)
{
  Lammps L;
  L.cmds(scene());
  add_references(L);
  L.cmd("run 0 post no");

  // the deck's counts: type 2 = 4 columns x 10 rows, type 1 = 8 x 10, type 3 = 2 rows
  ASSERT_EQ(L.eval("count(fluid)"), 120.0);
  ASSERT_EQ(L.eval("count(type3)"), 24.0);
  const double mass = 80 * M1 + 40 * M2;
  EXPECT_NEAR(L.eval("f_flow[6]"), mass, 1e-14 * mass);
  EXPECT_NEAR(L.eval("f_flow[6]"), L.eval("mass(fluid)"), 1e-14 * mass);
  EXPECT_NEAR(L.eval("f_bnd[6]"), 24 * M3, 1e-14 * 24 * M3);

  // kinetic energy: compute ke of the group, and the sum of 1/2 m v^2 over the atoms
  const double ke = L.eval("c_kef");
  ASSERT_GT(ke, 0.0);
  EXPECT_NEAR(L.eval("f_flow[7]"), ke, 1e-13 * ke);
  EXPECT_NEAR(L.eval("f_flow[7]"), L.eval("c_sumke"), 1e-13 * ke);

  // largest density error: the one atom's 2 %, not type 3's 50 %
  EXPECT_NEAR(L.eval("f_flow[8]"), 0.02, 1e-12);
  EXPECT_NEAR(L.eval("f_flow[8]"), L.eval("c_red[1]"), 1e-14);
  EXPECT_NEAR(L.eval("f_bnd[8]"), 0.5, 1e-12);

  // largest speed: at the fluid atom with the largest x and y (x = y = 9.5 dx)
  const double vx = 0.3 + 40.0 * 9.5 * DX, vy = -0.1 + 25.0 * 11.5 * DX;
  EXPECT_NEAR(L.eval("f_flow[9]"), std::sqrt(vx * vx + vy * vy), 1e-13);
  EXPECT_NEAR(L.eval("f_flow[9]"), L.eval("c_red[2]"), 1e-14);

  // the time-step limits keep their places 1-5 (5 = the time step)
  EXPECT_DOUBLE_EQ(L.eval("f_flow[5]"), 1.0e-6);

  // after some steps the state has changed; the outputs follow it, and the mass is conserved
  L.cmd("thermo_style custom step f_flow[6] f_flow[7] f_flow[8] f_flow[9] c_kef c_red[1]");
  L.cmd("thermo 5");
  L.cmd("run 20 post no");
  const double ke2 = L.eval("c_kef");
  EXPECT_NE(ke2, ke);
  EXPECT_NEAR(L.eval("f_flow[7]"), ke2, 1e-13 * ke2);
  EXPECT_NEAR(L.eval("f_flow[8]"), L.eval("c_red[1]"), 1e-14);
  EXPECT_NE(L.eval("f_flow[8]"), 0.02);
  EXPECT_NEAR(L.eval("f_flow[9]"), L.eval("c_red[2]"), 1e-14);
  EXPECT_NEAR(L.eval("f_flow[6]"), mass, 1e-14 * mass);
}

// per-atom masses (atom_style hybrid sphere sph, as in the coupled decks) and pair
// sph-dem/coupled: the DEM type has no SPH material, so it does not count in the density error
TEST(Outputs, PerAtomMassAndCoupledPair)
{
  Lammps L;
  L.cmds({"units si", "dimension 2", "atom_style hybrid sphere sph", "atom_modify map array",
          "boundary p p p", "comm_modify vel yes", "neighbor 3.0e-4 bin",
          fmt::format("region box block 0 {} 0 {} -5e-4 5e-4", N * DX, N * DX), "create_box 2 box",
          fmt::format("lattice sq {} origin 0.5 0.5 0", DX), "create_atoms 1 box",
          fmt::format("region r2 block INF INF INF {} INF INF units box", 2 * DX),
          "set region r2 type 2", "group fluid type 1", "group rock type 2",
          fmt::format("set group all diameter {}", DX),
          // per-atom masses that differ from atom to atom: m = rho0 dx^2 (1 + 30 x + 20 y)
          fmt::format("variable m atom {}*(1.0+30.0*x+20.0*y)", RHO1 * DX * DX),
          "set group all mass v_m", fmt::format("set group fluid sph/rho {}", RHO1 * 1.004),
          "set group rock sph/rho 0.0", "variable vx atom 0.2*sin(2*PI*y/0.012)",
          "velocity all set v_vx 0.05 0.0",
          "pair_style hybrid/overlay sph-dem/coupled dem/latticebond",
          fmt::format("pair_coeff 1 1 sph-dem/coupled {} 10.0 1.0e-3 {}", RHO1, DX),
          "pair_coeff 1 2 sph-dem/coupled dem 1e7", "pair_coeff 2 2 dem/latticebond 1e9 0.5",
          "fix flow fluid sph/predcorr check none", "fix dem rock nve", "timestep 1.0e-7"});
  // before the first run: mass, KE and speed are there already
  double mass = 0.0;
  for (int j = 2; j < N; j++)
    for (int i = 0; i < N; i++)
      mass += RHO1 * DX * DX * (1.0 + 30.0 * (i + 0.5) * DX + 20.0 * (j + 0.5) * DX);
  EXPECT_NEAR(L.eval("f_flow[6]"), mass, 1e-13 * mass);
  add_references(L);
  // a second fix over all atoms, only to see that the DEM type (no SPH material, rho 0) does
  // not count in the density error
  L.cmd("fix probe all sph/predcorr move no check none");
  L.cmd("run 0 post no");
  EXPECT_NEAR(L.eval("f_probe[8]"), 0.004, 1e-12);
  L.cmd("unfix probe");
  EXPECT_NEAR(L.eval("f_flow[6]"), mass, 1e-13 * mass);
  EXPECT_NEAR(L.eval("f_flow[6]"), L.eval("mass(fluid)"), 1e-13 * mass);
  EXPECT_NEAR(L.eval("f_flow[7]"), L.eval("c_kef"), 1e-13 * L.eval("c_kef"));
  EXPECT_NEAR(L.eval("f_flow[8]"), 0.004, 1e-12);
  EXPECT_NEAR(L.eval("f_flow[9]"), L.eval("c_red[2]"), 1e-14);
  L.cmd("run 10 post no");
  EXPECT_NEAR(L.eval("f_flow[7]"), L.eval("c_kef"), 1e-13 * L.eval("c_kef"));
  EXPECT_NEAR(L.eval("f_flow[8]"), L.eval("c_red[1]"), 1e-14);
  EXPECT_NEAR(L.eval("f_flow[9]"), L.eval("c_red[2]"), 1e-14);
}

// thermo_modify norm yes: mass and kinetic energy are extensive (divided by the atom count, as
// compute ke), the density error, speed and time-step limits (the derived one, 10, too)
// intensive
TEST(Outputs, ExtensiveFlags)
{
  Lammps L;
  L.cmds(scene());
  L.cmd("run 0 post no");
  auto *fix = L.lmp->modify->get_fix_by_id("flow");
  ASSERT_NE(fix, nullptr);
  EXPECT_EQ(fix->size_vector, 10);
  EXPECT_EQ(fix->extvector, -1);
  const std::vector<int> ext = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0};
  for (int k = 0; k < 10; k++) EXPECT_EQ(fix->extlist[k], ext[k]) << "element " << k + 1;
  EXPECT_NE(error_of({"units si", "dimension 2", "atom_style sph", "region box block 0 1 0 1 -1 1",
                      "create_box 1 box", "pair_style sph/quintic/viscous",
                      "pair_coeff 1 1 1000 10 0 0.1", "mass 1 1", "fix f all sph/predcorr",
                      "variable bad equal f_f[11]", "print $(v_bad)"}),
            "");
}
