/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   Plugin entry point: registers every SPHDEM style with LAMMPS.
   Autoloaded when this file (sphdemplugin.so) is in a directory of LAMMPS_PLUGIN_PATH.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "fix_dem_bondstore.h"
#include "fix_sph_predcorr.h"
#include "fix_stability_guard.h"
#include "fix_wall_dem.h"
#include "pair_dem_latticebond.h"
#include "pair_sph_dem_coupled.h"
#include "pair_sph_quintic_viscous.h"
#if defined(SPHDEM_OMP)
#include "pair_dem_latticebond_omp.h"
#include "pair_sph_dem_coupled_omp.h"
#include "pair_sph_quintic_viscous_omp.h"
#endif

using namespace LAMMPS_NS;

namespace {
Pair *sph_quintic_viscous_creator(LAMMPS *lmp)
{
  return new PairSPHQuinticViscous(lmp);
}
#if defined(SPHDEM_OMP)
Pair *sph_quintic_viscous_omp_creator(LAMMPS *lmp)
{
  return new PairSPHQuinticViscousOMP(lmp);
}
#endif
Fix *sph_predcorr_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixSPHPredCorr(lmp, argc, argv);
}
Pair *sph_dem_coupled_creator(LAMMPS *lmp)
{
  return new PairSPHDEMCoupled(lmp);
}
#if defined(SPHDEM_OMP)
Pair *sph_dem_coupled_omp_creator(LAMMPS *lmp)
{
  return new PairSPHDEMCoupledOMP(lmp);
}
#endif
Pair *dem_latticebond_creator(LAMMPS *lmp)
{
  return new PairDEMLatticeBond(lmp);
}
#if defined(SPHDEM_OMP)
Pair *dem_latticebond_omp_creator(LAMMPS *lmp)
{
  return new PairDEMLatticeBondOMP(lmp);
}
#endif
Fix *stability_guard_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixStabilityGuard(lmp, argc, argv);
}
Fix *wall_dem_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixWallDEM(lmp, argc, argv);
}
Fix *dem_bondstore_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixDEMBondStore(lmp, argc, argv);
}
}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "SPHDEM developers";
  plugin.handle = handle;

  plugin.style = "pair";
  plugin.name = "sph/quintic/viscous";
  plugin.info = "SPHDEM viscous weakly compressible SPH, quintic kernel (KAU13 eq. 1-8)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &sph_quintic_viscous_creator;
  (*register_plugin)(&plugin, lmp);

#if defined(SPHDEM_OMP)
  plugin.style = "pair";
  plugin.name = "sph/quintic/viscous/omp";
  plugin.info = "SPHDEM sph/quintic/viscous on OpenMP threads (package omp, -sf omp)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &sph_quintic_viscous_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif

  plugin.style = "fix";
  plugin.name = "sph/predcorr";
  plugin.info = "SPHDEM predictor-corrector for SPH x, v, rho (KAU13 eq. 9-10)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &sph_predcorr_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "pair";
  plugin.name = "dem/latticebond";
  plugin.info = "SPHDEM bonded DEM, lattice solid model (KAU13 eq. 11-13)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &dem_latticebond_creator;
  (*register_plugin)(&plugin, lmp);

#if defined(SPHDEM_OMP)
  plugin.style = "pair";
  plugin.name = "dem/latticebond/omp";
  plugin.info = "SPHDEM dem/latticebond on OpenMP threads (package omp, -sf omp)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &dem_latticebond_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif

  plugin.style = "pair";
  plugin.name = "sph-dem/coupled";
  plugin.info = "SPHDEM SPH plus SPH-DEM coupling, SPH or DEM type per type pair (KAU13 sec. 2.3)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &sph_dem_coupled_creator;
  (*register_plugin)(&plugin, lmp);

#if defined(SPHDEM_OMP)
  plugin.style = "pair";
  plugin.name = "sph-dem/coupled/omp";
  plugin.info = "SPHDEM sph-dem/coupled on OpenMP threads (package omp, -sf omp)";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &sph_dem_coupled_omp_creator;
  (*register_plugin)(&plugin, lmp);
#endif

  plugin.style = "fix";
  plugin.name = "wall/dem";
  plugin.info = "SPHDEM planar elastic walls, displacement or force controlled (KAU13 eq. 18)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &wall_dem_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "stability/guard";
  plugin.info = "SPHDEM runtime guard: stop on non-finite state, density drift or escape";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &stability_guard_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "DEM/BONDSTORE";
  plugin.info = "SPHDEM internal: per-atom bond lists of pair dem/latticebond";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &dem_bondstore_creator;
  (*register_plugin)(&plugin, lmp);
}
