# The benchmark suites of issue 7 (examples/benchmarks) in their --quick modes: smoke tests that
# assert what does not depend on the machine (neighbour counts, convergence of the errors), never
# a speed. Speeds come from the full runs (examples/benchmarks/README.md).
# Included from unittest/CMakeLists.txt (SPHDEM_TEST_ENV, SPHDEM_PYTHON).
set(_bench_src "${CMAKE_SOURCE_DIR}/examples/benchmarks")
set(_bench_work "${CMAKE_BINARY_DIR}/bench")
file(MAKE_DIRECTORY "${_bench_work}/sph_throughput")

# sph_throughput: every case (plain and /omp style, 1-2 threads, 1-2 ranks, sizes, the pair
# zero memory baseline) runs, and the half-list neighbour count is the lattice's 18 per atom
add_test(NAME bench.sph_throughput.quick
  COMMAND ${SPHDEM_PYTHON} "${_bench_src}/sph_throughput/run_bench.py" --quick --check
          --lmp "${CMAKE_BINARY_DIR}/lmp" --out "${_bench_work}/sph_throughput"
  WORKING_DIRECTORY "${_bench_work}/sph_throughput")
set_tests_properties(bench.sph_throughput.quick PROPERTIES LABELS "bench;sph" TIMEOUT 300
  PROCESSORS 2 ENVIRONMENT "${SPHDEM_TEST_ENV}")

# dem_throughput: dem/latticebond/omp on 2 threads gives the 1-thread result (breaks identical)
include("${_bench_src}/dem_throughput/bench.cmake")

# accuracy against cost: every code and option converges on the three problems
include("${_bench_src}/accuracy/bench.cmake")
