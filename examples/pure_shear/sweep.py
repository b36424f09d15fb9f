#!/usr/bin/env python3
"""Pure-shear sweep over viscosity and differential stress (KAU13 Fig. 5-6), with fits.

    sweep.py [--grid ci|paper] [--N 20] [--frame rows|paper] [--jobs 2] [--lmp build/lmp] [--out DIR]
             [--check]

Runs in.pure_shear for every (mu, sigma_diff) of the grid (in parallel, one process each),
analyses each run (analyse.py), and writes to DIR:
  pure_shear.csv    mu, sigma_diff input, measured sigma_diff, rate, mu_rec, wall time
  fits.csv          per mu: slope of sigma_diff against rate (through the origin), R^2,
                    slope/(4 mu), and what the paper's eq. 19 convention (sigma = mu rate) gives
  fig5_strain.png   strain against time (mu = 1000 where present)
  fig6_stress.png   sigma_diff against steady strain rate with the fits
  fig4_displacement.png  the displacement field of one run, like KAU13 Fig. 4
With --check the pass criteria of issue 5 are asserted: mu_rec within 5% (N = 20) or 2.5%
(N >= 40) of the input, slope/mu varying by less than 3% across mu, R^2 > 0.99.
"""
import argparse
import concurrent.futures as cf
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import analyse  # noqa: E402

GRIDS = {
    # CI-sized subset: 2 viscosities x 3 stresses
    'ci': [(mu, s) for mu in (1000.0, 2000.0) for s in (100.0, 200.0, 300.0)],
    # the paper's 26 runs: mu 500-3000 Pa s, sigma_diff 40-300 Pa (Fig. 6 spans these)
    'paper': [(500.0, s) for s in (40, 60, 80, 100, 120, 140)]
             + [(1000.0, s) for s in (60, 80, 100, 120, 140, 200, 300)]
             + [(2000.0, s) for s in (80, 120, 160, 200, 250, 300)]
             + [(3000.0, s) for s in (100, 140, 180, 220, 260, 300, 40)],
}


