/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dem/latticebond/omp,PairDEMLatticeBondOMP);
// clang-format on
#else

#ifndef LMP_PAIR_DEM_LATTICEBOND_OMP_H
#define LMP_PAIR_DEM_LATTICEBOND_OMP_H

#include "pair_dem_latticebond.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

// OpenMP variant (LAMMPS OPENMP package conventions: package omp / -sf omp). The passes are
// the base class's, run on per-thread ranges of the bond list and of the half list, with
// per-thread forces, tallies and break records.
class PairDEMLatticeBondOMP : public PairDEMLatticeBond, public ThrOMP {
 public:
  PairDEMLatticeBondOMP(class LAMMPS *);

  void compute(int, int) override;
  double memory_usage() override;

 protected:
  void tally_thr(ThrData *, int, int, int, int, double, double, double, double, double, double,
                 double) override;

 private:
  std::vector<BreakList> thrbreaks;    // per thread: the breaks its bond range decided
};

}    // namespace LAMMPS_NS

#endif
#endif
