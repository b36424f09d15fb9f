#!/usr/bin/env python3
"""Hydrostatic column: pressure against depth, and the wall's load.

    check_hydrostatic.py pressure.dump pwall.dat --H 1e-3 --N 20 [--tol 0.02]

pressure.dump (id, y, time-averaged p) is written by in.hydrostatic; pwall.dat holds the
time-averaged wall load per unit width. Checks, each within --tol relative:
  * the slope -dp/dy of the interior particles (three rows from the wall and from the free
    surface excluded) against rho0 g;
  * the wall pressure against rho0 g H (the weight per unit width of the column);
  * the bottom pressure extrapolated from the interior fit to y = 0 against rho0 g H.
"""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('dump')
    ap.add_argument('pwall')
    ap.add_argument('--H', type=float, default=1e-3)
    ap.add_argument('--N', type=int, default=20)
    ap.add_argument('--rho0', type=float, default=1000.0)
    ap.add_argument('--g', type=float, default=9.81)
    ap.add_argument('--tol', type=float, default=0.02)
    a = ap.parse_args()
    lines = open(a.dump).read().splitlines()
    k = max(i for i, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
    d = np.array([[float(w) for w in l.split()] for l in lines[k + 1:] if l.strip()])
    y, p = d[:, 1], d[:, 2]
    dx = a.H / a.N
    interior = (y > 3 * dx) & (y < a.H - 3 * dx)
    slope, icpt = np.polyfit(y[interior], p[interior], 1)
    rg = a.rho0 * a.g
    pw = float(open(a.pwall).read().split()[0])
    checks = [('slope -dp/dy', -slope, rg), ('wall pressure', pw, rg * a.H), ('p(y=0) from the fit', icpt, rg * a.H)]
    ok = True
    for name, val, ref in checks:
        err = abs(val - ref) / ref
        good = err <= a.tol
        ok &= good
        print(f'{"PASS" if good else "FAIL"}: {name} {val:.6g}, expected {ref:.6g}, relative error {err:.4f} (tol {a.tol})')
    print(f'{int(ok)} passed, {int(not ok)} failed')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
