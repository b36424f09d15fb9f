#!/usr/bin/env bash
# The flagship example, run by 'cmake/bootstrap.sh example': the pure-shear validation of
# KAU13 sec. 3 on the CI-sized grid (2 viscosities x 3 differential stresses, N = 20). It prints
# the recovered viscosity of every run and the fits, and writes the Fig. 4-6 style plots to
# build/flagship/. The full paper grid: examples/pure_shear/sweep.py --grid paper.
set -euo pipefail
build=${1:-$(cd "$(dirname "$0")/.." && pwd)/build}
src=$(cd "$(dirname "$0")" && pwd)
out="$build/flagship"
mkdir -p "$out"
py=/usr/bin/python3; [ -x "$py" ] || py=python3
"$py" "$src/pure_shear/sweep.py" --grid ci --N 20 --jobs "$(nproc 2>/dev/null || echo 2)" \
    --lmp "$build/lmp" --out "$out/pure_shear" --check
echo "flagship example done: CSV and plots in $out/pure_shear"
