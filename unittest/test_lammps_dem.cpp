// LAMMPS-in-the-loop tests of pair dem/latticebond and fix wall/dem (issue 4): the two-particle
// bond against eq. 11 and its analytic break step and frequency, conservation on an undamped
// lattice, restart with broken bonds, and clear errors for bad input.

#include "lammps_fixture.h"

#include "atom.h"
#include "force.h"
#include "pair.h"
#include "update.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using SPHDEMTest::error_of;
using SPHDEMTest::Lammps;

namespace {

// two disks of radius 0.5 mm, mass 1 g/m, 1 mm apart (touching), k = 1e6 N/m^2, eps_b = 0.01:
// k_ij = k (r_i + r_j)/2 = 500 N/m
std::vector<std::string> two_disks(const std::string &pairstyle = "dem/latticebond",
                                   const std::string &coeff = "1e6 0.01")
{
  return {"units si",
          "dimension 2",
          "atom_style sphere",
          "atom_modify map array",
          "boundary f f p",
          "comm_modify vel yes",
          "region box block -5e-3 5e-3 -5e-3 5e-3 -5e-4 5e-4",
          "create_box 1 box",
          "create_atoms 1 single 0 0 0 units box",
          "create_atoms 1 single 1e-3 0 0 units box",
          "set group all diameter 1e-3",
          "set group all mass 1e-3",
          "pair_style " + pairstyle,
          "pair_coeff 1 1 " + coeff,
          "compute cp all pair dem/latticebond",
          "variable dx equal x[2]-x[1]"};
}

const double KIJ = 500.0, M = 1e-3, D0 = 1e-3;

// a periodic hexagonal lattice of 12 x 7 cells (spacing 1 mm, 168 disks of diameter 1 mm and
// mass 2e-3 kg/m), random velocities, on fix nve
std::vector<std::string> hex_lattice(const std::string &pairstyle, const std::string &coeff)
{
  return {"units si",
          "dimension 2",
          "atom_style sphere",
          "atom_modify map array",
          "boundary p p p",
          "comm_modify vel yes",
          "lattice hex 1e-3",
          "region box block 0 12 0 7 -0.5 0.5",
          "create_box 1 box",
          "create_atoms 1 box",
          "set group all diameter 1e-3",
          "set group all mass 2e-3",
          "pair_style " + pairstyle,
          "pair_coeff 1 1 " + coeff,
          "velocity all create 1e16 4928459 dist gaussian mom yes",
          "fix nve all nve"};
}

}    // namespace

TEST(DEMBond, ForceFollowsEq11)
{
  for (double stretch : {-2e-6, 1e-6, 5e-6, 9.9e-6}) {
    Lammps L;
    L.cmds(two_disks());
    L.cmd("run 0 post no");    // forms the bond at the touching distance
    L.cmd(fmt::format("set atom 2 x {}", D0 + stretch));
    L.cmd("run 0 post no");
    double **f = L.atom()->f;
    const int i2 = L.atom()->map(2), i1 = L.atom()->map(1);
    // a stretched bond pulls the particles together: F_1 = +k s along +x
    EXPECT_NEAR(f[i1][0], KIJ * stretch, 1e-9 * KIJ * 1e-5) << stretch;
    EXPECT_NEAR(f[i2][0], -KIJ * stretch, 1e-9 * KIJ * 1e-5) << stretch;
    EXPECT_EQ(L.eval("c_cp[1]"), 1.0);
    EXPECT_NEAR(L.eval("pe"), 0.5 * KIJ * stretch * stretch, 1e-9 * KIJ * 1e-10);
  }
}

