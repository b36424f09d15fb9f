/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style sph/quintic/viscous: weakly compressible viscous SPH with the quintic kernel.
   The formulas live in physics/ (kernel, equation of state, SPH stress); this file holds the
   LAMMPS glue: coefficients, the neighbour loops, communication and restart.
------------------------------------------------------------------------- */

#include "pair_sph_quintic_viscous.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include "pair_dem_latticebond.h"

#include "physics/sphdem_boundary_adami.h"
#include "physics/sphdem_sph_stress.h"
#include "sphdem_dispatch.h"
#include "sphdem_pair_order.h"
#include "sphdem_repro_sum.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using SPHDEM::QuinticKernel;
using SPHDEM::SymTensor;
using SPHDEM::Values;

namespace {
// COMM_WALLMU: the Shepard sums of the boundary viscosity (reverse), then mu_eff and the
// stress record of every atom (forward)
// COMM_GSUM: the gradient correction's T_i (reverse, once at its measurement)
enum { COMM_EPS = 0, COMM_BSUM = 1, COMM_VEFF = 2, COMM_WALLMU = 3, COMM_GSUM = 4 };
// a row of a contiguous LAMMPS n x 3 array (x, v, f), as the OPENMP package's dbl3_t
struct vec3 {
  double x, y, z;
};
}    // namespace

/* ---------------------------------------------------------------------- */

PairSPHQuinticViscous::PairSPHQuinticViscous(LAMMPS *lmp) :
    Pair(lmp), visc_request(VISC_FULL), visc_mode(VISC_NONE), trace_factor(2.0 / 3.0), dim(3),
    bnd_mode(BND_PAPER), bnd_groupbit(0), bnd_linear(0), rep_groupbit(0), ordered(0),
    sorted_build(-1), varmu(0), hcoeff(nullptr), nmax(0), eps(nullptr), gradv(nullptr),
    sfac(nullptr), vol(nullptr), pressure(nullptr), mueff(nullptr), frozen(0), veff(nullptr),
    bsum(nullptr), ssum(nullptr), ncomp(6), ngrad(9), stab_beta(0.0), iface_mode(IFACE_PLAIN),
    comm_stage(COMM_EPS), layout_have(-1), nthr_alloc(1), maxpair_i(0), maxpair(0),
    pair_off(nullptr), pair_cnt(nullptr), pair_j(nullptr), pair_w(nullptr)
{
  gvec[0] = gvec[1] = gvec[2] = 0.0;
  gc_groupbit = gc_needed = 0;
  diff_delta = art_eps = art_dp = 0.0;
  rart = nullptr;
  tic = 0;
  restartinfo = 1;
  single_enable = 0;
  one_coeff = 0;
  manybody_flag = 0;
  comm_forward = 0;
  comm_reverse = 0;
}

/* ---------------------------------------------------------------------- */

PairSPHQuinticViscous::~PairSPHQuinticViscous()
{
  memory->destroy(pair_off);
  memory->destroy(pair_cnt);
  memory->destroy(pair_j);
  memory->destroy(pair_w);
  memory->destroy(eps);
  memory->destroy(gradv);
  memory->destroy(sfac);
  memory->destroy(vol);
  memory->destroy(pressure);
  memory->destroy(mueff);
  memory->destroy(rart);
  memory->destroy(veff);
  memory->destroy(bsum);
  memory->destroy(ssum);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(hcoeff);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHQuinticViscous::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(hcoeff, n, n, "pair:h");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      hcoeff[i][j] = 0.0;
    }
  eos.assign(n, SPHDEM::TaitEOS());
  mu.assign(n, 0.0);
  law.assign(n, SPHDEM::ViscosityLaw());
  material_set.assign(n, 0);
  kern.assign((size_t) n * n, QuinticKernel());
  diffc.assign((size_t) n * n, 0.0);
  wdpinv.assign((size_t) n * n, 0.0);
}

/* ---------------------------------------------------------------------- */

PairSPHQuinticViscous *PairSPHQuinticViscous::find(LAMMPS *lmp)
{
  auto *p =
      dynamic_cast<PairSPHQuinticViscous *>(lmp->force->pair_match("^sph/quintic/viscous", 0));
  if (!p) p = dynamic_cast<PairSPHQuinticViscous *>(lmp->force->pair_match("^sph-dem/coupled", 0));
  return p;
}

