/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)

   A pair style's step as one list of passes (issue 18), run by the serial executor here and by
   the threaded executor of the /omp variants (sphdem_threaded.h). Each pass is a loop over a
   range (atoms, a pair or bond list) with the per-atom sums it adds to, and the communication
   (or other serial work) that follows it. A style lists its passes once, for both executors, so
   that a new pass is added in one place.
------------------------------------------------------------------------- */

#ifndef LMP_SPHDEM_PASSES_H
#define LMP_SPHDEM_PASSES_H

#include <cstring>
#include <functional>
#include <vector>

namespace LAMMPS_NS {

class ThrData;

class SPHDEMPasses {
 public:
  enum PassRange {
    RANGE_ONCE,      // not a loop (serial work between passes): body(0, 0, ...) once
    RANGE_NALL,      // local and ghost atoms
    RANGE_NLOCAL,    // local atoms
    RANGE_LIST,      // the entries of the style's pair list
    RANGE_COUNT      // 0 .. count()
  };
  enum PassAcc {
    ACC_NONE,     // writes values of its own range only (or per-thread lists it owns)
    ACC_ARRAY,    // adds to a per-atom array of any atom (nall x ncol, zeroed before; which one:
                  // pass_array of the pass's array id)
    ACC_FORCE     // adds to forces (and density rates) and tallies
  };
  // where a pass adds: acc (ACC_ARRAY), f and drho (ACC_FORCE), a thread's tallies, its index
  struct PassTarget {
    double *acc;
    double **f;
    double *drho;
    class ThrData *thr;
    int tid;
  };
  struct Pass {
    PassRange range;
    PassAcc acc;
    std::function<void(int, int, const PassTarget &)> body;
    std::function<void()> after = nullptr;    // communication or other serial work, outside
                                              // any thread
    std::function<int()> count = nullptr;     // RANGE_COUNT
    int array = 0;                            // ACC_ARRAY: the style's id of the array
  };

  virtual ~SPHDEMPasses() noexcept(false) = default;    // as LAMMPS's Pointers

  std::vector<Pass> passes;
  int pass_evflag = 0;    // the evflag the force passes tally with

  // before the passes of a step, for nthreads executor threads (lists, per-atom arrays)
  virtual void prepare_step(int nthreads) = 0;
  // after them (a style's global outputs)
  virtual void finish_step() {}
  virtual int pass_size(const Pass &) const = 0;
  // the array of an ACC_ARRAY pass and its number of columns
  virtual double **pass_array(const Pass &, int &ncol) const
  {
    ncol = 0;
    return nullptr;
  }
  // this step tallies per-pair quantities that the threads cannot: the serial executor runs it
  virtual bool serial_step() const { return false; }
  // the passes' tallies go through per-thread accumulators (the ThrData of PassTarget)
  virtual bool thread_tallies() const { return false; }

  // the serial executor: every pass over its whole range, into f and drho
  void run_passes(int nall, double **f, double *drho)
  {
    for (const auto &p : passes) {
      PassTarget t = {nullptr, f, drho, nullptr, 0};
      int ncol = 0;
      double **a = (p.acc == ACC_ARRAY) ? pass_array(p, ncol) : nullptr;
      if (a) {
        t.acc = a[0];
        if (nall > 0) memset(a[0], 0, sizeof(double) * (size_t) nall * ncol);
      }
      p.body(0, pass_size(p), t);
      if (p.after) p.after();
    }
  }
};

}    // namespace LAMMPS_NS

#endif
