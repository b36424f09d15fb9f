/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   pair_style sph-dem/coupled: pair sph/quintic/viscous over fluid-fluid and SPH-type coupled
   pairs, plus elastic contact and damping over DEM-type coupled pairs. The two pair sets are
   filtered from one neighbour list at each reneighboring, so neither pass tests a pair's mode.
   The contact law is physics/sphdem_dem_bond.h, shared with pair dem/latticebond.
------------------------------------------------------------------------- */

#include "pair_sph_dem_coupled.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"

#include "pair_dem_latticebond.h"

#include "physics/sphdem_dem_bond.h"
#include "sphdem_dem_contact.h"
#include "sphdem_dispatch.h"
#include "sphdem_pair_order.h"

#include <cstring>

using namespace LAMMPS_NS;
using SPHDEM::DEMBondLaw;

PairSPHDEMCoupled::PairSPHDEMCoupled(LAMMPS *lmp) :
    PairSPHQuinticViscous(lmp), pmode(nullptr), kc(nullptr), dampc(nullptr), dampstyle(nullptr),
    nsph_alloc(0), ndem_alloc(0), nilist(0), sph_num(nullptr), sph_first(nullptr),
    sph_pairs(nullptr), dem_pairs(nullptr), dem_inum(0), any_dem(false), dem_ilist(nullptr),
    damp_form(0), last_build(-1), mbuf(nullptr), mbuf_n(0)
{
}

PairSPHDEMCoupled::~PairSPHDEMCoupled()
{
  memory->destroy(pmode);
  memory->destroy(kc);
  memory->destroy(dampc);
  memory->destroy(dampstyle);
  memory->destroy(sph_num);
  memory->sfree(sph_first);
  memory->destroy(sph_pairs);
  memory->destroy(dem_pairs);
  memory->destroy(dem_ilist);
  memory->destroy(mbuf);
}

void PairSPHDEMCoupled::allocate_coupled()
{
  const int n = atom->ntypes + 1;
  memory->create(pmode, n, n, "pair:mode");
  memory->create(kc, n, n, "pair:kc");
  memory->create(dampc, n, n, "pair:dampc");
  memory->create(dampstyle, n, n, "pair:dampstyle");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      pmode[i][j] = MODE_NONE;
      kc[i][j] = dampc[i][j] = 0.0;
      dampstyle[i][j] = 0;
    }
  msph.assign(n, 0.0);
  virt.assign(n, 0);
  maxrad.assign(n, 0.0);
  ccoeff.assign((size_t) n * n, SPHDEM::ContactCoeff());
  ccrow.resize(n);
  for (int i = 0; i < n; i++) ccrow[i] = ccoeff.data() + (size_t) i * n;
}

/* ----------------------------------------------------------------------
   pair_coeff I J rho0 c0 mu h [gamma g] [virtual] [mass m]   material of types I
   pair_coeff I J h  |  I J sph [h]                           SPH pairs (SPH-type coupling)
   pair_coeff I J dem k [damp A | zeta z]                     DEM-type coupling
------------------------------------------------------------------------- */

