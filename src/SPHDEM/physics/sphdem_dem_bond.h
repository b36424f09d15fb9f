/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_DEM_BOND_H
#define SPHDEM_DEM_BOND_H

#include <cmath>

namespace SPHDEM {

/* ----------------------------------------------------------------------
   Bonded DEM, the lattice solid model (KAU13 sec. 2.2, eq. 11-13; MODEL.md sec. 2).
   Central forces only. Sign convention: F_ij is the force ON i; e_ij is the unit vector from
   i to j, so F = f e_ij with f > 0 pulls i towards j (attraction). In code the pair force
   is returned as fpair with F_i = fpair * (x_i - x_j) (the LAMMPS convention), fpair = -f/r.

   Bond (eq. 11):      F_ij = k_ij (r - r0) e_ij          while r <= rbreak
     k_ij = k (r_i + r_j)/2     k: global stiffness (N/m^2 in 3D; per unit depth in 2D)
     r0 = r_i + r_j (KAU13) or the distance at bonding (option)
     rbreak = (1 + eps_b) r0    the bond breaks for ever once r > rbreak
   Contact (eq. 12):   F_ij = k_ij (r - (r_i + r_j)) e_ij  only while r < r_i + r_j
                       (repulsive only)
   Damping (eq. 13), between touching particles, on the full relative velocity v_ij = v_i - v_j:
     ESyS reading:     F_i = -A (2 rbar / d) v_ij,  rbar := r_i + r_j,  d = r
                       i.e. -2A v_ij at contact, the value MODEL.md says both readings share;
                       A in kg/s (per unit depth in 2D)
     ratio form:       F_i = -2 zeta sqrt(k_ij m_eff) (v_ij . e) e,   m_eff = m_i m_j/(m_i + m_j)
                       (zeta = 1: critical damping of the pair's normal oscillation)
   Energy: bond 1/2 k_ij (r - r0)^2, contact 1/2 k_ij (r_i + r_j - r)^2 (J, per depth in 2D).
------------------------------------------------------------------------- */

struct DEMBondLaw {
  // stiffness of a particle pair
  // from the per-type-pair constant khalf(k) = k/2 in the force loops: k_ij = khalf (r_i + r_j)
  static inline double khalf(double k) { return 0.5 * k; }
  static inline double kij_half(double kh, double radsum) { return kh * radsum; }
  static inline double kij(double k, double ri, double rj) { return kij_half(khalf(k), ri + rj); }

  // bond: fpair (F_i = fpair * x_ij) and energy
  static inline double bond_fpair(double kij, double r, double r0) { return -kij * (r - r0) / r; }
  static inline double bond_energy(double kij, double r, double r0)
  {
    const double s = r - r0;
    return 0.5 * kij * s * s;
  }
  // the longest intact bond, rbreak = (1 + eps_b) r0; broken once r > rbreak
  static inline double break_length(double r0, double eps_b) { return (1.0 + eps_b) * r0; }
  static inline bool broken_at(double r, double rbreak) { return r > rbreak; }

  // contact: repulsive only; call while r < radsum
  static inline double contact_fpair(double kij, double r, double radsum)
  {
    return kij * (radsum - r) / r;
  }
  static inline double contact_energy(double kij, double r, double radsum)
  {
    const double d = radsum - r;
    return 0.5 * kij * d * d;
  }

  // ESyS dashpot coefficient c: F_i = -c v_ij
  static inline double esys_damp(double A, double radsum, double r) { return 2.0 * A * radsum / r; }
  // the damping ratio of the ESyS dashpot at contact (coefficient 2A) on a pair of stiffness kij
  // and reduced mass meff: zeta = 2A / (2 sqrt(kij meff))
  static inline double esys_zeta(double A, double kij, double meff)
  {
    return A / std::sqrt(kij * meff);
  }
  // ratio-form normal dashpot coefficient c: F_i = -c (v_ij . e) e
  static inline double ratio_damp(double zeta, double kij, double mi, double mj)
  {
    return 2.0 * zeta * std::sqrt(kij * mi * mj / (mi + mj));
  }

  enum { DAMP_NONE = 0, DAMP_ESYS = 1, DAMP_RATIO = 2 };

  // add the dashpot force on i to F (style DAMP_ESYS: value A; DAMP_RATIO: value zeta);
  // x_ij = x_i - x_j, r = |x_ij|, v_ij = v_i - v_j
  static inline void add_damping(double *F, int style, double value, double kij, double mi,
                                 double mj, double radsum, double r, const double *xij,
                                 const double *vij)
  {
    if (style == DAMP_ESYS) {
      const double c = esys_damp(value, radsum, r);
      F[0] -= c * vij[0];
      F[1] -= c * vij[1];
      F[2] -= c * vij[2];
    } else if (style == DAMP_RATIO) {
      const double c = ratio_damp(value, kij, mi, mj);
      const double vn = (vij[0] * xij[0] + vij[1] * xij[1] + vij[2] * xij[2]) / (r * r);
      F[0] -= c * vn * xij[0];
      F[1] -= c * vn * xij[1];
      F[2] -= c * vn * xij[2];
    }
  }
};

}    // namespace SPHDEM

#endif
