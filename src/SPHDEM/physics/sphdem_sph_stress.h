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

     eps_i^ab = sum_j V_j (v_ji^b d_a W_ij + v_ji^a d_b W_ij)
                - tf delta^ab sum_j V_j v_ji . grad_i W_ij

   For a linear velocity field eps = dv^b/dx^a + dv^a/dx^b - tf (div v) delta^ab: twice the
   deviatoric strain rate for tf = 2/3 (3D and plane strain), or tf = 2/d. Units 1/s.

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

/* The pass-1 accumulator is the SPH velocity gradient G^ab = sum_j V_j d_a W_ij v_ji^b
   (row-major, DIM x DIM), so that eps = G + G^T - tf delta tr G, and the stabiliser below can
   use the whole gradient. The pair term g (x) v_ji is the same for i and for j. */

template <int DIM>
inline void add_velgrad_pair(double *G, double w, const double *vji, const double *g)
{
  for (int a = 0; a < DIM; a++)
    for (int b = 0; b < DIM; b++) G[a * DIM + b] += w * g[a] * vji[b];
}

// eps (Voigt) = G + G^T - tf delta tr G; in 2D plane strain tr G = G_xx + G_yy (v_z = 0)
template <int DIM> inline void strain_from_velgrad(double *eps, const double *G, double tf)
{
  if (DIM == 2) {
    const double iso = tf * (G[0] + G[3]);
    eps[0] = 2.0 * G[0] - iso;
    eps[1] = 2.0 * G[3] - iso;
    eps[2] = G[1] + G[2];
  } else {
    const double iso = tf * (G[0] + G[4] + G[8]);
    eps[0] = 2.0 * G[0] - iso;
    eps[1] = 2.0 * G[4] - iso;
    eps[2] = 2.0 * G[8] - iso;
    eps[3] = G[1] + G[3];
    eps[4] = G[2] + G[6];
    eps[5] = G[5] + G[7];
  }
}

/* ----------------------------------------------------------------------
   One-sided velocity gradient at a viscosity jump (an SPHDEM extension, pair_style keyword
   interface onesided; the paper's form sums over every neighbour). Where two materials of
   different viscosity meet, the velocity is continuous but its gradient jumps; the plain sum G
   above smears the jump over the kernel (3h), so a particle of the stiff side next to the
   interface takes part of the soft side's larger strain rate and, times its larger viscosity, a
   spurious stress (measured: 170% error in the strain rate of the first row of a disk 10 times
   stiffer than its matrix, examples/inclusion). The one-sided form sums over the neighbours of
   the same viscosity only, and corrects the truncated kernel with the moment matrix

     G_i^ab = sum_{j same} V_j d_a W_ij v_ji^b,   M_i^ac = sum_{j same} V_j d_a W_ij x_ji^c,
     A_i = M_i^-1 G_i   (A^cb = dv^b/dx^c)

   (the gradient correction of Randles & Libersky 1996 and Bonet & Lok 1999), exact for a
   velocity field linear on the particle's own side. A particle with no neighbour of another
   viscosity keeps G (M is then close to the identity; not renormalising keeps the bulk and the
   boundaries exactly as in the paper's form). Units of M: 1 (m^d * 1/m^(d+1) * m).
------------------------------------------------------------------------- */

// M += w g (x) xji: the moment matrix has the velocity gradient's form with x_ji for v_ji
template <int DIM>
inline void add_moment_pair(double *M, double w, const double *xji, const double *g)
{
  add_velgrad_pair<DIM>(M, w, xji, g);
}