void PairSPHDEMCoupled::coeff(int narg, char **arg)
{
  if (narg < 3) error->all(FLERR, "Incorrect args for pair_coeff sph-dem/coupled");
  if (!allocated) {
    allocate();
    allocate_coupled();
  }
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  if (strcmp(arg[2], "dem") == 0) {
    if (narg != 4 && narg != 6)
      error->all(
          FLERR,
          "Incorrect args for pair_coeff sph-dem/coupled: expected 'I J dem k [damp A | zeta z]'");
    const double k = utils::numeric(FLERR, arg[3], false, lmp);
    if (!(k > 0.0))
      error->all(FLERR, 3, "Pair_coeff sph-dem/coupled: contact stiffness k must be > 0, got {}",
                 k);
    int ds = 0;
    double dv = 0.0;
    if (narg == 6) {
      ds = SPHDEM::damping_keyword(arg[4]);
      if (ds < 0) error->all(FLERR, 4, "Unknown pair_coeff sph-dem/coupled keyword {}", arg[4]);
      dv = utils::numeric(FLERR, arg[5], false, lmp);
      if (dv < 0.0)
        error->all(FLERR, 5, "Pair_coeff sph-dem/coupled: {} must be >= 0, got {}", arg[4], dv);
    }
    for (int i = ilo; i <= ihi; i++)
      for (int j = MAX(jlo, i); j <= jhi; j++) {
        pmode[i][j] = MODE_DEM;
        kc[i][j] = k;
        dampstyle[i][j] = ds;
        dampc[i][j] = dv;
        setflag[i][j] = 1;
      }
    return;
  }

  if (strcmp(arg[2], "sph") == 0) {
    if (narg > 4)
      error->all(FLERR, "Incorrect args for pair_coeff sph-dem/coupled: expected 'I J sph [h]'");
    for (int i = ilo; i <= ihi; i++)
      for (int j = MAX(jlo, i); j <= jhi; j++) {
        pmode[i][j] = MODE_SPH;
        if (narg == 4) {
          const double h = utils::numeric(FLERR, arg[3], false, lmp);
          if (!(h > 0.0))
            error->all(FLERR, 3,
                       "Pair_coeff sph-dem/coupled: smoothing length h must be > 0, got {}", h);
          hcoeff[i][j] = h;
        }
        setflag[i][j] = 1;
      }
    return;
  }

  // material lines: strip 'virtual' and 'mass m', hand the rest to sph/quintic/viscous
  std::vector<char *> rest(arg, arg + narg);
  bool is_virtual = false;
  double m = 0.0;
  for (size_t k = 2; k < rest.size();) {
    if (strcmp(rest[k], "virtual") == 0) {
      is_virtual = true;
      rest.erase(rest.begin() + k);
    } else if (strcmp(rest[k], "mass") == 0) {
      if (k + 1 >= rest.size())
        utils::missing_cmd_args(FLERR, "pair_coeff sph-dem/coupled mass", error);
      m = utils::numeric(FLERR, rest[k + 1], false, lmp);
      if (!(m > 0.0))
        error->all(FLERR, "Pair_coeff sph-dem/coupled: SPH mass must be > 0, got {}", m);
      rest.erase(rest.begin() + k, rest.begin() + k + 2);
    } else {
      k++;
    }
  }
  PairSPHQuinticViscous::coeff((int) rest.size(), rest.data());
  for (int i = ilo; i <= ihi; i++) {
    if (m > 0.0) msph[i] = m;
    if (is_virtual) {
      if (ilo != jlo || ihi != jhi)
        error->all(FLERR,
                   "Pair_coeff sph-dem/coupled: 'virtual' is for a type's material line 'I I ...'");
      virt[i] = 1;
    }
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      if (is_virtual) {
        // no SPH pairs among virtual particles (DEM handles them); the pair stays set so
        // that pair_style hybrid accepts the line, and is filtered out of every pass
        pmode[i][j] = MODE_NONE;
      } else {
        pmode[i][j] = MODE_SPH;
      }
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHDEMCoupled::init_style()
{
  // DEM-type pairs, and the dashpot form the contact loop is compiled for (that of every
  // DEM-type pair, else DAMP_MIXED)
  any_dem = false;
  damp_form = -1;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++)
      if (setflag[i][j] && pmode[i][j] == MODE_DEM) {
        any_dem = true;
        if (damp_form < 0)
          damp_form = dampstyle[i][j];
        else if (damp_form != dampstyle[i][j])
          damp_form = SPHDEM::DAMP_MIXED;
      }
  if (damp_form < 0) damp_form = SPHDEM::DEMBondLaw::DAMP_NONE;
  if (any_dem && (!atom->radius_flag || !atom->rmass_flag))
    error->all(FLERR,
               "Pair sph-dem/coupled with DEM-type coupling needs per-atom radius and mass: "
               "use atom_style hybrid sphere sph");
  PairSPHQuinticViscous::init_style();

  // the contact radius of every type (DEM-type pairs' cutoffs)
  PairDEMLatticeBond::max_radius_per_type(lmp, maxrad);
  last_build = -1;
}

double PairSPHDEMCoupled::init_one(int i, int j)
{
  if (setflag[i][j] && pmode[i][j] == MODE_DEM) {
    pmode[j][i] = MODE_DEM;
    kc[j][i] = kc[i][j];
    dampc[j][i] = dampc[i][j];
    dampstyle[j][i] = dampstyle[i][j];
    ccrow[i][j] = ccrow[j][i] = {DEMBondLaw::khalf(kc[i][j]), dampstyle[i][j], dampc[i][j]};
    const int n = atom->ntypes + 1;
    kern[(size_t) i * n + j].cutsq = kern[(size_t) j * n + i].cutsq = 0.0;
    return maxrad[i] + maxrad[j];
  }
  const double cut = PairSPHQuinticViscous::init_one(i, j);
  pmode[i][j] = pmode[j][i] = (virt[i] && virt[j]) ? MODE_NONE : MODE_SPH;
  return cut;
}

/* ----------------------------------------------------------------------
   split the neighbour list by coupling mode, at every reneighboring
------------------------------------------------------------------------- */

void PairSPHDEMCoupled::filter_lists()
{
  const int inum = list->inum;
  const int *ilist = list->ilist;
  int **firstneigh = list->firstneigh;
  const int *numneigh = list->numneigh;
  const int *type = atom->type;
  int total = 0;
  for (int ii = 0; ii < inum; ii++) total += numneigh[ilist[ii]];
  if (total > nsph_alloc) {
    nsph_alloc = ndem_alloc = total;
    memory->destroy(sph_pairs);
    memory->destroy(dem_pairs);
    memory->create(sph_pairs, MAX(1, total), "pair:sph_pairs");
    memory->create(dem_pairs, MAX(1, total), "pair:dem_pairs");
  }
  const int nmaxatom = atom->nmax;
  if (nmaxatom > nilist) {
    nilist = nmaxatom;
    memory->destroy(sph_num);
    memory->sfree(sph_first);
    memory->destroy(dem_ilist);
    memory->create(sph_num, nilist, "pair:sph_num");
    sph_first = (int **) memory->smalloc(sizeof(int *) * nilist, "pair:sph_first");
    memory->create(dem_ilist, nilist, "pair:dem_ilist");
  }
  int ns = 0, nd = 0;
  dem_inum = 0;
  dem_off.resize(inum + 1);
  sph_ilist.clear();
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int *jlist = firstneigh[i];
    sph_first[i] = sph_pairs + ns;
    int cs = 0, cd = 0;
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int mode = pmode[type[i]][type[j]];
      if (mode == MODE_SPH)
        sph_pairs[ns + cs++] = jlist[jj];
      else if (mode == MODE_DEM)
        dem_pairs[nd + cd++] = jlist[jj];
    }
    sph_num[i] = cs;
    ns += cs;
    // the SPH passes visit only atoms with SPH pairs (here rock atoms have none): the threads'
    // equal shares of the list are then equal shares of the work
    if (cs) sph_ilist.push_back(i);
    if (cd) {
      dem_ilist[dem_inum] = i;
      dem_off[dem_inum++] = nd;
    }
    nd += cd;
  }
  dem_off[dem_inum] = nd;

  // motion linear: the solid's own pairs (two virtual particles have no SPH pair)
  sol_ilist.clear();
  if (bnd_mode == BND_ADAMI && bnd_linear) {
    const int *mask = atom->mask;
    const int bbit = bnd_groupbit;
    sol_pairs.clear();
    sol_num.assign(nmaxatom, 0);
    sol_first.assign(nmaxatom, nullptr);
    std::vector<int> start(inum, 0);
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      start[ii] = (int) sol_pairs.size();
      if (!(mask[i] & bbit)) continue;
      const int *jlist = firstneigh[i];
      for (int jj = 0; jj < numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (type[j] == type[i] && (mask[j] & bbit)) sol_pairs.push_back(jlist[jj]);
      }
      sol_num[i] = (int) sol_pairs.size() - start[ii];
      if (sol_num[i]) sol_ilist.push_back(i);
    }
    // pointers once the vector has its final size
    for (int ii = 0; ii < inum; ii++) sol_first[ilist[ii]] = sol_pairs.data() + start[ii];
  }
}