TEST(DEMBond, BreaksAtThePredictedStepOfAConstantVelocityPull)
{
  // both disks pulled apart at 1e-3 m/s: d(n) = D0 + 2e-3 n dt; rbreak = 1.01 D0, so the first
  // step with d > rbreak is n* = floor(0.01 D0 / (2e-3 dt)) + 1 = 4546 for dt = 1.1e-6 s
  Lammps L;
  L.cmds(two_disks("dem/latticebond breaklog dem_test_breaks.txt"));
  L.cmds({"group right id 2", "group left id 1", "fix mv right move linear 1e-3 0 0 units box",
          "fix mvl left move linear -1e-3 0 0 units box", "timestep 1.1e-6"});
  const int nstar = (int) std::floor(0.01 * D0 / (2e-3 * 1.1e-6)) + 1;
  ASSERT_EQ(nstar, 4546);
  L.cmd(fmt::format("run {} post no", nstar - 1));
  EXPECT_EQ(L.eval("c_cp[1]"), 1.0);
  EXPECT_EQ(L.eval("c_cp[2]"), 0.0);
  L.cmd("run 1 post no");
  EXPECT_EQ(L.eval("c_cp[1]"), 0.0);
  EXPECT_EQ(L.eval("c_cp[2]"), 1.0);
  // broken for ever: pushed back together, it only feels the repulsive contact
  L.cmds({"unfix mv", "unfix mvl", "set atom 2 x 1.005e-3", "set atom 1 x 0",
          "velocity all set 0 0 0"});
  L.cmd("run 0 post no");
  EXPECT_EQ(L.atom()->f[L.atom()->map(1)][0], 0.0);
  EXPECT_EQ(L.eval("c_cp[1]"), 0.0);
  // the break record: step 4546, IDs 1 and 2
  std::ifstream in("dem_test_breaks.txt");
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(line.rfind("4546 ", 0), 0U) << line;
  EXPECT_NE(line.find(" 1 2 "), std::string::npos) << line;
  std::remove("dem_test_breaks.txt");
}

TEST(DEMBond, OscillatesAtSqrt2kOverM)
{
  Lammps L;
  L.cmds(two_disks());
  L.cmd("run 0 post no");
  L.cmds({"set atom 2 x 1.002e-3", "fix nve all nve", "timestep 1e-6"});
  // count the half periods of the stretch over a fixed time
  const double omega = std::sqrt(2.0 * KIJ / M);    // 1000 rad/s
  const double T = 2.0 * M_PI / omega;
  const int nsteps = (int) (20.0 * T / 1e-6);
  double prev = L.eval("v_dx") - D0;
  int crossings = 0;
  double first = -1.0, last = -1.0;
  for (int n = 0; n < nsteps; n++) {
    L.cmd("run 1 post no");
    const double s = L.eval("v_dx") - D0;
    if ((prev > 0.0) != (s > 0.0)) {
      const double tc = (n + prev / (prev - s)) * 1e-6;    // linear interpolation
      if (first < 0.0) first = tc;
      last = tc;
      crossings++;
    }
    prev = s;
  }
  ASSERT_GE(crossings, 30);
  const double period = 2.0 * (last - first) / (crossings - 1);
  EXPECT_NEAR(period, T, 0.005 * T) << "measured period " << period << " expected " << T;
}

// undamped triangular lattice with random velocities, periodic: momentum to round-off and total
// energy within 1e-4 over 1e4 velocity-Verlet steps
TEST(DEMLattice, ConservesMomentumAndEnergy)
{
  Lammps L;
  L.cmds(hex_lattice("dem/latticebond", "1e9 0.5"));
  L.cmds({"compute cp all pair dem/latticebond", "variable px equal mass(all)*vcm(all,x)",
          "variable py equal mass(all)*vcm(all,y)", "variable etot equal pe+ke",
          "thermo_style custom step pe ke", "timestep 1e-7"});
  L.cmd("run 0 post no");
  const double bonds = L.eval("c_cp[1]");
  EXPECT_EQ(bonds, 3.0 * L.atom()->natoms);    // 6 bonds per atom in a periodic hex lattice
  const double e0 = L.var("etot"), p0x = L.var("px"), p0y = L.var("py");
  const double pscale = L.eval("mass(all)") * std::sqrt(2.0 * L.eval("ke") / L.eval("mass(all)"));
  ASSERT_GT(L.eval("ke"), 0.0);
  L.cmd("run 10000 post no");
  EXPECT_EQ(L.eval("c_cp[2]"), 0.0);
  EXPECT_NEAR(L.var("px"), p0x, 1e-12 * pscale);
  EXPECT_NEAR(L.var("py"), p0y, 1e-12 * pscale);
  EXPECT_NEAR(L.var("etot"), e0, 1e-4 * std::fabs(e0));
}

