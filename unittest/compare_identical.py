#!/usr/bin/env python3
"""Byte-for-byte comparison of the files of several runs (issue 17: the same initial state on
any number of ranks).

    compare_identical.py [--group G] FILE ...

The files come in runs of G (e.g. G = 2: init.dump and bonds.dat of run 1, then of run 2, ...);
every run's k-th file must be identical to the first run's k-th file. On a difference, the first
differing line of each pair is printed. Exit status 1 if any pair differs, 2 if a file is missing.
"""
import argparse
import os
import sys


def first_difference(a, b):
    with open(a) as fa, open(b) as fb:
        for n, (la, lb) in enumerate(zip(fa, fb), 1):
            if la != lb:
                return n, la.rstrip('\n'), lb.rstrip('\n')
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--group', type=int, default=1)
    ap.add_argument('files', nargs='+')
    a = ap.parse_args()
    if len(a.files) % a.group or len(a.files) < 2 * a.group:
        sys.exit(f'compare_identical: need at least two runs of {a.group} files')
    missing = [f for f in a.files if not os.path.exists(f)]
    if missing:
        print('missing: ' + ' '.join(missing))
        sys.exit(2)
    runs = [a.files[k:k + a.group] for k in range(0, len(a.files), a.group)]
    bad = 0
    for run in runs[1:]:
        for ref, other in zip(runs[0], run):
            with open(ref, 'rb') as fa, open(other, 'rb') as fb:
                same = fa.read() == fb.read()
            if same:
                print(f'identical: {other}')
                continue
            bad += 1
            d = first_difference(ref, other)
            where = (f'line {d[0]}:\n  {d[1]}\n  {d[2]}' if d else 'different lengths')
            print(f'DIFFERENT: {other} against {ref}, {where}')
    if bad:
        sys.exit(1)


if __name__ == '__main__':
    main()
