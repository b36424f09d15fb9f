# Robustness tests (issue 8), included from unittest/CMakeLists.txt. Decks in robustness/, one per
# scenario family (in.sph, in.dem, in.coupled) plus in.imbalance, run through build/lmp in
# build/robustness/<test>/; robustness/compare_runs.py compares their final.dump (per-atom x, v,
# rho or bond count, written with 17 digits), state.dat (global numbers: bond counts, wall
# position and load, kinetic energy) and breaks.dat (bond-break records).
#   parallel consistency  1, 2 and 4 ranks and 2 OpenMP threads agree to 1e-10       (mpi)
#   restart fidelity      N/2 + write_restart + read_restart (a new LAMMPS) + N/2 against N
#                         steps, on 1 and 2 ranks: to 1e-12 with the decks' settings, and
#                         bitwise with reneighbouring every step and no atom sorting    (restart)
#   load imbalance        balance shift and rcb (comm_style tiled) on 2 ranks = 1 rank  (mpi)
#   data files            write_data / read_data round trip (gtest, 1 and 2 ranks)
#   sanitizers            -DSPHDEM_SANITIZE=ON only                                     (sanitize)
# Labels: robustness, plus mpi / restart / sanitize and the family (sph, dem, coupled).
include_guard(GLOBAL)
set(_rb_src ${CMAKE_CURRENT_SOURCE_DIR}/robustness)
set(_rb_work ${CMAKE_BINARY_DIR}/robustness)
set(_rb_compare ${SPHDEM_PYTHON} ${_rb_src}/compare_runs.py)

# sphdem_rb_run(NAME <test> DECK <in.file> [NP n] [VARS k v ...] [FLAGS ...] [THREADS n]
#               [REQUIRES <test> ...] [LABELS ...] [ALLOW_WARNINGS])
# One LAMMPS run of robustness/<deck> in build/robustness/<test>/ on NP ranks; the test is
# also the fixture <test> for the comparisons that read its files.
function(sphdem_rb_run)
  cmake_parse_arguments(R "ALLOW_WARNINGS" "NAME;DECK;NP;THREADS" "VARS;FLAGS;REQUIRES;LABELS" ${ARGN})
  if(NOT R_NP)
    set(R_NP 1)
  endif()
  set(work "${_rb_work}/${R_NAME}")
  file(MAKE_DIRECTORY "${work}")
  sphdem_launch(launch ${R_NP})
  sphdem_var_args(vars ${R_VARS})
  set(env ${SPHDEM_TEST_ENV})
  if(R_THREADS)
    list(FILTER env EXCLUDE REGEX "^OMP_NUM_THREADS=")
    list(APPEND env "OMP_NUM_THREADS=${R_THREADS}")
  endif()
  # atom_style hybrid sphere sph always warns that it has per-type and per-atom masses
  set(fail_regex "ERROR|WARNING")
  if(R_ALLOW_WARNINGS)
    set(fail_regex "ERROR")
  endif()
  set(labels robustness ${R_LABELS})
  if(R_NP GREATER 1)
    list(APPEND labels mpi)
  endif()
  add_test(NAME ${R_NAME}
           COMMAND ${launch} ${R_FLAGS} -in "${_rb_src}/${R_DECK}" -log log.lammps
                   -var srcdir "${_rb_src}" ${vars}
           WORKING_DIRECTORY "${work}")
  set_tests_properties(${R_NAME} PROPERTIES ENVIRONMENT "${env}" LABELS "${labels}"
    FIXTURES_SETUP ${R_NAME} FAIL_REGULAR_EXPRESSION "${fail_regex}" PROCESSORS ${R_NP})
  if(R_REQUIRES)
    set_tests_properties(${R_NAME} PROPERTIES FIXTURES_REQUIRED "${R_REQUIRES}")
  endif()
endfunction()

# sphdem_rb_compare(NAME <test> RUNS <test> ... [ARGS ...] [LABELS ...])
# compare_runs.py ARGS on the work directories of the RUNS (the first is the reference)
function(sphdem_rb_compare)
  cmake_parse_arguments(C "" "NAME" "RUNS;ARGS;LABELS" ${ARGN})
  set(dirs)
  foreach(r ${C_RUNS})
    list(APPEND dirs "${_rb_work}/${r}")
  endforeach()
  add_test(NAME ${C_NAME} COMMAND ${_rb_compare} ${C_ARGS} ${dirs})
  set_tests_properties(${C_NAME} PROPERTIES FIXTURES_REQUIRED "${C_RUNS}"
    LABELS "robustness;${C_LABELS}")