// bondlog: every bond of a periodic hex lattice once (id_low < id_high, sorted), 6 per atom,
// with r0 = the lattice spacing
TEST(DEMBond, BondlogListsEveryBondOnce)
{
  Lammps L;
  L.cmds({"units si", "dimension 2", "atom_style sphere", "atom_modify map array", "boundary p p p",
          "lattice hex 1e-3", "region box block 0 6 0 4 -0.5 0.5", "create_box 1 box",
          "create_atoms 1 box", "set group all diameter 1e-3", "set group all mass 2e-3",
          "pair_style dem/latticebond bondlog dem_test_bonds.txt", "pair_coeff 1 1 1e9 0.5",
          "run 0 post no"});
  const int natoms = (int) L.atom()->natoms;
  std::ifstream in("dem_test_bonds.txt");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("# bonds of pair dem/latticebond", 0), 0u);
  std::vector<int> count(natoms + 1, 0);
  long lo = 0, hi = 0, plo = -1, phi = -1, lines = 0;
  double r0 = 0.0;
  while (in >> lo >> hi >> r0) {
    lines++;
    EXPECT_LT(lo, hi);
    EXPECT_TRUE(lo > plo || (lo == plo && hi > phi));    // sorted, no duplicates
    plo = lo;
    phi = hi;
    EXPECT_NEAR(r0, 1e-3, 1e-12);
    count[lo]++;
    count[hi]++;
  }
  EXPECT_EQ(lines, 3 * natoms);
  for (int i = 1; i <= natoms; i++) EXPECT_EQ(count[i], 6) << "atom " << i;
}

// a run split by a restart, with bonds already broken, matches the unbroken run. Undamped: a
// velocity-dependent force (the dashpot) at the restart's setup sees full-step velocities where
// the unbroken run saw half-step ones (velocity Verlet in LAMMPS; GRANULAR has the same), which
// moves the damped trajectory by about 1e-8 relative; see the doc page.
TEST(DEMLattice, RestartWithBrokenBondsMatches)
{
  const std::string file = "sphdem_dem_restart.bin";
  auto setup = [](Lammps &L) {
    L.cmds({"units si",
            "dimension 2",
            "atom_style sphere",
            "atom_modify map array",
            "boundary f f p",
            "comm_modify vel yes",
            "lattice hex 1e-3",
            "region box block -1 13 -1 8 -0.5 0.5",
            "create_box 1 box",
            "region lat block 0 12 0 7 -0.5 0.5",
            "create_atoms 1 region lat",
            "set group all diameter 1e-3",
            "set group all mass 2e-3",
            "pair_style dem/latticebond",
            "pair_coeff 1 1 1e9 0.002",
            "region lft block INF 1.2 INF INF INF INF",
            "region rgt block 10.8 INF INF INF INF INF",
            "group lft region lft",
            "group rgt region rgt",
            "group mid subtract all lft rgt",
            "fix pull rgt move linear 0.1 0 0 units box",
            "fix hold lft move linear 0 0 0 units box",
            "fix nve mid nve",
            "compute cp all pair dem/latticebond",
            "timestep 2e-7"});
  };
  auto state = [](Lammps &L) {
    std::vector<double> s(2 * L.atom()->natoms);
    for (int i = 0; i < L.atom()->nlocal; i++) {
      s[2 * (L.atom()->tag[i] - 1)] = L.atom()->x[i][0];
      s[2 * (L.atom()->tag[i] - 1) + 1] = L.atom()->v[i][0];
    }
    return s;
  };
  std::vector<double> whole, split;
  double broken_whole = 0.0, broken_mid = 0.0, broken_split = 0.0;
  {
    Lammps L;
    setup(L);
    L.cmd("run 4000 post no");
    whole = state(L);
    broken_whole = L.eval("c_cp[2]");
  }
  {
    Lammps L;
    setup(L);
    L.cmd("run 1500 post no");
    broken_mid = L.eval("c_cp[2]");
    L.cmd("write_restart " + file);
  }
  {
    Lammps L;
    L.cmd("read_restart " + file);
    L.cmds({"comm_modify vel yes", "region lft block INF 1.2 INF INF INF INF",
            "region rgt block 10.8 INF INF INF INF INF",
            "fix pull rgt move linear 0.1 0 0 units box",
            "fix hold lft move linear 0 0 0 units box", "fix nve mid nve",
            "compute cp all pair dem/latticebond"});
    L.cmd("run 2500 post no");
    split = state(L);
    broken_split = L.eval("c_cp[2]");
  }
  std::remove(file.c_str());
  EXPECT_GT(broken_mid, 0.0) << "the test needs bonds broken before the restart";
  EXPECT_EQ(broken_split, broken_whole);
  double worst = 0.0;
  for (size_t k = 0; k < whole.size(); k++)
    worst = std::max(worst, std::fabs(whole[k] - split[k]) / ((k % 2) ? 1e-2 : 1e-2));
  EXPECT_LT(worst, 1e-10);
}