/* ----------------------------------------------------------------------
   pair_style sph/quintic/viscous [viscosity full|morris] [trace value]
                                  [boundary paper|adami group-ID [motion particle|linear]]
                                  [gravity gx gy gz]
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::settings(int narg, char **arg)
{
  visc_request = VISC_FULL;
  trace_factor = 2.0 / 3.0;
  bnd_mode = BND_PAPER;
  bnd_group.clear();
  bnd_linear = 0;
  stab_beta = STAB_DEFAULT;
  iface_mode = IFACE_PLAIN;
  diff_delta = 0.0;
  art_eps = art_dp = 0.0;
  tic = 0;
  rep_group.clear();
  repulsion.set(0.0, 0.0);
  gvec[0] = gvec[1] = gvec[2] = 0.0;
  ordered = 0;
  gc_group.clear();
  gscale.clear();
  gc_needed = 1;
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "reproducible") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous reproducible", error);
      ordered = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "viscosity") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous viscosity", error);
      if (strcmp(arg[iarg + 1], "full") == 0)
        visc_request = VISC_FULL;
      else if (strcmp(arg[iarg + 1], "morris") == 0)
        visc_request = VISC_MORRIS;
      else
        error->all(FLERR, iarg + 1,
                   "Unknown pair_style sph/quintic/viscous viscosity form {}: use full or morris",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "trace") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous trace", error);
      trace_factor = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (trace_factor < 0.0 || trace_factor > 1.0)
        error->all(FLERR, iarg + 1, "Pair_style sph/quintic/viscous trace must be in [0,1], got {}",
                   trace_factor);
      iarg += 2;
    } else if (strcmp(arg[iarg], "boundary") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous boundary", error);
      if (strcmp(arg[iarg + 1], "paper") == 0) {
        bnd_mode = BND_PAPER;
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "adami") == 0) {
        if (iarg + 3 > narg)
          utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous boundary adami group-ID",
                                  error);
        bnd_mode = BND_ADAMI;
        bnd_group = arg[iarg + 2];
        iarg += 3;
        if (iarg < narg && strcmp(arg[iarg], "motion") == 0) {
          if (iarg + 2 > narg)
            utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous boundary adami motion",
                                    error);
          if (strcmp(arg[iarg + 1], "particle") == 0)
            bnd_linear = 0;
          else if (strcmp(arg[iarg + 1], "linear") == 0)
            bnd_linear = 1;
          else
            error->all(FLERR, iarg + 1,
                       "Unknown pair_style sph/quintic/viscous boundary adami motion {}: use "
                       "particle or linear",
                       arg[iarg + 1]);
          iarg += 2;
        }
      } else {
        error->all(
            FLERR, iarg + 1,
            "Unknown pair_style sph/quintic/viscous boundary treatment {}: use paper or adami",
            arg[iarg + 1]);
      }
    } else if (strcmp(arg[iarg], "stabilize") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous stabilize", error);
      stab_beta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (stab_beta < 0.0)
        error->all(FLERR, iarg + 1, "Pair_style sph/quintic/viscous stabilize must be >= 0, got {}",
                   stab_beta);
      iarg += 2;
    } else if (strcmp(arg[iarg], "interface") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous interface", error);
      if (strcmp(arg[iarg + 1], "plain") == 0)
        iface_mode = IFACE_PLAIN;
      else if (strcmp(arg[iarg + 1], "onesided") == 0)
        iface_mode = IFACE_ONESIDED;
      else
        error->all(
            FLERR, iarg + 1,
            "Unknown pair_style sph/quintic/viscous interface form {}: use plain or onesided",
            arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "density_diffusion") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous density_diffusion", error);
      diff_delta = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(diff_delta >= 0.0))
        error->all(FLERR, iarg + 1,
                   "Pair_style sph/quintic/viscous density_diffusion delta must be >= 0, got {}",
                   diff_delta);
      iarg += 2;
    } else if (strcmp(arg[iarg], "artificial_stress") == 0) {
      if (iarg + 3 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous artificial_stress eps dp",
                                error);
      art_eps = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      art_dp = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(art_eps >= 0.0))
        error->all(FLERR, iarg + 1,
                   "Pair_style sph/quintic/viscous artificial_stress eps must be >= 0, got {}",
                   art_eps);
      if (!(art_dp > 0.0))
        error->all(FLERR, iarg + 2,
                   "Pair_style sph/quintic/viscous artificial_stress: the particle spacing dp "
                   "must be > 0, got {}",
                   art_dp);
      iarg += 3;
    } else if (strcmp(arg[iarg], "tensile_control") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous tensile_control", error);
      tic = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "repulsion") == 0) {
      if (iarg + 4 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous repulsion group-ID D r0",
                                error);
      rep_group = arg[iarg + 1];
      const double D = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      const double r0 = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(D > 0.0))
        error->all(FLERR, iarg + 2,
                   "Pair_style sph/quintic/viscous repulsion D must be > 0, got {}", D);
      if (!(r0 > 0.0))
        error->all(FLERR, iarg + 3,
                   "Pair_style sph/quintic/viscous repulsion r0 must be > 0, got {}", r0);
      repulsion.set(D, r0);
      iarg += 4;
    } else if (strcmp(arg[iarg], "gradient_correction") == 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous gradient_correction", error);
      if (strcmp(arg[iarg + 1], "none") == 0) {
        gc_group.clear();
        iarg += 2;
      } else if (strcmp(arg[iarg + 1], "mean") == 0) {
        if (iarg + 3 > narg)
          utils::missing_cmd_args(
              FLERR, "pair_style sph/quintic/viscous gradient_correction mean group-ID", error);
        gc_group = arg[iarg + 2];
        iarg += 3;
      } else {
        error->all(FLERR, iarg + 1,
                   "Unknown pair_style sph/quintic/viscous gradient_correction {}: use none or "
                   "mean group-ID",
                   arg[iarg + 1]);
      }
    } else if (strcmp(arg[iarg], "gravity") == 0) {
      if (iarg + 4 > narg)
        utils::missing_cmd_args(FLERR, "pair_style sph/quintic/viscous gravity", error);
      for (int d = 0; d < 3; d++) gvec[d] = utils::numeric(FLERR, arg[iarg + 1 + d], false, lmp);
      iarg += 4;
    } else {
      error->all(FLERR, iarg, "Unknown pair_style sph/quintic/viscous keyword {}", arg[iarg]);
    }
  }
  if (tic && art_eps > 0.0)
    error->all(FLERR,
               "Pair_style sph/quintic/viscous: artificial_stress and tensile_control are two "
               "remedies for the same instability; give one");
}

/* ----------------------------------------------------------------------
   pair_coeff I J rho0 c0 mu h [gamma g] [powerlaw n mu_min mu_max [yield tau_y m]]
                                           material of types I (I..J must be a diagonal block);
                                           with powerlaw the mu column is the consistency K
   pair_coeff I J h                        smoothing length of a mixed pair only
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::coeff(int narg, char **arg)
{
  if (narg != 3 && narg < 6)
    error->all(
        FLERR,
        "Incorrect args for pair_coeff sph/quintic/viscous: expected "
        "'I J rho0 c0 mu h [gamma g] [powerlaw n mu_min mu_max [yield tau_y m]]' or 'I J h'");
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const double h = utils::numeric(FLERR, arg[narg == 3 ? 2 : 5], false, lmp);
  if (!(h > 0.0))
    error->all(FLERR, narg == 3 ? 2 : 5,
               "Pair_coeff sph/quintic/viscous: smoothing length h must be > 0, got {}", h);

  if (narg >= 6) {
    if (ilo != jlo || ihi != jhi)
      error->all(FLERR,
                 "Pair_coeff sph/quintic/viscous: material (rho0 c0 mu) is per type; give "
                 "it as 'I I ...' or '* * ...', and a mixed pair as 'I J h'");
    const double rho0 = utils::numeric(FLERR, arg[2], false, lmp);
    const double c0 = utils::numeric(FLERR, arg[3], false, lmp);
    const double mu_one = utils::numeric(FLERR, arg[4], false, lmp);
    int gamma = 7;
    SPHDEM::ViscosityLaw vlaw;
    vlaw.set_newtonian(mu_one);
    double tauy = 0.0, mreg = 0.0;
    int yield_arg = 0;
    for (int iarg = 6; iarg < narg;) {
      if (strcmp(arg[iarg], "gamma") == 0) {
        if (iarg + 2 > narg)
          utils::missing_cmd_args(FLERR, "pair_coeff sph/quintic/viscous gamma", error);
        gamma = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
        if (gamma < 1 || gamma > 15)
          error->all(FLERR, iarg + 1,
                     "Pair_coeff sph/quintic/viscous: gamma must be an integer in 1..15, got {}",
                     gamma);
        iarg += 2;
      } else if (strcmp(arg[iarg], "powerlaw") == 0) {
        if (iarg + 4 > narg)
          utils::missing_cmd_args(FLERR, "pair_coeff sph/quintic/viscous powerlaw n mu_min mu_max",
                                  error);
        const double n = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        const double lo = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        const double hi = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        if (!(n > 0.0) || !std::isfinite(n))
          error->all(FLERR, iarg + 1,
                     "Pair_coeff sph/quintic/viscous powerlaw: flow index n must be > 0, got {}",
                     n);
        if (!(lo >= 0.0))
          error->all(FLERR, iarg + 2,
                     "Pair_coeff sph/quintic/viscous powerlaw: mu_min must be >= 0, got {}", lo);
        if (!(hi >= lo) || !(hi > 0.0) || !std::isfinite(hi))
          error->all(FLERR, iarg + 3,
                     "Pair_coeff sph/quintic/viscous powerlaw: mu_max must be finite, > 0 and "
                     ">= mu_min = {}, got {}",
                     lo, hi);
        if (!(mu_one > 0.0))
          error->all(FLERR, 4,
                     "Pair_coeff sph/quintic/viscous powerlaw: the consistency K (the mu column) "
                     "must be > 0, got {}",
                     mu_one);
        vlaw.set_power(mu_one, n, lo, hi);
        iarg += 4;
      } else if (strcmp(arg[iarg], "yield") == 0) {
        if (iarg + 3 > narg)
          utils::missing_cmd_args(FLERR, "pair_coeff sph/quintic/viscous yield tau_y m", error);
        tauy = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        mreg = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
        if (!(tauy >= 0.0))
          error->all(FLERR, iarg + 1,
                     "Pair_coeff sph/quintic/viscous yield: tau_y must be >= 0, got {}", tauy);
        if (!(mreg > 0.0) || !std::isfinite(mreg))
          error->all(FLERR, iarg + 2,
                     "Pair_coeff sph/quintic/viscous yield: the regularisation m must be > 0, got "
                     "{}",
                     mreg);
        yield_arg = iarg;
        iarg += 3;
      } else {
        error->all(FLERR, iarg, "Unknown pair_coeff sph/quintic/viscous keyword {}", arg[iarg]);
      }
    }
    if (!(rho0 > 0.0))
      error->all(FLERR, 2, "Pair_coeff sph/quintic/viscous: rho0 must be > 0, got {}", rho0);
    if (!(c0 > 0.0))
      error->all(FLERR, 3, "Pair_coeff sph/quintic/viscous: c0 must be > 0, got {}", c0);
    if (!(mu_one >= 0.0))
      error->all(FLERR, 4, "Pair_coeff sph/quintic/viscous: viscosity mu must be >= 0, got {}",
                 mu_one);
    if (yield_arg) {
      if (!vlaw.power)
        error->all(FLERR, yield_arg,
                   "Pair_coeff sph/quintic/viscous: yield needs powerlaw n mu_min mu_max (a "
                   "Bingham material is powerlaw 1 with yield)");
      vlaw.set_yield(tauy, mreg);
    }
    for (int i = ilo; i <= ihi; i++) set_material(i, rho0, c0, vlaw, gamma);
  }

  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      hcoeff[i][j] = h;
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients (no I <= J pair)");
  // new coefficients: the gradient correction is measured again at the next run
  gc_needed = 1;
}

void PairSPHQuinticViscous::set_material(int i, double rho0, double c0,
                                         const SPHDEM::ViscosityLaw &vlaw, int gamma)
{
  eos[i].set(rho0, c0, gamma);
  law[i] = vlaw;
  mu[i] = vlaw.K;
  material_set[i] = 1;
}

/* ---------------------------------------------------------------------- */

void PairSPHQuinticViscous::init_style()
{
  if (atom->rho_flag != 1 || !atom->rho || !atom->drho)
    error->all(FLERR,
               "Pair sph/quintic/viscous needs per-atom density and density rate: use "
               "atom_style sph, or atom_style hybrid sphere sph");
  if (!comm->ghost_velocity)
    error->all(FLERR,
               "Pair sph/quintic/viscous needs ghost-atom velocities: add 'comm_modify vel yes'");
  dim = domain->dimension;
  if (atom->rmass_flag == 0 && atom->mass == nullptr)
    error->all(FLERR, "Pair sph/quintic/viscous needs per-type or per-atom masses");

  // skip what the deck does not ask for: no strain-rate pass and no communication when mu = 0
  // and no per-atom viscosity when every material is Newtonian
  double mumax = 0.0;
  varmu = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    if (material_set[i]) {
      mumax = MAX(mumax, law[i].largest());
      if (law[i].power) varmu = 1;
    }
  if (varmu && visc_request != VISC_FULL)
    error->all(FLERR,
               "Pair sph/quintic/viscous: a powerlaw material needs viscosity full (the Morris "
               "form has no strain rate)");
  visc_mode = (mumax > 0.0) ? visc_request : VISC_NONE;
  if (visc_mode == VISC_FULL && stab_beta > 0.0)
    visc_mode = varmu ? VISC_FULL_STAB_PERATOM : VISC_FULL_STAB;
  ncomp = (dim == 2) ? SymTensor<2>::N : SymTensor<3>::N;
  const bool full = full_viscosity();
  if (iface_mode == IFACE_ONESIDED && visc_request != VISC_FULL)
    error->all(FLERR,
               "Pair sph/quintic/viscous interface onesided needs viscosity full (the Morris form "
               "has no strain rate)");
  const bool onesided = full && (iface_mode == IFACE_ONESIDED);
  ngrad = onesided ? 2 * dim * dim + 1 : dim * dim;
  {
    const int ntp1 = atom->ntypes + 1;
    same_visc.assign((size_t) ntp1 * ntp1, 1.0);
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = 1; j <= atom->ntypes; j++)
        if (material_set[i] && material_set[j] && law[i] != law[j])
          same_visc[(size_t) i * ntp1 + j] = 0.0;
  }
  comm_forward = full ? ngrad : 0;
  comm_reverse = full ? ngrad : 0;
  if (bnd_mode == BND_ADAMI) {
    const int igroup = group->find(bnd_group);
    if (igroup < 0)
      error->all(FLERR, "Pair sph/quintic/viscous boundary adami: group {} does not exist",
                 bnd_group);
    bnd_groupbit = group->bitmask[igroup];
    comm_forward = MAX(comm_forward, 4);
    if (varmu && full) comm_forward = MAX(comm_forward, ncomp + 1);
    comm_reverse =
        MAX(comm_reverse,
            bnd_linear ? SPHDEM::AdamiMovingSolid::NSUM + SPHDEM::AdamiMovingSolid::NSOLID
                       : SPHDEM::AdamiBoundary::NSUM);
  }
  gc_groupbit = 0;
  if (!gc_group.empty()) {
    const int igroup = group->find(gc_group);
    if (igroup < 0)
      error->all(FLERR,
                 "Pair sph/quintic/viscous gradient_correction mean: group {} does not exist",
                 gc_group);
    gc_groupbit = group->bitmask[igroup];
    comm_reverse = MAX(comm_reverse, 1);
    if ((int) gscale.size() != atom->ntypes + 1) {
      gscale.assign(atom->ntypes + 1, 0.0);
      gc_needed = 1;
    }
  }
  rep_groupbit = 0;
  if (!rep_group.empty()) {
    const int igroup = group->find(rep_group);
    if (igroup < 0)
      error->all(FLERR, "Pair sph/quintic/viscous repulsion: group {} does not exist", rep_group);
    rep_groupbit = group->bitmask[igroup];
    for (int i = 1; i <= atom->ntypes; i++)
      for (int j = i; j <= atom->ntypes; j++)
        if (setflag[i][j] && hcoeff[i][j] > 0.0 && repulsion.r0 > 3.0 * hcoeff[i][j])
          error->all(FLERR,
                     "Pair sph/quintic/viscous repulsion r0 {} exceeds the pair cutoff 3h = {} of "
                     "types {} {}",
                     repulsion.r0, 3.0 * hcoeff[i][j], i, j);
  }

  // reproducible yes: a full list, each atom summing its own pairs (no f.r virial: the ghosts
  // carry no forces)
  neighbor->add_request(this, ordered ? NeighConst::REQ_FULL : NeighConst::REQ_DEFAULT);
  no_virial_fdotr_compute = ordered ? 1 : 0;
  sorted_build = -1;
  // some styles and walls with reproducible yes, others not (pair dem/latticebond checks it
  // where it is in the run)
  if (!PairDEMLatticeBond::find(lmp)) PairDEMLatticeBond::check_reproducible(lmp);
  build_passes();
}

