#!/usr/bin/env python3
"""Boudins of one 3D boudinage run (issue 20), from its dump, bond log and break log.

    analyse.py RUNDIR [--min-size N] [--csv out.csv] [--png top.png]

A boudin is a connected cluster of the layer (type 2) through intact bonds (the bonds formed,
bonds.dat, less those broken by the frame's step, breaks.dat); fragments of fewer than
--min-size spheres (default 20) are chips, not boudins. For every dump frame: step, time, the
wall strains eps_xx, eps_yy (W/W0 - 1) and eps_zz (1 - H/H0), the broken bonds, the boudin count,
the shapes of the boudins, and the order of the layer's damage:
  nx, ny  the boudins met along a line parallel to x (y): the distinct boudins among the spheres
          of a strip one diameter wide along x (y), the mean over strips across the central 80%
          of the layer (1 while the layer is one cluster);
  Lx, Ly  the boudins' mean extent along x and y (the range of their spheres' positions, each
          boudin weighted by its size), over the layer's current width along that axis;
  damage  the mean over the spheres of the fraction of their bonds that is broken;
  cx, cy, sx, sy, necks_x, necks_y   the damage's bands across x and y (damage_bands): contrast,
          significance (> 1: bands at p < 0.01) and necks. These tell the sets of necks apart
          while the layer stays one cluster: uniaxial extension along x gives bands across x
          only, equal biaxial extension across both axes (chocolate tablet).
--png draws the layer from above (x-y) at three strains (a quarter, a half and all of the run),
every boudin in its own colour, chips dark grey, and each sphere's damage. Uses the sphdem
package (python/sphdem).
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
import sphdem  # noqa: E402

LAYER_TYPE = 2
MIN_SIZE = 20


def strains(hist):
    """eps_xx, eps_yy (engineering extension) and eps_zz (shortening) of every history row."""
    X = hist['xr'] - hist['xl']
    Y = hist['yb'] - hist['yf']
    Z = hist['zt'] - hist['zb']
    return X / X[0] - 1.0, Y / Y[0] - 1.0, 1.0 - Z / Z[0]


def strip_counts(u, v, labels, boudin, width, nstrips=9):
    """Mean number of distinct boudins among the spheres of strips of the given width parallel
    to the u axis, centred at nstrips positions across the central 80% of the range of v."""
    lo, hi = np.min(v), np.max(v)
    centres = lo + (hi - lo) * np.linspace(0.1, 0.9, nstrips)
    counts = []
    for c in centres:
        m = (np.abs(v - c) < 0.5 * width) & boudin
        counts.append(len(np.unique(labels[m])))
    return float(np.mean(counts))


def extents(x, y, labels, boudin):
    """Size-weighted mean extent along x and along y of the boudins, over the layer's extent."""
    ex, ey, w = [], [], []
    for lab in np.unique(labels[boudin]):
        m = labels == lab
        ex.append(np.ptp(x[m]))
        ey.append(np.ptp(y[m]))
        w.append(m.sum())
    if not w:
        return 0.0, 0.0
    w = np.asarray(w, float)
    return (float(np.average(ex, weights=w) / np.ptp(x)), float(np.average(ey, weights=w) / np.ptp(y)))


def damage(ids, formed, intact):
    """Damage of every sphere: the fraction of the bonds it formed that are broken (0 for a
    sphere that formed none)."""
    n0 = sphdem.bond_counts(ids, formed).astype(float)
    n = sphdem.bond_counts(ids, intact)
    return np.where(n0 > 0, 1.0 - n / np.maximum(n0, 1.0), 0.0)


