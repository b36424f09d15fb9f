// Robustness (issues 8, 17): what survives write_data / read_data. Per-atom x, v, omega, image
// flags, type, radius, rho, esph and cv come back bitwise for atom_style hybrid sphere sph (the
// per-atom mass through the data file's density column, to round-off). The bond lists of pair
// dem/latticebond are in the data file too (header lines "N dembonds", "M broken dembonds",
// section DEMBonds), and read_data ... fix SPHDEM_DEM_BONDS dembonds DEMBonds restores them: a
// bonded, partly broken, confined block continues exactly like the unbroken run. Runs on any
// number of MPI ranks (every value is gathered by atom ID).

#include "lammps_fixture.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "lmptype.h"

#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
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
    L.cmds({"units si", "dimension 2", "atom_style hybrid sphere sph", "atom_modify map array",
            "boundary p p p", "comm_modify vel yes", "neighbor 3e-4 bin",
            "region box block 0 12e-3 0 12e-3 -5e-4 5e-4", "create_box 2 box",
            "lattice sq 1e-3 origin 0.5 0.5 0", "create_atoms 1 box",
            "region blk block 4e-3 8e-3 4e-3 8e-3 INF INF units box", "set region blk type 2",
            "group fluid type 1", "group dem type 2", "mass * 1e-3",
            "variable hsh atom sin(12.9898*x/1e-3+78.233*y/1e-3)*43758.5453",
            "variable frac atom v_hsh-floor(v_hsh)", "variable dia atom 1e-3*(0.9+0.1*v_frac)",
            "set group fluid diameter 1e-3", "set group dem diameter v_dia",
            "set group fluid mass 1e-3", "set group dem density/disc 2700",
            "variable rn atom 1000*(1+1e-3*(v_frac-0.5))", "set group all sph/rho v_rn",
            "variable e atom 1+v_frac", "set group all sph/e v_e", "set group all sph/cv 4.2e3",
            "set group dem omega 0 0 3.0",
            // bonds no: this test is about the per-atom columns (bonds: DEMBondsSurviveRoundTrip)
            "pair_style hybrid/overlay sph-dem/coupled dem/latticebond bonds no",
            "pair_coeff 1 1 sph-dem/coupled 1000 10 1.0 1e-3",
            "pair_coeff 2 2 sph-dem/coupled 1000 10 1.0 1e-3 virtual mass 1e-3",
            "pair_coeff 1 2 sph-dem/coupled dem 1e6", "pair_coeff 2 2 dem/latticebond 1e6 0.5",
            "velocity all set 2.0 1.0 0.0 units box", "fix int all sph/predcorr check none",
            "timestep 2e-5", "run 100 post no"});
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

// a bonded block, partly broken and confined between two fixed walls, its left edge held, the
// rest moving apart at the velocity of a ramp: N/2 steps, write_data, then in a new LAMMPS
// create_box + pair_style + read_data ... add merge fix SPHDEM_DEM_BONDS dembonds DEMBonds and
// N/2 steps again, against N steps in one run. The diameters are short decimals and the masses
// are set from them in both runs (write_data keeps 16 digits of a diameter or a density, x and v
// in full), reneighbouring is every step, atoms are not sorted and nothing is damped (as for the
// bitwise restart test, robustness.cmake: a new run's setup evaluates velocity-dependent forces
// at v(n), the unbroken run at v(n - 1/2)): then every position, velocity, bond count and break
// agrees bitwise.
namespace {
std::vector<std::string> block_box()
{
  return {"units si",
          "dimension 2",
          "atom_style sphere",
          "atom_modify map array",
          "atom_modify sort 0 0.0",
          "boundary f f p",
          "comm_modify vel yes",
          "neigh_modify every 1 delay 0 check no",
          "region box block -2e-3 20e-3 -2e-3 9e-3 -5e-4 5e-4",
          "create_box 1 box"};
}

std::vector<std::string> block_dynamics()
{
  return {"pair_coeff 1 1 1e9 0.003",
          "set group all density/disc 2700",
          "region lft block INF 1.2e-3 INF INF INF INF units box",
          "group lft region lft",
          "group free subtract all lft",
          "fix hold lft move linear 0 0 0 units box",
          "fix nve free nve",
          "fix w free wall/dem 1e7 ylo -0.4e-3 yhi 6.46e-3",
          "compute cp all pair dem/latticebond",
          "timestep 2e-8"};
}

struct BlockState {
  std::vector<double> atoms;    // gather() columns
  double intact = 0.0, broken = 0.0;
  std::vector<std::string> breaks;    // break-log records after the header
};

std::vector<std::string> break_records(const std::string &file)
{
  std::vector<std::string> out;
  if (me() != 0) return out;
  FILE *fp = fopen(file.c_str(), "r");
  if (!fp) return out;
  char line[512];
  while (fgets(line, sizeof(line), fp))
    if (line[0] != '#') out.emplace_back(line);
  fclose(fp);
  return out;
}
}    // namespace

