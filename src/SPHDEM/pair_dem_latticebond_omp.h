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
#include "sphdem_threaded.h"

namespace LAMMPS_NS {

// OpenMP variant (package omp / -sf omp): the passes of dem/latticebond on threads
// (sphdem_threaded.h), tallying into the threads' accumulators
class PairDEMLatticeBondOMP : public PairThreadedDEM<PairDEMLatticeBond> {
 public:
  PairDEMLatticeBondOMP(class LAMMPS *);
};

}    // namespace LAMMPS_NS

#endif
#endif
