#!/usr/bin/python3
"""Accuracy against cost (issue 7): SPHDEM's SPH styles against LAMMPS's SPH and RHEO packages.

    /usr/bin/python3 examples/benchmarks/accuracy/run_bench.py [--lmp build/lmp] [--out DIR]
                     [--quick] [--repeats 3] [--check] [--only CODE[/OPTION]] [--problems ...]

Three problems with analytic solutions (MODEL.md sec. 5), Morris' case (L = 1 mm, nu = 1e-6
m^2/s, rho0 = 1000 kg/m^3, c0 by Morris' rule, dt = 0.1 dx^2/nu):
  poiseuille  plane Poiseuille from rest, F = 2e-4 m/s^2, to t = 0.1 s
  couette     plane Couette from rest, lid at V0 = 2.5e-5 m/s, to t = 0.1 s
  tg          2D Taylor-Green vortex, Re = 0.01 (README), to t = 4 ms (kinetic energy 0.53)
at N = 10, 20, 40, 80 particles across the channel (tg: 16, 32, 64, 128 per period), with
  ours   pair sph/quintic/viscous + fix sph/predcorr: the decks examples/poiseuille/in.poiseuille,
         examples/couette/in.couette, examples/taylor_green/in.taylor_green, run with -var;
         options full|morris viscosity x paper|adami boundaries (tg: full, morris)
  sph    pair sph/taitwater/morris + fix sph (walls fix sph/stationary): in.peer_sph
  rheo   pair rheo + fix rheo, quintic kernel, settings of LAMMPS's examples/rheo: in.peer_rheo
         (option 'quintic': solid walls; 'quintic-iface': fix rheo interface/reconstruct)
         The peers also run at a larger time step (-dt2, -dt4: the largest measured stable).
Every run writes its final state with write_dump; the error is the relative L2 norm of the
velocity of the fluid particles against the analytic field at the particles' positions and the
run's final time t = steps * dt:

    err = sqrt( sum_i |v_i - v_exact(x_i, t)|^2 / sum_i |v_exact(x_i, t)|^2 )

Per run the CSV has the median of --repeats runs (1 MPI rank, OMP_NUM_THREADS=1, nice 10) of
LAMMPS's Loop time, particle-steps/s, pair interactions/s = neighbours (LAMMPS's 'Neighs:' line,
the half list with skin) x passes x steps / loop time, max RSS (/usr/bin/time -v) and
LAMMPS's per-rank memory. The passes over the neighbour list per step are read off each code's
source (README.md). Writes DIR/accuracy.csv, DIR/accuracy.png
and DIR/time_to_error.txt (each peer run against the time our best option needs for its error).

--quick: the two smallest resolutions, 1 repeat (no timing claims). --check: assert that every
code/option/problem's error decreases from each resolution to the next finer one and stays below
the bounds of BOUNDS (exit status 1 otherwise); this is ctest bench.accuracy.quick.
"""
import argparse
import csv
import math
import os
import re
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, '..', '..', '..'))
EX = os.path.join(REPO, 'examples')

# physical parameters (identical in every deck)
L, NU = 1.0e-3, 1.0e-6
F, V0 = 2.0e-4, 2.5e-5
RE_TG = 0.01
U_TG, K_TG = RE_TG * NU / L, 2 * math.pi / L

PROBLEMS = {
    'poiseuille': dict(tend=0.1, Ns=[10, 20, 40, 80]),
    'couette': dict(tend=0.1, Ns=[10, 20, 40, 80]),
    'tg': dict(tend=4.0e-3, Ns=[16, 32, 64, 128]),
}

