#!/usr/bin/env python3
"""Settling-disk benchmark over resolutions, boundary treatments and density diffusion.

    sweep.py --out DIR [--Rdx 4 8] [--cases adami:0 adami:0.1 paper:0 paper:0.1] [--jobs 2]
             [--lmp build/lmp] [--tvisc 1] [--re 0.005]

Each case is bnd:delta[:coupling[:body]]: the SPH-type boundary of the disk's particles
(adami|linear|paper; ignored for DEM-type coupling), the pair style's density_diffusion delta
(0 = the paper's continuity equation), the coupling (sph, default, or dem) and the body (bonds,
default: a bonded truss under fix nve, or rigid: fix rigid). Runs in.settling for every case
and R/dx, checks each with check_settling.py and writes DIR/settling.csv: bnd, delta, R/dx,
U/U_ref (U_ref the periodic-array terminal speed, the deck's header), steadiness, largest density error, fluid particles
inside the disk, diameters fallen, wall time.
"""
import argparse
import concurrent.futures as cf
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import check_settling  # noqa: E402


def run_one(job):
    lmp, out, case, Rdx, tvisc, re = job
    f = case.split(':')
    bnd, delta = f[0], f[1]
    coupling = f[2] if len(f) > 2 else 'sph'
    body = f[3] if len(f) > 3 else 'bonds'
    d = os.path.join(out, f'{coupling}_{bnd}_{body}_d{delta}_R{Rdx}')
    os.makedirs(d, exist_ok=True)
    t0 = time.time()
    subprocess.run([lmp, '-in', os.path.join(HERE, 'in.settling'), '-var', 'Rdx', str(Rdx), '-var', 'bnd', bnd,
                    '-var', 'ddiff', delta, '-var', 'coupling', coupling, '-var', 'body', body,
                    '-var', 'tvisc', str(tvisc), '-var', 'Re', str(re),
                    '-log', 'log.lammps', '-screen', 'none'], cwd=d, check=True,
                   env=dict(os.environ, OMP_NUM_THREADS='1'))
    r = check_settling.measure(d)
    r.update(case=case, bnd=bnd, delta=delta, coupling=coupling, body=body, Rdx=Rdx, wall=time.time() - t0)
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', required=True)
    ap.add_argument('--Rdx', type=int, nargs='+', default=[4, 8])
    ap.add_argument('--cases', nargs='+', default=['adami:0', 'adami:0.1', 'paper:0', 'paper:0.1', 'adami:0.1:sph:rigid',
                                                       'linear:0.1', 'adami:0.1:dem:rigid'])
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--tvisc', type=float, default=1.0, help='run length in diffusion times')
    ap.add_argument('--re', type=float, default=0.005, help='Reynolds number rho0 U0 R / mu')
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(a.out), c, R, a.tvisc, a.re)
            for R in sorted(a.Rdx, reverse=True)
            for c in a.cases]
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        rows = list(ex.map(run_one, jobs))
    rows.sort(key=lambda r: (a.cases.index(r['case']), r['Rdx']))
    with open(os.path.join(a.out, 'settling.csv'), 'w') as fh:
        fh.write('coupling,bnd,body,delta,Rdx,U_over_Uref,steady,max_density_error,fluid_inside,diameters_fallen,'
                 'wall_s\n')
        for r in rows:
            fh.write(f"{r['coupling']},{r['bnd']},{r['body']},{r['delta']},{r['Rdx']},{r['u']:.6g},{r['steady']:.6g},"
                     f"{r['rho']:.6g},{r['inside']},{r['fallen']:.3g},{r['wall']:.1f}\n")
    print(f"{'coupling':8} {'bnd':6} {'body':6} {'delta':>5} {'R/dx':>4} {'U/Uref':>7} {'steady':>7} {'rho err':>8} "
          f"{'inside':>6} {'fallen':>6} {'s':>6}")
    for r in rows:
        print(f"{r['coupling']:8} {r['bnd']:6} {r['body']:6} {r['delta']:>5} {r['Rdx']:4d} {r['u']:7.4f} "
              f"{r['steady']:7.4f} {r['rho']:8.4f} {r['inside']:6d} {r['fallen']:6.1f} {r['wall']:6.1f}")

if __name__ == '__main__':
    main()
