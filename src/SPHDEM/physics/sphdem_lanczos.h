/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure numerics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_LANCZOS_H
#define SPHDEM_LANCZOS_H

#include <algorithm>
#include <cmath>
#include <cstdint>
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
  double beta_next = 0.0;             // beta_{k-1}, that a further step would have used

  // the residual |A y - theta y| of the Ritz pair (theta, y = Q s) of T's eigenvector s:
  // beta_{k-1} |s_{k-1}|; A has an eigenvalue within it of theta
  double residual(const std::vector<double> &s) const
  {
    return s.empty() ? 0.0 : beta_next * std::fabs(s.back());
  }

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
  // the unit eigenvector of T_k for its eigenvalue theta, by inverse iteration (theta shifted
  // by 1e-10 of the Gershgorin width so that T - theta stays invertible)
  std::vector<double> vector_of(double theta) const
  {
    const int n = (int) alpha.size();
    std::vector<double> s(n, 1.0);
    if (n == 0) return s;
    double width = 0.0;
    for (int i = 0; i < n; i++)
      width = std::max(width,
                       std::fabs(alpha[i]) + (i > 0 ? std::fabs(beta[i - 1]) : 0.0) +
                           (i < n - 1 ? std::fabs(beta[i]) : 0.0));
    const double shift = theta + 1.0e-10 * (width > 0.0 ? width : 1.0);
    std::vector<double> c(n), d(n);
    for (int it = 0; it < 3; it++) {
      // solve (T - shift) y = s by the Thomas algorithm (no pivoting: T - shift is
      // near-singular only in the direction sought, which is what the iteration amplifies)
      for (int i = 0; i < n; i++) {
        const double b = alpha[i] - shift - (i > 0 ? beta[i - 1] * c[i - 1] : 0.0);
        const double bb = (b == 0.0) ? 1.0e-300 : b;
        c[i] = (i < n - 1) ? beta[i] / bb : 0.0;
        d[i] = (s[i] - (i > 0 ? beta[i - 1] * d[i - 1] : 0.0)) / bb;
      }
      for (int i = n - 1; i >= 0; i--) s[i] = d[i] - (i < n - 1 ? c[i] * s[i + 1] : 0.0);
      double norm = 0.0;
      for (double e : s) norm += e * e;
      norm = std::sqrt(norm);
      if (!(norm > 0.0)) break;
      for (double &e : s) e /= norm;
    }
    return s;
  }
};

/* ----------------------------------------------------------------------
   The Lanczos recurrence above on an operator A of n local components (the caller's share of
   a distributed vector), self-adjoint in the inner product dot (which sums over the ranks):
   apply(q, z) sets z = A q, dot(a, b) = <a, b>. q holds the start vector on entry, unit in dot,
   and is overwritten. At most steps steps; it stops early on an invariant subspace (T is
   then exact). Returns T; with ritz non-null, a second pass of the same recurrence (the same
   operations, so the same q_j) forms there the Ritz vector of T's largest eigenvalue,
   sum_j s_j q_j (unit in dot as far as the q_j stay orthonormal), at the cost of as many more
   applications of A.
------------------------------------------------------------------------- */

template <class Apply, class Dot>
LanczosTridiagonal lanczos(int n, int steps, std::vector<double> &q, Apply apply, Dot dot,
                           std::vector<double> *ritz = nullptr)
{
  LanczosTridiagonal T;
  const std::vector<double> start = q;
  std::vector<double> s;
  for (int pass = 0; pass < (ritz ? 2 : 1); pass++) {
    if (pass == 1) {
      s = T.vector_of(T.largest());
      ritz->assign(n, 0.0);
      q = start;
    }
    std::vector<double> qprev(n, 0.0), z(n);
    double beta = 0.0;
    for (int j = 0; j < steps; j++) {
      if (pass == 1) {
        if (j >= (int) s.size()) break;
        for (int k = 0; k < n; k++) (*ritz)[k] += s[j] * q[k];
        if (j + 1 == (int) s.size()) break;
      }
      apply(q, z);
      const double alpha = dot(q, z);
      for (int k = 0; k < n; k++) z[k] -= alpha * q[k] + beta * qprev[k];
      if (pass == 0) T.alpha.push_back(alpha);
      beta = std::sqrt(dot(z, z));
      if (pass == 0) T.beta_next = beta;
      if (!(beta > 1.0e-12 * std::fabs(alpha))) break;    // an invariant subspace: T is exact
      if (pass == 0 && j + 1 < steps) T.beta.push_back(beta);
      for (int k = 0; k < n; k++) {
        qprev[k] = q[k];
        q[k] = z[k] / beta;
      }
    }
  }
  return T;
}

// a start vector component in [-1, 1) from an atom ID and a component index (splitmix64), the
// same on any number of ranks
inline double hash_unit(long long tag, int component)
{
  uint64_t h = (uint64_t) tag * 4 + (uint64_t) component + 0x9E3779B97F4A7C15ULL;
  h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ULL;
  h = (h ^ (h >> 27)) * 0x94D049BB133111EBULL;
  h ^= h >> 31;
  return 2.0 * (double) (h >> 11) * 0x1.0p-53 - 1.0;
}

}    // namespace SPHDEM

#endif
