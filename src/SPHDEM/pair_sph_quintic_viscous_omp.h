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
#include "thr_omp.h"

namespace LAMMPS_NS {

// OpenMP variant (LAMMPS OPENMP package conventions: package omp / -sf omp). The passes are the
// base class's, run on per-thread atom ranges with per-thread accumulators.
class PairSPHQuinticViscousOMP : public PairSPHQuinticViscous, public ThrOMP {
 public:
  PairSPHQuinticViscousOMP(class LAMMPS *);

  void compute(int, int) override;
  void init_style() override;
  double memory_usage() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
