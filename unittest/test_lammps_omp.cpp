// The OpenMP variant pair sph/quintic/viscous/omp against the plain style (issue 7): the same scene
// run serially and on 2 threads (package omp 2, suffix omp) must give the same state to round-off.
// The threads split the neighbour list and sum per-thread copies of the forces, density rates,
// velocity gradients and boundary sums, so only the order of additions differs. Scenes cover every
// pass: boundary adami (pass 0), full viscosity with the stabiliser (pass 1 and its communication),
// Morris, repulsion, newton on and off, 2D and 3D; and both virial paths (f.r for the thermo
// pressure; per-atom virials, which run the serial passes).

#include "lammps_fixture.h"

#include "comm.h"
#include "compute.h"
#include "force.h"
#include "modify.h"
#include "suffix.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using SPHDEMTest::Lammps;

namespace {

constexpr double DX = 1.0e-4;

struct Opts {
  std::string pair;      // pair_style arguments
  std::string newton;    // on | off
  int dim;
  bool paper_walls;
};

// a channel (2D) or a box (3D) of fluid over and under wall rows, with a disturbed shear flow and
// density field so that every term of every pass is non-zero
std::vector<std::string> scene(const Opts &o)
{
  const int nx = 10, ny = 12, nz = (o.dim == 3) ? 6 : 1;
  const double zlo = (o.dim == 3) ? 0.0 : -0.5 * DX, zhi = (o.dim == 3) ? nz * DX : 0.5 * DX;
  std::vector<std::string> c = {
      "units si",
      fmt::format("dimension {}", o.dim),
      "atom_style sph",
      "atom_modify map array",
      "boundary p f p",
      fmt::format("newton {}", o.newton),
      "comm_modify vel yes",
      fmt::format("neighbor {} bin", 0.3 * DX),
      "neigh_modify every 1 delay 0 check yes",
      fmt::format("region box block 0 {} {} {} {} {}", nx * DX, -3 * DX, (ny + 3) * DX, zlo, zhi),
      "create_box 2 box",
      fmt::format("lattice {} {} origin 0.5 0.5 {}", o.dim == 3 ? "sc" : "sq", DX,
                  o.dim == 3 ? 0.5 : 0.0),
      fmt::format("region fl block INF INF 0 {} INF INF units box", ny * DX),
      fmt::format("region wl block INF INF 0 {} INF INF units box side out", ny * DX),
      "create_atoms 1 region fl",
      "create_atoms 2 region wl",
      "group fluid type 1",
      "group wall type 2",
      fmt::format("mass * {}", 1000.0 * std::pow(DX, o.dim)),
      "set group all sph/rho 1000.0",
      "variable r atom 1000.0*(1.0+0.004*sin(31400.0*x+0.3)*cos(21000.0*y))",
      "set group fluid sph/rho v_r",
      "variable vx atom 0.01*y/0.0012+0.002*sin(62800.0*y)",
      "variable vy atom 0.003*sin(62800.0*x)*sin(31400.0*y)",
      "variable vz atom 0.001*cos(62800.0*x)",
      fmt::format("velocity fluid set v_vx v_vy {} units box", o.dim == 3 ? "v_vz" : "0.0"),
      "pair_style sph/quintic/viscous " + o.pair,
      fmt::format("pair_coeff * * 1000.0 1.0 2.0e-3 {}", DX),
      "fix body fluid gravity 50.0 vector 1 0 0",
      "fix flow fluid sph/predcorr check none"};
  if (o.paper_walls) c.emplace_back("fix bnd wall sph/predcorr move no check none");
  c.emplace_back("timestep 2.0e-7");
  c.emplace_back("compute p all pressure NULL virial");
  c.emplace_back("thermo_style custom step c_p");
  c.emplace_back("thermo 10");
  return c;
}

struct State {
  std::map<int, std::vector<double>> a;    // id -> x, v, rho
  double pressure;
  std::string style;
};

State run(const Opts &o, bool omp, const std::vector<std::string> &extra = {}, int nsteps = 40)
{
  Lammps L;
  if (omp) L.cmds({"package omp 2", "suffix omp"});
  L.cmds(scene(o));
  L.cmds(extra);
  L.cmd(fmt::format("run {}", nsteps));
  State s;
  s.style = L.lmp->force->pair_style;
  auto *atom = L.atom();
  for (int i = 0; i < atom->nlocal; i++)
    s.a[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], atom->x[i][2], atom->v[i][0],
                         atom->v[i][1], atom->v[i][2], atom->rho[i]};
  s.pressure = L.eval("c_p");
  return s;
}

