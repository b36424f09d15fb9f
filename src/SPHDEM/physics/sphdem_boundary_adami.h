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

/* ----------------------------------------------------------------------
   Moving solids, the SPHDEM extension (pair_style keyword "boundary adami G motion linear").
   Adami's mirror 2 v_wall - v~_w takes the wall velocity at the wall particle itself. For a
   solid whose velocity varies in space (a rotating clast, a stretching plate) the fluid that
   moves with the solid then sees a shear: in rigid rotation v~_w = v_w + omega x rbar, and the
   mirror gives v_w - omega x rbar instead of v_w. Here the mirror takes the solid's own linear
   velocity field, evaluated half way to the fluid's kernel centre (where the mirror puts the
   interface):

     v_wall = v_w + 1/2 L rbar,   rbar = sum_f (x_f - x_w) W_wf / sum_f W_wf
     L = (sum_s W_ws dv_ws (x) d_ws) (sum_s W_ws d_ws (x) d_ws + eps tr I)^-1   (least squares)

   over the solid neighbours s of the same type (d_ws = x_s - x_w, dv_ws = v_s - v_w; eps =
   1e-9, so that a single row of particles gets no gradient across itself). For a solid in rigid
   motion the virtual particle then moves with the solid: v_w(virtual) = v_solid(x_w) when the
   fluid moves with it too. L is in 1/s (L_ab = dv_a/dx_b), rbar in m.
   Sums: s[5..7] = sum_f (x_f - x_w) W after the NSUM of AdamiBoundary; the solid's NSOLID = 15
   sums are s[0..5] = sum W d d (xx, yy, zz, xy, xz, yz), s[6..14] = sum W dv_a d_b (row-major).
------------------------------------------------------------------------- */

struct AdamiMovingSolid {
  static constexpr int NSUM = AdamiBoundary::NSUM + 3;
  static constexpr int NSOLID = 15;

  static inline void add_moment(double *s, double W, const double *r_fw)
  {
    s[5] += W * r_fw[0];
    s[6] += W * r_fw[1];
    s[7] += W * r_fw[2];
  }

  static inline void add_solid(double *s, double W, const double *d, const double *dv)
  {
    s[0] += W * d[0] * d[0];
    s[1] += W * d[1] * d[1];
    s[2] += W * d[2] * d[2];
    s[3] += W * d[0] * d[1];
    s[4] += W * d[0] * d[2];
    s[5] += W * d[1] * d[2];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) s[6 + 3 * a + b] += W * dv[a] * d[b];
  }

  // the wall velocity that the mirror uses: v_w + 1/2 L rbar (v_w where there is no fluid)
  static inline void wall_velocity(const double *s, const double *sol, const double *vw,
                                   double *vwall)
  {
    vwall[0] = vw[0];
    vwall[1] = vw[1];
    vwall[2] = vw[2];
    if (!(s[0] > 0.0)) return;
    const double tr = sol[0] + sol[1] + sol[2];
    if (!(tr > 0.0)) return;
    const double e = 1e-9 * tr;
    const double a = sol[0] + e, b = sol[1] + e, c = sol[2] + e;
    const double d = sol[3], f = sol[4], g = sol[5];    // xy, xz, yz
    // inverse of the symmetric [[a d f] [d b g] [f g c]] by cofactors
    const double c00 = b * c - g * g, c01 = f * g - d * c, c02 = d * g - b * f;
    const double c11 = a * c - f * f, c12 = d * f - a * g, c22 = a * b - d * d;
    const double det = a * c00 + d * c01 + f * c02;
    if (!(det > 0.0)) return;
    const double inv = 1.0 / det;
    const double Ai[3][3] = {{c00 * inv, c01 * inv, c02 * inv},
                             {c01 * inv, c11 * inv, c12 * inv},
                             {c02 * inv, c12 * inv, c22 * inv}};
    const double rs = 1.0 / s[0];
    const double rbar[3] = {s[5] * rs, s[6] * rs, s[7] * rs};
    // u = Ai rbar, then L rbar = B u with B = sol[6..14]
    double u[3];
    for (int k = 0; k < 3; k++) u[k] = Ai[k][0] * rbar[0] + Ai[k][1] * rbar[1] + Ai[k][2] * rbar[2];
    for (int k = 0; k < 3; k++)
      vwall[k] += 0.5 * (sol[6 + 3 * k] * u[0] + sol[7 + 3 * k] * u[1] + sol[8 + 3 * k] * u[2]);
  }
};

}    // namespace SPHDEM

#endif
