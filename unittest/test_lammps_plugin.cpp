// The plugin is autoloaded from LAMMPS_PLUGIN_PATH and registers every SPHDEM style.
#include "lammps_fixture.h"

#include <gtest/gtest.h>

#include "force.h"
#include "modify.h"

using SPHDEMTest::Lammps;

TEST(Plugin, RegistersStyles)
{
  Lammps L;
  EXPECT_EQ(L.lmp->force->pair_map->count("sph/quintic/viscous"), 1U);
  EXPECT_EQ(L.lmp->modify->fix_map->count("sph/predcorr"), 1U);
}

TEST(Plugin, PairStyleCanBeCreated)
{
  Lammps L;
  L.cmds({"units si", "dimension 2", "atom_style sph", "boundary p p p",
          "region box block 0 1 0 1 -0.1 0.1", "create_box 1 box", "pair_style sph/quintic/viscous",
          "pair_coeff 1 1 1000 10 1e-3 0.1"});
  EXPECT_STREQ(L.lmp->force->pair_style, "sph/quintic/viscous");
}
