# Stability map and long runs (examples/stability, issue 8), through build/lmp:
#   stability.map_quick   sweep.py --quick --check: the reduced map of dt against the predicted
#                         limit; asserts that every run at or below the limit is stable and that
#                         no run blows up (every unstable run is caught by fix stability/guard
#                         while its state is finite), apart from the known violations listed in
#                         sweep.py (KNOWN) and examples/stability/README.md
#   stability.long_quick  long_runs.py --quick --check: one long run per family at the limit
#                         (6e4 steps for the Taylor-Green runs, 2.8e4 for the coupled one and 2e4 for the others here, 1e5 in
#                         the full mode): mass, momentum, energy budget, with the known failures
#                         of long_runs.py (KNOWN)
# Included from unittest/CMakeLists.txt (SPHDEM_TEST_ENV, SPHDEM_PYTHON).
set(_stab_src "${CMAKE_SOURCE_DIR}/examples/stability")
set(_stab_work "${CMAKE_BINARY_DIR}/stability")
file(MAKE_DIRECTORY "${_stab_work}/map" "${_stab_work}/long")

add_test(NAME stability.map_quick
  COMMAND ${SPHDEM_PYTHON} "${_stab_src}/sweep.py" --quick --check --jobs 2
          --lmp "${CMAKE_BINARY_DIR}/lmp" --out "${_stab_work}/map"
  WORKING_DIRECTORY "${_stab_work}/map")
add_test(NAME stability.long_quick
  COMMAND ${SPHDEM_PYTHON} "${_stab_src}/long_runs.py" --quick --check --jobs 2
          --lmp "${CMAKE_BINARY_DIR}/lmp" --out "${_stab_work}/long"
  WORKING_DIRECTORY "${_stab_work}/long")
set_tests_properties(stability.map_quick stability.long_quick PROPERTIES
  LABELS "robustness;stability" TIMEOUT 300 PROCESSORS 2 RESOURCE_LOCK sphdem_stability
  ENVIRONMENT "${SPHDEM_TEST_ENV};MPLBACKEND=Agg")

# time-step limits derived from the discrete operators (issue 21, derived_limits.py), through
# LAMMPS's Python module: the predictor-corrector's stability region, the lattice symbols'
# continuum limits, the code's own operator (its Jacobian assembled from pair sph/quintic/viscous)
# against the symbols at the lattice's wave vectors, and the derived limits against measured
# edges (viscous: within 10% below; sound: the 4000-step edge where the growth rates put it;
# examples/pure_shear at N = 8 with plates on velocity Verlet: within 10% below; the damped
# polydisperse DEM lattice: inside the measured bracket; about 55 s)
add_test(NAME stability.derived_limits
  COMMAND ${SPHDEM_PYTHON} "${_stab_src}/test_derived_limits.py")
# (PROCESSORS 2: the bisection's 5 s per run must not be shared with another test's runs)
set_tests_properties(stability.derived_limits PROPERTIES
  LABELS "robustness;stability" TIMEOUT 300 PROCESSORS 2 RESOURCE_LOCK sphdem_stability
  ENVIRONMENT "${SPHDEM_TEST_ENV};PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SPHDEM_LMP=${CMAKE_BINARY_DIR}/lmp")

# pair dem/latticebond limits derived (issue 21): on the free bonded lattice of in.dem_lattice
# (mono- and polydisperse, bond damping 0, 0.3, 1) the derived limit must keep a 2000-step run
# stable at 0.999 of it, and a run at 1.1 times it must go unstable (within 10% below the edge,
# not above it); the same value on 2 ranks and with newton off (check_dem_derived.py, ~12 s)
add_test(NAME stability.dem_derived
  COMMAND ${SPHDEM_PYTHON} "${_stab_src}/check_dem_derived.py" --lmp "${CMAKE_BINARY_DIR}/lmp"
          --out "${_stab_work}/dem_derived"
          --mpiexec "${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 -x LAMMPS_PLUGIN_PATH")
set_tests_properties(stability.dem_derived PROPERTIES
  LABELS "robustness;stability" TIMEOUT 120 PROCESSORS 2
  ENVIRONMENT "${SPHDEM_TEST_ENV}")
