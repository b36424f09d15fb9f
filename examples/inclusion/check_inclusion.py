#!/usr/bin/env python3
"""Compare a run of in.viscous_inclusion (or in.rigid_inclusion) with the analytic solution.

    check_inclusion.py [RUNDIR] [--tol-rate 0.03] [--tol-v 0.05] [--tol-p 0.15] [--tol-amp 0.1]
                       [--csv FILE] [--map FILE.png]

Reads RUNDIR/inclusion_meta.dat and RUNDIR/inclusion_final.dump (id type x y vx vy [fx fy] mass c_rho;
type 1 matrix, 2 inclusion, 3 the frame that carries the analytic field) and reports, against
analytic.py:
  rate      the inclusion's strain rate (least-squares affine fit over its particles farther
            than h inside the interface) over e_in = 2 mu_m/(mu_m + mu_i) e;
  L2 v      sqrt(sum |v - v_a|^2 / sum |v_a|^2) over the fluid particles (types 1, 2) farther
            than h from the interface;
  L2 p      sqrt(sum (p - p_a)^2 / sum p_a^2) over the same particles, p from each particle's
            density by the Tait law less the background P0 (omitted for mu_i = mu_m, where p_a = 0);
  amp       the surface pressure amplitude: a least-squares fit of p = A (R/r)^2 cos 2theta over
            the matrix particles between R + h and R + 3h, over the analytic -4 mu_m e lam.
A rigid disk in simple shear (in.rigid_inclusion -var flow simple) reports instead of the strain
rate its rotation rate over Jeffery's -gdot/2 (the rigid motion of its particles fitted about
their centroid; --tol-rate bounds its error) and its own strain rate over gdot/2.
A disk that is one rigid body (-var body rigid: no bonds, so the forces fx, fy on its particles
are the fluid's alone) also reports the traction the fluid puts on it: the cos 2theta mode of
the normal and the sin 2theta mode of the tangential force of its particles,
  A_n = sum (f.n) cos 2theta / (pi R),  A_t = sum (f.t) sin 2theta / (pi R)
(theta about the disk's centre; turned by 45 degrees in simple shear), over the analytic
t_n = 4 mu_m e cos 2theta, t_t = -4 mu_m e sin 2theta (sigma.n at r = R of the rigid limit), and
the net torque over 4 pi mu_m R^2 e (zero for a free disk; --tol-traction bounds
|A_n/4mu e - 1| and |A_t/(-4mu e) - 1|). The normal traction comes from the forces on the disk,
the surface amplitude from the fluid's densities: two independent measures of one pressure.
With tolerances given, exits 1 if any of |rate - 1|, L2 v, L2 p, |amp - 1| exceeds its bound.
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
import analytic  # noqa: E402
import sphdem  # noqa: E402


def read_meta(rundir):
    w = open(os.path.join(rundir, 'inclusion_meta.dat')).read().split()
    meta = {}
    for k, v in zip(w[0::2], w[1::2]):
        try:
            meta[k] = float(v)
        except ValueError:
            meta[k] = v
    return meta


def measure(rundir):
    """The disk's own motion (strain rate, or rotation in simple shear) and the matrix fields
    against analytic.py; one dict for both decks and both flows."""
    meta = read_meta(rundir)
    D = sphdem.read_dump(os.path.join(rundir, 'inclusion_final.dump'))[-1]
    e, R, mum, mui = meta['e'], meta['R'], meta['mu_m'], meta['mu_i']
    h = R / meta['Rdx']
    x, y, typ = D['x'], D['y'], D['type']
    r = np.hypot(x, y)
    r2 = np.maximum(r * r, 1e-300)
    c = analytic.coefficients(e, R, mum, mui)
    res = dict(meta=meta, D=D)
    if meta.get('flow') == 'simple':
        # a free rigid disk in simple shear (gdot y, 0): its rigid motion about its centroid, the
        # rotation over Jeffery's -gdot/2, and its own strain rate over gdot/2
        gdot = 2 * e
        s = typ == 2
        xc, yc = x[s].mean(), y[s].mean()
        dxs, dys = x[s] - xc, y[s] - yc
        vxs, vys = D['vx'][s] - D['vx'][s].mean(), D['vy'][s] - D['vy'][s].mean()
        omega = float((dxs * vys - dys * vxs).sum() / (dxs * dxs + dys * dys).sum())
        A = np.c_[np.ones(s.sum()), dxs, dys]
        gx = np.linalg.lstsq(A, D['vx'][s], rcond=None)[0]
        gy = np.linalg.lstsq(A, D['vy'][s], rcond=None)[0]
        res.update(rate_rel=omega / (-0.5 * gdot), omega=omega,
                   strain_rel=np.hypot(gx[1] - gy[2], gx[2] + gy[1]) / 2 / e, drift=float(np.hypot(xc, yc) / h))
        vxa, vya = analytic.velocity_simple(x, y, gdot, R, mum, mui)
        pa = analytic.pressure_simple(x, y, gdot, R, mum, mui)
        cos2 = 2 * x * y / r2                     # cos 2theta' in the frame turned by 45 degrees
        fv = fp = (typ == 1) & (r > R + h)
    else:
        # the inclusion's strain rate: affine fit inside R - h
        s = (typ == 2) & (r < R - h)
        A = np.c_[np.ones(s.sum()), x[s], y[s]]
        gx = np.linalg.lstsq(A, D['vx'][s], rcond=None)[0]
        gy = np.linalg.lstsq(A, D['vy'][s], rcond=None)[0]
        rate = 0.5 * (gx[1] - gy[2])
        res.update(rate_rel=rate / c['e_in'] if abs(c['e_in']) > 1e-9 * e else float('nan'),
                   strain_rel=rate / e)   # for a rigid disk (in.rigid_inclusion): its own strain rate over e
        vxa, vya = analytic.velocity(x, y, e, R, mum, mui)
        pa = analytic.pressure(x, y, e, R, mum, mui)
        cos2 = (x * x - y * y) / r2
        fv = (typ != 3) & (np.abs(r - R) > h)
        # a rigid (DEM) disk's particles carry boundary values, not a fluid pressure: the matrix only
        fp = fv & (typ == 1) if 'coupling' in meta else fv
    # the fields away from the interface; the pressure from each particle's density (Tait law)
    p = meta['B'] * ((D['c_rho'] / meta['rho0']) ** 7 - 1.0) - meta['P0']
    L2v = np.sqrt(((D['vx'] - vxa) ** 2 + (D['vy'] - vya) ** 2)[fv].sum() / (vxa ** 2 + vya ** 2)[fv].sum())
    L2p = np.sqrt(((p - pa) ** 2)[fp].sum() / (pa ** 2)[fp].sum()) if abs(c['lam']) > 1e-12 else float('nan')
    ring = (typ == 1) & (r > R + h) & (r < R + 3 * h)
    basis = (R / r[ring]) ** 2 * cos2[ring]
    amp = float(basis @ p[ring] / (basis @ basis))
    amp_a = 4 * mum * c['C'] / (R * R)
    res.update(L2v=L2v, L2p=L2p, amp=amp, amp_a=amp_a, amp_rel=amp / amp_a if amp_a != 0 else float('nan'),
               n_in=int(s.sum()), p=p, pa=pa, vxa=vxa, vya=vya)
    res.update(traction(D, meta, e, R, mum))
    return res


def traction(D, meta, e, R, mum):
    """The fluid's traction on a rigid-body disk (fx, fy of its particles): cos 2theta mode of the
    normal and sin 2theta mode of the tangential part over the analytic 4 mu_m e, and the net
    torque about the disk's centre over 4 pi mu_m R^2 e."""
    nan = float('nan')
    out = dict(tn_rel=nan, tt_rel=nan, torque_rel=nan)
    if meta.get('body') != 'rigid' or 'fx' not in D:
        return out
    s = D['type'] == 2
    dx, dy = D['x'][s] - D['x'][s].mean(), D['y'][s] - D['y'][s].mean()
    fx, fy = D['fx'][s], D['fy'][s]
    th = np.arctan2(dy, dx)
    fn = fx * np.cos(th) + fy * np.sin(th)
    ft = -fx * np.sin(th) + fy * np.cos(th)
    th2 = th - np.pi / 4 if meta.get('flow') == 'simple' else th
    An = float((fn * np.cos(2 * th2)).sum() / (np.pi * R))
    At = float((ft * np.sin(2 * th2)).sum() / (np.pi * R))
    T = float((dx * fy - dy * fx).sum())
    scale = 4 * mum * e
    return dict(tn_rel=An / scale, tt_rel=At / -scale, torque_rel=T / (np.pi * R * R * scale))