# (code, option, problems, passes over the half neighbour list per step (a pass over a full list
# counts 2; README.md derives each count from the source), dtfac). dtfac multiplies the time-step
# rule of our decks, 0.1 dx^2/nu; the peers' decks cap it by their own examples' CFL rule, and
# the -dtK options run a peer at the largest multiple that measured stable (README.md)
CONFIGS = [
    ('ours', 'full/paper', ['poiseuille', 'couette'], 2, 1),     # strain-rate pass + force pass
    ('ours', 'full/adami', ['poiseuille', 'couette'], 3, 1),     # + Adami boundary pass
    ('ours', 'morris/paper', ['poiseuille', 'couette'], 1, 1),   # force pass
    ('ours', 'morris/adami', ['poiseuille', 'couette'], 2, 1),   # + Adami boundary pass
    # at 2.3 x the rule: 0.88 of the derived viscous limit with the Adami walls (issue 21)
    ('ours', 'morris-dt2.3/adami', ['poiseuille', 'couette'], 2, 2.3),
    # the same with pair_style gradient_correction mean (README.md: the kernel's lattice-sum
    # error, the floor of the series above); the 6th field adds resolutions to a full run
    ('ours', 'morris-dt2.3-gc/adami', ['poiseuille', 'couette'], 2, 2.3, [144, 160]),
    ('ours', 'full', ['tg'], 2, 1),
    ('ours', 'morris', ['tg'], 1, 1),
    # at 2.3 x the rule, 0.23 dx^2/nu: 0.88 of the derived viscous limit (fix sph/predcorr
    # limits derived; issue 21), which the deck then checks
    ('ours', 'full-dt2.3', ['tg'], 2, 2.3, [256]),
    ('ours', 'full-dt2.3-gc', ['tg'], 2, 2.3, [256]),
    ('ours', 'morris-dt2.3', ['tg'], 1, 2.3),
    ('sph', 'taitwater/morris', ['poiseuille', 'couette', 'tg'], 1, 1),   # one pair loop
    ('sph', 'taitwater/morris-dt2', ['poiseuille', 'couette', 'tg'], 1, 2),
    # compute rheo/grad in initial_integrate and in pre_force (2), compute rheo/kernel
    # coordination on a full list (1 full = 2 half), compute rheo/vshift (1), pair rheo (1)
    ('rheo', 'quintic', ['poiseuille', 'couette', 'tg'], 6, 1),
    ('rheo', 'quintic-dt4', ['poiseuille', 'couette', 'tg'], 6, 4),
    # + compute rheo/interface in initial_integrate and in pre_force; not on Couette: its
    # reconstruction ignores the wall's own velocity (README.md)
    ('rheo', 'quintic-iface', ['poiseuille'], 8, 1),
    ('rheo', 'quintic-iface-dt4', ['poiseuille'], 8, 4),
]

# --check bounds on the relative L2 error at the two --quick resolutions (walled N = 10, 20; tg
# N = 16, 32), by wall treatment. Measured on the development machine (deterministic on one rank;
# other machines differ by round-off only), per class: the range over its codes and options:
#   plain walls (ours */paper, sph, rheo solids)   poiseuille 0.169-0.188, 0.090-0.099
#                                                  couette    0.119-0.138, 0.062-0.068
#   extrapolated walls (ours */adami, rheo iface)  poiseuille 0.0160-0.0201, 0.0042-0.0059
#                                                  couette    0.0066, 0.0016 (ours only)
#   periodic (tg, every code)                      0.0062-0.0166, 0.0014-0.0029
# The bound at the coarse resolution is about 1.3-1.5 x the largest measured error; the one at
# the finer resolution is what the scheme's known order allows from that coarse bound, with the
# same slack: first order for walls that are plain particles (the no-slip wall sits half a
# spacing off, MODEL.md / doc: 14.6% -> 7.2% at N = 20 -> 40), so the error may at most halve
# (x 1/2 x 1.1); second order for extrapolated walls and the periodic vortex (x 1/4 x 1.2).
# None was widened to pass: each is above the measured value with the margin stated.
BOUNDS = {
    ('plain', 'poiseuille'): (0.25, 0.14),
    ('plain', 'couette'): (0.19, 0.105),
    ('extrap', 'poiseuille'): (0.027, 0.0081),
    ('extrap', 'couette'): (0.0095, 0.0029),
    ('periodic', 'tg'): (0.024, 0.0072),
}


def wall_class(code, option, problem):
    if problem == 'tg':
        return 'periodic'
    return 'extrap' if ('adami' in option or 'iface' in option) else 'plain'


def poiseuille_exact(y, t, nterms=200):
    v = F / (2.0 * NU) * y * (L - y)
    for n in range(nterms):
        k = 2 * n + 1
        v -= 4.0 * F * L**2 / (NU * math.pi**3 * k**3) * np.sin(k * math.pi * y / L) * \
            math.exp(-k**2 * math.pi**2 * NU * t / L**2)
    return v