endfunction()

# sphdem_rb_restart(FAMILY <f> TAG <t> NP n REF <whole-run test> RTOL r [VARS ...] [LABELS ...])
# <f>.<t>_first.npN (N/2 steps, write_restart), <f>.<t>_second.npN (read_restart in a new
# LAMMPS, N/2 steps) and the comparison <f>.<t>.npN with the unbroken run REF
function(sphdem_rb_restart)
  cmake_parse_arguments(S "ALLOW_WARNINGS" "FAMILY;TAG;NP;REF;RTOL;MINBREAKS" "VARS;LABELS" ${ARGN})
  set(warn)
  if(S_ALLOW_WARNINGS)
    set(warn ALLOW_WARNINGS)
  endif()
  set(first robustness.${S_FAMILY}.${S_TAG}_first.np${S_NP})
  set(second robustness.${S_FAMILY}.${S_TAG}_second.np${S_NP})
  sphdem_rb_run(NAME ${first} DECK in.${S_FAMILY} NP ${S_NP} ${warn}
    VARS mode first ${S_VARS} LABELS restart ${S_LABELS})
  sphdem_rb_run(NAME ${second} DECK in.${S_FAMILY} NP ${S_NP} ${warn} REQUIRES ${first}
    VARS mode second rfile ${_rb_work}/${first}/restart.bin ${S_VARS} LABELS restart ${S_LABELS})
  set(mb)
  if(S_MINBREAKS)
    set(mb --min-breaks ${S_MINBREAKS})
  endif()
  sphdem_rb_compare(NAME robustness.${S_FAMILY}.${S_TAG}.np${S_NP} RUNS ${S_REF} ${first} ${second}
    ARGS --rtol ${S_RTOL} ${mb} --restart LABELS "restart;${S_LABELS}")
  if(S_NP GREATER 1)
    set_property(TEST robustness.${S_FAMILY}.${S_TAG}.np${S_NP} APPEND PROPERTY LABELS mpi)
  endif()
endfunction()

# --- the three families: 200 steps on 1, 2, 4 ranks and 2 threads; restarts on 1 and 2 ranks ---
# minimum number of bond breaks the DEM comparisons demand (the deck breaks 38 bonds in its
# first half and 83 in its second)
set(_rb_minbreaks_sph 0)
set(_rb_minbreaks_dem 100)
set(_rb_minbreaks_coupled 0)
foreach(fam sph dem coupled)
  set(warn)
  if(fam STREQUAL "coupled")
    set(warn ALLOW_WARNINGS)
  endif()
  set(mb ${_rb_minbreaks_${fam}})
  # parallel consistency. The thread run uses '-sf omp -pk omp 2': LAMMPS builds the neighbour
  # lists with 2 threads and runs the /omp variants of its own fixes (nve, gravity) and of
  # pair sph/quintic/viscous and dem/latticebond (also under hybrid/overlay); sph-dem/coupled
  # has no /omp variant and runs serially on those lists.
  set(runs)
  foreach(np 1 2 4)
    sphdem_rb_run(NAME robustness.${fam}.run.np${np} DECK in.${fam} NP ${np} ${warn} LABELS ${fam})
    list(APPEND runs robustness.${fam}.run.np${np})
  endforeach()
  sphdem_rb_run(NAME robustness.${fam}.run.omp2 DECK in.${fam} THREADS 2 FLAGS -sf omp -pk omp 2
    ${warn} LABELS ${fam})
  list(APPEND runs robustness.${fam}.run.omp2)
  sphdem_rb_compare(NAME robustness.${fam}.ranks_agree RUNS ${runs}
    ARGS --rtol 1e-10 --min-breaks ${mb} LABELS "mpi;${fam}")
  if(fam STREQUAL "dem")
    # the same bonds break at the same steps (the project's own break comparison too)
    set(bf)
    foreach(r ${runs})
      list(APPEND bf ${_rb_work}/${r}/breaks.dat)
    endforeach()
    add_test(NAME robustness.dem.breaks_agree
      COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_breaks.py --min-breaks ${mb} ${bf})
    set_tests_properties(robustness.dem.breaks_agree PROPERTIES FIXTURES_REQUIRED "${runs}"
      LABELS "robustness;mpi;dem")
  endif()

  # restart fidelity. The coupled deck integrates its plate with fix sph/predcorr here (demint
  # predcorr); with fix nve (its default) see robustness.coupled.restart_nve below.
  set(rvars)
  if(fam STREQUAL "coupled")
    set(rvars demint predcorr)
  endif()
  foreach(np 1 2)
    set(ref robustness.${fam}.run.np${np})
    if(rvars)
      set(ref robustness.${fam}.run_predcorr.np${np})
      sphdem_rb_run(NAME ${ref} DECK in.${fam} NP ${np} ${warn} VARS ${rvars} LABELS "restart;${fam}")
    endif()
    # as the decks run (neighbour lists rebuilt on demand, atoms sorted): within 1e-12
    sphdem_rb_restart(FAMILY ${fam} TAG restart NP ${np} REF ${ref} RTOL 1e-12 MINBREAKS ${mb}
      VARS ${rvars} LABELS ${fam} ${warn})
    # reneighbouring every step, no sorting: the split run repeats the unbroken one bitwise
    set(xvars check no sort 0 ${rvars})
    sphdem_rb_run(NAME robustness.${fam}.run_exact.np${np} DECK in.${fam} NP ${np} ${warn}
      VARS ${xvars} LABELS "restart;${fam}")
    sphdem_rb_restart(FAMILY ${fam} TAG restart_bitwise NP ${np} REF robustness.${fam}.run_exact.np${np}
      RTOL 0 MINBREAKS ${mb} VARS ${xvars} LABELS ${fam} ${warn})
  endforeach()
