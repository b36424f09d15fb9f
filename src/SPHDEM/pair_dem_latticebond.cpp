/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style dem/latticebond: bonded DEM of the lattice solid model (KAU13 eq. 11-13).
   The force laws are in physics/sphdem_dem_bond.h. Bonds live in per-atom partner lists
   (internal fix DEM/BONDSTORE). Each bond's break is decided once per step, by the owner of
   its lower-ID atom, before any force of that bond is applied, and every rank learns it in the
   same step. At reneighboring (and after breaks) map_partners() turns the lists into a flat
   list of the bonds this rank visits, with the partners' local indices, and the half list into
   the contact candidates (bonded pairs that need no contact term left out), so that a step
   neither searches the lists nor looks up atom IDs.
------------------------------------------------------------------------- */

#include "pair_dem_latticebond.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "fix_dem_bondstore.h"
#include "fix_store_local.h"
#include "fix_wall_dem.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include "pair_sph_quintic_viscous.h"

#include "physics/sphdem_dem_bond.h"
#include "physics/sphdem_lanczos.h"
#include "physics/sphdem_predcorr.h"
#include "sphdem_dispatch.h"
#include "sphdem_pair_order.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using SPHDEM::DEMBondLaw;

static const char STORE_ID[] = "SPHDEM_DEM_BONDS";

namespace {
// a row of atom->x, v or f (contiguous 3-vectors; as dbl3_t of the OPENMP package)
struct dbl3 {
  double x, y, z;
};
}    // namespace

/* ---------------------------------------------------------------------- */

PairDEMLatticeBond::PairDEMLatticeBond(LAMMPS *lmp) :
    Pair(lmp), r0_mode(R0_SUM), tol(0.01), create_flag(1), damp_bonds(0), maxbond(16), ordered(0),
    limits_mode(LIMITS_RULE), lanczos_steps(60), local_every(0), fix_local(nullptr),
    kstiff(nullptr), epsb(nullptr), dampc(nullptr), dampstyle(nullptr), bondable(nullptr),
    khalf(nullptr), damp_form(0), store(nullptr), listfull(nullptr), nbond_d(nullptr), nmax(0),
    mapped_ncalls(-1), nbond_ends(0.0)
{
  restartinfo = 1;
  single_enable = 0;
  finitecutflag = 1;
  nextra = 2;
  pvector = new double[nextra];
  pvector[0] = pvector[1] = 0.0;
  // the derivation of the limit (limits derived) sums its forces on ghosts back to the owners
  comm_reverse = 3;
  dem_limit = SPHDEM::TimestepLimits::NONE;
  frozen = 0;
  fscratch = nullptr;
  nscratch = 0;
}

PairDEMLatticeBond::~PairDEMLatticeBond()
{
  delete[] pvector;
  memory->destroy(nbond_d);
  memory->destroy(fscratch);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(kstiff);
    memory->destroy(epsb);
    memory->destroy(dampc);
    memory->destroy(dampstyle);
    memory->destroy(bondable);
    memory->destroy(khalf);
  }
}

void PairDEMLatticeBond::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(kstiff, n, n, "pair:k");
  memory->create(epsb, n, n, "pair:eps_b");
  memory->create(dampc, n, n, "pair:damp");
  memory->create(dampstyle, n, n, "pair:dampstyle");
  memory->create(bondable, n, n, "pair:bondable");
  memory->create(khalf, n, n, "pair:khalf");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      kstiff[i][j] = epsb[i][j] = dampc[i][j] = khalf[i][j] = 0.0;
      dampstyle[i][j] = DAMP_NONE;
      bondable[i][j] = 1;
    }
  maxrad.assign(n, 0.0);
  ccoeff.assign((size_t) n * n, SPHDEM::ContactCoeff());
  ccrow.resize(n);
  for (int i = 0; i < n; i++) ccrow[i] = ccoeff.data() + (size_t) i * n;
}

/* ----------------------------------------------------------------------
   pair_style dem/latticebond [r0 sum|initial] [tolerance t] [bonds yes|no]
                              [damp_bonds yes|no] [maxbond N] [breaklog file]
                              [bondlog file] [limits rule|derived] [lanczos N]
------------------------------------------------------------------------- */