TEST(DEMInput, BadInputGivesClearErrors)
{
  struct Case {
    const char *what;
    std::vector<std::string> replace;    // appended after the base deck's pair lines
    const char *expect;
  };
  auto base = [](const std::string &pair, const std::string &coeff) {
    auto c = two_disks(pair, coeff);
    c.resize(14);
    return c;
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {base("dem/latticebond", "0 0.01"), "stiffness k must be > 0"},
      {base("dem/latticebond", "-1e6 0.01"), "stiffness k must be > 0"},
      {base("dem/latticebond", "1e6 0"), "breaking strain eps_b must be > 0"},
      {base("dem/latticebond", "1e6 -0.1"), "breaking strain eps_b must be > 0"},
      {base("dem/latticebond", "1e6"), "Incorrect args for pair_coeff dem/latticebond"},
      {base("dem/latticebond", "1e6 0.01 damp -1"), "damp must be >= 0"},
      {base("dem/latticebond", "1e6 0.01 foo 1"), "Unknown pair_coeff dem/latticebond keyword"},
      {base("dem/latticebond r0 middle", "1e6 0.01"), "r0 must be sum or initial"},
      {base("dem/latticebond limits exact", "1e6 0.01"), "limits must be rule or derived"},
      {base("dem/latticebond lanczos 1", "1e6 0.01"), "lanczos must be from 2 to 1000"},
      {base("dem/latticebond tolerance -1", "1e6 0.01"), "tolerance must be >= 0"},
      {base("dem/latticebond maxbond 0", "1e6 0.01"), "maxbond must be in 1..64"},
      {base("dem/latticebond bogus 1", "1e6 0.01"), "Unknown pair_style dem/latticebond keyword"},
      // issue 17: two damping keywords on one line (the last one won silently)
      {base("dem/latticebond", "1e6 0.01 damp 1 zeta 0.5"),
       "give one damping keyword, 'damp A' or 'zeta z'; got two: damp 1 and zeta 0.5"},
      {base("dem/latticebond", "1e6 0.01 zeta 0.5 zeta 0.1"), "got two: zeta 0.5 and zeta 0.1"},
      {base("dem/latticebond store/local brk 0", "1e6 0.01"), "store/local N must be >= 1"},
  };
  for (const auto &c : cases) {
    auto cmds = c.first;
    cmds.push_back("run 0 post no");
    const std::string err = error_of(cmds);
    EXPECT_NE(err.find(c.second), std::string::npos)
        << "expected '" << c.second << "', got '" << err << "'";
  }
  // issue 17: a disk of radius 0 (it ran without an error)
  {
    auto cmds = two_disks();
    cmds.insert(cmds.begin() + 12, "set atom 2 diameter 0");
    cmds.push_back("run 0 post no");
    const std::string err = error_of(cmds);
    EXPECT_NE(err.find("atom 2 (type 1) has radius 0; every disk needs a radius > 0"),
              std::string::npos)
        << err;
  }
  // no radius (atom_style atomic)
  {
    auto cmds = two_disks();
    cmds[2] = "atom_style atomic";
    cmds[10] = "mass 1 1e-3";
    cmds[11] = "print skip";
    cmds.push_back("run 0 post no");
    EXPECT_NE(error_of(cmds).find("needs per-atom radius and mass"), std::string::npos);
  }
  // no atom map
  {
    auto cmds = two_disks();
    cmds[3] = "print nomap";
    cmds.push_back("run 0 post no");
    EXPECT_NE(error_of(cmds).find("needs an atom map"), std::string::npos);
  }
  // damping without ghost velocities
  {
    auto cmds = two_disks("dem/latticebond", "1e6 0.01 zeta 0.5");
    cmds[5] = "print novel";
    cmds.push_back("run 0 post no");
    EXPECT_NE(error_of(cmds).find("comm_modify vel yes"), std::string::npos);
  }
  // walls
  const std::vector<std::pair<std::string, std::string>> walls = {
      {"fix w all wall/dem 0 xlo 0", "stiffness k_w must be > 0"},
      {"fix w all wall/dem 1e6", "need k_w and at least one"},
      {"fix w all wall/dem 1e6 xmid 0", "expected a wall side"},
      {"fix w all wall/dem 1e6 zlo 0", "in a 2D simulation"},
      {"fix w all wall/dem 1e6 xlo 0 xlo 1", "given twice"},
      {"fix w all wall/dem 1e6 xlo 0 force 1", "needs a gain"},
      {"fix w all wall/dem 1e6 xlo 0 force -1 gain 1", "must be >= 0"},
      {"fix w all wall/dem 1e6 xlo 0 velocity 1 force 1 gain 1", "cannot have both"},
      {"fix w all wall/dem 1e6 xlo 0 gain 1", "only for a force-controlled wall"},
      {"fix w all wall/dem 1e6 xlo 0 force v_nothere gain 1", "variable nothere"},
      {"fix w all wall/dem 1e6 xlo 0 ramp -1", "ramp time must be >= 0"},
      {"fix w all wall/dem 1e6 xlo 0 spin 1", "Unknown fix wall/dem keyword"},
  };
  for (const auto &w : walls) {
    auto cmds = two_disks();
    cmds.push_back(w.first);
    cmds.push_back("run 0 post no");
    const std::string err = error_of(cmds);
    EXPECT_NE(err.find(w.second), std::string::npos) << w.first << ": got '" << err << "'";
  }
  // a wall on a periodic dimension
  {
    auto cmds = two_disks();
    cmds[4] = "boundary p f p";
    cmds.push_back("fix w all wall/dem 1e6 xlo -4e-3");
    EXPECT_NE(error_of(cmds).find("periodic dimension"), std::string::npos);
  }
}