// largest difference per quantity, relative to the quantity's range: x to the spacing, v to the
// largest speed, rho to rho0
void expect_same(const State &ref, const State &thr, double tol)
{
  ASSERT_EQ(ref.a.size(), thr.a.size());
  double vmax = 0.0;
  for (const auto &p : ref.a)
    vmax = std::max(vmax,
                    std::sqrt(p.second[3] * p.second[3] + p.second[4] * p.second[4] +
                              p.second[5] * p.second[5]));
  double dx = 0.0, dv = 0.0, dr = 0.0;
  for (const auto &p : ref.a) {
    const auto &q = thr.a.at(p.first);
    for (int k = 0; k < 3; k++) dx = std::max(dx, std::fabs(p.second[k] - q[k]) / DX);
    for (int k = 3; k < 6; k++) dv = std::max(dv, std::fabs(p.second[k] - q[k]) / vmax);
    dr = std::max(dr, std::fabs(p.second[6] - q[6]) / 1000.0);
  }
  EXPECT_LT(dx, tol);
  EXPECT_LT(dv, tol);
  EXPECT_LT(dr, tol);
  EXPECT_NEAR(ref.pressure, thr.pressure, tol * std::fabs(ref.pressure));
  // the run changed the state: the comparison is not between two copies of the start
  EXPECT_GT(vmax, 0.0);
}

// round-off only: 40 steps of a smooth flow amplify summation-order differences (1e-16) by far less
// than 1e6
constexpr double TOL = 1.0e-10;

}    // namespace

TEST(OMP, FullAdamiNewtonOn)
{
  const Opts o{"viscosity full boundary adami wall gravity 50.0 0 0", "on", 2, false};
  const State ref = run(o, false), thr = run(o, true);
  EXPECT_EQ(ref.style, "sph/quintic/viscous");
  EXPECT_EQ(thr.style, "sph/quintic/viscous/omp");
  expect_same(ref, thr, TOL);
}

TEST(OMP, FullAdamiNewtonOff)
{
  const Opts o{"viscosity full boundary adami wall gravity 50.0 0 0", "off", 2, false};
  expect_same(run(o, false), run(o, true), TOL);
}

TEST(OMP, MorrisPaperWallsNewtonOff)
{
  const Opts o{"viscosity morris", "off", 2, true};
  expect_same(run(o, false), run(o, true), TOL);
}

TEST(OMP, FullLiteralRepulsionNewtonOn)
{
  const Opts o{"viscosity full stabilize 0 repulsion wall 1.0 1.0e-4", "on", 2, true};
  expect_same(run(o, false), run(o, true), TOL);
}

TEST(OMP, Full3DAdami)
{
  const Opts o{"boundary adami wall gravity 50.0 0 0", "on", 3, false};
  expect_same(run(o, false), run(o, true), TOL);
}

// interface onesided (the velocity gradient from same-viscosity neighbours, renormalised): the wall
// rows get 10 times the fluid's viscosity, so that every fluid particle next to them and every
// wall particle takes the renormalised gradient; threads against serial, newton on and off, 2D
// and 3D, and newton on against off
static const std::vector<std::string> STIFF_WALL = {
    fmt::format("pair_coeff 2 2 1000.0 1.0 2.0e-2 {}", DX)};

TEST(OMP, OnesidedInterfaceNewtonOn)
{
  const Opts o{"viscosity full interface onesided", "on", 2, true};
  const State ref = run(o, false, STIFF_WALL);
  expect_same(ref, run(o, true, STIFF_WALL), TOL);
  // the option acts: the plain form of the same scene ends elsewhere
  const State plain = run(Opts{"viscosity full", "on", 2, true}, false, STIFF_WALL);
  double dv = 0.0;
  for (const auto &p : ref.a)
    for (int k = 3; k < 6; k++) dv = std::max(dv, std::fabs(p.second[k] - plain.a.at(p.first)[k]));
  EXPECT_GT(dv, 1.0e-8);
}

TEST(OMP, OnesidedInterfaceNewtonOffAndOn)
{
  const Opts off{"viscosity full interface onesided", "off", 2, true};
  const Opts on{"viscosity full interface onesided", "on", 2, true};
  const State ref = run(off, false, STIFF_WALL);
  expect_same(ref, run(off, true, STIFF_WALL), TOL);
  expect_same(ref, run(on, false, STIFF_WALL), TOL);
}

TEST(OMP, OnesidedInterface3D)
{
  const Opts o{"viscosity full interface onesided", "on", 3, true};
  expect_same(run(o, false, STIFF_WALL), run(o, true, STIFF_WALL), TOL);
}