void PairDEMLatticeBond::settings(int narg, char **arg)
{
  // a repeated pair_style command reuses this instance: start from the defaults
  r0_mode = R0_SUM;
  tol = 0.01;
  create_flag = 1;
  damp_bonds = 0;
  maxbond = 16;
  breaklog.clear();
  bondlog.clear();
  local_id.clear();
  local_every = 0;
  fix_local = nullptr;
  ordered = 0;
  limits_mode = LIMITS_RULE;
  lanczos_steps = 60;
  int iarg = 0;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("pair_style dem/latticebond ") + arg[iarg], error);
    if (strcmp(arg[iarg], "r0") == 0) {
      if (strcmp(arg[iarg + 1], "sum") == 0)
        r0_mode = R0_SUM;
      else if (strcmp(arg[iarg + 1], "initial") == 0)
        r0_mode = R0_INITIAL;
      else
        error->all(FLERR, iarg + 1, "Pair_style dem/latticebond r0 must be sum or initial, got {}",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "tolerance") == 0) {
      tol = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tol < 0.0)
        error->all(FLERR, iarg + 1, "Pair_style dem/latticebond tolerance must be >= 0, got {}",
                   tol);
    } else if (strcmp(arg[iarg], "bonds") == 0) {
      create_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (strcmp(arg[iarg], "damp_bonds") == 0) {
      damp_bonds = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (strcmp(arg[iarg], "maxbond") == 0) {
      maxbond = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (maxbond < 1 || maxbond > 64)
        error->all(FLERR, iarg + 1, "Pair_style dem/latticebond maxbond must be in 1..64, got {}",
                   maxbond);
    } else if (strcmp(arg[iarg], "breaklog") == 0) {
      breaklog = arg[iarg + 1];
    } else if (strcmp(arg[iarg], "bondlog") == 0) {
      bondlog = arg[iarg + 1];
    } else if (strcmp(arg[iarg], "reproducible") == 0) {
      ordered = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else if (strcmp(arg[iarg], "limits") == 0) {
      if (strcmp(arg[iarg + 1], "rule") == 0)
        limits_mode = LIMITS_RULE;
      else if (strcmp(arg[iarg + 1], "derived") == 0)
        limits_mode = LIMITS_DERIVED;
      else
        error->all(FLERR, iarg + 1,
                   "Pair_style dem/latticebond limits must be rule or derived, got {}",
                   arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "lanczos") == 0) {
      lanczos_steps = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (lanczos_steps < 2 || lanczos_steps > 1000)
        error->all(FLERR, iarg + 1,
                   "Pair_style dem/latticebond lanczos must be from 2 to 1000, got {}",
                   lanczos_steps);
    } else if (strcmp(arg[iarg], "store/local") == 0) {
      if (iarg + 3 > narg)
        utils::missing_cmd_args(FLERR, "pair_style dem/latticebond store/local", error);
      local_id = arg[iarg + 1];
      local_every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (local_every < 1)
        error->all(FLERR, iarg + 2, "Pair_style dem/latticebond store/local N must be >= 1, got {}",
                   local_every);
      iarg++;
    } else {
      error->all(FLERR, iarg, "Unknown pair_style dem/latticebond keyword {}", arg[iarg]);
    }
    iarg += 2;
  }
  // the bond lists exist from here on once there is a box, so that read_data can fill them
  // (read_data ... fix SPHDEM_DEM_BONDS dembonds DEMBonds)
  if (domain->box_exist) {
    find_store();
    find_local_fix();
  }
}

/* ----------------------------------------------------------------------
   the bond lists: created once, found again after a restart or a new pair_style
------------------------------------------------------------------------- */

void PairDEMLatticeBond::find_store()
{
  auto fixes = modify->get_fix_by_style("^DEM/BONDSTORE$");
  if (fixes.empty()) {
    store = dynamic_cast<FixDEMBondStore *>(
        modify->add_fix(fmt::format("{} all DEM/BONDSTORE {}", STORE_ID, maxbond)));
  } else {
    store = dynamic_cast<FixDEMBondStore *>(fixes[0]);
    if (store->max_bonds() != maxbond)
      error->all(FLERR, "Pair dem/latticebond maxbond {} differs from the existing bond lists' {}",
                 maxbond, store->max_bonds());
  }
}

/* ----------------------------------------------------------------------
   store/local ID N: the breaks as local output (dump local) through LAMMPS's fix STORE/LOCAL,
   made here (from pair_style on, once there is a box, so that a dump local can name it) unless
   the deck defined it, with the columns of the break log
------------------------------------------------------------------------- */

void PairDEMLatticeBond::find_local_fix()
{
  fix_local = nullptr;
  if (local_id.empty()) return;
  auto *ifix = modify->get_fix_by_id(local_id);
  if (!ifix)
    ifix = modify->add_fix(fmt::format("{} all STORE/LOCAL {} {}", local_id, local_every,
                                       FixDEMBondStore::BREAK_COLUMNS));
  fix_local = dynamic_cast<FixStoreLocal *>(ifix);
  if (!fix_local || strcmp(ifix->style, "STORE/LOCAL") != 0)
    error->all(FLERR, "Pair dem/latticebond store/local: fix {} is a fix {}, not STORE/LOCAL",
               local_id, ifix->style);
  if (fix_local->nvalues != FixDEMBondStore::BREAK_COLUMNS)
    error->all(FLERR,
               "Pair dem/latticebond store/local: fix {} stores {} values, the breaks need {}",
               local_id, fix_local->nvalues, FixDEMBondStore::BREAK_COLUMNS);
}

/* ----------------------------------------------------------------------
   pair_coeff I J k eps_b [damp A | zeta z] [bond yes|no]
------------------------------------------------------------------------- */

void PairDEMLatticeBond::coeff(int narg, char **arg)
{
  if (narg < 4)
    error->all(FLERR,
               "Incorrect args for pair_coeff dem/latticebond: expected 'I J k eps_b "
               "[damp A | zeta z] [bond yes|no]'");
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const double k = utils::numeric(FLERR, arg[2], false, lmp);
  const double e = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(k > 0.0))
    error->all(FLERR, 2, "Pair_coeff dem/latticebond: stiffness k must be > 0, got {}", k);
  if (!(e > 0.0))
    error->all(FLERR, 3, "Pair_coeff dem/latticebond: breaking strain eps_b must be > 0, got {}",
               e);
  int dstyle = DAMP_NONE, bond = 1;
  double dval = 0.0;
  int iarg = 4, damparg = 0;
  while (iarg < narg) {
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("pair_coeff dem/latticebond ") + arg[iarg], error);
    const int dkw = SPHDEM::damping_keyword(arg[iarg]);
    if (dkw >= 0) {
      if (damparg)
        error->all(FLERR, iarg,
                   "Pair_coeff dem/latticebond: give one damping keyword, 'damp A' or 'zeta "
                   "z'; got two: {} {} and {} {}",
                   arg[damparg], arg[damparg + 1], arg[iarg], arg[iarg + 1]);
      damparg = iarg;
      dstyle = dkw;
      dval = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (dval < 0.0)
        error->all(FLERR, iarg + 1, "Pair_coeff dem/latticebond: {} must be >= 0, got {}",
                   arg[iarg], dval);
      if (dval == 0.0) dstyle = DAMP_NONE;
    } else if (strcmp(arg[iarg], "bond") == 0) {
      bond = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else {
      error->all(FLERR, iarg, "Unknown pair_coeff dem/latticebond keyword {}", arg[iarg]);
    }
    iarg += 2;
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      kstiff[i][j] = k;
      epsb[i][j] = e;
      dampstyle[i][j] = dstyle;
      dampc[i][j] = dval;
      bondable[i][j] = bond;
      setflag[i][j] = 1;
      count++;
    }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients (no I <= J pair)");
}

/* ---------------------------------------------------------------------- */

