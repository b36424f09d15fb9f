/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style sph/quintic/viscous/omp: the passes of pair sph/quintic/viscous on OpenMP threads.
   Each thread takes a fixed range of the neighbour list, as LAMMPS's /omp pair styles do, and
   adds into its own copy of every accumulator (forces and drho from fix omp, the velocity
   gradient and boundary sums from the base class); the copies are summed before the next pass
   reads them. No formula and no neighbour loop is written here.
------------------------------------------------------------------------- */

#include "pair_sph_quintic_viscous_omp.h"

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "force.h"
#include "neigh_list.h"
#include "suffix.h"
#include "thr_data.h"
#include "timer.h"

#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairSPHQuinticViscousOMP::PairSPHQuinticViscousOMP(LAMMPS *lmp) :
    PairSPHQuinticViscous(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

void PairSPHQuinticViscousOMP::init_style()
{
  PairSPHQuinticViscous::init_style();
  nthr_alloc = comm->nthreads;
}

/* ---------------------------------------------------------------------- */

void PairSPHQuinticViscousOMP::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  // The pair style has no energy, so only virial tallies matter. Per-atom virials, or a global
  // virial that cannot come from f.r, are tallied pair by pair: those steps run the serial passes
  // (they write into thread 0's force copy, which is atom->f). Thermo pressure uses f.r.
  if (vflag_either || eflag_atom) {
    PairSPHQuinticViscous::compute(eflag, vflag);
    return;
  }

  grow_peratom();
  select_pairs();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int inum = lv.inum;
  const int nthreads = comm->nthreads;

  if (bnd_mode == BND_ADAMI) {
    const int ns = nsum_boundary();
#if defined(_OPENMP)
#pragma omp parallel
#endif
    {
      int ifrom, ito, tid;
      loop_setup_thr(ifrom, ito, tid, nall, nthreads);
      pressure_range(ifrom, ito);
    }
#if defined(_OPENMP)
#pragma omp parallel
#endif
    {
      int iifrom, iito, tid;
      loop_setup_thr(iifrom, iito, tid, inum, nthreads);
      double *const B = bsum[0] + (size_t) tid * nall * ns;
      if (nall > 0) memset(B, 0, sizeof(double) * (size_t) nall * ns);
      boundary_range(iifrom, iito, B);
      data_reduce_thr(bsum[0], nall, nthreads, ns, tid);
    }
    boundary_comm_reverse();
#if defined(_OPENMP)
#pragma omp parallel
#endif
    {
      int ifrom, ito, tid;
      loop_setup_thr(ifrom, ito, tid, nlocal, nthreads);
      boundary_extrapolate(ifrom, ito);
    }
    boundary_comm_forward();
  }

  const double *const *const vel = sum_velocities();
  if (full_viscosity()) {
    pair_cache_setup();
#if defined(_OPENMP)
#pragma omp parallel
#endif
    {
      int iifrom, iito, tid;
      loop_setup_thr(iifrom, iito, tid, inum, nthreads);
      ThrData *const thr = fix->get_thr(tid);
      int ifrom, ito;
      loop_setup_thr(ifrom, ito, tid, nall, nthreads);
      volume_range(ifrom, ito);
#if defined(_OPENMP)
#pragma omp barrier
#endif
      thr->timer(Timer::START);
      double *const G = gradv[0] + (size_t) tid * nall * ngrad;
      if (nall > 0) memset(G, 0, sizeof(double) * (size_t) nall * ngrad);
      strain_rate_range(vel, iifrom, iito, G);
      thr->timer(Timer::PAIR);
      data_reduce_thr(gradv[0], nall, nthreads, ngrad, tid);
    }
    strain_rate_comm();
  }

#if defined(_OPENMP)
#pragma omp parallel
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nall, nthreads);
    stress_range(ifrom, ito);
#if defined(_OPENMP)
#pragma omp barrier
#endif
    int iifrom, iito;
    loop_setup_thr(iifrom, iito, tid, inum, nthreads);
    ThrData *const thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    eval_range(0, vel, iifrom, iito, thr->get_f(), thr->get_drho());
    if (rep_groupbit) repulsion_range(0, iifrom, iito, thr->get_f());
    thr->timer(Timer::PAIR);
    data_reduce_thr(atom->drho, nall, nthreads, 1, tid);
    reduce_thr(this, eflag, vflag, thr);
  }
}

/* ---------------------------------------------------------------------- */

double PairSPHQuinticViscousOMP::memory_usage()
{
  return memory_usage_thr() + PairSPHQuinticViscous::memory_usage();
}
