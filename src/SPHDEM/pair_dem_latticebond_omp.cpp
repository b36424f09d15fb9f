/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style dem/latticebond/omp: the passes of pair dem/latticebond on OpenMP threads, run by
   the threaded executor PairThreaded (sphdem_threaded.h). Each thread takes a fixed,
   consecutive range of the bond list and of the contact list and adds into its own force copy
   and tallies (fix omp); the breaks each thread decides are joined in thread order, which is
   the bond order, so the exchange, the break log and the bond lists are those of the serial
   style. No formula and no loop over bonds or neighbours is written here.
------------------------------------------------------------------------- */

#include "pair_dem_latticebond_omp.h"

#include "sphdem_pair_order.h"

using namespace LAMMPS_NS;

PairDEMLatticeBondOMP::PairDEMLatticeBondOMP(LAMMPS *lmp) : PairThreaded<PairDEMLatticeBond>(lmp) {}

void PairDEMLatticeBondOMP::tally_thr(ThrData *thr, int i, int j, int nlocal, int how, double evdwl,
                                      double fx, double fy, double fz, double delx, double dely,
                                      double delz)
{
  if (how == SPHDEM::FULL_OWN)
    ev_tally_xyz_full_thr(this, i, evdwl, 0.0, fx, fy, fz, delx, dely, delz, thr);
  else
    ev_tally_xyz_thr(this, i, j, nlocal, how, evdwl, 0.0, fx, fy, fz, delx, dely, delz, thr);
}
