/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)

   How the pair loops of the package apply a pair's contribution, and the canonical neighbour
   order of the styles' "reproducible yes" keyword (issue 17). No LAMMPS includes.

   With a half neighbour list, a pair's contribution goes to both atoms while the loop visits
   the first one; an atom's sum then depends on the order in which the loops over other atoms,
   the threads and the ranks' reverse communication add to it, and that order depends on the
   domain decomposition: floating-point addition is not associative, so runs on different
   numbers of ranks differ at round-off, and a chaotic run (a weakly damped fluid, a fracture)
   grows that into a different result. With a full list sorted by the partner's ID, every atom
   sums its own pairs, in the same order on any number of ranks or threads, and nothing is
   summed across ranks: the run is the same bit for bit. The price is every pair evaluated twice.
------------------------------------------------------------------------- */

#ifndef SPHDEM_PAIR_ORDER_H
#define SPHDEM_PAIR_ORDER_H

#include <algorithm>

namespace SPHDEM {

// the value of a loop's NEWTON_PAIR template parameter
enum PairOrder {
  HALF_NEWTON_OFF = 0,    // half list: to j too, where j is a local atom
  HALF_NEWTON_ON = 1,     // half list: to j too, ghosts summed into their owners afterwards
  FULL_OWN = 2            // full list sorted by partner ID: to i only (reproducible yes)
};

// whether a loop of mode MODE adds a pair's contribution to the partner j
template <int MODE> inline bool adds_to_j(int j, int nlocal)
{
  if constexpr (MODE == FULL_OWN)
    return false;
  else if constexpr (MODE == HALF_NEWTON_ON)
    return true;
  else
    return j < nlocal;
}

// sort each of the inum neighbour lists by the partner's ID, periodic images of one partner by
// their position: the order does not depend on the atoms' local indices, so on neither the
// decomposition nor the atoms' order in memory (nmask strips LAMMPS's special-bond bits)
template <typename TagT>
void sort_neighbours(int inum, const int *ilist, const int *numneigh, int *const *firstneigh,
                     const TagT *tag, const double *const *x, int nmask)
{
  auto before = [tag, x, nmask](int a, int b) {
    a &= nmask;
    b &= nmask;
    if (tag[a] != tag[b]) return tag[a] < tag[b];
    if (x[a][0] != x[b][0]) return x[a][0] < x[b][0];
    if (x[a][1] != x[b][1]) return x[a][1] < x[b][1];
    return x[a][2] < x[b][2];
  };
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int *const jlist = firstneigh[i];
    std::sort(jlist, jlist + numneigh[i], before);
  }
}

}    // namespace SPHDEM

#endif
