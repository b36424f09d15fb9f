#!/usr/bin/env python3
"""The viscosity of the 3D walled pure-shear deck (in.pure_shear_3d, issue 20), measured twice.

    check_pure_shear_3d.py RUNDIR [--window 0.5] [--frac 0.5] [--tol 0.05] [--tol-int T]

From the walls (KAU13's method, ps3_history.dat), over the last `window` of the run: the block's
size along each walled axis is the wall gap less the constant thickness of the DEM planes (from
the start), the rates rate_ii = d ln(size)/dt are linear fits, and the stresses are the mean of
the two walls' compressive loads over the block's face (sizes from the fluid's extent). From
inside the fluid (ps3_final.dump), over the central `frac` of the block along every axis: the
velocity gradient A of a least-squares affine fit v = v0 + A (x - xc) and the virial stress of
compute stress/atom over the particles' volume sum(m/rho). The deviatoric law of a Newtonian
fluid, sigma_yy - sigma_xx = 2 mu (rate_yy - rate_xx) in tension-positive stresses, gives

  mu_wall = (Sc_xx - Sc_yy) / (2 (rate_yy - rate_xx)),  walls' loads Sc and gaps;
  mu_int  = (Pc_xx - Pc_yy) / (2 (A_yy - A_xx)),        the fluid's own stress and gradient;

(compressive Sc, Pc). Plane strain (mode plane) is sigma_diff = 4 mu rate, the axisymmetric
extension (mode axi) sigma_diff = 3 mu rate_yy. Each must lie within --tol of the deck's mu
(mu_int within --tol-int, default --tol); also the interior's trace of A (incompressibility)
within 2% of A_yy, and in mode axi rate_xx = rate_zz within 5% of rate_yy at the walls (10%
inside, from one snapshot). Prints the values and
PASS/FAIL lines (sphdem.report); exit 1 if any fails.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
import sphdem  # noqa: E402


def walls(rundir, window):
    w = open(os.path.join(rundir, 'ps3_meta.dat')).read().split()
    meta = dict(zip(w[0::2], w[1::2]))
    d = np.loadtxt(os.path.join(rundir, 'ps3_history.dat'), comments='#', ndmin=2)
    t, xl, xr, yb, yt, zf, zb, Ll, Lr, Lb, Lt, Lf, Lk, Wf, Hf, Df = d.T
    sel = t >= t[-1] - window * (t[-1] - t[0])

    def rate(gap, size0):
        size = gap - (gap[0] - size0)
        return np.polyfit(t[sel], np.log(size[sel]), 1)[0]

    axi = meta['mode'] == 'axi'
    rxx = rate(xr - xl, Wf[0])
    ryy = rate(yt - yb, Hf[0])
    rzz = rate(zb - zf, Df[0]) if axi else 0.0
    sxx = np.mean(0.5 * (Ll + Lr)[sel] / (Hf * Df)[sel])
    syy = np.mean(0.5 * (Lb + Lt)[sel] / (Wf * Df)[sel])
    szz = np.mean(0.5 * (Lf + Lk)[sel] / (Wf * Hf)[sel]) if axi else float('nan')
    return meta, dict(rxx=rxx, ryy=ryy, rzz=rzz, sxx=sxx, syy=syy, szz=szz,
                      mu=(sxx - syy) / (2.0 * (ryy - rxx)))


def interior(rundir, frac):
    D = sphdem.read_dump(os.path.join(rundir, 'ps3_final.dump'))[-1]
    x = np.c_[D['x'], D['y'], D['z']]
    lo, hi = x.min(axis=0), x.max(axis=0)
    xc = 0.5 * (lo + hi)
    sel = np.all(np.abs(x - xc) <= 0.5 * frac * (hi - lo), axis=1)
    A = np.c_[np.ones(sel.sum()), x[sel] - xc]
    grad = np.array([np.linalg.lstsq(A, D[c][sel], rcond=None)[0][1:] for c in ('vx', 'vy', 'vz')])
    vol = (D['mass'][sel] / D['c_rhoa'][sel]).sum()
    pc = [-D[f'c_st[{k}]'][sel].sum() / vol for k in (1, 2, 3)]    # compressive
    return dict(n=int(sel.sum()), grad=grad, pxx=pc[0], pyy=pc[1], pzz=pc[2],
                mu=(pc[0] - pc[1]) / (2.0 * (grad[1, 1] - grad[0, 0])))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('rundir')
    ap.add_argument('--window', type=float, default=0.5)
    ap.add_argument('--frac', type=float, default=0.5)
    ap.add_argument('--tol', type=float, default=0.05)
    ap.add_argument('--tol-int', type=float, default=None)
    a = ap.parse_args(argv)
    meta, w = walls(a.rundir, a.window)
    f = interior(a.rundir, a.frac)
    mu = float(meta['mu'])
    axi = meta['mode'] == 'axi'
    g = f['grad']
    print(f"mode {meta['mode']} N {meta['N']} mu {mu:g}: walls rates xx {w['rxx']:.6g} yy "
          f"{w['ryy']:.6g} zz {w['rzz']:.6g} 1/s, stresses xx {w['sxx']:.6g} yy {w['syy']:.6g} "
          f"zz {w['szz']:.6g} Pa; mu_wall {w['mu']:.6g} ({w['mu'] / mu - 1:+.2%})")
    print(f"interior ({f['n']} particles): A_xx {g[0, 0]:.6g} A_yy {g[1, 1]:.6g} A_zz "
          f"{g[2, 2]:.6g} 1/s (off-diagonal max {np.abs(g - np.diag(np.diag(g))).max():.3g}), "
          f"Pc xx {f['pxx']:.6g} yy {f['pyy']:.6g} zz {f['pzz']:.6g} Pa; mu_int {f['mu']:.6g} "
          f"({f['mu'] / mu - 1:+.2%}); interior rate / wall rate (yy) {g[1, 1] / w['ryy']:.4f}")
    tol_int = a.tol if a.tol_int is None else a.tol_int
    # the walls' volume rate is not the fluid's: the first fluid layer settles into the plates
    # whose particles spread apart with the flow (README), so it is reported, not asserted
    print(f"walls: volume rate / rate_yy {(w['rxx'] + w['ryy'] + w['rzz']) / w['ryy']:+.4f}; "
          f"interior: trace A / A_yy {np.trace(g) / g[1, 1]:+.4f}")
    checks = [('|mu_wall/mu - 1|', abs(w['mu'] / mu - 1.0), a.tol),
              ('|mu_int/mu - 1|', abs(f['mu'] / mu - 1.0), tol_int),
              ('interior: |trace A| / |A_yy| (incompressible)', abs(np.trace(g) / g[1, 1]), 0.02)]
    if axi:
        checks.append(('walls: |rate_xx - rate_zz| / |rate_yy| (axisymmetric)',
                       abs(w['rxx'] - w['rzz']) / abs(w['ryy']), 0.05))
        checks.append(('interior: |A_xx - A_zz| / |A_yy| (axisymmetric)',
                       abs(g[0, 0] - g[2, 2]) / abs(g[1, 1]), 0.1))
    return sphdem.report(checks)


if __name__ == '__main__':
    sys.exit(main())
