/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   fix sph/predcorr: single-evaluation predictor-corrector of x, v and rho (KAU13 eq. 9-10).
   The steps themselves are in physics/sphdem_predcorr.h.
------------------------------------------------------------------------- */

#include "fix_sph_predcorr.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"

#include "pair_dem_latticebond.h"
#include "pair_sph_quintic_viscous.h"
#include "physics/sphdem_lanczos.h"
#include "physics/sphdem_predcorr.h"

#include <cmath>
#include <cstdint>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using SPHDEM::PredictorCorrector;
using SPHDEM::TimestepLimits;

/* ----------------------------------------------------------------------
   fix ID group sph/predcorr [move yes|no] [check warn|error|none] [limits rule|derived]
                             [verlet GROUP] [lanczos N] [rederive M] [adapt N S] [dtmax DT]
------------------------------------------------------------------------- */

FixSPHPredCorr::FixSPHPredCorr(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), move_flag(1), check_mode(CHECK_WARN), limits_mode(LIMITS_RULE),
    lanczos_steps(60), verlet_group(-1), adapt_every(0), adapt_safety(1.0), adapt_dtmax(0.0),
    rederive_every(0), prev_valid(0), state(nullptr), sph(nullptr), dem(nullptr),
    derived_viscous(0.0), setup_derived(0.0), fscratch(nullptr), drhoscratch(nullptr), nscratch(0),
    trial_scale(1.0)
{
  if (atom->rho_flag != 1 || !atom->rho || !atom->drho)
    error->all(FLERR,
               "Fix sph/predcorr needs per-atom density: use atom_style sph, or "
               "atom_style hybrid sphere sph");

  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "move") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/predcorr move", error);
      move_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "check") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/predcorr check", error);
      if (strcmp(arg[iarg + 1], "warn") == 0)
        check_mode = CHECK_WARN;
      else if (strcmp(arg[iarg + 1], "error") == 0)
        check_mode = CHECK_ERROR;
      else if (strcmp(arg[iarg + 1], "none") == 0)
        check_mode = CHECK_NONE;
      else
        error->all(FLERR, iarg + 1, "Fix sph/predcorr check must be warn, error or none, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "limits") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/predcorr limits", error);
      if (strcmp(arg[iarg + 1], "rule") == 0)
        limits_mode = LIMITS_RULE;
      else if (strcmp(arg[iarg + 1], "derived") == 0)
        limits_mode = LIMITS_DERIVED;
      else
        error->all(FLERR, iarg + 1, "Fix sph/predcorr limits must be rule or derived, got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "verlet") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/predcorr verlet", error);
      verlet_group = group->find(arg[iarg + 1]);
      if (verlet_group < 0)
        error->all(FLERR, iarg + 1, "Fix sph/predcorr verlet group {} does not exist",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "adapt") == 0) {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "fix sph/predcorr adapt", error);
      adapt_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      adapt_safety = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (adapt_every < 1)
        error->all(FLERR, iarg + 1, "Fix sph/predcorr adapt interval must be >= 1 step, got {}",
                   adapt_every);
      if (!(adapt_safety > 0.0 && adapt_safety <= 1.0))
        error->all(FLERR, iarg + 2, "Fix sph/predcorr adapt safety factor must be in (0,1], got {}",
                   arg[iarg + 2]);
      iarg += 3;
    } else if (strcmp(arg[iarg], "dtmax") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/predcorr dtmax", error);
      adapt_dtmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(adapt_dtmax > 0.0))
        error->all(FLERR, iarg + 1, "Fix sph/predcorr dtmax must be > 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "rederive") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/predcorr rederive", error);
      rederive_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (rederive_every < 0)
        error->all(FLERR, iarg + 1, "Fix sph/predcorr rederive must be >= 0 steps, got {}",
                   rederive_every);
      iarg += 2;
    } else if (strcmp(arg[iarg], "lanczos") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix sph/predcorr lanczos", error);
      lanczos_steps = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (lanczos_steps < 2 || lanczos_steps > 1000)
        error->all(FLERR, iarg + 1, "Fix sph/predcorr lanczos must be from 2 to 1000, got {}",
                   lanczos_steps);
      iarg += 2;
    } else {
      error->all(FLERR, iarg, "Unknown fix sph/predcorr keyword {}", arg[iarg]);
    }
  }

  if (rederive_every && limits_mode != LIMITS_DERIVED)
    error->all(FLERR, "Fix sph/predcorr rederive needs limits derived");
  if (adapt_dtmax > 0.0 && !adapt_every)
    error->all(FLERR, "Fix sph/predcorr dtmax needs the adapt keyword");
  if (adapt_every && !move_flag)
    error->all(FLERR,
               "Fix sph/predcorr adapt needs move yes (the fix that moves the particles "
               "should set the step)");

  // with move no only the density is integrated: positions and velocities stay with other fixes
  time_integrate = move_flag;
  restart_global = 1;
  restart_peratom = 1;
  // global vector (see compute_vector): the time-step limits are intensive; fluid mass and
  // kinetic energy are extensive (as compute ke), so thermo_modify norm yes divides them by N
  vector_flag = 1;
  size_vector = NOUTPUT;
  global_freq = 1;
  extvector = -1;
  extlist = new int[NOUTPUT];
  for (int k = 0; k < NOUTPUT; k++) extlist[k] = 0;
  extlist[NLIMITS + 0] = 1;
  extlist[NLIMITS + 1] = 1;
  for (double &l : limits) l = 0.0;
  // limits derived: velocities out to the ghosts, scratch forces back from them
  comm_forward = 3;
  comm_reverse = 3;

  FixSPHPredCorr::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < NSTATE; k++) state[i][k] = 0.0;
}

