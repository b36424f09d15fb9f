/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure numerics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_LANCZOS_H
#define SPHDEM_LANCZOS_H

#include <algorithm>
#include <cmath>
#include <vector>

namespace SPHDEM {

/* ----------------------------------------------------------------------
   The largest eigenvalue of a self-adjoint operator A from k Lanczos steps (issue 21: the
   largest decay rate of the viscous operator, doc/Howto_stability.rst sec. 6). The caller
   applies A and forms the inner products (over its MPI ranks); this keeps the tridiagonal
   matrix T_k of the recurrence

     z = A q_j - alpha_j q_j - beta_{j-1} q_{j-1},  alpha_j = <q_j, A q_j>,  beta_j = |z|,
     q_{j+1} = z / beta_j,

   whose largest eigenvalue (the largest Ritz value) rises towards that of A from below, so a
   limit 1/lambda taken from it errs high by the convergence error. On the SPH viscous operator
   60 steps bring it within 1e-4 of it on 12 x 12 and 24 x 24 lattices, and within 2e-4 of 200
   steps on examples/boudinage (examples/stability/README.md). No reorthogonalisation: lost
   orthogonality only repeats converged Ritz values.
------------------------------------------------------------------------- */

struct LanczosTridiagonal {
  std::vector<double> alpha, beta;    // diagonal, and the off-diagonal beta_0 .. beta_{k-2}

  // the largest eigenvalue of T_k, by bisection on its Sturm sequence within the Gershgorin
  // interval (to 1e-14 of its width)
  double largest() const
  {
    const int n = (int) alpha.size();
    if (n == 0) return 0.0;
    double lo = alpha[0], hi = alpha[0];
    for (int i = 0; i < n; i++) {
      const double r =
          (i > 0 ? std::fabs(beta[i - 1]) : 0.0) + (i < n - 1 ? std::fabs(beta[i]) : 0.0);
      lo = std::min(lo, alpha[i] - r);
      hi = std::max(hi, alpha[i] + r);
    }
    const double width = hi - lo;
    if (!(width > 0.0)) return hi;
    for (int it = 0; it < 200 && hi - lo > 1.0e-14 * width; it++) {
      const double x = 0.5 * (lo + hi);
      if (count_above(x) > 0)
        lo = x;
      else
        hi = x;
    }
    return hi;
  }
  // the number of eigenvalues of T_k above x (Sturm sequence of T_k - x)
  int count_above(double x) const
  {
    const int n = (int) alpha.size();
    int below = 0;
    double d = 1.0;
    for (int i = 0; i < n; i++) {
      const double b2 = i > 0 ? beta[i - 1] * beta[i - 1] : 0.0;
      d = alpha[i] - x - (i > 0 ? b2 / d : 0.0);
      if (d == 0.0) d = -1.0e-300;
      if (d < 0.0) below++;
    }
    return n - below;
  }
};

}    // namespace SPHDEM

#endif