// G <- M^-1 G (row-major DIM x DIM); false (G unchanged) when M is too close to singular
// (|det M| below 1e-3, e.g. a particle with almost no neighbour of its own viscosity)
template <int DIM> inline bool renormalise_velgrad(double *G, const double *M)
{
  double inv[9];
  if (DIM == 2) {
    const double det = M[0] * M[3] - M[1] * M[2];
    if (!(det > 1.0e-3 || det < -1.0e-3)) return false;
    const double id = 1.0 / det;
    inv[0] = M[3] * id;
    inv[1] = -M[1] * id;
    inv[2] = -M[2] * id;
    inv[3] = M[0] * id;
  } else {
    const double c00 = M[4] * M[8] - M[5] * M[7], c01 = M[5] * M[6] - M[3] * M[8],
                 c02 = M[3] * M[7] - M[4] * M[6];
    const double det = M[0] * c00 + M[1] * c01 + M[2] * c02;
    if (!(det > 1.0e-3 || det < -1.0e-3)) return false;
    const double id = 1.0 / det;
    inv[0] = c00 * id;
    inv[1] = (M[2] * M[7] - M[1] * M[8]) * id;
    inv[2] = (M[1] * M[5] - M[2] * M[4]) * id;
    inv[3] = c01 * id;
    inv[4] = (M[0] * M[8] - M[2] * M[6]) * id;
    inv[5] = (M[2] * M[3] - M[0] * M[5]) * id;
    inv[6] = c02 * id;
    inv[7] = (M[1] * M[6] - M[0] * M[7]) * id;
    inv[8] = (M[0] * M[4] - M[1] * M[3]) * id;
  }
  double A[9];
  for (int a = 0; a < DIM; a++)
    for (int b = 0; b < DIM; b++) {
      double s = 0.0;
      for (int c = 0; c < DIM; c++) s += inv[a * DIM + c] * G[c * DIM + b];
      A[a * DIM + b] = s;
    }
  for (int k = 0; k < DIM * DIM; k++) G[k] = A[k];
  return true;
}

/* ----------------------------------------------------------------------
   Stabiliser of the full-tensor form (an SPHDEM choice, MODEL.md sec. 1: the two-pass operator
   has no response at the particle-scale (Nyquist) mode, which wall forcing excites). A
   Morris-type pairwise term acts on the part of v_ij that the gradients do not explain:

     dv_i/dt |stab = beta sum_j m_j (mu_i + mu_j)/(rho_i rho_j) (1/r dW/dr) r_ij,
     r_ij = v_ij - (G_i + G_j)^T x_ij / 2

   r_ij vanishes for a linear velocity field (the term adds no viscosity to smooth flow at
   leading order; it is O(h^2) there) and is the whole v_ij for the Nyquist mode, whose
   gradient estimate is zero. It is antisymmetric in i, j: momentum is conserved pairwise.
   This is the velocity analogue of the gradient-corrected diffusion of delta-SPH.
------------------------------------------------------------------------- */

template <int DIM>
inline void velgrad_residual(double *res, const double *vij, const double *Gi, const double *Gj,
                             const double *xij)
{
  for (int b = 0; b < DIM; b++) {
    double lin = 0.0;
    for (int a = 0; a < DIM; a++) lin += (Gi[a * DIM + b] + Gj[a * DIM + b]) * xij[a];
    res[b] = vij[b] - 0.5 * lin;
  }
  if (DIM == 2) res[2] = 0.0;
}

/* ----------------------------------------------------------------------
   Density diffusion (delta-SPH, Molteni & Colagrossi 2009, Comput. Phys. Commun. 180, 861; an
   SPHDEM extension, pair_style keyword density_diffusion delta; off in the paper's form). The
   continuity equation (eq. 7) gets the term

     drho_i/dt += delta h c0 sum_j psi_ij . grad_i W_ij V_j,   psi_ij = 2 (rho_j - rho_i) x_ji / r^2

   which with grad_i W_ij = x_ij (1/r) dW/dr is  D (rho_j - rho_i) (-(1/r) dW/dr) V_j, D = 2 delta h
   c0 (m^2/s): a diffusion of the density at the scale h, which smooths the particle-scale density
   noise a moving interface leaves behind. delta = 0.1 is the usual value. Antisymmetric in i, j
   (up to V_i vs V_j). Units: D (rho_j - rho_i) (1/r dW/dr) V_j in kg/m^3/s.
------------------------------------------------------------------------- */

