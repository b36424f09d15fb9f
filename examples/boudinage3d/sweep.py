#!/usr/bin/env python3
"""3D boudinage sweep over the matrix viscosity and the mode of extension (issue 20).

    sweep.py [--mus 0.5,1,2,5] [--modes uniaxial,biaxial] [--aspect 6] [--jobs 2]
             [--lmp build/lmp] [--out DIR] [--at 0.15] [--analyse-only] [--var NAME VALUE ...]

Runs in.boudinage3d for every (mode, mu), in parallel (one process each), into DIR/MODE_muMU,
then analyses every run (analyse.py) and writes to DIR:
  summary.csv   mode, mu, wall time, and at the frame nearest eps_zz = --at and at the last
                frame: broken bonds, connected boudins, mean damage, the damage bands' contrast
                and significance across x and y, and the necks across x and y
  MODE_muMU.png the layer from above at three strains (analyse.py --png)
and prints the table. The packing is the stored one of the deck's geometry (../packing/data).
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

COLS = ['broken', 'boudins', 'damage', 'sx', 'sy', 'necks_x', 'necks_y']


def run_one(lmp, out, mode, mu, aspect, extra, rerun):
    d = os.path.join(out, f'{mode}_mu{mu:g}')
    os.makedirs(d, exist_ok=True)
    cmd = [lmp, '-in', os.path.join(HERE, 'in.boudinage3d'), '-var', 'mode', mode, '-var', 'mu',
           f'{mu:g}', '-var', 'aspect', f'{aspect:g}', '-var', 'srcdir', HERE, '-log',
           'log.lammps', '-screen', 'none'] + extra
    t0 = time.time()
    if rerun:
        subprocess.run(cmd, cwd=d, check=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
        with open(os.path.join(d, 'wall.txt'), 'w') as fh:
            fh.write(f'{time.time() - t0:.1f}\n')
    return d


def wall_time(d):
    p = os.path.join(d, 'wall.txt')
    return float(open(p).read().split()[0]) if os.path.exists(p) else float('nan')


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--mus', default='0.5,1,2,5')
    ap.add_argument('--modes', default='uniaxial,biaxial')
    ap.add_argument('--aspect', type=float, default=6)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--out', default='boudinage3d_out')
    ap.add_argument('--at', type=float, default=0.15, help='the strain eps_zz of the first table')
    ap.add_argument('--analyse-only', action='store_true')
    ap.add_argument('--dpi', type=int, default=100, help='of the pictures')
    ap.add_argument('--var', nargs=2, action='append', default=[], metavar=('NAME', 'VALUE'))
    a = ap.parse_args()
    mus = [float(m) for m in a.mus.split(',')]
    modes = a.modes.split(',')
    extra = [w for nv in a.var for w in ('-var', nv[0], nv[1])]
    os.makedirs(a.out, exist_ok=True)
    jobs = [(mode, mu) for mu in mus for mode in modes]
    with cf.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as ex:
        dirs = list(ex.map(lambda j: run_one(os.path.abspath(a.lmp), a.out, j[0], j[1], a.aspect,
                                             extra, not a.analyse_only), jobs))
    head = ['mode', 'mu', 'wall_s'] + [f'{c}@{a.at:g}' for c in COLS] + ['ezz_end'] + \
        [f'{c}@end' for c in COLS]
    lines = [','.join(head)]
    for (mode, mu), d in zip(jobs, dirs):
        rows, frames = analyse.analyse(d, keep_frames=True)
        k = int(np.argmin([abs(r['ezz'] - a.at) for r in rows]))
        r0, r1 = rows[k], rows[-1]
        fmt = (lambda r: [f"{r['broken']}", f"{r['boudins']}", f"{r['damage']:.3f}",
                          f"{r['sx']:.2f}", f"{r['sy']:.2f}", f"{r['necks_x']}",
                          f"{r['necks_y']}"])
        lines.append(','.join([mode, f'{mu:g}', f'{wall_time(d):.0f}'] + fmt(r0) +
                              [f"{r1['ezz']:.3f}"] + fmt(r1)))
        analyse.top_views(frames, rows, os.path.join(a.out, f'{mode}_mu{mu:g}.png'),
                          title=f'{mode}, mu {mu:g} Pa s', dpi=a.dpi)
    print('\n'.join(lines))
    with open(os.path.join(a.out, 'summary.csv'), 'w') as fh:
        fh.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    main()
