/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   The threaded executor of the pair styles' pass lists (sphdem_passes.h; issue 18):
   PairThreaded<Base> runs Base's passes on OpenMP threads, as LAMMPS's /omp pair styles do. Each
   thread takes a fixed range of every loop and adds into its own copy of every accumulator
   (forces and drho from fix omp, the style's ACC_ARRAY sums), and the copies of an array are
   summed before the communication that follows its pass. The force passes add into the threads'
   force copies over the whole step; their tallies are set up in the region of the first force
   pass and everything is summed in the region of the last. Serial work between passes (a
   RANGE_ONCE pass, every pass's communication) runs outside the threaded regions. A step whose
   tallies the threads cannot take (serial_step()) runs the serial executor. No formula and no
   loop is written here: every /omp variant of the package is this template on its base style.
------------------------------------------------------------------------- */

#ifndef LMP_SPHDEM_THREADED_H
#define LMP_SPHDEM_THREADED_H

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "sphdem_pair_order.h"
#include "suffix.h"
#include "thr_data.h"
#include "thr_omp.h"
#include "timer.h"

#include <cstring>

namespace LAMMPS_NS {

template <class Base> class PairThreaded : public Base, public ThrOMP {
 public:
  PairThreaded(class LAMMPS *lmp) : Base(lmp), ThrOMP(lmp, THR_PAIR)
  {
    this->suffix_flag |= Suffix::OMP;
    this->respa_enable = 0;
  }

  void compute(int eflag, int vflag) override
  {
    this->ev_init(eflag, vflag);
    if (this->serial_step()) {
      Base::compute(eflag, vflag);    // into thread 0's force copy, atom->f
      return;
    }
    const int nthreads = this->comm->nthreads;
    this->prepare_step(nthreads);
    // the loops tally with per-thread accumulators only where the style says they can
    this->pass_evflag = this->thread_tallies() ? this->evflag : 0;
    auto &passes = this->passes;
    const int np = (int) passes.size();
    const int nall = this->atom->nlocal + this->atom->nghost;
    int first_force = -1, last_force = -1;
    for (int q = 0; q < np; q++)
      if (passes[q].acc == Base::ACC_FORCE) {
        if (first_force < 0) first_force = q;
        last_force = q;
      }
    int k = 0;
    while (k < np) {
      const auto &p = passes[k];
      if (p.range == Base::RANGE_ONCE) {
        p.body(0, 0, {nullptr, this->atom->f, this->atom->drho, nullptr, 0});
        if (p.after) p.after();
        k++;
        continue;
      }
      // the force passes that follow one another run in one region
      int kend = k + 1;
      if (p.acc == Base::ACC_FORCE)
        while (kend < np && passes[kend].acc == Base::ACC_FORCE &&
               passes[kend].range != Base::RANGE_ONCE)
          kend++;
      const bool first = (k == first_force), last = (kend - 1 == last_force);
      int ncol = 0;
      double **a = (p.acc == Base::ACC_ARRAY) ? this->pass_array(p, ncol) : nullptr;
#if defined(_OPENMP)
#pragma omp parallel
#endif
      {
        const int tid = thread_id();
        ThrData *const thr = fix->get_thr(tid);
        thr->timer(Timer::START);
        if (first) ev_setup_thr(eflag, vflag, nall, this->eatom, this->vatom, nullptr, thr);
        double *const A = a ? a[0] + (size_t) tid * nall * ncol : nullptr;
        if (A && nall > 0) memset(A, 0, sizeof(double) * (size_t) nall * ncol);
        for (int q = k; q < kend; q++) {
          int from, to, t;
          loop_setup_thr(from, to, t, this->pass_size(passes[q]), nthreads);
          const bool force = (passes[q].acc == Base::ACC_FORCE);
          passes[q].body(from, to,
                         {A, force ? thr->get_f() : this->atom->f,
                          force ? thr->get_drho() : this->atom->drho, thr, tid});
        }
        thr->timer(Timer::PAIR);
        if (A) data_reduce_thr(a[0], nall, nthreads, ncol, tid);
        if (last) {
          if (this->atom->drho) data_reduce_thr(this->atom->drho, nall, nthreads, 1, tid);
          reduce_thr(this, eflag, vflag, thr);
        }
      }
      for (int q = k; q < kend; q++)
        if (passes[q].after) passes[q].after();
      k = kend;
    }
    this->finish_step();
  }

  double memory_usage() override
  {
    return memory_usage_thr() + Base::memory_usage();
  }

 private:
  static int thread_id()
  {
#if defined(_OPENMP)
    return omp_get_thread_num();
#else
    return 0;
#endif
  }
};

// the threaded executor for the styles whose contacts and bonds tally through a virtual
// tally_thr (dem/latticebond, sph-dem/coupled): the tally into the thread's accumulators, how
// SPHDEM::FULL_OWN (to i only) or the newton setting of a half-list pair
template <class Base> class PairThreadedDEM : public PairThreaded<Base> {
 public:
  using PairThreaded<Base>::PairThreaded;

 protected:
  void tally_thr(ThrData *thr, int i, int j, int nlocal, int how, double evdwl, double fx,
                 double fy, double fz, double delx, double dely, double delz) override
  {
    if (how == SPHDEM::FULL_OWN)
      this->ev_tally_xyz_full_thr(this, i, evdwl, 0.0, fx, fy, fz, delx, dely, delz, thr);
    else
      this->ev_tally_xyz_thr(this, i, j, nlocal, how, evdwl, 0.0, fx, fy, fz, delx, dely, delz,
                             thr);
  }
};

}    // namespace LAMMPS_NS

#endif