int PairSPHQuinticViscous::pair_order() const
{
  return ordered ? SPHDEM::FULL_OWN : force->newton_pair;
}

// the full list in the order of the partners' IDs, after every build
void PairSPHQuinticViscous::sort_neighbours_if_rebuilt()
{
  if (!ordered || neighbor->lastcall == sorted_build) return;
  SPHDEM::sort_neighbours(list->inum, list->ilist, list->numneigh, list->firstneigh, atom->tag,
                          atom->x, NEIGHMASK);
  sorted_build = neighbor->lastcall;
}

/* ---------------------------------------------------------------------- */

double PairSPHQuinticViscous::init_one(int i, int j)
{
  for (int t : {i, j})
    if (!material_set[t])
      error->all(FLERR, Error::NOLASTLINE,
                 "Pair sph/quintic/viscous: type {} has no material; give "
                 "'pair_coeff {} {} rho0 c0 mu h'",
                 t, t, t);
  // no smoothing length of its own (a mixed pair, or sph-dem/coupled's "I J sph"): mix
  if (setflag[i][j] == 0 || !(hcoeff[i][j] > 0.0))
    hcoeff[i][j] = 0.5 * (hcoeff[i][i] + hcoeff[j][j]);

  hcoeff[j][i] = hcoeff[i][j];
  const int n = atom->ntypes + 1;
  kern[(size_t) i * n + j].set(hcoeff[i][j], domain->dimension);
  // gradient_correction mean: the measured scale (the measurement itself sees the paper's kernel)
  if (!gc_group.empty() && !gc_needed && (int) gscale.size() > MAX(i, j))
    kern[(size_t) i * n + j].scale_gradient(
        SPHDEM::GradientMoment::pair_scale(gscale[i], gscale[j]));
  kern[(size_t) j * n + i] = kern[(size_t) i * n + j];
  diffc[(size_t) i * n + j] = diffc[(size_t) j * n + i] =
      2.0 * diff_delta * hcoeff[i][j] * 0.5 * (eos[i].c0 + eos[j].c0);
  const double cut = kern[(size_t) i * n + j].cut;
  wdpinv[(size_t) i * n + j] = wdpinv[(size_t) j * n + i] = 0.0;
  if (art_eps > 0.0) {
    const double wdp = kern[(size_t) i * n + j].W(art_dp);
    if (!(wdp > 0.0))
      error->all(FLERR, Error::NOLASTLINE,
                 "Pair sph/quintic/viscous artificial_stress: the spacing dp {:.4g} is outside "
                 "the kernel support 3 h = {:.4g} of type pair {} {}; dp is the initial particle "
                 "spacing, about h",
                 art_dp, cut, i, j);
    wdpinv[(size_t) i * n + j] = wdpinv[(size_t) j * n + i] = 1.0 / wdp;
  }
  // a support longer than a periodic box edge makes every particle interact with its own images
  // (and LAMMPS would build ghosts for every image: an h of metres in a millimetre box does not
  // end): stop, and name the cause
  for (int d = 0; d < domain->dimension; d++)
    if (domain->periodicity[d] && cut > domain->prd[d])
      error->all(FLERR, Error::NOLASTLINE,
                 "Pair sph/quintic/viscous: the kernel support {:.4g} of type pair {} {} (3 h, "
                 "h = {:.4g}) is longer than the periodic box edge {:.4g} in {}; h is about the "
                 "particle spacing: give a smaller h in pair_coeff",
                 cut, i, j, hcoeff[i][j], domain->prd[d], "xyz"[d]);
  return cut;
}

/* ---------------------------------------------------------------------- */

void PairSPHQuinticViscous::grow_peratom()
{
  // only the arrays the deck's options read: no strain rate without full viscosity, no boundary
  // sums without boundary adami
  const bool full = full_viscosity();
  const bool adami = (bnd_mode == BND_ADAMI);
  const bool linear = adami && bnd_linear;
  const bool varvisc = full && varmu;
  const bool art = art_eps > 0.0;
  const int layout = (full ? 1 : 0) | (adami ? 2 : 0) | (linear ? 4 : 0) | (dim << 3) |
      (ngrad << 5) | (varvisc ? 1 << 10 : 0) | (art ? 1 << 11 : 0) | (nthr_alloc << 12);
  if (atom->nmax <= nmax && layout == layout_have) return;
  nmax = atom->nmax;
  layout_have = layout;
  memory->destroy(eps);
  memory->destroy(gradv);
  memory->destroy(sfac);
  memory->destroy(vol);
  memory->destroy(pressure);
  memory->destroy(mueff);
  memory->destroy(rart);
  memory->destroy(veff);
  memory->destroy(bsum);
  memory->destroy(ssum);
  if (varvisc) memory->create(mueff, nmax, "pair:mueff");
  if (art) memory->create(rart, nmax, "pair:rart");
  if (full) {
    memory->create(eps, nmax, ncomp, "pair:eps");
    memory->create(gradv, nmax * nthr_alloc, ngrad, "pair:gradv");
  }
  if (adami) {
    memory->create(veff, nmax, 3, "pair:veff");
    memory->create(bsum, nmax * nthr_alloc, nsum_boundary(), "pair:bsum");
  }
  if (linear)
    memory->create(ssum, nmax * nthr_alloc, SPHDEM::AdamiMovingSolid::NSOLID, "pair:ssum");
  memory->create(sfac, (bigint) nmax * ((full ? ncomp : 1) + 2), "pair:sfac");
  if (full) memory->create(vol, nmax, "pair:vol");
  memory->create(pressure, nmax, "pair:pressure");
}

/* ---------------------------------------------------------------------- */

void PairSPHQuinticViscous::select_pairs()
{
  sort_neighbours_if_rebuilt();
  lv.inum = list->inum;
  lv.ilist = list->ilist;
  lv.numneigh = list->numneigh;
  lv.firstneigh = list->firstneigh;
  pmass = atom->rmass;
  lv_solid = lv;
}