void PairSPHDEMCoupled::select_pairs()
{
  sort_neighbours_if_rebuilt();
  if (neighbor->lastcall != last_build) {
    filter_lists();
    last_build = neighbor->lastcall;
  }
  lv.inum = (int) sph_ilist.size();
  lv.ilist = sph_ilist.data();
  lv.numneigh = sph_num;
  lv.firstneigh = sph_first;
  lv_solid.inum = (int) sol_ilist.size();
  lv_solid.ilist = sol_ilist.data();
  lv_solid.numneigh = sol_num.data();
  lv_solid.firstneigh = sol_first.data();

  // SPH masses: a type's override (virtual DEM particles) or the atom's own mass
  bool any = false;
  for (size_t t = 1; t < msph.size(); t++)
    if (msph[t] > 0.0) any = true;
  if (!any) {
    pmass = atom->rmass;
    return;
  }
  const int nall = atom->nlocal + atom->nghost;
  if (nall > mbuf_n) {
    mbuf_n = atom->nmax;
    memory->destroy(mbuf);
    memory->create(mbuf, mbuf_n, "pair:msph");
  }
  const int *type = atom->type;
  for (int i = 0; i < nall; i++) {
    const double m = msph[type[i]];
    mbuf[i] = m > 0.0 ? m : (atom->rmass ? atom->rmass[i] : atom->mass[type[i]]);
  }
  pmass = mbuf;
}

