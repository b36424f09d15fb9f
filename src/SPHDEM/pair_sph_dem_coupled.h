/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
   https://doi.org/10.1007/s10596-012-9335-x (Komoroczi, Abe & Urai 2013)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph-dem/coupled,PairSPHDEMCoupled);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_DEM_COUPLED_H
#define LMP_PAIR_SPH_DEM_COUPLED_H

#include "pair_sph_quintic_viscous.h"
#include "sphdem_dem_contact.h"

namespace LAMMPS_NS {

// SPH among fluid particles plus the SPH-DEM coupling of KAU13 sec. 2.3, per type pair:
//   SPH type: DEM particles act as virtual SPH particles toward SPH particles (every SPH sum)
//   DEM type: SPH particles act as DEM particles toward DEM particles (contact and damping)
// DEM particles among themselves are left to pair dem/latticebond under hybrid/overlay.
class PairSPHDEMCoupled : public PairSPHQuinticViscous {
 public:
  enum { MODE_NONE = 0, MODE_SPH = 1, MODE_DEM = 2 };

  PairSPHDEMCoupled(class LAMMPS *);
  ~PairSPHDEMCoupled() override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;

 protected:
  int **pmode;                 // per type pair: MODE_SPH or MODE_DEM
  double **kc, **dampc;        // DEM-type coupling: stiffness, damping value
  int **dampstyle;             // 0 none, 1 ESyS (damp A), 2 ratio (zeta)
  std::vector<double> msph;    // per type: SPH mass of a virtual particle (0: its own)
  std::vector<int> virt;       // per type: SPH properties only, no pairs among themselves
  std::vector<double> maxrad;

  // the two pair lists, filtered from the style's neighbour list at every reneighboring
  int nsph_alloc, ndem_alloc, nilist;
  int *sph_num, **sph_first;
  std::vector<int> sph_ilist;    // the atoms of the list with SPH pairs
  int *sph_pairs, *dem_pairs;
  int dem_inum;
  bool any_dem;                // some type pair has DEM-type coupling
  int *dem_ilist;              // the atoms with DEM-type pairs, and their pairs
  std::vector<int> dem_off;    // dem_pairs[dem_off[ii] .. dem_off[ii + 1]) of dem_ilist[ii]
  // boundary adami ... motion linear: the pairs of two boundary particles of the same type
  std::vector<int> sol_pairs, sol_num, sol_ilist;
  std::vector<int *> sol_first;
  // per type pair: the contact law's coefficients (init_one), rows of a flat table
  std::vector<SPHDEM::ContactCoeff> ccoeff;
  std::vector<SPHDEM::ContactCoeff *> ccrow;
  int damp_form;    // the dashpot form of every DEM-type pair, or SPHDEM::DAMP_MIXED
  bigint last_build;
  double *mbuf;    // per-atom SPH masses, when a type overrides them
  int mbuf_n;

  // the gradient correction is measured over SPH particles, not virtual DEM ones
  bool gradient_sampled_type(int itype) const override
  {
    return material_set[itype] != 0 && !virt[itype];
  }
  void allocate_coupled();
  void select_pairs() override;
  void filter_lists();
  void build_passes() override;
  // the contacts tally their energy into the threads' accumulators (tally_thr), so only
  // per-pair virials and per-atom energies need the serial executor
  bool serial_step() const override { return vflag_either || eflag_atom; }
  // the DEM-type contacts of the filtered list entries [iifrom, iito) of dem_ilist, into f,
  // tallying (with this->evflag) into thr (the /omp variant) or this style's accumulators
  void contact_range(int iifrom, int iito, double **f, class ThrData *thr);
  // the tally of a thread (the /omp variant; how: SPHDEM::FULL_OWN or the newton setting)
  virtual void tally_thr(class ThrData *, int, int, int, int, double, double, double, double,
                         double, double, double)
  {
  }
};

}    // namespace LAMMPS_NS

#endif
#endif
