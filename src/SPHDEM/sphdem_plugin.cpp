/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   Plugin entry point: registers every SPHDEM style with LAMMPS.
   Autoloaded when this file (sphdemplugin.so) is in a directory of LAMMPS_PLUGIN_PATH.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "fix_sph_predcorr.h"
#include "pair_sph_quintic_viscous.h"

using namespace LAMMPS_NS;

namespace {
Pair *sph_quintic_viscous_creator(LAMMPS *lmp)
{
  return new PairSPHQuinticViscous(lmp);
}
Fix *sph_predcorr_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixSPHPredCorr(lmp, argc, argv);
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

  plugin.style = "fix";
  plugin.name = "sph/predcorr";
  plugin.info = "SPHDEM predictor-corrector for SPH x, v, rho (KAU13 eq. 9-10)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &sph_predcorr_creator;
  (*register_plugin)(&plugin, lmp);
}