void PairDEMLatticeBond::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR,
               "Pair dem/latticebond needs per-atom radius and mass: use atom_style sphere "
               "or atom_style hybrid sphere sph");
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR,
               "Pair dem/latticebond needs an atom map: add 'atom_modify map array' before "
               "the simulation box is defined");
  bool damping = damp_bonds;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && dampstyle[i][j] != DAMP_NONE) damping = true;
  if (damping && !comm->ghost_velocity)
    error->all(FLERR,
               "Pair dem/latticebond with damping needs ghost-atom velocities: add "
               "'comm_modify vel yes'");

  find_store();

  find_local_fix();

  // the dashpot form the loops are compiled for: the one every type pair of this style has
  // (DAMP_NONE if none is damped), else DAMP_MIXED (the form read per pair)
  damp_form = -1;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (!setflag[i][j]) continue;
      if (damp_form < 0)
        damp_form = dampstyle[i][j];
      else if (damp_form != dampstyle[i][j])
        damp_form = SPHDEM::DAMP_MIXED;
    }
  if (damp_form < 0) damp_form = DAMP_NONE;
  build_passes();

  // every atom of a type this style handles needs a radius
  check_particles();
  // reproducible yes on some of the run's styles and walls only
  check_reproducible(lmp);

  // largest radius per type, for the cutoffs
  max_radius_per_type(lmp, maxrad);

  // reproducible yes: contacts from a full list sorted by partner ID, every bond and contact
  // computed by both its atoms, each taking its own force (sphdem_pair_order.h)
  neighbor->add_request(this, NeighConst::REQ_SIZE | (ordered ? NeighConst::REQ_FULL : 0));
  no_virial_fdotr_compute = ordered ? 1 : 0;
  // settings, coefficients or the bond lists may have changed: map the bonds anew
  mapped_ncalls = -1;
  sorted_ncalls = -1;
  if (create_flag && !store->formed())
    neighbor
        ->add_request(this,
                      NeighConst::REQ_SIZE | NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL)
        ->set_id(1);

  // the break log and the local output, where the bond store writes the breaks
  store->set_break_outputs(breaklog, fix_local);
}

void PairDEMLatticeBond::max_radius_per_type(LAMMPS *lmp, std::vector<double> &maxrad)
{
  const int n = lmp->atom->ntypes + 1;
  std::vector<double> onerad(n, 0.0);
  if (lmp->atom->radius_flag)
    for (int i = 0; i < lmp->atom->nlocal; i++)
      onerad[lmp->atom->type[i]] = MAX(onerad[lmp->atom->type[i]], lmp->atom->radius[i]);
  maxrad.assign(n, 0.0);
  MPI_Allreduce(onerad.data(), maxrad.data(), n, MPI_DOUBLE, MPI_MAX, lmp->world);
}

PairDEMLatticeBond *PairDEMLatticeBond::find(LAMMPS *lmp)
{
  return dynamic_cast<PairDEMLatticeBond *>(lmp->force->pair_match("^dem/latticebond", 0));
}

void PairDEMLatticeBond::check_reproducible(LAMMPS *lmp)
{
  std::vector<std::string> yes, no;
  auto *sph = PairSPHQuinticViscous::find(lmp);
  auto *dem = find(lmp);
  if (sph) (sph->reproducible() ? yes : no).emplace_back("the SPH pair style");
  if (dem) (dem->reproducible() ? yes : no).emplace_back("pair dem/latticebond");
  int wyes = 0, wno = 0;
  for (auto *f : lmp->modify->get_fix_by_style("^wall/dem$")) {
    auto *w = dynamic_cast<FixWallDEM *>(f);
    if (w) (w->is_reproducible() ? wyes : wno)++;
  }
  if (wyes) yes.emplace_back(fmt::format("{} fix wall/dem", wyes));
  if (wno) no.emplace_back(fmt::format("{} fix wall/dem", wno));
  if (!yes.empty() && !no.empty() && lmp->comm->me == 0)
    lmp->error->warning(FLERR,
                        "reproducible yes is set on {}, but not on {}: the run depends on the "
                        "number of ranks unless all of them have it",
                        utils::join(yes, ", "), utils::join(no, ", "));
}

/* ----------------------------------------------------------------------
   a disk of a type this style handles (pair_coeff I I) needs a radius > 0: a radius of 0 makes
   every contact and bond of it degenerate
------------------------------------------------------------------------- */

void PairDEMLatticeBond::check_particles()
{
  const double *radius = atom->radius;
  const int *type = atom->type;
  tagint first = MAXTAGINT;
  double firstval = 0.0;
  int firsttype = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!setflag[type[i]][type[i]]) continue;
    if ((!(radius[i] > 0.0) || !std::isfinite(radius[i])) && atom->tag[i] < first) {
      first = atom->tag[i];
      firstval = radius[i];
      firsttype = type[i];
    }
  }
  tagint id = MAXTAGINT;
  MPI_Allreduce(&first, &id, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (id == MAXTAGINT) return;
  const double val[2] = {(first == id) ? firstval : 0.0, (first == id) ? (double) firsttype : 0.0};
  double any[2];
  MPI_Allreduce(val, any, 2, MPI_DOUBLE, MPI_SUM, world);
  error->all(FLERR,
             "Pair dem/latticebond: atom {} (type {}) has radius {}; every disk needs a radius > "
             "0: set it with 'set ... diameter d'",
             id, (int) any[1], any[0]);
}

void PairDEMLatticeBond::init_list(int id, NeighList *ptr)
{
  if (id == 0)
    list = ptr;
  else if (id == 1)
    listfull = ptr;
}

