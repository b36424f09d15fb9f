// Fuzzing of the argument parsers of every SPHDEM style (issue 8): seeded random argument lists
// of keywords, numbers (negative, zero, huge, nan, inf) and junk. Every case must end in a
// clean LAMMPS error or a successful 'run 0' -- never a crash or a hang.

#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

using SPHDEMTest::Lammps;

namespace {

const std::vector<std::string> NUMBERS = {
    "0", "1", "-1",  "7", "1000", "1e-3", "-1e-3", "1e300", "-1e300", "nan", "inf", "-inf", "0.5",
    "2", "3", "1e9", "*", "1*2",  "2*",   "*1",    "abc",   "",       "v_x", "yes", "no"};

std::string pick(std::mt19937 &rng, const std::vector<std::string> &v)
{
  return v[std::uniform_int_distribution<size_t>(0, v.size() - 1)(rng)];
}

std::string args(std::mt19937 &rng, const std::vector<std::string> &words, int maxlen)
{
  const int n = std::uniform_int_distribution<int>(0, maxlen)(rng);
  std::string s;
  for (int k = 0; k < n; k++) {
    s += ' ';
    s += std::uniform_int_distribution<int>(0, 2)(rng) ? pick(rng, NUMBERS) : pick(rng, words);
  }
  return s;
}

// a small mixed box: fluid 1 and DEM 2, everything a style may ask for
const std::vector<std::string> BASE = {"units si",
                                       "dimension 2",
                                       "atom_style hybrid sphere sph",
                                       "atom_modify map array",
                                       "boundary f f p",
                                       "comm_modify vel yes",
                                       "region box block 0 8e-3 0 8e-3 -5e-4 5e-4",
                                       "create_box 2 box",
                                       "lattice sq 1e-3 origin 0.5 0.5 0",
                                       "create_atoms 1 box",
                                       "region blk block 3e-3 5e-3 3e-3 5e-3 INF INF units box",
                                       "set region blk type 2",
                                       "set group all diameter 1e-3",
                                       "set group all mass 1e-3",
                                       "set group all sph/rho 1000",
                                       "group fluid type 1",
                                       "group dem type 2",
                                       "variable x equal 1.0"};

// run one case: "" if it ran, else the LAMMPS error text (a crash ends the test binary)
std::string outcome(const std::vector<std::string> &extra)
{
  Lammps L;
  try {
    L.cmds(BASE);
    L.cmds(extra);
    L.cmd("run 0 post no");
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return std::string(e.what()).empty() ? std::string("(empty message)") : std::string(e.what());
  }
  return "";
}

void fuzz(const std::string &what, int ncases, unsigned seed,
          const std::function<std::vector<std::string>(std::mt19937 &)> &make)
{
  std::mt19937 rng(seed);
  int ran = 0, errors = 0;
  for (int c = 0; c < ncases; c++) {
    const auto cmds = make(rng);
    std::string all;
    for (const auto &l : cmds) all += l + " | ";
    const std::string err = outcome(cmds);
    if (err.empty()) {
      ran++;
    } else {
      errors++;
      // a clear LAMMPS error, not an empty or foreign exception text
      EXPECT_EQ(err.rfind("ERROR", 0), 0U) << what << " case " << c << ": " << all << " -> " << err;
    }
  }
  // both outcomes must occur, or the generator does not reach the parser's branches
  EXPECT_GT(ran, 0) << what;
  EXPECT_GT(errors, ncases / 4) << what;
  std::printf("fuzz %s: %d cases, %d ran, %d clean errors\n", what.c_str(), ncases, ran, errors);
}

}    // namespace

TEST(Fuzz, PairSPHQuinticViscous)
{
  const std::vector<std::string> kw = {
      "viscosity", "full", "morris",  "trace",     "stabilize", "boundary", "adami",  "paper",
      "fluid",     "dem",  "gravity", "repulsion", "gamma",     "motion",   "linear", "particle"};
  fuzz("sph/quintic/viscous", 500, 101, [&](std::mt19937 &rng) {
    // a valid material line, then a random one half the time
    std::vector<std::string> c = {"pair_style sph/quintic/viscous" + args(rng, kw, 6),
                                  "pair_coeff * * 1000 10 1 1e-3"};
    if (rng() % 2) c.push_back("pair_coeff" + args(rng, kw, 8));
    return c;
  });
}

TEST(Fuzz, PairDEMLatticeBond)
{
  const std::vector<std::string> kw = {"r0",    "sum",        "initial", "tolerance",
                                       "bonds", "damp_bonds", "maxbond", "breaklog",
                                       "damp",  "zeta",       "bond"};
  fuzz("dem/latticebond", 500, 202, [&](std::mt19937 &rng) {
    std::vector<std::string> c = {"pair_style dem/latticebond" + args(rng, kw, 6),
                                  "pair_coeff * * 1e6 0.1"};
    if (rng() % 2) c.push_back("pair_coeff" + args(rng, kw, 8));
    return c;
  });
}

TEST(Fuzz, PairSPHDEMCoupled)
{
  const std::vector<std::string> kw = {"sph",       "dem",    "virtual",  "mass",  "damp",
                                       "zeta",      "gamma",  "boundary", "adami", "dem",
                                       "viscosity", "morris", "motion",   "linear"};
  fuzz("sph-dem/coupled", 500, 303, [&](std::mt19937 &rng) {
    std::vector<std::string> c = {"pair_style sph-dem/coupled" + args(rng, kw, 5),
                                  "pair_coeff * * 1000 10 1 1e-3"};
    if (rng() % 2) c.push_back("pair_coeff" + args(rng, kw, 8));
    return c;
  });
}

TEST(Fuzz, FixSPHPredCorr)
{
  const std::vector<std::string> kw = {"move",    "check",  "warn",   "error",   "none",
                                       "yes",     "no",     "limits", "rule",    "derived",
                                       "lanczos", "1",      "60",     "-3",      "adapt",
                                       "dtmax",   "verlet", "dem",    "rederive"};
  fuzz("sph/predcorr", 400, 404, [&](std::mt19937 &rng) {
    return std::vector<std::string>{"pair_style sph/quintic/viscous",
                                    "pair_coeff * * 1000 10 1 1e-3",
                                    "fix f all sph/predcorr" + args(rng, kw, 6)};
  });
}

TEST(Fuzz, FixWallDEM)
{
  const std::vector<std::string> kw = {"xlo",  "xhi",   "ylo",  "yhi",  "zlo", "velocity",
                                       "ramp", "force", "gain", "vmax", "v_x", "v_nothere"};
  fuzz("wall/dem", 600, 505, [&](std::mt19937 &rng) {
    return std::vector<std::string>{"pair_style dem/latticebond", "pair_coeff * * 1e6 0.1",
                                    "fix w all wall/dem" + args(rng, kw, 10)};
  });
}
