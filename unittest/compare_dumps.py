#!/usr/bin/env python3
"""Compare text dumps (e.g. from 'write_dump ... modify sort id') element by element.

    compare_dumps.py --rtol 1e-10 A.dump B.dump [C.dump ...]

Numbers after the ITEM: ATOMS line must agree to rtol relative (against the largest magnitude
in their column, so that values that should be zero are judged on the column's scale).
"""
import argparse
import sys

import numpy as np


def atoms(path):
    with open(path) as fh:
        lines = fh.read().splitlines()
    k = max(i for i, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
    cols = lines[k].split()[2:]
    return cols, np.array([[float(w) for w in l.split()] for l in lines[k + 1:] if l.strip()])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--rtol', type=float, default=1e-10)
    ap.add_argument('--cols', default=None, help='comma-separated columns to compare (default: all)')
    ap.add_argument('files', nargs='+')
    a = ap.parse_args()
    cols, ref = atoms(a.files[0])
    ok = True
    for f in a.files[1:]:
        c2, d = atoms(f)
        if c2 != cols or d.shape != ref.shape:
            print(f'FAIL: {f} has columns {c2} shape {d.shape}, {a.files[0]} has {cols} {ref.shape}')
            ok = False
            continue
        scale = np.maximum(np.abs(ref).max(axis=0), 1e-300)
        rel = (np.abs(d - ref) / scale).max(axis=0)
        if a.cols:
            keep = [cols.index(c) for c in a.cols.split(',')]
            rel = rel[keep]
            cols_shown = [cols[k] for k in keep]
        else:
            cols_shown = cols
        worst = rel.max()
        print(f'{f}: largest column-relative difference {worst:.3e} '
              + ' '.join(f'{c}={r:.1e}' for c, r in zip(cols_shown, rel)))
        ok &= bool(worst <= a.rtol)
    print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
