#!/usr/bin/env python3
"""Boudinage sweep over the matrix viscosity (KAU13 sec. 4, Fig. 8-10), with boudin counts.

    sweep.py [--mus 0.5,1,2,5,10] [--nl 5] [--aspect 8] [--strain 0.43] [--seed 2013]
             [--jobs 2] [--np 1] [--lmp build/lmp] [--out DIR] [--check] [--analyse-only]
             [--var NAME VALUE ...]

Runs in.boudinage for every mu (in parallel, one process each, or each on --np MPI ranks) on the
packing of the seed (read as data: the committed file of ../packing/data, or one made once on
one rank into DIR/packings), counts the boudins of every dump frame (analyse.py) and writes to DIR:
  boudins.csv        mu, final eps_xx, eps_yy, broken bonds, boudin count, wall time
  boudins_vs_strain.csv / .png   the count against eps_yy for every mu
  boudins_vs_mu.png  the final count against mu (log-log) with the fitted exponent and the
                     theory lines n ~ mu (unconfined matrix) and n ~ mu^(1/2) (confined)
  fig10_panels.png   the final state of every run side by side, every boudin (cluster of
                     intact bonds) in its own colour, matrix grey (KAU13 Fig. 10 style)
With --check the pass criteria of issue 6 are asserted: the final boudin count does not
decrease with mu, and the count at the largest mu is larger than at the smallest. The fitted
d ln n / d ln mu is printed and written to the CSV.
"""
import argparse
import concurrent.futures as cf
import math
import os
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
sys.path.insert(0, os.path.join(HERE, '..', 'packing'))
import analyse  # noqa: E402
import packings  # noqa: E402
import sphdem  # noqa: E402