double PairDEMLatticeBond::init_one(int i, int j)
{
  if (!setflag[i][j])
    error->all(FLERR, Error::NOLASTLINE,
               "Pair dem/latticebond: no coefficients for type pair {} {}; give 'pair_coeff {} {} "
               "k eps_b'",
               i, j, i, j);
  kstiff[j][i] = kstiff[i][j];
  epsb[j][i] = epsb[i][j];
  dampc[j][i] = dampc[i][j];
  dampstyle[j][i] = dampstyle[i][j];
  bondable[j][i] = bondable[i][j];
  khalf[i][j] = khalf[j][i] = DEMBondLaw::khalf(kstiff[i][j]);
  ccrow[i][j] = ccrow[j][i] = {khalf[i][j], dampstyle[i][j], dampc[i][j]};
  // ghosts must hold every bonded partner: the longest unbroken bond is (1 + eps_b) r0
  return (maxrad[i] + maxrad[j]) * (1.0 + MAX(epsb[i][j], tol));
}

/* ----------------------------------------------------------------------
   form bonds once, at the first setup, between bondable pairs with a small gap
------------------------------------------------------------------------- */

void PairDEMLatticeBond::setup()
{
  if (create_flag && !store->formed()) create_bonds();
  check_timestep();
}

/* ----------------------------------------------------------------------
   the DEM time-step limit of MODEL.md sec. 5 over the type pairs of this style and the particles
   integrated by their forces, with the dashpot factor (TimestepLimits::dem_damped); printed at
   setup, a warning above it
------------------------------------------------------------------------- */

// the group bits of the fixes that integrate particles by their forces (fix move prescribes
// motion: its particles are held as far as the limits go)
int PairDEMLatticeBond::force_integrated_groupbits() const
{
  int bits = 0;
  for (const auto &f : modify->get_fix_list())
    if (f->time_integrate && !utils::strmatch(f->style, "^move")) bits |= f->groupbit;
  return bits;
}

void PairDEMLatticeBond::check_timestep()
{
  // only particles that an integrator moves by their forces count: fix move prescribes motion
  const int dynbits = force_integrated_groupbits();
  const int n = atom->ntypes;
  std::vector<double> mloc(n + 1, 1.0e300), mmin(n + 1, 1.0e300);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & dynbits) mloc[atom->type[i]] = MIN(mloc[atom->type[i]], atom->rmass[i]);
  MPI_Allreduce(mloc.data(), mmin.data(), n + 1, MPI_DOUBLE, MPI_MIN, world);
  double limit = SPHDEM::TimestepLimits::NONE;
  int ilim = 0, jlim = 0;
  for (int i = 1; i <= n; i++)
    for (int j = i; j <= n; j++) {
      if (!setflag[i][j] || kstiff[i][j] <= 0.0 || mmin[i] > 1.0e299 || mmin[j] > 1.0e299) continue;
      const double kij = DEMBondLaw::kij(kstiff[i][j], maxrad[i], maxrad[j]);
      const double m = MIN(mmin[i], mmin[j]);
      double zeta = 0.0;
      if (dampstyle[i][j] == DAMP_RATIO) zeta = dampc[i][j];
      if (dampstyle[i][j] == DAMP_ESYS) zeta = DEMBondLaw::esys_zeta(dampc[i][j], kij, 0.5 * m);
      const double lim = SPHDEM::TimestepLimits::dem_damped(m, kij, zeta);
      if (lim < limit) {
        limit = lim;
        ilim = i;
        jlim = j;
      }
    }
  dem_limit = limit;
  if (limit >= SPHDEM::TimestepLimits::NONE) return;
  if (comm->me == 0)
    utils::logmesg(lmp, "pair dem/latticebond: timestep {:.4g}, DEM limit {:.4g} (types {} {})\n",
                   update->dt, limit, ilim, jlim);
  if (limits_mode == LIMITS_DERIVED) {
    double omega = 0.0, zeta = 0.0;
    int nsteps = 0;
    dem_limit = derive_limit(omega, zeta, nsteps);
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "pair dem/latticebond: derived DEM limit {:.4g} (omega_max = {:.6g} 1/s, "
                     "damping ratio {:.4g}, from {} Lanczos steps on the linearised forces; "
                     "{:.4g} times the rule of thumb)\n",
                     dem_limit, omega, zeta, nsteps, dem_limit / limit);
    if (update->dt > dem_limit && comm->me == 0)
      error->warning(FLERR,
                     "Pair dem/latticebond: timestep {:.4g} exceeds the derived DEM limit {:.4g} "
                     "= 2 (sqrt(1 + zeta^2) - zeta) / omega_max",
                     update->dt, dem_limit);
    return;
  }
  if (update->dt > limit && comm->me == 0)
    error->warning(FLERR,
                   "Pair dem/latticebond: timestep {:.4g} exceeds the DEM limit {:.4g} = 0.2 "
                   "sqrt(m_min/k_ij) (sqrt(1 + zeta^2) - zeta) of types {} {}",
                   update->dt, limit, ilim, jlim);
}

/* ----------------------------------------------------------------------
   limits derived: the largest angular frequency omega_max of the bonds and contacts linearised
   about the current positions, at rest (A = M^-1 K, K = -dF/dx, over the particles that an
   integrator moves by their forces, every other atom held), by Lanczos on A in the mass inner
   product <u, w> = sum m u.w, in which A is self-adjoint; the damping ratio of that mode,
   zeta = y.C y / (2 omega y.M y) on its Ritz vector y (C = -dF/dv); and the velocity-Verlet
   limit 2 (sqrt(1 + zeta^2) - zeta) / omega_max. omega_max^2 is the largest Ritz value plus its
   residual bound. K y by central differences of this style's own forces (displacements of 1e-6
   of the smallest radius, breaks not decided), C y by one difference in the velocities, so
   every bond, contact, dashpot and r0 option is included. A start vector from the atom IDs:
   any number of ranks gives the same value to round-off. Costs 2 (2 lanczos_steps + 1) force
   evaluations of this style at setup; positions, velocities, forces and bonds are as they were
   afterwards. Returns the limit, NONE without moving particles or stiffness.
------------------------------------------------------------------------- */

