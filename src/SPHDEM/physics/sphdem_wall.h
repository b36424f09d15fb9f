/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_WALL_H
#define SPHDEM_WALL_H

namespace SPHDEM {

/* ----------------------------------------------------------------------
   Rigid planar wall (KAU13 eq. 18, MODEL.md sec. 2). A wall at position P with unit normal n
   pointing into the domain; a particle at distance d = (x - P) . n with radius r overlaps it by
   delta = r - d > 0 and feels F = k_w delta n (N, or N/m in 2D); the wall takes -F.
   The wall's load is L = sum k_w delta >= 0: the compressive force of the particles on it.

   Displacement control: the wall moves at v(t) = v min(1, t/t_ramp) along its axis (m/s).
   Force control (a first-order servo): the wall moves outward when the load exceeds the
   target,
       dP/dt = -g (L - L_target) (n . axis),   |dP/dt| <= vmax,
   with gain g (m/(N s), or m^2/(N s) in 2D). The discrete servo is stable without overshoot
   when g dt K <= 1, K the combined stiffness of the packing and the wall seen by the wall
   (at most k_w times the number of touching particles); fix wall/dem documents the choice.
------------------------------------------------------------------------- */

struct PlaneWall {
  static inline double overlap(double d, double radius) { return radius - d; }
  static inline double force(double kw, double delta) { return kw * delta; }
  static inline double energy(double kw, double delta) { return 0.5 * kw * delta * delta; }

  static inline double ramp_velocity(double v, double t, double tramp)
  {
    return (tramp > 0.0 && t < tramp) ? v * t / tramp : v;
  }

  // outward speed of a force-controlled wall along its normal (clamped to vmax)
  static inline double servo_speed(double gain, double load, double target, double vmax)
  {
    double s = gain * (load - target);
    if (vmax > 0.0) {
      if (s > vmax) s = vmax;
      if (s < -vmax) s = -vmax;
    }
    return s;
  }
};

}    // namespace SPHDEM

#endif
