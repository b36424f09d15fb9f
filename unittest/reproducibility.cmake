# Reproducibility across rank counts (issue 17), included from unittest/CMakeLists.txt. Every
# application deck reads its packing as data (examples/packing/packing.lmp), so its initial state
# (after bonding) is the same on 1, 2, 4 and 8 ranks (8 oversubscribed), bit for bit: each deck
# runs to its initial state with -var initdump (id type x y z radius mass, 17 digits, sorted by
# ID) on each rank count, and the comparison asks for identical files, and for the identical bond
# list (the sorted bond log, bonds.dat). Label: reproducibility (and mpi).
set(_rp_work ${CMAKE_BINARY_DIR}/reproducibility)

# sphdem_rank_runs(NAME <name> DECK <examples/dir/in.file> NPS n ... FILES f ... [VARS k v ...])
# the deck on each rank count in build/reproducibility/<name>_np<n>/, then
# reproducibility.<name>.identical: each of FILES byte-identical to the first run's
function(sphdem_rank_runs)
  cmake_parse_arguments(P "" "NAME;DECK" "VARS;NPS;FILES" ${ARGN})
  get_filename_component(srcdir "${CMAKE_SOURCE_DIR}/${P_DECK}" DIRECTORY)
  sphdem_var_args(vars ${P_VARS})
  set(fixtures)
  set(files)
  foreach(np ${P_NPS})
    set(work "${_rp_work}/${P_NAME}_np${np}")
    file(MAKE_DIRECTORY "${work}")
    sphdem_launch(launch ${np})
    set(t reproducibility.${P_NAME}.np${np})
    add_test(NAME ${t}
             COMMAND ${launch} -in "${CMAKE_SOURCE_DIR}/${P_DECK}" -log log.lammps -screen none
                     -var srcdir "${srcdir}" ${vars}
             WORKING_DIRECTORY "${work}")
    set_tests_properties(${t} PROPERTIES ENVIRONMENT "${SPHDEM_TEST_ENV}"
      LABELS "reproducibility;mpi" FIXTURES_SETUP ${t} FAIL_REGULAR_EXPRESSION "ERROR"
      PROCESSORS 2 TIMEOUT 600)
    list(APPEND fixtures ${t})
    foreach(f ${P_FILES})
      list(APPEND files "${work}/${f}")
    endforeach()
  endforeach()
  list(LENGTH P_FILES nf)
  add_test(NAME reproducibility.${P_NAME}.identical
           COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_identical.py --group ${nf}
                   ${files})
  set_tests_properties(reproducibility.${P_NAME}.identical PROPERTIES
    FIXTURES_REQUIRED "${fixtures}" LABELS "reproducibility;mpi")
endfunction()

# the initial states (after bonding): 1, 2, 4 and 8 ranks
set(_rp_init NPS 1 2 4 8 VARS initdump init.dump)
sphdem_rank_runs(NAME hydrofracture DECK examples/hydrofracture/in.hydrofracture ${_rp_init}
  FILES init.dump bonds.dat)
sphdem_rank_runs(NAME hydrofracture_res2 DECK examples/hydrofracture/in.hydrofracture ${_rp_init}
  res 2 seed 1 FILES init.dump bonds.dat)
sphdem_rank_runs(NAME boudinage DECK examples/boudinage/in.boudinage ${_rp_init}
  FILES init.dump bonds.dat)
sphdem_rank_runs(NAME boudinage_full DECK examples/boudinage/in.boudinage ${_rp_init} nl 8 seed 2
  FILES init.dump bonds.dat)
sphdem_rank_runs(NAME pure_shear DECK examples/pure_shear/in.pure_shear ${_rp_init} N 40
  FILES init.dump)

# --- reproducible yes (issue 17): every pair style and wall of the run with the keyword, the
# robustness decks of the three families agree bit for bit on 1, 2 and 4 ranks and with newton
# off: final positions, velocities and densities (or bond counts), and every break. state.dat
# holds sums over atoms that only thermo reads (kinetic energy, vcm), which depend on the
# decomposition at round-off even when every atom agrees: 1e-13 there. The same decks without
# the keyword differ (robustness.<family>.ranks_agree holds them at 1e-10). OpenMP threads are
# not covered: a thread's share of an atom's forces is summed apart and added to the others'
# (measured: 1 of 1536 DEM values and 8 of 1344 coupled values differ on 2 threads, by 1e-16).
foreach(fam sph dem coupled)
  set(warn)
  if(fam STREQUAL "coupled")
    set(warn ALLOW_WARNINGS)
  endif()
  set(runs)
  foreach(np 1 2 4)
    sphdem_rb_run(NAME reproducibility.${fam}.np${np} DECK in.${fam} NP ${np} ${warn}
      VARS repro yes LABELS "reproducibility;${fam}")
    list(APPEND runs reproducibility.${fam}.np${np})
  endforeach()
  sphdem_rb_run(NAME reproducibility.${fam}.newton_off.np2 DECK in.${fam} NP 2 ${warn}
    VARS repro yes newton off LABELS "reproducibility;${fam}")
  list(APPEND runs reproducibility.${fam}.newton_off.np2)
  set(mb 0)
  if(fam STREQUAL "dem")
    set(mb 100)
  endif()
  sphdem_rb_compare(NAME reproducibility.${fam}.bitwise RUNS ${runs}
    ARGS --rtol 0 --state-rtol 1e-13 --min-breaks ${mb} LABELS "reproducibility;mpi;${fam}")
  # the control: without the keyword the same comparison fails (measured: 109-338 of about 1500
  # values differ between 1 and 2 or 4 ranks, by up to 4e-12), so the decks can tell
  sphdem_rb_compare(NAME reproducibility.${fam}.control
    RUNS robustness.${fam}.run.np1 robustness.${fam}.run.np2 robustness.${fam}.run.np4
    ARGS --rtol 0 --state-rtol 1e-13 LABELS "reproducibility;mpi;${fam}")
  set_tests_properties(reproducibility.${fam}.control PROPERTIES WILL_FAIL TRUE)
endforeach()

# --- the application decks with -var repro yes (issue 17): a hydrofracture run at mu = 0.1,
# where without the keyword the break-through time spreads by 28% over 1, 2 and 4 ranks
# (0.763-1.014 ms, doc/Howto_reproducible.rst), and a reduced boudinage run: on 1, 2 and 4 ranks
# the break log and the final state (id type x y z vx vy [pressure], 17 digits) are
# byte-identical
set(_rp_run NPS 1 2 4 FILES final.dump breaks.dat VARS repro yes finaldump final.dump)
sphdem_rank_runs(NAME hydrofracture_run DECK examples/hydrofracture/in.hydrofracture ${_rp_run}
  mu 0.1)
sphdem_rank_runs(NAME boudinage_run DECK examples/boudinage/in.boudinage ${_rp_run} mu 2)