double PairDEMLatticeBond::derive_limit(double &omega, double &zeta, int &nsteps)
{
  double **x = atom->x;
  double **v = atom->v;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int dim = domain->dimension;
  omega = zeta = 0.0;
  nsteps = 0;

  const int dynbits = force_integrated_groupbits();
  std::vector<int> stiff(atom->ntypes + 1, 0);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = 1; j <= atom->ntypes; j++) {
      const int a = MIN(i, j), b = MAX(i, j);
      if (setflag[a][b] && kstiff[a][b] > 0.0) stiff[i] = 1;
    }
  std::vector<int> dof;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & dynbits) && stiff[type[i]]) dof.push_back(i);
  const int n = (int) dof.size() * dim;
  std::vector<double> m(n), q(n);
  double rloc = 1.0e300, rmin = 1.0e300;
  for (int k = 0; k < n; k++) {
    const int i = dof[k / dim];
    m[k] = atom->rmass[i];
    q[k] = SPHDEM::hash_unit(atom->tag[i], k % dim);
    rloc = MIN(rloc, atom->radius[i]);
  }
  MPI_Allreduce(&rloc, &rmin, 1, MPI_DOUBLE, MPI_MIN, world);
  auto dot = [&](const std::vector<double> &a, const std::vector<double> &b) {
    double loc = 0.0, all = 0.0;
    for (int k = 0; k < n; k++) loc += m[k] * a[k] * b[k];
    MPI_Allreduce(&loc, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
  };
  const double norm = sqrt(dot(q, q));
  if (!(norm > 0.0) || !(rmin > 0.0) || rmin > 1.0e299) return SPHDEM::TimestepLimits::NONE;
  for (double &e : q) e /= norm;
  // the trial displacements: rms 1e-6 of the smallest radius
  double qq[2] = {0.0, (double) n}, qqall[2];
  for (int k = 0; k < n; k++) qq[0] += q[k] * q[k];
  MPI_Allreduce(qq, qqall, 2, MPI_DOUBLE, MPI_SUM, world);
  const double scale = 1.0e-6 * rmin / sqrt(qqall[0] / qqall[1]);

  if (nall > nscratch) {
    nscratch = atom->nmax;
    memory->destroy(fscratch);
    memory->create(fscratch, nscratch, 3, "dem/latticebond:fscratch");
  }
  std::vector<double> xsave((size_t) nall * 3), vsave((size_t) nall * 3), fplus(n);
  for (int i = 0; i < nall; i++)
    for (int d = 0; d < 3; d++) {
      xsave[3 * i + d] = x[i][d];
      vsave[3 * i + d] = v[i][d];
      v[i][d] = 0.0;
    }
  // this style's forces on the DOFs with displacements s w (sx) or velocities s w (sv)
  const int evsave = pass_evflag;
  pass_evflag = 0;
  frozen = 1;
  auto forces = [&](const std::vector<double> &w, double sx, double sv, std::vector<double> &out) {
    for (int a = 0; a < (int) dof.size(); a++)
      for (int d = 0; d < dim; d++) {
        x[dof[a]][d] = xsave[3 * dof[a] + d] + sx * w[a * dim + d];
        v[dof[a]][d] = sv * w[a * dim + d];
      }
    comm->forward_comm();
    memset(&fscratch[0][0], 0, sizeof(double) * 3 * nall);
    prepare_step(1);
    run_passes(nall, fscratch, nullptr);
    if (force->newton_pair) comm->reverse_comm(this);
    for (int a = 0; a < (int) dof.size(); a++)
      for (int d = 0; d < dim; d++) out[a * dim + d] = fscratch[dof[a]][d];
  };
  // A w = -M^-1 (F(x + s w) - F(x - s w)) / (2 s)
  auto apply = [&](const std::vector<double> &w, std::vector<double> &z) {
    forces(w, scale, 0.0, fplus);
    forces(w, -scale, 0.0, z);
    for (int k = 0; k < n; k++) z[k] = -(fplus[k] - z[k]) / (2.0 * scale * m[k]);
  };
  std::vector<double> y;
  const SPHDEM::LanczosTridiagonal T = SPHDEM::lanczos(n, lanczos_steps, q, apply, dot, &y);
  nsteps = (int) T.alpha.size();
  const double theta = T.largest();
  const double w2 = theta + T.residual(T.vector_of(theta));
  omega = sqrt(MAX(w2, 0.0));
  // the damping ratio of the Ritz vector: C y = -(F(x, s y) - F(x, 0)) / s, at the speed that
  // the trial displacement has at omega_max
  const double yy = dot(y, y);
  if (omega > 0.0 && yy > 0.0) {
    const std::vector<double> zero(n, 0.0);
    std::vector<double> cy(n), f0(n);
    const double sv = scale * omega;
    forces(zero, 0.0, 0.0, f0);
    forces(y, 0.0, sv, cy);
    for (int k = 0; k < n; k++) cy[k] = -(cy[k] - f0[k]) / (sv * m[k]);
    zeta = MAX(dot(y, cy), 0.0) / (2.0 * omega * yy);
  }
  frozen = 0;
  pass_evflag = evsave;
  for (int i = 0; i < nall; i++)
    for (int d = 0; d < 3; d++) {
      x[i][d] = xsave[3 * i + d];
      v[i][d] = vsave[3 * i + d];
    }
  return SPHDEM::TimestepLimits::verlet_damped(omega, zeta);
}

int PairDEMLatticeBond::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int d = 0; d < 3; d++) buf[m++] = fscratch[i][d];
  return m;
}

void PairDEMLatticeBond::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int d = 0; d < 3; d++) fscratch[list[k]][d] += buf[m++];
}