def draw_map(path, res, dpi=60):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    D, m = res['D'], res['meta']
    f = D['type'] != 3
    x, y = D['x'][f] * 1e3, D['y'][f] * 1e3
    scale = 4 * m['mu_m'] * m['e']
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.6))
    lim = np.max(np.abs(res['pa'][f])) / scale or 1.0
    for a, val, title in ((ax[0], res['p'][f] / scale, 'SPH pressure / (4 mu_m e)'),
                          (ax[1], res['pa'][f] / scale, 'analytic pressure / (4 mu_m e)'),
                          (ax[2], np.hypot(D['vx'][f] - res['vxa'][f], D['vy'][f] - res['vya'][f])
                           / (m['e'] * m['R']), '|v - v_a| / (e R)')):
        kw = dict(vmin=-lim, vmax=lim, cmap='RdBu_r') if a is not ax[2] else dict(cmap='viridis')
        sc = a.scatter(x, y, c=val, s=4, **kw)
        th = np.linspace(0, 2 * np.pi, 200)
        a.plot(m['R'] * 1e3 * np.cos(th), m['R'] * 1e3 * np.sin(th), 'k-', lw=0.6)
        a.set_aspect('equal')
        a.set_title(f"mu_i/mu_m = {m['ratio']:g}, R/dx = {m['Rdx']:g}: {title}", fontsize=9)
        plt.colorbar(sc, ax=a, shrink=0.8)
    plt.tight_layout()
    plt.savefig(path, dpi=dpi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rundir', nargs='?', default='.')
    ap.add_argument('--tol-rate', type=float)
    ap.add_argument('--tol-v', type=float)
    ap.add_argument('--tol-p', type=float)
    ap.add_argument('--tol-amp', type=float, help='bound on |surface pressure amplitude / analytic - 1|')
    ap.add_argument('--tol-rigid', type=float, help="bound on a rigid disk's own strain rate over e")
    ap.add_argument('--tol-traction', type=float,
                    help='bound on the traction modes over the analytic, minus 1 (rigid-body disk)')
    ap.add_argument('--csv')
    ap.add_argument('--map')
    a = ap.parse_args()
    r = measure(a.rundir)
    m = r['meta']
    if m.get('flow') == 'simple':
        print(f"rigid disk in simple shear ({m.get('coupling', '?')} coupling), R/dx = {m['Rdx']:g}: rotation rate / "
              f"(-gdot/2) = {r['rate_rel']:.4f}, disk strain rate / (gdot/2) = {r['strain_rel']:.2e}, centre moved "
              f"{r['drift']:.3f} h, L2 v = {r['L2v']:.4f}, L2 p = {r['L2p']:.4f}, surface pressure amplitude "
              f"{r['amp']:.4g} Pa / analytic {r['amp_a']:.4g} Pa = {r['amp_rel']:.4f}")
    else:
        inside = (f"disk's strain rate / e = {r['strain_rel']:.2e}" if 'coupling' in m else
                  f"strain rate inside / analytic = {r['rate_rel']:.4f}")
        print(f"inclusion mu_i/mu_m = {m['ratio']:g}, R/dx = {m['Rdx']:g}: {inside} "
              f"({r['n_in']} particles), L2 v = {r['L2v']:.4f}, L2 p = {r['L2p']:.4f}, "
              f"surface pressure amplitude {r['amp']:.4g} Pa / analytic {r['amp_a']:.4g} Pa = {r['amp_rel']:.4f}")
    if not np.isnan(r['tn_rel']):
        print(f"traction on the disk / analytic: normal {r['tn_rel']:.4f}, tangential {r['tt_rel']:.4f}; "
              f"net torque / (4 pi mu_m R^2 e) = {r['torque_rel']:.2e}")
    line = (f"{m['ratio']:g},{m['Rdx']:g},{r['rate_rel']:.6g},{r['L2v']:.6g},{r['L2p']:.6g},{r['amp_rel']:.6g}")
    print('csv: ' + line)
    if a.csv:
        new = not os.path.exists(a.csv)
        with open(a.csv, 'a') as fh:
            if new:
                fh.write('ratio,Rdx,rate_over_analytic,L2_v,L2_p,amp_over_analytic\n')
            fh.write(line + '\n')
    if a.map:
        draw_map(a.map, r)
    checks = []
    if a.tol_rate is not None:
        checks.append(('|rate/analytic - 1|', abs(r['rate_rel'] - 1), a.tol_rate))
    if a.tol_v is not None:
        checks.append(('L2 v', r['L2v'], a.tol_v))
    if a.tol_p is not None and not np.isnan(r['L2p']):
        checks.append(('L2 p', r['L2p'], a.tol_p))
    if a.tol_rigid is not None:
        checks.append(("|disk's strain rate| / e", abs(r['strain_rel']), a.tol_rigid))
    if a.tol_amp is not None:
        checks.append(('|amplitude/analytic - 1|', abs(r['amp_rel'] - 1), a.tol_amp))
    if a.tol_traction is not None:
        # NaN (no rigid body, no forces in the dump) fails the check rather than passing it
        checks.append(('|normal traction/analytic - 1|', abs(r['tn_rel'] - 1), a.tol_traction))
        checks.append(('|tangential traction/analytic - 1|', abs(r['tt_rel'] - 1), a.tol_traction))
    sys.exit(sphdem.report(checks))


if __name__ == '__main__':
    main()