/* ----------------------------------------------------------------------
   the step: the passes of build_passes(), here one after the other over their whole ranges;
   the OpenMP variants run the same list on threads (pair_sph_threaded.h)
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  prepare_step(1);
  pass_evflag = evflag;
  run_passes(atom->nlocal + atom->nghost, atom->f, atom->drho);
  if (vflag_fdotr) virial_fdotr_compute();
  finish_step();
}

double PairSPHQuinticViscous::mu_stiff_at(int i) const
{
  const int t = atom->type[i];
  return mueff ? mueff[i] * law[t].tangent_factor() : mu[t];
}

void PairSPHQuinticViscous::freeze_viscosity(bool on)
{
  frozen = 0;
  if (!on || !mueff) return;
  const int nall = atom->nlocal + atom->nghost;
  mufrozen.resize(nall);
  for (int i = 0; i < nall; i++) mufrozen[i] = mu_stiff_at(i);
  frozen = 1;
}

void PairSPHQuinticViscous::rates_into(double **fout, double *drhoout)
{
  // the passes tally with pass_evflag (and the DEM-type contacts with evflag): both off here,
  // so that the energy and virial of the last compute() stay as they are
  const int save[3] = {evflag, pass_evflag, eflag_either};
  evflag = pass_evflag = eflag_either = 0;
  prepare_step(1);
  run_passes(atom->nlocal + atom->nghost, fout, drhoout);
  evflag = save[0];
  pass_evflag = save[1];
  eflag_either = save[2];
}

// (the OpenMP executor needs nthreads copies of the ACC_ARRAY sums)
void PairSPHQuinticViscous::prepare_step(int nthreads)
{
  nthr_alloc = MAX(nthr_alloc, nthreads);
  grow_peratom();
  select_pairs();
  if (gc_groupbit && gc_needed) measure_gradient_scale();
}

/* ----------------------------------------------------------------------
   gradient_correction mean: T_i (sphdem_kernel_quintic.h, GradientMoment) of every atom over
   the SPH pairs, with the unscaled kernels; its sum per type over the owned atoms of the group
   (boundary adami particles and the types gradient_sampled_type() leaves out excepted), summed
   over the ranks in an order-independent way (sphdem_repro_sum.h), so that c is the same on any
   number of ranks wherever T_i is (reproducible yes); then c_a and the scaled kernels
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::measure_gradient_scale()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double *const *const x = atom->x;
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const double *const rho = atom->rho;
  const double *const mass = atom->mass;
  const int nt = atom->ntypes;
  const int ntp1 = nt + 1;
  const int order = pair_order();
  gc_sum.assign(nall, 0.0);
  auto volume = [&](int k) {
    return (pmass ? pmass[k] : mass[type[k]]) / rho[k];
  };
  for (int ii = 0; ii < lv.inum; ii++) {
    const int i = lv.ilist[ii];
    const int *const jlist = lv.firstneigh[i];
    const int jnum = lv.numneigh[i];
    const QuinticKernel *const Ki = kern.data() + (size_t) type[i] * ntp1;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const QuinticKernel &k = Ki[type[j]];
      if (rsq >= k.cutsq) continue;
      const double g = SPHDEM::GradientMoment::term(rsq, k.dW_over_r(sqrt(rsq)));
      gc_sum[i] += volume(j) * g;
      if (order == SPHDEM::HALF_NEWTON_ON || (order == SPHDEM::HALF_NEWTON_OFF && j < nlocal))
        gc_sum[j] += volume(i) * g;
    }
  }
  if (order == SPHDEM::HALF_NEWTON_ON) {
    comm_stage = COMM_GSUM;
    comm->reverse_comm(this);
  }

  auto sampled = [&](int i) {
    return (mask[i] & gc_groupbit) && !(bnd_groupbit && (mask[i] & bnd_groupbit)) &&
        gradient_sampled_type(type[i]);
  };
  std::vector<double> bound(ntp1, 0.0), cnt(ntp1, 0.0), all(ntp1);
  for (int i = 0; i < nlocal; i++)
    if (sampled(i)) {
      bound[type[i]] = MAX(bound[type[i]], fabs(gc_sum[i]));
      cnt[type[i]] += 1.0;
    }
  MPI_Allreduce(bound.data(), all.data(), ntp1, MPI_DOUBLE, MPI_MAX, world);
  bound = all;
  MPI_Allreduce(cnt.data(), all.data(), ntp1, MPI_DOUBLE, MPI_SUM, world);
  cnt = all;
  std::vector<SPHDEM::ReproSum> rs(ntp1);
  for (int t = 1; t <= nt; t++) rs[t].setup(bound[t], cnt[t]);
  std::vector<double> fold(2 * ntp1, 0.0), folds(2 * ntp1);
  for (int i = 0; i < nlocal; i++)
    if (sampled(i)) rs[type[i]].add(gc_sum[i], &fold[2 * type[i]]);
  MPI_Allreduce(fold.data(), folds.data(), 2 * ntp1, MPI_DOUBLE, MPI_SUM, world);

  gscale.assign(ntp1, 0.0);
  bool any = false;
  for (int t = 1; t <= nt; t++) {
    const double tsum = SPHDEM::ReproSum::total(&folds[2 * t]);
    gscale[t] = SPHDEM::GradientMoment::type_scale(dim, cnt[t], tsum);
    if (gscale[t] > 0.0) {
      any = true;
      if (comm->me == 0)
        utils::logmesg(lmp,
                       "  gradient correction: type {} c = {:.9f} (tr M/d - 1 = {:+.4e}) over {} "
                       "particles of group {}\n",
                       t, gscale[t], 1.0 / gscale[t] - 1.0, (bigint) cnt[t], gc_group);
    }
  }
  if (!any)
    error->all(FLERR,
               "Pair sph/quintic/viscous gradient_correction mean: group {} has no SPH particle "
               "to measure (fluid or material types, not boundary adami particles)",
               gc_group);
  gc_needed = 0;
  gc_sum.clear();
  gc_sum.shrink_to_fit();
  apply_gradient_scale();
}

// the kernels of init_one(), their gradients scaled by c_ab (they were unscaled at the
// measurement)
void PairSPHQuinticViscous::apply_gradient_scale()
{
  const int ntp1 = atom->ntypes + 1;
  for (int i = 1; i < ntp1; i++)
    for (int j = 1; j < ntp1; j++)
      kern[(size_t) i * ntp1 + j].scale_gradient(
          SPHDEM::GradientMoment::pair_scale(gscale[i], gscale[j]));
}

int PairSPHQuinticViscous::pass_size(const Pass &p) const
{
  switch (p.range) {
    case RANGE_NALL:
      return atom->nlocal + atom->nghost;
    case RANGE_NLOCAL:
      return atom->nlocal;
    case RANGE_LIST:
      return lv.inum;
    case RANGE_COUNT:
      return p.count();
    default:
      return 0;
  }
}

double **PairSPHQuinticViscous::pass_array(const Pass &p, int &ncol) const
{
  if (p.array == ARRAY_BSUM) {
    ncol = nsum_boundary();
    return bsum;
  }
  if (p.array == ARRAY_SSUM) {
    ncol = SPHDEM::AdamiMovingSolid::NSOLID;
    return ssum;
  }
  ncol = ngrad;
  return gradv;
}

// the OpenMP executor tallies no per-pair virial (it takes f.r); SPH has no pair energy
bool PairSPHQuinticViscous::serial_step() const
{
  return vflag_either || eflag_atom;
}

/* ----------------------------------------------------------------------
   [boundary sums (adami): pressures, Shepard sums, extrapolation], [strain rate (full
   viscosity): volumes, pair cache, velocity gradient], stress, momentum and continuity,
   [repulsion]; only the passes the options need
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::build_passes()
{
  using T = const PassTarget &;
  passes.clear();
  if (bnd_mode == BND_ADAMI) {
    passes.push_back({RANGE_NALL, ACC_NONE, [this](int a, int b, T) {
                        pressure_range(a, b);
                      }});
    if (bnd_linear)
      passes.push_back({RANGE_COUNT, ACC_ARRAY,
                        [this](int a, int b, T t) {
                          solid_range(a, b, t.acc);
                        },
                        nullptr,
                        [this]() {
                          return lv_solid.inum;
                        },
                        ARRAY_SSUM});
    passes.push_back({RANGE_LIST, ACC_ARRAY,
                      [this](int a, int b, T t) {
                        boundary_range(a, b, t.acc);
                      },
                      [this]() {
                        boundary_comm_reverse();
                      },
                      nullptr, ARRAY_BSUM});
    passes.push_back({RANGE_NLOCAL, ACC_NONE,
                      [this](int a, int b, T) {
                        boundary_extrapolate(a, b);
                      },
                      [this]() {
                        boundary_comm_forward();
                      }});
  }
  if (full_viscosity()) {
    passes.push_back({RANGE_NALL, ACC_NONE, [this](int a, int b, T) {
                        volume_range(a, b);
                      }});
    passes.push_back({RANGE_ONCE, ACC_NONE, [this](int, int, T) {
                        pair_cache_setup();
                      }});
    passes.push_back({RANGE_LIST, ACC_ARRAY,
                      [this](int a, int b, T t) {
                        strain_rate_range(sum_velocities(), a, b, t.acc);
                      },
                      [this]() {
                        strain_rate_comm();
                      },
                      nullptr, ARRAY_GRADV});
  }
  passes.push_back({RANGE_NALL, ACC_NONE, [this](int a, int b, T) {
                      stress_range(a, b);
                    }});
  // boundary adami with a power-law material: the boundary particles take their fluid
  // neighbours' mu_eff (Shepard average, as their velocity and pressure), not the law at the
  // strain rate of the extrapolated velocities (the sums reuse bsum, whose extrapolation is done)
  if (bnd_mode == BND_ADAMI && varmu && full_viscosity()) {
    passes.push_back({RANGE_LIST, ACC_ARRAY,
                      [this](int a, int b, T t) {
                        wall_visc_range(a, b, t.acc);
                      },
                      [this]() {
                        comm_stage = COMM_WALLMU;
                        if (force->newton_pair && !ordered) comm->reverse_comm(this);
                      },
                      nullptr, ARRAY_BSUM});
    passes.push_back({RANGE_NLOCAL, ACC_NONE,
                      [this](int a, int b, T) {
                        wall_visc_set(a, b);
                      },
                      [this]() {
                        comm_stage = COMM_WALLMU;
                        comm->forward_comm(this);
                      }});
  }
  passes.push_back({RANGE_LIST, ACC_FORCE, [this](int a, int b, T t) {
                      eval_range(pass_evflag, sum_velocities(), a, b, t.f, t.drho);
                    }});
  if (rep_groupbit)
    passes.push_back({RANGE_LIST, ACC_FORCE, [this](int a, int b, T t) {
                        repulsion_range(pass_evflag, a, b, t.f);
                      }});
}

const double *const *PairSPHQuinticViscous::sum_velocities() const
{
  return (bnd_mode == BND_ADAMI) ? veff : atom->v;
}

int PairSPHQuinticViscous::nsum_boundary() const
{
  return bnd_linear ? SPHDEM::AdamiMovingSolid::NSUM : SPHDEM::AdamiBoundary::NSUM;
}

/* ----------------------------------------------------------------------
   dispatch of the neighbour passes on newton, dimension and viscosity: once per call, so that
   the inner loops carry no option branches
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::repulsion_range(int evflag_, int iifrom, int iito, double **f)
{
  SPHDEM::dispatch(
      [&](auto EV, auto NP) {
        repulsion_loop<EV(), NP()>(iifrom, iito, f);
      },
      Values<0, 1>{}, evflag_, Values<0, 1, SPHDEM::FULL_OWN>{}, pair_order());
}

void PairSPHQuinticViscous::boundary_range(int iifrom, int iito, double *B)
{
  SPHDEM::dispatch(
      [&](auto NP, auto LIN) {
        boundary_loop<NP(), LIN()>(iifrom, iito, B);
      },
      Values<0, 1, SPHDEM::FULL_OWN>{}, pair_order(), Values<0, 1>{}, bnd_linear);
}

void PairSPHQuinticViscous::solid_range(int iifrom, int iito, double *S)
{
  SPHDEM::dispatch(
      [&](auto NP) {
        solid_loop<NP()>(iifrom, iito, S);
      },
      Values<0, 1, SPHDEM::FULL_OWN>{}, pair_order());
}

void PairSPHQuinticViscous::strain_rate_range(const double *const *v, int iifrom, int iito,
                                              double *G)
{
  SPHDEM::dispatch(
      [&](auto NP, auto D, auto OS) {
        strain_rate_loop<NP(), D(), OS()>(v, iifrom, iito, G);
      },
      Values<0, 1, SPHDEM::FULL_OWN>{}, pair_order(), Values<2, 3>{}, dim, Values<0, 1>{},
      ngrad > dim * dim ? 1 : 0);
}

void PairSPHQuinticViscous::stress_range(int ifrom, int ito)
{
  const int mumode = !mueff ? MU_TYPE : (frozen ? MU_FROZEN : MU_LAW);
  SPHDEM::dispatch(
      [&](auto D, auto MU, auto ART) {
        stress_loop<D(), MU(), ART()>(ifrom, ito);
      },
      Values<2, 3>{}, dim, Values<MU_TYPE, MU_LAW, MU_FROZEN>{}, mumode, Values<0, 1>{},
      rart ? 1 : 0);
}

void PairSPHQuinticViscous::eval_range(int evflag_, const double *const *v, int iifrom, int iito,
                                       double **f, double *drho)
{
  SPHDEM::dispatch(
      [&](auto EV, auto NP, auto V, auto D, auto DF, auto AS) {
        eval<EV(), NP(), V(), D(), DF(), AS()>(v, iifrom, iito, f, drho);
      },
      Values<0, 1>{}, evflag_, Values<0, 1, SPHDEM::FULL_OWN>{}, pair_order(),
      Values<VISC_NONE, VISC_FULL, VISC_MORRIS, VISC_FULL_STAB, VISC_FULL_STAB_PERATOM>{},
      visc_mode, Values<2, 3>{}, dim, Values<0, 1>{}, diff_delta > 0.0 ? 1 : 0, Values<0, 1, 2>{},
      rart ? 1 : (tic ? 2 : 0));
}

/* ----------------------------------------------------------------------
   optional pass (repulsion keyword only): boundary repulsion on approaching fluid particles
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_PAIR>
void PairSPHQuinticViscous::repulsion_loop(int iifrom, int iito, double **const f)
{
  const double *const *const x = atom->x;
  const double *const rmass = pmass;    // per-atom SPH mass, or null: per-type mass
  const double *const mass = atom->mass;
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int bbit = rep_groupbit;
  const double r0sq = repulsion.r0sq;

  const int *const ilist = lv.ilist;
  const int *const numneigh = lv.numneigh;
  int **const firstneigh = lv.firstneigh;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const bool ib = (mask[i] & bbit) != 0;
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool jb = (mask[j] & bbit) != 0;
      if (ib == jb) continue;
      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      if (rsq >= r0sq) continue;
      // the acceleration acts on the fluid member of the pair, with its mass
      const int fl = ib ? j : i;
      const double mf = rmass ? rmass[fl] : mass[type[fl]];
      const double fpair = mf * repulsion.coef(rsq);    // F_i = fpair * (x_i - x_j)
      f[i][0] += delx * fpair;
      f[i][1] += dely * fpair;
      f[i][2] += delz * fpair;
      if (SPHDEM::adds_to_j<NEWTON_PAIR>(j, nlocal)) {
        f[j][0] -= delx * fpair;
        f[j][1] -= dely * fpair;
        f[j][2] -= delz * fpair;
      }
      if (EVFLAG) {
        if (NEWTON_PAIR == SPHDEM::FULL_OWN)
          ev_tally_full(i, 0.0, 0.0, fpair, delx, dely, delz);
        else
          ev_tally(i, j, nlocal, NEWTON_PAIR, 0.0, 0.0, fpair, delx, dely, delz);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   pressure of atoms [ifrom, ito) (local and ghost) from their densities
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::pressure_range(int ifrom, int ito)
{
  const double *const rho = atom->rho;
  const int *const type = atom->type;
  for (int i = ifrom; i < ito; i++) pressure[i] = eos[type[i]].pressure(rho[i]);
}

/* ----------------------------------------------------------------------
   particle volumes m/rho of atoms [ifrom, ito) (local and ghost), for the strain-rate pass
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::volume_range(int ifrom, int ito)
{
  const double *const rho = atom->rho;
  const double *const rmass = pmass;    // per-atom SPH mass, or null: per-type mass
  const double *const mass = atom->mass;
  const int *const type = atom->type;
  for (int i = ifrom; i < ito; i++)
    vol[i] = (rho[i] > 0.0) ? (rmass ? rmass[i] : mass[type[i]]) / rho[i] : 0.0;
}

/* ----------------------------------------------------------------------
   the pairs of a boundary particle w (bnd_groupbit) and a non-boundary particle f within the
   cutoff, in the list range [iifrom, iito): fn(w, f, W_wf, d) with d = x_w - x_f, once per pair
   for the sums of w (with a half list also where w is the neighbour; with the full list of
   reproducible yes each boundary particle sums its own pairs)
------------------------------------------------------------------------- */