FixSPHPredCorr::~FixSPHPredCorr()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
  memory->destroy(fscratch);
  memory->destroy(drhoscratch);
  delete[] extlist;
}

int FixSPHPredCorr::setmask()
{
  int mask = INITIAL_INTEGRATE | FINAL_INTEGRATE;
  if (adapt_every) mask |= END_OF_STEP;
  if (rederive_every) mask |= POST_FORCE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixSPHPredCorr::init()
{
  dtv = update->dt;
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix sph/predcorr does not support run_style respa");
  sph = PairSPHQuinticViscous::find(lmp);
  if (!sph)
    error->all(FLERR,
               "Fix sph/predcorr needs pair_style sph/quintic/viscous or sph-dem/coupled "
               "(alone or in a hybrid)");
  dem = PairDEMLatticeBond::find(lmp);
}

void FixSPHPredCorr::reset_dt()
{
  dtv = update->dt;
}

/* ----------------------------------------------------------------------
   the first run starts the predictor from the rates at y_0 (an Euler half step);
   later runs and restarts continue with the stored rates of the previous step
------------------------------------------------------------------------- */

void FixSPHPredCorr::setup(int /*vflag*/)
{
  check_density();
  if (!prev_valid) store_rates();
  prev_valid = 1;
  check_timestep();
}

void FixSPHPredCorr::store_rates()
{
  double **f = atom->f;
  double *drho = atom->drho;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double minv = 1.0 / (rmass ? rmass[i] : mass[type[i]]);
    state[i][4] = f[i][0] * minv;
    state[i][5] = f[i][1] * minv;
    state[i][6] = f[i][2] * minv;
    state[i][7] = drho[i];
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHPredCorr::initial_integrate(int /*vflag*/)
{
  double **x = atom->x;
  double **v = atom->v;
  double *rho = atom->rho;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *s = state[i];
    if (move_flag) {
      for (int d = 0; d < 3; d++) {
        PredictorCorrector::predict_position(x[i][d], v[i][d], dtv);
        PredictorCorrector::predict(v[i][d], s[d], s[4 + d], dtv);
      }
    }
    PredictorCorrector::predict(rho[i], s[3], s[7], dtv);
  }
}

void FixSPHPredCorr::final_integrate()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *rho = atom->rho;
  double *drho = atom->drho;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *s = state[i];
    const double minv = 1.0 / (rmass ? rmass[i] : mass[type[i]]);
    if (move_flag) {
      for (int d = 0; d < 3; d++) {
        const double a = f[i][d] * minv;
        // a velocity that fix deform remap v changed since the predictor keeps the change
        PredictorCorrector::keep_outside_change(v[i][d], s[d], s[4 + d], dtv);
        PredictorCorrector::correct_position(x[i][d], v[i][d], s[d], dtv);
        PredictorCorrector::correct(v[i][d], s[d], a, dtv);
        s[4 + d] = a;
      }
    }
    PredictorCorrector::correct(rho[i], s[3], drho[i], dtv);
    s[7] = drho[i];
  }
}

