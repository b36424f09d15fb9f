/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style sph-dem/coupled/omp: the passes of pair sph-dem/coupled on OpenMP threads, run by the threaded
   executor PairThreaded (sphdem_threaded.h). No formula and no loop is written here.
------------------------------------------------------------------------- */

#include "pair_sph_dem_coupled_omp.h"

#include "sphdem_pair_order.h"

using namespace LAMMPS_NS;

PairSPHDEMCoupledOMP::PairSPHDEMCoupledOMP(LAMMPS *lmp) : PairThreaded<PairSPHDEMCoupled>(lmp) {}

void PairSPHDEMCoupledOMP::tally_thr(ThrData *thr, int i, int j, int nlocal, int how, double evdwl,
                                     double fx, double fy, double fz, double delx, double dely,
                                     double delz)
{
  if (how == SPHDEM::FULL_OWN)
    ev_tally_xyz_full_thr(this, i, evdwl, 0.0, fx, fy, fz, delx, dely, delz, thr);
  else
    ev_tally_xyz_thr(this, i, j, nlocal, how, evdwl, 0.0, fx, fy, fz, delx, dely, delz, thr);
}