def couette_exact(y, t, nterms=400):
    v = V0 * y / L
    for n in range(1, nterms + 1):
        v += 2.0 * V0 * (-1) ** n / (n * math.pi) * np.sin(n * math.pi * y / L) * \
            math.exp(-n**2 * math.pi**2 * NU * t / L**2)
    return v


def read_dump(path):
    """Last frame of a LAMMPS text dump: (timestep, {column: array})."""
    with open(path) as fh:
        lines = fh.read().splitlines()
    i = max(k for k, s in enumerate(lines) if s.startswith('ITEM: TIMESTEP'))
    step = int(lines[i + 1])
    n = int(lines[i + 3])
    j = next(k for k in range(i, len(lines)) if lines[k].startswith('ITEM: ATOMS'))
    cols = lines[j].split()[2:]
    data = np.array([[float(w) for w in s.split()] for s in lines[j + 1:j + 1 + n]], ndmin=2)
    return step, {c: data[:, m] for m, c in enumerate(cols)}


def velocity_error(problem, cols, t):
    x, y, vx, vy = cols['x'], cols['y'], cols['vx'], cols['vy']
    if problem == 'tg':
        fluid = np.ones_like(x, dtype=bool)
        amp = U_TG * math.exp(-2 * NU * K_TG**2 * t)
        ex = amp * np.sin(K_TG * x) * np.cos(K_TG * y)
        ey = -amp * np.cos(K_TG * x) * np.sin(K_TG * y)
    else:
        # fluid: type 1 where the dump has types (peers), else 0 < y < L (our decks: the walls
        # are the particles outside the channel and do not move across it)
        fluid = cols['type'] == 1 if 'type' in cols else (y > 0) & (y < L)
        ex = (poiseuille_exact if problem == 'poiseuille' else couette_exact)(y, t)
        ey = np.zeros_like(y)
    d2 = (vx - ex) ** 2 + (vy - ey) ** 2
    n2 = ex**2 + ey**2
    return math.sqrt(d2[fluid].sum() / n2[fluid].sum())


LOOP = re.compile(r'^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms', re.M)
# the half list's count: LAMMPS's 'Total # of neighbors' is the larger of the half and the full
# list (RHEO also builds a full list, twice as long), its 'Neighs:' line is the half list
NEIGH = re.compile(r'^Neighs:\s+(\S+) ave', re.M)
MEM = re.compile(r'^Per MPI rank memory allocation \(min/avg/max\) = \S+ \| \S+ \| (\S+) Mbytes', re.M)
RSS = re.compile(r'Maximum resident set size \(kbytes\): (\d+)')


def deck_and_vars(code, option, problem, N, tend, dtfac):
    """The deck and -var arguments of one run; dt in s (physical)."""
    dx = L / N
    dt = 0.1 * dx * dx / NU
    if code == 'ours':
        deck = {'poiseuille': 'poiseuille/in.poiseuille', 'couette': 'couette/in.couette',
                'tg': 'taylor_green/in.taylor_green'}[problem]
        visc, _, bnd = option.partition('/')
        tags = visc.split('-')
        visc = tags[0]
        v = ['N', str(N), 'visc', visc, 'tend', repr(tend)]
        if 'gc' in tags:
            v += ['gc', 'mean']
        if dtfac != 1:
            v += ['dtfac', repr(dtfac)]
            dt *= dtfac
        if bnd:
            v += ['bnd', bnd]
        if problem == 'tg':
            v += ['Re', repr(RE_TG)]
        return os.path.join(EX, deck), v, dt
    v = ['problem', problem, 'N', str(N), 'tend', repr(tend), 'Re', repr(RE_TG), 'dtfac', repr(dtfac)]
    if code == 'sph':
        return os.path.join(HERE, 'in.peer_sph'), v, dt
    return os.path.join(HERE, 'in.peer_rheo'), v + ['iface', '1' if 'iface' in option else '0'], dt


