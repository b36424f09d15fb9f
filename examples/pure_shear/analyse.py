#!/usr/bin/env python3
"""Pure-shear analysis: steady strain rates from wall positions, differential stress from wall
loads, recovered viscosity (KAU13 sec. 3, MODEL.md sec. 4).

    analyse.py ps_history.dat [--window 0.5] [--mu MU] [--tol 0.05] [--fields [--frac 0.5]]

From the steady part of the run (the last `window` fraction): the rates of the block's size,
W = wall gap less the DEM layers' thickness (from the start), rate_xx = d ln W/dt and
rate_yy = d ln H/dt (linear fits), the pure-shear
rate  rate = (rate_xx - rate_yy)/2  (the shortening rate of an incompressible block), and the
differential stress  sigma_diff = L_top/W - L_side/H  (compressive loads over the block size).
In plane strain  sigma_diff = 2 mu (rate_xx - rate_yy) = 4 mu rate, so the recovered viscosity is
mu_rec = sigma_diff / (4 rate). With --mu, |mu_rec/mu - 1| must be within --tol.
Prints one CSV line: mu_in,sdiff_in,protocol,N,sigma_diff,rate,rate_xx,rate_yy,mu_rec,ratio.

--fields (a run with -var fields K) measures inside the fluid as well, from the snapshots
ps_field.STEP.dump of the same steady window, over the central `frac` of the fluid block in x
and in y:
  the interior velocity gradient, a least-squares fit v = v0 + A (x - xc) over the window's fluid
    particles: rate_int = (A_xx - A_yy)/2;
  the interior stress, the virial of compute stress/atom over the same particles divided by their
    volume sum(m/rho): sigma_diff_int = P_yy - P_xx (compressive);
  mu_int = sigma_diff_int / (4 rate_int), the fluid's own law (no wall enters), and
  mu_wall_int = sigma_diff (walls) / (4 rate_int), the walls' stress against the interior rate.
With --mu all three of mu_rec, mu_wall_int and mu_int must lie within --tol.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
import sphdem  # noqa: E402


def analyse(path, window=0.5):
    meta = {}
    mfile = os.path.join(os.path.dirname(os.path.abspath(path)), 'ps_meta.dat')
    if os.path.exists(mfile):
        w = open(mfile).read().split()
        meta = dict(zip(w[0::2], w[1::2]))
    d = np.loadtxt(path, comments='#', ndmin=2)
    t, xl, xr, yb, yt, Ll, Lr, Lb, Lt, Wf, Hf, xcl, xcr, ycb, yct = d.T
    sel = t >= t[-1] - window * (t[-1] - t[0])
    # the block's size from the wall gaps less the constant thickness of the two DEM layers
    # (and wall overlaps) on either side, known from the start: W(0), H(0) are the fluid's
    Wb = (xr - xl) - ((xr[0] - xl[0]) - Wf[0])
    Hb = (yt - yb) - ((yt[0] - yb[0]) - Hf[0])
    rxx = np.polyfit(t[sel], np.log(Wb[sel]), 1)[0]
    ryy = np.polyfit(t[sel], np.log(Hb[sel]), 1)[0]
    syy = 0.5 * (Lt[sel] + Lb[sel]) / Wf[sel]
    sxx = 0.5 * (Ll[sel] + Lr[sel]) / Hf[sel]
    sdiff = float(np.mean(syy - sxx))
    rate = 0.5 * (rxx - ryy)
    return dict(meta=meta, t=t, strain_yy=np.log(Hb / Hb[0]), strain_xx=np.log(Wb / Wb[0]), sigma_diff=sdiff,
                rate=rate, rate_xx=rxx, rate_yy=ryy, mu_rec=sdiff / (4 * rate),
                volrate=rxx + ryy)


def field_frames(rundir):
    """The run's snapshots ps_field.STEP.dump (sphdem frames, in step order); [] if none."""
    try:
        return sphdem.read_dump(os.path.join(rundir, 'ps_field.*.dump'))
    except FileNotFoundError:
        return []


def interior_snapshot(D, frac=0.5, fluid_type=1):
    """Affine velocity fit and virial stress over the central `frac` of the fluid block."""
    m = D['type'] == fluid_type
    x, y, vx, vy = D['x'][m], D['y'][m], D['vx'][m], D['vy'][m]
    xc, yc = 0.5 * (x.min() + x.max()), 0.5 * (y.min() + y.max())
    sel = (np.abs(x - xc) <= 0.5 * frac * (x.max() - x.min())) & \
          (np.abs(y - yc) <= 0.5 * frac * (y.max() - y.min()))
    A = np.c_[np.ones(sel.sum()), x[sel] - xc, y[sel] - yc]
    ax = np.linalg.lstsq(A, vx[sel], rcond=None)[0]
    ay = np.linalg.lstsq(A, vy[sel], rcond=None)[0]
    vol = (D['mass'][m][sel] / D['c_rhoa'][m][sel]).sum()
    pxx = -D['c_st[1]'][m][sel].sum() / vol
    pyy = -D['c_st[2]'][m][sel].sum() / vol
    return dict(exx=ax[1], eyy=ay[2], exy=0.5 * (ax[2] + ay[1]), pxx=pxx, pyy=pyy, n=int(sel.sum()))


