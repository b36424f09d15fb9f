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

using namespace LAMMPS_NS;

PairDEMLatticeBondOMP::PairDEMLatticeBondOMP(LAMMPS *lmp) : PairThreadedDEM<PairDEMLatticeBond>(lmp)
{
}
