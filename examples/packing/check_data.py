#!/usr/bin/env python3
"""The stored packings (data/*.data.gz) are jammed, relaxed and at rest.

    check_data.py [--tol 0.05] FILE.data.gz ...

Reads each data file as written by ``-var pk_mode make`` (packing.lmp): the disk positions of
the Atoms section and the exact radii of its pk_exact section. The interior disks are those more
than 2.5 rmax from the packing's edges (where the growth's walls pushed). Checks, per file:
  * jammed: the interior disks that are not rattlers (disks with fewer than 3 touching
    neighbours, removed until none is left) have a mean number of touching neighbours z >= 4,
    Maxwell's bound for a rigid packing of frictionless disks (2d); a loose packing has fewer;
  * relaxed: the net contact force on each interior disk, with the growth's law
    F = k (r_i + r_j)/2 x overlap, has an rms below 5% of the mean contact force (static
    equilibrium; k cancels);
  * porosity of the disks' bounding rectangle in [0.10, 0.22] (2D polydisperse random close
    packing: a loose or overlapped packing falls outside);
  * at rest: every velocity is exactly 0.
Also printed: the bonding coordination (pairs with a gap below tol times the mean radius, the
pairs that pair dem/latticebond tolerance 0.05 bonds), the rattlers and the largest overlap.
Prints one line per file; exit status 1 if any check fails.
"""
import argparse
import gzip
import sys

import numpy as np


def read_packing(path):
    """(ids, xy, r, v) of a packing data file; r from the pk_exact section (exact radii)."""
    opener = gzip.open if path.endswith('.gz') else open
    with opener(path, 'rt') as fh:
        lines = fh.read().split('\n')
    sections, cur = {}, None
    for ln in lines:
        s = ln.split('#')[0].strip()
        if not s:
            continue
        w = s.split()
        if len(w) == 1 and not w[0][0].isdigit() and not w[0][0] == '-':
            cur = w[0]
            sections[cur] = []
        elif cur is not None:
            sections[cur].append(w)
    atoms = np.array(sections['Atoms'], dtype=float)
    ids = atoms[:, 0].astype(int)
    xy = atoms[:, 2:4]
    exact = {int(w[0]): float(w[1]) for w in sections['pk_exact']}
    r = np.array([exact[i] for i in ids])
    vel = {int(w[0]): [float(x) for x in w[1:]] for w in sections.get('Velocities', [])}
    v = np.array([vel.get(i, [0.0]) for i in ids], dtype=object)
    moving = sum(1 for row in v if any(x != 0.0 for x in row))
    return ids, xy, r, moving


def contacts(xy, r):
    """Gap and radius sum of every pair closer than 1.5 times its radius sum, and the net contact
    force on every disk for the law F = (r_i + r_j)/2 x overlap (unit k), by cell lists."""
    cell = 3.0 * r.max()
    key = np.floor((xy - xy.min(axis=0)) / cell).astype(int)
    cells = {}
    for n, k in enumerate(map(tuple, key)):
        cells.setdefault(k, []).append(n)
    gaps, sums, fmag = [], [], []
    net = np.zeros_like(xy)
    for (cx, cy), members in cells.items():
        near = [m for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                for m in cells.get((cx + dx, cy + dy), [])]
        a, b = np.array(members), np.array(near)
        dxy = xy[a, None, :] - xy[None, b, :]
        d = np.hypot(dxy[..., 0], dxy[..., 1])
        rs = r[a, None] + r[None, b]
        m = (a[:, None] < b[None, :]) & (d < 1.5 * rs)
        gaps.append((d - rs)[m])
        sums.append(rs[m])
        ia, ib = np.nonzero(m & (d < rs))
        f = 0.5 * rs[ia, ib] * (rs[ia, ib] - d[ia, ib])
        e = dxy[ia, ib] / d[ia, ib, None]
        np.add.at(net, a[ia], f[:, None] * e)
        np.add.at(net, b[ib], -f[:, None] * e)
        fmag.append(f)
    return np.concatenate(gaps), np.concatenate(sums), net, np.concatenate(fmag)


def touching(xy, r):
    """The pairs (i, j), i < j, that overlap."""
    cell = 3.0 * r.max()
    key = np.floor((xy - xy.min(axis=0)) / cell).astype(int)
    cells = {}
    for n, k in enumerate(map(tuple, key)):
        cells.setdefault(k, []).append(n)
    ii, jj = [], []
    for (cx, cy), members in cells.items():
        near = [m for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                for m in cells.get((cx + dx, cy + dy), [])]
        a, b = np.array(members), np.array(near)
        d = np.hypot(xy[a, None, 0] - xy[None, b, 0], xy[a, None, 1] - xy[None, b, 1])
        ia, ib = np.nonzero((a[:, None] < b[None, :]) & (d < r[a, None] + r[None, b]))
        ii.append(a[ia])
        jj.append(b[ib])
    return np.concatenate(ii), np.concatenate(jj)


def contact_number(xy, r, inner):
    """Mean touching neighbours of the interior non-rattlers, and the number of rattlers."""
    i, j = touching(xy, r)
    alive = np.ones(len(r), bool)
    while True:
        keep = alive[i] & alive[j]
        deg = np.bincount(i[keep], minlength=len(r)) + np.bincount(j[keep], minlength=len(r))
        rattler = alive & inner & (deg < 3)
        if not rattler.any():
            break
        alive &= ~rattler
    return float(deg[alive & inner].mean()), int(np.count_nonzero(~alive))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--tol', type=float, default=0.05)
    ap.add_argument('files', nargs='+')
    a = ap.parse_args()
    ok = True
    for path in a.files:
        ids, xy, r, moving = read_packing(path)
        gap, rs, net, fmag = contacts(xy, r)
        zbond = 2.0 * np.count_nonzero(gap < a.tol * r.mean()) / len(r)
        over = np.clip(-gap / rs, 0.0, None)
        lo = np.min(xy - r[:, None], axis=0)
        hi = np.max(xy + r[:, None], axis=0)
        inner = np.all((xy - lo > 2.5 * r.max()) & (hi - xy > 2.5 * r.max()), axis=1)
        z, rattlers = contact_number(xy, r, inner)
        resid = np.hypot(net[inner, 0], net[inner, 1]) / fmag.mean()
        rms = float(np.sqrt(np.mean(resid ** 2)))
        por = 1.0 - np.pi * np.sum(r * r) / np.prod(hi - lo)
        good = z >= 4.0 and rms <= 0.05 and 0.10 <= por <= 0.22 and moving == 0
        ok &= good
        print(f"{'PASS' if good else 'FAIL'}: {path.split('/')[-1]}: {len(r)} disks; interior "
              f"{inner.sum()}: z {z:.3f} ({rattlers} rattlers), net force / mean contact force "
              f"rms {rms:.2e}, max {resid.max():.2e}; bonding coordination {zbond:.3f}; largest "
              f"overlap {over.max():.2%} of the radius sum; porosity {por:.4f}; moving {moving}")
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
