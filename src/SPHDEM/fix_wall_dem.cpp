/* ----------------------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)

   fix wall/dem: rigid planar walls with elastic contact (KAU13 eq. 18), displacement- or
   force-controlled. The laws are in physics/sphdem_wall.h.
------------------------------------------------------------------------- */

#include "fix_wall_dem.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "update.h"
#include "variable.h"

#include "physics/sphdem_wall.h"
#include "sphdem_repro_sum.h"

#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using SPHDEM::PlaneWall;

/* ----------------------------------------------------------------------
   fix ID group wall/dem k_w  side pos [velocity v] [ramp t] [force F] [gain g] [vmax v] ...
   side = xlo xhi ylo yhi zlo zhi; F = number or v_name (compressive load, >= 0)
------------------------------------------------------------------------- */

FixWallDEM::FixWallDEM(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), kw(0.0), elapsed(0.0), energy(0.0), reproducible(0)
{
  if (narg < 6)
    utils::missing_cmd_args(FLERR, "fix wall/dem: need k_w and at least one 'side position'",
                            error);
  kw = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(kw > 0.0)) error->all(FLERR, 3, "Fix wall/dem stiffness k_w must be > 0, got {}", kw);

  static const char *sides[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
  auto side_index = [](const char *s) {
    for (int k = 0; k < 6; k++)
      if (strcmp(s, sides[k]) == 0) return k;
    return -1;
  };

  int iarg = 4;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "reproducible") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wall/dem reproducible", error);
      reproducible = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
      continue;
    }
    const int s = side_index(arg[iarg]);
    if (s < 0)
      error->all(FLERR, iarg, "Fix wall/dem: expected a wall side (xlo ... zhi), got {}",
                 arg[iarg]);
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, std::string("fix wall/dem ") + arg[iarg], error);
    Wall w;
    w.name = sides[s];
    w.dim = s / 2;
    w.sign = (s % 2 == 0) ? 1 : -1;
    w.pos = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    w.pos_force = w.pos;
    w.mode = FIXED;
    w.vel = w.ramp = w.target = w.gain = w.vmax = w.load = 0.0;
    w.ivar = -1;
    for (const auto &o : walls)
      if (o.name == w.name) error->all(FLERR, iarg, "Fix wall/dem: wall {} given twice", w.name);
    iarg += 2;
    bool has_gain = false;
    while (iarg < narg && side_index(arg[iarg]) < 0) {
      if (iarg + 2 > narg)
        utils::missing_cmd_args(FLERR, std::string("fix wall/dem ") + arg[iarg], error);
      if (strcmp(arg[iarg], "reproducible") == 0) {
        reproducible = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      } else if (strcmp(arg[iarg], "velocity") == 0) {
        if (w.mode == FORCE)
          error->all(FLERR, iarg, "Fix wall/dem: wall {} cannot have both velocity and force",
                     w.name);
        w.mode = VELOCITY;
        w.vel = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      } else if (strcmp(arg[iarg], "ramp") == 0) {
        w.ramp = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (w.ramp < 0.0)
          error->all(FLERR, iarg + 1, "Fix wall/dem ramp time must be >= 0, got {}", w.ramp);
      } else if (strcmp(arg[iarg], "force") == 0) {
        if (w.mode == VELOCITY)
          error->all(FLERR, iarg, "Fix wall/dem: wall {} cannot have both velocity and force",
                     w.name);
        w.mode = FORCE;
        if (utils::strmatch(arg[iarg + 1], "^v_")) {
          w.target_var = arg[iarg + 1] + 2;
        } else {
          w.target = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
          if (w.target < 0.0)
            error->all(FLERR, iarg + 1,
                       "Fix wall/dem force target is a compressive load, must be >= 0, got {}",
                       w.target);
        }
      } else if (strcmp(arg[iarg], "gain") == 0) {
        w.gain = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (!(w.gain > 0.0))
          error->all(FLERR, iarg + 1, "Fix wall/dem gain must be > 0, got {}", w.gain);
        has_gain = true;
      } else if (strcmp(arg[iarg], "vmax") == 0) {
        w.vmax = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        if (w.vmax < 0.0)
          error->all(FLERR, iarg + 1, "Fix wall/dem vmax must be >= 0, got {}", w.vmax);
      } else {
        error->all(FLERR, iarg, "Unknown fix wall/dem keyword {}", arg[iarg]);
      }
      iarg += 2;
    }
    if (w.mode == FORCE && !has_gain)
      error->all(FLERR,
                 "Fix wall/dem: force-controlled wall {} needs a gain (m/(N s)); see the doc page",
                 w.name);
    if (w.mode != FORCE && has_gain)
      error->all(FLERR, "Fix wall/dem: gain is only for a force-controlled wall ({})", w.name);
    walls.push_back(w);
  }

  for (const auto &w : walls) {
    if (w.dim == 2 && domain->dimension == 2)
      error->all(FLERR, "Fix wall/dem: wall {} in a 2D simulation", w.name);
    if (domain->periodicity[w.dim])
      error->all(FLERR, "Fix wall/dem: wall {} is on a periodic dimension", w.name);
  }
  if (!atom->radius_flag)
    error->all(FLERR,
               "Fix wall/dem needs per-atom radii: use atom_style sphere or hybrid sphere sph");

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2 * (int) walls.size();
  global_freq = 1;
  extscalar = 1;
  extvector = 0;
  energy_global_flag = 1;
  restart_global = 1;
  dynamic_group_allow = 1;
}

