// LAMMPS-in-the-loop tests of fix stability/guard's speed bounds (examples/stability, finding 3):
// "speed vmax" stops a run when a particle of the group moves faster than vmax, "mach m" when
// it moves faster than m c0 of its SPH type; the error names the atom, its type, the step, the
// quantity and the bound. Below the bounds the run goes on, and the guard changes nothing.

#include "lammps_fixture.h"

#include "atom.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using SPHDEMTest::error_of;
using SPHDEMTest::Lammps;

namespace {

// a periodic 2D square lattice of 8 x 8 SPH particles at rest (dx = 1 mm, rho0 = 1000,
// c0 = 10 m/s, mu = 1 Pa s, h = dx), atom 13 given vx = 5 m/s (Mach 0.5), the integrator, and
// a time step far below the limits (CFL 2.5e-5 s, viscous 1.25e-4 s)
std::vector<std::string> scene()
{
  return {"units si",
          "dimension 2",
          "atom_style sph",
          "atom_modify map array",
          "boundary p p p",
          "comm_modify vel yes",
          "neighbor 3.0e-4 bin",
          "region box block 0 8e-3 0 8e-3 -5e-4 5e-4",
          "create_box 1 box",
          "lattice sq 1e-3 origin 0.5 0.5 0",
          "create_atoms 1 box",
          "mass 1 1e-3",
          "set group all sph/rho 1000.0",
          "pair_style sph/quintic/viscous",
          "pair_coeff 1 1 1000.0 10.0 1.0 1e-3",
          "set atom 13 vx 5.0",
          "fix int all sph/predcorr check none",
          "timestep 1e-7"};
}

// run the scene with the guard line and return LAMMPS's error ("" if the run finished)
std::string run_with(const std::string &guard, int nstep = 20)
{
  auto cmds = scene();
  cmds.push_back(guard);
  cmds.push_back("run " + std::to_string(nstep) + " post no");
  return error_of(cmds);
}

void expect_has(const std::string &err, const std::vector<std::string> &parts)
{
  for (const auto &p : parts)
    EXPECT_NE(err.find(p), std::string::npos) << "expected '" << p << "' in '" << err << "'";
}

}    // namespace

// above the bound: stopped at the first check, the error names atom 13, its type, the step,
// the speed (5 m/s, still ~5 after a few steps) and the bound
TEST(GuardSpeed, StopsAFastParticleWithItsIdSpeedAndBound)
{
  const std::string err = run_with("fix g all stability/guard 5 speed 1.0");
  expect_has(err,
             {"Fix stability/guard: atom 13 (type 1) at step 5: speed |v| = ", "> bound 1 ",
              "reduce the time step"});
  // the printed speed is the particle's speed
  const auto at = err.find("speed |v| = ");
  ASSERT_NE(at, std::string::npos);
  const double speed = std::stod(err.substr(at + 12));
  EXPECT_NEAR(speed, 5.0, 0.05) << err;
}

// below the bound the run goes on to the end
TEST(GuardSpeed, BelowTheBoundTheRunGoesOn)
{
  EXPECT_EQ(run_with("fix g all stability/guard 1 speed 6.0"), "");
  // the fast particle outside the guard's group is not checked
  auto cmds = scene();
  cmds.push_back("group slow id 1:12 14:64");
  cmds.push_back("fix g slow stability/guard 1 speed 1.0");
  cmds.push_back("run 20 post no");
  EXPECT_EQ(error_of(cmds), "");
}