template <int NEWTON_PAIR, class F>
void PairSPHQuinticViscous::boundary_fluid_pairs(int iifrom, int iito, F &&fn)
{
  const double *const *const x = atom->x;
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int ntp1 = atom->ntypes + 1;
  const QuinticKernel *const K = kern.data();
  const int bbit = bnd_groupbit;

  const int *const ilist = lv.ilist;
  const int *const numneigh = lv.numneigh;
  int **const firstneigh = lv.firstneigh;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const bool ib = (mask[i] & bbit) != 0;
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const QuinticKernel *const Ki = K + (size_t) type[i] * ntp1;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool jb = (mask[j] & bbit) != 0;
      if (ib == jb) continue;
      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const QuinticKernel &k = Ki[type[j]];
      if (rsq >= k.cutsq) continue;
      const double W = k.W(sqrt(rsq));
      if (ib) {
        const double d[3] = {delx, dely, delz};
        fn(i, j, W, d);
      } else if (SPHDEM::adds_to_j<NEWTON_PAIR>(j, nlocal)) {
        const double d[3] = {-delx, -dely, -delz};
        fn(j, i, W, d);
      }
    }
  }
}

/* ----------------------------------------------------------------------
   pass 0 (boundary adami only): Shepard sums of fluid neighbours of every boundary particle into
   B (nall x NSUM, zeroed by the caller), then (boundary_extrapolate) its extrapolated velocity
   (veff) and density (atom->rho), sent to the ghosts
------------------------------------------------------------------------- */

template <int NEWTON_PAIR, int LINEAR>
void PairSPHQuinticViscous::boundary_loop(int iifrom, int iito, double *const B)
{
  constexpr int NS = LINEAR ? SPHDEM::AdamiMovingSolid::NSUM : SPHDEM::AdamiBoundary::NSUM;
  const double *const *const v = atom->v;
  const double *const rho = atom->rho;
  boundary_fluid_pairs<NEWTON_PAIR>(iifrom, iito, [&](int w, int f, double W, const double *d) {
    const double gdr = gvec[0] * d[0] + gvec[1] * d[1] + gvec[2] * d[2];    // g . (x_w - x_f)
    SPHDEM::AdamiBoundary::add_fluid(B + (size_t) w * NS, W, v[f], pressure[f], rho[f], gdr);
    if (LINEAR) {
      const double r[3] = {-d[0], -d[1], -d[2]};    // x_f - x_w
      SPHDEM::AdamiMovingSolid::add_moment(B + (size_t) w * NS, W, r);
    }
  });
}

/* ----------------------------------------------------------------------
   pass 0a (boundary adami ... motion linear only): least-squares sums of the solid's velocity
   field over the pairs of boundary particles of the same type into S (nall x NSOLID, zeroed by
   the caller); the same kernel weights as the Shepard sums
------------------------------------------------------------------------- */

template <int NEWTON_PAIR>
void PairSPHQuinticViscous::solid_loop(int iifrom, int iito, double *const S)
{
  constexpr int NS = SPHDEM::AdamiMovingSolid::NSOLID;
  const double *const *const x = atom->x;
  const double *const *const v = atom->v;
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int ntp1 = atom->ntypes + 1;
  const QuinticKernel *const K = kern.data();
  const int bbit = bnd_groupbit;

  const int *const ilist = lv_solid.ilist;
  const int *const numneigh = lv_solid.numneigh;
  int **const firstneigh = lv_solid.firstneigh;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    if (!(mask[i] & bbit)) continue;
    const int itype = type[i];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const QuinticKernel &k = K[(size_t) itype * ntp1 + itype];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (type[j] != itype || !(mask[j] & bbit)) continue;
      const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double rsq = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (rsq >= k.cutsq) continue;
      const double W = k.W(sqrt(rsq));
      const double dv[3] = {v[j][0] - v[i][0], v[j][1] - v[i][1], v[j][2] - v[i][2]};
      // the same products for j (d and dv both change sign)
      SPHDEM::AdamiMovingSolid::add_solid(S + (size_t) i * NS, W, d, dv);
      if (SPHDEM::adds_to_j<NEWTON_PAIR>(j, nlocal))
        SPHDEM::AdamiMovingSolid::add_solid(S + (size_t) j * NS, W, d, dv);
    }
  }
}

/* ----------------------------------------------------------------------
   boundary adami with a power-law material: Shepard sums sum_j W_ij mu_j, sum_j W_ij of each
   boundary particle i over its fluid neighbours j (2 columns of B, nsum_boundary() wide), and
   the boundary particles' mu_eff = their ratio with the stress record from it. Frozen
   viscosities (freeze_viscosity) stay as they are.
------------------------------------------------------------------------- */

template <int NEWTON_PAIR>
void PairSPHQuinticViscous::wall_visc_loop(int iifrom, int iito, double *const B)
{
  const int NS = nsum_boundary();
  const double *const mue = mueff;
  boundary_fluid_pairs<NEWTON_PAIR>(iifrom, iito, [&](int w, int f, double W, const double *) {
    B[(size_t) w * NS] += W * mue[f];
    B[(size_t) w * NS + 1] += W;
  });
}

void PairSPHQuinticViscous::wall_visc_range(int iifrom, int iito, double *B)
{
  if (frozen) return;
  SPHDEM::dispatch(
      [&](auto NP) {
        wall_visc_loop<NP()>(iifrom, iito, B);
      },
      Values<0, 1, SPHDEM::FULL_OWN>{}, pair_order());
}