void PairDEMLatticeBond::create_bonds()
{
  if (!listfull) error->all(FLERR, "Pair dem/latticebond: no neighbor list for bond creation");
  neighbor->build_one(listfull);
  double **x = atom->x;
  double *radius = atom->radius;
  int *type = atom->type;
  // the rule: bondable type pairs of this style whose gap is within the tolerance
  const bigint nformed = store->form(
      listfull,
      [&](int i, int j, double &len) {
        if (!bondable[type[i]][type[j]] || !setflag[MIN(type[i], type[j])][MAX(type[i], type[j])])
          return false;
        const double delx = x[i][0] - x[j][0], dely = x[i][1] - x[j][1], delz = x[i][2] - x[j][2];
        const double r = sqrt(delx * delx + dely * dely + delz * delz);
        const double radsum = radius[i] + radius[j];
        if (r - radsum > tol * 0.5 * radsum) return false;
        len = (r0_mode == R0_SUM) ? radsum : r;
        return true;
      },
      ordered != 0);
  if (!bondlog.empty()) store->write_bondlog(bondlog);
  // the mean over the atoms that got a bond (the bonded DEM atoms, not the fluid around them)
  bigint nlocal_bonded = 0, nbonded = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (store->count(i) > 0) nlocal_bonded++;
  MPI_Allreduce(&nlocal_bonded, &nbonded, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0)
    utils::logmesg(
        lmp,
        "pair dem/latticebond: formed {} bonds between {} atoms (mean {:.3f} per bonded atom)\n",
        nformed, nbonded, nbonded ? (double) (2 * nformed) / nbonded : 0.0);
}

/* ----------------------------------------------------------------------
   the maps, valid until the next reneighboring or break: the local index of every bond
   partner's closest image, the bonds this rank visits (in list order) and the contact
   candidates of the half list (those the contact pass does not skip as bonded)
------------------------------------------------------------------------- */

void PairDEMLatticeBond::map_partners()
{
  tagint *tag = atom->tag;
  int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton = force->newton_pair;
  bonds.clear();
  double ends = 0.0;
  for (int i = 0; i < nlocal; i++) {
    const int nb = store->count(i);
    nbond_d[i] = nb;
    ends += nb;
    for (int b = 0; b < nb; b++) {
      const tagint t = store->partner_of(i, b);
      int j = atom->map(t);
      if (j < 0)
        error->one(FLERR, "Pair dem/latticebond: bond partner {} of atom {} is missing", t, tag[i]);
      j = domain->closest_image(i, j);
      const bool jlocal = j < nlocal;
      // the lower-ID atom's owner decides; the force: once by the lower-ID atom where ghost
      // forces are summed into their owners (newton on) or j is local, else on both ranks
      // (reproducible yes: every bond end computes the force on its own atom)
      int flags = 0;
      if (t >= tag[i]) flags |= BOND_DECIDES;
      if (ordered || !((jlocal || newton) && tag[i] > t)) flags |= BOND_FORCE;
      if (!flags) continue;
      if (!ordered && (jlocal || newton)) flags |= BOND_BOTH;
      const double r0 = store->rest_length(i, b);
      bonds.push_back({i, j, flags, DEMBondLaw::break_length(r0, epsb[type[i]][type[j]]), r0});
    }
  }
  nbond_ends = ends;

  // contact candidates: a bonded pair is skipped unless it is damped as touching (reproducible
  // yes: from the full list, sorted by partner ID after every build)
  if (ordered && neighbor->ncalls != sorted_ncalls) {
    SPHDEM::sort_neighbours(list->inum, list->ilist, list->numneigh, list->firstneigh, tag, atom->x,
                            NEIGHMASK);
    sorted_ncalls = neighbor->ncalls;
  }
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  cfirst.resize(inum + 1);
  cneigh.clear();
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    cfirst[ii] = (int) cneigh.size();
    const int *jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const bool bonded = store->bonded(i, tag[j]);
      const bool damp = dampstyle[itype][type[j]] != DAMP_NONE && !(bonded && damp_bonds);
      if (bonded && !damp) continue;
      cneigh.push_back(bonded ? (j | SPHDEM::CONTACT_BONDED) : j);
    }
  }
  cfirst[inum] = (int) cneigh.size();
  mapped_ncalls = neighbor->ncalls;
}

/* ----------------------------------------------------------------------
   the maps are rebuilt after every reneighboring (new local indices) and whenever init()
   ran since (new settings, coefficients or bond lists)
------------------------------------------------------------------------- */

void PairDEMLatticeBond::map_if_stale()
{
  bool remap = (neighbor->ago == 0) || (neighbor->ncalls != mapped_ncalls);
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(nbond_d);
    memory->create(nbond_d, nmax, "pair:nbond");
    remap = true;
  }
  if (remap) map_partners();
}

void PairDEMLatticeBond::set_pvector()
{
  pvector[0] = 0.5 * nbond_ends;    // summed over ranks by compute pair
  pvector[1] = (comm->me == 0) ? (double) store->broken() : 0.0;
}

/* ----------------------------------------------------------------------
   the bond breaks of this step, then the bond forces, then the contacts. With newton on (and a
   half list), every bond this rank computes is one whose break it decides (the lower-ID
   atom's), so the decision and the force share one pass: a bond that breaks adds no force, and
   its partner's side (on any rank) skips it anyway. With newton off (or reproducible yes), a
   bond to a ghost is also computed by the higher-ID atom's owner, which has to know the
   decision first: a decision pass, the exchange, then the force pass. Either way the forces are
   summed in the order of the lists. The passes are those of build_passes(), run here one after
   the other; the /omp variant runs them on threads (sphdem_threaded.h).
------------------------------------------------------------------------- */

void PairDEMLatticeBond::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  prepare_step(1);
  pass_evflag = evflag;
  run_passes(atom->nlocal + atom->nghost, atom->f, nullptr);
  if (vflag_fdotr) virial_fdotr_compute();
  finish_step();
}

void PairDEMLatticeBond::build_passes()
{
  using T = const PassTarget &;
  const bool onepass = one_pass();
  const auto nbonds = [this]() {
    return (int) bonds.size();
  };
  passes.clear();
  passes.push_back({RANGE_COUNT, onepass ? ACC_FORCE : ACC_NONE,
                    [this, onepass](int a, int b, T t) {
                      bond_pass(onepass ? PASS_DECIDE | PASS_FORCE : PASS_DECIDE, a, b, t.f, t.thr,
                                thrbreaks[t.tid]);
                    },
                    nullptr, nbonds});
  passes.push_back({RANGE_ONCE, ACC_NONE, [this](int, int, T) {
                      join_breaks();
                      if (store->apply_breaks(breaks)) map_partners();
                    }});
  if (!onepass)
    passes.push_back({RANGE_COUNT, ACC_FORCE,
                      [this](int a, int b, T t) {
                        bond_pass(PASS_FORCE, a, b, t.f, t.thr, thrbreaks[t.tid]);
                      },
                      nullptr, nbonds});
  passes.push_back({RANGE_LIST, ACC_FORCE, [this](int a, int b, T t) {
                      contact_pass(a, b, t.f, t.thr);
                    }});
}

