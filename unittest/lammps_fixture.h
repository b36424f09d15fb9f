// A small LAMMPS instance for tests: commands in, numbers out, errors as exceptions.
#ifndef SPHDEM_TEST_LAMMPS_FIXTURE_H
#define SPHDEM_TEST_LAMMPS_FIXTURE_H

#include "atom.h"
#include "exceptions.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"
#include "variable.h"

#include <mpi.h>

#include <string>
#include <vector>

namespace SPHDEMTest {

class Lammps {
 public:
  explicit Lammps(bool quiet = true)
  {
    std::vector<const char *> args = {"sphdem-test", "-nocite", "-log", "none"};
    if (quiet) {
      args.push_back("-screen");
      args.push_back("none");
    }
    lmp = new LAMMPS_NS::LAMMPS((int) args.size(), (char **) args.data(), MPI_COMM_WORLD);
  }
  ~Lammps() { delete lmp; }
  Lammps(const Lammps &) = delete;
  Lammps &operator=(const Lammps &) = delete;

  void cmd(const std::string &line) { lmp->input->one(line); }
  void cmds(const std::vector<std::string> &lines)
  {
    for (const auto &l : lines) cmd(l);
  }
  double var(const std::string &name) { return lmp->input->variable->compute_equal("v_" + name); }
  // value of an equal-style expression, e.g. "v_x" or "c_ke"
  double eval(const std::string &expr) { return lmp->input->variable->compute_equal(expr); }
  LAMMPS_NS::Atom *atom() { return lmp->atom; }
  LAMMPS_NS::LAMMPS *lmp;
};

// run the commands and return the error text LAMMPS raised ("" if none)
inline std::string error_of(const std::vector<std::string> &lines)
{
  Lammps L;
  try {
    L.cmds(lines);
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

}    // namespace SPHDEMTest

#endif