void PairSPHQuinticViscous::wall_visc_set(int ifrom, int ito)
{
  if (frozen) return;
  const int NS = nsum_boundary();
  const int *const mask = atom->mask;
  const double *const rho = atom->rho;
  const double *const B = bsum[0];
  const int nr = ncomp + 2;
  for (int i = ifrom; i < ito; i++) {
    if (!(mask[i] & bnd_groupbit) || !(B[(size_t) i * NS + 1] > 0.0) || !(rho[i] > 0.0)) continue;
    mueff[i] = B[(size_t) i * NS] / B[(size_t) i * NS + 1];
    if (dim == 2)
      SPHDEM::stress_over_rhosq<2>(sfac + (size_t) i * nr, pressure[i], mueff[i], eps[i], rho[i]);
    else
      SPHDEM::stress_over_rhosq<3>(sfac + (size_t) i * nr, pressure[i], mueff[i], eps[i], rho[i]);
  }
}

void PairSPHQuinticViscous::boundary_comm_reverse()
{
  comm_stage = COMM_BSUM;
  if (force->newton_pair && !ordered) comm->reverse_comm(this);
}

void PairSPHQuinticViscous::boundary_extrapolate(int ifrom, int ito)
{
  const double *const *const v = atom->v;
  double *const rho = atom->rho;
  const int *const type = atom->type;
  const int *const mask = atom->mask;
  const int bbit = bnd_groupbit;
  for (int i = ifrom; i < ito; i++) {
    if (mask[i] & bbit) {
      // the wall velocity of the mirror: the particle's own, or the solid's field (motion linear)
      const double *vwall = v[i];
      double vlin[3];
      if (bnd_linear) {
        SPHDEM::AdamiMovingSolid::wall_velocity(bsum[i], ssum[i], v[i], vlin);
        vwall = vlin;
      }
      double rhow;
      SPHDEM::AdamiBoundary::finish(bsum[i], vwall, eos[type[i]], veff[i], rhow);
      rho[i] = rhow;
    } else {
      veff[i][0] = v[i][0];
      veff[i][1] = v[i][1];
      veff[i][2] = v[i][2];
    }
  }
}

void PairSPHQuinticViscous::boundary_comm_forward()
{
  comm_stage = COMM_VEFF;
  comm->forward_comm(this);
}

/* ----------------------------------------------------------------------
   pass 1 (full viscosity only): SPH velocity gradient of every local atom into G (nall x ngrad,
   zeroed by the caller); strain_rate_comm then sums and sends the ghosts'
------------------------------------------------------------------------- */

template <int NEWTON_PAIR, int DIM, int ONESIDED>
void PairSPHQuinticViscous::strain_rate_loop(const double *const *const v, int iifrom, int iito,
                                             double *const G)
{
  constexpr int NG = DIM * DIM;
  constexpr int NS = ONESIDED ? 2 * NG + 1 : NG;    // per atom: G [, M, other-viscosity count]
  const auto *const xx = (const vec3 *) atom->x[0];
  const auto *const vv = (const vec3 *) v[0];
  const double *const V = vol;    // m/rho of local and ghost atoms
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;
  const int ntp1 = atom->ntypes + 1;
  const QuinticKernel *const K = kern.data();
  const double *const same = same_visc.data();

  const int *const ilist = lv.ilist;
  const int *const numneigh = lv.numneigh;
  int **const firstneigh = lv.firstneigh;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = xx[i].x, yi = xx[i].y, zi = xx[i].z;
    const double vi[3] = {vv[i].x, vv[i].y, vv[i].z};
    const double voli = V[i];
    const QuinticKernel *const Ki = K + (size_t) itype * ntp1;
    const double *const samei = same + (size_t) itype * ntp1;
    double Gi[NS] = {0.0};
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *const pj = pair_j + pair_off[ii];
    double *const pw = pair_w + pair_off[ii];
    int npair = 0;

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xi - xx[j].x;
      const double dely = yi - xx[j].y;
      const double delz = (DIM == 3) ? zi - xx[j].z : 0.0;
      const double rsq = delx * delx + dely * dely + delz * delz;
      const int jtype = type[j];
      const QuinticKernel &k = Ki[jtype];
      if (rsq >= k.cutsq) continue;
      const double dWr = k.dW_over_r(sqrt(rsq));
      pj[npair] = j;
      pw[npair++] = dWr;
      const double g[3] = {delx * dWr, dely * dWr, delz * dWr};
      const double vji[3] = {vv[j].x - vi[0], vv[j].y - vi[1], (DIM == 3) ? vv[j].z - vi[2] : 0.0};
      const double volj = V[j];
      if (ONESIDED) {
        // same viscosity: w = 1, into G and M; another viscosity: counted only
        const double w = samei[jtype];
        const double xji[3] = {-delx, -dely, -delz};
        SPHDEM::add_velgrad_pair<DIM>(Gi, w * volj, vji, g);
        SPHDEM::add_moment_pair<DIM>(Gi + NG, w * volj, xji, g);
        Gi[2 * NG] += 1.0 - w;
        if (SPHDEM::adds_to_j<NEWTON_PAIR>(j, nlocal)) {
          double *const Gj = G + (size_t) j * NS;
          SPHDEM::add_velgrad_pair<DIM>(Gj, w * voli, vji, g);
          SPHDEM::add_moment_pair<DIM>(Gj + NG, w * voli, xji, g);
          Gj[2 * NG] += 1.0 - w;
        }
      } else {
        SPHDEM::add_velgrad_pair<DIM>(Gi, volj, vji, g);
        if (SPHDEM::adds_to_j<NEWTON_PAIR>(j, nlocal))
          SPHDEM::add_velgrad_pair<DIM>(G + (size_t) j * NG, voli, vji, g);
      }
    }
    pair_cnt[ii] = npair;
    double *Go = G + (size_t) i * NS;
    for (int c = 0; c < NS; c++) Go[c] += Gi[c];
  }
}

/* ----------------------------------------------------------------------
   interface onesided: the owned atoms with a neighbour of another viscosity take the
   renormalised one-sided gradient M^-1 G (after the reverse communication has summed G and M)
------------------------------------------------------------------------- */

template <int DIM> void PairSPHQuinticViscous::renormalise_interface()
{
  constexpr int NG = DIM * DIM;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    double *const Gi = gradv[i];
    if (Gi[2 * NG] > 0.0) SPHDEM::renormalise_velgrad<DIM>(Gi, Gi + NG);
  }
}

/* ----------------------------------------------------------------------
   room for the pairs the strain-rate pass finds inside the cutoff: list entry ii owns
   pair_j/pair_w from pair_off[ii] (the running sum of the list's neighbour counts)
------------------------------------------------------------------------- */

void PairSPHQuinticViscous::pair_cache_setup()
{
  const int inum = lv.inum;
  if (inum > maxpair_i) {
    maxpair_i = inum;
    memory->destroy(pair_off);
    memory->destroy(pair_cnt);
    memory->create(pair_off, maxpair_i, "pair:pair_off");
    memory->create(pair_cnt, maxpair_i, "pair:pair_cnt");
  }
  bigint n = 0;
  for (int ii = 0; ii < inum; ii++) {
    pair_off[ii] = n;
    n += lv.numneigh[lv.ilist[ii]];
  }
  if (n > maxpair) {
    maxpair = n + n / 8;
    memory->destroy(pair_j);
    memory->destroy(pair_w);
    memory->create(pair_j, maxpair, "pair:pair_j");
    memory->create(pair_w, maxpair, "pair:pair_w");
  }
}

void PairSPHQuinticViscous::strain_rate_comm()
{
  comm_stage = COMM_EPS;
  if (force->newton_pair && !ordered) comm->reverse_comm(this);
  if (ngrad > dim * dim) {
    if (dim == 2)
      renormalise_interface<2>();
    else
      renormalise_interface<3>();
  }
  comm->forward_comm(this);
}

/* ----------------------------------------------------------------------
   per-atom pressure and the record the force pass reads, for atoms [ifrom, ito) (local and
   ghost): sigma/rho^2 (ncomp values with full viscosity, else 1), 1/rho, mass. With a power-law
   material the viscosity of each atom comes from its own strain rate (ghosts have theirs from
   the strain-rate pass's communication: no extra pass or communication) and is kept in mueff
------------------------------------------------------------------------- */

template <int DIM, int MU, int ART> void PairSPHQuinticViscous::stress_loop(int ifrom, int ito)
{
  double *const ra = rart;
  const double aeps = art_eps;
  double *const mue = mueff;
  const double *const muf = mufrozen.data();
  constexpr int NC = SymTensor<DIM>::N;
  const double *const rho = atom->rho;
  const double *const rmass = pmass;    // per-atom SPH mass, or null: per-type mass
  const double *const mass = atom->mass;
  const int *const type = atom->type;
  const bool full = full_viscosity();
  const int nc = full ? NC : 1;
  const int nr = nc + 2;
  for (int i = ifrom; i < ito; i++) {
    const int itype = type[i];
    const double p = eos[itype].pressure(rho[i]);
    pressure[i] = p;
    double *const rec = sfac + (size_t) i * nr;
    rec[nc + 1] = rmass ? rmass[i] : mass[itype];
    if (!(rho[i] > 0.0)) {    // a particle outside every SPH sum (e.g. a DEM-coupled one)
      for (int c = 0; c <= nc; c++) rec[c] = 0.0;
      if (MU == MU_LAW) mue[i] = mu[itype];
      if (ART) ra[i] = 0.0;
      continue;
    }
    rec[nc] = 1.0 / rho[i];
    if (ART) ra[i] = SPHDEM::artificial_pressure(aeps, p, rho[i]);
    if (full) {
      SPHDEM::strain_from_velgrad<DIM>(eps[i], gradv[i], trace_factor);
      double mui = mu[itype];
      if (MU == MU_LAW) {
        mui = law[itype].mu(SPHDEM::strain_rate_invariant_sq<DIM>(eps[i]));
        mue[i] = mui;
      } else if (MU == MU_FROZEN) {
        mui = muf[i];
      }
      SPHDEM::stress_over_rhosq<DIM>(rec, p, mui, eps[i], rho[i]);
    } else {
      rec[0] = -p / (rho[i] * rho[i]);
    }
  }
}