void PairDEMLatticeBond::prepare_step(int nthreads)
{
  map_if_stale();
  thrbreaks.resize(MAX(nthreads, 1));
  for (auto &b : thrbreaks) b.clear();
}

void PairDEMLatticeBond::finish_step()
{
  set_pvector();
}

int PairDEMLatticeBond::pass_size(const Pass &p) const
{
  if (p.range == RANGE_LIST) return list->inum;
  if (p.range == RANGE_COUNT) return p.count();
  return 0;
}

void PairDEMLatticeBond::join_breaks()
{
  breaks.clear();
  for (const auto &b : thrbreaks) breaks.append(b);
}

bool PairDEMLatticeBond::one_pass() const
{
  return force->newton_pair && !ordered;
}

int PairDEMLatticeBond::pair_order() const
{
  return ordered ? SPHDEM::FULL_OWN : force->newton_pair;
}

/* ----------------------------------------------------------------------
   the loops of the passes, dispatched once per call on the tallies, the list mode, the dashpot
   form and the pass (SPHDEM::dispatch), so that they carry no option branch
------------------------------------------------------------------------- */

void PairDEMLatticeBond::bond_pass(int mode, int from, int to, double **f, ThrData *thr,
                                   BreakList &brk)
{
  using SPHDEM::Values;
  const int order = pair_order();
  const int form = damp_bonds ? damp_form : (int) DEMBondLaw::DAMP_NONE;
  constexpr int DN = DEMBondLaw::DAMP_NONE, DE = DEMBondLaw::DAMP_ESYS, DR = DEMBondLaw::DAMP_RATIO,
                DM = SPHDEM::DAMP_MIXED;
  if (order == 1 && frozen) {
    // the derivation of the limit (derive_limit): forces, no decisions, no tallies
    SPHDEM::dispatch(
        [&](auto D) {
          bond_loop<0, 0, 1, D(), 0, 1>(from, to, f, thr, brk);
        },
        Values<DN, DE, DR, DM>{}, form);
    return;
  }
  if (order == 1) {
    // decisions and forces in one pass
    SPHDEM::dispatch(
        [&](auto EV, auto E, auto D) {
          bond_loop<EV(), E(), 1, D(), 1, 1>(from, to, f, thr, brk);
        },
        Values<0, 1>{}, pass_evflag, Values<0, 1>{}, pass_evflag && eflag_either,
        Values<DN, DE, DR, DM>{}, form);
    return;
  }
  // newton off, or reproducible yes (every bond end its own force): first the decisions
  if ((mode & PASS_DECIDE) && !frozen)
    SPHDEM::dispatch(
        [&](auto NP) {
          bond_loop<0, 0, NP(), DN, 1, 0>(from, to, f, thr, brk);
        },
        Values<0, SPHDEM::FULL_OWN>{}, order);
  if (mode & PASS_FORCE)
    SPHDEM::dispatch(
        [&](auto EV, auto E, auto NP, auto D) {
          bond_loop<EV(), E(), NP(), D(), 0, 1>(from, to, f, thr, brk);
        },
        Values<0, 1>{}, pass_evflag, Values<0, 1>{}, pass_evflag && eflag_either,
        Values<0, SPHDEM::FULL_OWN>{}, order, Values<DN, DE, DR, DM>{}, form);
}

// the contacts of the list entries [iifrom, iito) (the one contact loop of the package,
// sphdem_dem_contact.h), over the candidates of map_partners
void PairDEMLatticeBond::contact_pass(int iifrom, int iito, double **fthr, ThrData *thr)
{
  const SPHDEM::ContactList cl = {list->ilist, cfirst.data(), cneigh.data()};
  const int nlocal = atom->nlocal;
  SPHDEM::contact_pass(pass_evflag, pass_evflag && eflag_either, pair_order(), damp_form, iifrom,
                       iito, cl, (const dbl3 *) atom->x[0], (const dbl3 *) atom->v[0],
                       (dbl3 *) fthr[0], atom->radius, atom->rmass, atom->type, nlocal,
                       ccrow.data(), NEIGHMASK,
                       [&](int how, int i, int j, double e, double fx, double fy, double fz,
                           double dx, double dy, double dz) {
                         if (thr)
                           tally_thr(thr, i, j, nlocal, how, e, fx, fy, fz, dx, dy, dz);
                         else
                           tally(i, j, nlocal, how, e, fx, fy, fz, dx, dy, dz);
                       });
}

/* ----------------------------------------------------------------------
   bonds from .. to-1 of the bond list: DECIDE records the breaks this rank decides (brk),
   FORCE applies the forces of the intact bonds to f; DAMP: the dashpot form of damped bonds
   (damp_bonds yes), DAMP_NONE without
------------------------------------------------------------------------- */

