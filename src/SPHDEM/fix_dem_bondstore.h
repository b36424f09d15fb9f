/* -*- c++ -*- ----------------------------------------------------------
   SPHDEM: coupled SPH-DEM for brittle-viscous deformation (LAMMPS plugin)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(DEM/BONDSTORE,FixDEMBondStore);
// clang-format on
#else

#ifndef LMP_FIX_DEM_BONDSTORE_H
#define LMP_FIX_DEM_BONDSTORE_H

#include "fix.h"

namespace LAMMPS_NS {

// Internal fix created by pair dem/latticebond: the per-atom list of intact bonds (partner
// IDs and rest lengths). A broken bond is removed from both lists and never re-forms. The
// lists migrate with their atoms, are sorted with them, and are written to restart files.
class FixDEMBondStore : public Fix {
 public:
  FixDEMBondStore(class LAMMPS *, int, char **);
  ~FixDEMBondStore() override;
  int setmask() override { return 0; }

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // add a bond to local atom i; false if its list is full
  bool add(int i, tagint partner, double r0);
  // remove the bond of local atom i with partner (if present)
  void remove(int i, tagint partner);
  int find(int i, tagint partner) const;

  int maxbond;
  int *nbond;
  tagint **partner;
  double **r0;
  int created;       // bonds have been formed (they are never formed twice)
  bigint nbroken;    // broken bonds so far (global)
};

}    // namespace LAMMPS_NS

#endif
#endif
