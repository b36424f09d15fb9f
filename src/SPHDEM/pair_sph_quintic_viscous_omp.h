/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/quintic/viscous/omp,PairSPHQuinticViscousOMP);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_QUINTIC_VISCOUS_OMP_H
#define LMP_PAIR_SPH_QUINTIC_VISCOUS_OMP_H

#include "pair_sph_quintic_viscous.h"
#include "sphdem_threaded.h"

namespace LAMMPS_NS {

// OpenMP variant (LAMMPS OPENMP package conventions: package omp / -sf omp): the base style's
// passes on threads (sphdem_threaded.h)
class PairSPHQuinticViscousOMP : public PairThreaded<PairSPHQuinticViscous> {
 public:
  PairSPHQuinticViscousOMP(class LAMMPS *);
};

}    // namespace LAMMPS_NS

#endif
#endif
