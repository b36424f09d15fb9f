/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   Internal per-atom bond lists of pair dem/latticebond.
------------------------------------------------------------------------- */

#include "fix_dem_bondstore.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_store_local.h"
#include "memory.h"
#include "tokenizer.h"
#include "update.h"

#include <algorithm>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

FixDEMBondStore::FixDEMBondStore(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), maxbond(0), nbond(nullptr), partner(nullptr), r0(nullptr), created(0),
    nbroken(0), fplog(nullptr), fix_local(nullptr), nintact(0), nread(0), nmax_store(0)
{
  if (narg != 4) error->all(FLERR, "Illegal fix DEM/BONDSTORE command (internal use)");
  maxbond = utils::inumeric(FLERR, arg[3], false, lmp);
  if (maxbond < 1) error->all(FLERR, "Fix DEM/BONDSTORE maxbond must be >= 1");
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;    // atoms created later (create_atoms, read_data) start unbonded
  FixDEMBondStore::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

/* ----------------------------------------------------------------------
   the data-file hooks are on once bonds exist (a packing without bonds writes a plain data
   file); the intact count for the header is taken here, since write_data calls init() on every
   rank before rank 0 writes the header
------------------------------------------------------------------------- */

void FixDEMBondStore::init()
{
  justread.clear();
  bigint ends = 0, local = 0;
  for (int i = 0; i < atom->nlocal; i++) local += nbond[i];
  MPI_Allreduce(&local, &ends, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  nintact = ends / 2;
  set_data_flags();
}

void FixDEMBondStore::set_data_flags()
{
  wd_header = created ? 2 : 0;
  wd_section = created ? 1 : 0;
}

FixDEMBondStore::~FixDEMBondStore()
{
  if (fplog) fclose(fplog);
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(nbond);
  memory->destroy(partner);
  memory->destroy(r0);
}

double FixDEMBondStore::memory_usage()
{
  return (double) atom->nmax * (sizeof(int) + maxbond * (sizeof(tagint) + sizeof(double)));
}

void FixDEMBondStore::grow_arrays(int nmax)
{
  memory->grow(nbond, nmax, "dem/bondstore:nbond");
  memory->grow(partner, nmax, maxbond, "dem/bondstore:partner");
  memory->grow(r0, nmax, maxbond, "dem/bondstore:r0");
  // new slots hold no bonds until an atom is copied, exchanged or created into them
  for (int i = nmax_store; i < nmax; i++) nbond[i] = 0;
  nmax_store = MAX(nmax_store, nmax);
}

// a new atom starts unbonded, unless the DEMBonds section of the data file that created it gave
// it bonds (read_data calls this for its atoms after reading every section)
void FixDEMBondStore::set_arrays(int i)
{
  if (i < (int) justread.size() && justread[i]) {
    justread[i] = 0;
    return;
  }
  nbond[i] = 0;
}

void FixDEMBondStore::copy_arrays(int i, int j, int /*delflag*/)
{
  nbond[j] = nbond[i];
  for (int b = 0; b < nbond[i]; b++) {
    partner[j][b] = partner[i][b];
    r0[j][b] = r0[i][b];
  }
}

int FixDEMBondStore::pack_exchange(int i, double *buf)
{
  int m = 0;
  buf[m++] = nbond[i];
  for (int b = 0; b < nbond[i]; b++) {
    buf[m++] = ubuf(partner[i][b]).d;
    buf[m++] = r0[i][b];
  }
  return m;
}

int FixDEMBondStore::unpack_exchange(int nlocal, double *buf)
{
  int m = 0;
  nbond[nlocal] = static_cast<int>(buf[m++]);
  for (int b = 0; b < nbond[nlocal]; b++) {
    partner[nlocal][b] = (tagint) ubuf(buf[m++]).i;
    r0[nlocal][b] = buf[m++];
  }
  return m;
}

int FixDEMBondStore::pack_restart(int i, double *buf)
{
  int m = 1;
  buf[m++] = nbond[i];
  for (int b = 0; b < nbond[i]; b++) {
    buf[m++] = ubuf(partner[i][b]).d;
    buf[m++] = r0[i][b];
  }
  buf[0] = m;
  return m;
}

void FixDEMBondStore::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  nbond[nlocal] = static_cast<int>(extra[nlocal][m++]);
  if (nbond[nlocal] > maxbond)
    error->one(FLERR, "Restart file has {} bonds on atom {}, more than maxbond {}", nbond[nlocal],
               atom->tag[nlocal], maxbond);
  for (int b = 0; b < nbond[nlocal]; b++) {
    partner[nlocal][b] = (tagint) ubuf(extra[nlocal][m++]).i;
    r0[nlocal][b] = extra[nlocal][m++];
  }
}

int FixDEMBondStore::size_restart(int nlocal)
{
  return 2 + 2 * nbond[nlocal];
}

int FixDEMBondStore::maxsize_restart()
{
  return 2 + 2 * maxbond;
}

void FixDEMBondStore::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[2] = {(double) created, (double) nbroken};
    const int size = 2 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 2, fp);
  }
}