// 3D spheres: an fcc packing of touching spheres bonds 12 neighbours each; a stretched bond
// follows eq. 11 along an arbitrary direction
TEST(DEM3D, FccBondsAndForce)
{
  Lammps L;
  const double a = 1e-3 * std::sqrt(2.0);    // fcc cell: nearest-neighbour distance 1 mm
  L.cmds({"units si", "dimension 3", "atom_style sphere", "atom_modify map array", "boundary p p p",
          fmt::format("lattice fcc {}", a), "region box block 0 4 0 4 0 4", "create_box 1 box",
          "create_atoms 1 box", "set group all diameter 1e-3", "set group all density 2700",
          "pair_style dem/latticebond", "pair_coeff 1 1 1e9 0.5",
          "compute cp all pair dem/latticebond", "run 0 post no"});
  EXPECT_EQ(L.eval("c_cp[1]"), 6.0 * L.atom()->natoms);    // 12 bonds per atom, each shared
  EXPECT_NEAR(L.eval("pe"), 0.0, 1e-20);    // round-off of the lattice distances (K d^2 ~ 5e-7 J)
  // stretch one bond: move atom 1 away from its neighbours along (1,2,2)/3 by 1e-6 m; the net
  // force on it is the sum over its 12 bonds, and the total force on all atoms vanishes
  L.cmd("displace_atoms all move 0 0 0 units box");
  L.cmd("group one id 1");
  L.cmd("displace_atoms one move 3.333333333333333e-7 6.666666666666666e-7 6.666666666666666e-7 "
        "units box");
  L.cmd("run 0 post no");
  L.cmd("variable fx equal fcm(all,x)");
  L.cmd("variable fy equal fcm(all,y)");
  EXPECT_NEAR(L.var("fx"), 0.0, 1e-12);
  EXPECT_NEAR(L.var("fy"), 0.0, 1e-12);
  // small displacement d of one atom in an fcc lattice with springs K: restoring force
  // F = -4 K d (sum over 12 bonds of (e.d) e = 4 d); K = k (r_i + r_j)/2 = 1e9 * 5e-4
  const double K = 1e9 * 5e-4, d = 1e-6;
  const int i = L.atom()->map(1);
  const double fmag =
      std::sqrt(L.atom()->f[i][0] * L.atom()->f[i][0] + L.atom()->f[i][1] * L.atom()->f[i][1] +
                L.atom()->f[i][2] * L.atom()->f[i][2]);
  EXPECT_NEAR(fmag, 4.0 * K * d, 1e-3 * 4.0 * K * d);
  EXPECT_LT(L.atom()->f[i][0], 0.0);
}

