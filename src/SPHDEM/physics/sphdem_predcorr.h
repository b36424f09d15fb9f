/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   This header is pure physics: no LAMMPS includes.
------------------------------------------------------------------------- */

#ifndef SPHDEM_PREDCORR_H
#define SPHDEM_PREDCORR_H

namespace SPHDEM {

/* ----------------------------------------------------------------------
   Predictor-corrector of KAU13 eq. 9-10 (MODEL.md sec. 1), for y = x, v, rho:

     y_{n+1/2} = y_n + f_pred dt/2,      y_{n+1} = y_n + f(y_{n+1/2}, t_{n+1/2}) dt

   Single-evaluation variant (Monaghan 1989): the predictor rate f_pred of v and rho is the
   rate of the previous corrector step, f(y_{n-1/2}); the predictor rate of x is v_n. Each step
   evaluates forces once, at the predicted state. With x_{n+1/2} = x_n + v_n dt/2 the corrected
   position x_{n+1} = x_n + v_{n+1/2} dt is written as an increment of the predicted one,

     x_{n+1} = x_{n+1/2} + dt (v_{n+1/2} - v_n/2),

   so the integrator never stores x_n (periodic remapping between the stages stays harmless).
   Units: whatever y is in; dt in s.
------------------------------------------------------------------------- */

struct PredictorCorrector {
  // the predicted value y_{n+1/2} = y_n + f_pred dt/2
  static inline double half_step(double yn, double rate_prev, double dt)
  {
    return yn + 0.5 * dt * rate_prev;
  }
  // predictor of a rate-driven quantity: store y_n, advance by half a step
  static inline void predict(double &y, double &yn, double rate_prev, double dt)
  {
    yn = y;
    y = half_step(yn, rate_prev, dt);
  }
  // before the corrector: a value that something else changed after the predictor (fix deform
  // remap v adds the box velocity to an atom crossing a periodic boundary) carries the same
  // change into the stored y_n, or the corrector y_n + dt f would undo it. The predicted value is
  // recomputed with the predictor's own operations, so an untouched value compares bit-equal
  // and leaves y_n as it was
  static inline void keep_outside_change(double y, double &yn, double rate_prev, double dt)
  {
    const double yh = half_step(yn, rate_prev, dt);
    if (y != yh) yn += y - yh;
  }
  // predictor of a position: x_{n+1/2} = x_n + v_n dt/2
  static inline void predict_position(double &x, double vn, double dt) { x += 0.5 * dt * vn; }
  // corrector of a rate-driven quantity: y_{n+1} = y_n + dt f(y_{n+1/2})
  static inline void correct(double &y, double yn, double rate, double dt) { y = yn + dt * rate; }
  // corrector of a position, from the predicted one (see above)
  static inline void correct_position(double &x, double vhalf, double vn, double dt)
  {
    x += dt * (vhalf - 0.5 * vn);
  }
};

/* ----------------------------------------------------------------------
   Explicit time-step limits (MODEL.md sec. 5), each with its safety factor:
     CFL      dt <= 0.25 h / (c + v_max)
     viscous  dt <= 0.125 h^2 rho / mu          (rho/mu = 1/nu)
     force    dt <= 0.25 sqrt(h / |a|_max)
     DEM      dt <= 0.2 sqrt(m_min / k_max)
   A limit that does not apply (mu = 0, a = 0, ...) is +infinity, written as a huge number.

   Derived limit of a decaying spectrum (doc/Howto_stability.rst sec. 6, issue 21): the
   single-evaluation predictor-corrector above, on y' = lambda y with z = lambda dt, has the
   characteristic polynomial m^2 - (1 + 3z/2) m + z/2 and is stable for real -1 <= z <= 0. A
   linear operator whose eigenvalues are real and <= 0 (the viscous operator), with largest
   decay rate lambda_max (1/s), is therefore stable for
     decay    dt <= 1 / lambda_max
   with no safety factor (the bound is sharp; examples/stability measures it). Velocity Verlet
   (fix nve: half kick, drift, force at the half-kick velocity, half kick) on v' = -lambda v
   advances v_{n+1/2} by (1 - lambda dt) and is stable for lambda dt <= 2: the two regions are
   DECAY_PC and DECAY_VERLET, in units of 1/lambda.
------------------------------------------------------------------------- */

struct TimestepLimits {
  static constexpr double NONE = 1.0e300;
  static constexpr double DECAY_PC = 1.0;
  static constexpr double DECAY_VERLET = 2.0;
  static inline double cfl(double h, double c, double vmax) { return 0.25 * h / (c + vmax); }
  static inline double viscous(double h, double nu) { return nu > 0.0 ? 0.125 * h * h / nu : NONE; }
  static double force(double h, double amax);
  static inline double decay(double lambda_max)
  {
    return lambda_max > 0.0 ? 1.0 / lambda_max : NONE;
  }
  static double dem(double mmin, double kmax);
  static double dem_damped(double mmin, double kmax, double zeta);
  // velocity Verlet on a damped spring, angular frequency omega (1/s), damping ratio zeta
  static double verlet_damped(double omega, double zeta);
  static double damping_factor(double zeta);
};

}    // namespace SPHDEM

#include <cmath>

inline double SPHDEM::TimestepLimits::force(double h, double amax)
{
  return amax > 0.0 ? 0.25 * std::sqrt(h / amax) : NONE;
}
inline double SPHDEM::TimestepLimits::dem(double mmin, double kmax)
{
  return kmax > 0.0 ? 0.2 * std::sqrt(mmin / kmax) : NONE;
}
// the DEM limit with a normal dashpot of damping ratio zeta: velocity Verlet on a damped spring
// is stable for omega dt < 2 (sqrt(1 + zeta^2) - zeta); the undamped limit scales by that factor
// (measured in examples/stability: unstable at zeta = 1.5 at the undamped limit, stable with the
// factor up to zeta = 30)
inline double SPHDEM::TimestepLimits::damping_factor(double zeta)
{
  const double z = zeta > 0.0 ? zeta : 0.0;
  return std::sqrt(1.0 + z * z) - z;
}
inline double SPHDEM::TimestepLimits::dem_damped(double mmin, double kmax, double zeta)
{
  return dem(mmin, kmax) * damping_factor(zeta);
}
// the derived DEM limit (doc/Howto_stability.rst sec. 6): the mode of largest omega, with the
// damping ratio zeta it has, on velocity Verlet: dt <= 2 (sqrt(1 + zeta^2) - zeta) / omega,
// no safety factor
inline double SPHDEM::TimestepLimits::verlet_damped(double omega, double zeta)
{
  return omega > 0.0 ? 2.0 * damping_factor(zeta) / omega : NONE;
}

#endif
