#!/usr/bin/env python3
"""The pure-shear block measured at the walls and inside the fluid, for both frames and several
resolutions (README "Interior check").

    interior_study.py --out DIR [--N 24 40 80] [--frames rows paper] [--mu 750] [--sdiff 150]
                      [--jobs 2] [--lmp build/lmp] [--tol 0.02]

Runs in.pure_shear (creep protocol, -var fields 10) for every frame and N, analyses each run with
analyse.py --fields, and writes DIR/interior.csv:
  frame, N, mu_rec (walls), mu_wall_int (wall stress over interior rate), mu_int (interior virial
  over interior rate), interior/wall-gap rate, interior/wall differential stress, wall time (s)
and DIR/fieldmap_N<largest common N>.png (fieldmap.py, one row per frame). With --tol the rows
frame must have all three viscosities within tol of mu at its largest N.
"""
import argparse
import concurrent.futures as cf
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def run_one(job):
    lmp, out, frame, N, mu, sdiff = job
    d = os.path.join(out, f'{frame}_N{N}')
    os.makedirs(d, exist_ok=True)
    cmd = [lmp, '-in', os.path.join(HERE, 'in.pure_shear'), '-var', 'mu', str(mu), '-var', 'sdiff',
           str(sdiff), '-var', 'N', str(N), '-var', 'frame', frame, '-var', 'fields', '10',
           '-log', 'log.lammps', '-screen', 'none']
    t0 = time.time()
    subprocess.run(cmd, cwd=d, check=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
    wall = time.time() - t0
    res = subprocess.run([sys.executable, os.path.join(HERE, 'analyse.py'), os.path.join(d, 'ps_history.dat'),
                          '--mu', str(mu), '--fields', '--tol', '1'], capture_output=True, text=True, check=True)
    line = [ln for ln in res.stdout.splitlines() if ln.startswith('csv_interior:')][0]
    vals = [float(v) for v in line.split(':', 1)[1].split(',')]
    return dict(frame=frame, N=N, mu_rec=vals[1], mu_wall_int=vals[2], mu_int=vals[3], rate_ratio=vals[4],
                sdiff_ratio=vals[5], wall=wall, dir=d)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', required=True)
    ap.add_argument('--N', type=int, nargs='+', default=[24, 40, 80])
    ap.add_argument('--frames', nargs='+', default=['rows', 'paper'])
    ap.add_argument('--mu', type=float, default=750.0)
    ap.add_argument('--sdiff', type=float, default=150.0)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--tol', type=float, default=None)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(a.out), fr, N, a.mu, a.sdiff)
            for N in sorted(a.N, reverse=True) for fr in a.frames]
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        rows = list(ex.map(run_one, jobs))
    rows.sort(key=lambda r: (a.frames.index(r['frame']), r['N']))
    with open(os.path.join(a.out, 'interior.csv'), 'w') as f:
        f.write('frame,N,mu_rec_walls,mu_wall_int,mu_int,rate_int_over_wall,sdiff_int_over_wall,wall_s\n')
        for r in rows:
            f.write(f"{r['frame']},{r['N']},{r['mu_rec']:.6g},{r['mu_wall_int']:.6g},{r['mu_int']:.6g},"
                    f"{r['rate_ratio']:.6g},{r['sdiff_ratio']:.6g},{r['wall']:.1f}\n")
    print(f"{'frame':6} {'N':>3} {'walls':>8} {'wall/int':>8} {'int':>8} {'rate i/w':>8} {'sdiff i/w':>9} {'s':>6}")
    for r in rows:
        print(f"{r['frame']:6} {r['N']:3d} {r['mu_rec'] / a.mu:8.4f} {r['mu_wall_int'] / a.mu:8.4f} "
              f"{r['mu_int'] / a.mu:8.4f} {r['rate_ratio']:8.4f} {r['sdiff_ratio']:9.4f} {r['wall']:6.1f}")
    Nmap = max(N for N in a.N if all(any(r['N'] == N and r['frame'] == fr for r in rows) for fr in a.frames))
    runs = [r['dir'] for fr in a.frames for r in rows if r['frame'] == fr and r['N'] == Nmap]
    subprocess.run([sys.executable, os.path.join(HERE, 'fieldmap.py'), os.path.join(a.out, f'fieldmap_N{Nmap}.png')]
                   + runs + ['--labels'] + [f'{fr} N {Nmap}' for fr in a.frames], check=True)
    if a.tol is not None:
        Nmax = max(r['N'] for r in rows if r['frame'] == 'rows')
        r = [r for r in rows if r['frame'] == 'rows' and r['N'] == Nmax][0]
        bad = [k for k in ('mu_rec', 'mu_wall_int', 'mu_int') if abs(r[k] / a.mu - 1) > a.tol]
        print(f"{'FAIL' if bad else 'PASS'}: rows frame at N {Nmax}: walls {r['mu_rec'] / a.mu:.4f}, "
              f"wall/interior {r['mu_wall_int'] / a.mu:.4f}, interior {r['mu_int'] / a.mu:.4f}, tolerance {a.tol}")
        sys.exit(1 if bad else 0)


if __name__ == '__main__':
    main()
