/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style dem/latticebond/omp: the passes of pair dem/latticebond on OpenMP threads. Each
   thread takes a fixed, consecutive range of the bond list and of the half list, as LAMMPS's
   /omp pair styles do, and adds into its own force copy and tallies (fix omp); the breaks each
   thread decides are joined in thread order, which is the bond order, so the exchange, the
   break log and the bond lists are those of the serial style. No formula and no loop over
   bonds or neighbours is written here.
------------------------------------------------------------------------- */

#include "pair_dem_latticebond_omp.h"

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "force.h"
#include "neigh_list.h"
#include "suffix.h"
#include "thr_data.h"
#include "timer.h"

#include "sphdem_pair_order.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairDEMLatticeBondOMP::PairDEMLatticeBondOMP(LAMMPS *lmp) :
    PairDEMLatticeBond(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ----------------------------------------------------------------------
   the steps of PairDEMLatticeBond::compute(), with the passes split over the threads
------------------------------------------------------------------------- */

void PairDEMLatticeBondOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  map_if_stale();

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int onepass = one_pass();
  thrbreaks.resize(nthreads);

  // the break decisions (with newton on and a half list, with the bond forces)
#if defined(_OPENMP)
#pragma omp parallel
#endif
  {
    int from, to, tid;
    loop_setup_thr(from, to, tid, (int) bonds.size(), nthreads);
    ThrData *const thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    thrbreaks[tid].clear();
    bond_pass(onepass ? PASS_DECIDE | PASS_FORCE : PASS_DECIDE, from, to, thr->get_f(), thr,
              thrbreaks[tid]);
    thr->timer(Timer::PAIR);
  }

  // every rank learns the breaks, in bond order (the thread ranges are consecutive)
  breaks.clear();
  for (const auto &b : thrbreaks) {
    breaks.rec.insert(breaks.rec.end(), b.rec.begin(), b.rec.end());
    breaks.owner.insert(breaks.owner.end(), b.owner.begin(), b.owner.end());
  }
  if (exchange_breaks()) map_partners();

    // with newton off (or reproducible yes) the bond forces; the contacts
#if defined(_OPENMP)
#pragma omp parallel
#endif
  {
    int from, to, tid;
    loop_setup_thr(from, to, tid, (int) bonds.size(), nthreads);
    ThrData *const thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    if (!onepass) bond_pass(PASS_FORCE, from, to, thr->get_f(), thr, thrbreaks[tid]);
    loop_setup_thr(from, to, tid, list->inum, nthreads);
    contact_pass(from, to, thr->get_f(), thr);
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
  set_pvector();
}

/* ---------------------------------------------------------------------- */

void PairDEMLatticeBondOMP::tally_thr(ThrData *thr, int i, int j, int nlocal, int how, double evdwl,
                                      double fx, double fy, double fz, double delx, double dely,
                                      double delz)
{
  if (how == SPHDEM::FULL_OWN)
    ev_tally_xyz_full_thr(this, i, evdwl, 0.0, fx, fy, fz, delx, dely, delz, thr);
  else
    ev_tally_xyz_thr(this, i, j, nlocal, how, evdwl, 0.0, fx, fy, fz, delx, dely, delz, thr);
}

/* ---------------------------------------------------------------------- */

double PairDEMLatticeBondOMP::memory_usage()
{
  double bytes = memory_usage_thr();
  bytes += PairDEMLatticeBond::memory_usage();
  return bytes;
}