def run_one(args):
    lmp, out, mu, nl, aspect, strain, seed, pkfile, nprocs, min_size, rerun, extra = args
    d = os.path.join(out, f'mu{mu:g}')
    os.makedirs(d, exist_ok=True)
    cmd = [lmp, '-in', os.path.join(HERE, 'in.boudinage'), '-var', 'mu', str(mu), '-var', 'nl',
           str(nl), '-var', 'aspect', f'{aspect:g}', '-var', 'strain', str(strain), '-var',
           'seed', str(seed), '-var', 'pkfile', pkfile, '-var', 'srcdir', HERE,
           '-log', 'log.lammps', '-screen', 'none'] + extra
    if nprocs > 1:
        cmd = ['mpirun', '-np', str(nprocs), '-x', 'LAMMPS_PLUGIN_PATH', '-x', 'LD_LIBRARY_PATH'] + cmd
    t0 = time.time()
    if rerun:
        subprocess.run(cmd, cwd=d, check=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
    wall = time.time() - t0
    rows = analyse.analyse(d, min_size)
    return dict(mu=mu, wall=wall, rows=rows, dir=d)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--mus', default='0.5,1,2,5,10')
    ap.add_argument('--nl', type=int, default=5)
    ap.add_argument('--aspect', type=float, default=8)
    ap.add_argument('--strain', type=float, default=0.43)
    ap.add_argument('--seed', type=int, default=2013, help='packing seed (default 2013)')
    ap.add_argument('--min-size', type=int, default=0,
                    help='smallest cluster counted as a boudin (default: max(5, nl))')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--var', nargs=2, action='append', default=[], metavar=('NAME', 'VALUE'),
                    help='more deck variables (e.g. --var cpl_alpha 3: the matrix-layer dashpot A / mu)')
    ap.add_argument('--np', type=int, default=1)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--out', default='boudinage_out')
    ap.add_argument('--check', action='store_true')
    ap.add_argument('--analyse-only', action='store_true',
                    help='do not run LAMMPS; analyse the runs already in --out')
    a = ap.parse_args()
    mus = [float(m) for m in a.mus.split(',')]
    min_size = a.min_size or max(5, a.nl)
    os.makedirs(a.out, exist_ok=True)
    # the packing, as data: the committed file, or one made once on one rank (packings.py)
    pkfile = ''
    if not a.analyse_only:
        pkfile = packings.ensure(
            os.path.abspath(a.lmp), os.path.join(HERE, 'in.boudinage'),
            ['-var', 'srcdir', HERE, '-var', 'nl', str(a.nl), '-var', 'aspect', f'{a.aspect:g}',
             '-var', 'seed', str(a.seed)],
            packings.name('boudinage', nl=a.nl, aspect=a.aspect, hm=1.5, seed=a.seed),
            os.path.join(os.path.abspath(a.out), 'packings'))
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(a.out), mu, a.nl, a.aspect, a.strain, a.seed,
             pkfile, a.np, min_size, not a.analyse_only, [w for nv in a.var for w in ('-var', nv[0], nv[1])])
            for mu in mus]
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        res = list(ex.map(run_one, jobs))

    # tables
    lines = ['mu,exx,eyy,broken,boudins,sizes,wall_s']
    strain_lines = ['mu,step,time,exx,eyy,broken,boudins']
    for r in res:
        f = r['rows'][-1]
        lines.append(f"{r['mu']:g},{f['exx']:.4f},{f['eyy']:.4f},{f['broken']},{f['boudins']},"
                     f"{f['sizes']},{r['wall']:.1f}")
        for q in r['rows']:
            strain_lines.append(f"{r['mu']:g},{q['step']},{q['time']:.6g},{q['exx']:.4f},"
                                f"{q['eyy']:.4f},{q['broken']},{q['boudins']}")
    ns = [r['rows'][-1]['boudins'] for r in res]
    slope = (sphdem.pooled_slope(mus, np.array([ns], dtype=float))[0]
             if min(ns) > 0 and len(mus) > 1 else float('nan'))
    local = [math.log(ns[k + 1] / ns[k]) / math.log(mus[k + 1] / mus[k])
             for k in range(len(mus) - 1) if ns[k] > 0 and ns[k + 1] > 0]
    lines.append(f'# d ln n / d ln mu (least squares over all mu) = {slope:.3f}; local: '
                 + ' '.join(f'{s:.2f}' for s in local)
                 + '; theory before saturation: 1 (unconfined), 0.5 (confined)')
    with open(os.path.join(a.out, 'boudins.csv'), 'w') as fh:
        fh.write('\n'.join(lines) + '\n')
    with open(os.path.join(a.out, 'boudins_vs_strain.csv'), 'w') as fh:
        fh.write('\n'.join(strain_lines) + '\n')
    print('\n'.join(lines))

    # plots
    sphdem.plot.line_plot(os.path.join(a.out, 'boudins_vs_strain.png'),
                          [([q['eyy'] for q in r['rows']], [q['boudins'] for q in r['rows']],
                            f"mu = {r['mu']:g} Pa s") for r in res],
                          xlabel='vertical shortening eps_yy', ylabel='boudins')
    mref = np.array([mus[0], mus[-1]])
    series = [(mus, ns, f'SPHDEM (slope {slope:.2f})', 'ko-'),
              (mref, ns[0] * mref / mus[0], 'n ~ mu (unconfined)', 'b--'),
              (mref, ns[0] * np.sqrt(mref / mus[0]), 'n ~ mu^1/2 (confined)', 'g:')]
    sphdem.plot.line_plot(os.path.join(a.out, 'boudins_vs_mu.png'), series,
                          xlabel='matrix viscosity mu (Pa s)', ylabel='boudins at the end',
                          logx=True, logy=True)
    # KAU13 Fig. 10 style: the final state of every run, one panel per mu, stacked; every boudin
    # (cluster of intact bonds of at least min_size particles) in its own colour, numbered from
    # the left, smaller debris dark grey, the matrix light grey
    fig, axes = sphdem.plot.new_figure(8.0, 1.6 * len(res) + 0.4, len(res), 1)
    axes = np.atleast_1d(axes)
    for ax, r, n in zip(axes, res, ns):
        f = sphdem.read_dump(os.path.join(r['dir'], 'dump.boudinage'))[-1]
        bonds = sphdem.read_bondlog(os.path.join(r['dir'], 'bonds.dat'))
        breaks = sphdem.read_breaklog(os.path.join(r['dir'], 'breaks.dat'))
        ids = np.asarray(f['id'])[np.asarray(f['type']) == analyse.LAYER_TYPE]
        labels = sphdem.cluster_labels(ids, sphdem.intact_bonds(bonds, breaks, step=f.timestep))
        sphdem.plot.draw_fragments(ax, f, labels, dem_types=[analyse.LAYER_TYPE], sph_types=[1],
                                   min_size=min_size,
                                   title=f"mu = {r['mu']:g} Pa s: {n} boudins at "
                                         f"eps_xx = {r['rows'][-1]['exx']:.2f}, "
                                         f"eps_yy = {r['rows'][-1]['eyy']:.2f}")
        ax.set_aspect('equal')
    sphdem.plot.save(fig, os.path.join(a.out, 'fig10_panels.png'), dpi=90)

    if a.check:
        ok = all(ns[k + 1] >= ns[k] for k in range(len(ns) - 1)) and ns[-1] > ns[0]
        print(f'check: boudin counts {ns} for mu {mus}: '
              f'{"non-decreasing" if ok else "NOT non-decreasing"}; exponent {slope:.3f}')
        if not ok:
            sys.exit(1)


if __name__ == '__main__':
    main()
