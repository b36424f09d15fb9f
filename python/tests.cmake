# ctest registration of the Python analysis package (python/sphdem) and the tutorials
# (python/tutorials). Included from the top-level CMakeLists.txt, best after
# add_subdirectory(unittest) inside if(SPHDEM_BUILD_TESTS):
#
#   include(${CMAKE_SOURCE_DIR}/python/tests.cmake)
#
#   python.sphdem.<module>   unit tests of the package on synthetic dumps and records (no LAMMPS)
#   python.tutorial.scene    a coupled scene built and checked through LAMMPS's Python module
#   python.tutorial.sweep    the pure-shear sweep run in-process (tiny grid, ~10-15 s)
#
#   ctest --test-dir build -L python
if(DEFINED SPHDEM_BUILD_TESTS AND NOT SPHDEM_BUILD_TESTS)
  return()
endif()
enable_testing()

# defaults for what the top-level CMakeLists.txt and unittest/CMakeLists.txt define, so that
# this file also works when included before them (SPHDEM_TEST_ENV is set in the unittest/
# directory scope, which the top level does not see: keep this copy in step with it)
if(NOT SPHDEM_PYTHON)
  find_program(SPHDEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT SPHDEM_PYTHON)
    find_program(SPHDEM_PYTHON NAMES python3)
  endif()
endif()
if(NOT DEFINED SPHDEM_PYTHON_DIR)
  set(SPHDEM_PYTHON_DIR "${CMAKE_BINARY_DIR}/python")
endif()
if(NOT DEFINED SPHDEM_TEST_ENV)
  set(SPHDEM_TEST_ENV
    "LAMMPS_PLUGIN_PATH=${CMAKE_BINARY_DIR}/plugins"
    "LD_LIBRARY_PATH=${LAMMPS_BINARY_DIR}"
    "OMP_NUM_THREADS=1"
    "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    "OMPI_MCA_rmaps_base_oversubscribe=1")
endif()

set(_sphdem_py_src "${CMAKE_SOURCE_DIR}/python")
set(_sphdem_py_work "${CMAKE_BINARY_DIR}/python_tests")

# --- the analysis package: one ctest per test module, run from the build tree (the tests write
# only to temporary directories; no byte code is written into the source tree) ---------------
file(MAKE_DIRECTORY "${_sphdem_py_work}/sphdem")
foreach(_m dump records clusters strain crack profiles plot stats runs)
  add_test(NAME python.sphdem.${_m}
           COMMAND ${SPHDEM_PYTHON} -m unittest -v test_${_m}
           WORKING_DIRECTORY "${_sphdem_py_work}/sphdem")
  set_tests_properties(python.sphdem.${_m} PROPERTIES LABELS "python" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${_sphdem_py_src}:${_sphdem_py_src}/tests;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
endforeach()

# --- the tutorials: LAMMPS's Python module with the SPHDEM plugin, as python.module -----------
foreach(_t scene sweep)
  file(MAKE_DIRECTORY "${_sphdem_py_work}/tutorial_${_t}")
  add_test(NAME python.tutorial.${_t}
           COMMAND ${SPHDEM_PYTHON} ${_sphdem_py_src}/tutorials/tutorial_${_t}.py
           WORKING_DIRECTORY "${_sphdem_py_work}/tutorial_${_t}")
  set_tests_properties(python.tutorial.${_t} PROPERTIES LABELS "python" TIMEOUT 300
    ENVIRONMENT "${SPHDEM_TEST_ENV};PYTHONPATH=${SPHDEM_PYTHON_DIR}:${_sphdem_py_src};PYTHONDONTWRITEBYTECODE=1")
endforeach()
