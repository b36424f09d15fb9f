/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)

   fix stability/guard: a cheap check that stops a run with an error naming the atom ID, type,
   step and quantity when a position, velocity or density is not finite, a density ratio leaves
   its bound, a speed |v| exceeds a bound (absolute, or a Mach number |v|/c0 of the particle's SPH
   type), or a particle leaves a region (e.g. the walls' box). Every N steps all of these are
   checked; on the steps in between (every N2 steps of the local keyword, default every step) the
   local checks that catch a run blowing up between two full checks: non-finite x, v, rho and the
   speed and Mach bounds, one pass over the group's local atoms without communication.
------------------------------------------------------------------------- */

#include "fix_stability_guard.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "region.h"
#include "update.h"

#include "pair_sph_quintic_viscous.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <numeric>

using namespace LAMMPS_NS;
using namespace FixConst;

/* fix ID group stability/guard N [density r] [speed vmax] [mach m] [region region-ID] [local N2] */

FixStabilityGuard::FixStabilityGuard(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), ncheck(1), nlocal_check(1), rho_ratio(0.0), vmax(0.0), mach(0.0),
    region(nullptr), sph(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix stability/guard", error);
  ncheck = utils::inumeric(FLERR, arg[3], false, lmp);
  if (ncheck < 1) error->all(FLERR, 3, "Fix stability/guard N must be >= 1, got {}", ncheck);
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
    } else if (strcmp(arg[iarg], "local") == 0) {
      nlocal_check = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nlocal_check < 0)
        error->all(FLERR, iarg + 1, "Fix stability/guard local interval must be >= 0, got {}",
                   nlocal_check);
    } else {
      error->all(FLERR, iarg, "Unknown fix stability/guard keyword {}", arg[iarg]);
    }
    iarg += 2;
  }
  if (rho_ratio > 0.0 && !atom->rho_flag)
    error->all(FLERR, "Fix stability/guard density needs per-atom density (atom_style sph)");
  // end_of_step() is called every nevery steps: on every full check and every local one
  nevery = nlocal_check > 0 ? std::gcd(ncheck, nlocal_check) : ncheck;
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
  // the local pass: the smallest squared speed bound per type; DBL_MAX without one, so that an
  // infinite or NaN |v|^2 still fails the comparison
  v2_bound.assign(atom->ntypes + 1, DBL_MAX);
  for (int t = 1; t <= atom->ntypes; t++) {
    if (vmax > 0.0) v2_bound[t] = vmax * vmax;
    if (mach_v2[t] >= 0.0) v2_bound[t] = std::min(v2_bound[t], mach_v2[t]);
  }
}

void FixStabilityGuard::end_of_step()
{
  const bigint step = update->ntimestep;
  if (step % ncheck == 0)
    check_all();
  else if (nlocal_check > 0 && step % nlocal_check == 0) {
    if (atom->rho_flag)
      check_local<true>();
    else
      check_local<false>();
  }
}

/* ----------------------------------------------------------------------
   the full check: every quantity of every atom of the group
------------------------------------------------------------------------- */

void FixStabilityGuard::check_all()
{
  int *mask = atom->mask;
  if (region) region->prematch();
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double value = 0.0, bound = 0.0;
    const char *what = diagnose(i, true, value, bound);
    if (what) fail(i, what, value, bound);
  }
}

/* ----------------------------------------------------------------------
   the local check between two full ones: a branch-free test per atom that fails for a
   non-finite x or rho (their sum is not finite; a finite sum that overflows only costs the
   diagnosis below) and for |v|^2 above the type's smallest speed bound or not finite
   (a NaN fails every comparison, +inf exceeds DBL_MAX); only then the diagnosis, without the
   density ratio and the region. No communication: the rank that owns the failing atom stops
   the run (error->one), as in the full check. Cost: ~30 instructions per atom (callgrind),
   about 1 % of pair sph/quintic/viscous with 18 neighbours.
------------------------------------------------------------------------- */