/* ----------------------------------------------------------------------
   rederive M (limits derived): every M steps the derived viscous limit is found again, after
   the forces of the step, where positions, ghosts and the pair style's arrays are those of the
   predicted state: a run whose particles compact (an interface, a clump) raises its viscous
   decay rate above that of its initial state. The check of the setup is then repeated (warn or
   stop, with the step), and adapt takes the new limit.
------------------------------------------------------------------------- */

void FixSPHPredCorr::post_force(int /*vflag*/)
{
  if (update->ntimestep % rederive_every) return;
  if (!move_flag) return;
  const double lambda = viscous_decay_rate();
  derived_viscous = TimestepLimits::decay(lambda);
  limits[3] = smallest_limit();
  if (check_mode == CHECK_NONE || !(dtv > derived_viscous)) return;
  const std::string msg = fmt::format(
      "Fix sph/predcorr: at step {} the timestep {:.4g} exceeds the derived viscous limit {:.4g} "
      "(lambda_max = {:.6g} 1/s; at the last setup {:.4g})",
      update->ntimestep, dtv, derived_viscous, lambda, setup_derived);
  if (check_mode == CHECK_ERROR) error->all(FLERR, msg);
  if (comm->me == 0) error->warning(FLERR, msg);
}

/* ----------------------------------------------------------------------
   adapt N S: every N steps (on the steps divisible by N, so that a restarted run keeps the
   schedule) the step becomes S times the smallest limit at the current state: CFL with the
   largest speed now, force with this step's accelerations, viscous (the derived one of the last
   setup with limits derived, else the rule with the current densities), the DEM limit that pair
   dem/latticebond found at its last setup, at most dtmax. The
   change comes after the corrector, where the state is y_{n+1} and the stored rates are those of
   step n+1/2: the next predictor takes its half step of the new length with them, which keeps
   the scheme second order (physics/sphdem_predcorr.h). As fix dt/reset: the elapsed time is
   booked at the old step, and the pair style, every fix and the output are told.
------------------------------------------------------------------------- */

