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
  double rho_ratio;               // > 0: stop when |rho/rho0 - 1| exceeds it
  double vmax;                    // > 0: stop when |v| exceeds it (speed keyword)
  double mach;                    // > 0: stop when |v| > mach c0 of the SPH type (mach keyword)
  std::vector<double> mach_v2;    // per type: (mach c0)^2, or < 0 for a type without SPH material
  std::string region_id;          // stop when a particle leaves this region
  class Region *region;
  class PairSPHQuinticViscous *sph;
};

}    // namespace LAMMPS_NS

#endif
#endif