namespace {
// the first atom from i0 on in the group whose |v|^2 is above its type's bound (or not finite)
// or whose x + y + z (+ rho) is not finite; nlocal if none. Plain arrays and locals only, so
// that the loop keeps everything in registers.
template <bool RHO>
int first_suspect(int i0, int nlocal, const double *x, const double *v, const double *rho,
                  const int *mask, int groupbit, const int *type, const double *vb2)
{
  for (int i = i0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double *vi = v + 3 * i;
    const double *xi = x + 3 * i;
    const double v2 = vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2];
    double s = xi[0] + xi[1] + xi[2];
    if (RHO) s += rho[i];
    if (!(v2 <= vb2[type[i]]) || !std::isfinite(s)) return i;
  }
  return nlocal;
}
}    // namespace

template <bool RHO> void FixStabilityGuard::check_local()
{
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return;
  // x and v are contiguous (3 per atom) behind their row pointers
  const double *x = atom->x[0];
  const double *v = atom->v[0];
  const double *rho = RHO ? atom->rho : nullptr;
  for (int i = 0; i < nlocal; i++) {
    i = first_suspect<RHO>(i, nlocal, x, v, rho, atom->mask, groupbit, atom->type, v2_bound.data());
    if (i == nlocal) break;
    double value = 0.0, bound = 0.0;
    const char *what = diagnose(i, false, value, bound);
    if (what) fail(i, what, value, bound);
  }
}

/* ----------------------------------------------------------------------
   what fails for atom i (nullptr: nothing), its value and, for a speed bound, the bound;
   full = false leaves out the density ratio and the region (the full check's)
------------------------------------------------------------------------- */

const char *FixStabilityGuard::diagnose(int i, bool full, double &value, double &bound)
{
  double **x = atom->x;
  double **v = atom->v;
  const double *rho = atom->rho_flag ? atom->rho : nullptr;
  const int itype = atom->type[i];
  value = 0.0;
  bound = 0.0;    // speed and mach: the bound the value exceeded (printed after it)
  for (int d = 0; d < 3; d++) {
    if (!std::isfinite(x[i][d])) {
      value = x[i][d];
      return "position";
    } else if (!std::isfinite(v[i][d])) {
      value = v[i][d];
      return "velocity";
    }
  }
  if (rho && !std::isfinite(rho[i])) {
    value = rho[i];
    return "density";
  }
  if (full && rho_ratio > 0.0 && sph->has_material(itype)) {
    const double r0 = sph->eos_of(itype).rho0;
    if (std::fabs(rho[i] / r0 - 1.0) > rho_ratio) {
      value = rho[i] / r0;
      return "density ratio rho/rho0";
    }
  }
  if (vmax > 0.0 || mach > 0.0) {
    // |v|^2 against the squared bounds: no square root unless a bound is exceeded
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    if (vmax > 0.0 && v2 > vmax * vmax) {
      value = std::sqrt(v2);
      bound = vmax;
      return "speed |v|";
    } else if (mach_v2[itype] >= 0.0 && v2 > mach_v2[itype]) {
      value = std::sqrt(v2) / sph->eos_of(itype).c0;
      bound = mach;
      return "Mach number |v|/c0";
    }
  }
  if (full && region && !region->match(x[i][0], x[i][1], x[i][2])) {
    value = x[i][0];
    return "position (outside the region)";
  }
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void FixStabilityGuard::fail(int i, const char *what, double value, double bound)
{
  double **x = atom->x;
  double **v = atom->v;
  const tagint id = atom->tag[i];
  const int itype = atom->type[i];
  if (bound > 0.0)
    error->one(FLERR,
               "Fix stability/guard: atom {} (type {}) at step {}: {} = {} > bound {} "
               "(x = {} {} {}, v = {} {} {}); a run going unstable, often in shear before the "
               "density shows it: reduce the time step (see the limits of fix sph/predcorr); a "
               "density bound crossed at a moving interface may instead mean the fluid is too "
               "compressible: raise the sound speed c0 (pair_coeff), which cuts density errors "
               "as 1/c0^2; or check the set-up",
               id, itype, update->ntimestep, what, value, bound, x[i][0], x[i][1], x[i][2], v[i][0],
               v[i][1], v[i][2]);
  else
    error->one(FLERR,
               "Fix stability/guard: atom {} (type {}) at step {}: {} = {} "
               "(x = {} {} {}); reduce the time step or check the set-up (a too small sound "
               "speed c0 can also let a run blow up)",
               id, itype, update->ntimestep, what, value, x[i][0], x[i][1], x[i][2]);
}
