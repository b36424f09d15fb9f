#!/usr/bin/env python3
"""Rigid-inclusion benchmark: a bonded DEM disk in pure and simple shear, over resolutions,
coupling modes and boundary treatments.

    rigid_sweep.py --out DIR [--Rdx 5 10 20] [--cases simple:sph:adami simple:sph:paper ...]
                   [--jobs 2] [--lmp build/lmp]

Each case is flow:coupling:opt[:body]: flow pure|simple, coupling sph|dem; opt is the boundary
treatment adami|linear|paper for sph, and the fluid-disk dashpot for dem: zetaZ (the normal ratio form,
damping ratio Z) or dampA (the ESyS dashpot on the full relative velocity, coefficient A Pa s); body bonds (default) or rigid
(fix rigid; then the traction the fluid puts on the disk is measured too). Runs in.rigid_inclusion for every case and R/dx, checks each with
check_inclusion.py and writes DIR/rigid.csv: flow, coupling, bnd, body, R/dx, rotation rate over
-gdot/2 (simple shear; NaN in pure shear), L2 v, L2 p (matrix, farther than h from the disk),
surface pressure amplitude over the analytic one, the normal and tangential traction modes on a
rigid-body disk over the analytic ones (NaN for a bonded disk), wall time.
"""
import argparse
import concurrent.futures as cf
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_inclusion  # noqa: E402

DEFAULT = ['simple:sph:adami', 'simple:sph:linear', 'simple:sph:paper', 'simple:dem:zeta0.5',
           'simple:dem:damp1000', 'simple:dem:damp2000', 'simple:dem:damp3000', 'pure:sph:adami',
           'pure:sph:linear', 'pure:sph:paper', 'pure:dem:zeta0.5', 'pure:dem:damp1000',
           'pure:dem:damp3000', 'simple:sph:linear:rigid', 'simple:dem:damp3000:rigid',
           'pure:sph:linear:rigid', 'pure:dem:damp3000:rigid']


def run_one(job):
    lmp, out, case, Rdx = job
    flow, coupling, bnd = case.split(':')[:3]
    body = case.split(':')[3] if case.count(':') > 2 else 'bonds'
    d = os.path.join(out, f'{flow}_{coupling}_{bnd}_{body}_R{Rdx}')
    os.makedirs(d, exist_ok=True)
    if coupling == 'sph':
        opts = ['-var', 'bnd', bnd]
    else:
        form = 'zeta' if bnd.startswith('zeta') else 'damp'
        opts = ['-var', 'cdamp', form, '-var', 'cdval', bnd[len(form):]]
    t0 = time.time()
    subprocess.run([lmp, '-in', os.path.join(HERE, 'in.rigid_inclusion'), '-var', 'Rdx', str(Rdx), '-var', 'flow',
                    flow, '-var', 'coupling', coupling, '-var', 'body', body] + opts + ['-log', 'log.lammps', '-screen', 'none'],
                   cwd=d, check=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
    r = check_inclusion.measure(d)
    # pure shear: the disk's own strain rate against the far field (0 for a rigid disk)
    key = r['rate_rel'] if flow == 'simple' else float('nan')
    return dict(case=case, flow=flow, coupling=coupling, bnd=bnd, body=body, Rdx=Rdx, key=key, L2v=r['L2v'],
                L2p=r['L2p'], amp=r['amp_rel'], tn=r['tn_rel'], tt=r['tt_rel'], wall=time.time() - t0)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', required=True)
    ap.add_argument('--Rdx', type=int, nargs='+', default=[5, 10, 20])
    ap.add_argument('--cases', nargs='+', default=DEFAULT)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(a.out), c, R) for R in sorted(a.Rdx, reverse=True)
            for c in a.cases]
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        rows = list(ex.map(run_one, jobs))
    rows.sort(key=lambda r: (a.cases.index(r['case']), r['Rdx']))
    with open(os.path.join(a.out, 'rigid.csv'), 'w') as fh:
        fh.write('flow,coupling,bnd,body,Rdx,omega_over_jeffery,L2_v,L2_p,amp_over_analytic,traction_n_over_analytic,'
                 'traction_t_over_analytic,wall_s\n')
        for r in rows:
            fh.write(f"{r['flow']},{r['coupling']},{r['bnd']},{r['body']},{r['Rdx']},{r['key']:.6g},{r['L2v']:.6g},"
                     f"{r['L2p']:.6g},{r['amp']:.6g},{r['tn']:.6g},{r['tt']:.6g},{r['wall']:.1f}\n")
    print(f"{'flow':7} {'coupling':8} {'bnd':9} {'body':6} {'R/dx':>4} {'omega/J':>8} {'L2 v':>7} {'L2 p':>7} "
          f"{'amp':>7} {'t_n':>7} {'t_t':>7} {'s':>6}")
    for r in rows:
        print(f"{r['flow']:7} {r['coupling']:8} {r['bnd']:9} {r['body']:6} {r['Rdx']:4d} {r['key']:8.4f} "
              f"{r['L2v']:7.4f} {r['L2p']:7.4f} {r['amp']:7.4f} {r['tn']:7.4f} {r['tt']:7.4f} {r['wall']:6.1f}")

if __name__ == '__main__':
    main()
