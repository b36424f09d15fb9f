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

#include <vector>

namespace LAMMPS_NS {

// Internal fix created by pair dem/latticebond: the per-atom list of intact bonds (partner
// IDs and rest lengths). A broken bond is removed from both lists and never re-forms. The
// lists migrate with their atoms, are sorted with them, and are written to restart files and,
// once bonds are formed, to data files (write_data): the header lines "N dembonds" and
// "M broken dembonds" and the section DEMBonds, one line "id partner r0" per bond end, in the
// order of each atom's list, which read_data ... fix SPHDEM_DEM_BONDS dembonds DEMBonds reads
// back exactly (the lists, their order and the broken count).
class FixDEMBondStore : public Fix {
 public:
  FixDEMBondStore(class LAMMPS *, int, char **);
  ~FixDEMBondStore() override;
  int setmask() override { return 0; }
  void init() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  void write_data_header(FILE *, int) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;
  void read_data_header(char *) override;
  void read_data_section(char *, int, char *, tagint) override;
  bigint read_data_skip_lines(char *) override;

  // add a bond to local atom i; false if its list is full
  bool add(int i, tagint partner, double r0);
  // remove the bond of local atom i with partner (if present)
  void remove(int i, tagint partner);
  int find(int i, tagint partner) const;
  // every local atom's list in the order of the partners' IDs
  void sort_lists();

  int maxbond;
  int *nbond;
  tagint **partner;
  double **r0;
  int created;       // bonds have been formed (they are never formed twice)
  bigint nbroken;    // broken bonds so far (global)

 private:
  bigint nintact;    // intact bonds (global), counted at init() for the data file header
  bigint nread;      // intact bonds announced by a data file's header
  int nmax_store;    // slots whose bond count grow_arrays() has cleared
  std::vector<char> justread;    // local atoms whose bonds read_data has just read
  void set_data_flags();
};

}    // namespace LAMMPS_NS

#endif
#endif
