/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(stability/guard,FixStabilityGuard);
// clang-format on
#else

#ifndef LMP_FIX_STABILITY_GUARD_H
#define LMP_FIX_STABILITY_GUARD_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixStabilityGuard : public Fix {
 public:
  FixStabilityGuard(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void end_of_step() override;

 protected:
  int ncheck;                      // N: the full check every N steps
  int nlocal_check;                // local N2: the local checks every N2 steps (0: only with N)
  double rho_ratio;                // > 0: stop when |rho/rho0 - 1| exceeds it
  double vmax;                     // > 0: stop when |v| exceeds it (speed keyword)
  double mach;                     // > 0: stop when |v| > mach c0 of the SPH type (mach keyword)
  std::vector<double> mach_v2;     // per type: (mach c0)^2, or < 0 for a type without SPH material
  std::vector<double> v2_bound;    // per type: the smallest squared speed bound, or DBL_MAX
  std::string region_id;           // stop when a particle leaves this region
  class Region *region;
  class PairSPHQuinticViscous *sph;

  void check_all();
  template <bool RHO> void check_local();
  const char *diagnose(int i, bool full, double &value, double &bound);
  void fail(int i, const char *what, double value, double bound);
};

}    // namespace LAMMPS_NS

#endif
#endif