def interior(rundir, steps_from, frac=0.5):
    """Means over the snapshots at steps >= steps_from (the steady window)."""
    rows = [interior_snapshot(D, frac) for D in field_frames(rundir)
            if D.timestep >= steps_from and D.timestep > 0]
    if not rows:
        raise SystemExit(f'analyse.py --fields: no ps_field.*.dump in the steady window in {rundir} '
                         '(run the deck with -var fields K)')
    r = {k: float(np.mean([row[k] for row in rows])) for k in rows[0]}
    r['rate_int'] = 0.5 * (r['exx'] - r['eyy'])
    r['sigma_diff_int'] = r['pyy'] - r['pxx']
    r['mu_int'] = r['sigma_diff_int'] / (4 * r['rate_int'])
    r['snapshots'] = len(rows)
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('history')
    ap.add_argument('--window', type=float, default=0.5)
    ap.add_argument('--mu', type=float, default=None)
    ap.add_argument('--tol', type=float, default=0.05)
    ap.add_argument('--fields', action='store_true', help='measure inside the fluid too')
    ap.add_argument('--frac', type=float, default=0.5, help='central fraction of the block (--fields)')
    a = ap.parse_args()
    r = analyse(a.history, a.window)
    m = r['meta']
    ratio = r['mu_rec'] / a.mu if a.mu else float('nan')
    checks = [('mu_rec (walls)', r['mu_rec'])]
    print(f"pure shear ({m.get('protocol', '?')}, N {m.get('N', '?')}): sigma_diff {r['sigma_diff']:.5g} Pa, "
          f"rate {r['rate']:.5g} 1/s (xx {r['rate_xx']:.4g}, yy {r['rate_yy']:.4g}, volumetric {r['volrate']:.2g}), "
          f"mu_rec = sigma_diff/(4 rate) = {r['mu_rec']:.5g} Pa s"
          + (f", mu_rec/mu = {ratio:.4f}" if a.mu else ''))
    print(f"csv: {m.get('mu', '')},{m.get('sdiff', '')},{m.get('protocol', '')},{m.get('N', '')},"
          f"{r['sigma_diff']:.6g},{r['rate']:.6g},{r['rate_xx']:.6g},{r['rate_yy']:.6g},{r['mu_rec']:.6g},{ratio:.6g}")
    if a.fields:
        t = r['t']
        dt = float(m['dt']) if 'dt' in m else None
        if dt is None:
            raise SystemExit('analyse.py --fields needs ps_meta.dat beside the history')
        t0 = t[-1] - a.window * (t[-1] - t[0])
        ir = interior(os.path.dirname(os.path.abspath(a.history)), int(round(t0 / dt)) - 1, a.frac)
        mwi = r['sigma_diff'] / (4 * ir['rate_int'])
        print(f"interior (central {a.frac:g} of the block, {ir['snapshots']} snapshots, {ir['n']:.0f} particles): "
              f"rate {ir['rate_int']:.5g} 1/s (xx {ir['exx']:.4g}, yy {ir['eyy']:.4g}, shear {ir['exy']:.2g}), "
              f"interior/wall-gap rate {ir['rate_int'] / r['rate']:.4f}; virial sigma_diff {ir['sigma_diff_int']:.5g} Pa "
              f"(P_xx {ir['pxx']:.5g}, P_yy {ir['pyy']:.5g}), interior/walls {ir['sigma_diff_int'] / r['sigma_diff']:.4f}")
        print(f"interior: mu_int = sigma_diff_int/(4 rate_int) = {ir['mu_int']:.5g} Pa s, "
              f"mu_wall_int = sigma_diff(walls)/(4 rate_int) = {mwi:.5g} Pa s"
              + (f" (mu_int/mu = {ir['mu_int'] / a.mu:.4f}, mu_wall_int/mu = {mwi / a.mu:.4f})" if a.mu else ''))
        print(f"csv_interior: {m.get('N', '')},{r['mu_rec']:.6g},{mwi:.6g},{ir['mu_int']:.6g},"
              f"{ir['rate_int'] / r['rate']:.6g},{ir['sigma_diff_int'] / r['sigma_diff']:.6g}")
        checks += [('mu_wall_int', mwi), ('mu_int', ir['mu_int'])]
    if a.mu:
        nok = 0
        for name, val in checks:
            ok = abs(val / a.mu - 1) <= a.tol
            nok += ok
            print(f"{'PASS' if ok else 'FAIL'}: |{name}/mu - 1| = {abs(val / a.mu - 1):.4f}, tolerance {a.tol}")
        print(f'{nok} passed, {len(checks) - nok} failed')
        sys.exit(0 if nok == len(checks) else 1)


if __name__ == '__main__':
    main()