/* ----------------------------------------------------------------------
   the passes of the SPH style, then the DEM-type contacts over the filtered pair list
------------------------------------------------------------------------- */

void PairSPHDEMCoupled::build_passes()
{
  PairSPHQuinticViscous::build_passes();
  passes.push_back({RANGE_COUNT, ACC_FORCE,
                    [this](int from, int to, const PassTarget &t) {
                      contact_range(from, to, t.f, t.thr);
                    },
                    nullptr,
                    [this]() {
                      return dem_inum;
                    }});
}

/* ----------------------------------------------------------------------
   DEM-type coupling: elastic repulsive contact (eq. 12) and damping (eq. 13) between an SPH
   particle (its atom radius is its contact radius) and a DEM particle, over the filtered list:
   the one contact loop of the package (sphdem_dem_contact.h)
------------------------------------------------------------------------- */

void PairSPHDEMCoupled::contact_range(int iifrom, int iito, double **fa, ThrData *thr)
{
  struct vec3 {
    double x, y, z;
  };
  const SPHDEM::ContactList cl = {dem_ilist, dem_off.data(), dem_pairs};
  const int nlocal = atom->nlocal;
  SPHDEM::contact_pass(evflag, evflag && eflag_either, pair_order(), damp_form, iifrom, iito, cl,
                       (const vec3 *) atom->x[0], (const vec3 *) atom->v[0], (vec3 *) fa[0],
                       atom->radius, atom->rmass, atom->type, nlocal, ccrow.data(), NEIGHMASK,
                       [&](int how, int i, int j, double e, double fx, double fy, double fz,
                           double dx, double dy, double dz) {
                         if (thr)
                           tally_thr(thr, i, j, nlocal, how, e, fx, fy, fz, dx, dy, dz);
                         else if (how == SPHDEM::FULL_OWN)
                           ev_tally_xyz_full(i, e, 0.0, fx, fy, fz, dx, dy, dz);
                         else
                           ev_tally_xyz(i, j, nlocal, how, e, 0.0, fx, fy, fz, dx, dy, dz);
                       });
}

/* ---------------------------------------------------------------------- */

void PairSPHDEMCoupled::write_restart(FILE *fp)
{
  PairSPHQuinticViscous::write_restart(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&msph[i], sizeof(double), 1, fp);
    fwrite(&virt[i], sizeof(int), 1, fp);
    for (int j = i; j <= atom->ntypes; j++) {
      const int n[2] = {pmode[i][j], dampstyle[i][j]};
      const double d[2] = {kc[i][j], dampc[i][j]};
      fwrite(n, sizeof(int), 2, fp);
      fwrite(d, sizeof(double), 2, fp);
    }
  }
}

void PairSPHDEMCoupled::read_restart(FILE *fp)
{
  PairSPHQuinticViscous::read_restart(fp);
  allocate_coupled();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (me == 0) {
      utils::sfread(FLERR, &msph[i], sizeof(double), 1, fp, nullptr, error);
      utils::sfread(FLERR, &virt[i], sizeof(int), 1, fp, nullptr, error);
    }
    MPI_Bcast(&msph[i], 1, MPI_DOUBLE, 0, world);
    MPI_Bcast(&virt[i], 1, MPI_INT, 0, world);
    for (int j = i; j <= atom->ntypes; j++) {
      int n[2];
      double d[2];
      if (me == 0) {
        utils::sfread(FLERR, n, sizeof(int), 2, fp, nullptr, error);
        utils::sfread(FLERR, d, sizeof(double), 2, fp, nullptr, error);
      }
      MPI_Bcast(n, 2, MPI_INT, 0, world);
      MPI_Bcast(d, 2, MPI_DOUBLE, 0, world);
      pmode[i][j] = n[0];
      dampstyle[i][j] = n[1];
      kc[i][j] = d[0];
      dampc[i][j] = d[1];
    }
  }
}