void FixSPHPredCorr::end_of_step()
{
  if (update->ntimestep % adapt_every) return;
  double global[4];
  rule_limits(global);
  if (global[3] == 0.0) return;
  for (int k = 0; k < 3; k++) limits[k] = global[k];
  limits[3] = smallest_limit();
  // and the DEM limit of pair dem/latticebond (its rule of thumb, or its derived limit with
  // limits derived), of its last setup
  double lim = limits[3];
  if (dem) {
    int dim = 0;
    const auto *dl = (const double *) dem->extract("dem_limit", dim);
    if (dl) lim = MIN(lim, *dl);
  }
  if (!(lim < TimestepLimits::NONE)) return;
  double dt = adapt_safety * lim;
  if (adapt_dtmax > 0.0) dt = MIN(dt, adapt_dtmax);
  limits[4] = dt;
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

/* ----------------------------------------------------------------------
   every integrated SPH particle (of a type with an SPH material; DEM particles integrated by
   this fix carry no density) needs a density > 0 (the pressure and the viscous terms divide by
   rho^2): a 0 or negative density left by a missing or wrong 'set ... sph/rho' is an error,
   named with the first such atom, not a run with a viscous limit of 0 (a non-finite density is
   fix stability/guard's to name, with the step)
------------------------------------------------------------------------- */

void FixSPHPredCorr::check_density()
{
  const double *rho = atom->rho;
  const int *mask = atom->mask;
  const int *type = atom->type;
  bigint nbad = 0;
  tagint first = MAXTAGINT;
  double firstval = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && sph->has_material(type[i]) && rho[i] <= 0.0) {
      nbad++;
      if (atom->tag[i] < first) {
        first = atom->tag[i];
        firstval = rho[i];
      }
    }
  bigint nall = 0;
  MPI_Allreduce(&nbad, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall == 0) return;
  // the atom with the lowest ID among them, and its density (no atom map needed)
  tagint id = MAXTAGINT;
  MPI_Allreduce(&first, &id, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  const double val = (first == id) ? firstval : 0.0;
  double any = 0.0;
  MPI_Allreduce(&val, &any, 1, MPI_DOUBLE, MPI_SUM, world);
  error->all(FLERR,
             "Fix sph/predcorr: {} SPH particles of group {} have a density rho <= 0 (atom {}: "
             "rho = {}); SPH particles need rho > 0: set it, e.g. to rho0, with 'set group {} "
             "sph/rho rho0'",
             nall, group->names[igroup], id, any, group->names[igroup]);
}

/* ----------------------------------------------------------------------
   time-step limits of MODEL.md sec. 5, printed at setup; warn or stop above the smallest
------------------------------------------------------------------------- */

void FixSPHPredCorr::rule_limits(double *global)
{
  double **v = atom->v;
  double *rho = atom->rho;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  double local[4] = {TimestepLimits::NONE, TimestepLimits::NONE, TimestepLimits::NONE, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const int t = type[i];
    const double h = sph->h_of(t, t);
    if (!(h > 0.0)) continue;
    const double vmag = sqrt(v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    const double c = sph->eos_of(t).c0;
    const double amag =
        sqrt(state[i][4] * state[i][4] + state[i][5] * state[i][5] + state[i][6] * state[i][6]);
    local[0] = MIN(local[0], TimestepLimits::cfl(h, c, vmag));
    // a power-law material: its stiffest response at the last forces, max(1, n) mu_eff
    local[1] = MIN(local[1], TimestepLimits::viscous(h, sph->mu_stiff_at(i) / rho[i]));
    local[2] = MIN(local[2], TimestepLimits::force(h, amag));
    local[3] = 1.0;
  }
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&local[3], &global[3], 1, MPI_DOUBLE, MPI_MAX, world);
}

// the viscous limit that the check and adapt use (derived, or the rule of thumb), and the
// smallest of CFL, it and force, from limits[0..2]
double FixSPHPredCorr::viscous_in_use() const
{
  return (limits_mode == LIMITS_DERIVED) ? derived_viscous : limits[1];
}

double FixSPHPredCorr::smallest_limit() const
{
  return MIN(limits[0], MIN(viscous_in_use(), limits[2]));
}

void FixSPHPredCorr::check_timestep()
{
  double global[4];
  rule_limits(global);
  for (int k = 0; k < 3; k++) limits[k] = global[k];
  limits[4] = dtv;
  // limits derived: the viscous limit from the code's own operator replaces the rule of thumb
  // in the check (the CFL and force limits stay: doc/Howto_stability.rst sec. 6)
  derived_viscous = 0.0;
  double lambda = 0.0;
  if (limits_mode == LIMITS_DERIVED && move_flag && global[3] != 0.0) {
    lambda = viscous_decay_rate();
    derived_viscous = TimestepLimits::decay(lambda);
  }
  setup_derived = derived_viscous;
  const double viscous = viscous_in_use();
  limits[3] = smallest_limit();
  if (check_mode == CHECK_NONE || global[3] == 0.0) return;

  auto show = [](double l) {
    return l >= TimestepLimits::NONE ? std::string("none") : fmt::format("{:.4g}", l);
  };
  if (comm->me == 0) {
    utils::logmesg(lmp, "fix sph/predcorr: timestep {:.4g}, limits: CFL {}, viscous {}, force {}\n",
                   dtv, show(limits[0]), show(limits[1]), show(limits[2]));
    if (limits_mode == LIMITS_DERIVED)
      utils::logmesg(
          lmp,
          "fix sph/predcorr: derived viscous limit {} (1/lambda_max, lambda_max = {:.6g} "
          "1/s from {} Lanczos steps on the viscous operator; {} the rule of thumb)\n",
          show(derived_viscous), lambda, lanczos_steps,
          (lambda > 0.0 && global[1] < TimestepLimits::NONE)
              ? fmt::format("{:.4g} times", derived_viscous / global[1])
              : std::string("no viscosity:"));
  }
  if (dtv > limits[3]) {
    const std::string msg =
        fmt::format("Fix sph/predcorr: timestep {:.4g} exceeds the stability limit {:.4g} (CFL {}, "
                    "viscous {}{}, force {})",
                    dtv, limits[3], show(limits[0]), show(viscous),
                    limits_mode == LIMITS_DERIVED ? " derived" : "", show(limits[2]));
    if (check_mode == CHECK_ERROR) error->all(FLERR, msg);
    if (comm->me == 0) error->warning(FLERR, msg);
  }
}

/* ----------------------------------------------------------------------
   limits derived: the largest decay rate lambda_max (1/s) of the viscous operator, the linear
   map from the velocities of the group's SPH particles to their accelerations at the current
   positions and densities (the velocities of every other atom held), as the code's own passes
   compute it: every viscous form, stabiliser, boundary and coupling option included. Lanczos
   (physics/sphdem_lanczos.h) on B = -A in the mass-weighted inner product <u, w> = sum m u.w,
   in which the viscous operator is self-adjoint; a start vector from the atom IDs, so that any
   number of ranks gives the same value to round-off. Costs lanczos_steps + 2 evaluations of
   the pair style's passes, at setup. Positions, velocities, forces, densities and the pair
   style's per-atom arrays are as they were afterwards.
------------------------------------------------------------------------- */

double FixSPHPredCorr::viscous_decay_rate()
{
  if (sph->viscosity_mode() == PairSPHQuinticViscous::VISC_NONE) return 0.0;
  double **v = atom->v;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int dim = domain->dimension;

  if (nall > nscratch) {
    nscratch = atom->nmax;
    memory->destroy(fscratch);
    memory->destroy(drhoscratch);
    memory->create(fscratch, nscratch, 3, "sph/predcorr:fscratch");
    memory->create(drhoscratch, nscratch, "sph/predcorr:drhoscratch");
  }
  dof_atoms.clear();
  // the DOFs: the group's SPH particles (predictor-corrector, decay region lambda dt <= 1) and
  // the verlet group's atoms (velocity Verlet, lambda dt <= 2), the latter weighted by 1/2 so
  // that one region, lambda dt <= 1, serves both: the operator is W A with W = 1 or 1/2 per DOF,
  // self-adjoint in the inner product of the masses m/W
  const int vbit = verlet_group >= 0 ? group->bitmask[verlet_group] : 0;
  dof_weight.clear();
  for (int i = 0; i < nlocal; i++) {
    if ((mask[i] & groupbit) && sph->has_material(type[i])) {
      dof_atoms.push_back(i);
      dof_weight.push_back(1.0);
    } else if (mask[i] & vbit) {
      dof_atoms.push_back(i);
      dof_weight.push_back(TimestepLimits::DECAY_PC / TimestepLimits::DECAY_VERLET);
    }
  }
  const int n = (int) dof_atoms.size() * dim;

  std::vector<double> vsave((size_t) nall * 3), m(n), q(n), base(n, 0.0);
  for (int i = 0; i < nall; i++)
    for (int d = 0; d < 3; d++) vsave[3 * i + d] = v[i][d];
  for (int k = 0; k < n; k++) {
    const int i = dof_atoms[k / dim];
    m[k] = (atom->rmass ? atom->rmass[i] : atom->mass[type[i]]) / dof_weight[k / dim];
  }
  auto dot = [&](const std::vector<double> &a, const std::vector<double> &b) {
    double loc = 0.0, all = 0.0;
    for (int k = 0; k < n; k++) loc += m[k] * a[k] * b[k];
    MPI_Allreduce(&loc, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
  };

  // a power-law material: the viscosities held at their stiffest values of the last forces
  // (the frozen-viscosity operator, scaled to the law's tangent), not taken from the trial
  // velocities; restore() lets them follow the strain rate again
  sph->freeze_viscosity(true);
  // the accelerations at zero DOF velocities (pressure, body and held forces)
  std::vector<double> zero(n, 0.0);
  trial_scale = 1.0;
  viscous_operator(zero, base, zero);
  for (int k = 0; k < n; k++) base[k] /= dof_weight[k / dim];    // the raw accelerations
  // start vector: a hash of the atom ID and the component, in [-1, 1)
  for (int k = 0; k < n; k++) q[k] = SPHDEM::hash_unit(atom->tag[dof_atoms[k / dim]], k % dim);
  // put the velocities back, and the pair style's per-atom arrays with them
  auto restore = [&]() {
    for (int i = 0; i < nall; i++)
      for (int d = 0; d < 3; d++) v[i][d] = vsave[3 * i + d];
    memset(&fscratch[0][0], 0, sizeof(double) * 3 * nall);
    memset(drhoscratch, 0, sizeof(double) * nall);
    sph->freeze_viscosity(false);
    sph->rates_into(fscratch, drhoscratch);
  };
  const double norm = sqrt(dot(q, q));
  if (!(norm > 0.0)) {    // no DOFs on any rank
    restore();
    return 0.0;
  }
  for (double &e : q) e /= norm;
  // trial speeds of rms c0 keep the viscous accelerations well above the round-off of the
  // pressure forces they are told apart from (the map is linear)
  double cloc[2] = {0.0, (double) n}, call[2];
  for (int k = 0; k < n; k++) cloc[0] = MAX(cloc[0], sph->eos_of(type[dof_atoms[k / dim]]).c0);
  MPI_Allreduce(&cloc[0], &call[0], 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&cloc[1], &call[1], 1, MPI_DOUBLE, MPI_SUM, world);
  double qq = 0.0, qqall = 0.0;
  for (int k = 0; k < n; k++) qq += q[k] * q[k];
  MPI_Allreduce(&qq, &qqall, 1, MPI_DOUBLE, MPI_SUM, world);
  trial_scale = (qqall > 0.0 && call[0] > 0.0) ? call[0] / sqrt(qqall / call[1]) : 1.0;

  const SPHDEM::LanczosTridiagonal T = SPHDEM::lanczos(
      n, lanczos_steps, q,
      [&](const std::vector<double> &w, std::vector<double> &z) {
        viscous_operator(w, z, base);
        for (int k = 0; k < n; k++) z[k] = -z[k];
      },
      dot);

  restore();
  return MAX(T.largest(), 0.0);
}

/* ----------------------------------------------------------------------
   out = W (A (s w) - base) / s, s = trial_scale, W = dof_weight: the accelerations of the DOF
   atoms with velocities s w (their ghosts too), every other atom's as saved; base = A 0 removes
   what does not depend on w
------------------------------------------------------------------------- */

void FixSPHPredCorr::viscous_operator(const std::vector<double> &w, std::vector<double> &out,
                                      const std::vector<double> &base)
{
  double **v = atom->v;
  const int *type = atom->type;
  const int nall = atom->nlocal + atom->nghost;
  const int dim = domain->dimension;
  const int nd = (int) dof_atoms.size();
  for (int a = 0; a < nd; a++)
    for (int d = 0; d < dim; d++) v[dof_atoms[a]][d] = trial_scale * w[a * dim + d];
  comm->forward_comm(this);
  memset(&fscratch[0][0], 0, sizeof(double) * 3 * nall);
  memset(drhoscratch, 0, sizeof(double) * nall);
  sph->rates_into(fscratch, drhoscratch);
  if (force->newton_pair) comm->reverse_comm(this);
  for (int a = 0; a < nd; a++) {
    const int i = dof_atoms[a];
    const double minv = 1.0 / (atom->rmass ? atom->rmass[i] : atom->mass[type[i]]);
    const double w = dof_weight[a] / trial_scale;
    for (int d = 0; d < dim; d++)
      out[a * dim + d] = (fscratch[i][d] * minv - base[a * dim + d]) * w;
  }
}

int FixSPHPredCorr::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                      int * /*pbc*/)
{
  double **v = atom->v;
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < 3; d++) buf[m++] = v[list[k]][d];
  return m;
}

