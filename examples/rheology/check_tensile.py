#!/usr/bin/env python3
"""Clumped pairs and the velocity field of a stretched fluid patch (in.tensile_patch).

    check_tensile.py final.dump --rate 0.5 [--max-pairs 0 | --min-pairs 50] [--max-verr 0.05]

final.dump is the deck's last state (id x y vx vy, sorted). Counted: the pairs of particles
closer than half the mean spacing sqrt(A/N) (A the current box area; minimum image across the
periodic box). The velocity field is compared with the affine stretching field of fix deform
erate (remap v, about the box centre): v = (rate L0/L (x - xc), 0), L the current box length
along x; the error is the rms of |v - v_affine| over the particles, relative to the largest
affine speed rate L0/2. --max-pairs and --min-pairs bound the count, --max-verr the error.
"""
import argparse
import sys

import numpy as np
from scipy.spatial import cKDTree


def read_dump(path):
    with open(path) as fh:
        lines = fh.readlines()
    k = next(i for i, l in enumerate(lines) if l.startswith('ITEM: BOX BOUNDS'))
    box = np.array([[float(v) for v in lines[k + d].split()[:2]] for d in (1, 2)])
    a = next(i for i, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
    cols = lines[a].split()[2:]
    d = np.loadtxt(lines[a + 1:])
    return box, {c: d[:, i] for i, c in enumerate(cols)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('dump')
    ap.add_argument('--rate', type=float, default=0.5, help='the erate of fix deform (1/s)')
    ap.add_argument('--L0', type=float, default=None, help='initial box length along x (default: from --strain)')
    ap.add_argument('--strain', type=float, default=0.05, help='engineering strain of the run (L/L0 - 1)')
    ap.add_argument('--max-pairs', type=int, default=None)
    ap.add_argument('--min-pairs', type=int, default=None)
    ap.add_argument('--max-verr', type=float, default=None)
    a = ap.parse_args()
    box, c = read_dump(a.dump)
    L = box[:, 1] - box[:, 0]
    xy = np.column_stack([c['x'] - box[0, 0], c['y'] - box[1, 0]]) % L
    n = len(xy)
    spacing = np.sqrt(L[0] * L[1] / n)
    tree = cKDTree(xy, boxsize=L)
    pairs = tree.query_pairs(0.5 * spacing)
    dmin = tree.query(xy, k=2)[0][:, 1].min()
    L0 = a.L0 if a.L0 else L[0] / (1.0 + a.strain)
    xc = 0.5 * (box[0, 0] + box[0, 1])
    vxa = a.rate * L0 / L[0] * (c['x'] - xc)
    verr = np.sqrt(np.mean((c['vx'] - vxa) ** 2 + c['vy'] ** 2)) / (0.5 * a.rate * L0)
    print(f'tensile patch: {n} particles, box {L[0]:.6g} x {L[1]:.6g}, mean spacing {spacing:.4g}')
    print(f'  pairs closer than half the spacing: {len(pairs)}; nearest pair {dmin / spacing:.3f} spacings')
    print(f'  velocity field against the affine one: rms error {verr:.4f} of the largest affine speed')
    ok = True
    if a.max_pairs is not None and len(pairs) > a.max_pairs:
        print(f'FAIL: {len(pairs)} clumped pairs, more than {a.max_pairs}')
        ok = False
    if a.min_pairs is not None and len(pairs) < a.min_pairs:
        print(f'FAIL: {len(pairs)} clumped pairs, fewer than {a.min_pairs} (the instability did not show)')
        ok = False
    if a.max_verr is not None and not verr <= a.max_verr:
        print(f'FAIL: velocity error {verr:.4f} above {a.max_verr}')
        ok = False
    if any(v is not None for v in (a.max_pairs, a.min_pairs, a.max_verr)):
        print('PASS' if ok else 'FAIL')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
