/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)

   A sum over ranks that does not depend on how the terms are split among them (issue 17:
   "reproducible yes" of fix wall/dem, whose servo reads the sum of the particles' loads).
   No LAMMPS includes.

   Floating-point addition is not associative, so a sum of per-rank partial sums depends on the
   decomposition. Pre-rounding (Demmel & Nguyen's reproducible summation, two folds): with B the
   largest |term| and N a bound on their number, every partial sum is at most N B <= 2^e. Each
   term v is split exactly into h1 + h2 + r with h1 a multiple of q1 = 2^(e-52), h2 a multiple of
   q2 = 2^(e2-52), e2 = e - 53 + ceil(log2 N), and |r| <= q2/2. Sums of multiples of q_k that
   stay below 2^(e_k+1) are exact in double precision, in any order and over any reduction tree;
   so are the sums of the h1 and of the h2, and the result h1sum + h2sum (one rounding) is the
   same on any number of ranks. It differs from the exact sum by at most N q2/2 < N^3 2^-103 B:
   below a double's own precision (2^-53 N B) for any N < 2^25.
------------------------------------------------------------------------- */

#ifndef SPHDEM_REPRO_SUM_H
#define SPHDEM_REPRO_SUM_H

#include <cmath>

namespace SPHDEM {

struct ReproSum {
  int e1 = 0, e2 = 0;    // the folds' exponents: quanta 2^(e1-52) and 2^(e2-52)
  bool zero = true;      // every term is 0

  // set up the folds for at most n terms of magnitude at most bound (the same on every rank)
  void setup(double bound, double n)
  {
    zero = !(bound > 0.0);
    if (zero) return;
    int en = 0;
    std::frexp(n > 1.0 ? n : 1.0, &en);    // n <= 2^en
    int eb = 0;
    std::frexp(bound, &eb);    // bound < 2^eb
    e1 = eb + en;
    e2 = e1 - 53 + en;
  }

  // add term v to the two fold sums s[0], s[1] (the per-rank partial sums)
  void add(double v, double *s) const
  {
    if (zero) return;
    const double h1 = std::ldexp(std::nearbyint(std::ldexp(v, 52 - e1)), e1 - 52);
    const double r1 = v - h1;    // exact
    const double h2 = std::ldexp(std::nearbyint(std::ldexp(r1, 52 - e2)), e2 - 52);
    s[0] += h1;
    s[1] += h2;
  }

  // the total from the fold sums, summed over the ranks
  static double total(const double *s) { return s[0] + s[1]; }
};

}    // namespace SPHDEM

#endif