// mach: |v| > m c0 of the particle's type (c0 = 10 m/s: atom 13 is at Mach 0.5)
TEST(GuardSpeed, MachBoundUsesTheSoundSpeedOfTheType)
{
  const std::string err = run_with("fix g all stability/guard 1 mach 0.3");
  expect_has(
      err,
      {"Fix stability/guard: atom 13 (type 1) at step 1: Mach number |v|/c0 = ", "> bound 0.3 "});
  const auto at = err.find("|v|/c0 = ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(err.substr(at + 9)), 0.5, 0.005) << err;
  EXPECT_EQ(run_with("fix g all stability/guard 1 mach 0.6"), "");
  // both bounds: the one exceeded is named
  expect_has(run_with("fix g all stability/guard 1 speed 100 mach 0.3"), {"Mach number"});
  expect_has(run_with("fix g all stability/guard 1 speed 2 mach 0.6"), {"speed |v|"});
}

// the guard only observes: a run with it (below its bounds) is bitwise the run without it
TEST(GuardSpeed, DoesNotChangeTheDynamics)
{
  std::vector<std::vector<double>> state[2];
  for (int with = 0; with < 2; with++) {
    Lammps L;
    L.cmds(scene());
    if (with) L.cmd("fix g all stability/guard 1 speed 6.0 mach 0.9 density 0.5");
    L.cmd("run 50 post no");
    auto *a = L.atom();
    for (int tag = 1; tag <= 64; tag++) {
      const int i = a->map(tag);
      ASSERT_GE(i, 0);
      state[with].push_back({a->x[i][0], a->x[i][1], a->v[i][0], a->v[i][1], a->rho[i]});
    }
  }
  EXPECT_EQ(state[0], state[1]);
}

TEST(GuardSpeed, BadArguments)
{
  auto cmds = scene();
  cmds.push_back("fix g all stability/guard 1 speed 0");
  expect_has(error_of(cmds), {"speed bound must be > 0"});
  cmds.back() = "fix g all stability/guard 1 speed -1";
  expect_has(error_of(cmds), {"speed bound must be > 0"});
  cmds.back() = "fix g all stability/guard 1 mach 0";
  expect_has(error_of(cmds), {"Mach bound must be > 0"});
  cmds.back() = "fix g all stability/guard 1 speed";
  expect_has(error_of(cmds), {"stability/guard speed"});
  // mach needs the SPH pair style for c0
  const std::vector<std::string> lj = {"units si",
                                       "atom_style atomic",
                                       "region box block 0 1 0 1 0 1",
                                       "create_box 1 box",
                                       "create_atoms 1 single 0.5 0.5 0.5",
                                       "mass 1 1",
                                       "pair_style zero 0.1",
                                       "pair_coeff * *",
                                       "fix g all stability/guard 1 mach 0.3",
                                       "run 0 post no"};
  expect_has(error_of(lj), {"mach needs pair sph/quintic/viscous or sph-dem/coupled (for c0)"});
  // speed alone needs no SPH pair style (a DEM or any other run)
  auto lj2 = lj;
  lj2[8] = "fix g all stability/guard 1 speed 1";
  EXPECT_EQ(error_of(lj2), "");
}

// density is checked on the types with an SPH material only: a DEM type of a DEM-type coupling
// carries no SPH density (rho = 0) and must not stop a guard on group all; a fluid particle 10%
// off rho0 must
TEST(GuardDensity, SkipsDEMTypesWithoutSPHMaterial)
{
  auto coupled = [](const std::string &extra) {
    std::vector<std::string> c = {"units si",
                                  "dimension 2",
                                  "atom_style hybrid sphere sph",
                                  "atom_modify map array",
                                  "boundary p f p",
                                  "comm_modify vel yes",
                                  "neighbor 3.0e-4 bin",
                                  "region box block 0 8e-3 -3e-3 8e-3 -5e-4 5e-4",
                                  "create_box 2 box",
                                  "lattice sq 1e-3 origin 0.5 0.5 0",
                                  "region rf block INF INF 0 6e-3 INF INF units box",
                                  "region rd block INF INF -2e-3 -1e-4 INF INF units box",
                                  "create_atoms 1 region rf",
                                  "create_atoms 2 region rd",
                                  "group fluid type 1",
                                  "group plate type 2",
                                  "set group all diameter 1e-3",
                                  "set group fluid mass 1e-3",
                                  "set group plate density/disc 2700",
                                  "set group fluid sph/rho 1000.0",
                                  "set group plate sph/rho 0.0",
                                  "pair_style hybrid/overlay sph-dem/coupled dem/latticebond",
                                  "pair_coeff 1 1 sph-dem/coupled 1000.0 10.0 1.0 1e-3",
                                  "pair_coeff 1 2 sph-dem/coupled dem 1e7 zeta 0.5",
                                  "pair_coeff 2 2 dem/latticebond 1e9 0.5 zeta 0.5",
                                  "fix flow fluid sph/predcorr check none",
                                  "fix dem plate nve",
                                  "timestep 1e-7",
                                  extra,
                                  "fix guard all stability/guard 5 density 0.05",
                                  "run 10 post no"};
    return error_of(c);
  };
  EXPECT_EQ(coupled("variable none equal 0"), "");
  const std::string err = coupled("set atom 5 sph/rho 1100.0");
  expect_has(err, {"atom 5", "(type 1)", "density ratio"});
}
