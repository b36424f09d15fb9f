/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/quintic/viscous,PairSPHQuinticViscous);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_QUINTIC_VISCOUS_H
#define LMP_PAIR_SPH_QUINTIC_VISCOUS_H

#include "pair.h"
#include "sphdem_passes.h"

#include "physics/sphdem_boundary_repulsion.h"
#include "physics/sphdem_eos_tait.h"
#include "physics/sphdem_kernel_quintic.h"
#include "physics/sphdem_viscosity.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairSPHQuinticViscous : public Pair, public SPHDEMPasses {
 public:
  // VISC_FULL_STAB_PERATOM: the stabiliser with per-atom viscosities (a power-law material)
  enum {
    VISC_NONE = 0,
    VISC_FULL = 1,
    VISC_MORRIS = 2,
    VISC_FULL_STAB = 3,
    VISC_FULL_STAB_PERATOM = 4
  };
  static constexpr double STAB_DEFAULT = 1.0;
  enum { BND_PAPER = 0, BND_ADAMI = 1 };
  enum { IFACE_PLAIN = 0, IFACE_ONESIDED = 1 };

  PairSPHQuinticViscous(class LAMMPS *);
  ~PairSPHQuinticViscous() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void *extract(const char *, int &) override;
  void *extract_peratom(const char *, int &) override;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // read by fixes and computes of the package
  int viscosity_mode() const { return visc_mode; }
  const SPHDEM::TaitEOS &eos_of(int itype) const { return eos[itype]; }
  double mu_of(int itype) const { return mu[itype]; }
  const SPHDEM::ViscosityLaw &law_of(int itype) const { return law[itype]; }
  // the stiffest viscous response of atom i (local or ghost) at the last compute(): mu of its
  // type, or max(1, n) mu_eff of a power-law material (physics/sphdem_viscosity.h)
  double mu_stiff_at(int i) const;
  // some material has a power law: per-atom viscosities (mu_eff, 'viscosity' of fix pair)
  bool variable_viscosity() const { return varmu != 0; }
  // hold every power-law particle at its stiffest viscosity of the last compute() (on), or let
  // the law follow the strain rate again (off): the linearised viscous operator of fix
  // sph/predcorr limits derived is then the Picard (frozen-viscosity) one, scaled to the tangent
  void freeze_viscosity(bool on);
  double h_of(int itype, int jtype) const { return hcoeff[itype][jtype]; }
  // type itype has an SPH material line (rho0, c0 > 0, mu, h): fluid or a virtual DEM type
  bool has_material(int itype) const { return material_set[itype] != 0; }
  // reproducible yes: the same result on any number of ranks (sphdem_pair_order.h)
  bool reproducible() const { return ordered != 0; }
  // the rates of the current state (x, v, rho) into f and drho (local and ghost rows, zeroed
  // by the caller; ghost rows not reverse-communicated), with no energy or virial tallies and
  // atom->f and atom->drho untouched: to apply the linearised operator (fix sph/predcorr
  // limits derived)
  void rates_into(double **f, double *drho);
  // the SPH pair style of the run, alone or in a hybrid (sph/quintic/viscous or sph-dem/coupled),
  // or null
  static PairSPHQuinticViscous *find(class LAMMPS *lmp);

 protected:
  int visc_request;       // viscosity keyword: VISC_FULL or VISC_MORRIS
  int visc_mode;          // what compute() does: VISC_NONE when every mu is 0
  double trace_factor;    // the 2/3 of eq. 6
  int dim;
  int bnd_mode;             // BND_PAPER: boundary particles are plain SPH particles
  std::string bnd_group;    // BND_ADAMI: the group of extrapolated boundary particles
  int bnd_groupbit;
  // boundary adami ... motion linear: the mirror takes the solid's linear velocity field
  // (sphdem_boundary_adami.h, AdamiMovingSolid), fitted over boundary neighbours of the same type
  int bnd_linear;
  double gvec[3];           // body acceleration for the boundary pressure (BND_ADAMI)
  std::string rep_group;    // repulsion keyword: boundary group, D, r0
  int rep_groupbit;
  SPHDEM::BoundaryRepulsion repulsion;
  // reproducible yes: a full neighbour list sorted by partner ID, every atom summing its own
  // pairs (sphdem_pair_order.h): the same result on any number of ranks and threads
  int ordered;
  bigint sorted_build;    // neighbor->lastcall when the list was last sorted
  // the mode of the neighbour loops: SPHDEM::FULL_OWN, or the half list's newton setting
  int pair_order() const;
  void sort_neighbours_if_rebuilt();

  // per type (1..ntypes)
  std::vector<SPHDEM::TaitEOS> eos;
  std::vector<double> mu;    // law[i].K: the Newtonian viscosity, or the power law's K
  std::vector<SPHDEM::ViscosityLaw> law;
  std::vector<int> material_set;
  int varmu;    // some material has a power law (init_style)
  // per type pair
  double **hcoeff;
  std::vector<SPHDEM::QuinticKernel> kern;    // (ntypes+1)^2, row-major

  // per atom (local + ghost)
  int nmax;
  double **eps;        // strain-rate tensor, nmax x ncomp (Voigt)
  double **gradv;      // SPH velocity gradient G^ab = dv^b/dx^a, nmax x ngrad
  double *sfac;        // per atom: sigma/rho^2 (ncomp values (FULL) or 1), 1/rho, mass
  double *vol;         // per atom m/rho (FULL)
  double *pressure;    // p, for output
  double *mueff;       // per atom mu_eff (a power-law material in the run), else null
  // freeze_viscosity(on): mu_stiff_at() of every local and ghost atom, which the stress and
  // the stabiliser then use
  std::vector<double> mufrozen;
  int frozen;
  double **veff;    // velocity seen by the SPH sums (BND_ADAMI: extrapolated on walls)
  double **bsum;    // Shepard sums of boundary particles (BND_ADAMI)
  double **ssum;    // least-squares sums of the solid's velocity field (motion linear)
  int ncomp, ngrad;
  double stab_beta;    // weight of the full-tensor stabiliser (stabilize keyword)
  // interface keyword: IFACE_ONESIDED sums the velocity gradient over neighbours of the same
  // viscosity, renormalised (sphdem_sph_stress.h); gradv then holds G, M and the count of the
  // other-viscosity neighbours (ngrad = 2 dim^2 + 1)
  int iface_mode;
  std::vector<double> same_visc;    // (ntypes+1)^2: 1 where the two types' mu are equal
  // density_diffusion keyword: delta of delta-SPH (0: off, the paper's continuity equation) and
  // its per type pair coefficient D = 2 delta h_ij (c0_i + c0_j)/2, (ntypes+1)^2
  double diff_delta;
  std::vector<double> diffc;
  // artificial_stress keyword: Monaghan's eps and the particle spacing dp (eps 0: off, the
  // paper's form), 1/W(dp) per type pair, (ntypes+1)^2, and the per-atom R = eps |p|/rho^2 of
  // the particles in tension (local and ghost; null when off)
  double art_eps, art_dp;
  // tensile_control keyword: the difference form of the pressure gradient for particles in
  // tension (sphdem_sph_stress.h); 0 off
  int tic;
  std::vector<double> wdpinv;
  double *rart;
  // gradient_correction mean group-ID: the kernel gradient of each type pair scaled by c_ab of
  // sphdem_kernel_quintic.h (GradientMoment), measured over the group at the first compute of
  // the first run (gc_needed) and kept for later runs and in restart files; gscale[a] = c_a (0:
  // not measured)
  std::string gc_group;    // empty: off (the paper's kernel gradient)
  int gc_groupbit, gc_needed;
  std::vector<double> gscale;
  std::vector<double> gc_sum;    // per atom (local + ghost): T_i, during the measurement
  void measure_gradient_scale();
  void apply_gradient_scale();
  // the types whose particles the measurement takes (here every type with a material)
  virtual bool gradient_sampled_type(int itype) const { return material_set[itype] != 0; }
  int comm_stage;     // which array pack_*_comm moves
  int layout_have;    // which per-atom arrays grow_peratom() made (options, threads)

  // the pairs and masses the SPH passes see: the whole neighbour list and the atoms' masses here;
  // pair sph-dem/coupled narrows both
  struct ListView {
    int inum;
    int *ilist, *numneigh, **firstneigh;
  } lv;
  // motion linear: the pairs of boundary particles of the same type that the fit of the solid's
  // velocity field sums over (here the whole list, the loop picks them; sph-dem/coupled keeps
  // them apart, as its SPH list has no pair of two virtual particles)
  ListView lv_solid;
  const double *pmass;    // per-atom mass for the SPH sums, or null for per-type masses
  virtual void select_pairs();

  // copies of the per-atom accumulators gradv and bsum: 1 here, the thread count in the OpenMP
  // variant (copy t starts at row t * nall; LAMMPS's per-thread layout)
  int nthr_alloc;
  // the pairs inside the cutoff and their kernel gradients (1/r) dW/dr, found by the strain-rate
  // pass and reused by the force pass (full viscosity: one kernel evaluation per pair and step)
  int maxpair_i;
  bigint maxpair;
  bigint *pair_off;
  int *pair_cnt;
  int *pair_j;
  double *pair_w;
  void pair_cache_setup();

  void allocate();
  void grow_peratom();
  void set_material(int, double, double, const SPHDEM::ViscosityLaw &, int);

  // The step as a list of passes (sphdem_passes.h), built once the options are known
  // (init_style): compute() runs it here, the threaded executor of the OpenMP variants
  // (sphdem_threaded.h) on threads
  enum {
    ARRAY_BSUM = 0,
    ARRAY_GRADV = 1,
    ARRAY_SSUM = 2
  };    // the per-atom sums of the ACC_ARRAY passes
  // the passes of this style's options; a derived style appends its own
  virtual void build_passes();
  void prepare_step(int) override;
  int pass_size(const Pass &) const override;
  double **pass_array(const Pass &, int &ncol) const override;
  bool serial_step() const override;

  // The passes' loops, each over a range of atoms. Neighbour loops take the list range
  // [iifrom, iito) and the accumulators they add to.
  void pressure_range(int ifrom, int ito);
  void volume_range(int ifrom, int ito);
  void boundary_range(int iifrom, int iito, double *B);
  void solid_range(int iifrom, int iito, double *S);
  void boundary_extrapolate(int ifrom, int ito);
  void wall_visc_range(int iifrom, int iito, double *B);
  void wall_visc_set(int ifrom, int ito);
  void strain_rate_range(const double *const *v, int iifrom, int iito, double *G);
  void stress_range(int ifrom, int ito);
  void eval_range(int evflag_, const double *const *v, int iifrom, int iito, double **f,
                  double *drho);
  void repulsion_range(int evflag_, int iifrom, int iito, double **f);
  // number of doubles per atom that boundary_range / strain_rate_range accumulate
  int nsum_boundary() const;
  // communication between the passes (called once, outside any threaded region)
  void boundary_comm_reverse();
  void boundary_comm_forward();
  void strain_rate_comm();
  // the velocities the sums see: the atoms' own, or with extrapolated wall velocities
  const double *const *sum_velocities() const;
  bool full_viscosity() const
  {
    return visc_mode == VISC_FULL || visc_mode == VISC_FULL_STAB ||
        visc_mode == VISC_FULL_STAB_PERATOM;
  }

  template <int EVFLAG, int NEWTON_PAIR> void repulsion_loop(int, int, double **);
  template <int NEWTON_PAIR, class F> void boundary_fluid_pairs(int, int, F &&);
  template <int NEWTON_PAIR, int LINEAR> void boundary_loop(int, int, double *);
  template <int NEWTON_PAIR> void solid_loop(int, int, double *);
  template <int NEWTON_PAIR> void wall_visc_loop(int, int, double *);
  template <int NEWTON_PAIR, int DIM, int ONESIDED>
  void strain_rate_loop(const double *const *, int, int, double *);
  template <int DIM> void renormalise_interface();
  // MU: MU_TYPE (the type's mu), MU_LAW (mu_eff from the strain rate, stored in mueff),
  // MU_FROZEN (mufrozen)
  enum { MU_TYPE = 0, MU_LAW = 1, MU_FROZEN = 2 };
  template <int DIM, int MU, int ART> void stress_loop(int, int);
  // the per-atom viscosities the stabiliser reads with VISC_FULL_STAB_PERATOM
  const double *stab_mu() const { return frozen ? mufrozen.data() : mueff; }
  template <int EVFLAG, int NEWTON_PAIR, int VISC, int DIM, int DIFF, int ART>
  void eval(const double *const *, int, int, double **, double *);
};

}    // namespace LAMMPS_NS

#endif
#endif