TEST(DEMInput, MissingCoefficientsAndWallRestart)
{
  // a type pair without coefficients
  auto cmds = two_disks();
  cmds[7] = "create_box 2 box";
  cmds.push_back("run 0 post no");
  EXPECT_NE(error_of(cmds).find("All pair coeffs are not set"), std::string::npos);

  // a force-controlled wall split by a restart continues from its saved position
  const std::string file = "sphdem_wall_restart.bin";
  auto deck = [](Lammps &L) {
    L.cmds({"units si", "dimension 2", "atom_style sphere", "atom_modify map array",
            "boundary f f p", "comm_modify vel yes", "lattice hex 1e-3",
            "region box block -2 10 -2 8 -0.5 0.5", "create_box 1 box",
            "region lat block 0 8 0 5.99 -0.5 0.5", "create_atoms 1 region lat",
            "set group all diameter 1e-3", "set group all mass 2e-3", "pair_style dem/latticebond",
            "pair_coeff 1 1 1e9 0.5", "timestep 1e-6"});
  };
  auto walls = [](Lammps &L) {
    L.cmds({"fix nve all nve", "fix w all wall/dem 5e6 ylo -5e-4 yhi 1.05e-2 force 2.0 gain 1e-4"});
  };
  double pos_whole = 0.0, pos_split = 0.0;
  {
    Lammps L;
    deck(L);
    walls(L);
    L.cmd("run 400 post no");
    pos_whole = L.eval("f_w[3]");
  }
  {
    Lammps L;
    deck(L);
    walls(L);
    L.cmd("run 200 post no");
    L.cmd("write_restart " + file);
  }
  {
    Lammps L;
    L.cmd("read_restart " + file);
    walls(L);
    L.cmd("run 200 post no");
    pos_split = L.eval("f_w[3]");
  }
  std::remove(file.c_str());
  EXPECT_NE(pos_whole, 1.05e-2);    // the servo moved the wall
  EXPECT_NEAR(pos_split, pos_whole, 1e-15);
}

// a repeated pair_style command reuses the style: its keywords start from the defaults again,
// so 'bonds no' while a packing relaxes, then 'pair_style dem/latticebond' forms the bonds
TEST(DEMBond, RepeatedPairStyleResetsKeywords)
{
  Lammps L;
  auto cmds = two_disks("dem/latticebond bonds no");
  L.cmds(cmds);
  L.cmd("run 0 post no");
  EXPECT_EQ(L.eval("c_cp[1]"), 0.0);
  L.cmd("pair_style dem/latticebond");
  L.cmd("pair_coeff 1 1 1e6 0.01");
  L.cmd("run 0 post no");
  EXPECT_EQ(L.eval("c_cp[1]"), 1.0);
}

