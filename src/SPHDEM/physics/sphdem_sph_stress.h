/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_SPH_STRESS_H
#define SPHDEM_SPH_STRESS_H

namespace SPHDEM {

/* ----------------------------------------------------------------------
   SPH operators of the viscous weakly compressible fluid, KAU13 eq. 5-7, MODEL.md sec. 1.
   Notation: x_ij = x_i - x_j, v_ij = v_i - v_j, grad_i W_ij = x_ij (1/r) dW/dr, V_j = m_j/rho_j.
   Symmetric tensors are stored in Voigt order: 2D (xx, yy, xy), 3D (xx, yy, zz, xy, xz, yz).

   Strain rate (eq. 6, with v_ji = v_j - v_i; the paper prints v_i - v_i and drops 1/rho_j):

     eps_i^ab = D_i^ab - tf delta^ab (1/2) D_i^cc,
     D_i^ab   = sum_j V_j (v_ji^b d_a W_ij + v_ji^a d_b W_ij)

   For a linear velocity field eps = dv^b/dx^a + dv^a/dx^b - tf (div v) delta^ab: twice the
   deviatoric strain rate for tf = 2/3 (3D and plane strain), or tf = 2/d. Units 1/s.
   The pair term v_ji (x) grad_i W_ij is the same for i and for j (both signs flip), so one
   symmetric outer product serves both, weighted by V_j for i and by V_i for j.

   Stress (eq. 5): sigma^ab = -p delta^ab + mu eps^ab (Pa). The momentum equation

     dv_i^a/dt = sum_j m_j (sigma_i^ab/rho_i^2 + sigma_j^ab/rho_j^2) d_b W_ij

   is used with S_i = sigma_i/rho_i^2 (Pa m^6/kg^2) precomputed per particle; the pair force is
   F_i = m_i m_j (S_i + S_j) grad_i W_ij = -F_j: momentum is conserved pairwise.

   Continuity (eq. 7): drho_i/dt = sum_j m_j v_ij . grad_i W_ij (kg/m^3/s), and the same dot
   product gives drho_j/dt with m_i.

   Morris (1997) one-pass viscosity, the documented alternative:
     dv_i/dt |visc = sum_j m_j (mu_i + mu_j)/(rho_i rho_j) (1/r dW/dr) v_ij
   (only half the normal viscous stress in pure shear, MODEL.md sec. 1).

   In 2D (plane strain) masses are per metre of depth (kg/m) and rho stays kg/m^3.
------------------------------------------------------------------------- */

template <int DIM> struct SymTensor {
  static constexpr int N = DIM == 2 ? 3 : 6;
};

// accumulate the pair term P = v_ji (x) g + g (x) v_ji (g = grad_i W_ij) into out, weighted by w
template <int DIM>
inline void add_strain_pair(double *out, double w, const double *vji, const double *g)
{
  out[0] += w * 2.0 * vji[0] * g[0];
  out[1] += w * 2.0 * vji[1] * g[1];
  if (DIM == 2) {
    out[2] += w * (vji[0] * g[1] + vji[1] * g[0]);
  } else {
    out[2] += w * 2.0 * vji[2] * g[2];
    out[3] += w * (vji[0] * g[1] + vji[1] * g[0]);
    out[4] += w * (vji[0] * g[2] + vji[2] * g[0]);
    out[5] += w * (vji[1] * g[2] + vji[2] * g[1]);
  }
}

// turn the accumulated D into eps = D - tf delta (tr D)/2, in place.
// In 2D plane strain tr D = D_xx + D_yy (v_z = 0).
template <int DIM> inline void finish_strain_rate(double *d, double tf)
{
  const double tr = DIM == 2 ? d[0] + d[1] : d[0] + d[1] + d[2];
  const double iso = 0.5 * tf * tr;
  d[0] -= iso;
  d[1] -= iso;
  if (DIM == 3) d[2] -= iso;
}

// S = sigma / rho^2 = (-p delta + mu eps) / rho^2
template <int DIM>
inline void stress_over_rhosq(double *S, double p, double mu, const double *eps, double rho)
{
  const double r2inv = 1.0 / (rho * rho);
  constexpr int N = SymTensor<DIM>::N;
  for (int k = 0; k < N; ++k) S[k] = mu * eps[k] * r2inv;
  S[0] -= p * r2inv;
  S[1] -= p * r2inv;
  if (DIM == 3) S[2] -= p * r2inv;
}

// t = S . g  (symmetric tensor times vector)
template <int DIM> inline void sym_dot(double *t, const double *S, const double *g)
{
  if (DIM == 2) {
    t[0] = S[0] * g[0] + S[2] * g[1];
    t[1] = S[2] * g[0] + S[1] * g[1];
    t[2] = 0.0;
  } else {
    t[0] = S[0] * g[0] + S[3] * g[1] + S[4] * g[2];
    t[1] = S[3] * g[0] + S[1] * g[1] + S[5] * g[2];
    t[2] = S[4] * g[0] + S[5] * g[1] + S[2] * g[2];
  }
}

}    // namespace SPHDEM

#endif
