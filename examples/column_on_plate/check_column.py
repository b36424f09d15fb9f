#!/usr/bin/env python3
"""Fluid column on a DEM plate (DEM-type coupling): no penetration, load and hydrostatics.

    check_column.py column.dat pressure.dump [--tol-load 0.01] [--tol-p 0.03]

column.dat: time-averaged wall load, total weight (plate + fluid), the plate's top surface
(highest plate centre + r) and the fluid's lowest surface (lowest fluid centre - r), rho0, g, dx.
"""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('column')
    ap.add_argument('dump')
    ap.add_argument('--tol-load', type=float, default=0.01)
    ap.add_argument('--tol-p', type=float, default=0.03)
    a = ap.parse_args()
    load, weight, ptop, fbot, rho0, g, dx = (float(w) for w in open(a.column).read().split()[:7])
    lines = open(a.dump).read().splitlines()
    k = max(i for i, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
    d = np.array([[float(w) for w in l.split()] for l in lines[k + 1:] if l.strip()])
    y, p = d[:, 1], d[:, 2]
    ylo, yhi = y.min(), y.max()
    inner = (y > ylo + 3 * dx) & (y < yhi - 3 * dx)
    slope = -np.polyfit(y[inner], p[inner], 1)[0]
    checks = [
        ('no penetration: fluid bottom - plate top (m)', fbot - ptop, fbot - ptop > -0.5 * dx),
        ('wall load / total weight', load / weight, abs(load / weight - 1) <= a.tol_load),
        ('interior -dp/dy / (rho0 g)', slope / (rho0 * g), abs(slope / (rho0 * g) - 1) <= a.tol_p),
    ]
    ok = True
    for name, val, good in checks:
        ok &= bool(good)
        print(f'{"PASS" if good else "FAIL"}: {name} = {val:.6g}')
    print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