// a repeated pair_style with another breaklog name writes the breaks to the new file
TEST(DEMBond, RepeatedPairStyleSwitchesBreaklog)
{
  Lammps L;
  L.cmds(two_disks("dem/latticebond breaklog dem_test_log_a.txt"));
  L.cmd("timestep 1.1e-6");
  L.cmd("run 0 post no");
  L.cmd("pair_style dem/latticebond breaklog dem_test_log_b.txt");
  L.cmd("pair_coeff 1 1 1e6 0.01");
  L.cmds({"group right id 2", "group left id 1", "fix mv right move linear 1e-3 0 0 units box",
          "fix mvl left move linear -1e-3 0 0 units box"});
  L.cmd("run 4600 post no");
  ASSERT_EQ(L.eval("c_cp[2]"), 1.0);
  auto records = [](const char *name) {
    std::ifstream in(name);
    std::string line;
    int n = 0;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') n++;
    return n;
  };
  EXPECT_EQ(records("dem_test_log_a.txt"), 0);
  EXPECT_EQ(records("dem_test_log_b.txt"), 1);
  std::remove("dem_test_log_a.txt");
  std::remove("dem_test_log_b.txt");
}

// the DEM time-step check at setup: limit 0.2 sqrt(m_min/k_ij) (sqrt(1 + zeta^2) - zeta), with
// k_ij = 500 N/m, m = 1e-3 kg/m: 2.828e-4 s undamped, 1.748e-4 s at zeta = 0.5; a warning only
// above it, and only for particles integrated by their forces (not fix move)
TEST(DEMBond, TimestepCheckWarnsAboveTheDampedLimit)
{
  auto logged = [](const std::string &coeff, const std::string &fix, double dt) {
    Lammps L;
    L.cmds(two_disks("dem/latticebond", coeff));
    L.cmds({"log dem_test_limit.log", fix, fmt::format("timestep {}", dt), "run 0 post no",
            "log none"});
    std::ifstream in("dem_test_limit.log");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::remove("dem_test_limit.log");
    return text;
  };
  const std::string nve = "fix nve all nve", mv = "fix mv all move linear 0 0 0 units box";
  std::string t = logged("1e6 0.01", nve, 2.0e-4);
  EXPECT_NE(t.find("DEM limit 0.0002828"), std::string::npos) << t;
  EXPECT_EQ(t.find("WARNING"), std::string::npos) << t;
  t = logged("1e6 0.01", nve, 3.0e-4);
  EXPECT_NE(t.find("WARNING: Pair dem/latticebond: timestep"), std::string::npos) << t;
  t = logged("1e6 0.01 zeta 0.5", nve, 2.0e-4);
  EXPECT_NE(t.find("DEM limit 0.0001748"), std::string::npos) << t;
  EXPECT_NE(t.find("WARNING"), std::string::npos) << t;
  t = logged("1e6 0.01 zeta 0.5", nve, 1.7e-4);
  EXPECT_EQ(t.find("WARNING"), std::string::npos) << t;
  t = logged("1e6 0.01", mv, 3.0e-4);
  EXPECT_EQ(t.find("WARNING"), std::string::npos) << t;
  EXPECT_EQ(t.find("DEM limit"), std::string::npos) << t;
}

// limits derived: the DEM limit from the linearised forces (Lanczos on M^-1 K, the damping ratio
// of its top mode), against closed forms. Two disks (k_ij = 500 N/m, m = 1e-3 kg/m): the pair
// mode omega = sqrt(2 k_ij/m) = 1000 1/s, so 2/omega = 2e-3 s, and with one disk held (fix move
// on it) omega = sqrt(k_ij/m); with the ratio dashpot zeta on the bond the pair mode has ratio
// zeta: 2 (sqrt(1 + zeta^2) - zeta)/omega
namespace {
double dem_limit_of(Lammps &L)
{
  int dim = -1;
  auto *p = (double *) L.lmp->force->pair->extract("dem_limit", dim);
  return p ? *p : -1.0;
}
}    // namespace