def run_one(args):
    lmp, out, N, mu, s, protocol, dump, rho0, frame = args
    d = os.path.join(out, f'mu{mu:g}_s{s:g}')
    os.makedirs(d, exist_ok=True)
    cmd = [lmp, '-in', os.path.join(HERE, 'in.pure_shear'), '-var', 'mu', str(mu), '-var', 'sdiff',
           str(s), '-var', 'N', str(N), '-var', 'protocol', protocol, '-var', 'rho0in', f'{rho0:.10g}',
           '-var', 'frame', frame,
           '-log', 'log.lammps', '-screen', 'none']
    if dump:
        cmd += ['-var', 'dumpfreq', '1']
    t0 = time.time()
    subprocess.run(cmd, cwd=d, check=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
    r = analyse.analyse(os.path.join(d, 'ps_history.dat'))
    r.update(mu=mu, s=s, wall=time.time() - t0, dir=d)
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--grid', choices=list(GRIDS), default='ci')
    ap.add_argument('--N', type=int, default=20)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--protocol', default='creep')
    ap.add_argument('--frame', default='rows', choices=['rows', 'paper'],
                    help="the deck's frame: rows (default) or paper (KAU13's double layers)")
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--out', default='pure_shear_out')
    ap.add_argument('--check', action='store_true')
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    grid = GRIDS[a.grid]
    # one numerical density for the whole grid: Re = rho0 s L^2/(4 mu^2) is 0.02 for the run with
    # the largest s/mu^2 and smaller for the others, so the runs are not dynamically similar
    # (their cost grows as 1/Re)
    L = a.N * 1.0e-3
    rho0 = min(4 * 0.02 * mu * mu / (s * L * L) for mu, s in grid)
    print(f'grid {a.grid}: {len(grid)} runs, N {a.N}, rho0 {rho0:.4g} kg/m^3, Re from '
          f'{max(rho0 * s * L * L / (4 * mu * mu) for mu, s in grid):.3g} down to '
          f'{min(rho0 * s * L * L / (4 * mu * mu) for mu, s in grid):.3g}')
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(a.out), a.N, mu, s, a.protocol, k == 0, rho0, a.frame)
            for k, (mu, s) in enumerate(grid)]
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        res = list(ex.map(run_one, jobs))

    with open(os.path.join(a.out, 'pure_shear.csv'), 'w') as fh:
        fh.write('mu_in,sigma_diff_in,Re,sigma_diff,rate,rate_xx,rate_yy,mu_rec,mu_rec_over_mu,wall_s\n')
        for r in res:
            Re = rho0 * r['s'] * L * L / (4 * r['mu'] ** 2)
            fh.write(f"{r['mu']:g},{r['s']:g},{Re:.4g},{r['sigma_diff']:.6g},{r['rate']:.6g},{r['rate_xx']:.6g},"
                     f"{r['rate_yy']:.6g},{r['mu_rec']:.6g},{r['mu_rec'] / r['mu']:.5f},{r['wall']:.1f}\n")
    fits = []
    for mu in sorted({r['mu'] for r in res}):
        rr = [r for r in res if r['mu'] == mu]
        x = np.array([r['rate'] for r in rr])
        y = np.array([r['sigma_diff'] for r in rr])
        slope = float(x @ y / (x @ x))    # through the origin: sigma_diff = slope * rate
        r2 = 1.0 - float(((y - slope * x) ** 2).sum() / ((y - y.mean()) ** 2).sum()) if len(rr) > 1 else float('nan')
        fits.append((mu, slope, r2, slope / (4 * mu), len(rr)))
    with open(os.path.join(a.out, 'fits.csv'), 'w') as fh:
        fh.write('mu,slope_Pa_s,R2,slope_over_4mu,slope_over_mu_eq19,runs\n')
        for mu, slope, r2, ratio, n in fits:
            fh.write(f'{mu:g},{slope:.6g},{r2:.6f},{ratio:.5f},{slope / mu:.5f},{n}\n')

    for r in res:
        print(f"mu {r['mu']:6g}  sigma_diff {r['s']:5g} (measured {r['sigma_diff']:.4g})  rate {r['rate']:.4g} 1/s"
              f"  mu_rec {r['mu_rec']:.5g}  ratio {r['mu_rec'] / r['mu']:.4f}  wall {r['wall']:.1f} s")
    for mu, slope, r2, ratio, n in fits:
        print(f'fit mu {mu:g}: slope {slope:.5g} Pa s, R^2 {r2:.5f}, slope/(4 mu) {ratio:.4f}; '
              f'paper convention (eq. 19, sigma = mu rate) would read slope/mu = {4 * ratio:.3f}')

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for r in res:
        if r['mu'] == (1000.0 if any(q['mu'] == 1000.0 for q in res) else res[0]['mu']):
            ax.plot(r['t'], -r['strain_yy'], label=f"{r['s']:g} Pa")
    ax.set_xlabel('time (s)')
    ax.set_ylabel('vertical shortening strain')
    ax.set_title('strain against time (cf. KAU13 Fig. 5)')
    ax.legend(fontsize=7, title='sigma_diff')
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'fig5_strain.png'), dpi=100)
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for mu, slope, r2, ratio, n in fits:
        rr = [r for r in res if r['mu'] == mu]
        x = np.array([r['rate'] for r in rr])
        y = np.array([r['sigma_diff'] for r in rr])
        line, = ax.plot(x, y, 'o', label=f'mu {mu:g}: slope {slope:.4g} (4mu = {4 * mu:g}), R² {r2:.4f}')
        xx = np.linspace(0, x.max() * 1.1, 10)
        ax.plot(xx, slope * xx, '-', color=line.get_color(), lw=1)
    ax.set_xlabel('steady strain rate (1/s)')
    ax.set_ylabel('differential stress (Pa)')
    ax.set_title('stress against strain rate (cf. KAU13 Fig. 6)')
    ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'fig6_stress.png'), dpi=100)
    dfile = os.path.join(res[0]['dir'], 'ps_final.dump')
    if os.path.exists(dfile):
        lines = open(dfile).read().splitlines()
        k = max(i for i, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
        d = np.array([[float(w) for w in l.split()] for l in lines[k + 1:]])
        f = d[:, 1] == 1
        fig, ax = plt.subplots(figsize=(4.6, 4))
        ax.quiver(d[f, 2], d[f, 3], d[f, 4], d[f, 5], angles='xy', scale_units='xy', scale=0.5)
        ax.scatter(d[~f, 2], d[~f, 3], s=6, c='tab:red')
        ax.set_aspect('equal')
        ax.set_title('displacement field (x2), cf. KAU13 Fig. 4')
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, 'fig4_displacement.png'), dpi=100)
    print('wrote', a.out)

    if a.check:
        tol = 0.05 if a.N < 40 else 0.025
        worst = max(abs(r['mu_rec'] / r['mu'] - 1) for r in res)
        ratios = [f[3] for f in fits]
        spread = (max(ratios) - min(ratios)) / np.mean(ratios)
        r2min = min(f[2] for f in fits)
        ok = worst <= tol and spread < 0.03 and r2min > 0.99
        print(f'{"PASS" if ok else "FAIL"}: largest |mu_rec/mu - 1| {worst:.4f} (tol {tol}), '
              f'spread of slope/mu {spread:.4f} (< 0.03), smallest R^2 {r2min:.5f} (> 0.99)')
        print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
        sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
