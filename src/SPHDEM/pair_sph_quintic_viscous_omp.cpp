/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style sph/quintic/viscous/omp: the passes of pair sph/quintic/viscous on OpenMP threads, run by the threaded
   executor PairThreaded (sphdem_threaded.h). No formula and no loop is written here.
------------------------------------------------------------------------- */

#include "pair_sph_quintic_viscous_omp.h"

using namespace LAMMPS_NS;

PairSPHQuinticViscousOMP::PairSPHQuinticViscousOMP(LAMMPS *lmp) :
    PairThreaded<PairSPHQuinticViscous>(lmp)
{
}
