#!/usr/bin/env python3
"""P-wave speed from the standing longitudinal mode of in.lattice_pwave.

    check_pwave.py mode.dat pwave_theory.dat [--tol 0.03]

mode.dat: time and the projection of v_x on sin(k x), which oscillates as cos(omega t).
The zero crossings give the period T; c = Lx / T must match sqrt((lambda+2mu)/rho_A).
"""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('mode')
    ap.add_argument('theory')
    ap.add_argument('--tol', type=float, default=0.03)
    a = ap.parse_args()
    d = np.loadtxt(a.mode, comments='#')
    t, p = d[:, 0], d[:, 1]
    s = np.sign(p)
    idx = np.where(s[:-1] * s[1:] < 0)[0]
    tc = t[idx] - p[idx] * (t[idx + 1] - t[idx]) / (p[idx + 1] - p[idx])
    if len(tc) < 3:
        sys.exit('too few zero crossings')
    T = 2 * (tc[-1] - tc[0]) / (len(tc) - 1)
    cth, Lx = (float(w) for w in open(a.theory).read().split()[:2])
    c = Lx / T
    err = abs(c - cth) / cth
    ok = err <= a.tol
    print(f'{"PASS" if ok else "FAIL"}: P-wave speed {c:.6g} m/s from {len(tc)} zero crossings, '
          f'lattice formula {cth:.6g} m/s, relative error {err:.4f} (tol {a.tol})')
    print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
