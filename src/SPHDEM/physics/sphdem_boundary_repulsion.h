/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_BOUNDARY_REPULSION_H
#define SPHDEM_BOUNDARY_REPULSION_H

namespace SPHDEM {

/* ----------------------------------------------------------------------
   Repulsive force of virtual boundary particles on approaching fluid particles
   (KAU13 sec. 2.1.7; Monaghan 1994 in the form of Liu & Liu 2003; MODEL.md sec. 1):

     a_f = D [ (r0/r)^12 - (r0/r)^4 ] x_fb / r^2      for r < r0, else 0

   x_fb = x_f - x_b (points from the boundary particle to the fluid particle), so a_f pushes
   the fluid particle away. D (m^2/s^2) is of order c0^2, r0 (m) about the particle spacing.
   a_f is an acceleration: the force on the fluid particle is m_f a_f and the boundary particle
   takes -m_f a_f, so momentum is conserved. Returned: the factor F/(m_f) / |x_fb| ... written
   as  coef = D [(r0/r)^12 - (r0/r)^4] / r^2,  a_f = coef * x_fb.
------------------------------------------------------------------------- */

struct BoundaryRepulsion {
  double D, r0, r0sq;

  BoundaryRepulsion() : D(0.0), r0(0.0), r0sq(0.0) {}
  void set(double D_, double r0_)
  {
    D = D_;
    r0 = r0_;
    r0sq = r0_ * r0_;
  }

  // coef(r^2) for r^2 < r0^2 (the caller tests the cutoff)
  inline double coef(double rsq) const
  {
    const double q2 = r0sq / rsq;    // (r0/r)^2
    const double q4 = q2 * q2;
    const double q12 = q4 * q4 * q4;
    return D * (q12 - q4) / rsq;
  }
};

}    // namespace SPHDEM

#endif
