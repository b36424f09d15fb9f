# Issue 9: the thermo outputs of fix sph/predcorr, the viewer-ready example examples/ovito_output
# and README.md's "Getting started" run from a fresh clone. Included from
# unittest/CMakeLists.txt, after SPHDEM_TEST_ENV and sphdem_deck_test are defined.

# --- fix sph/predcorr's global vector against independent values (gtest, 1 and 2 ranks) ------
add_executable(test_lammps_outputs ${CMAKE_CURRENT_LIST_DIR}/test_lammps_outputs.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/lammps_test_main.cpp)
target_link_libraries(test_lammps_outputs PRIVATE lammps lammps_shared sphdem_physics GTest::gtest)
target_include_directories(test_lammps_outputs PRIVATE "${CMAKE_SOURCE_DIR}/src/SPHDEM")
add_dependencies(test_lammps_outputs sphdemplugin)
# one label only: PROPERTIES is a flat list, so a second label would eat the ENVIRONMENT key
gtest_discover_tests(test_lammps_outputs TEST_PREFIX "lammps." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS "lammps" ENVIRONMENT "${SPHDEM_TEST_ENV}"
                     DISCOVERY_MODE PRE_TEST)
# the same tests on 2 ranks: the reductions over ranks (the references are LAMMPS's own)
add_test(NAME lammps.Outputs.np2
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS}
                 $<TARGET_FILE:test_lammps_outputs>)
set_tests_properties(lammps.Outputs.np2 PROPERTIES LABELS "lammps;mpi"
                     ENVIRONMENT "${SPHDEM_TEST_ENV}")

# --- examples/ovito_output on 1 and 2 ranks; analyse.py --check compares its outputs ----------
# (dump columns, nbond against the bond and break logs, the thermo values against the dump)
if(COMMAND sphdem_deck_test)
  sphdem_deck_test(NAME ovito_output DIR examples/ovito_output INPUT in.ovito_output
    ALLOW_WARNINGS
    CHECK ${SPHDEM_PYTHON} ${CMAKE_SOURCE_DIR}/examples/ovito_output/analyse.py --check
    LABELS coupled)
endif()

# --- README.md "Getting started", run in order in a fresh clone of this repository's HEAD -------
# (committed files only; the LAMMPS cache of this build is reused, so LAMMPS is not rebuilt)
add_test(NAME install.getting_started
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/test_getting_started.sh "${CMAKE_SOURCE_DIR}")
set_tests_properties(install.getting_started PROPERTIES LABELS "install" TIMEOUT 900
  PASS_REGULAR_EXPRESSION "1 passed, 0 failed"
  ENVIRONMENT "SPHDEM_CACHE_DIR=${SPHDEM_CACHE_DIR};SPHDEM_LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR};OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
