# SPHDEM tests, run through ctest:
#   physics/   pure unit tests of the header-only physics (no LAMMPS)
#   lammps/    LAMMPS-in-the-loop tests: a LAMMPS instance runs a tiny deck, results checked
#   decks      example decks through build/lmp, on 1 and 2 MPI ranks
find_package(GTest REQUIRED)
include(GoogleTest)
# -DSPHDEM_SANITIZE=ON: the test programs with ASan + UBSan too (cmake/SPHDEMSanitize.cmake)
include(${CMAKE_SOURCE_DIR}/cmake/SPHDEMSanitize.cmake)
sphdem_sanitize_directory()

# --- pure physics -----------------------------------------------------------------------------
foreach(t kernel_quintic sph_operators repro_sum)
  add_executable(test_${t} test_${t}.cpp)
  target_link_libraries(test_${t} PRIVATE sphdem_physics GTest::gtest_main)
  target_include_directories(test_${t} PRIVATE "${CMAKE_SOURCE_DIR}/src/SPHDEM")
  gtest_discover_tests(test_${t} TEST_PREFIX "physics." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endforeach()

# --- LAMMPS in the loop -----------------------------------------------------------------------
set(SPHDEM_TEST_ENV
  "LAMMPS_PLUGIN_PATH=${SPHDEM_PLUGIN_DIR}"
  "LD_LIBRARY_PATH=${LAMMPS_BINARY_DIR}"
  "OMP_NUM_THREADS=1"
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
  "OMPI_MCA_rmaps_base_oversubscribe=1"
  ${SPHDEM_SANITIZE_ENV})

foreach(t plugin sph_pair dem coupled fuzz omp rheology)
  add_executable(test_lammps_${t} test_lammps_${t}.cpp lammps_test_main.cpp)
  target_link_libraries(test_lammps_${t} PRIVATE lammps lammps_shared sphdem_physics GTest::gtest)
  target_include_directories(test_lammps_${t} PRIVATE "${CMAKE_SOURCE_DIR}/src/SPHDEM")
  add_dependencies(test_lammps_${t} sphdemplugin)
  # the power-law tests carry the label rheology (one label: a list does not pass through)
  set(_label lammps)
  if(t STREQUAL "rheology")
    set(_label rheology)
  endif()
  gtest_discover_tests(test_lammps_${t} TEST_PREFIX "lammps." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${_label}" ENVIRONMENT "${SPHDEM_TEST_ENV}"
                       DISCOVERY_MODE PRE_TEST)
endforeach()

# sphdem_var_args(<out> k v ...): the deck arguments -var k v ... of a list of names and values
function(sphdem_var_args out)
  set(vars)
  list(LENGTH ARGN nv)
  if(nv GREATER 0)
    math(EXPR last "${nv} - 1")
    foreach(k RANGE 0 ${last} 2)
      math(EXPR kv "${k} + 1")
      list(GET ARGN ${k} key)
      list(GET ARGN ${kv} val)
      list(APPEND vars -var ${key} ${val})
    endforeach()
  endif()
  set(${out} ${vars} PARENT_SCOPE)
endfunction()

# sphdem_launch(<out> np): build/lmp on np MPI ranks
function(sphdem_launch out np)
  if(np EQUAL 1)
    set(${out} "${CMAKE_BINARY_DIR}/lmp" PARENT_SCOPE)
  else()
    set(${out} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} ${MPIEXEC_PREFLAGS}
               "${CMAKE_BINARY_DIR}/lmp" PARENT_SCOPE)
  endif()
endfunction()