void FixSPHPredCorr::unpack_forward_comm(int n, int first, double *buf)
{
  double **v = atom->v;
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int d = 0; d < 3; d++) v[i][d] = buf[m++];
}

int FixSPHPredCorr::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int d = 0; d < 3; d++) buf[m++] = fscratch[i][d];
  return m;
}

void FixSPHPredCorr::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < 3; d++) fscratch[list[k]][d] += buf[m++];
}

/* ----------------------------------------------------------------------
   global vector, n from 0: 0-4 the time-step limits of the last setup (check_timestep);
   5-8 the current state of the group, computed only when asked (no per-step cost)
------------------------------------------------------------------------- */

double FixSPHPredCorr::compute_vector(int n)
{
  if (n < NLIMITS) return limits[n];
  if (n == NOUTPUT - 1) return derived_viscous;
  return group_state(n - NLIMITS);
}

/* ----------------------------------------------------------------------
   one quantity over the atoms of the group, reduced over all ranks:
   0 mass, 1 kinetic energy 1/2 m v^2 (as compute ke), 2 largest |rho/rho0 - 1| (rho0 of the
   atom's type from the pair style; types without an SPH material are skipped),
   3 largest speed |v|
------------------------------------------------------------------------- */

double FixSPHPredCorr::group_state(int which)
{
  double **v = atom->v;
  double *rho = atom->rho;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  // the pair style is looked up anew: the deck may have redefined it since the last run, and
  // before the first run there is none yet or it has no coefficients (then no density error)
  const PairSPHQuinticViscous *pair = nullptr;
  if (which == 2) {
    pair = PairSPHQuinticViscous::find(lmp);
    if (pair && !pair->allocated) pair = nullptr;
  }

  double local = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    switch (which) {
      case 0:
        local += m;
        break;
      case 1:
        local += m * v2;
        break;
      case 2:
        if (pair && pair->has_material(type[i]))
          local = MAX(local, fabs(rho[i] * pair->eos_of(type[i]).rho0inv - 1.0));
        break;
      default:
        local = MAX(local, v2);
        break;
    }
  }
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, which < 2 ? MPI_SUM : MPI_MAX, world);
  if (which == 1) return 0.5 * force->mvv2e * global;
  if (which == 3) return sqrt(global);
  return global;
}

