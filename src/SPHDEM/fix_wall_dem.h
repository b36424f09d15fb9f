/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/dem,FixWallDEM);
// clang-format on
#else

#ifndef LMP_FIX_WALL_DEM_H
#define LMP_FIX_WALL_DEM_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixWallDEM : public Fix {
 public:
  FixWallDEM(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  bool is_reproducible() const { return reproducible != 0; }

 protected:
  enum { FIXED, VELOCITY, FORCE };
  struct Wall {
    std::string name;    // xlo ... zhi
    int dim, sign;       // axis; +1 for a lo wall (normal along +axis), -1 for hi
    double pos;
    double pos_force;    // position at the last force evaluation (pos moves at end_of_step)
    int mode;
    double vel, ramp;             // VELOCITY
    double target, gain, vmax;    // FORCE
    std::string target_var;
    int ivar;
    double load;    // compressive force of the particles on the wall
  };
  std::vector<Wall> walls;
  double kw;
  double elapsed;    // time since the fix was defined (s), for the ramps
  double energy;
  int reproducible;    // loads summed over ranks independently of the decomposition

  void compute_loads_and_forces(bool last_positions);
};

}    // namespace LAMMPS_NS

#endif
#endif
