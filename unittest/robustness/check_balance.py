#!/usr/bin/env python3
"""The balance command of a robustness run evened out its load.

    check_balance.py [--min-initial 1.2] [--max-final 1.1] RUN_DIR [RUN_DIR ...]

Reads 'initial/final imbalance factor = a b' of the balance commands from RUN_DIR/log.lammps:
the first one must find the deck imbalanced (a >= min-initial) and leave it balanced
(b <= max-final); the last one, after the run, must find it still balanced (a <= max-final:
fix balance kept it so).
"""
import argparse
import os
import re
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--min-initial', type=float, default=1.2)
    ap.add_argument('--max-final', type=float, default=1.1)
    ap.add_argument('dirs', nargs='+')
    a = ap.parse_args()
    ok = True
    for d in a.dirs:
        with open(os.path.join(d, 'log.lammps')) as fh:
            m = re.findall(r'initial/final imbalance factor\s*=\s*(\S+)\s+(\S+)', fh.read())
        if not m:
            print(f'FAIL {d}: no balance command output in log.lammps')
            ok = False
            continue
        ini, fin = float(m[0][0]), float(m[0][1])
        end = float(m[-1][0])
        good = len(m) >= 2 and ini >= a.min_initial and fin <= a.max_final and end <= a.max_final
        ok &= good
        print(f'{d}: balance at the start {ini:.4f} -> {fin:.4f}, at the end of the run {end:.4f} '
              f'(need >= {a.min_initial} before, <= {a.max_final} after): {"ok" if good else "FAIL"}')
    print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
