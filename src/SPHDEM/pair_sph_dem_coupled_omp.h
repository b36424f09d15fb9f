/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph-dem/coupled/omp,PairSPHDEMCoupledOMP);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_DEM_COUPLED_OMP_H
#define LMP_PAIR_SPH_DEM_COUPLED_OMP_H

#include "pair_sph_dem_coupled.h"
#include "sphdem_threaded.h"

namespace LAMMPS_NS {

// OpenMP variant (package omp / -sf omp): the passes of sph-dem/coupled (those of
// sph/quintic/viscous and the DEM-type contacts) on threads (sphdem_threaded.h)
class PairSPHDEMCoupledOMP : public PairThreadedDEM<PairSPHDEMCoupled> {
 public:
  PairSPHDEMCoupledOMP(class LAMMPS *);
};

}    // namespace LAMMPS_NS

#endif
#endif