endforeach()

# Known, documented limits of a restart (not state lost by the restart: the same happens when a
# run is split into two 'run' commands of one LAMMPS). At the setup of the continued run LAMMPS
# recomputes the forces, and fix nve takes its first half kick from them:
#  - damped DEM (zeta): the dashpot sees full-step velocities where the unbroken run saw
#    half-step ones (doc/pair_dem_latticebond.rst);
#  - the coupled deck as the examples run it (plate on fix nve beside the fluid on fix
#    sph/predcorr): the plate's contacts see the fluid at its corrected positions, where the
#    unbroken run saw the predicted ones.
# Measured (1 rank, column-relative): positions 3e-8 / 2e-9, velocities 1.9e-4 / 2.3e-5. These
# tests hold them at 1e-3, which catches lost wall or bond state (1e-2 and more); subtler losses
# (a fix sph/predcorr that restarts its rates: 3e-7) are for the 1e-12 and bitwise tests above.
sphdem_rb_run(NAME robustness.dem.run_damped.np1 DECK in.dem VARS zeta 0.3 LABELS "restart;dem")
sphdem_rb_restart(FAMILY dem TAG restart_damped NP 1 REF robustness.dem.run_damped.np1 RTOL 1e-3
  MINBREAKS 50 VARS zeta 0.3 LABELS dem)
sphdem_rb_restart(FAMILY coupled TAG restart_nve NP 1 REF robustness.coupled.run.np1 RTOL 1e-3
  LABELS coupled ALLOW_WARNINGS)

# --- load imbalance: a DEM block beside fluid, balanced on 2 ranks, agrees with 1 rank --------
sphdem_rb_run(NAME robustness.imbalance.none.np1 DECK in.imbalance ALLOW_WARNINGS LABELS coupled)
foreach(bal shift rcb)
  sphdem_rb_run(NAME robustness.imbalance.${bal}.np2 DECK in.imbalance NP 2 VARS bal ${bal}
    ALLOW_WARNINGS LABELS coupled)
endforeach()
sphdem_rb_compare(NAME robustness.imbalance.ranks_agree
  RUNS robustness.imbalance.none.np1 robustness.imbalance.shift.np2 robustness.imbalance.rcb.np2
  ARGS --rtol 1e-10 LABELS "mpi;coupled")
add_test(NAME robustness.imbalance.balanced
  COMMAND ${SPHDEM_PYTHON} ${_rb_src}/check_balance.py --min-initial 1.2 --max-final 1.1
          ${_rb_work}/robustness.imbalance.shift.np2 ${_rb_work}/robustness.imbalance.rcb.np2)
