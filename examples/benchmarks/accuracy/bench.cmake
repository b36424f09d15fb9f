# The accuracy-against-cost benchmark of issue 7 (examples/benchmarks/accuracy), quick version.
# Include from unittest/CMakeLists.txt (it uses SPHDEM_PYTHON and SPHDEM_TEST_ENV from there):
#
#   include(${CMAKE_SOURCE_DIR}/examples/benchmarks/accuracy/bench.cmake)
#
# bench.accuracy.quick runs run_bench.py --quick --check: every code and option (ours: full and
# Morris viscosity, paper and Adami walls; LAMMPS SPH sph/taitwater/morris; LAMMPS RHEO quintic,
# solid and interface/reconstruct walls) on plane Poiseuille and Couette from rest (N = 10, 20)
# and the Taylor-Green vortex (16, 32 per period), one LAMMPS process at a time, 1 repeat. It
# asserts physics, not speed:
#   - the relative L2 velocity error at the fixed time decreases from the coarser to the finer
#     resolution for every code/option/problem;
#   - every error is below its bound in BOUNDS of run_bench.py. The bounds are the errors
#     measured with this deck set (deterministic on one rank), times a slack for compiler and
#     libm round-off, and each is justified there against the known order of the method
#     (first order for walls of plain particles, second for Adami walls and the periodic vortex).
# 48 LAMMPS runs, 27 s on the 2-core development machine (42 s under load); the timings it
# prints are no claim.
if(NOT SPHDEM_PYTHON)
  find_program(SPHDEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
endif()
add_test(NAME bench.accuracy.quick
  COMMAND ${SPHDEM_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/run_bench.py
          --quick --check --lmp ${CMAKE_BINARY_DIR}/lmp
          --out ${CMAKE_BINARY_DIR}/bench/accuracy_quick)
set_tests_properties(bench.accuracy.quick PROPERTIES LABELS "bench"
  ENVIRONMENT "${SPHDEM_TEST_ENV}" PROCESSORS 1 TIMEOUT 600)