void FixDEMBondStore::restart(char *buf)
{
  auto *list = (double *) buf;
  created = static_cast<int>(list[0]);
  nbroken = static_cast<bigint>(list[1]);
  set_data_flags();
}

/* ----------------------------------------------------------------------
   data file: "N dembonds" and "M broken dembonds" in the header (rank 0, from init()), then the
   section DEMBonds, one line per bond end: id partner r0 (r0 in full: shortest round-trip form)
------------------------------------------------------------------------- */

void FixDEMBondStore::write_data_header(FILE *fp, int mth)
{
  if (mth == 0)
    fmt::print(fp, "{} dembonds\n", nintact);
  else
    fmt::print(fp, "{} broken dembonds\n", nbroken);
}

void FixDEMBondStore::write_data_section_size(int /*mth*/, int &nx, int &ny)
{
  nx = 0;
  for (int i = 0; i < atom->nlocal; i++) nx += nbond[i];
  ny = 3;
}

void FixDEMBondStore::write_data_section_pack(int /*mth*/, double **buf)
{
  int m = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int b = 0; b < nbond[i]; b++) {
      buf[m][0] = ubuf(atom->tag[i]).d;
      buf[m][1] = ubuf(partner[i][b]).d;
      buf[m][2] = r0[i][b];
      m++;
    }
}

void FixDEMBondStore::write_data_section_keyword(int /*mth*/, FILE *fp)
{
  fputs("\nDEMBonds # id partner r0: every intact bond of pair dem/latticebond, once from each "
        "end, in the order of the atom's list\n\n",
        fp);
}

void FixDEMBondStore::write_data_section(int /*mth*/, FILE *fp, int n, double **buf, int /*index*/)
{
  for (int m = 0; m < n; m++)
    fmt::print(fp, "{} {} {}\n", (tagint) ubuf(buf[m][0]).i, (tagint) ubuf(buf[m][1]).i, buf[m][2]);
}

void FixDEMBondStore::read_data_header(char *line)
{
  ValueTokenizer words(line);
  const bigint n = words.next_bigint();
  if (words.has_next() && words.next_string() == "broken")
    nbroken = n;
  else
    nread = n;
  if (n < 0) error->all(FLERR, "Read_data: negative count in header line '{}'", utils::trim(line));
}

bigint FixDEMBondStore::read_data_skip_lines(char * /*keyword*/)
{
  return 2 * nread;
}

/* ----------------------------------------------------------------------
   every rank reads every line and keeps the bond ends of its own atoms, in the file's order;
   each line's atom must exist exactly once (one collective per chunk of lines)
------------------------------------------------------------------------- */

void FixDEMBondStore::read_data_section(char *keyword, int n, char *buf, tagint id_offset)
{
  const int nlocal = atom->nlocal;
  int mine = 0, overflow = 0;
  char *next;
  for (int m = 0; m < n; m++) {
    next = strchr(buf, '\n');
    *next = '\0';
    try {
      ValueTokenizer words(utils::trim_comment(buf));
      if (words.count() != 3)
        error->all(FLERR, "Read_data {} section: expected 'id partner r0', got '{}'", keyword,
                   utils::trim(buf));
      const tagint id = words.next_tagint() + id_offset;
      const tagint p = words.next_tagint() + id_offset;
      const double len = words.next_double();
      if (!(len > 0.0))
        error->all(FLERR, "Read_data {} section: bond {} {} has rest length {}, not > 0", keyword,
                   id, p, len);
      if (p < 1 || p > atom->map_tag_max || p == id)
        error->all(FLERR,
                   "Read_data {} section: atom {} has bond partner {}, which is not in "
                   "the system",
                   keyword, id, p);
      // (atom->map() does not check its range)
      const int i = (id >= 1 && id <= atom->map_tag_max) ? atom->map(id) : -1;
      if (i >= 0 && i < nlocal) {
        mine++;
        if (!add(i, p, len)) overflow = 1;
        if (i >= (int) justread.size()) justread.resize(atom->nmax, 0);
        justread[i] = 1;
      }
    } catch (TokenizerException &e) {
      error->all(FLERR, "Read_data {} section: {} in line '{}'", keyword, e.what(),
                 utils::trim(buf));
    }
    buf = next + 1;
  }
  int all = 0, anyover = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(&overflow, &anyover, 1, MPI_INT, MPI_MAX, world);
  if (anyover)
    error->all(FLERR,
               "Read_data {} section: an atom has more than maxbond = {} bonds; raise "
               "pair_style dem/latticebond maxbond",
               keyword, maxbond);
  if (all != n)
    error->all(FLERR,
               "Read_data {} section: {} of {} bond ends name atoms that are not in the system "
               "(or are read twice)",
               keyword, n - all, n);
  created = 1;
  set_data_flags();
}

