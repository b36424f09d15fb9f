#!/usr/bin/env bash
# DEM throughput, SPHDEM against LAMMPS BPM on the same bonded packing, side by side on this
# machine: the median of 3 runs of each, atom-steps per second on 1 MPI rank, 1 thread.
#   examples/benchmarks/dem_throughput/run_bench.sh [build-dir] [nx ny nsteps]
# OMP_THREADS="1 2" adds pair dem/latticebond/omp (-sf omp -pk omp N) at those thread counts
# (rows sphdem_ompN).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=$(cd "${1:-$here/../../../build}" && pwd)
nx=${2:-100}; ny=${3:-60}; nsteps=${4:-2000}
work=$(mktemp -d)
cd "$work"
export OMP_NUM_THREADS=1
echo "code,atoms,steps,loop_s_median,atom_steps_per_s" > dem_throughput.csv
# bench NAME CODE [LAMMPS ARGS]: one CSV row, the median of 3 runs
bench() {
  local name=$1 code=$2
  shift 2
  local times=()
  for rep in 1 2 3; do
    "$build/lmp" -in "$here/in.dem_throughput" -var code $code -var nx $nx -var ny $ny \
        -var nsteps $nsteps -log log.$name.$rep -screen none "$@"
    times+=("$(grep 'Loop time' log.$name.$rep | tail -1 | awk '{print $4}')")
  done
  local natoms med rate
  natoms=$(grep 'Loop time' log.$name.1 | tail -1 | awk '{print $(NF-1)}')
  med=$(printf '%s\n' "${times[@]}" | sort -g | sed -n 2p)
  rate=$(awk -v n=$natoms -v s=$nsteps -v t=$med 'BEGIN{printf "%.4g", n*s/t}')
  echo "$name,$natoms,$nsteps,$med,$rate" >> dem_throughput.csv
}
for code in sphdem bpm; do
  bench $code $code
done
for nt in ${OMP_THREADS:-}; do
  OMP_NUM_THREADS=$nt bench sphdem_omp$nt sphdem -sf omp -pk omp $nt
done
cat dem_throughput.csv
cp dem_throughput.csv "$here/" 2>/dev/null || true
