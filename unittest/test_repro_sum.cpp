// The reproducible sum of fix wall/dem (src/SPHDEM/sphdem_repro_sum.h, issue 17): the result
// does not depend on how the terms are split among ranks or in which order they are added, and
// it is within N^3 2^-103 B of the exact sum (here compared with a compensated long-double sum).

#include "sphdem_repro_sum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

// the exact sum to far below double precision: Neumaier's compensated sum in long double
long double reference_sum(const std::vector<double> &v)
{
  long double s = 0.0L, c = 0.0L;
  for (double x : v) {
    const long double t = s + x;
    c += (std::fabs((double) s) >= std::fabs(x)) ? (s - t) + x : (x - t) + s;
    s = t;
  }
  return s + c;
}

// the sum as a run on nranks would take it: each rank's share in its own order, the fold sums
// of the ranks added in rank order (any order: they are exact)
double split_sum(const std::vector<double> &v, int nranks, unsigned seed)
{
  double bound = 0.0;
  for (double x : v) bound = std::max(bound, std::fabs(x));
  SPHDEM::ReproSum rs;
  rs.setup(bound, (double) v.size());
  std::vector<int> owner(v.size());
  std::mt19937 rng(seed);
  for (auto &o : owner) o = std::uniform_int_distribution<int>(0, nranks - 1)(rng);
  std::vector<std::vector<double>> part(nranks);
  for (size_t k = 0; k < v.size(); k++) part[owner[k]].push_back(v[k]);
  double total[2] = {0.0, 0.0};
  for (auto &p : part) {
    std::shuffle(p.begin(), p.end(), rng);
    double s[2] = {0.0, 0.0};
    for (double x : p) rs.add(x, s);
    total[0] += s[0];
    total[1] += s[1];
  }
  return SPHDEM::ReproSum::total(total);
}

}    // namespace

TEST(ReproSum, SameOnAnySplitAndOrder)
{
  std::mt19937 rng(20261217);
  // wall loads: positive, spread over six decades, as overlaps of a confined packing
  for (int n : {1, 7, 100, 5000}) {
    std::vector<double> v(n);
    for (auto &x : v) x = std::pow(10.0, std::uniform_real_distribution<double>(-3.0, 3.0)(rng));
    const double ref = split_sum(v, 1, 1);
    for (int nranks : {1, 2, 3, 4, 8, 64})
      for (unsigned seed : {2u, 3u, 4u})
        EXPECT_EQ(split_sum(v, nranks, seed), ref) << n << " terms on " << nranks << " ranks";
    // and close to the exact sum: within N^3 2^-103 of the largest term, and for these sizes
    // within a double's rounding of the exact sum
    const long double exact = reference_sum(v);
    double bound = 0.0;
    for (double x : v) bound = std::max(bound, x);
    EXPECT_LE(std::fabs((double) (ref - exact)),
              std::pow((double) n, 3) * std::ldexp(1.0, -103) * bound +
                  0.5 * std::fabs(ref) * std::ldexp(1.0, -52))
        << n;
  }
}

TEST(ReproSum, PlainSumsDependOnTheSplit)
{
  // the control: the same terms summed plainly per rank, then over the ranks, give different
  // results on different splits (else the test above would prove nothing)
  std::mt19937 rng(7);
  std::vector<double> v(5000);
  for (auto &x : v) x = std::pow(10.0, std::uniform_real_distribution<double>(-3.0, 3.0)(rng));
  auto plain = [&](int nranks) {
    std::vector<double> part(nranks, 0.0);
    for (size_t k = 0; k < v.size(); k++) part[k % nranks] += v[k];
    double s = 0.0;
    for (double p : part) s += p;
    return s;
  };
  const double one = plain(1);
  int differ = 0;
  for (int nranks : {2, 3, 4, 8}) differ += plain(nranks) != one;
  EXPECT_GT(differ, 0);
}

TEST(ReproSum, ZerosAndSignsAreExact)
{
  SPHDEM::ReproSum rs;
  rs.setup(0.0, 10.0);
  double s[2] = {0.0, 0.0};
  for (int k = 0; k < 10; k++) rs.add(0.0, s);
  EXPECT_EQ(SPHDEM::ReproSum::total(s), 0.0);
  // terms that cancel exactly give exactly 0, in any order
  rs.setup(3.5, 4.0);
  double t[2] = {0.0, 0.0};
  for (double x : {3.5, -1.25, 1.25, -3.5}) rs.add(x, t);
  EXPECT_EQ(SPHDEM::ReproSum::total(t), 0.0);
}
