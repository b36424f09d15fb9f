#!/usr/bin/env python3
"""Maps of the fluid's strain rate and stress over the pure-shear block, one row per run.

    fieldmap.py OUT.png RUNDIR [RUNDIR ...] [--labels A B ...] [--radius 2.01]

Each RUNDIR holds a run of in.pure_shear with -var fields K; the last snapshot ps_field.STEP.dump
is drawn. Columns:
  1. the local pure-shear rate (A_xx - A_yy)/2 over the block's median, A the least-squares
     velocity gradient of the fluid particles within `radius` grid spacings of each particle;
  2. the local shear rate (A_xy + A_yx)/2 over the same median (0 in exact pure shear);
  3. the virial pressure -(s_xx + s_yy)/(2 V) per particle (compute stress/atom, V = m/rho);
  4. the virial differential stress (s_xx - s_yy)/V = P_yy - P_xx per particle.
DEM particles are drawn as black squares. Prints, per run, the share of fluid particles whose
local rate lies more than 5% from the median.
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import analyse  # noqa: E402


def local_gradients(x, v, radius):
    """Least-squares velocity gradient around every point, from the points within radius."""
    n = len(x)
    A = np.zeros((n, 2, 2))
    for lo in range(0, n, 512):
        hi = min(n, lo + 512)
        d2 = ((x[lo:hi, None, :] - x[None, :, :]) ** 2).sum(-1)
        for k, i in enumerate(range(lo, hi)):
            nb = np.nonzero(d2[k] <= radius * radius)[0]
            M = np.c_[np.ones(len(nb)), x[nb] - x[i]]
            c = np.linalg.lstsq(M, v[nb], rcond=None)[0]
            A[i] = c[1:3].T    # A[i][b, a] = d v_b / d x_a
    return A


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('out')
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--labels', nargs='*')
    ap.add_argument('--radius', type=float, default=2.01, help='in grid spacings (1 mm)')
    a = ap.parse_args()
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    labels = a.labels or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    fig, ax = plt.subplots(len(a.runs), 4, figsize=(17, 4.2 * len(a.runs)), squeeze=False)
    for k, (run, lab) in enumerate(zip(a.runs, labels)):
        frames = analyse.field_frames(run)
        if not frames:
            raise SystemExit(f'fieldmap.py: no ps_field.*.dump in {run} (run with -var fields K)')
        D = frames[-1]
        step = D.timestep
        f = D['type'] == 1
        x = np.c_[D['x'][f], D['y'][f]]
        v = np.c_[D['vx'][f], D['vy'][f]]
        A = local_gradients(x, v, a.radius * 1e-3)
        rate = 0.5 * (A[:, 0, 0] - A[:, 1, 1])
        shear = 0.5 * (A[:, 0, 1] + A[:, 1, 0])
        med = np.median(rate)
        V = D['mass'][f] / D['c_rhoa'][f]
        P = -(D['c_st[1]'][f] + D['c_st[2]'][f]) / (2 * V)
        sd = (D['c_st[1]'][f] - D['c_st[2]'][f]) / V
        off = np.mean(np.abs(rate / med - 1) > 0.05)
        print(f'{lab}: step {step}, median local rate {med:.5g} 1/s, {100 * off:.1f}% of the fluid '
              f'more than 5% off it, largest |shear|/rate {np.max(np.abs(shear)) / med:.3f}')
        panels = ((rate / med, 'local rate / median', 'RdBu_r', (0.8, 1.2)),
                  (shear / med, 'local shear rate / median rate', 'RdBu_r', (-0.2, 0.2)),
                  (P, 'virial pressure (Pa)', 'viridis', None),
                  (sd, r'virial $P_{yy} - P_{xx}$ (Pa)', 'viridis', None))
        for j, (val, title, cmap, lim) in enumerate(panels):
            axj = ax[k, j]
            kw = dict(vmin=lim[0], vmax=lim[1]) if lim else dict(vmin=np.percentile(val, 2),
                                                                  vmax=np.percentile(val, 98))
            sc = axj.scatter(x[:, 0] * 1e3, x[:, 1] * 1e3, c=val, s=6, cmap=cmap, **kw)
            dem = ~f
            axj.scatter(D['x'][dem] * 1e3, D['y'][dem] * 1e3, s=6, c='k', marker='s')
            axj.set_aspect('equal')
            axj.set_title(f'{lab}: {title}', fontsize=9)
            axj.set_xlabel('x (mm)')
            plt.colorbar(sc, ax=axj, shrink=0.75)
    plt.tight_layout()
    plt.savefig(a.out, dpi=80)
    print(f'wrote {a.out}')


if __name__ == '__main__':
    main()
