#!/usr/bin/env python3
"""Elastic constants of the bonded triangular lattice against the lattice formulas.

    check_elastic.py elastic.dat [--tol 0.01]

elastic.dat (E_2D, nu_2D, K, broken bonds) is written by in.lattice_elastic. MODEL.md sec. 5:
a triangular lattice with nearest-neighbour springs K has E_2D = 2K/sqrt(3), nu_2D = 1/3.
"""
import argparse
import math
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('dat')
    ap.add_argument('--tol', type=float, default=0.01)
    a = ap.parse_args()
    E, nu, K, broken = (float(w) for w in open(a.dat).read().split()[:4])
    checks = [('E_2D', E, 2 * K / math.sqrt(3)), ('nu_2D', nu, 1.0 / 3.0)]
    ok = broken == 0
    print(f'broken bonds: {int(broken)} (must be 0)')
    for name, val, ref in checks:
        err = abs(val - ref) / ref
        good = err <= a.tol
        ok &= good
        print(f'{"PASS" if good else "FAIL"}: {name} = {val:.6g}, lattice formula {ref:.6g}, relative error {err:.4f} (tol {a.tol})')
    print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