bool FixDEMBondStore::add(int i, tagint p, double len)
{
  if (find(i, p) >= 0) return true;
  if (nbond[i] >= maxbond) return false;
  partner[i][nbond[i]] = p;
  r0[i][nbond[i]] = len;
  nbond[i]++;
  return true;
}

int FixDEMBondStore::find(int i, tagint p) const
{
  for (int b = 0; b < nbond[i]; b++)
    if (partner[i][b] == p) return b;
  return -1;
}

void FixDEMBondStore::remove(int i, tagint p)
{
  const int b = find(i, p);
  if (b < 0) return;
  const int last = nbond[i] - 1;
  // keep the remaining bonds in their order, so that force sums do not depend on history
  for (int k = b; k < last; k++) {
    partner[i][k] = partner[i][k + 1];
    r0[i][k] = r0[i][k + 1];
  }
  nbond[i] = last;
}

void FixDEMBondStore::sort_lists()
{
  std::vector<std::pair<tagint, double>> tmp;
  for (int i = 0; i < atom->nlocal; i++) {
    tmp.clear();
    for (int b = 0; b < nbond[i]; b++) tmp.emplace_back(partner[i][b], r0[i][b]);
    std::sort(tmp.begin(), tmp.end(),
              [](const std::pair<tagint, double> &a, const std::pair<tagint, double> &b) {
                return a.first < b.first;
              });
    for (int b = 0; b < nbond[i]; b++) {
      partner[i][b] = tmp[b].first;
      r0[i][b] = tmp[b].second;
    }
  }
}

/* ----------------------------------------------------------------------
   create: the check of what form() added, the flags, the count and its log line
------------------------------------------------------------------------- */

bigint FixDEMBondStore::finish_forming(int overflow, bool sorted)
{
  int any = 0;
  MPI_Allreduce(&overflow, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR,
               "Pair dem/latticebond: an atom has more than maxbond = {} bonds; raise maxbond",
               maxbond);
  created = 1;
  set_data_flags();
  // reproducible yes: each atom's bonds in the order of the partners' IDs, not of the list
  if (sorted) sort_lists();
  bigint ends = 0, local = 0;
  for (int i = 0; i < atom->nlocal; i++) local += nbond[i];
  MPI_Allreduce(&local, &ends, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (ends % 2)
    error->all(FLERR, "Pair dem/latticebond: bond lists are not symmetric ({} bond ends)", ends);
  return ends / 2;
}

/* ----------------------------------------------------------------------
   bondlog: every bond formed, once, as "id_low id_high r0", gathered on rank 0 and sorted, so
   that the file does not depend on the number of ranks; with the breaklog it gives the intact
   bonds at any step (the analysis of fragments and boudins)
------------------------------------------------------------------------- */

void FixDEMBondStore::write_bondlog(const std::string &file)
{
  std::vector<double> mine;    // (id_low, id_high, r0) triples; tags are exact in a double
  tagint *tag = atom->tag;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < nbond[i]; m++)
      if (tag[i] < partner[i][m]) {
        mine.push_back((double) tag[i]);
        mine.push_back((double) partner[i][m]);
        mine.push_back(r0[i][m]);
      }
  int n = (int) mine.size(), nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  std::vector<double> all;
  if (comm->me == 0) {
    for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
    all.resize(displs[nprocs - 1] + counts[nprocs - 1]);
  }
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
              world);
  if (comm->me != 0) return;
  std::vector<size_t> order(all.size() / 3);
  for (size_t k = 0; k < order.size(); k++) order[k] = k;
  std::sort(order.begin(), order.end(), [&all](size_t a, size_t b) {
    return all[3 * a] < all[3 * b] || (all[3 * a] == all[3 * b] && all[3 * a + 1] < all[3 * b + 1]);
  });
  FILE *fp = fopen(file.c_str(), "w");
  if (!fp) error->one(FLERR, "Pair dem/latticebond cannot open bondlog file {}", file);
  fmt::print(fp, "# bonds of pair dem/latticebond formed at step {}: id_low id_high r0\n",
             update->ntimestep);
  for (size_t k : order)
    fmt::print(fp, "{} {} {:.10g}\n", (tagint) all[3 * k], (tagint) all[3 * k + 1], all[3 * k + 2]);
  fclose(fp);
}