inline double density_diffusion_pair(double D, double rho_i, double rho_j, double dW_over_r)
{
  return -D * (rho_j - rho_i) * dW_over_r;    // times V_j for i; the opposite times V_i for j
}

/* ----------------------------------------------------------------------
   Artificial pressure against the tensile instability (Monaghan 2000, J. Comput. Phys. 159,
   290; Gray, Monaghan & Swift 2001, Comput. Methods Appl. Mech. Engrg. 190, 6641, their eq. for
   a fluid with an isotropic stress; an SPHDEM extension, pair_style keyword artificial_stress
   eps dp, off in the paper's form, which KAU13 and MODEL.md sec. 1 leave to the user). Under
   negative pressure the SPH pressure force between two particles pulls them together, and
   where the kernel's second derivative is positive at the neighbour distance a small
   displacement grows: particles clump in pairs and strings (Swegle et al. 1995). The momentum
   equation gets the pairwise repulsion

     dv_i/dt |art = - sum_j m_j (R_i + R_j) f_ij^4 grad_i W_ij,   f_ij = W(r_ij) / W(dp)

     R_i = eps |p_i| / rho_i^2  where p_i < 0,  0 otherwise            (Pa m^6/kg^2)

   with dp the initial particle spacing (m) and eps about 0.2-0.3 (Monaghan). It acts only
   where a particle is in tension, grows steeply (f^4) as two particles come closer than dp,
   and is as small as f(dp)^4 = 1 at the spacing itself, where it is a fraction eps of the
   tension it corrects. Antisymmetric in i, j: momentum is conserved pairwise. It is a repulsion
   like a positive pressure: the pair force is F_i = -m_i m_j (R_i + R_j) f^4 grad_i W_ij.
------------------------------------------------------------------------- */

inline double artificial_pressure(double eps, double p, double rho)
{
  return p < 0.0 ? -eps * p / (rho * rho) : 0.0;
}

// f^4 = (W(r) / W(dp))^4, from W(r) and 1/W(dp)
inline double artificial_factor(double W, double wdp_inv)
{
  const double f = W * wdp_inv;
  const double f2 = f * f;
  return f2 * f2;
}

/* ----------------------------------------------------------------------
   Tensile instability control (the TIC of the delta+-SPH model, Sun, Colagrossi, Marrone,
   Antuono & Zhang 2018, Comput. Methods Appl. Mech. Engrg. 336, 60; an SPHDEM extension,
   pair_style keyword tensile_control yes, off in the paper's form). A particle in tension
   (p_i < 0) takes the pressure gradient in its difference form

     dv_i/dt |p = - sum_j m_j (p_j - p_i) / (rho_i rho_j) grad_i W_ij

   instead of the symmetric - sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) grad_i W_ij. A uniform tension
   then exerts no pair force at all, so it pulls no pair together; the form is exact (zero) for a
   uniform field and consistent for a linear one. The price: where a particle is in tension its
   pair forces are no longer equal and opposite, so momentum is conserved only up to the
   discretisation error of the pressure gradient there. With the pair force written
   F_i = m_i m_j (S_i + S_j) . grad_i W_ij of the stress record, the change is

     F_i += m_i m_j (psym - pdif) grad_i W_ij          (p_i < 0)
     F_j += m_i m_j (-pdif - psym) grad_i W_ij         (p_j < 0; F_j = -F_i otherwise)

   psym = p_i/rho_i^2 + p_j/rho_j^2, pdif = (p_j - p_i)/(rho_i rho_j) (Pa m^6/kg^2).
------------------------------------------------------------------------- */

inline double tensile_control_i(double psym, double pdif)
{
  return psym - pdif;
}
inline double tensile_control_j(double psym, double pdif)
{
  return -pdif - psym;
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