def run_one(lmp, code, option, problem, N, dtfac, rep, outdir, timeout, reuse=False):
    tend = PROBLEMS[problem]['tend']
    deck, vars_, dt = deck_and_vars(code, option, problem, N, tend, dtfac)
    tag = f'{code}_{option.replace("/", "-")}_{problem}_N{N}_r{rep}'
    wd = os.path.join(outdir, 'runs', tag)
    os.makedirs(wd, exist_ok=True)
    have = [os.path.exists(os.path.join(wd, f)) for f in ('final.dump', 'log.lammps', 'time.txt')]
    if reuse and all(have) and 'Loop time' in open(os.path.join(wd, 'log.lammps')).read():
        return parse_run(code, problem, N, dt, wd, 0.0)
    for f in ('final.dump', 'log.lammps', 'time.txt'):
        if os.path.exists(os.path.join(wd, f)):
            os.remove(os.path.join(wd, f))
    cmd = ['nice', '-n', '10', '/usr/bin/time', '-v', '-o', 'time.txt', lmp, '-in', deck,
           '-log', 'log.lammps', '-screen', 'none']
    for k in range(0, len(vars_), 2):
        cmd += ['-var', vars_[k], vars_[k + 1]]
    # no reset_atoms sort (rank-independent IDs are not needed on one rank, and in 2D SI it
    # allocates 1/binsize bins in z: the decks' comment)
    cmd += ['-var', 'sortids', 'no']
    env = dict(os.environ, OMP_NUM_THREADS='1')
    t0 = time.time()
    p = subprocess.run(cmd, cwd=wd, env=env, timeout=timeout, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    wall = time.time() - t0
    log = open(os.path.join(wd, 'log.lammps')).read() if os.path.exists(os.path.join(wd, 'log.lammps')) else ''
    if p.returncode != 0 or not os.path.exists(os.path.join(wd, 'final.dump')):
        tail = '\n'.join((log or p.stdout).splitlines()[-15:])
        raise RuntimeError(f'{tag}: LAMMPS failed (rc {p.returncode}) in {wd}\n{tail}')
    return parse_run(code, problem, N, dt, wd, wall)


def parse_run(code, problem, N, dt, wd, wall):
    log = open(os.path.join(wd, 'log.lammps')).read()
    m = LOOP.findall(log)[-1]
    loop_s, steps, natoms = float(m[0]), int(m[2]), int(m[3])
    neigh = int(float(NEIGH.findall(log)[-1]))
    mem = float(MEM.findall(log)[-1])
    rss = int(RSS.search(open(os.path.join(wd, 'time.txt')).read()).group(1))
    m = re.findall(r'dt_si ([0-9.eE+-]+)', log)
    if m:                       # the peers print the time step they ran with (CFL cap), in s
        dt = float(m[-1])
    step, cols = read_dump(os.path.join(wd, 'final.dump'))
    if code == 'rheo':          # reduced units: x in dx, v in nu/dx
        dx = L / N
        for c in ('x', 'y'):
            cols[c] = cols[c] * dx
        for c in ('vx', 'vy'):
            cols[c] = cols[c] * NU / dx
    t = step * dt
    err = velocity_error(problem, cols, t)
    return dict(loop_s=loop_s, steps=steps, particles=natoms, neighbours=neigh, mem=mem,
                rss=rss, error=err, dt=dt, t=t, wall=wall)


FIELDS = ['code', 'option', 'problem', 'N', 'particles', 'steps', 'dt', 'error', 'loop_s',
          'particle_steps_per_s', 'neighbours', 'passes', 'pair_interactions_per_s', 'maxrss_kb',
          'lammps_mem_mb', 't_end', 'repeats']


def plot(rows, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    probs = [p for p in PROBLEMS if any(r['problem'] == p for r in rows)]
    fig, axes = plt.subplots(1, len(probs), figsize=(4.6 * len(probs), 4.2), squeeze=False)
    style = {'ours': '-', 'sph': '--', 'rheo': ':'}
    marker = {'full/paper': 'o', 'full/adami': 's', 'morris/paper': 'v', 'morris/adami': 'D',
              'full': 's', 'morris': 'D', 'taitwater/morris': '^', 'taitwater/morris-dt2': '<',
              'quintic': 'x', 'quintic-dt4': '*', 'quintic-iface': '+', 'quintic-iface-dt4': 'P'}
    for ax, prob in zip(axes[0], probs):
        pts = []
        for code, opt, plist, *_ in CONFIGS:
            rr = sorted((r for r in rows if r['problem'] == prob and r['code'] == code and r['option'] == opt),
                        key=lambda r: r['N'])
            if not rr:
                continue
            tx = [r['loop_s'] for r in rr]
            ey = [r['error'] for r in rr]
            pts += list(zip(tx, ey))
            ax.loglog(tx, ey, style[code], marker=marker.get(opt, 'o'), ms=5, label=f'{code} {opt}')
            for r in rr:
                ax.annotate(str(r['N']), (r['loop_s'], r['error']), fontsize=6,
                            xytext=(2, 2), textcoords='offset points')
        # Pareto front: the points that no other point beats in both time and error
        pts.sort()
        front, best = [], float('inf')
        for tx, ey in pts:
            if ey < best:
                front.append((tx, ey))
                best = ey
        if front:
            fx, fy = zip(*front)
            ax.step(fx, fy, where='post', color='0.6', lw=3, alpha=0.4, zorder=0, label='Pareto front')
        ax.set_title({'poiseuille': 'Poiseuille from rest, t = 0.1 s', 'couette': 'Couette from rest, t = 0.1 s',
                      'tg': 'Taylor-Green, t = 4 ms'}[prob], fontsize=10)
        ax.set_xlabel('loop time (s), 1 core')
        ax.set_ylabel('relative L2 velocity error')
        ax.grid(True, which='both', alpha=0.3)
        ax.legend(fontsize=6.5)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def time_at_error(curve, e):
    """Loop time at which one of our option curves [(N, t, err)] reaches error e, interpolated
    log-log between its neighbouring resolutions (a power law, as the convergence is); the
    coarsest run's time if that run is already as accurate; None if no run of it is."""
    curve = sorted(curve)
    if curve[0][2] <= e:
        return curve[0][1]
    for (_, t1, e1), (_, t2, e2) in zip(curve, curve[1:]):
        if e2 <= e < e1:
            f = math.log(e1 / e) / math.log(e1 / e2)
            return t1 * (t2 / t1) ** f
    return None


def time_to_error(rows):
    """For every peer run: its error and loop time against the least loop time at which any of
    our options reaches that error (time_at_error): the 'same error in less wall time'
    comparison of issue 7. Returns text lines."""
    out = []
    for prob in PROBLEMS:
        rp = [r for r in rows if r['problem'] == prob]
        curves = {}
        for r in rp:
            if r['code'] == 'ours':
                curves.setdefault(r['option'], []).append((r['N'], r['loop_s'], r['error']))
        if not curves:
            continue
        out.append(f'{prob}: peer run | time at which our best option reaches the same error '
                   f'(log-log interpolation between resolutions) | peer time / ours')
        for r in sorted((r for r in rp if r['code'] != 'ours'), key=lambda r: (r['code'], r['option'], r['N'])):
            best = None
            for opt, c in curves.items():
                t = time_at_error(c, r['error'])
                if t is not None and (best is None or t < best[1]):
                    best = (opt, t)
            head = f'  {r["code"]:4s} {r["option"]:20s} N {r["N"]:4d} err {r["error"]:.3e} {r["loop_s"]:8.3f} s'
            if best:
                out.append(f'{head} | ours {best[0]:12s} {best[1]:8.3f} s | {r["loop_s"] / max(best[1], 1e-9):7.2f}')
            else:
                out.append(f'{head} | no option of ours reaches this error')
    return out

def check(rows):
    bad = []
    groups = {}
    for r in rows:
        groups.setdefault((r['code'], r['option'], r['problem']), []).append(r)
    for key, rr in sorted(groups.items()):
        rr.sort(key=lambda r: r['N'])
        for a, b in zip(rr, rr[1:]):
            if not b['error'] < a['error']:
                bad.append(f'{key}: error does not decrease from N {a["N"]} ({a["error"]:.4g}) '
                           f'to N {b["N"]} ({b["error"]:.4g})')
        bounds = BOUNDS.get((wall_class(*key), key[2]), ())
        for k, r in enumerate(rr):
            bnd = bounds[k] if k < len(bounds) else None
            if bnd is not None and not r['error'] < bnd:
                bad.append(f'{key} N {r["N"]}: error {r["error"]:.4g} above its bound {bnd}')
            print(f'check {key[0]:5s} {key[1]:17s} {key[2]:10s} N {r["N"]:4d}  error {r["error"]:.4e}'
                  f'  bound {bnd if bnd is not None else "-"}')
    return bad


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--lmp', default=os.path.join(REPO, 'build', 'lmp'))
    ap.add_argument('--out', default=os.path.join(os.getcwd(), 'bench_accuracy'))
    ap.add_argument('--quick', action='store_true', help='two smallest resolutions, 1 repeat')
    ap.add_argument('--repeats', type=int, default=None, help='timed runs per point (3; --quick 1)')
    ap.add_argument('--check', action='store_true', help='assert convergence and the error bounds')
    ap.add_argument('--only', default=None, help='comma list of CODE or CODE/OPTION to run')
    ap.add_argument('--problems', default=','.join(PROBLEMS))
    ap.add_argument('--resolutions', type=int, default=None, help='use the first K resolutions')
    ap.add_argument('--timeout', type=float, default=900, help='per LAMMPS run, s')
    ap.add_argument('--reuse', action='store_true',
                    help='re-read the runs already in DIR/runs (no LAMMPS run where one finished)')
    a = ap.parse_args()
    lmp = os.path.abspath(a.lmp)
    if not os.access(lmp, os.X_OK):
        sys.exit(f'no LAMMPS binary at {lmp} (build first: cmake/bootstrap.sh build)')
    reps = a.repeats or (1 if a.quick else 3)
    nres = a.resolutions or (2 if a.quick else None)
    probs = a.problems.split(',')
    only = a.only.split(',') if a.only else None
    os.makedirs(a.out, exist_ok=True)

    rows = []
    for code, opt, plist, passes, dtfac, *extra in CONFIGS:
        if only and code not in only and f'{code}/{opt}' not in only:
            continue
        for prob in plist:
            if prob not in probs:
                continue
            Ns = PROBLEMS[prob]['Ns'] + (extra[0] if extra and nres is None else [])
            for N in Ns[:nres]:
                res = [run_one(lmp, code, opt, prob, N, dtfac, k, a.out, a.timeout, a.reuse)
                       for k in range(reps)]
                med = lambda q: statistics.median(r[q] for r in res)
                r0 = res[0]
                loop_s = med('loop_s')
                row = dict(code=code, option=opt, problem=prob, N=N, particles=r0['particles'],
                           steps=r0['steps'], dt=r0['dt'], error=r0['error'], loop_s=loop_s,
                           particle_steps_per_s=r0['particles'] * r0['steps'] / loop_s,
                           neighbours=r0['neighbours'], passes=passes,
                           pair_interactions_per_s=r0['neighbours'] * passes * r0['steps'] / loop_s,
                           maxrss_kb=int(med('rss')), lammps_mem_mb=med('mem'), t_end=r0['t'],
                           repeats=reps)
                rows.append(row)
                print(f'{code:5s} {opt:17s} {prob:10s} N {N:4d}  atoms {row["particles"]:6d} steps '
                      f'{row["steps"]:6d}  error {row["error"]:.4e}  loop {loop_s:.3f} s  '
                      f'{row["particle_steps_per_s"]:.3g} p-steps/s  '
                      f'{row["pair_interactions_per_s"]:.3g} pairs/s  rss {row["maxrss_kb"]} kB',
                      flush=True)
    csv_path = os.path.join(a.out, 'accuracy.csv')
    with open(csv_path, 'w', newline='') as fh:
        w = csv.DictWriter(fh, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f'{v:.6g}' if isinstance(v, float) else v) for k, v in r.items()})
    plot(rows, os.path.join(a.out, 'accuracy.png'))
    tte = time_to_error(rows)
    with open(os.path.join(a.out, 'time_to_error.txt'), 'w') as fh:
        fh.write('\n'.join(tte) + '\n')
    print('\n'.join(tte))
    print(f'wrote {csv_path}, {os.path.join(a.out, "accuracy.png")} and time_to_error.txt'
          + (' (--quick: timings are not claims)' if a.quick else ''))
    if a.check:
        bad = check(rows)
        if bad:
            print('FAILED:\n  ' + '\n  '.join(bad))
            return 1
        print('check passed: every error decreases with resolution and is within its bound')
    return 0


if __name__ == '__main__':
    sys.exit(main())
