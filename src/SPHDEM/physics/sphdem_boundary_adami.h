/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_BOUNDARY_ADAMI_H
#define SPHDEM_BOUNDARY_ADAMI_H

#include "sphdem_eos_tait.h"

#include <cmath>

namespace SPHDEM {

/* ----------------------------------------------------------------------
   Extrapolated boundary particles (Adami, Hu & Adams 2012, J. Comput. Phys. 231, 7057;
   MODEL.md sec. 1, "at least one accurate boundary treatment"). A boundary (wall) particle w
   takes part in every SPH sum with a velocity and a pressure extrapolated from the fluid
   particles f around it, Shepard-weighted with the kernel:

     v~_w = sum_f v_f W_wf / sum_f W_wf
     v_w  = 2 v_wall - v~_w                                    (no-slip, eq. 22-23)
     p_w  = (sum_f p_f W_wf + g . sum_f rho_f r_wf W_wf) / sum_f W_wf        (eq. 27)
     rho_w from p_w by inverting the equation of state

   r_wf = x_w - x_f; g is the body acceleration of the fluid (m/s^2; a wall at rest, so the
   wall acceleration a_w of eq. 27 is 0); v_wall is the wall particle's own (prescribed)
   velocity. With no fluid neighbour the particle keeps v_wall and rho0. The accumulated
   sums are: s[0] = sum W, s[1..3] = sum v_f W, s[4] = sum (p_f + rho_f g . r_wf) W.
   Units: W in 1/m^d, v in m/s, p in Pa.
------------------------------------------------------------------------- */

struct AdamiBoundary {
  static constexpr int NSUM = 5;

  static inline void add_fluid(double *s, double W, const double *vf, double pf, double rhof,
                               double g_dot_r)
  {
    s[0] += W;
    s[1] += W * vf[0];
    s[2] += W * vf[1];
    s[3] += W * vf[2];
    s[4] += W * (pf + rhof * g_dot_r);
  }

  // extrapolated velocity and density of the wall particle; returns its pressure
  static inline double finish(const double *s, const double *vwall, const TaitEOS &eos, double *vw,
                              double &rhow)
  {
    if (!(s[0] > 0.0)) {
      vw[0] = vwall[0];
      vw[1] = vwall[1];
      vw[2] = vwall[2];
      rhow = eos.rho0;
      return 0.0;
    }
    const double inv = 1.0 / s[0];
    vw[0] = 2.0 * vwall[0] - s[1] * inv;
    vw[1] = 2.0 * vwall[1] - s[2] * inv;
    vw[2] = 2.0 * vwall[2] - s[3] * inv;
    const double pw = s[4] * inv;
    rhow = eos.density(pw);
    return pw;
  }
};

}    // namespace SPHDEM

#endif
