/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_VISCOSITY_H
#define SPHDEM_VISCOSITY_H

#include <cmath>

namespace SPHDEM {

/* ----------------------------------------------------------------------
   Viscosity laws of a material (an SPHDEM extension: KAU13 sec. 2.1 and 6 name the power law
   as the extension geology needs; their model is Newtonian). MODEL.md sec. 5 (power-law fluid).

   Newtonian (the paper's form, eq. 5):  mu_eff = mu                                       (Pa s)

   Power law (pair_coeff keyword powerlaw n mu_min mu_max; the viscosity column is then K):

     mu_eff = min(mu_max, max(mu_min, K eII^(n-1)))

     eII = sqrt(D'_ab D'_ab / 2)    the second invariant of the deviatoric strain rate D'  (1/s)

   K consistency (Pa s^n), n flow index (n < 1 shear-thinning, n > 1 shear-thickening), mu_min
   and mu_max (Pa s) the bounds that keep the law finite at rest (eII = 0) and at high rate.
   A creep law eII = A tau_II^ns with stress exponent ns (dislocation creep: ns = 3-5) is the
   flow index n = 1/ns with K = A^(-1/ns) / 2: the deviatoric stress is tau = 2 mu_eff D', so
   tau_II = 2 K eII^n.

   Conventions, so that K can be converted: in simple shear (u_x(y), shear rate gdot = du/dy)
   eII = |gdot|/2, and the shear stress is tau_xy = mu_eff gdot = K 2^(1-n) |gdot|^(n-1) gdot:
   the K of a law written in the shear rate, K_gdot, is K 2^(1-n). In pure shear (D'_xx =
   -D'_yy = edot) eII = |edot|, and the 2D differential stress is sigma_xx - sigma_yy = 4 mu_eff
   edot = 4 K |edot|^(n-1) edot.

   The code's strain rate (sphdem_sph_stress.h) is eps = 2 D' in Voigt order (xx, yy, xy) in
   2D and (xx, yy, zz, xy, xz, yz) in 3D, with off-diagonal entries eps_ab = 2 D'_ab once. In
   2D plane strain the out-of-plane deviatoric component eps_zz = -(eps_xx + eps_yy) enters the
   invariant (zero where the flow is incompressible), so

     eII^2 = (eps_xx^2 + eps_yy^2 + eps_zz^2 + 2 (eps_xy^2 [+ eps_xz^2 + eps_yz^2])) / 8

   The tangent of the law along the current strain rate is n mu_eff (and mu_eff across it), so
   the stiffest viscous response of a power-law particle is max(1, n) mu_eff inside the bounds:
   that is the viscosity the time-step limits of fix sph/predcorr use.

   Herschel-Bulkley (keyword yield tau_y m after powerlaw; Bingham for n = 1): a yield stress
   tau_y (Pa) below which the material hardly flows, regularised after Papanastasiou (1987) with
   the rate scale m (s) so that the law stays finite and smooth:

     mu_eff = min(mu_max, max(mu_min, K eII^(n-1) + tau_y (1 - exp(-m eII)) / (2 eII)))

   i.e. tau_II = 2 mu_eff eII = 2 K eII^n + tau_y (1 - exp(-m eII)) between the bounds. At rest the
   yield part tends to tau_y m / 2. Its tangent d tau_II / d(2 eII) is at most its secant (the
   yield term is concave in eII), so max(1, n) mu_eff still bounds the stiffest response.
------------------------------------------------------------------------- */

template <int DIM> inline double strain_rate_invariant_sq(const double *eps)
{
  if (DIM == 2) {
    const double ezz = -(eps[0] + eps[1]);
    return 0.125 * (eps[0] * eps[0] + eps[1] * eps[1] + ezz * ezz + 2.0 * eps[2] * eps[2]);
  }
  return 0.125 *
      (eps[0] * eps[0] + eps[1] * eps[1] + eps[2] * eps[2] +
       2.0 * (eps[3] * eps[3] + eps[4] * eps[4] + eps[5] * eps[5]));
}

struct ViscosityLaw {
  double K;        // mu (Pa s) of a Newtonian material, the consistency K (Pa s^n) of a power law
  double n;        // flow index (1: Newtonian)
  double mumin;    // bounds of mu_eff (Pa s), power law only
  double mumax;
  int power;      // 0: Newtonian, 1: power law
  double tauy;    // yield stress (Pa) of a Herschel-Bulkley material, 0 otherwise
  double mreg;    // its Papanastasiou rate scale m (s)

  ViscosityLaw() : K(0.0), n(1.0), mumin(0.0), mumax(0.0), power(0), tauy(0.0), mreg(0.0) {}

  void set_newtonian(double mu)
  {
    K = mu;
    n = 1.0;
    mumin = mumax = mu;
    power = 0;
    tauy = mreg = 0.0;
  }

  void set_power(double K_, double n_, double mumin_, double mumax_)
  {
    K = K_;
    n = n_;
    mumin = mumin_;
    mumax = mumax_;
    power = 1;
    tauy = mreg = 0.0;
  }

  // a yield stress on a power law (Herschel-Bulkley; Bingham with n = 1)
  void set_yield(double tauy_, double m_)
  {
    tauy = tauy_;
    mreg = m_;
  }

  // mu_eff (Pa s) at eII^2 (1/s^2): K itself for a Newtonian material. One pow per particle and
  // step (n is any real); at rest pow gives +inf (n < 1) or 0 (n > 1) and the bounds take over
  double mu(double eII2) const
  {
    if (!power) return K;
    double m = K * pow(eII2, 0.5 * (n - 1.0));
    if (tauy > 0.0) {
      // tau_y (1 - exp(-m e)) / (2 e), with its limit tau_y m / 2 at e = 0 (expm1 keeps the
      // digits where m e is small)
      const double e = sqrt(eII2);
      const double x = mreg * e;
      m += (x > 1.0e-12) ? -0.5 * tauy * expm1(-x) / e : 0.5 * tauy * mreg;
    }
    return m > mumax ? mumax : (m < mumin ? mumin : m);
  }

  // the stiffest viscous response at mu_eff: max(1, n) mu_eff (see above)
  double tangent_factor() const { return (power && n > 1.0) ? n : 1.0; }

  // the largest mu_eff the law can take (the bound mu_max, or mu)
  double largest() const { return power ? mumax : K; }

  bool operator==(const ViscosityLaw &o) const
  {
    return power == o.power && K == o.K && n == o.n && mumin == o.mumin && mumax == o.mumax &&
        tauy == o.tauy && mreg == o.mreg;
  }
  bool operator!=(const ViscosityLaw &o) const { return !(*this == o); }
};

}    // namespace SPHDEM

#endif
