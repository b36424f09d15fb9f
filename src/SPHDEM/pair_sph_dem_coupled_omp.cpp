/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style sph-dem/coupled/omp: the passes of pair sph-dem/coupled on OpenMP threads, run by the threaded
   executor PairThreaded (sphdem_threaded.h). No formula and no loop is written here.
------------------------------------------------------------------------- */

#include "pair_sph_dem_coupled_omp.h"

using namespace LAMMPS_NS;

PairSPHDEMCoupledOMP::PairSPHDEMCoupledOMP(LAMMPS *lmp) : PairThreadedDEM<PairSPHDEMCoupled>(lmp) {}
