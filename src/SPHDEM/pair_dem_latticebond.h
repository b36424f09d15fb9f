/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dem/latticebond,PairDEMLatticeBond);
// clang-format on
#else

#ifndef LMP_PAIR_DEM_LATTICEBOND_H
#define LMP_PAIR_DEM_LATTICEBOND_H

#include "pair.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairDEMLatticeBond : public Pair {
 public:
  PairDEMLatticeBond(class LAMMPS *);
  ~PairDEMLatticeBond() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  void init_list(int, class NeighList *) override;
  double init_one(int, int) override;
  void setup() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void *extract_peratom(const char *, int &) override;
  double memory_usage() override;

 protected:
  enum { R0_SUM = 0, R0_INITIAL = 1 };
  // damping styles: SPHDEM::DEMBondLaw::DAMP_NONE, DAMP_ESYS, DAMP_RATIO
  enum { DAMP_NONE = 0, DAMP_ESYS = 1, DAMP_RATIO = 2 };

  // settings
  int r0_mode;
  double tol;         // bonding gap tolerance, relative to the mean radius
  int create_flag;    // form bonds at the first setup
  int damp_bonds;     // damp every intact bond, not only touching pairs
  int maxbond;
  std::string breaklog, bondlog;
  FILE *fplog;

  // per type pair
  double **kstiff, **epsb, **dampc;
  int **dampstyle, **bondable;
  std::vector<double> maxrad;

  class FixDEMBondStore *store;
  class NeighList *listfull;    // occasional full list, for bond creation
  double *nbond_d;              // per-atom intact bond count, for output
  int **bpart;                  // local index of each bond partner's closest image
  int nmax;

  void allocate();
  void create_bonds();
  void write_bondlog();
  void check_timestep();
  bool break_bonds();
  void map_partners();
  template <int EVFLAG, int NEWTON_PAIR> void eval();
};

}    // namespace LAMMPS_NS

#endif
#endif