def damage_bands(u, D, width, nperm=200, seed=1, trim=0.15):
    """Damage ordered in bands across the u axis (necks normal to u). The profile of the mean
    damage in bins of the given width along u over the central part of the layer (the outer
    ``trim`` of its range at each end left out: the free ends carry less tension) is set
    against the same profile with the damage values shuffled among those spheres (nperm
    permutations, fixed seed: no spatial order). Returns (contrast, significance, necks):
      contrast      the profile's standard deviation over the mean damage;
      significance  contrast over the 99th percentile of the shuffled contrasts (> 1: bands
                    across u at p < 0.01);
      necks         the local maxima of the profile smoothed over 3 bins that stand above its
                    mean by more than the 99th percentile of the shuffled smoothed profiles'
                    largest excess (the necks across u that noise would not give)."""
    lo, hi = np.min(u), np.max(u)
    m = (u > lo + trim * (hi - lo)) & (u < hi - trim * (hi - lo))
    u, D = u[m], D[m]
    mean = float(np.mean(D)) if len(D) else 0.0
    edges = np.arange(np.min(u), np.max(u) + width, width) if len(u) else np.zeros(1)
    if mean <= 0 or len(edges) < 6:
        return 0.0, 0.0, 0
    b = np.clip(np.digitize(u, edges) - 1, 0, len(edges) - 2)
    nb = len(edges) - 1
    cnt = np.maximum(np.bincount(b, minlength=nb).astype(float), 1.0)

    def profile(d):
        return np.bincount(b, weights=d, minlength=nb) / cnt

    def smooth(p):
        return np.convolve(p, np.ones(3) / 3.0, mode='valid')

    rng = np.random.default_rng(seed)
    cs, ex = [], []
    for _ in range(nperm):
        q = profile(rng.permutation(D))
        cs.append(np.std(q) / mean)
        qs = smooth(q)
        ex.append(np.max(qs - np.mean(qs)))
    c99, e99 = np.percentile(cs, 99), np.percentile(ex, 99)
    prof = profile(D)
    ps = smooth(prof)
    e = ps - np.mean(ps)
    necks = sum(1 for k in range(1, len(e) - 1) if e[k] > e99 and e[k] >= e[k - 1] and
                e[k] >= e[k + 1])
    contrast = float(np.std(prof) / mean)
    return contrast, float(contrast / c99) if c99 > 0 else 0.0, int(necks)


def frame_layer(f):
    """The layer's spheres of a frame: ids, x, y, radius (sorted by id)."""
    typ = np.asarray(f['type'])
    return f.select(typ == LAYER_TYPE).sorted('id')


def analyse(rundir, min_size=MIN_SIZE, keep_frames=False):
    """Rows (dicts) per dump frame; with keep_frames, also (frame, labels) of every frame."""
    hist = sphdem.read_history(os.path.join(rundir, 'bd3_history.dat'))
    bonds = sphdem.read_bondlog(os.path.join(rundir, 'bonds.dat'))
    breaks = sphdem.read_breaklog(os.path.join(rundir, 'breaks.dat'))
    exx, eyy, ezz = strains(hist)
    hstep = hist['step']
    rows, frames = [], []
    for f in sphdem.iter_dump(os.path.join(rundir, 'dump.boudinage3d')):
        lay = frame_layer(f)
        ids = np.asarray(lay['id'])
        x, y = np.asarray(lay['x'], float), np.asarray(lay['y'], float)
        intact = sphdem.intact_bonds(bonds, breaks, step=f.timestep)
        labels = sphdem.cluster_labels(ids, intact)
        sizes = np.bincount(labels)
        boudin = sizes[labels] >= min_size
        d = 2.0 * float(np.mean(np.asarray(lay['radius'], float)))
        nx = strip_counts(x, y, labels, boudin, d)
        ny = strip_counts(y, x, labels, boudin, d)
        Lx, Ly = extents(x, y, labels, boudin)
        D = damage(ids, bonds['bonds'], intact)
        cx, sx, kx = damage_bands(x, D, 2.0 * d)
        cy, sy, ky = damage_bands(y, D, 2.0 * d)
        big = sizes[sizes >= min_size]
        rows.append(dict(step=f.timestep,
                         time=float(np.interp(f.timestep, hstep, hist['time'])),
                         exx=float(np.interp(f.timestep, hstep, exx)),
                         eyy=float(np.interp(f.timestep, hstep, eyy)),
                         ezz=float(np.interp(f.timestep, hstep, ezz)),
                         broken=int(np.sum(breaks['step'] <= f.timestep)), boudins=len(big),
                         nx=nx, ny=ny, Lx=Lx, Ly=Ly, damage=float(np.mean(D)), cx=cx, cy=cy,
                         sx=sx, sy=sy, necks_x=kx, necks_y=ky,
                         sizes=' '.join(str(s) for s in big)))
        if keep_frames:
            frames.append((lay, labels, D))
    return (rows, frames) if keep_frames else rows