template <int EVFLAG, int EFLAG, int NEWTON_PAIR, int DAMP, int DECIDE, int FORCE>
void PairDEMLatticeBond::bond_loop(int from, int to, double **fthr, ThrData *thr, BreakList &brk)
{
  const auto *const x = (const dbl3 *) atom->x[0];
  const auto *const v = (const dbl3 *) atom->v[0];
  auto *const f = (dbl3 *) fthr[0];
  const double *const radius = atom->radius;
  const double *const rmass = atom->rmass;
  const int *const type = atom->type;
  const tagint *const tag = atom->tag;
  const int nlocal = atom->nlocal;
  const double *const *const kh = khalf;
  const SPHDEM::ContactCoeff *const *const cc = ccrow.data();
  const BondRef *const bl = bonds.data();

  for (int n = from; n < to; n++) {
    const BondRef &bd = bl[n];
    // with newton on every visited bond is decided and computed here
    if (NEWTON_PAIR != 1) {
      if (DECIDE && !(bd.flags & BOND_DECIDES)) continue;
      if (FORCE && !(bd.flags & BOND_FORCE)) continue;
    }
    const int i = bd.i, j = bd.j;
    const double delx = x[i].x - x[j].x, dely = x[i].y - x[j].y, delz = x[i].z - x[j].z;
    const double r = sqrt(delx * delx + dely * dely + delz * delz);
    if (DECIDE && DEMBondLaw::broken_at(r, bd.rbreak)) {
      brk.add(tag[i], tag[j], x[i].x - 0.5 * delx, x[i].y - 0.5 * dely, x[i].z - 0.5 * delz, i);
      continue;
    }
    if (!FORCE) continue;
    const int itype = type[i], jtype = type[j];
    const double kij = DEMBondLaw::kij_half(kh[itype][jtype], radius[i] + radius[j]);
    const double fpair = DEMBondLaw::bond_fpair(kij, r, bd.r0);
    double F[3] = {fpair * delx, fpair * dely, fpair * delz};
    if constexpr (DAMP != DEMBondLaw::DAMP_NONE) {
      const SPHDEM::ContactCoeff &p = cc[itype][jtype];
      const double xij[3] = {delx, dely, delz};
      const double vij[3] = {v[i].x - v[j].x, v[i].y - v[j].y, v[i].z - v[j].z};
      DEMBondLaw::add_damping(F, (DAMP == SPHDEM::DAMP_MIXED) ? p.damp : DAMP, p.dampc, kij,
                              rmass[i], rmass[j], radius[i] + radius[j], r, xij, vij);
    }
    const double fx = F[0], fy = F[1], fz = F[2];
    f[i].x += fx;
    f[i].y += fy;
    f[i].z += fz;
    const bool both = (NEWTON_PAIR == 1) || (bd.flags & BOND_BOTH);
    if (both) {
      f[j].x -= fx;
      f[j].y -= fy;
      f[j].z -= fz;
    }
    if (EVFLAG) {
      const double ebond = EFLAG ? DEMBondLaw::bond_energy(kij, r, bd.r0) : 0.0;
      // reproducible yes: each end tallies its half (full-list tally)
      const int how = (NEWTON_PAIR == SPHDEM::FULL_OWN) ? SPHDEM::FULL_OWN : (both ? 1 : 0);
      if (thr)
        tally_thr(thr, i, j, nlocal, how, ebond, fx, fy, fz, delx, dely, delz);
      else
        tally(i, j, nlocal, how, ebond, fx, fy, fz, delx, dely, delz);
    }
  }
}

/* ---------------------------------------------------------------------- */

// a pair's energy and virial: half a pair per visit (SPHDEM::FULL_OWN), else as ev_tally_xyz
void PairDEMLatticeBond::tally(int i, int j, int nlocal, int how, double evdwl, double fx,
                               double fy, double fz, double delx, double dely, double delz)
{
  if (how == SPHDEM::FULL_OWN)
    ev_tally_xyz_full(i, evdwl, 0.0, fx, fy, fz, delx, dely, delz);
  else
    ev_tally_xyz(i, j, nlocal, how, evdwl, 0.0, fx, fy, fz, delx, dely, delz);
}

void PairDEMLatticeBond::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (setflag[i][j]) {
        const double d[3] = {kstiff[i][j], epsb[i][j], dampc[i][j]};
        const int n[2] = {dampstyle[i][j], bondable[i][j]};
        fwrite(d, sizeof(double), 3, fp);
        fwrite(n, sizeof(int), 2, fp);
      }
    }
}

void PairDEMLatticeBond::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j]) {
        double d[3];
        int n[2];
        if (me == 0) {
          utils::sfread(FLERR, d, sizeof(double), 3, fp, nullptr, error);
          utils::sfread(FLERR, n, sizeof(int), 2, fp, nullptr, error);
        }
        MPI_Bcast(d, 3, MPI_DOUBLE, 0, world);
        MPI_Bcast(n, 2, MPI_INT, 0, world);
        kstiff[i][j] = d[0];
        epsb[i][j] = d[1];
        dampc[i][j] = d[2];
        dampstyle[i][j] = n[0];
        bondable[i][j] = n[1];
      }
    }
}

void PairDEMLatticeBond::write_restart_settings(FILE *fp)
{
  const int n[6] = {r0_mode, create_flag, damp_bonds, maxbond, limits_mode, lanczos_steps};
  fwrite(n, sizeof(int), 6, fp);
  fwrite(&tol, sizeof(double), 1, fp);
}

void PairDEMLatticeBond::read_restart_settings(FILE *fp)
{
  int n[6];
  if (comm->me == 0) {
    utils::sfread(FLERR, n, sizeof(int), 6, fp, nullptr, error);
    utils::sfread(FLERR, &tol, sizeof(double), 1, fp, nullptr, error);
  }
  MPI_Bcast(n, 6, MPI_INT, 0, world);
  MPI_Bcast(&tol, 1, MPI_DOUBLE, 0, world);
  r0_mode = n[0];
  create_flag = n[1];
  damp_bonds = n[2];
  maxbond = n[3];
  limits_mode = n[4];
  lanczos_steps = n[5];
}

// dem_limit: the DEM limit of the last setup (derived with limits derived, else the rule)
void *PairDEMLatticeBond::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "dem_limit") == 0) return (void *) &dem_limit;
  return nullptr;
}

void *PairDEMLatticeBond::extract_peratom(const char *str, int &ncol)
{
  ncol = 0;
  if (strcmp(str, "nbond") == 0) return (void *) nbond_d;
  return nullptr;
}

double PairDEMLatticeBond::memory_usage()
{
  return (double) nmax * sizeof(double) + (double) nscratch * 3 * sizeof(double) +
      (double) bonds.capacity() * sizeof(BondRef) +
      (double) (cfirst.capacity() + cneigh.capacity() + breaks.owner.capacity()) * sizeof(int) +
      (double) breaks.rec.capacity() * sizeof(double);
}
