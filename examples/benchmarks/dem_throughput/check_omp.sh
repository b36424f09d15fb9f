#!/usr/bin/env bash
# pair dem/latticebond/omp on 1 rank and 2 threads (-sf omp -pk omp 2) against the plain style
# on 1 thread, on the robustness DEM deck (unittest/robustness/in.dem: a bonded packing pulled
# to failure, undamped and damped): the threads sum per-thread force copies, so only the order
# of additions differs. Checks: the same breaks (step and IDs) and bond counts, and the final
# positions, velocities and forces to 1e-10 relative (unittest/compare_dumps.py).
#   examples/benchmarks/dem_throughput/check_omp.sh [build-dir] [work-dir]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
work=${2:-$(mktemp -d)}
py=${SPHDEM_PYTHON:-/usr/bin/python3}
mkdir -p "$work"
cd "$work"
fail=0
for zeta in 0 0.3; do
  for mode in serial omp2; do
    mkdir -p $mode.$zeta
    if [ $mode = serial ]; then args=(); nt=1; else args=(-sf omp -pk omp 2); nt=2; fi
    (cd $mode.$zeta && OMP_NUM_THREADS=$nt "$build/lmp" -in "$root/unittest/robustness/in.dem" \
        -var zeta $zeta -var nsteps 400 -log log.lammps -screen none "${args[@]}")
  done
  grep -q "dem/latticebond/omp" omp2.$zeta/log.lammps || { echo "FAIL zeta $zeta: no /omp style"; fail=1; }
  nb=$(grep -vc '^#' serial.$zeta/breaks.dat || true)
  if ! cmp -s <(awk '!/^#/{print $1, $3, $4}' serial.$zeta/breaks.dat) \
              <(awk '!/^#/{print $1, $3, $4}' omp2.$zeta/breaks.dat); then
    echo "FAIL zeta $zeta: the breaks differ"; fail=1
  fi
  if ! cmp -s <(awk '{print $1, $2, $3}' serial.$zeta/state.dat) \
              <(awk '{print $1, $2, $3}' omp2.$zeta/state.dat); then
    echo "FAIL zeta $zeta: the bond counts differ"; fail=1
  fi
  "$py" "$root/unittest/compare_dumps.py" --rtol 1e-10 serial.$zeta/final.dump \
      omp2.$zeta/final.dump || fail=1
  echo "zeta $zeta: $nb breaks"
done
[ $fail = 0 ] && echo "dem/latticebond/omp: 2 threads match 1 thread"
exit $fail