TEST(DataFile, DEMBondsSurviveRoundTrip)
{
  const std::string file = "sphdem_robustness_bonds.data";
  const int half = 400;
  auto build = [](Lammps &L, const std::string &log) {
    L.cmds(block_box());
    L.cmds({"lattice hex 1e-3", "region lat block 0 14 0 7 -0.5 0.5", "create_atoms 1 region lat",
            "set group all diameter 1e-3", "variable s atom (id%3)==1", "variable t atom (id%3)==2",
            "group s variable s", "group t variable t", "set group s diameter 9.5e-4",
            "set group t diameter 9e-4",
            "pair_style dem/latticebond r0 initial tolerance 0.1 breaklog " + log});
    L.cmds(block_dynamics());
    L.cmd("velocity free ramp vx 0.0 2.0 x 1.2e-3 13.5e-3 units box");
  };
  BlockState whole, split;
  double broken_mid = 0.0;
  {
    Lammps L;
    build(L, "sphdem_bonds_whole.txt");
    L.cmd(fmt::format("run {} post no", 2 * half));
    whole.atoms = gather(L);
    whole.intact = L.eval("c_cp[1]");
    whole.broken = L.eval("c_cp[2]");
  }
  {
    Lammps L;
    build(L, "sphdem_bonds_first.txt");
    L.cmd(fmt::format("run {} post no", half));
    broken_mid = L.eval("c_cp[2]");
    L.cmd("write_data " + file);
  }
  {
    Lammps L;
    L.cmds(block_box());
    L.cmd("pair_style dem/latticebond r0 initial tolerance 0.1 breaklog sphdem_bonds_second.txt");
    L.cmd("read_data " + file + " add merge fix SPHDEM_DEM_BONDS dembonds DEMBonds");
    L.cmd(fmt::format("reset_timestep {} time {}", half, half * 2e-8));
    L.cmds(block_dynamics());
    L.cmd(fmt::format("run {} post no", half));
    split.atoms = gather(L);
    split.intact = L.eval("c_cp[1]");
    split.broken = L.eval("c_cp[2]");
  }
  MPI_Barrier(MPI_COMM_WORLD);
  whole.breaks = break_records("sphdem_bonds_whole.txt");
  const auto first = break_records("sphdem_bonds_first.txt");
  split.breaks = break_records("sphdem_bonds_second.txt");
  remove_file(file);
  for (const char *f :
       {"sphdem_bonds_whole.txt", "sphdem_bonds_first.txt", "sphdem_bonds_second.txt"})
    remove_file(f);

  ASSERT_GT(broken_mid, 0.0) << "the test needs bonds broken before write_data";
  ASSERT_GT(whole.broken, broken_mid) << "the test needs bonds broken after write_data";
  EXPECT_EQ(split.intact, whole.intact);
  EXPECT_EQ(split.broken, whole.broken) << "the broken count comes back from the header";
  ASSERT_EQ(split.atoms.size(), whole.atoms.size());
  const size_t n = whole.atoms.size() / NCOL;
  size_t ndiff = 0;
  for (size_t k = 0; k < n; k++)
    for (int c : {X0, X1, V0, V1})
      if (whole.atoms[k * NCOL + c] != split.atoms[k * NCOL + c]) ndiff++;
  EXPECT_EQ(ndiff, 0u) << "positions and velocities after the round trip differ from the "
                          "unbroken run";
  if (me() == 0) {
    // the breaks: the first half's and the continued run's records together are the whole run's
    std::vector<std::string> joined = first;
    joined.insert(joined.end(), split.breaks.begin(), split.breaks.end());
    EXPECT_EQ(joined, whole.breaks);
    std::printf("[ robustness ] write_data at step %d with %.0f bonds broken; the continued run "
                "breaks %.0f more, %zu records, positions and velocities of %zu atoms bitwise\n",
                half, broken_mid, whole.broken - broken_mid, whole.breaks.size(), n);
  }
}

