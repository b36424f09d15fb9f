#!/usr/bin/env bash
# The flagship example, run by 'cmake/bootstrap.sh example'. Until the pure-shear validation
# exists it is the 2D Taylor-Green vortex: both viscosity forms of pair sph/quintic/viscous,
# kinetic-energy decay against exp(-4 nu k^2 t), a plot per form.
set -euo pipefail
build=${1:-$(cd "$(dirname "$0")/.." && pwd)/build}
src=$(cd "$(dirname "$0")" && pwd)
out="$build/flagship"
mkdir -p "$out"
cd "$out"
py=/usr/bin/python3; [ -x "$py" ] || py=python3
for visc in full morris; do
  "$build/lmp" -in "$src/taylor_green/in.taylor_green" -var N 64 -var visc "$visc" \
      -log "log.taylor_green.$visc" -screen none
  mv ke.dat "ke.$visc.dat"
  "$py" "$src/taylor_green/check_decay.py" "ke.$visc.dat" --nu 1e-6 --L 1e-3 --tol 0.02 \
      --png "taylor_green_$visc.png"
done
echo "flagship example done: logs, data and plots in $out"
