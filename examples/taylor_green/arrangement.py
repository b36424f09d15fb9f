#!/usr/bin/env python3
"""How far a 2D particle arrangement is from a lattice, as the SPH operators see it.

    arrangement.py DUMP [--h H] [--types 1] [--frame -1]      a dump (x, y [, mass, c_rho])
    arrangement.py --synthetic [--n 48] [--f 0 0.05 0.1 0.15 0.2 0.25] [--check]   the calibration

For every particle i with full kernel support (none of its neighbours within 3h is of another
type, and it is 3h or more from a non-periodic box face) the kernel moment

    M_i = sum_j V_j (x_j - x_i) (x) (x_i - x_j) (1/r) dW/dr      (the quintic kernel, support 3h)

is the identity for a consistent gradient; its error e_i = |M_i - m0 I| (Frobenius norm, m0 the
lattice's own moment) measures the arrangement's zeroth-order inconsistency, the defect that
costs the viscous operators their viscosity off a lattice (in.taylor_green -var disorder f).
V_j = m_j/rho_j (dump columns mass and c_rho...) or the box area over the particle count. Prints the
mean and the 90th percentile of e_i. --synthetic gives the same numbers for a square lattice
whose particles are moved by a uniform random amount of up to f dx (the deck's -var disorder), so
that a run's arrangement can be read as an equivalent f. With --check (synthetic) it exits 1
unless the lattice's error is zero (below 1e-9) and the error grows with f.
"""
import argparse
import os
import sys

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))

SIGMA2 = 7.0 / (478.0 * np.pi)


def dw_over_r(r, h):
    """(1/r) dW/dr of the 2D quintic kernel (1/m^4), support 3h."""
    R = r / h
    d = -5 * np.clip(3 - R, 0, None) ** 4 + 30 * np.clip(2 - R, 0, None) ** 4 - 75 * np.clip(1 - R, 0, None) ** 4
    return SIGMA2 / h ** 4 * d / np.maximum(R, 1e-300)


def moment_errors(x, y, vol, h, box=None, periodic=(False, False), keep=None, m0=1.0):
    """e_i = |M_i/m0 - I| for the particles selected by keep (boolean); m0 the lattice's own
    moment (M = m0 I on the lattice)."""
    pts = np.c_[x, y]
    if box is not None and any(periodic):
        lo = np.array([box[0][0], box[1][0]])
        L = np.array([box[0][1] - box[0][0], box[1][1] - box[1][0]])
        pts = lo + np.mod(pts - lo, L)
        size = np.where(periodic, L, 1e300)
        tree = cKDTree(pts - lo, boxsize=np.where(periodic, L, 2 * (pts - lo).max() + 1.0))
        q = pts - lo
    else:
        size = None
        tree = cKDTree(pts)
        q = pts
    idx = np.flatnonzero(keep) if keep is not None else np.arange(len(x))
    err = np.empty(len(idx))
    for n, i in enumerate(idx):
        js = [j for j in tree.query_ball_point(q[i], 3 * h) if j != i]
        d = q[js] - q[i]
        if size is not None:
            d = d - np.where(periodic, size, 0) * np.round(d / np.where(periodic, size, 1e300))
        r = np.hypot(d[:, 0], d[:, 1])
        w = -vol[js] * dw_over_r(r, h)
        M = np.einsum('k,ka,kb->ab', w, d, d)
        err[n] = np.linalg.norm(M / m0 - np.eye(2))
    return err


def lattice_moment():
    """m0 of the square lattice with h = dx: M = m0 I (0.9989 for the quintic kernel)."""
    a = np.arange(-4, 5)
    X, Y = np.meshgrid(a, a)
    d = np.c_[X.ravel(), Y.ravel()].astype(float)
    r = np.hypot(d[:, 0], d[:, 1])
    d, r = d[r > 0], r[r > 0]
    return float(np.sum(-dw_over_r(r, 1.0) * d[:, 0] ** 2))


def synthetic(n, f, m0, seed=4793):
    dx = 1.0
    g = (np.arange(n) + 0.5) * dx
    X, Y = np.meshgrid(g, g)
    x, y = X.ravel(), Y.ravel()
    rng = np.random.default_rng(seed)
    x = x + rng.uniform(-f, f, x.size) * dx
    y = y + rng.uniform(-f, f, y.size) * dx
    box = ((0.0, n * dx), (0.0, n * dx))
    vol = np.full(x.size, dx * dx)
    return moment_errors(x, y, vol, dx, box, (True, True), m0=m0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('dump', nargs='?')
    ap.add_argument('--h', type=float, help='smoothing length (m); default the median spacing')
    ap.add_argument('--types', type=int, nargs='+', default=[1])
    ap.add_argument('--frame', type=int, default=-1)
    ap.add_argument('--synthetic', action='store_true')
    ap.add_argument('--n', type=int, default=48)
    ap.add_argument('--f', type=float, nargs='+', default=[0, 0.05, 0.1, 0.15, 0.2, 0.25])
    ap.add_argument('--check', action='store_true')
    a = ap.parse_args()
    m0 = lattice_moment()
    if a.synthetic or not a.dump:
        print(f'square lattice moved by up to f dx (lattice moment m0 = {m0:.5f}):')
        means = []
        for f in a.f:
            e = synthetic(a.n, f, m0)
            means.append(e.mean())
            print(f'  f = {f:5.3f}: mean |M/m0 - I| = {e.mean():.4f}, 90th percentile {np.percentile(e, 90):.4f}')
        if a.check:
            fs = np.array(a.f)
            ok = all(m < 1e-9 for f, m in zip(fs, means) if f == 0) and bool(np.all(np.diff(np.array(means)[np.argsort(fs)]) > 0))
            print('PASS' if ok else 'FAIL')
            sys.exit(0 if ok else 1)
        return
    import sphdem
    fr = sphdem.read_dump(a.dump)[a.frame]
    x, y, typ = fr['x'], fr['y'], fr['type']
    box = fr.box
    periodic = fr.periodic[:2]
    fluid = np.isin(typ, a.types)
    area = (box[0][1] - box[0][0]) * (box[1][1] - box[1][0])
    rcol = next((c for c in fr.columns if c.startswith('c_rho')), None)
    if 'mass' in fr and rcol:
        rho = fr[rcol]
        vol = np.where(rho > 0, fr['mass'] / np.where(rho > 0, rho, 1.0), 0.0)
    else:
        vol = np.full(x.size, area / x.size)
    h = a.h or float(np.sqrt(np.median(vol[fluid])))
    # full support: no particle of another type within 3h, 3h from non-periodic faces
    tree = cKDTree(np.c_[x, y])
    other = ~fluid
    keep = fluid.copy()
    if other.any():
        near = tree.query_ball_point(np.c_[x[other], y[other]], 3 * h)
        for lst in near:
            keep[lst] = False
    for dim, c in ((0, x), (1, y)):
        if not periodic[dim]:
            keep &= (c > box[dim][0] + 3 * h) & (c < box[dim][1] - 3 * h)
    # the non-fluid particles stay out of the sums: volume 0
    v = np.where(fluid, vol, 0.0)
    e = moment_errors(x, y, v, h, box, periodic, keep, m0)
    print(f'{a.dump}: {keep.sum()} particles with full support, h = {h:.4g}: mean |M/m0 - I| = '
          f'{e.mean():.4f}, 90th percentile {np.percentile(e, 90):.4f}')


if __name__ == '__main__':
    main()