// density_diffusion (delta-SPH): the continuity term of every pair, threads against serial, newton on
// and off
TEST(OMP, DensityDiffusionNewtonOnAndOff)
{
  for (const char *nw : {"on", "off"}) {
    const Opts o{"viscosity full density_diffusion 0.1 boundary adami wall gravity 50.0 0 0", nw, 2,
                 false};
    expect_same(run(o, false), run(o, true), TOL);
  }
}

// boundary adami ... motion linear: the walls' least-squares velocity field (a pass over the wall
// pairs and 15 more sums per wall particle); the walls get a velocity that varies along them, so
// that the fit and the shifted mirror act. Threads against serial, newton on against off, 2D and
// 3D, and the option changes the result
TEST(OMP, AdamiMotionLinear)
{
  const std::vector<std::string> moving = {"variable wv atom 0.004*sin(62800.0*x)",
                                           "velocity wall set v_wv 0.0 0.0 units box"};
  const std::string kw = "viscosity full boundary adami wall motion linear gravity 50.0 0 0";
  const State on = run(Opts{kw, "on", 2, false}, false, moving);
  expect_same(on, run(Opts{kw, "on", 2, false}, true, moving), TOL);
  const State off = run(Opts{kw, "off", 2, false}, false, moving);
  expect_same(off, run(Opts{kw, "off", 2, false}, true, moving), TOL);
  expect_same(on, off, TOL);
  const State point = run(
      Opts{"viscosity full boundary adami wall gravity 50.0 0 0", "on", 2, false}, false, moving);
  double dv = 0.0;
  for (const auto &p : on.a)
    for (int k = 3; k < 6; k++) dv = std::max(dv, std::fabs(p.second[k] - point.a.at(p.first)[k]));
  EXPECT_GT(dv, 1.0e-9);    // measured 6.8e-9 m/s in 40 steps; round-off is TOL * 0.01 = 1e-12
  const Opts o3{"boundary adami wall motion linear gravity 50.0 0 0", "on", 3, false};
  expect_same(run(o3, false, moving), run(o3, true, moving), TOL);
}

// with one viscosity everywhere the onesided form changes nothing: bit for bit the plain form
TEST(OMP, OnesidedWithoutJumpIsPlain)
{
  const Opts plain{"viscosity full", "on", 2, true};
  const Opts os{"viscosity full interface onesided", "on", 2, true};
  expect_same(run(plain, false), run(os, false), 0.0 + 1e-300);
}

// a per-atom virial makes the omp style run the serial passes on those steps: still the same
TEST(OMP, PerAtomVirialSteps)
{
  const Opts o{"viscosity full boundary adami wall gravity 50.0 0 0", "on", 2, false};
  const std::vector<std::string> extra = {"compute sa all stress/atom NULL virial",
                                          "compute ssum all reduce sum c_sa[1]",
                                          "thermo_style custom step c_p c_ssum"};
  expect_same(run(o, false, extra), run(o, true, extra), TOL);
}

