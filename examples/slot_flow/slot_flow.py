#!/usr/bin/env python3
"""Run in.slot_flow over apertures and couplings, and compare the flux with the cubic law.

    slot_flow.py --out DIR [--wh 10,6,4,3,2,1] [--cpl sph,dem] [--p0 0] [--jobs 2]
                 [--lmp build/lmp] [--extra-var NAME=VALUE ...] [--check]
    slot_flow.py --out DIR --analyse-only [--check]

For each run (slot_flow_TAG.dat, profile_TAG.dat, slot_meta_TAG.dat, TAG = CPL_wWH_a1.0_pP0):
  q/q_ref    the flux over the last fifth of the run, over G w^3 / (12 mu) with w the walls' gap
             (tangent lines); 'drift' is its relative change over that fifth (steady if small)
  w_h/h      the hydraulic aperture (12 mu q / G)^(1/3) that the flux implies
  f_wall     the walls' x force per length over G w_fluid (momentum balance: 1 when steady)
and, from the velocity profile (fix ave/chunk, last block; 3 rows or more), a parabola fit
u = a (y - y1)(y2 - y), measured inside the fluid and independent of the flux (4 rows or more):
  w_p/h      its no-slip planes' distance y2 - y1 (the aperture the fluid sees)
  mu_p/mu    the viscosity from its curvature, G / (2 a)
  q/q(w_p)   the flux over G w_p^3 / (12 mu): the cubic law on the profile's own aperture
--check asserts, for the runs with SPH-type coupling and w >= 4 h: steady (drift < 1%), the
momentum balance within 2%, mu_p within 5% of mu, and the flux within 5% of the cubic law on w_p.
"""
import argparse
import glob
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, '..', '..'))
sys.path.insert(0, os.path.join(ROOT, 'python'))
from sphdem import frozen_copy, read_ave_time, read_history, report, run_many  # noqa: E402


def read_meta(path):
    words = open(path).read().split()
    return {k: (float(v) if k not in ('alpha', 'cpl') else v) for k, v in zip(words[::2], words[1::2])}


def profile_fit(path, G, mu):
    """Parabola fit of the last block of profile_TAG.dat (bins with particles only): returns
    (w_p, mu_p, nbins), or NaNs with fewer than 4 occupied bins (a parabola through 3 is exact)."""
    prof = read_ave_time(path)
    y, n, u = prof['Coord1'][-1], prof['Ncount'][-1], prof['vx'][-1]
    m = n > 0
    if m.sum() < 4:
        return float('nan'), float('nan'), int(m.sum())
    c2, c1, c0 = np.polyfit(y[m], u[m], 2)
    disc = c1 * c1 - 4 * c2 * c0
    if c2 >= 0 or disc <= 0:
        return float('nan'), float('nan'), int(m.sum())
    w_p = np.sqrt(disc) / abs(c2)
    return w_p, G / (2 * -c2), int(m.sum())


def analyse(out, tag):
    meta = read_meta(os.path.join(out, f'slot_meta_{tag}.dat'))
    hist = read_history(os.path.join(out, f'slot_flow_{tag}.dat'))
    t, q, w = hist['time'], hist['q'], hist['w']
    late = t >= t[0] + 0.8 * (t[-1] - t[0])
    G, mu, h = meta['G'], meta['mu'], meta['w'] / meta['wh']
    qm, wm = q[late].mean(), w[late].mean()
    r = {'tag': tag, 'cpl': tag.split('_')[0], 'wh': meta['wh'], 'p0': meta['p0'],
         'qr': qm / (G * wm ** 3 / (12 * mu)),
         'drift': (q[late][-1] - q[late][0]) / qm if qm != 0 else float('nan'),
         'w_h': (12 * mu * qm / G) ** (1.0 / 3.0) / h if qm > 0 else float('nan'),
         'fwall': hist['f_wall/Lx'][late].mean() / (G * hist['w_fluid'][late].mean()),
         'rho': hist['max|rho/rho0-1|'].max()}
    w_p, mu_p, nb = profile_fit(os.path.join(out, f'profile_{tag}.dat'), G, mu)
    r.update(w_p=w_p / h, mu_p=mu_p / mu, qp=qm / (G * w_p ** 3 / (12 * mu)), nbins=nb)
    return r


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', required=True)
    ap.add_argument('--wh', default='10,6,4,3,2,1')
    ap.add_argument('--cpl', default='sph,dem')
    ap.add_argument('--p0', default='0')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(ROOT, 'build', 'lmp'))
    ap.add_argument('--extra-var', action='append', default=[])
    ap.add_argument('--analyse-only', action='store_true')
    ap.add_argument('--check', action='store_true')
    args = ap.parse_args(argv)
    out = os.path.abspath(args.out)
    if not args.analyse_only:
        deck = frozen_copy(os.path.join(HERE, 'in.slot_flow'), out)
        base = dict(kv.split('=', 1) for kv in args.extra_var)
        jobs = [(f'{c}_w{w}_a1.0_p{p}', dict(base, cpl=c, wh=w, p0=p))
                for c in args.cpl.split(',') for p in args.p0.split(',') for w in args.wh.split(',')]
        for tag, sec in run_many(args.lmp, deck, out, jobs, args.jobs):
            print(f'{tag}: {sec:.1f} s', flush=True)
        tags = [j[0] for j in jobs]
    else:
        tags = sorted(os.path.basename(p)[len('slot_meta_'):-4]
                      for p in glob.glob(os.path.join(out, 'slot_meta_*.dat')))
    rows = [analyse(out, t) for t in tags]
    print(f"{'run':<22} {'q/q_ref':>9} {'drift':>8} {'w_h/h':>7} {'f_wall':>7} {'w_p/h':>7} "
          f"{'mu_p/mu':>8} {'q/q(w_p)':>9} {'rho err':>8}")
    for r in rows:
        print(f"{r['tag']:<22} {r['qr']:9.4f} {r['drift']:8.4f} {r['w_h']:7.3f} {r['fwall']:7.4f} "
              f"{r['w_p']:7.3f} {r['mu_p']:8.4f} {r['qp']:9.4f} {r['rho']:8.2e}")
    if not args.check:
        return 0
    checks = []
    for r in rows:
        if r['cpl'] == 'sph' and r['wh'] >= 4:
            checks += [(f"{r['tag']} drift", abs(r['drift']), 0.01),
                       (f"{r['tag']} |f_wall - 1|", abs(r['fwall'] - 1), 0.02),
                       (f"{r['tag']} |mu_p/mu - 1|", abs(r['mu_p'] - 1), 0.05),
                       (f"{r['tag']} |q/q(w_p) - 1|", abs(r['qp'] - 1), 0.05)]
    return report(checks)


if __name__ == '__main__':
    sys.exit(main())
