// LAMMPS-in-the-loop tests of pair sph/quintic/viscous (filled in below)
#include "lammps_fixture.h"
#include <gtest/gtest.h>
TEST(SPHPair, Placeholder)
{
  SUCCEED();
}