/* ----------------------------------------------------------------------
   pass 2: momentum (eq. 5) and continuity (eq. 7)
------------------------------------------------------------------------- */

template <int EVFLAG, int NEWTON_PAIR, int VISC, int DIM, int DIFF, int ART>
void PairSPHQuinticViscous::eval(const double *const *const v, int iifrom, int iito,
                                 double **const f, double *const drho)
{
  constexpr bool STAB = (VISC == VISC_FULL_STAB) || (VISC == VISC_FULL_STAB_PERATOM);
  constexpr bool FULL = (VISC == VISC_FULL) || STAB;
  constexpr int NC = FULL ? SymTensor<DIM>::N : 1;
  constexpr int NR = NC + 2;    // per-atom record: sigma/rho^2 (NC), 1/rho, mass
  // flat views of the per-atom 3-vectors (one load less per access than double
  // **)
  const auto *const xx = (const vec3 *) atom->x[0];
  const auto *const vv = (const vec3 *) v[0];
  auto *const ff = (vec3 *) f[0];
  const double *const gv = gradv ? gradv[0] : nullptr;
  const int gs = ngrad;    // gradv's row: G [, M, count with interface onesided]
  const double beta = stab_beta;
  const int *const type = atom->type;
  const int nlocal = atom->nlocal;
  const int ntp1 = atom->ntypes + 1;
  const QuinticKernel *const K = kern.data();
  const double *const S = sfac;
  const double *const muv = mu.data();
  const double *const mua = (VISC == VISC_FULL_STAB_PERATOM) ? stab_mu() : nullptr;
  const double *const Dd = diffc.data();
  const double *const rhov = atom->rho;    // density diffusion: the densities themselves
  const double *const ra = rart;           // artificial stress: R of each atom
  const double *const pr = pressure;       // tensile control: the pressures
  const double *const wdi = wdpinv.data();

  const int *const ilist = lv.ilist;
  const int *const numneigh = lv.numneigh;
  int **const firstneigh = lv.firstneigh;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double xi = xx[i].x, yi = xx[i].y, zi = xx[i].z;
    const double vxi = vv[i].x, vyi = vv[i].y, vzi = vv[i].z;
    const double *const Si = S + (size_t) i * NR;
    const double irhoi = Si[NC], mi = Si[NC + 1];
    const QuinticKernel *const Ki = K + (size_t) itype * ntp1;
    const double *const Ddi = Dd + (size_t) itype * ntp1;
    const double *const wdii = wdi + (size_t) itype * ntp1;
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, drhoi = 0.0;
    // with full viscosity the strain-rate pass left the pairs inside the cutoff and their kernel
    // gradients (pair_j, pair_w); otherwise the neighbour list and the kernel here
    const int *const jlist = FULL ? pair_j + pair_off[ii] : firstneigh[i];
    const double *const wlist = FULL ? pair_w + pair_off[ii] : nullptr;
    const int jnum = FULL ? pair_cnt[ii] : numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = FULL ? jlist[jj] : jlist[jj] & NEIGHMASK;
      const double delx = xi - xx[j].x;
      const double dely = yi - xx[j].y;
      const double delz = (DIM == 3) ? zi - xx[j].z : 0.0;
      const int jtype = type[j];
      double dWr;
      if (FULL) {
        dWr = wlist[jj];
      } else {
        const double rsq = delx * delx + dely * dely + delz * delz;
        const QuinticKernel &k = Ki[jtype];
        if (rsq >= k.cutsq) continue;
        dWr = k.dW_over_r(sqrt(rsq));
      }
      const double *const Sj = S + (size_t) j * NR;
      const double mj = Sj[NC + 1];
      const double mimj = mi * mj;
      const double gx = delx * dWr, gy = dely * dWr, gz = delz * dWr;
      const double vijx = vxi - vv[j].x, vijy = vyi - vv[j].y;
      const double vijz = (DIM == 3) ? vzi - vv[j].z : 0.0;
      const double vdotg = vijx * gx + vijy * gy + vijz * gz;

      double fx, fy, fz;
      if (FULL) {
        double Ssum[NC], t[3];
        for (int c = 0; c < NC; c++) Ssum[c] = Si[c] + Sj[c];
        const double g[3] = {gx, gy, gz};
        SPHDEM::sym_dot<DIM>(t, Ssum, g);
        fx = mimj * t[0];
        fy = mimj * t[1];
        fz = (DIM == 3) ? mimj * t[2] : 0.0;
        if (STAB) {
          const double vij[3] = {vijx, vijy, vijz}, xij[3] = {delx, dely, delz};
          double res[3];
          SPHDEM::velgrad_residual<DIM>(res, vij, gv + (size_t) i * gs, gv + (size_t) j * gs, xij);
          const double musum = (VISC == VISC_FULL_STAB_PERATOM) ? mua[i] + mua[j]
                                                                : muv[itype] + muv[jtype];
          const double fv = beta * mimj * musum * irhoi * Sj[NC] * dWr;
          fx += fv * res[0];
          fy += fv * res[1];
          if (DIM == 3) fz += fv * res[2];
        }
      } else {
        const double fp = mimj * (Si[0] + Sj[0]);
        fx = fp * gx;
        fy = fp * gy;
        fz = fp * gz;
        if (VISC == VISC_MORRIS) {
          const double fv = mimj * (muv[itype] + muv[jtype]) * irhoi * Sj[NC] * dWr;
          fx += fv * vijx;
          fy += fv * vijy;
          fz += fv * vijz;
        }
      }

      if (ART == 1) {
        // Monaghan's repulsion of particles in tension (sphdem_sph_stress.h); W at the pair's
        // distance, with one more kernel evaluation per pair
        const double Rsum = ra[i] + ra[j];
        if (Rsum > 0.0) {
          const double rsq = delx * delx + dely * dely + delz * delz;
          const double W = Ki[jtype].W(sqrt(rsq));
          const double fa = -mimj * Rsum * SPHDEM::artificial_factor(W, wdii[jtype]);
          fx += fa * gx;
          fy += fa * gy;
          if (DIM == 3) fz += fa * gz;
        }
      }
      // tensile control: a particle in tension takes the difference form of the pressure
      // gradient (sphdem_sph_stress.h); ci, cj the changes of the pair coefficient for i and j
      double ci = 0.0, cj = 0.0;
      if (ART == 2) {
        const double p_i = pr[i], p_j = pr[j];
        if (p_i < 0.0 || p_j < 0.0) {
          const double irhoj = Sj[NC];
          const double psym = p_i * irhoi * irhoi + p_j * irhoj * irhoj;
          const double pdif = (p_j - p_i) * irhoi * irhoj;
          if (p_i < 0.0) ci = mimj * SPHDEM::tensile_control_i(psym, pdif);
          if (p_j < 0.0) cj = mimj * SPHDEM::tensile_control_j(psym, pdif);
        }
      }
      fxi += fx + ci * gx;
      fyi += fy + ci * gy;
      fzi += fz + ci * gz;
      drhoi += mj * vdotg;
      double dd = 0.0;
      if (DIFF) {
        dd = SPHDEM::density_diffusion_pair(Ddi[jtype], rhov[i], rhov[j], dWr);
        drhoi += dd * mj * Sj[NC];    // V_j = m_j / rho_j
      }
      if (SPHDEM::adds_to_j<NEWTON_PAIR>(j, nlocal)) {
        ff[j].x -= fx - cj * gx;
        ff[j].y -= fy - cj * gy;
        if (DIM == 3) ff[j].z -= fz - cj * gz;
        drho[j] += mi * vdotg;
        if (DIFF) drho[j] -= dd * mi * irhoi;
      }
      if (EVFLAG) {
        if (NEWTON_PAIR == SPHDEM::FULL_OWN)
          ev_tally_xyz_full(i, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
        else
          ev_tally_xyz(i, j, nlocal, NEWTON_PAIR, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
      }
    }
    ff[i].x += fxi;
    ff[i].y += fyi;
    if (DIM == 3) ff[i].z += fzi;
    drho[i] += drhoi;
  }
}

/* ---------------------------------------------------------------------- */

int PairSPHQuinticViscous::pack_forward_comm(int n, int *list_, double *buf, int /*pbc_flag*/,
                                             int * /*pbc*/)
{
  int m = 0;
  if (comm_stage == COMM_WALLMU) {
    const int nr = ncomp + 2;
    for (int k = 0; k < n; k++) {
      const int j = list_[k];
      buf[m++] = mueff[j];
      for (int c = 0; c < ncomp; c++) buf[m++] = sfac[(size_t) j * nr + c];
    }
    return m;
  }
  if (comm_stage == COMM_VEFF) {
    const double *const rho = atom->rho;
    for (int k = 0; k < n; k++) {
      const int j = list_[k];
      buf[m++] = veff[j][0];
      buf[m++] = veff[j][1];
      buf[m++] = veff[j][2];
      buf[m++] = rho[j];
    }
    return m;
  }
  for (int k = 0; k < n; k++) {
    const double *e = gradv[list_[k]];
    for (int c = 0; c < ngrad; c++) buf[m++] = e[c];
  }
  return m;
}

void PairSPHQuinticViscous::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == COMM_WALLMU) {
    const int nr = ncomp + 2;
    for (int i = first; i < first + n; i++) {
      mueff[i] = buf[m++];
      for (int c = 0; c < ncomp; c++) sfac[(size_t) i * nr + c] = buf[m++];
    }
    return;
  }
  if (comm_stage == COMM_VEFF) {
    double *const rho = atom->rho;
    for (int i = first; i < first + n; i++) {
      veff[i][0] = buf[m++];
      veff[i][1] = buf[m++];
      veff[i][2] = buf[m++];
      rho[i] = buf[m++];
    }
    return;
  }
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < ngrad; c++) gradv[i][c] = buf[m++];
}

