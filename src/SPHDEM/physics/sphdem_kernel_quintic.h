/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_KERNEL_QUINTIC_H
#define SPHDEM_KERNEL_QUINTIC_H

namespace SPHDEM {

/* ----------------------------------------------------------------------
   Quintic spline kernel (Morris, Fox & Zhu 1997), KAU13 sec. 2.1, MODEL.md sec. 1.

   With R = r/h and support 3h:

     W(r,h) = F * w(R),
     w(R) = (3-R)^5 - 6 (2-R)^5 + 15 (1-R)^5    0 <= R < 1
          = (3-R)^5 - 6 (2-R)^5                 1 <= R < 2
          = (3-R)^5                             2 <= R < 3
          = 0                                   R >= 3

     F = sigma_d / h^d,  sigma_1 = 1/120,  sigma_2 = 7/(478 pi),  sigma_3 = 1/(120 pi)

   Each sigma_d makes the kernel integrate to 1 in d dimensions (checked by quadrature in
   unittest/test_kernel_quintic.cpp). On the innermost interval w and (1/R) dw/dR are written
   as expanded polynomials, so (1/r) dW/dr stays finite at r = 0:

     w(R)            = 66 - 60 R^2 + 30 R^4 - 10 R^5
     (1/R) dw/dR     = -120 + 120 R^2 - 50 R^3

   Units: h in m; W in 1/m^d; (1/r) dW/dr in 1/m^(d+2). The kernel gradient at particle i is
   grad_i W_ij = (x_i - x_j) * (1/r) dW/dr, which points from j to i times a negative number:
   W decreases with distance, so (1/r) dW/dr <= 0 everywhere.
------------------------------------------------------------------------- */

struct QuinticKernel {
  static constexpr double PI = 3.14159265358979323846;
  static constexpr double SUPPORT = 3.0;    // cutoff radius in units of h

  // dimensionless normalisation sigma_d (d = 1, 2, 3); 0 for an unsupported d
  static constexpr double sigma(int dim)
  {
    return dim == 1 ? 1.0 / 120.0
                    : (dim == 2 ? 7.0 / (478.0 * PI) : (dim == 3 ? 1.0 / (120.0 * PI) : 0.0));
  }

  // shape function w(R), without normalisation
  static inline double w(double R)
  {
    if (R >= 3.0) return 0.0;
    const double t3 = 3.0 - R;
    const double t3sq = t3 * t3;
    if (R >= 2.0) return t3sq * t3sq * t3;
    const double t2 = 2.0 - R;
    const double t2sq = t2 * t2;
    if (R >= 1.0) return t3sq * t3sq * t3 - 6.0 * t2sq * t2sq * t2;
    const double Rsq = R * R;
    return 66.0 + Rsq * (-60.0 + Rsq * (30.0 - 10.0 * R));
  }

  // (1/R) dw/dR, without normalisation; finite at R = 0 (value -120)
  static inline double dw_over_R(double R)
  {
    if (R >= 3.0) return 0.0;
    const double t3 = 3.0 - R;
    const double t3sq = t3 * t3;
    if (R >= 2.0) return -5.0 * t3sq * t3sq / R;
    const double t2 = 2.0 - R;
    const double t2sq = t2 * t2;
    if (R >= 1.0) return -5.0 * (t3sq * t3sq - 6.0 * t2sq * t2sq) / R;
    return -120.0 + R * R * (120.0 - 50.0 * R);
  }

  /* Per-(type pair) constants, so that the inner loop does no division or power:
       W(r)           = wfac * w(r * hinv)
       (1/r) dW/dr    = gfac * dw_over_R(r * hinv)        */
  double h, hinv, cut, cutsq, wfac, gfac;

  QuinticKernel() : h(0.0), hinv(0.0), cut(0.0), cutsq(0.0), wfac(0.0), gfac(0.0) {}
  QuinticKernel(double h_, int dim) { set(h_, dim); }

  void set(double h_, int dim)
  {
    h = h_;
    hinv = 1.0 / h;
    cut = SUPPORT * h;
    cutsq = cut * cut;
    double hd = 1.0;
    for (int k = 0; k < dim; ++k) hd *= hinv;
    wfac = sigma(dim) * hd;
    gfac = wfac * hinv * hinv;
  }

  inline double W(double r) const { return wfac * w(r * hinv); }
  inline double dW_over_r(double r) const { return gfac * dw_over_R(r * hinv); }
  // scale the kernel gradient by s (the gradient correction below); W is unchanged
  void scale_gradient(double s) { gfac *= s; }
};

/* ----------------------------------------------------------------------
   Gradient correction, mean form (SPHDEM extension; pair_style keyword gradient_correction,
   not in KAU13 or MODEL.md).
   Every SPH sum of the package differentiates through grad_i W_ij = x_ij (1/r) dW/dr. On a
   particle arrangement the first moment of that gradient,
     M_i = sum_j V_j x_ji (x) x_ji (-(1/r) dW/dr)(r_ij),    x_ji = x_j - x_i, V_j = m_j / rho_j,
   is the factor by which the discrete gradient of a linear field (and the Morris Laplacian of a
   quadratic one) differs from the exact one: grad f ~ M . grad f, lap f ~ M : grad grad f. The
   integral is the identity, but the lattice sum is not, and the difference does not vanish as
   the resolution rises at a fixed h / dx: tr M / d - 1 = +7.954e-4 on a square lattice and
   -4.13e-4 on a hexagonal one at h = dx (2D quintic), -2.1% on average for a square lattice
   disordered by +-0.25 dx. That is a viscosity error of the same size that no resolution
   removes (issue 21: the Poiseuille error floor near 2.5e-4).
   The mean form scales the kernel gradient of type pair (a, b) by
     c_ab = (c_a + c_b) / 2,   c_a = d N_a / sum_{i of type a} T_i,   T_i = tr M_i      (A)
   over the N_a particles of type a in the chosen group, measured once on the arrangement at
   the start of the first run (c_b = c_a where type b has no particle in the group, 1 where
   neither has). One factor per pair keeps every pair force antisymmetric, so momentum stays
   conserved; the sums then reproduce a linear gradient exactly on a uniform lattice, and on
   average on a disordered one. The per-particle form M_i^-1 (Bonet & Lok 1999) corrects each
   particle but breaks the antisymmetry; it is not this.
   Units: T_i is dimensionless; the term of one pair is V_j r^2 (-(1/r) dW/dr).
------------------------------------------------------------------------- */
struct GradientMoment {
  // the pair's term of T_i, without V_j: r^2 (-(1/r) dW/dr), with rsq = r^2
  static inline double term(double rsq, double dW_over_r) { return -rsq * dW_over_r; }
  // c_a of eq. (A) from the count n and the sum of T_i (0: no particle, not measured)
  static double type_scale(int dim, double n, double tsum)
  {
    return (n > 0.0 && tsum > 0.0) ? dim * n / tsum : 0.0;
  }
  // c_ab of eq. (A): the mean of the measured type scales (0: not measured)
  static double pair_scale(double ca, double cb)
  {
    if (ca > 0.0 && cb > 0.0) return 0.5 * (ca + cb);
    if (ca > 0.0) return ca;
    if (cb > 0.0) return cb;
    return 1.0;
  }
};

}    // namespace SPHDEM

#endif