// a data file with bonds names its atoms; read_data of a file whose DEMBonds section names an
// atom that is not in the file, or without the fix keyword, stops with a clear ERROR
TEST(DataFile, DEMBondsSectionErrors)
{
  const std::string file = "sphdem_robustness_bonds_bad.data";
  {
    Lammps L;
    L.cmds(block_box());
    L.cmds({"create_atoms 1 single 0 0 0 units box", "create_atoms 1 single 1e-3 0 0 units box",
            "set group all diameter 1e-3", "set group all mass 1e-3", "pair_style dem/latticebond",
            "pair_coeff 1 1 1e6 0.01", "run 0 post no", "write_data " + file});
  }
  MPI_Barrier(MPI_COMM_WORLD);
  // the file as written reads back; a copy whose section names atom 7 does not
  std::string text;
  if (me() == 0) {
    FILE *fp = fopen(file.c_str(), "r");
    char buf[4096];
    size_t nr;
    while ((nr = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, nr);
    fclose(fp);
    const size_t pos = text.rfind("\n2 1 ");
    ASSERT_NE(pos, std::string::npos) << text;
    text.replace(pos, 6, "\n7 1 ");
    fp = fopen((file + ".bad").c_str(), "w");
    fputs(text.c_str(), fp);
    fclose(fp);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  auto reader = [&](const std::string &f, const std::string &fixkw) {
    auto c = block_box();
    c.push_back("pair_style dem/latticebond");
    c.push_back("read_data " + f + " add merge" + fixkw);
    c.push_back("pair_coeff 1 1 1e6 0.01");
    c.push_back("compute cp all pair dem/latticebond");
    c.push_back("run 0 post no");
    return c;
  };
  const std::string fixkw = " fix SPHDEM_DEM_BONDS dembonds DEMBonds";
  {
    Lammps L;
    L.cmds(reader(file, fixkw));
    EXPECT_EQ(L.eval("c_cp[1]"), 1.0);
  }
  const std::string bad = SPHDEMTest::error_of(reader(file + ".bad", fixkw));
  EXPECT_NE(bad.find("DEMBonds section: 1 of 2 bond ends name atoms that are not in the system"),
            std::string::npos)
      << bad;
  const std::string nofix = SPHDEMTest::error_of(reader(file, ""));
  EXPECT_NE(nofix.find("dembonds"), std::string::npos) << nofix;
  remove_file(file);
  remove_file(file + ".bad");
}

// pair_style dem/latticebond store/local ID N: the breaks as local output (LAMMPS's fix
// STORE/LOCAL, columns step time id_low id_high x y z); a dump local every N steps lists exactly
// the records of the break log, on any number of ranks (each rank dumps the breaks it decided)
TEST(LocalOutput, DumpLocalListsTheBreakLog)
{
  const std::string dumpfile = "sphdem_breaks_local.dump", logfile = "sphdem_breaks_local.txt";
  {
    Lammps L;
    L.cmds(block_box());
    L.cmds({"lattice hex 1e-3", "region lat block 0 14 0 7 -0.5 0.5", "create_atoms 1 region lat",
            "set group all diameter 1e-3",
            "pair_style dem/latticebond r0 initial tolerance 0.1 breaklog " + logfile +
                " store/local brk 50"});
    L.cmds(block_dynamics());
    L.cmds({"velocity free ramp vx 0.0 2.0 x 1.2e-3 13.5e-3 units box",
            "dump dl all local 50 " + dumpfile +
                " f_brk[1] f_brk[2] f_brk[3] f_brk[4] f_brk[5] f_brk[6] f_brk[7]",
            "dump_modify dl format float %.17g", "run 800 post no"});
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (me() == 0) {
    using Rec = std::vector<double>;
    auto parse = [](const std::string &path, bool dump) {
      std::vector<Rec> out;
      FILE *fp = fopen(path.c_str(), "r");
      EXPECT_NE(fp, nullptr) << path;
      if (!fp) return out;
      char line[1024];
      bool entries = !dump;
      while (fgets(line, sizeof(line), fp)) {
        if (dump && strncmp(line, "ITEM:", 5) == 0) {
          entries = strncmp(line, "ITEM: ENTRIES", 13) == 0;
          continue;
        }
        if (!entries || line[0] == '#') continue;
        Rec r;
        for (char *t = strtok(line, " \n"); t; t = strtok(nullptr, " \n")) r.push_back(atof(t));
        if (r.size() == 7) out.push_back(r);
      }
      fclose(fp);
      // the order of a step's breaks: the break log sorts them by ID, the dump by rank
      std::sort(out.begin(), out.end());
      return out;
    };
    const auto fromlog = parse(logfile, false), fromdump = parse(dumpfile, true);
    ASSERT_GT(fromlog.size(), 5u) << "the test needs breaks";
    ASSERT_EQ(fromdump.size(), fromlog.size());
    for (size_t k = 0; k < fromlog.size(); k++) {
      // step and IDs exactly; time and midpoint to the break log's 10 digits
      for (int c : {0, 2, 3}) EXPECT_EQ(fromdump[k][c], fromlog[k][c]) << k;
      for (int c : {1, 4, 5, 6})
        EXPECT_NEAR(fromdump[k][c], fromlog[k][c], 1e-9 * std::fabs(fromlog[k][c]) + 1e-15) << k;
    }
    std::printf("[ robustness ] dump local: %zu breaks, the break log's records\n", fromlog.size());
  }
  remove_file(dumpfile);
  remove_file(logfile);
}
