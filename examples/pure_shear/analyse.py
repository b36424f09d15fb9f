#!/usr/bin/env python3
"""Pure-shear analysis: steady strain rates from wall positions, differential stress from wall
loads, recovered viscosity (KAU13 sec. 3, MODEL.md sec. 4).

    analyse.py ps_history.dat [--window 0.5] [--mu MU] [--tol 0.05]

From the steady part of the run (the last `window` fraction): the rates of the block's size,
W = wall gap less the DEM layers' thickness (from the start), rate_xx = d ln W/dt and
rate_yy = d ln H/dt (linear fits), the pure-shear
rate  rate = (rate_xx - rate_yy)/2  (the shortening rate of an incompressible block), and the
differential stress  sigma_diff = L_top/W - L_side/H  (compressive loads over the block size).
In plane strain  sigma_diff = 2 mu (rate_xx - rate_yy) = 4 mu rate, so the recovered viscosity is
mu_rec = sigma_diff / (4 rate). With --mu, |mu_rec/mu - 1| must be within --tol.
Prints one CSV line: mu_in,sdiff_in,protocol,N,sigma_diff,rate,rate_xx,rate_yy,mu_rec,ratio.
"""
import argparse
import os
import sys

import numpy as np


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


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('history')
    ap.add_argument('--window', type=float, default=0.5)
    ap.add_argument('--mu', type=float, default=None)
    ap.add_argument('--tol', type=float, default=0.05)
    a = ap.parse_args()
    r = analyse(a.history, a.window)
    m = r['meta']
    ratio = r['mu_rec'] / a.mu if a.mu else float('nan')
    print(f"pure shear ({m.get('protocol', '?')}, N {m.get('N', '?')}): sigma_diff {r['sigma_diff']:.5g} Pa, "
          f"rate {r['rate']:.5g} 1/s (xx {r['rate_xx']:.4g}, yy {r['rate_yy']:.4g}, volumetric {r['volrate']:.2g}), "
          f"mu_rec = sigma_diff/(4 rate) = {r['mu_rec']:.5g} Pa s"
          + (f", mu_rec/mu = {ratio:.4f}" if a.mu else ''))
    print(f"csv: {m.get('mu', '')},{m.get('sdiff', '')},{m.get('protocol', '')},{m.get('N', '')},"
          f"{r['sigma_diff']:.6g},{r['rate']:.6g},{r['rate_xx']:.6g},{r['rate_yy']:.6g},{r['mu_rec']:.6g},{ratio:.6g}")
    if a.mu:
        ok = abs(ratio - 1) <= a.tol
        print(f"{'PASS' if ok else 'FAIL'}: |mu_rec/mu - 1| = {abs(ratio - 1):.4f}, tolerance {a.tol}")
        print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
        sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