// pair sph-dem/coupled/omp (issue 18), under hybrid/overlay with dem/latticebond/omp: fluid with
// extrapolated (virtual) walls and a bonded DEM block in it, coupled DEM-type, the block pulled
// apart until bonds break; serial and 2 threads give the same state to round-off and the same
// breaks
namespace {
State run_coupled(const std::string &newton, bool omp, int &nbroken, std::string &substyle)
{
  Lammps L;
  if (omp) L.cmds({"package omp 2", "suffix omp"});
  const int nx = 12, ny = 12;
  L.cmds({"units si",
          "dimension 2",
          "atom_style hybrid sphere 1 sph",
          "atom_modify map array",
          "boundary p f p",
          "newton " + newton,
          "comm_modify vel yes",
          fmt::format("neighbor {} bin", 0.3 * DX),
          "neigh_modify every 1 delay 0 check yes",
          fmt::format("region box block 0 {} {} {} {} {}", nx * DX, -3 * DX, (ny + 3) * DX,
                      -0.5 * DX, 0.5 * DX),
          "create_box 3 box",
          fmt::format("lattice sq {} origin 0.5 0.5 0", DX),
          fmt::format("region fl block INF INF 0 {} INF INF units box", ny * DX),
          fmt::format("region wl block INF INF 0 {} INF INF units box side out", ny * DX),
          "create_atoms 1 region fl",
          "create_atoms 2 region wl",
          fmt::format("region blk block {} {} {} {} INF INF units box", 4 * DX, 8 * DX, 4 * DX,
                      8 * DX),
          "set region blk type 3",
          "group fluid type 1",
          "group wall type 2",
          "group block type 3",
          fmt::format("set group all diameter {}", DX),
          fmt::format("set group all mass {}", 1000.0 * DX * DX),
          "set group all sph/rho 1000.0",
          "variable vx atom 0.01*y/0.0012+0.002*sin(62800.0*y)",
          "velocity fluid set v_vx 0.0 0.0 units box",
          "variable vb atom 200.0*(x-6e-4)",
          "velocity block set v_vb 0.0 0.0 units box",
          "pair_style hybrid/overlay sph-dem/coupled boundary adami wall dem/latticebond "
          "damp_bonds yes breaklog none",
          fmt::format("pair_coeff 1 1 sph-dem/coupled 1000.0 1.0 2.0e-3 {}", DX),
          fmt::format("pair_coeff 2 2 sph-dem/coupled 1000.0 1.0 2.0e-3 {} virtual", DX),
          "pair_coeff 1 2 sph-dem/coupled sph",
          "pair_coeff 1 3 sph-dem/coupled dem 1.0e4 damp 1.0e-3",
          "pair_coeff 3 3 dem/latticebond 1.0e4 1.0e-4 zeta 0.3",
          "pair_coeff 2 3 none",
          "fix flow fluid sph/predcorr check none",
          "fix dem block nve",
          "timestep 2.0e-7",
          "compute p all pressure NULL virial",
          "compute cb all pair dem/latticebond",
          "thermo_style custom step c_p c_cb[2]",
          "thermo 10",
          "run 40"});
  State s;
  // the sub-style hybrid/overlay made: the /omp variant with the suffix
  auto *p = L.lmp->force->pair_match("^sph-dem/coupled", 0);
  substyle = !p                                   ? "none"
      : (p->suffix_flag & LAMMPS_NS::Suffix::OMP) ? "sph-dem/coupled/omp"
                                                  : "sph-dem/coupled";
  auto *atom = L.atom();
  for (int i = 0; i < atom->nlocal; i++)
    s.a[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], atom->x[i][2], atom->v[i][0],
                         atom->v[i][1], atom->v[i][2], atom->rho[i]};
  s.pressure = L.eval("c_p");
  nbroken = (int) L.eval("c_cb[2]");
  return s;
}
}    // namespace

TEST(OMP, CoupledDEMTypeAndBreaks)
{
  for (const char *newton : {"on", "off"}) {
    int bser = 0, bthr = 0;
    std::string sser, sthr;
    const State ref = run_coupled(newton, false, bser, sser);
    const State thr = run_coupled(newton, true, bthr, sthr);
    EXPECT_EQ(sser, "sph-dem/coupled");
    EXPECT_EQ(sthr, "sph-dem/coupled/omp");
    expect_same(ref, thr, TOL);
    EXPECT_GT(bser, 0) << "the test needs broken bonds";
    EXPECT_EQ(bser, bthr) << newton;
  }
}

// a power-law fluid (issue 19) with adami walls: mu_eff in the stress pass and the boundary
// particles' Shepard viscosity pass with its two communications; threads against serial, newton
// on against off, 2D and 3D, and the law acts (the Newtonian scene ends elsewhere)
TEST(OMP, PowerLawAdamiWalls)
{
  const std::vector<std::string> law = {
      fmt::format("pair_coeff * * 1000.0 1.0 2.0e-3 {} powerlaw 0.5 1.0e-4 2.0e-2", DX)};
  const std::string kw = "viscosity full boundary adami wall gravity 50.0 0 0";
  const State ref = run(Opts{kw, "on", 2, false}, false, law);
  expect_same(ref, run(Opts{kw, "on", 2, false}, true, law), TOL);
  expect_same(ref, run(Opts{kw, "off", 2, false}, false, law), TOL);
  expect_same(ref, run(Opts{kw, "off", 2, false}, true, law), TOL);
  const State ref3 = run(Opts{kw, "on", 3, false}, false, law);
  expect_same(ref3, run(Opts{kw, "on", 3, false}, true, law), TOL);
  expect_same(ref3, run(Opts{kw, "off", 3, false}, false, law), TOL);
  const State newt = run(Opts{kw, "on", 2, false}, false);
  double dv = 0.0;
  for (const auto &p : ref.a)
    for (int k = 3; k < 6; k++) dv = std::max(dv, std::fabs(p.second[k] - newt.a.at(p.first)[k]));
  EXPECT_GT(dv, 1.0e-8);
}
