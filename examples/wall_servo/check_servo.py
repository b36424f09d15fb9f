#!/usr/bin/env python3
"""Force-controlled walls reach their targets and hold them (issue 4, test 6).

    check_servo.py servo.dat --F0 5.0 [--tol 0.01]

servo.dat (time, yhi load, xhi load, xhi target) is written by in.wall_servo. Over the last
quarter of the run, the yhi load (constant target F0) and the xhi load (variable target) must
each stay within tol of their targets at every sample, and the first reach of the target is
reported with the largest overshoot.
"""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('dat')
    ap.add_argument('--F0', type=float, required=True)
    ap.add_argument('--tol', type=float, default=0.01)
    a = ap.parse_args()
    d = np.loadtxt(a.dat, comments='#')
    t, ly, lx, tx = d[:, 0], d[:, 1], d[:, 2], d[:, 3]
    last = t >= t[0] + 0.75 * (t[-1] - t[0])
    dev_y = np.abs(ly[last] - a.F0).max() / a.F0
    dev_x = (np.abs(lx[last] - tx[last]) / np.abs(tx[last])).max()
    over = (ly.max() - a.F0) / a.F0
    reach = t[np.argmax(ly >= (1 - a.tol) * a.F0)]
    ok = dev_y <= a.tol and dev_x <= a.tol
    print(f'constant target: yhi load within {dev_y:.2e} of F0 over the last quarter; first within '
          f'{a.tol:.0%} at t = {reach:.4g} s; overshoot {over:.2%}')
    print(f'variable target: xhi load within {dev_x:.2e} of its target over the last quarter')
    print(f'{"PASS" if ok else "FAIL"} (tol {a.tol})')
    print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
