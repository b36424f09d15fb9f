#!/usr/bin/env python3
"""The stored packings (data/*.data.gz) are jammed, relaxed and at rest, 2D disks or 3D spheres.

    check_data.py [--tol 0.05] FILE.data.gz ...

Reads each data file as written by ``-var pk_mode make`` (packing.lmp): the positions of the
Atoms section and the exact radii of its pk_exact section. A file whose z coordinates all agree is
2D (d = 2), otherwise 3D (d = 3). The interior particles are those more than 2.5 rmax from the
packing's edges (where the growth's walls pushed). Checks, per file:
  * jammed: the interior particles that are not rattlers (fewer than d + 1 touching neighbours,
    removed until none is left) have a mean number of touching neighbours z >= 2d, Maxwell's
    bound for a rigid packing of frictionless disks or spheres; a loose packing has fewer;
  * relaxed: the net contact force on each interior disk, with the growth's law
    F = k (r_i + r_j)/2 x overlap, has an rms below 5% of the mean contact force (static
    equilibrium; k cancels);
  * porosity of the bounding rectangle in [0.10, 0.22] (2D polydisperse random close packing),
    of the bounding block in [0.33, 0.47] in 3D (random close packing 0.36, more in a thin
    layer's wall zones): a loose or overlapped packing falls outside;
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
    """(ids, xyz, r, moving) of a packing data file; r from the pk_exact section (exact radii);
    xyz has 2 columns for a 2D packing (all z equal), 3 for a 3D one."""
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
    xy = atoms[:, 2:5] if np.ptp(atoms[:, 4]) > 0 else atoms[:, 2:4]
    exact = {int(w[0]): float(w[1]) for w in sections['pk_exact']}
    r = np.array([exact[i] for i in ids])
    vel = {int(w[0]): [float(x) for x in w[1:]] for w in sections.get('Velocities', [])}
    v = np.array([vel.get(i, [0.0]) for i in ids], dtype=object)
    moving = sum(1 for row in v if any(x != 0.0 for x in row))
    return ids, xy, r, moving


def _cells(xy, r):
    """Cell lists of side 3 rmax: (members, neighbours) index arrays of every cell."""
    cell = 3.0 * r.max()
    key = np.floor((xy - xy.min(axis=0)) / cell).astype(int)
    cells = {}
    for n, k in enumerate(map(tuple, key)):
        cells.setdefault(k, []).append(n)
    offsets = np.array(np.meshgrid(*[(-1, 0, 1)] * xy.shape[1], indexing='ij')).reshape(xy.shape[1], -1).T
    for c, members in cells.items():
        near = [m for o in offsets for m in cells.get(tuple(np.add(c, o)), [])]
        yield np.array(members), np.array(near)


def contacts(xy, r):
    """Gap and radius sum of every pair closer than 1.5 times its radius sum, and the net contact
    force on every particle for the law F = (r_i + r_j)/2 x overlap (unit k), by cell lists."""
    gaps, sums, fmag = [], [], []
    net = np.zeros_like(xy)
    for a, b in _cells(xy, r):
        dxy = xy[a, None, :] - xy[None, b, :]
        d = np.sqrt(np.sum(dxy * dxy, axis=-1))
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
    ii, jj = [], []
    for a, b in _cells(xy, r):
        dxy = xy[a, None, :] - xy[None, b, :]
        d = np.sqrt(np.sum(dxy * dxy, axis=-1))
        ia, ib = np.nonzero((a[:, None] < b[None, :]) & (d < r[a, None] + r[None, b]))
        ii.append(a[ia])
        jj.append(b[ib])
    return np.concatenate(ii), np.concatenate(jj)


def contact_number(xy, r, inner):
    """Mean touching neighbours of the interior non-rattlers (fewer than d + 1 touching
    neighbours: removed until none is left), and the number of rattlers."""
    i, j = touching(xy, r)
    alive = np.ones(len(r), bool)
    while True:
        keep = alive[i] & alive[j]
        deg = np.bincount(i[keep], minlength=len(r)) + np.bincount(j[keep], minlength=len(r))
        rattler = alive & inner & (deg < xy.shape[1] + 1)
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
        dim = xy.shape[1]
        far = (xy - lo > 2.5 * r.max()) & (hi - xy > 2.5 * r.max())
        inner = np.all(far, axis=1)
        z, rattlers = contact_number(xy, r, inner)
        resid = np.sqrt(np.sum(net[inner] ** 2, axis=1)) / fmag.mean()
        rms = float(np.sqrt(np.mean(resid ** 2)))
        if dim == 3:
            por = 1.0 - 4.0 / 3.0 * np.pi * np.sum(r ** 3) / np.prod(hi - lo)
            por_ok = 0.33 <= por <= 0.47
        else:
            por = 1.0 - np.pi * np.sum(r * r) / np.prod(hi - lo)
            por_ok = 0.10 <= por <= 0.22
        good = z >= 2.0 * dim and rms <= 0.05 and por_ok and moving == 0
        ok &= good
        print(f"{'PASS' if good else 'FAIL'}: {path.split('/')[-1]}: {len(r)} {'spheres' if dim == 3 else 'disks'}; interior "
              f"{inner.sum()}: z {z:.3f} ({rattlers} rattlers), net force / mean contact force "
              f"rms {rms:.2e}, max {resid.max():.2e}; bonding coordination {zbond:.3f}; largest "
              f"overlap {over.max():.2%} of the radius sum; porosity {por:.4f}; moving {moving}")
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
