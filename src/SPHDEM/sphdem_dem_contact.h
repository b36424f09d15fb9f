/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)

   The one DEM contact loop of the package (issue 18): unbonded elastic contact (KAU13 eq. 12)
   and the dashpot of touching pairs (eq. 13), the force law of physics/sphdem_dem_bond.h, over a
   list of contact candidates. pair dem/latticebond runs it over the pairs of its DEM types,
   pair sph-dem/coupled over its DEM-type coupled pairs (an SPH particle as a disk). No LAMMPS
   includes: the arrays come in as plain pointers.
------------------------------------------------------------------------- */

#ifndef SPHDEM_DEM_CONTACT_H
#define SPHDEM_DEM_CONTACT_H

#include "physics/sphdem_dem_bond.h"
#include "sphdem_dispatch.h"
#include "sphdem_pair_order.h"

#include <cmath>

namespace SPHDEM {

// the contact of one type pair: k_ij = khalf (r_i + r_j), and its dashpot
struct ContactCoeff {
  double khalf = 0.0;                  // k/2 of the pair's stiffness k
  int damp = DEMBondLaw::DAMP_NONE;    // DAMP_NONE, DAMP_ESYS (damp A), DAMP_RATIO (zeta z)
  double dampc = 0.0;                  // A or zeta
};

// the keyword of a dashpot on a pair_coeff line: DAMP_ESYS for "damp", DAMP_RATIO for "zeta",
// -1 for anything else (both styles parse their dashpots with it)
inline int damping_keyword(const char *kw)
{
  if (kw[0] == 'd' && kw[1] == 'a' && kw[2] == 'm' && kw[3] == 'p' && kw[4] == '\0')
    return DEMBondLaw::DAMP_ESYS;
  if (kw[0] == 'z' && kw[1] == 'e' && kw[2] == 't' && kw[3] == 'a' && kw[4] == '\0')
    return DEMBondLaw::DAMP_RATIO;
  return -1;
}

// the dashpot form a loop is compiled for: one of DEMBondLaw's, or MIXED (read per pair)
constexpr int DAMP_MIXED = 3;

// the candidates: for entry ii, atom i = ilist[ii] and its candidates j = neigh[k] & nmask,
// k in [first[ii], first[ii + 1]); bit CONTACT_BONDED marks a bonded pair (no elastic contact,
// only the dashpot: the loop's caller keeps a bonded pair only if it is damped as touching)
constexpr int CONTACT_BONDED = 1 << 30;
struct ContactList {
  const int *ilist;
  const int *first;
  const int *neigh;
};

// the contacts of entries [iifrom, iito): forces into f, tallies through tally(i, j, evdwl, fx,
// fy, fz, delx, dely, delz) when EVFLAG (the energy only when EFLAG). NEWTON_PAIR as in
// sphdem_pair_order.h; DAMP the pairs' dashpot form (or DAMP_MIXED).
template <int EVFLAG, int EFLAG, int NEWTON_PAIR, int DAMP, class Vec3, class Tally>
inline void contact_range(int iifrom, int iito, const ContactList &c, const Vec3 *x, const Vec3 *v,
                          Vec3 *f, const double *radius, const double *rmass, const int *type,
                          int nlocal, const ContactCoeff *const *cc, int nmask, Tally &&tally)
{
  for (int ii = iifrom; ii < iito; ii++) {
    if (c.first[ii] == c.first[ii + 1]) continue;
    const int i = c.ilist[ii];
    const int itype = type[i];
    const double xi = x[i].x, yi = x[i].y, zi = x[i].z, radi = radius[i];
    const ContactCoeff *const cci = cc[itype];
    for (int k = c.first[ii]; k < c.first[ii + 1]; k++) {
      const int j = c.neigh[k] & nmask;
      const double delx = xi - x[j].x, dely = yi - x[j].y, delz = zi - x[j].z;
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double radsum = radi + radius[j];
      if (rsq >= radsum * radsum) continue;
      const ContactCoeff &p = cci[type[j]];
      const bool bonded = c.neigh[k] & CONTACT_BONDED;
      const double r = std::sqrt(rsq);
      const double kij = DEMBondLaw::kij_half(p.khalf, radsum);
      double F[3] = {0.0, 0.0, 0.0}, evdwl = 0.0;
      if (!bonded) {
        const double fpair = DEMBondLaw::contact_fpair(kij, r, radsum);
        F[0] = fpair * delx;
        F[1] = fpair * dely;
        F[2] = fpair * delz;
        if (EFLAG) evdwl = DEMBondLaw::contact_energy(kij, r, radsum);
      }
      if constexpr (DAMP != DEMBondLaw::DAMP_NONE) {
        const int form = (DAMP == DAMP_MIXED) ? p.damp : DAMP;
        const double xij[3] = {delx, dely, delz};
        const double vij[3] = {v[i].x - v[j].x, v[i].y - v[j].y, v[i].z - v[j].z};
        DEMBondLaw::add_damping(F, form, p.dampc, kij, rmass[i], rmass[j], radsum, r, xij, vij);
      }
      const double fx = F[0], fy = F[1], fz = F[2];
      f[i].x += fx;
      f[i].y += fy;
      f[i].z += fz;
      if (adds_to_j<NEWTON_PAIR>(j, nlocal)) {
        f[j].x -= fx;
        f[j].y -= fy;
        f[j].z -= fz;
      }
      if (EVFLAG) tally(i, j, evdwl, fx, fy, fz, delx, dely, delz);
    }
  }
}

// contact_range compiled for the run-time switches (sphdem_dispatch.h): evflag, eflag, the pair
// order (0, 1: half list with newton off/on; FULL_OWN) and the dashpot form. The tally is
// called as tally(how, i, j, evdwl, fx, fy, fz, delx, dely, delz), how a std::integral_constant
// of the pair order.
template <class Vec3, class Tally>
inline void contact_pass(int evflag, int eflag, int order, int damp_form, int iifrom, int iito,
                         const ContactList &c, const Vec3 *x, const Vec3 *v, Vec3 *f,
                         const double *radius, const double *rmass, const int *type, int nlocal,
                         const ContactCoeff *const *cc, int nmask, Tally &&tally)
{
  constexpr int DN = DEMBondLaw::DAMP_NONE, DE = DEMBondLaw::DAMP_ESYS, DR = DEMBondLaw::DAMP_RATIO;
  dispatch(
      [&](auto EV, auto E, auto NP, auto D) {
        contact_range<EV(), E(), NP(), D()>(iifrom, iito, c, x, v, f, radius, rmass, type, nlocal,
                                            cc, nmask,
                                            [&](int i, int j, double e, double fx, double fy,
                                                double fz, double dx, double dy, double dz) {
                                              tally(NP, i, j, e, fx, fy, fz, dx, dy, dz);
                                            });
      },
      Values<0, 1>{}, evflag, Values<0, 1>{}, eflag, Values<0, 1, FULL_OWN>{}, order,
      Values<DN, DE, DR, DAMP_MIXED>{}, damp_form);
}

}    // namespace SPHDEM

#endif