# --- example decks through build/lmp on 1 and 2 MPI ranks ------------------------------------
# sphdem_deck_test(NAME <name> DIR <examples/...> INPUT <in.file> [VARS k v ...] [NPS 1 2]
#                  [CHECK <cmd...>] [COMPARE <file>] [LABELS ...])
# Runs the deck in build/decks/<name>_np<N>/ for each rank count; CHECK runs there after the
# deck; COMPARE checks that <file> (a sorted text dump) agrees between the rank counts to
# 1e-10 relative.
function(sphdem_deck_test)
  cmake_parse_arguments(D "ALLOW_WARNINGS" "NAME;DIR;INPUT;COMPARE;COMPARE_COLS" "VARS;NPS;CHECK;LABELS" ${ARGN})
  # atom_style hybrid sphere sph always warns that it has per-type and per-atom masses
  set(fail_regex "ERROR|WARNING")
  if(D_ALLOW_WARNINGS)
    set(fail_regex "ERROR")
  endif()
  if(NOT D_NPS)
    set(D_NPS 1 2)
  endif()
  sphdem_var_args(vars ${D_VARS})
  set(fixtures)
  foreach(np ${D_NPS})
    set(work "${CMAKE_BINARY_DIR}/decks/${D_NAME}_np${np}")
    file(MAKE_DIRECTORY "${work}")
    sphdem_launch(launch ${np})
    add_test(NAME deck.${D_NAME}.np${np}
             COMMAND ${launch} -in "${CMAKE_SOURCE_DIR}/${D_DIR}/${D_INPUT}" -log log.lammps
                     -var srcdir "${CMAKE_SOURCE_DIR}/${D_DIR}" ${vars}
             WORKING_DIRECTORY "${work}")
    set_tests_properties(deck.${D_NAME}.np${np} PROPERTIES
      ENVIRONMENT "${SPHDEM_TEST_ENV}" LABELS "deck;${D_LABELS}" FIXTURES_SETUP ${D_NAME}_np${np}
      FAIL_REGULAR_EXPRESSION "${fail_regex}")
    list(APPEND fixtures ${D_NAME}_np${np})
    if(D_CHECK)
      add_test(NAME deck.${D_NAME}.np${np}.check COMMAND ${D_CHECK} WORKING_DIRECTORY "${work}")
      set_tests_properties(deck.${D_NAME}.np${np}.check PROPERTIES
        FIXTURES_REQUIRED ${D_NAME}_np${np} LABELS "deck;${D_LABELS}")
    endif()
  endforeach()
  if(D_COMPARE)
    set(files)
    foreach(np ${D_NPS})
      list(APPEND files "${CMAKE_BINARY_DIR}/decks/${D_NAME}_np${np}/${D_COMPARE}")
    endforeach()
    set(colarg)
    if(D_COMPARE_COLS)
      set(colarg --cols ${D_COMPARE_COLS})
    endif()
    add_test(NAME deck.${D_NAME}.ranks_agree
             COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/compare_dumps.py --rtol 1e-10 ${colarg} ${files})
    set_tests_properties(deck.${D_NAME}.ranks_agree PROPERTIES
      FIXTURES_REQUIRED "${fixtures}" LABELS "deck;mpi;${D_LABELS}")
  endif()
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/decks.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/rheology.cmake)

# --- LAMMPS's Python module with the SPHDEM styles --------------------------------------------
add_test(NAME python.module COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_python_module.py)
set_tests_properties(python.module PROPERTIES LABELS "python"
  ENVIRONMENT "${SPHDEM_TEST_ENV};PYTHONPATH=${SPHDEM_PYTHON_DIR}")
add_test(NAME python.predcorr_order COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_predcorr_order.py)
set_tests_properties(python.predcorr_order PROPERTIES LABELS "python;sph"
  ENVIRONMENT "${SPHDEM_TEST_ENV};PYTHONPATH=${SPHDEM_PYTHON_DIR}")

# --- cmake --install ---------------------------------------------------------------------------
add_test(NAME install.prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install.prefix PROPERTIES LABELS "install"
  ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# --- the application decks (boudinage, hydrofracture): reduced sweeps with their trend checks --
include(${CMAKE_CURRENT_SOURCE_DIR}/applications.cmake)

# --- the in-tree (regular LAMMPS package) build mode: configure + compile our sources -----------
include(${CMAKE_CURRENT_SOURCE_DIR}/intree.cmake)

# --- the Python analysis package and the tutorials ---------------------------------------------
include(${CMAKE_SOURCE_DIR}/python/tests.cmake)

# --- robustness (issue 8): restarts, rank counts, load balance, data files, sanitizers ---------
include(${CMAKE_CURRENT_SOURCE_DIR}/robustness.cmake)

# --- issue 9: global outputs of fix sph/predcorr, the OVITO example, Getting started ----------
include(${CMAKE_CURRENT_SOURCE_DIR}/getting_started.cmake)

# --- issue 8: the stability map and the long runs (quick versions) ----------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/stability.cmake)

# --- fix stability/guard: speed and Mach bounds ------------------------------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/guard.cmake)

# --- issue 7: the benchmark suites in their quick (smoke) modes --------------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/benchmarks.cmake)

# --- issue 17: the same initial state on 1, 2, 4 and 8 ranks ----------------------------------
include(${CMAKE_CURRENT_SOURCE_DIR}/reproducibility.cmake)
