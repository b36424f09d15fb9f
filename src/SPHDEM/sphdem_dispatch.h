/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)

   Compile-time dispatch of run-time switches (energy/virial flags, newton and list mode,
   dimension, viscosity form) to the template parameters of the neighbour loops, so that the
   inner loops carry no option branches and no ladder of if/else is written by hand (issue 18).
   No LAMMPS includes.

     SPHDEM::dispatch([&](auto EV, auto NP) { loop<EV(), NP()>(...); },
                      SPHDEM::Values<0, 1>{}, evflag, SPHDEM::Values<0, 1, 2>{}, mode);

   calls the body once, with std::integral_constant arguments equal to the run-time values
   (EV() is a constant expression), and returns false (calling nothing) if a value is not in
   its list.
------------------------------------------------------------------------- */

#ifndef SPHDEM_DISPATCH_H
#define SPHDEM_DISPATCH_H

#include <type_traits>

namespace SPHDEM {

// the values a switch may take
template <int... Vs> struct Values {
};

template <class F> inline bool dispatch(F &&f)
{
  f();
  return true;
}

template <class F, int... Vs, class... Rest>
inline bool dispatch(F &&f, Values<Vs...>, int value, Rest... rest)
{
  bool found = false;
  (void) ((value == Vs ? (found = dispatch(
                              [&](auto... cs) {
                                f(std::integral_constant<int, Vs>{}, cs...);
                              },
                              rest...),
                          true)
                       : false) ||
          ...);
  return found;
}

}    // namespace SPHDEM

#endif