/* ---------------------------------------------------------------------- */

double FixSPHPredCorr::memory_usage()
{
  return (double) atom->nmax * NSTATE * sizeof(double);
}

void FixSPHPredCorr::grow_arrays(int nmax)
{
  memory->grow(state, nmax, NSTATE, "sph/predcorr:state");
}

void FixSPHPredCorr::copy_arrays(int i, int j, int /*delflag*/)
{
  for (int k = 0; k < NSTATE; k++) state[j][k] = state[i][k];
}

int FixSPHPredCorr::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NSTATE; k++) buf[k] = state[i][k];
  return NSTATE;
}

int FixSPHPredCorr::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NSTATE; k++) state[nlocal][k] = buf[k];
  return NSTATE;
}

int FixSPHPredCorr::pack_restart(int i, double *buf)
{
  buf[0] = NSTATE + 1;
  for (int k = 0; k < NSTATE; k++) buf[k + 1] = state[i][k];
  return NSTATE + 1;
}

void FixSPHPredCorr::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NSTATE; k++) state[nlocal][k] = extra[nlocal][m++];
}

int FixSPHPredCorr::size_restart(int /*nlocal*/)
{
  return NSTATE + 1;
}

int FixSPHPredCorr::maxsize_restart()
{
  return NSTATE + 1;
}

void FixSPHPredCorr::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    int size = sizeof(double);
    double flag = prev_valid;
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(&flag, sizeof(double), 1, fp);
  }
}

void FixSPHPredCorr::restart(char *buf)
{
  auto *list = (double *) buf;
  prev_valid = static_cast<int>(list[0]);
}