set_tests_properties(robustness.imbalance.balanced PROPERTIES LABELS "robustness;mpi;coupled"
  FIXTURES_REQUIRED "robustness.imbalance.shift.np2;robustness.imbalance.rcb.np2")

# --- write_data / read_data (gtest, LAMMPS in the loop), on 1 and 2 ranks ----------------------
add_executable(test_lammps_datafile robustness/test_lammps_datafile.cpp lammps_test_main.cpp)
target_link_libraries(test_lammps_datafile PRIVATE lammps lammps_shared sphdem_physics GTest::gtest)
target_include_directories(test_lammps_datafile PRIVATE "${CMAKE_SOURCE_DIR}/src/SPHDEM"
                                                        "${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_lammps_datafile sphdemplugin)
# (added one by one: gtest_discover_tests of CMake < 3.28 cannot give a test two labels)
file(MAKE_DIRECTORY "${_rb_work}/datafile")
foreach(t DataFile.HybridSphereSphRoundTrip DataFile.DEMBondsSurviveRoundTrip
          DataFile.DEMBondsSectionErrors LocalOutput.DumpLocalListsTheBreakLog)
  add_test(NAME robustness.${t}
           COMMAND $<TARGET_FILE:test_lammps_datafile> --gtest_filter=${t}
           WORKING_DIRECTORY "${_rb_work}/datafile")
  set_tests_properties(robustness.${t} PROPERTIES LABELS "robustness;lammps;reproducibility"
    ENVIRONMENT "${SPHDEM_TEST_ENV}")
endforeach()
file(MAKE_DIRECTORY "${_rb_work}/datafile_np2")
add_test(NAME robustness.DataFile.np2
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 ${MPIEXEC_PREFLAGS}
                 $<TARGET_FILE:test_lammps_datafile> --gtest_filter=DataFile.*:LocalOutput.*
         WORKING_DIRECTORY "${_rb_work}/datafile_np2")
set_tests_properties(robustness.DataFile.np2 PROPERTIES LABELS "robustness;lammps;mpi;reproducibility"
  ENVIRONMENT "${SPHDEM_TEST_ENV}" PROCESSORS 2)

# --- -DSPHDEM_SANITIZE=ON only: the sanitizers are live (cmake/SPHDEMSanitize.cmake) ------------
# ctest -L sanitize: these checks and every robustness test, all under ASan + UBSan (with the
# option every test that runs LAMMPS does: the gtest programs link the runtime, lmp and python
# get it preloaded). The CI command is 'ctest -L "sanitize|unit|lammps"'.
if(SPHDEM_SANITIZE)
  add_executable(sanitize_selftest robustness/sanitize_selftest.cpp)
  add_test(NAME sanitize.selftest.heap COMMAND sanitize_selftest heap)
  set_tests_properties(sanitize.selftest.heap PROPERTIES LABELS "robustness;sanitize"
    ENVIRONMENT "${SPHDEM_TEST_ENV}"
    PASS_REGULAR_EXPRESSION "ERROR: AddressSanitizer: heap-buffer-overflow.*sanitize_selftest.cpp")
  add_test(NAME sanitize.selftest.ubsan COMMAND sanitize_selftest ubsan)
  set_tests_properties(sanitize.selftest.ubsan PROPERTIES LABELS "robustness;sanitize"
    ENVIRONMENT "${SPHDEM_TEST_ENV}"
    PASS_REGULAR_EXPRESSION "sanitize_selftest.cpp:[0-9]+:[0-9]+: runtime error: signed integer overflow")
  # the plugin that lmp loads carries the instrumentation
  add_test(NAME sanitize.plugin_instrumented
    COMMAND sh -c "nm -D '$<TARGET_FILE:sphdemplugin>' | grep -q __asan_report_load8 && nm -D '$<TARGET_FILE:sphdemplugin>' | grep -q __ubsan_handle_")
  set_tests_properties(sanitize.plugin_instrumented PROPERTIES LABELS "robustness;sanitize")
  get_property(_rb_tests DIRECTORY PROPERTY TESTS)
  foreach(t ${_rb_tests})
    if(t MATCHES "^robustness\\.")
      set_property(TEST ${t} APPEND PROPERTY LABELS sanitize)
    endif()
  endforeach()
endif()