/* ----------------------------------------------------------------------
   the break log (a new name closes the old file; rank 0 opens the new one) and the local output
------------------------------------------------------------------------- */

void FixDEMBondStore::set_break_outputs(const std::string &breaklog, FixStoreLocal *local)
{
  fix_local = local;
  if (breaklog == logname && (fplog || breaklog.empty() || comm->me != 0)) return;
  if (fplog) fclose(fplog);
  fplog = nullptr;
  logname = breaklog;
  if (logname.empty() || comm->me != 0) return;
  fplog = fopen(logname.c_str(), "w");
  if (!fplog) error->one(FLERR, "Pair dem/latticebond cannot open breaklog file {}", logname);
  fputs("# bond breaks of pair dem/latticebond: step time id_low id_high x y z "
        "(x y z: bond midpoint)\n",
        fplog);
}

/* ----------------------------------------------------------------------
   breaks: the owner of the lower-ID atom of each bond decided, from the distance it saw,
   before any force of the bond was applied (mine, in the order of the decisions); every rank
   learns every break of the step (breaks are rare, so one allgather is cheap) and each bond is
   removed from both lists. True if any rank broke a bond.
------------------------------------------------------------------------- */

bool FixDEMBondStore::apply_breaks(const Breaks &mine)
{
  const int nlocal = atom->nlocal;
  // the deciding side: remove from the lower-ID atom's list, in the order of the decisions
  const std::vector<double> &brec = mine.rec;
  for (int r = 0; r < (int) mine.owner.size(); r++) remove(mine.owner[r], (tagint) brec[5 * r + 1]);
  int nmine = (int) brec.size(), ntotal = nmine;
  if (comm->nprocs > 1) MPI_Allreduce(&nmine, &ntotal, 1, MPI_INT, MPI_SUM, world);
  if (ntotal == 0) return false;

  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(ntotal);
  MPI_Allgatherv(brec.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);
  const int nrec = ntotal / 5;
  for (int r = 0; r < nrec; r++) {
    const tagint ti = (tagint) all[5 * r], tj = (tagint) all[5 * r + 1];
    const int jl = atom->map(tj);
    if (jl >= 0 && jl < nlocal) remove(jl, ti);
  }
  nbroken += nrec;
  const double now = update->atime + (update->ntimestep - update->atimestep) * update->dt;
  // local output (store/local): the breaks this rank decided, in the columns of the break log
  if (fix_local) {
    for (int r = 0; r < (int) mine.owner.size(); r++) {
      double row[BREAK_COLUMNS] = {(double) update->ntimestep, now};
      for (int c = 0; c < 5; c++) row[2 + c] = brec[5 * r + c];
      const int i = mine.owner[r];
      const int j = atom->map((tagint) brec[5 * r + 1]);
      fix_local->add_data(row, i, j >= 0 ? j : i);
    }
  }
  if (fplog) {
    std::vector<int> order(nrec);
    for (int r = 0; r < nrec; r++) order[r] = r;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      return all[5 * a] < all[5 * b] ||
          (all[5 * a] == all[5 * b] && all[5 * a + 1] < all[5 * b + 1]);
    });
    for (int r : order)
      fmt::print(fplog, "{} {:.10g} {} {} {:.10g} {:.10g} {:.10g}\n", update->ntimestep, now,
                 (tagint) all[5 * r], (tagint) all[5 * r + 1], all[5 * r + 2], all[5 * r + 3],
                 all[5 * r + 4]);
    fflush(fplog);
  }
  return true;
}
