/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   The threaded executor of the SPH pair styles' pass lists (issue 18): PairSPHThreaded<Base>
   runs Base's passes (PairSPHQuinticViscous::build_passes and what a derived style adds) on
   OpenMP threads, as LAMMPS's /omp pair styles do: each thread takes a fixed range of every
   loop and adds into its own copy of every accumulator (forces and drho from fix omp, the
   boundary sums and the velocity gradient from the base class), and the copies are summed
   before the communication that follows the pass. The force passes of a step run in one
   threaded region that ends with the reduction. Steps that tally per-pair energies or virials
   run the serial executor. No formula and no loop is written here: the variants
   sph/quintic/viscous/omp and sph-dem/coupled/omp are this template on their base style.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_SPH_THREADED_H
#define LMP_PAIR_SPH_THREADED_H

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "suffix.h"
#include "thr_data.h"
#include "thr_omp.h"
#include "timer.h"

#include <cstring>

namespace LAMMPS_NS {

template <class Base> class PairSPHThreaded : public Base, public ThrOMP {
 public:
  PairSPHThreaded(class LAMMPS *lmp) : Base(lmp), ThrOMP(lmp, THR_PAIR)
  {
    this->suffix_flag |= Suffix::OMP;
    this->respa_enable = 0;
  }

  void init_style() override
  {
    Base::init_style();
    this->nthr_alloc = this->comm->nthreads;
  }

  void compute(int eflag, int vflag) override
  {
    this->ev_init(eflag, vflag);
    // per-pair tallies (per-atom virials, a global virial that cannot come from f.r, or a
    // style's pair energies): the serial executor, into thread 0's force copy (atom->f)
    if (this->vflag_either || this->eflag_atom || (this->eflag_global && this->has_energy())) {
      Base::compute(eflag, vflag);
      return;
    }
    this->grow_peratom();
    this->select_pairs();
    this->pass_evflag = 0;
    auto &passes = this->passes;
    const size_t np = passes.size();
    const int nthreads = this->comm->nthreads;
    const int nall = this->atom->nlocal + this->atom->nghost;
    size_t k = 0;
    while (k < np) {
      const auto &p = passes[k];
      if (p.range == Base::RANGE_ONCE) {
        p.body(0, 0, {nullptr, this->atom->f, this->atom->drho, nullptr});
        if (p.after) p.after();
        k++;
        continue;
      }
      if (p.acc == Base::ACC_FORCE) {
        // the force passes that follow, in one region, then the thread copies summed
        size_t kend = k;
        while (kend < np && passes[kend].acc == Base::ACC_FORCE) kend++;
#if defined(_OPENMP)
#pragma omp parallel
#endif
        {
          const int tid = omp_tid();
          ThrData *const thr = fix->get_thr(tid);
          thr->timer(Timer::START);
          ev_setup_thr(eflag, vflag, nall, this->eatom, this->vatom, nullptr, thr);
          for (size_t q = k; q < kend; q++) {
            int from, to, t;
            loop_setup_thr(from, to, t, this->pass_size(passes[q]), nthreads);
            passes[q].body(from, to, {nullptr, thr->get_f(), thr->get_drho(), thr});
          }
          thr->timer(Timer::PAIR);
          data_reduce_thr(this->atom->drho, nall, nthreads, 1, tid);
          reduce_thr(this, eflag, vflag, thr);
        }
        for (size_t q = k; q < kend; q++)
          if (passes[q].after) passes[q].after();
        k = kend;
        continue;
      }
      int ncol = 0;
      double **a = this->pass_array(p, ncol);
      const int n = this->pass_size(p);
#if defined(_OPENMP)
#pragma omp parallel
#endif
      {
        int from, to, tid;
        loop_setup_thr(from, to, tid, n, nthreads);
        ThrData *const thr = fix->get_thr(tid);
        thr->timer(Timer::START);
        double *const A = a ? a[0] + (size_t) tid * nall * ncol : nullptr;
        if (A && nall > 0) memset(A, 0, sizeof(double) * (size_t) nall * ncol);
        p.body(from, to, {A, this->atom->f, this->atom->drho, thr});
        thr->timer(Timer::PAIR);
        if (A) data_reduce_thr(a[0], nall, nthreads, ncol, tid);
      }
      if (p.after) p.after();
      k++;
    }
  }

  double memory_usage() override
  {
    return memory_usage_thr() + Base::memory_usage();
  }

 private:
  static int omp_tid()
  {
#if defined(_OPENMP)
    return omp_get_thread_num();
#else
    return 0;
#endif
  }
};

}    // namespace LAMMPS_NS

#endif
