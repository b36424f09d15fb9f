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
};

}    // namespace SPHDEM

#endif
