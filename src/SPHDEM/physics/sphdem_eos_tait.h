/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_EOS_TAIT_H
#define SPHDEM_EOS_TAIT_H

#include <cmath>

namespace SPHDEM {

/* ----------------------------------------------------------------------
   Tait equation of state (Monaghan), KAU13 eq. 8, MODEL.md sec. 1:

     p = B ((rho/rho0)^gamma - 1),        B = rho0 c0^2 / gamma

   rho0 reference density (kg/m^3), c0 reference sound speed (m/s), gamma an integer exponent
   (7 in KAU13), B in Pa. The paper's B = 1.013e5 Pa with rho0 = 1000 kg/m^3 and gamma = 7 is
   c0 = sqrt(gamma B / rho0) = 26.6 m/s. Compression gives p > 0. The integer power is done by
   repeated squaring: no pow() in the inner loop.
------------------------------------------------------------------------- */

inline double ipow(double x, int n)
{
  double result = 1.0;
  while (n > 0) {
    if (n & 1) result *= x;
    x *= x;
    n >>= 1;
  }
  return result;
}

struct TaitEOS {
  double rho0, rho0inv, c0, B;
  int gamma;

  TaitEOS() : rho0(1.0), rho0inv(1.0), c0(0.0), B(0.0), gamma(7) {}
  TaitEOS(double rho0_, double c0_, int gamma_) { set(rho0_, c0_, gamma_); }

  void set(double rho0_, double c0_, int gamma_)
  {
    rho0 = rho0_;
    rho0inv = 1.0 / rho0_;
    c0 = c0_;
    gamma = gamma_;
    B = rho0_ * c0_ * c0_ / gamma_;
  }

  inline double pressure(double rho) const
  {
    const double x = rho * rho0inv;
    if (gamma == 7) {
      const double x2 = x * x;
      return B * (x2 * x2 * x2 * x - 1.0);
    }
    return B * (ipow(x, gamma) - 1.0);
  }

  // inverse: rho = rho0 (1 + p/B)^(1/gamma), for boundary particles that carry a pressure;
  // a tension beyond -B (no physical density) is clamped to rho0 * 1e-3
  inline double density(double p) const
  {
    const double base = 1.0 + p / B;
    return base > 1.0e-21 ? rho0 * std::pow(base, 1.0 / gamma) : rho0 * 1.0e-3;
  }

  // local sound speed c = sqrt(dp/drho) squared: c0^2 (rho/rho0)^(gamma-1)
  inline double soundspeed_sq(double rho) const { return c0 * c0 * ipow(rho * rho0inv, gamma - 1); }
};

}    // namespace SPHDEM

#endif
