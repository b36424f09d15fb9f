#!/usr/bin/env python3
"""Viscous-inclusion benchmark over viscosity ratios, resolutions and interface forms.

    sweep.py --out DIR [--ratios 0.01 0.1 10 100] [--Rdx 5 10 20] [--iface plain onesided]
             [--max-steps 2e5] [--jobs 2] [--lmp build/lmp]

Runs in.viscous_inclusion for every combination (skipping those whose step count, 3 (2 Rdx)^2
max(1, ratio), exceeds --max-steps), checks each with check_inclusion.py and writes
DIR/inclusion.csv (iface, ratio, Rdx, strain rate inside / analytic, L2 v, L2 p, surface pressure
amplitude / analytic, wall time) and, per ratio, the observed order of |rate - 1| and of L2 v
between the two finest resolutions. DIR/map_<iface>_ratio<q>_R<Rdx>.png: pressure and velocity
error maps of the finest run of every (iface, ratio).
"""
import argparse
import concurrent.futures as cf
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_inclusion  # noqa: E402


def run_one(job):
    lmp, out, iface, q, Rdx = job
    d = os.path.join(out, f'{iface}_ratio{q:g}_R{Rdx}')
    os.makedirs(d, exist_ok=True)
    t0 = time.time()
    subprocess.run([lmp, '-in', os.path.join(HERE, 'in.viscous_inclusion'), '-var', 'Rdx', str(Rdx), '-var',
                    'ratio', f'{q:g}', '-var', 'iface', iface, '-log', 'log.lammps', '-screen', 'none'],
                   cwd=d, check=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
    r = check_inclusion.measure(d)
    return dict(iface=iface, q=q, Rdx=Rdx, rate=r['rate_rel'], L2v=r['L2v'], L2p=r['L2p'], amp=r['amp_rel'],
                wall=time.time() - t0, dir=d)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', required=True)
    ap.add_argument('--ratios', type=float, nargs='+', default=[0.01, 0.1, 10.0, 100.0])
    ap.add_argument('--Rdx', type=int, nargs='+', default=[5, 10, 20])
    ap.add_argument('--iface', nargs='+', default=['plain', 'onesided'])
    ap.add_argument('--max-steps', type=float, default=2e5)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(a.out), f, q, R) for f in a.iface for q in a.ratios
            for R in a.Rdx if 3 * (2 * R) ** 2 * max(1.0, q) <= a.max_steps]
    jobs.sort(key=lambda j: -(4 * j[4] + 12) ** 2 * 3 * (2 * j[4]) ** 2 * max(1.0, j[3]))   # longest first
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        rows = list(ex.map(run_one, jobs))
    rows.sort(key=lambda r: (a.iface.index(r['iface']), r['q'], r['Rdx']))
    with open(os.path.join(a.out, 'inclusion.csv'), 'w') as fh:
        fh.write('iface,ratio,Rdx,rate_over_analytic,L2_v,L2_p,amp_over_analytic,wall_s\n')
        for r in rows:
            fh.write(f"{r['iface']},{r['q']:g},{r['Rdx']},{r['rate']:.6g},{r['L2v']:.6g},{r['L2p']:.6g},"
                     f"{r['amp']:.6g},{r['wall']:.1f}\n")
    print(f"{'iface':9} {'ratio':>6} {'R/dx':>4} {'rate':>8} {'L2 v':>7} {'L2 p':>7} {'amp':>7} {'s':>6}")
    for r in rows:
        print(f"{r['iface']:9} {r['q']:6g} {r['Rdx']:4d} {r['rate']:8.4f} {r['L2v']:7.4f} {r['L2p']:7.4f} "
              f"{r['amp']:7.4f} {r['wall']:6.1f}")
    for f in a.iface:
        for q in a.ratios:
            sel = sorted((r for r in rows if r['iface'] == f and r['q'] == q), key=lambda r: r['Rdx'])
            if len(sel) >= 2:
                c, d = sel[-2], sel[-1]
                o_rate = (math.log(abs(c['rate'] - 1) / abs(d['rate'] - 1)) / math.log(d['Rdx'] / c['Rdx'])
                          if abs(d['rate'] - 1) > 0 and abs(c['rate'] - 1) > 0 else float('nan'))
                o_v = math.log(c['L2v'] / d['L2v']) / math.log(d['Rdx'] / c['Rdx'])
                print(f"{f} ratio {q:g}: order between R/dx {c['Rdx']} and {d['Rdx']}: rate error {o_rate:.2f}, "
                      f"L2 v {o_v:.2f}")
            if sel:
                res = check_inclusion.measure(sel[-1]['dir'])
                check_inclusion.draw_map(os.path.join(a.out, f"map_{f}_ratio{q:g}_R{sel[-1]['Rdx']}.png"), res)


if __name__ == '__main__':
    main()
