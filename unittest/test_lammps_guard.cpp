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

// x, y, vx, vy, rho of the 64 atoms (by ID) after nstep steps with the guard line (or none)
std::vector<std::vector<double>> state_after(const std::string &guard, int nstep)
{
  Lammps L;
  L.cmds(scene());
  if (!guard.empty()) L.cmd(guard);
  L.cmd("run " + std::to_string(nstep) + " post no");
  auto *a = L.atom();
  std::vector<std::vector<double>> state;
  for (int tag = 1; tag <= 64; tag++) {
    const int i = a->map(tag);
    if (i < 0) {
      ADD_FAILURE() << "atom " << tag << " is missing";
      continue;
    }
    state.push_back({a->x[i][0], a->x[i][1], a->v[i][0], a->v[i][1], a->rho[i]});
  }
  return state;
}

void expect_has(const std::string &err, const std::vector<std::string> &parts)
{
  for (const auto &p : parts)
    EXPECT_NE(err.find(p), std::string::npos) << "expected '" << p << "' in '" << err << "'";
}

}    // namespace

// above the bound: stopped at the first check, the error names atom 13, its type, the step,
// the speed (5 m/s, still ~5 after a few steps) and the bound (local 0: the full check every 5
// steps only; by default the speed is checked on every step, GuardLocal below)
TEST(GuardSpeed, StopsAFastParticleWithItsIdSpeedAndBound)
{
  const std::string err = run_with("fix g all stability/guard 5 speed 1.0 local 0");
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
  EXPECT_EQ(state_after("", 50),
            state_after("fix g all stability/guard 1 speed 6.0 mach 0.9 density 0.5", 50));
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

// ---- the local checks on every step (examples/stability, the former KNOWN #1: runs that blew
// up between two full checks at N >= 100). Non-finite x, v, rho and the speed and Mach bounds
// are checked on every step (local N2, default 1); the density ratio and the region only every
// N steps.

namespace {

// the scene with the guard, a healthy run of 7 steps, then `kick` (a command, or a change made
// through the Atom class), then `nstep` more steps; returns LAMMPS's error ("" if none)
template <typename Kick>
std::string kicked_run(const std::string &guard, Kick kick, int nstep = 200)
{
  Lammps L;
  try {
    L.cmds(scene());
    L.cmd(guard);
    L.cmd("run 7 post no");
    kick(L);
    L.cmd("run " + std::to_string(nstep) + " post no");
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

std::string kicked_cmd(const std::string &guard, const std::string &kick, int nstep = 200)
{
  return kicked_run(
      guard,
      [&](Lammps &L) {
        L.cmd(kick);
      },
      nstep);
}

}    // namespace

// a particle made fast after step 7 is stopped at step 8, a step that is not a multiple of
// N = 100, with the speed message of the full check (atom, type, step, speed, bound, x, v)
TEST(GuardLocal, SpeedIsCheckedOnEveryStep)
{
  const std::string err =
      kicked_cmd("fix g all stability/guard 100 speed 6.0", "set atom 13 vx 50.0");
  expect_has(err,
             {"Fix stability/guard: atom 13 (type 1) at step 8: speed |v| = ", "> bound 6 ",
              "(x = ", ", v = ", "reduce the time step"});
  const auto at = err.find("speed |v| = ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(err.substr(at + 12)), 50.0, 0.5) << err;
  // the same with local 1 given; with local 3 at the next multiple of 3, step 9
  expect_has(kicked_cmd("fix g all stability/guard 100 speed 6.0 local 1", "set atom 13 vx 50.0"),
             {"atom 13 (type 1) at step 8: speed |v|"});
  expect_has(kicked_cmd("fix g all stability/guard 100 speed 6.0 local 3", "set atom 13 vx 50.0"),
             {"atom 13 (type 1) at step 9: speed |v|"});
  // local 0: only the full check, at step 100 (the behaviour before the local checks)
  expect_has(kicked_cmd("fix g all stability/guard 100 speed 6.0 local 0", "set atom 13 vx 50.0"),
             {"atom 13 (type 1) at step 100: speed |v|"});
  // the Mach bound is a speed bound too: checked on every step
  expect_has(kicked_cmd("fix g all stability/guard 100 mach 0.6", "set atom 13 vx 50.0"),
             {"atom 13 (type 1) at step 8: Mach number |v|/c0 = ", "> bound 0.6 "});
}

// a non-finite velocity or density (NaN, set through the Atom class after step 7) is stopped on
// step 8, not a check step of N = 100. Within the step the pair style spreads the NaN to the
// neighbours (and through the neighbour chain), so the atom named is the first one in the local
// order with a non-finite value; what the test asserts is the step and the non-finite message.
// (An infinite velocity moves the atom to an infinite position within the step, which LAMMPS's
// own "Non-numeric atom coords" stops at the reneighbouring before the end of the step.)
TEST(GuardLocal, NonFiniteIsCheckedOnEveryStep)
{
  for (const int which : {0, 1}) {
    const std::string err = kicked_run("fix g all stability/guard 100", [&](Lammps &L) {
      const int i = L.atom()->map(13);
      ASSERT_GE(i, 0);
      if (which == 0)
        L.atom()->v[i][1] = std::nan("");
      else
        L.atom()->rho[i] = std::nan("");
    });
    expect_has(err,
               {"Fix stability/guard: atom ",
                "at step 8: ", " = nan (x = ", "reduce the time step or check the set-up"});
    EXPECT_EQ(err.find("> bound"), std::string::npos) << err;
    EXPECT_TRUE(err.find("position = nan") != std::string::npos ||
                err.find("velocity = nan") != std::string::npos ||
                err.find("density = nan") != std::string::npos)
        << err;
  }
  // local 0: not before the full check at step 100
  const std::string err = kicked_run("fix g all stability/guard 100 local 0", [](Lammps &L) {
    L.atom()->v[L.atom()->map(13)][1] = std::nan("");
  });
  expect_has(err, {"Fix stability/guard: atom ", "at step 100: ", " = nan (x = "});
}

// the density ratio and the region are full checks: a density 10 % off rho0 set after step 7
// is stopped at step 10 (N), not at step 8
TEST(GuardLocal, DensityRatioOnlyOnTheFullCheck)
{
  const std::string err =
      kicked_cmd("fix g all stability/guard 10 density 0.05", "set atom 5 sph/rho 1100.0");
  expect_has(err, {"atom 5 (type 1) at step 10: density ratio rho/rho0 = "});
}

// a healthy run: the local checks never fire (N = 100, speed and Mach bounds above atom 13's
// 5 m/s, 250 steps), and the run with the guard is bitwise the run without it
TEST(GuardLocal, HealthyRunGoesOnUnchanged)
{
  EXPECT_EQ(run_with("fix g all stability/guard 100 speed 6.0 mach 0.9 density 0.5", 250), "");
  EXPECT_EQ(run_with("fix g all stability/guard 7 speed 6.0 local 3", 250), "");
  EXPECT_EQ(state_after("", 150),
            state_after("fix g all stability/guard 100 speed 6.0 mach 0.9 density 0.5", 150));
}

TEST(GuardLocal, BadArguments)
{
  auto cmds = scene();
  cmds.push_back("fix g all stability/guard 10 local -1");
  expect_has(error_of(cmds), {"local interval must be >= 0, got -1"});
  cmds.back() = "fix g all stability/guard 10 local";
  expect_has(error_of(cmds), {"stability/guard local"});
  cmds.back() = "fix g all stability/guard 10 local yes";
  EXPECT_NE(error_of(cmds), "");
  // local 0 and a large interval are fine
  cmds.back() = "fix g all stability/guard 10 speed 6 local 0";
  cmds.push_back("run 20 post no");
  EXPECT_EQ(error_of(cmds), "");
}
