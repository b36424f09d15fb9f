#!/usr/bin/env python3
"""Tutorial 2: a parameter sweep of the pure-shear validation, run in-process.

For every (mu, sigma_diff) of a grid this script creates a LAMMPS instance, reads the deck
examples/pure_shear/in.pure_shear with ``lmp.file()`` and then drives the run itself, in chunks,
gathering the wall positions and loads in memory: no output file is read.

* ``lammps(cmdargs=['-var', 'mu', ..., '-var', 'strain', '0', '-log', 'none', '-screen', 'none'])``:
  the deck's variables (index style) are set from the command line. With ``strain 0`` the deck
  builds the scene and does ``run 0`` (set-up only); this script then runs the real number of
  steps, ``nstep = strain / rate / dt`` with the deck's target rate ``sigma_diff / (4 mu)``, as
  ``run M pre no post no`` chunks (no set-up between chunks, so the chunks make one run). The
  deck's own ``fix print`` history (every step at strain 0) is removed first.
* after each chunk: ``lmp.extract_fix('wleft', LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 0)`` is the
  left wall's position (f_wleft[1]), index 1 its load (f_wleft[2]); ``lmp.extract_variable('Wf')``
  the fluid block's width (an equal-style variable); ``lmp.get_thermo('time')`` the time.
* the analysis is that of examples/pure_shear/analyse.py, with the sphdem package: block size
  from the wall gaps less the constant plate thickness, true strains ln(W/W0), ln(H/H0), steady
  rates by least squares over the second half (:func:`sphdem.strain_rate`, with R^2), pure-shear
  rate (rate_xx - rate_yy)/2, sigma_diff = mean(L_top/W - L_side/H), and
  mu_rec = sigma_diff / (4 rate).

The deck's creep protocol only (the paper protocol ramps its walls over 5% of the run time, which
``strain 0`` would make 0). Each run gets the deck's own density (Re = 0.02 per run, so runs of
equal sigma_diff/mu are dynamically similar and give the same mu_rec/mu); ``--rho0`` gives one
density to all, as examples/pure_shear/sweep.py does.

Default: the tiny grid, mu 1000, 2000 Pa s x sigma_diff 100, 200 Pa at N = 16 (4 runs, ~10 s on
one core), asserting |mu_rec/mu - 1| <= 3%. N = 10 gives mu_rec/mu = 0.983, N = 16 0.987 and
N = 20 0.989 (with the deck's paper frame 1.13, 1.060, 1.022; examples/pure_shear/README.md).

    . build/env.sh
    /usr/bin/python3 python/tutorials/tutorial_sweep.py                   # tiny grid, N 16
    /usr/bin/python3 python/tutorials/tutorial_sweep.py --grid ci --N 20 --tol 0.05
    /usr/bin/python3 python/tutorials/tutorial_sweep.py --mu 500 1000 --sdiff 40 80 120 --csv out.csv
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, lammps

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))          # the sphdem package, if not on PYTHONPATH
import sphdem  # noqa: E402

DECK = os.path.normpath(os.path.join(HERE, '..', '..', 'examples', 'pure_shear', 'in.pure_shear'))

GRIDS = {
    'tiny': [(mu, s) for mu in (1000.0, 2000.0) for s in (100.0, 200.0)],
    'ci': [(mu, s) for mu in (1000.0, 2000.0) for s in (100.0, 200.0, 300.0)],
    'paper': [(500.0, s) for s in (40, 60, 80, 100, 120, 140)]
             + [(1000.0, s) for s in (60, 80, 100, 120, 140, 200, 300)]
             + [(2000.0, s) for s in (80, 120, 160, 200, 250, 300)]
             + [(3000.0, s) for s in (40, 100, 140, 180, 220, 260, 300)],
}
WALLS = ('wleft', 'wright', 'wbot', 'wtop')


def run_case(mu, sdiff, N, strain, samples=400, rho0=None, deck=DECK):
    """One pure-shear run in this process; returns the history (dict of arrays) and the meta
    data (dt, steps, rho0)."""
    args = ['-nocite', '-log', 'none', '-screen', 'none', '-var', 'mu', repr(mu), '-var', 'sdiff',
            repr(sdiff), '-var', 'N', str(N), '-var', 'strain', '0', '-var', 'protocol', 'creep']
    if rho0:
        args += ['-var', 'rho0in', repr(rho0)]
    lmp = lammps(cmdargs=args)
    cwd = os.getcwd()
    with tempfile.TemporaryDirectory(prefix='ps_') as work:   # the deck writes ps_meta.dat
        os.chdir(work)
        try:
            lmp.file(deck)                   # builds the scene, run 0
            lmp.command('unfix hist')        # the deck's fix print (every step at strain 0)
            dt = lmp.extract_global('dt')
            nstep = int(round(strain / (sdiff / (4.0 * mu)) / dt))
            chunk = max(1, nstep // samples)
            hist = {k: [] for k in ('time', 'xl', 'xr', 'yb', 'yt', 'Ll', 'Lr', 'Lb', 'Lt',
                                    'Wf', 'Hf')}

            def sample():
                hist['time'].append(lmp.get_thermo('time'))
                for w, (pos, load) in zip(WALLS, (('xl', 'Ll'), ('xr', 'Lr'), ('yb', 'Lb'),
                                                  ('yt', 'Lt'))):
                    hist[pos].append(lmp.extract_fix(w, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 0))
                    hist[load].append(lmp.extract_fix(w, LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 1))
                hist['Wf'].append(lmp.extract_variable('Wf'))
                hist['Hf'].append(lmp.extract_variable('Hf'))

            sample()
            done = 0
            while done < nstep:
                m = min(chunk, nstep - done)
                lmp.command(f'run {m} pre no post no')
                done += m
                sample()
            meta = dict(dt=dt, steps=nstep, rho0=lmp.extract_variable('rho0'),
                        natoms=lmp.get_natoms())
        finally:
            os.chdir(cwd)
            lmp.close()
    return {k: np.array(v) for k, v in hist.items()}, meta


def analyse(h, window=0.5):
    """Steady rates, sigma_diff and mu_rec from a history (as examples/pure_shear/analyse.py)."""
    W = sphdem.wall_gap(h['xl'], h['xr'], offset=(h['xr'][0] - h['xl'][0]) - h['Wf'][0])
    H = sphdem.wall_gap(h['yb'], h['yt'], offset=(h['yt'][0] - h['yb'][0]) - h['Hf'][0])
    fx = sphdem.strain_rate(h['time'], sphdem.true_strain(W), fraction=window)
    fy = sphdem.strain_rate(h['time'], sphdem.true_strain(H), fraction=window)
    sel = h['time'] >= fx.window[0]
    syy = 0.5 * (h['Lt'] + h['Lb'])[sel] / h['Wf'][sel]
    sxx = 0.5 * (h['Ll'] + h['Lr'])[sel] / h['Hf'][sel]
    sdiff = float(np.mean(syy - sxx))
    rate = 0.5 * (fx.rate - fy.rate)
    return dict(sigma_diff=sdiff, rate=rate, rate_xx=fx.rate, rate_yy=fy.rate,
                r2=min(fx.r2, fy.r2), mu_rec=sdiff / (4.0 * rate), volrate=fx.rate + fy.rate)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--grid', choices=list(GRIDS), default='tiny')
    ap.add_argument('--mu', type=float, nargs='+', help='viscosities (Pa s), instead of --grid')
    ap.add_argument('--sdiff', type=float, nargs='+', help='differential stresses (Pa), with --mu')
    ap.add_argument('--N', type=int, default=16, help='particles across the block (default 16)')
    ap.add_argument('--strain', type=float, default=0.06)
    ap.add_argument('--samples', type=int, default=400, help='history samples (chunks) per run')
    ap.add_argument('--window', type=float, default=0.5, help='fitted fraction of the run')
    ap.add_argument('--rho0', type=float, default=None, help='one density for every run')
    ap.add_argument('--tol', type=float, default=0.03, help='allowed |mu_rec/mu - 1|')
    ap.add_argument('--no-check', action='store_true', help='report only, do not assert')
    ap.add_argument('--csv', help='write the table to this CSV file')
    ap.add_argument('--deck', default=DECK)
    a = ap.parse_args()
    if a.mu:
        grid = [(mu, s) for mu in a.mu for s in (a.sdiff or [100.0])]
    else:
        grid = GRIDS[a.grid]
    L = a.N * 1.0e-3
    print(f'pure-shear sweep: {len(grid)} runs, N {a.N}, strain {a.strain}, deck {a.deck}')
    head = ('mu_Pas', 'sdiff_in_Pa', 'Re', 'sdiff_Pa', 'rate_1ps', 'vol_rate', 'R2', 'mu_rec',
            'ratio', 'steps', 'wall_s')
    print(' '.join(f'{h:>11s}' for h in head))
    rows, failed = [], []
    for mu, s in grid:
        t0 = time.time()
        h, meta = run_case(mu, s, a.N, a.strain, a.samples, a.rho0, a.deck)
        r = analyse(h, a.window)
        re = meta['rho0'] * s * L * L / (4 * mu * mu)
        ratio = r['mu_rec'] / mu
        row = (mu, s, re, r['sigma_diff'], r['rate'], r['volrate'], r['r2'], r['mu_rec'], ratio,
               meta['steps'], time.time() - t0)
        rows.append(row)
        print(' '.join(f'{v:11.5g}' for v in row), flush=True)
        ok = np.isfinite(ratio) and abs(ratio - 1) <= a.tol and r['r2'] > 0.99
        if not ok:
            failed.append((mu, s, ratio, r['r2']))
    if a.csv:
        with open(a.csv, 'w') as fh:
            fh.write(','.join(head) + '\n')
            for row in rows:
                fh.write(','.join(f'{v:.8g}' for v in row) + '\n')
    ratios = np.array([r[8] for r in rows])
    print(f'mu_rec/mu: {ratios.min():.4f} .. {ratios.max():.4f} '
          f'(largest |mu_rec/mu - 1| = {np.abs(ratios - 1).max():.4f}, tolerance {a.tol})')
    if a.no_check:
        return 0
    for mu, s, ratio, r2 in failed:
        print(f'FAIL: mu {mu:g} sdiff {s:g}: mu_rec/mu = {ratio:.4f}, R^2 = {r2:.5f}')
    print(f'{len(rows) - len(failed)} passed, {len(failed)} failed')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
