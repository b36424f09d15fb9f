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

#include "atom.h"
#include "fix.h"
#include "neigh_list.h"

#include <string>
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

  // --- the bonds of a local atom i (read by the force style) ---
  int count(int i) const { return nbond[i]; }
  tagint partner_of(int i, int b) const { return partner[i][b]; }
  double rest_length(int i, int b) const { return r0[i][b]; }
  bool bonded(int i, tagint p) const { return find(i, p) >= 0; }
  int max_bonds() const { return maxbond; }
  bool formed() const { return created != 0; }
  bigint broken() const { return nbroken; }

  // --- create: once, between the pairs (i local, j) of a full neighbour list for which
  // rule(i, j, r0) is true (and sets r0); every atom's list in the order of the partners' IDs
  // if sorted; an error if an atom has more than maxbond bonds or the lists are not symmetric.
  // Returns the number of bonds formed (global) ---
  template <class Rule> bigint form(const class NeighList *full, Rule &&rule, bool sorted);
  // the bond log: every bond once, "id_low id_high r0", sorted by the IDs (rank-independent)
  void write_bondlog(const std::string &file);

  // --- decide, exchange, remove, log. A bond's break is decided by the owner of its lower-ID
  // atom (the force style's bond pass records it into a Breaks); apply_breaks() then removes
  // the rank's own ends, lets every rank learn every break of the step (one allgather, only in
  // steps with breaks), removes the partners' ends, counts them, and writes them to the break
  // log and the local output. True if any rank broke a bond. ---
  struct Breaks {
    std::vector<double> rec;    // tag_lo tag_hi x y z (bond midpoint) per break
    std::vector<int> owner;     // the local atom (lower ID) of each
    void clear()
    {
      rec.clear();
      owner.clear();
    }
    void add(tagint lo, tagint hi, double x, double y, double z, int i)
    {
      rec.insert(rec.end(), {(double) lo, (double) hi, x, y, z});
      owner.push_back(i);
    }
    void append(const Breaks &b)
    {
      rec.insert(rec.end(), b.rec.begin(), b.rec.end());
      owner.insert(owner.end(), b.owner.begin(), b.owner.end());
    }
  };
  bool apply_breaks(const Breaks &mine);
  // where the breaks go besides the lists: the break log file (opened on rank 0 when the name
  // changes; empty: none) and a fix STORE/LOCAL (or null)
  void set_break_outputs(const std::string &breaklog, class FixStoreLocal *local);
  static constexpr int BREAK_COLUMNS = 7;    // step time id_low id_high x y z

 private:
  int maxbond;
  int *nbond;
  tagint **partner;
  double **r0;
  int created;            // bonds have been formed (they are never formed twice)
  bigint nbroken;         // broken bonds so far (global)
  std::string logname;    // the break log's name, and the file (rank 0)
  FILE *fplog;
  class FixStoreLocal *fix_local;    // local output of the breaks, or null
  bigint nintact;    // intact bonds (global), counted at init() for the data file header
  bigint nread;      // intact bonds announced by a data file's header
  int nmax_store;    // slots whose bond count grow_arrays() has cleared
  std::vector<char> justread;    // local atoms whose bonds read_data has just read
  void set_data_flags();
  // add a bond to local atom i (false if its list is full), remove one (if present), find one
  bool add(int i, tagint partner, double r0);
  void remove(int i, tagint partner);
  int find(int i, tagint partner) const;
  // every local atom's list in the order of the partners' IDs
  void sort_lists();
  // after form(): the lists' check, the count, the flags
  bigint finish_forming(int overflow, bool sorted);
};

/* ----------------------------------------------------------------------
   form the bonds (see above): the pairs of the full list, each from both of its local atoms
------------------------------------------------------------------------- */

template <class Rule> bigint FixDEMBondStore::form(const NeighList *full, Rule &&rule, bool sorted)
{
  int overflow = 0;
  for (int ii = 0; ii < full->inum; ii++) {
    const int i = full->ilist[ii];
    const int *jlist = full->firstneigh[i];
    for (int jj = 0; jj < full->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double len = 0.0;
      if (!rule(i, j, len)) continue;
      if (!add(i, atom->tag[j], len)) overflow = 1;
    }
  }
  return finish_forming(overflow, sorted);
}

}    // namespace LAMMPS_NS

#endif
#endif
