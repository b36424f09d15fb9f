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

#include <vector>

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
  void end_of_step() override;
  void post_force(int) override;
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
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

 protected:
  enum { CHECK_NONE, CHECK_WARN, CHECK_ERROR };
  enum { LIMITS_RULE, LIMITS_DERIVED };
  static constexpr int NSTATE = 8;    // vn[3], rhon, aprev[3], drhoprev

  double dtv;
  int move_flag;    // 0: integrate density only (virtual boundary particles)
  int check_mode;
  int limits_mode;        // LIMITS_DERIVED: the viscous limit from the code's operator as well
  int lanczos_steps;      // Lanczos steps of that derivation
  int verlet_group;       // atoms on velocity Verlet whose velocities that operator acts on too
  int adapt_every;        // adapt: the step is set every adapt_every steps (0: fixed step)
  double adapt_safety;    // to adapt_safety times the smallest limit
  double adapt_dtmax;     // and at most adapt_dtmax (0: no bound)
  int rederive_every;     // limits derived: derived again every rederive_every steps (0: at setup)
  int prev_valid;         // the stored rates of the previous step are valid
  double **state;
  class PairSPHQuinticViscous *sph;
  class PairDEMLatticeBond
      *dem;    // the run's pair dem/latticebond (adapt takes its limit), or null
  // global vector: 1-5 the time-step limits (stored at setup), 6-9 the fluid state (computed
  // on request: mass, kinetic energy, largest |rho/rho0 - 1|, largest speed), 10 the derived
  // viscous limit (stored at setup)
  static constexpr int NLIMITS = 5;
  static constexpr int NOUTPUT = 10;
  double limits[NLIMITS];    // cfl, viscous, force, min, dt
  double derived_viscous;    // 1/lambda_max of the viscous operator (limits derived), or 0
  double setup_derived;      // its value at the last setup

  // limits derived: the operator's scratch arrays (local and ghost rows), the atoms it acts on
  double **fscratch;
  double *drhoscratch;
  int nscratch;
  std::vector<int> dof_atoms;
  std::vector<double> dof_weight;    // per DOF atom: its integrator's decay region, 1 or 1/2
  double trial_scale;                // speed of the trial velocity fields

  void check_timestep();
  void rule_limits(double *);
  double viscous_in_use() const;
  double smallest_limit() const;
  void check_density();
  double group_state(int);
  void store_rates();
  double viscous_decay_rate();
  void viscous_operator(const std::vector<double> &, std::vector<double> &,
                        const std::vector<double> &);
};

}    // namespace LAMMPS_NS

#endif
#endif
