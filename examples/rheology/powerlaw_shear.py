#!/usr/bin/env python3
"""Power-law pure shear: recover the flow index n and the consistency K from the flagship deck.

    powerlaw_shear.py --n 0.3333333333333333 --K 85.5 [--sdiff 50 100 200] [--N 20] [--jobs 2]
                      [--lmp build/lmp] [--out DIR] [--tol-n 0.03] [--tol-K 0.05] [--check]

Runs examples/pure_shear/in.pure_shear (creep protocol, frame rows) with a power-law fluid,
'-var n N -var K K', at each differential stress, and measures each run from the walls as
analyse.py does (steady rate from the wall gaps, sigma_diff from the wall loads). In pure shear
eII = rate, so the law of physics/sphdem_viscosity.h gives

    sigma_diff = 4 mu_eff rate = 4 K rate^n        (log sigma = log 4K + n log rate)

A least-squares line through (log rate, log sigma_diff) gives n (its slope; the stress exponent
of a creep law is 1/n) and K (from its intercept). Prints each run, the fit and the errors; with
--check, |n_fit/n - 1| <= tol-n and |K_fit/K - 1| <= tol-K must hold. Writes DIR/powerlaw.csv and
DIR/powerlaw_fit.png.
"""
import argparse
import concurrent.futures as cf
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PS = os.path.join(HERE, '..', 'pure_shear')
sys.path.insert(0, PS)
import analyse  # noqa: E402


def run_one(args):
    lmp, out, N, n, K, s = args
    d = os.path.join(out, f'n{n:.4g}_s{s:g}')
    os.makedirs(d, exist_ok=True)
    cmd = [lmp, '-in', os.path.join(PS, 'in.pure_shear'), '-var', 'n', repr(n), '-var', 'K', repr(K),
           '-var', 'sdiff', str(s), '-var', 'N', str(N), '-log', 'log.lammps', '-screen', 'none']
    t0 = time.time()
    subprocess.run(cmd, cwd=d, check=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
    r = analyse.analyse(os.path.join(d, 'ps_history.dat'))
    r.update(s=s, wall=time.time() - t0)
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--n', type=float, required=True, help='flow index (1/stress exponent)')
    ap.add_argument('--K', type=float, required=True, help='consistency, Pa s^n')
    ap.add_argument('--sdiff', type=float, nargs='+', default=[50.0, 100.0, 200.0])
    ap.add_argument('--N', type=int, default=20)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--out', default='powerlaw_shear_out')
    ap.add_argument('--tol-n', type=float, default=0.03)
    ap.add_argument('--tol-K', type=float, default=0.05)
    ap.add_argument('--check', action='store_true')
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(a.out), a.N, a.n, a.K, s) for s in a.sdiff]
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        res = list(ex.map(run_one, jobs))

    rate = np.array([r['rate'] for r in res])
    sig = np.array([r['sigma_diff'] for r in res])
    n_fit, c = np.polyfit(np.log(rate), np.log(sig), 1)
    K_fit = np.exp(c) / 4.0
    with open(os.path.join(a.out, 'powerlaw.csv'), 'w') as fh:
        fh.write('n,K,sigma_diff_in,sigma_diff,rate,mu_rec,mu_law,wall_s\n')
        for r in res:
            mu_law = a.K * r['rate'] ** (a.n - 1.0)
            fh.write(f"{a.n:.6g},{a.K:.6g},{r['s']:g},{r['sigma_diff']:.6g},{r['rate']:.6g},"
                     f"{r['mu_rec']:.6g},{mu_law:.6g},{r['wall']:.1f}\n")
    for r in res:
        # the law's mu_eff at the measured rate, against the one recovered from the walls
        mu_law = a.K * r['rate'] ** (a.n - 1.0)
        print(f"sigma_diff {r['s']:6g} Pa (measured {r['sigma_diff']:.5g})  rate {r['rate']:.5g} 1/s  "
              f"mu_rec {r['mu_rec']:.5g}  mu_law(rate) {mu_law:.5g}  ratio {r['mu_rec'] / mu_law:.4f}  "
              f"wall {r['wall']:.1f} s")
    en, eK = n_fit / a.n - 1.0, K_fit / a.K - 1.0
    print(f'fit: n {n_fit:.5f} (input {a.n:.5f}, error {en:+.4f}; stress exponent {1 / n_fit:.4f}), '
          f'K {K_fit:.5g} (input {a.K:.5g}, error {eK:+.4f}) Pa s^n, from {len(res)} runs')

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.loglog(rate, sig, 'o', label='SPHDEM (walls)')
    rr = np.geomspace(rate.min() / 1.5, rate.max() * 1.5, 20)
    ax.loglog(rr, 4 * a.K * rr ** a.n, '-', lw=1, label=f'4 K rate^n, n = {a.n:.4g}')
    ax.set_xlabel('steady strain rate (1/s)')
    ax.set_ylabel('differential stress (Pa)')
    ax.set_title(f'power-law pure shear: n fit {n_fit:.4f}, K fit {K_fit:.4g}')
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'powerlaw_fit.png'), dpi=100)

    if a.check:
        ok = abs(en) <= a.tol_n and abs(eK) <= a.tol_K
        print(f"{'PASS' if ok else 'FAIL'}: |n error| {abs(en):.4f} (tolerance {a.tol_n}), "
              f"|K error| {abs(eK):.4f} (tolerance {a.tol_K})")
        sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
