/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)

   fix stability/guard: a cheap check every N steps that stops a run with an error naming the
   atom ID, type, step and quantity when a position, velocity or density is not finite, a
   density ratio leaves its bound, a speed |v| exceeds a bound (absolute, or a Mach number
   |v|/c0 of the particle's SPH type), or a particle leaves a region (e.g. the walls' box).
------------------------------------------------------------------------- */

#include "fix_stability_guard.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "region.h"
#include "update.h"

#include "pair_sph_quintic_viscous.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* fix ID group stability/guard N [density r] [speed vmax] [mach m] [region region-ID] */

FixStabilityGuard::FixStabilityGuard(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), rho_ratio(0.0), vmax(0.0), mach(0.0), region(nullptr), sph(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix stability/guard", error);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery < 1) error->all(FLERR, 3, "Fix stability/guard N must be >= 1, got {}", nevery);
  int iarg = 4;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("fix stability/guard ") + arg[iarg], error);
    if (strcmp(arg[iarg], "density") == 0) {
      rho_ratio = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(rho_ratio > 0.0))
        error->all(FLERR, iarg + 1, "Fix stability/guard density ratio must be > 0, got {}",
                   rho_ratio);
    } else if (strcmp(arg[iarg], "speed") == 0) {
      vmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(vmax > 0.0))
        error->all(FLERR, iarg + 1, "Fix stability/guard speed bound must be > 0, got {}", vmax);
    } else if (strcmp(arg[iarg], "mach") == 0) {
      mach = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(mach > 0.0))
        error->all(FLERR, iarg + 1, "Fix stability/guard Mach bound must be > 0, got {}", mach);
    } else if (strcmp(arg[iarg], "region") == 0) {
      region_id = arg[iarg + 1];
    } else {
      error->all(FLERR, iarg, "Unknown fix stability/guard keyword {}", arg[iarg]);
    }
    iarg += 2;
  }
  if (rho_ratio > 0.0 && !atom->rho_flag)
    error->all(FLERR, "Fix stability/guard density needs per-atom density (atom_style sph)");
}

int FixStabilityGuard::setmask()
{
  return END_OF_STEP;
}

void FixStabilityGuard::init()
{
  region = nullptr;
  if (!region_id.empty()) {
    region = domain->get_region_by_id(region_id);
    if (!region) error->all(FLERR, "Fix stability/guard: region {} does not exist", region_id);
  }
  sph = nullptr;
  if (rho_ratio > 0.0 || mach > 0.0) {
    sph = PairSPHQuinticViscous::find(lmp);
    if (!sph)
      error->all(FLERR,
                 "Fix stability/guard {} needs pair sph/quintic/viscous or sph-dem/coupled "
                 "(for {})",
                 rho_ratio > 0.0 ? "density" : "mach", rho_ratio > 0.0 ? "rho0" : "c0");
  }
  // mach: the bound on |v|^2 per type, (mach c0)^2; a type without an SPH material line (a DEM
  // type) is not checked (< 0)
  mach_v2.assign(atom->ntypes + 1, -1.0);
  if (mach > 0.0)
    for (int t = 1; t <= atom->ntypes; t++) {
      if (sph->has_material(t)) {
        const double c0 = sph->eos_of(t).c0;
        mach_v2[t] = (mach * c0) * (mach * c0);
      }
    }
}

void FixStabilityGuard::end_of_step()
{
  double **x = atom->x;
  double **v = atom->v;
  const double *rho = atom->rho_flag ? atom->rho : nullptr;
  int *mask = atom->mask;
  int *type = atom->type;
  tagint *tag = atom->tag;
  if (region) region->prematch();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const char *what = nullptr;
    double value = 0.0;
    double bound = 0.0;    // speed and mach: the bound the value exceeded (printed after it)
    for (int d = 0; d < 3 && !what; d++) {
      if (!std::isfinite(x[i][d])) {
        what = "position";
        value = x[i][d];
      } else if (!std::isfinite(v[i][d])) {
        what = "velocity";
        value = v[i][d];
      }
    }
    if (!what && rho && !std::isfinite(rho[i])) {
      what = "density";
      value = rho[i];
    }
    if (!what && rho_ratio > 0.0 && sph->has_material(type[i])) {
      const double r0 = sph->eos_of(type[i]).rho0;
      if (std::fabs(rho[i] / r0 - 1.0) > rho_ratio) {
        what = "density ratio rho/rho0";
        value = rho[i] / r0;
      }
    }
    if (!what && (vmax > 0.0 || mach > 0.0)) {
      // |v|^2 against the squared bounds: no square root unless a bound is exceeded
      const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
      if (vmax > 0.0 && v2 > vmax * vmax) {
        what = "speed |v|";
        value = std::sqrt(v2);
        bound = vmax;
      } else if (mach_v2[type[i]] >= 0.0 && v2 > mach_v2[type[i]]) {
        what = "Mach number |v|/c0";
        value = std::sqrt(v2) / sph->eos_of(type[i]).c0;
        bound = mach;
      }
    }
    if (!what && region && !region->match(x[i][0], x[i][1], x[i][2])) {
      what = "position (outside the region)";
      value = x[i][0];
    }
    if (what && bound > 0.0)
      error->one(FLERR,
                 "Fix stability/guard: atom {} (type {}) at step {}: {} = {} > bound {} "
                 "(x = {} {} {}, v = {} {} {}); a run going unstable, often in shear before the "
                 "density shows it: reduce the time step (see the limits of fix sph/predcorr) or "
                 "check the set-up",
                 tag[i], type[i], update->ntimestep, what, value, bound, x[i][0], x[i][1], x[i][2],
                 v[i][0], v[i][1], v[i][2]);
    else if (what)
      error->one(FLERR,
                 "Fix stability/guard: atom {} (type {}) at step {}: {} = {} "
                 "(x = {} {} {}); reduce the time step or check the set-up",
                 tag[i], type[i], update->ntimestep, what, value, x[i][0], x[i][1], x[i][2]);
  }
}