TEST(DEMBond, DerivedLimitOfTwoDisks)
{
  {
    Lammps L;
    L.cmds(two_disks("dem/latticebond limits derived", "1e6 0.01"));
    L.cmds({"fix nve all nve", "timestep 1e-4", "run 0 post no"});
    EXPECT_NEAR(dem_limit_of(L), 2.0e-3, 1e-9 * 2.0e-3);
  }
  {
    Lammps L;
    // damp_bonds yes: the disks touch exactly (r = r_i + r_j), where the touching pairs'
    // dashpot switches off, so the bond's own dashpot is what damps the linearised mode
    L.cmds(two_disks("dem/latticebond damp_bonds yes limits derived", "1e6 0.01 zeta 0.5"));
    L.cmds({"fix nve all nve", "timestep 1e-4", "run 0 post no"});
    const double expect = 2.0 * (std::sqrt(1.25) - 0.5) / 1000.0;
    EXPECT_NEAR(dem_limit_of(L), expect, 1e-6 * expect);
  }
  {
    Lammps L;
    L.cmds(two_disks("dem/latticebond limits derived", "1e6 0.01"));
    L.cmds({"group one id 2", "group held id 1", "fix nve one nve",
            "fix mv held move linear 0 0 0 units box", "timestep 1e-4", "run 0 post no"});
    EXPECT_NEAR(dem_limit_of(L), 2.0 / std::sqrt(KIJ / M), 1e-9 * 2.0 / std::sqrt(KIJ / M));
  }
  {
    // the rule of thumb without the keyword: 0.2 sqrt(m/k_ij)
    Lammps L;
    L.cmds(two_disks("dem/latticebond", "1e6 0.01"));
    L.cmds({"fix nve all nve", "timestep 1e-4", "run 0 post no"});
    EXPECT_NEAR(dem_limit_of(L), 0.2 * std::sqrt(M / KIJ), 1e-12);
  }
}

// a periodic hexagonal lattice (spacing a = 1 mm, nearest-neighbour bonds k_ij = k a/2 = 5e5 N/m,
// m = 2e-3 kg/m): the dynamical matrix sum_j k_ij e e^T (1 - cos q.r_j)/m has its largest
// eigenvalue 6 k_ij/m at q = (2 pi/a, 0), a wave vector of the 12 x 7 cell box, so the limit is
// 2/sqrt(6 k_ij/m). With the ratio dashpot the damping is proportional to the stiffness
// (C = (c/k_ij) K at rest), so that mode's ratio is zeta sqrt(6 k_ij/m) / sqrt(2 k_ij/m) =
// zeta sqrt(3). The derivation changes nothing: a run with it and one without end bitwise equal
TEST(DEMLattice, DerivedLimitOfAPeriodicHexLattice)
{
  auto lattice = [](const std::string &style, const std::string &coeff) {
    auto c = hex_lattice(style, coeff);
    c.emplace_back("timestep 1e-6");
    return c;
  };
  const double omega = std::sqrt(6.0 * 5.0e5 / 2.0e-3);
  for (const double zeta : {0.0, 0.3, 1.0}) {
    const std::string coeff = zeta > 0.0 ? fmt::format("1e9 0.5 zeta {}", zeta) : "1e9 0.5";
    Lammps L;
    L.cmds(lattice("dem/latticebond damp_bonds yes limits derived", coeff));
    L.cmd("run 0 post no");
    const double z = zeta * std::sqrt(3.0);
    const double expect = 2.0 * (std::sqrt(1.0 + z * z) - z) / omega;
    EXPECT_NEAR(dem_limit_of(L), expect, 1e-4 * expect) << "zeta " << zeta;
    EXPECT_LE(dem_limit_of(L), expect * (1.0 + 1e-9)) << "zeta " << zeta;
  }
  std::vector<double> xs[2];
  for (int derived = 0; derived < 2; derived++) {
    Lammps L;
    L.cmds(
        lattice(std::string("dem/latticebond damp_bonds yes") + (derived ? " limits derived" : ""),
                "1e9 0.5 zeta 0.3"));
    L.cmds({"run 200 post no", "run 200 post no"});
    for (int i = 0; i < L.atom()->nlocal; i++)
      for (int d = 0; d < 2; d++) xs[derived].push_back(L.atom()->x[i][d]);
  }
  EXPECT_EQ(xs[0], xs[1]);
}
