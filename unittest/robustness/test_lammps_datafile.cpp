// Robustness (issue 8): what survives write_data / read_data. Per-atom x, v, omega, image flags,
// type, radius, rho, esph and cv come back bitwise for atom_style hybrid sphere sph (the
// per-atom mass through the data file's density column, to round-off); the bond lists of pair
// dem/latticebond are not in data files (doc/pair_dem_latticebond.rst, Restart info): a deck
// that reads one forms its bonds anew at its first run, from the positions, with no broken
// bonds counted. Runs on any number of MPI ranks (every value is gathered by atom ID).

#include "lammps_fixture.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "lmptype.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using LAMMPS_NS::imageint;
using SPHDEMTest::Lammps;

namespace {

// per-atom columns gathered by atom ID on every rank
enum { X0, X1, X2, V0, V1, V2, W0, W1, W2, RHO, RAD, MASS, ESPH, CV, TYPE, IMG, NCOL };
const char *const COLNAME[NCOL] = {"x",  "y",   "z",      "vx",    "vy",   "vz", "wx",   "wy",
                                   "wz", "rho", "radius", "rmass", "esph", "cv", "type", "image"};

std::vector<double> gather(Lammps &L)
{
  LAMMPS_NS::Atom *a = L.atom();
  const auto n = (size_t) a->natoms;
  std::vector<double> local(n * NCOL, 0.0), all(n * NCOL, 0.0);
  for (int i = 0; i < a->nlocal; i++) {
    double *r = &local[(size_t) (a->tag[i] - 1) * NCOL];
    for (int d = 0; d < 3; d++) {
      r[X0 + d] = a->x[i][d];
      r[V0 + d] = a->v[i][d];
      r[W0 + d] = a->omega[i][d];
    }
    r[RHO] = a->rho ? a->rho[i] : 0.0;    // atom_style sphere has no SPH fields
    r[RAD] = a->radius[i];
    r[MASS] = a->rmass[i];
    r[ESPH] = a->esph ? a->esph[i] : 0.0;
    r[CV] = a->cv ? a->cv[i] : 0.0;
    r[TYPE] = a->type[i];
    r[IMG] = (double) a->image[i];
  }
  MPI_Allreduce(local.data(), all.data(), (int) all.size(), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

int me()
{
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

void remove_file(const std::string &file)
{
  MPI_Barrier(MPI_COMM_WORLD);
  if (me() == 0) std::remove(file.c_str());
}

}    // namespace

// a mixed fluid + DEM system that has moved (periodic crossings: image flags), with densities,
// radii, masses, spins and SPH energies all different from particle to particle
TEST(DataFile, HybridSphereSphRoundTrip)
{
  const std::string file = "sphdem_robustness_roundtrip.data";
  std::vector<double> before, after;
  {
    Lammps L;
    L.cmds({"units si",
            "dimension 2",
            "atom_style hybrid sphere sph",
            "atom_modify map array",
            "boundary p p p",
            "comm_modify vel yes",
            "neighbor 3e-4 bin",
            "region box block 0 12e-3 0 12e-3 -5e-4 5e-4",
            "create_box 2 box",
            "lattice sq 1e-3 origin 0.5 0.5 0",
            "create_atoms 1 box",
            "region blk block 4e-3 8e-3 4e-3 8e-3 INF INF units box",
            "set region blk type 2",
            "group fluid type 1",
            "group dem type 2",
            "mass * 1e-3",
            "variable hsh atom sin(12.9898*x/1e-3+78.233*y/1e-3)*43758.5453",
            "variable frac atom v_hsh-floor(v_hsh)",
            "variable dia atom 1e-3*(0.9+0.1*v_frac)",
            "set group fluid diameter 1e-3",
            "set group dem diameter v_dia",
            "set group fluid mass 1e-3",
            "set group dem density/disc 2700",
            "variable rn atom 1000*(1+1e-3*(v_frac-0.5))",
            "set group all sph/rho v_rn",
            "variable e atom 1+v_frac",
            "set group all sph/e v_e",
            "set group all sph/cv 4.2e3",
            "set group dem omega 0 0 3.0",
            "pair_style hybrid/overlay sph-dem/coupled dem/latticebond",
            "pair_coeff 1 1 sph-dem/coupled 1000 10 1.0 1e-3",
            "pair_coeff 2 2 sph-dem/coupled 1000 10 1.0 1e-3 virtual mass 1e-3",
            "pair_coeff 1 2 sph-dem/coupled dem 1e6",
            "pair_coeff 2 2 dem/latticebond 1e6 0.5",
            "velocity all set 2.0 1.0 0.0 units box",
            "fix int all sph/predcorr check none",
            "timestep 2e-5",
            "run 100 post no"});
    before = gather(L);
    L.cmd("write_data " + file);
  }
  {
    Lammps L;
    L.cmds({"units si", "dimension 2", "atom_style hybrid sphere sph", "atom_modify map array",
            "read_data " + file});
    after = gather(L);
  }
  remove_file(file);
  ASSERT_EQ(before.size(), after.size());
  const size_t n = before.size() / NCOL;
  ASSERT_GT(n, 0u);
  const auto img0 = (double) (((imageint) IMGMAX << IMG2BITS) | ((imageint) IMGMAX << IMGBITS) |
                              (imageint) IMGMAX);
  bool crossed = false;
  for (size_t k = 0; k < n; k++) crossed |= before[k * NCOL + IMG] != img0;
  EXPECT_TRUE(crossed) << "the test needs particles that crossed the periodic boundaries";
  // bitwise, except three columns that come back to round-off: LAMMPS writes rho and esph with
  // 16 significant digits (x and v with as many as they need), and the data file holds the
  // density m / (4/3 pi r^3) that read_data multiplies by the volume again
  std::string report;
  for (int c = 0; c < NCOL; c++) {
    const bool rounded = (c == RHO || c == ESPH || c == MASS);
    size_t ndiff = 0;
    double worst = 0.0;
    for (size_t k = 0; k < n; k++) {
      const double a = before[k * NCOL + c], b = after[k * NCOL + c];
      if (a == b) continue;
      ndiff++;
      worst = std::max(worst, std::fabs(a - b) / std::max(std::fabs(a), 1e-300));
    }
    if (rounded) {
      EXPECT_LT(worst, 1e-15) << COLNAME[c];
      report += fmt::format(" {} {:.2g} ({} atoms)", COLNAME[c], worst, ndiff);
    } else {
      EXPECT_EQ(ndiff, 0u) << COLNAME[c] << ": " << ndiff << " of " << n
                           << " atoms differ after write_data/read_data, by up to " << worst
                           << " relative";
    }
  }
  if (me() == 0)
    std::printf("[ robustness ] bitwise after read_data except, largest relative change:%s\n",
                report.c_str());
}

// bonds of a lattice pulled until some broke: after write_data/read_data the deck forms its
// bonds anew at its first run, between every pair within the gap tolerance of the positions it
// read (so a broken bond whose particles are still that close bonds again), with new rest
// lengths (r0 initial: at the distances read) and no broken bonds counted; the restart file is
// the way to keep them (DEMLattice.RestartWithBrokenBondsMatches)
TEST(DataFile, DEMBondsFormAnewFromPositions)
{
  const std::string file = "sphdem_robustness_bonds.data";
  const double tol = 0.01;    // pair_style dem/latticebond default tolerance
  double intact_before = 0.0, broken_before = 0.0, intact_after = 0.0, broken_after = 0.0;
  double pe_before = 0.0, pe_after = 0.0;
  std::vector<double> state;
  {
    Lammps L;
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
            "timestep 2e-7",
            "run 1500 post no"});
    intact_before = L.eval("c_cp[1]");
    broken_before = L.eval("c_cp[2]");
    L.cmd("run 0 post no");
    pe_before = L.eval("pe");
    state = gather(L);
    L.cmd("write_data " + file);
  }
  {
    Lammps L;
    L.cmds({"units si", "dimension 2", "atom_style sphere", "atom_modify map array",
            "comm_modify vel yes", "read_data " + file, "pair_style dem/latticebond r0 initial",
            "pair_coeff 1 1 1e9 0.002", "compute cp all pair dem/latticebond", "run 0 post no"});
    intact_after = L.eval("c_cp[1]");
    broken_after = L.eval("c_cp[2]");
    pe_after = L.eval("pe");
  }
  remove_file(file);
  ASSERT_GT(broken_before, 0.0) << "the test needs bonds broken before write_data";
  // the bonding rule of the doc page, applied to the positions in the data file
  const size_t n = state.size() / NCOL;
  long expect = 0;
  for (size_t i = 0; i < n; i++)
    for (size_t j = i + 1; j < n; j++) {
      const double *a = &state[i * NCOL], *b = &state[j * NCOL];
      const double dx = a[X0] - b[X0], dy = a[X1] - b[X1], dz = a[X2] - b[X2];
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double radsum = a[RAD] + b[RAD];
      if (r - radsum <= tol * 0.5 * radsum) expect++;
    }
  EXPECT_EQ(intact_after, (double) expect);
  EXPECT_EQ(broken_after, 0.0);
  // every intact bond was within the tolerance (eps_b 0.002 < tol/2), so none is lost
  EXPECT_GE(intact_after, intact_before);
  // new bonds, at the distances read (r0 initial): the stretched lattice is stress-free again
  EXPECT_GT(pe_before, 0.0);
  EXPECT_EQ(pe_after, 0.0);
  if (me() == 0)
    std::printf("[ robustness ] before write_data: %.0f intact, %.0f broken, pe %.3g; after "
                "read_data: %.0f formed (%.0f broken pairs bonded again), pe %.3g\n",
                intact_before, broken_before, pe_before, intact_after, intact_after - intact_before,
                pe_after);
}
