# dem_throughput: pair dem/latticebond/omp on 2 threads matches the plain style (check_omp.sh).
# Included from unittest/benchmarks.cmake (SPHDEM_TEST_ENV, SPHDEM_PYTHON, _bench_src, _bench_work).
file(MAKE_DIRECTORY "${_bench_work}/dem_throughput")
add_test(NAME bench.dem_throughput.omp_matches_serial
  COMMAND "${_bench_src}/dem_throughput/check_omp.sh" "${CMAKE_BINARY_DIR}"
          "${_bench_work}/dem_throughput"
  WORKING_DIRECTORY "${_bench_work}/dem_throughput")
set_tests_properties(bench.dem_throughput.omp_matches_serial PROPERTIES
  LABELS "bench;dem;omp" TIMEOUT 300 PROCESSORS 2
  ENVIRONMENT "${SPHDEM_TEST_ENV};SPHDEM_PYTHON=${SPHDEM_PYTHON}")