int FixWallDEM::setmask()
{
  return POST_FORCE | END_OF_STEP;
}

void FixWallDEM::init()
{
  for (auto &w : walls) {
    if (w.target_var.empty()) continue;
    w.ivar = input->variable->find(w.target_var.c_str());
    if (w.ivar < 0)
      error->all(FLERR, "Fix wall/dem: variable {} for wall {} does not exist", w.target_var,
                 w.name);
    if (!input->variable->equalstyle(w.ivar))
      error->all(FLERR, "Fix wall/dem: variable {} for wall {} is not equal-style", w.target_var,
                 w.name);
  }
}

// the forces of setup are those of the last step (a run continued, or read from a restart, goes
// on as the unbroken run): the walls stand where they stood at the last force evaluation, not
// where end_of_step() moved them for the next step
void FixWallDEM::setup(int /*vflag*/)
{
  compute_loads_and_forces(true);
}

/* ---------------------------------------------------------------------- */

void FixWallDEM::compute_loads_and_forces(bool last_positions)
{
  double **x = atom->x;
  double **f = atom->f;
  double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int nw = (int) walls.size();
  std::vector<double> local(nw + 1, 0.0), global(nw + 1, 0.0);
  for (int k = 0; k < nw; k++) {
    Wall &w = walls[k];
    if (!last_positions) w.pos_force = w.pos;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double d = (x[i][w.dim] - w.pos_force) * w.sign;
      const double delta = PlaneWall::overlap(d, radius[i]);
      if (delta <= 0.0) continue;
      const double fn = PlaneWall::force(kw, delta);
      f[i][w.dim] += w.sign * fn;
      if (reproducible) {
        // the largest term, for the folds of the reproducible sum below
        local[k] = MAX(local[k], fn);
        local[nw] = MAX(local[nw], PlaneWall::energy(kw, delta));
      } else {
        local[k] += fn;
        local[nw] += PlaneWall::energy(kw, delta);
      }
    }
  }
  if (!reproducible) {
    MPI_Allreduce(local.data(), global.data(), nw + 1, MPI_DOUBLE, MPI_SUM, world);
    for (int k = 0; k < nw; k++) walls[k].load = global[k];
    energy = global[nw];
    return;
  }
  // reproducible yes: the loads and the energy summed independently of the decomposition
  // (sphdem_repro_sum.h): the bounds first, then the terms again into two exact folds each
  MPI_Allreduce(local.data(), global.data(), nw + 1, MPI_DOUBLE, MPI_MAX, world);
  std::vector<SPHDEM::ReproSum> rs(nw + 1);
  for (int k = 0; k <= nw; k++) rs[k].setup(global[k], (double) atom->natoms);
  std::vector<double> folds(2 * (nw + 1), 0.0), all(2 * (nw + 1), 0.0);
  for (int k = 0; k < nw; k++) {
    const Wall &w = walls[k];
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      const double delta = PlaneWall::overlap((x[i][w.dim] - w.pos_force) * w.sign, radius[i]);
      if (delta <= 0.0) continue;
      rs[k].add(PlaneWall::force(kw, delta), &folds[2 * k]);
      rs[nw].add(PlaneWall::energy(kw, delta), &folds[2 * nw]);
    }
  }
  MPI_Allreduce(folds.data(), all.data(), 2 * (nw + 1), MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < nw; k++) walls[k].load = SPHDEM::ReproSum::total(&all[2 * k]);
  energy = SPHDEM::ReproSum::total(&all[2 * nw]);
}

void FixWallDEM::post_force(int /*vflag*/)
{
  compute_loads_and_forces(false);
}

// move the walls for the next step, from this step's loads
void FixWallDEM::end_of_step()
{
  const double dt = update->dt;
  for (auto &w : walls) {
    if (w.mode == VELOCITY) {
      w.pos += dt * PlaneWall::ramp_velocity(w.vel, elapsed + dt, w.ramp);
    } else if (w.mode == FORCE) {
      const double target = (w.ivar >= 0) ? input->variable->compute_equal(w.ivar) : w.target;
      // outward is against the wall's normal
      w.pos -= w.sign * dt * PlaneWall::servo_speed(w.gain, w.load, target, w.vmax);
    }
  }
  elapsed += dt;
}

double FixWallDEM::compute_scalar()
{
  return energy;
}

// 2k-1: position of wall k (1-based), 2k: its load
double FixWallDEM::compute_vector(int n)
{
  const Wall &w = walls[n / 2];
  return (n % 2 == 0) ? w.pos : w.load;
}

void FixWallDEM::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  // a negative wall count marks the format with the positions of the last force evaluation
  std::vector<double> list;
  list.push_back(elapsed);
  list.push_back(-(double) walls.size());
  for (const auto &w : walls) list.push_back(w.pos);
  for (const auto &w : walls) list.push_back(w.pos_force);
  const int size = (int) (list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

void FixWallDEM::restart(char *buf)
{
  auto *list = (double *) buf;
  elapsed = list[0];
  const bool with_force_pos = list[1] < 0.0;    // older files hold pos only
  const int n = std::abs(static_cast<int>(list[1]));
  if (n != (int) walls.size())
    error->all(FLERR, "Fix wall/dem: restart file has {} walls, this fix has {}", n, walls.size());
  for (int k = 0; k < n; k++) {
    walls[k].pos = list[2 + k];
    walls[k].pos_force = with_force_pos ? list[2 + n + k] : walls[k].pos;
  }
}
