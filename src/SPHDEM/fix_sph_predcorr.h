/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/predcorr,FixSPHPredCorr);
// clang-format on
#else

#ifndef LMP_FIX_SPH_PREDCORR_H
#define LMP_FIX_SPH_PREDCORR_H

#include "fix.h"

namespace LAMMPS_NS {

class FixSPHPredCorr : public Fix {
 public:
  FixSPHPredCorr(class LAMMPS *, int, char **);
  ~FixSPHPredCorr() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_vector(int) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 protected:
  enum { CHECK_NONE, CHECK_WARN, CHECK_ERROR };
  static constexpr int NSTATE = 8;    // vn[3], rhon, aprev[3], drhoprev

  double dtv;
  int move_flag;    // 0: integrate density only (virtual boundary particles)
  int check_mode;
  int prev_valid;    // the stored rates of the previous step are valid
  double **state;
  class PairSPHQuinticViscous *sph;
  // global vector: 1-5 the time-step limits (stored at setup), 6-9 the fluid state (computed
  // on request: mass, kinetic energy, largest |rho/rho0 - 1|, largest speed)
  static constexpr int NLIMITS = 5;
  static constexpr int NOUTPUT = 9;
  double limits[NLIMITS];    // cfl, viscous, force, min, dt

  void check_timestep();
  void check_density();
  double group_state(int);
  void store_rates();
};

}    // namespace LAMMPS_NS

#endif
#endif