int PairSPHQuinticViscous::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_stage == COMM_GSUM) {
    for (int i = first; i < first + n; i++) buf[m++] = gc_sum[i];
    return m;
  }
  if (comm_stage == COMM_WALLMU) {
    const int NS = nsum_boundary();
    for (int i = first; i < first + n; i++) {
      buf[m++] = bsum[0][(size_t) i * NS];
      buf[m++] = bsum[0][(size_t) i * NS + 1];
    }
    return m;
  }
  double **a = (comm_stage == COMM_BSUM) ? bsum : gradv;
  const int nc = (comm_stage == COMM_BSUM) ? nsum_boundary() : ngrad;
  const int ns = (comm_stage == COMM_BSUM && bnd_linear) ? SPHDEM::AdamiMovingSolid::NSOLID : 0;
  for (int i = first; i < first + n; i++) {
    for (int c = 0; c < nc; c++) buf[m++] = a[i][c];
    for (int c = 0; c < ns; c++) buf[m++] = ssum[i][c];
  }
  return m;
}

void PairSPHQuinticViscous::unpack_reverse_comm(int n, int *list_, double *buf)
{
  int m = 0;
  if (comm_stage == COMM_GSUM) {
    for (int k = 0; k < n; k++) gc_sum[list_[k]] += buf[m++];
    return;
  }
  if (comm_stage == COMM_WALLMU) {
    const int NS = nsum_boundary();
    for (int k = 0; k < n; k++) {
      bsum[0][(size_t) list_[k] * NS] += buf[m++];
      bsum[0][(size_t) list_[k] * NS + 1] += buf[m++];
    }
    return;
  }
  double **a = (comm_stage == COMM_BSUM) ? bsum : gradv;
  const int nc = (comm_stage == COMM_BSUM) ? nsum_boundary() : ngrad;
  const int ns = (comm_stage == COMM_BSUM && bnd_linear) ? SPHDEM::AdamiMovingSolid::NSOLID : 0;
  for (int k = 0; k < n; k++) {
    double *e = a[list_[k]];
    for (int c = 0; c < nc; c++) e[c] += buf[m++];
    double *es = ns ? ssum[list_[k]] : nullptr;
    for (int c = 0; c < ns; c++) es[c] += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHQuinticViscous::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&material_set[i], sizeof(int), 1, fp);
    if (material_set[i]) {
      fwrite(&eos[i].rho0, sizeof(double), 1, fp);
      fwrite(&eos[i].c0, sizeof(double), 1, fp);
      fwrite(&mu[i], sizeof(double), 1, fp);
      fwrite(&eos[i].gamma, sizeof(int), 1, fp);
      const double lawv[5] = {law[i].n, law[i].mumin, law[i].mumax, law[i].tauy, law[i].mreg};
      fwrite(&law[i].power, sizeof(int), 1, fp);
      fwrite(lawv, sizeof(double), 5, fp);
    }
  }
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) fwrite(&hcoeff[i][j], sizeof(double), 1, fp);
    }
}

void PairSPHQuinticViscous::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    int flag = 0, ivals[2] = {7, 0};
    double buf[3] = {0.0, 0.0, 0.0}, lawv[5] = {1.0, 0.0, 0.0, 0.0, 0.0};
    if (me == 0) utils::sfread(FLERR, &flag, sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&flag, 1, MPI_INT, 0, world);
    if (flag) {
      if (me == 0) {
        utils::sfread(FLERR, buf, sizeof(double), 3, fp, nullptr, error);
        utils::sfread(FLERR, &ivals[0], sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, &ivals[1], sizeof(int), 1, fp, nullptr, error);
        utils::sfread(FLERR, lawv, sizeof(double), 5, fp, nullptr, error);
      }
      MPI_Bcast(buf, 3, MPI_DOUBLE, 0, world);
      MPI_Bcast(ivals, 2, MPI_INT, 0, world);
      MPI_Bcast(lawv, 5, MPI_DOUBLE, 0, world);
      SPHDEM::ViscosityLaw vlaw;
      if (ivals[1]) {
        vlaw.set_power(buf[2], lawv[0], lawv[1], lawv[2]);
        vlaw.set_yield(lawv[3], lawv[4]);
      } else
        vlaw.set_newtonian(buf[2]);
      set_material(i, buf[0], buf[1], vlaw, ivals[0]);
    }
  }
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        if (me == 0) utils::sfread(FLERR, &hcoeff[i][j], sizeof(double), 1, fp, nullptr, error);
        MPI_Bcast(&hcoeff[i][j], 1, MPI_DOUBLE, 0, world);
      }
    }
}

void PairSPHQuinticViscous::write_restart_settings(FILE *fp)
{
  auto write_string = [fp](const std::string &str) {
    const int n = (int) str.size() + 1;
    fwrite(&n, sizeof(int), 1, fp);
    fwrite(str.c_str(), sizeof(char), n, fp);
  };
  const int ivals[4] = {visc_request, bnd_mode, iface_mode, bnd_linear};
  const double dvals[11] = {trace_factor, gvec[0],    gvec[1], gvec[2], stab_beta,   repulsion.D,
                            repulsion.r0, diff_delta, art_eps, art_dp,  (double) tic};
  fwrite(ivals, sizeof(int), 4, fp);
  fwrite(dvals, sizeof(double), 11, fp);
  write_string(bnd_group);
  write_string(rep_group);
  // gradient_correction: the group, whether it is still to be measured, and c_a per type
  write_string(gc_group);
  const int ng[2] = {gc_needed, (int) gscale.size()};
  fwrite(ng, sizeof(int), 2, fp);
  if (ng[1] > 0) fwrite(gscale.data(), sizeof(double), ng[1], fp);
}

void PairSPHQuinticViscous::read_restart_settings(FILE *fp)
{
  const int me = comm->me;
  auto read_string = [&]() {
    int n = 0;
    if (me == 0) utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&n, 1, MPI_INT, 0, world);
    std::vector<char> buf(n > 0 ? n : 1, '\0');
    if (me == 0 && n > 0) utils::sfread(FLERR, buf.data(), sizeof(char), n, fp, nullptr, error);
    if (n > 0) MPI_Bcast(buf.data(), n, MPI_CHAR, 0, world);
    return std::string(buf.data());
  };
  int ivals[4] = {0, 0, 0, 0};
  double dvals[11] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (me == 0) {
    utils::sfread(FLERR, ivals, sizeof(int), 4, fp, nullptr, error);
    utils::sfread(FLERR, dvals, sizeof(double), 11, fp, nullptr, error);
  }
  MPI_Bcast(ivals, 4, MPI_INT, 0, world);
  MPI_Bcast(dvals, 11, MPI_DOUBLE, 0, world);
  visc_request = ivals[0];
  bnd_mode = ivals[1];
  iface_mode = ivals[2];
  bnd_linear = ivals[3];
  trace_factor = dvals[0];
  gvec[0] = dvals[1];
  gvec[1] = dvals[2];
  gvec[2] = dvals[3];
  stab_beta = dvals[4];
  repulsion.set(dvals[5], dvals[6]);
  diff_delta = dvals[7];
  art_eps = dvals[8];
  art_dp = dvals[9];
  tic = dvals[10] != 0.0 ? 1 : 0;
  bnd_group = read_string();
  rep_group = read_string();
  gc_group = read_string();
  int ng[2] = {1, 0};
  if (me == 0) utils::sfread(FLERR, ng, sizeof(int), 2, fp, nullptr, error);
  MPI_Bcast(ng, 2, MPI_INT, 0, world);
  gc_needed = ng[0];
  gscale.assign(ng[1], 0.0);
  if (ng[1] > 0) {
    if (me == 0) utils::sfread(FLERR, gscale.data(), sizeof(double), ng[1], fp, nullptr, error);
    MPI_Bcast(gscale.data(), ng[1], MPI_DOUBLE, 0, world);
  }
}

/* ---------------------------------------------------------------------- */

void *PairSPHQuinticViscous::extract(const char *str, int &dimension)
{
  dimension = 2;
  if (strcmp(str, "h") == 0) return (void *) hcoeff;
  // gradient_correction mean: c_a per type (0: not measured), once measured
  dimension = 1;
  if (strcmp(str, "gradient_scale") == 0)
    return (gscale.empty() || gc_needed) ? nullptr : (void *) gscale.data();
  dimension = 0;
  if (strcmp(str, "trace") == 0) return (void *) &trace_factor;
  return nullptr;
}

// for fix pair: 'pressure' (vector), 'strain_rate' (ncomp columns, Voigt order) and, with a
// power-law material, 'viscosity' (mu_eff, vector)
void *PairSPHQuinticViscous::extract_peratom(const char *str, int &ncol)
{
  if (strcmp(str, "pressure") == 0) {
    ncol = 0;
    return (void *) pressure;
  }
  if (strcmp(str, "viscosity") == 0) {
    ncol = 0;
    return (void *) mueff;
  }
  if (strcmp(str, "strain_rate") == 0) {
    if (!full_viscosity()) return nullptr;
    ncol = ncomp;
    return (void *) eps;
  }
  return nullptr;
}

double PairSPHQuinticViscous::memory_usage()
{
  // what grow_peratom() made: pressure and sfac always, the strain rate with full viscosity, the
  // boundary sums with boundary adami (accumulators once per thread)
  const bool full = (layout_have & 1) != 0;
  const bool adami = (layout_have & 2) != 0;
  double per_atom = 1.0 + (full ? ncomp : 1) + 2 + ((layout_have & (1 << 10)) ? 1 : 0) +
      ((layout_have & (1 << 11)) ? 1 : 0);
  if (full) per_atom += ncomp + 1 + (double) ngrad * nthr_alloc;
  if (adami) per_atom += 3 + (double) nsum_boundary() * nthr_alloc;
  if (layout_have & 4) per_atom += (double) SPHDEM::AdamiMovingSolid::NSOLID * nthr_alloc;
  return (double) nmax * per_atom * sizeof(double) +
      (double) maxpair_i * (sizeof(bigint) + sizeof(int)) +
      (double) maxpair * (sizeof(int) + sizeof(double));
}
