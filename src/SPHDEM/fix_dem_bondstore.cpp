/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   Internal per-atom bond lists of pair dem/latticebond.
------------------------------------------------------------------------- */

#include "fix_dem_bondstore.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"

using namespace LAMMPS_NS;

FixDEMBondStore::FixDEMBondStore(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), maxbond(0), nbond(nullptr), partner(nullptr), r0(nullptr), created(0),
    nbroken(0)
{
  if (narg != 4) error->all(FLERR, "Illegal fix DEM/BONDSTORE command (internal use)");
  maxbond = utils::inumeric(FLERR, arg[3], false, lmp);
  if (maxbond < 1) error->all(FLERR, "Fix DEM/BONDSTORE maxbond must be >= 1");
  restart_global = 1;
  restart_peratom = 1;
  FixDEMBondStore::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) nbond[i] = 0;
}

FixDEMBondStore::~FixDEMBondStore()
{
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
