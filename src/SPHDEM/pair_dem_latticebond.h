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

#include "fix_dem_bondstore.h"
#include "pair.h"
#include "sphdem_dem_contact.h"
#include "sphdem_passes.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairDEMLatticeBond : public Pair, public SPHDEMPasses {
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
  void *extract(const char *, int &) override;
  void *extract_peratom(const char *, int &) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // reproducible yes: the same result on any number of ranks (sphdem_pair_order.h)
  bool reproducible() const { return ordered != 0; }
  // the largest radius of every type's particles (over the ranks), for contact cutoffs
  static void max_radius_per_type(class LAMMPS *lmp, std::vector<double> &maxrad);
  // the pair dem/latticebond of the run, alone or in a hybrid, or null
  static PairDEMLatticeBond *find(class LAMMPS *lmp);
  // a warning when some of the run's SPHDEM pair styles and fix wall/dem have reproducible
  // yes and others not (then the run is not reproducible)
  static void check_reproducible(class LAMMPS *lmp);

 protected:
  enum { R0_SUM = 0, R0_INITIAL = 1 };
  enum { LIMITS_RULE = 0, LIMITS_DERIVED = 1 };
  // damping styles: SPHDEM::DEMBondLaw::DAMP_NONE, DAMP_ESYS, DAMP_RATIO
  enum { DAMP_NONE = 0, DAMP_ESYS = 1, DAMP_RATIO = 2 };

  // settings
  int r0_mode;
  double tol;         // bonding gap tolerance, relative to the mean radius
  int create_flag;    // form bonds at the first setup
  int damp_bonds;     // damp every intact bond, not only touching pairs
  int maxbond;
  int ordered;          // reproducible yes: full list sorted by ID, each atom its own forces
  int limits_mode;      // LIMITS_DERIVED: the DEM limit from the linearised forces as well
  int lanczos_steps;    // Lanczos steps of that derivation
  std::string breaklog, bondlog;
  // store/local ID N: the breaks as local output through LAMMPS's fix STORE/LOCAL (dump local)
  std::string local_id;
  int local_every;
  class FixStoreLocal *fix_local;

  // per type pair
  double **kstiff, **epsb, **dampc;
  int **dampstyle, **bondable;
  std::vector<double> maxrad;

  double **khalf;    // per type pair: k/2, so that k_ij = khalf (r_i + r_j)
  // per type pair: the contact law's coefficients (init_one), rows of a flat table
  std::vector<SPHDEM::ContactCoeff> ccoeff;
  std::vector<SPHDEM::ContactCoeff *> ccrow;
  int damp_form;    // the dashpot form of every damped type pair, or SPHDEM::DAMP_MIXED

  class FixDEMBondStore *store;
  class NeighList *listfull;    // occasional full list, for bond creation
  double *nbond_d;              // per-atom intact bond count, for output
  int nmax;

  // the bonds this rank visits, in the order of the per-atom lists (local atom i, then its
  // list), so that force sums are those of a loop over the lists; rebuilt at reneighboring and
  // after breaks (map_partners)
  enum { BOND_DECIDES = 1, BOND_FORCE = 2, BOND_BOTH = 4 };
  struct BondRef {
    int i, j;         // local atom, local index of the partner's closest image
    int flags;        // BOND_DECIDES: i owns the lower ID and decides the break;
                      // BOND_FORCE: this rank computes its force; BOND_BOTH: on i and j
    double rbreak;    // (1 + eps_b) r0
    double r0;
  };
  std::vector<BondRef> bonds;
  // the contact candidates: the half list less the bonded pairs the contact pass skips
  // (bonded and not damped as touching); bonded, damped pairs carry SPHDEM::CONTACT_BONDED
  std::vector<int> cfirst, cneigh;
  bigint mapped_ncalls;    // neighbor->ncalls when the maps were built; -1: stale
  bigint sorted_ncalls;    // neighbor->ncalls when the full list was sorted (reproducible yes)
  double nbond_ends;       // local bond ends, for pvector
  // the breaks a pass decided (the bond store's record of them)
  using BreakList = FixDEMBondStore::Breaks;
  BreakList breaks;                    // this step's, in bond order
  std::vector<BreakList> thrbreaks;    // per executor thread: the breaks its bond range decided

  void allocate();
  void find_store();
  void find_local_fix();
  void check_particles();
  void create_bonds();
  void check_timestep();

  // limits derived (check_timestep): the limit of velocity Verlet on the linearised bond and
  // contact forces about the current positions, at rest; the step's limit for extract()
  double dem_limit;
  int frozen;           // the passes apply forces but decide no break (the derivation)
  double **fscratch;    // the derivation's forces (local and ghost rows)
  int nscratch;
  double derive_limit(double &omega, double &zeta, int &nsteps);
  int force_integrated_groupbits() const;
  void map_if_stale();
  void map_partners();
  void set_pvector();
  // decisions and bond forces in one pass (newton on, half list), else a decision pass first
  bool one_pass() const;
  // the mode of the loops: SPHDEM::FULL_OWN (reproducible yes), else the newton setting
  int pair_order() const;
  void tally(int, int, int, int, double, double, double, double, double, double, double);

  // the step as a list of passes (sphdem_passes.h): the bond pass deciding the breaks (with
  // newton on and a half list also applying the bond forces), the exchange of the breaks, [the
  // bond forces], the contacts; compute() runs it here, the /omp variant on threads
  void build_passes();
  void prepare_step(int nthreads) override;
  void finish_step() override;
  int pass_size(const Pass &) const override;
  bool thread_tallies() const override { return true; }
  // the threads' breaks, in thread order (which is bond order), into breaks
  void join_breaks();

  // the loops of the passes, on a range of the bonds (bond_pass) or of the list (contact_pass),
  // with forces into f and tallies into thr (nullptr: this style's own accumulators). A bond
  // pass decides the breaks (PASS_DECIDE, into brk), applies the forces (PASS_FORCE), or both
  // (newton on only)
  enum { PASS_DECIDE = 1, PASS_FORCE = 2 };
  void bond_pass(int mode, int from, int to, double **f, class ThrData *thr, BreakList &brk);
  void contact_pass(int iifrom, int iito, double **f, class ThrData *thr);
  // the tally of a thread (the /omp variant; the fifth argument as for tally()); only called
  // with thr != nullptr
  virtual void tally_thr(class ThrData *, int, int, int, int, double, double, double, double,
                         double, double, double)
  {
  }

 private:
  template <int EVFLAG, int EFLAG, int NEWTON_PAIR, int DAMP, int DECIDE, int FORCE>
  void bond_loop(int from, int to, double **f, class ThrData *thr, BreakList &brk);
};

}    // namespace LAMMPS_NS

#endif
#endif