HEADER = ('step,time,exx,eyy,ezz,broken,boudins,nx,ny,Lx,Ly,damage,cx,cy,sx,sy,necks_x,necks_y,'
          'sizes')


def csv_line(r):
    """One CSV row of a frame (the columns of HEADER)."""
    return (f"{r['step']},{r['time']:.6g},{r['exx']:.4f},{r['eyy']:.4f},{r['ezz']:.4f},"
            f"{r['broken']},{r['boudins']},{r['nx']:.2f},{r['ny']:.2f},{r['Lx']:.3f},"
            f"{r['Ly']:.3f},{r['damage']:.4f},{r['cx']:.4f},{r['cy']:.4f},{r['sx']:.3f},"
            f"{r['sy']:.3f},{r['necks_x']},{r['necks_y']},{r['sizes']}")


def top_views(frames, rows, path, min_size=MIN_SIZE, title='', dpi=100):
    """The layer from above at a quarter, a half and all of the run: every boudin in its own
    colour (top row) and every sphere's damage (bottom row)."""
    from matplotlib.colors import Normalize
    from sphdem import plot
    n = len(frames)
    pick = sorted({max(0, round(n * q) - 1) for q in (0.25, 0.5, 1.0)})
    fig, axes = plot.new_figure(3.0 * len(pick) + 1.0, 6.6, 2, len(pick), layout='constrained')
    axes = np.asarray(axes).reshape(2, len(pick))
    last = frames[pick[-1]][0]
    pad = float(np.max(last['radius']))
    xlim = (float(np.min(last['x'])) - pad, float(np.max(last['x'])) + pad)
    ylim = (float(np.min(last['y'])) - pad, float(np.max(last['y'])) + pad)
    coll = None
    for col, k in enumerate(pick):
        lay, labels, D = frames[k]
        r = rows[k]
        plot.draw_fragments(axes[0, col], lay, labels, [LAYER_TYPE], min_size=min_size,
                            title=f"eps_zz {r['ezz']:.2f}: {r['boudins']} boudins")
        up = np.argsort(np.asarray(lay['z'], float), kind='stable')      # the top ones last
        x, y = np.asarray(lay['x'], float)[up], np.asarray(lay['y'], float)[up]
        coll = plot.draw_particles(axes[1, col], x, y, np.asarray(lay['radius'], float)[up],
                                   value=D[up], cmap='magma_r', norm=Normalize(0.0, 0.8))
        axes[1, col].set_title(f"damage {r['damage']:.2f}; necks across x {r['necks_x']} "
                               f"({r['sx']:.1f}), y {r['necks_y']} ({r['sy']:.1f})", fontsize=9)
        for ax in axes[:, col]:
            ax.set_xlim(*xlim)
            ax.set_ylim(*ylim)
            ax.set_aspect('equal')
            ax.set_xticks([])
            ax.set_yticks([])
    if coll is not None:
        fig.colorbar(coll, ax=list(axes[1]), shrink=0.9, label='damage (broken / formed bonds)')
    if title:
        fig.suptitle(title, fontsize=10)
    return plot.save(fig, path, dpi)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rundir')
    ap.add_argument('--min-size', type=int, default=MIN_SIZE)
    ap.add_argument('--csv')
    ap.add_argument('--png')
    a = ap.parse_args()
    rows, frames = analyse(a.rundir, a.min_size, keep_frames=True)
    lines = [HEADER] + [csv_line(r) for r in rows]
    print('\n'.join(lines))
    if a.csv:
        with open(a.csv, 'w') as fh:
            fh.write('\n'.join(lines) + '\n')
    if a.png:
        top_views(frames, rows, a.png, a.min_size, title=os.path.basename(os.path.abspath(a.rundir)))


if __name__ == '__main__':
    main()
