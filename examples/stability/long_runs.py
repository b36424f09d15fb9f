#!/usr/bin/env python3
"""Long runs at the predicted time-step limit: conservation and energy budgets.

    long_runs.py [--quick] [--jobs 2] [--lmp build/lmp] [--out DIR] [--results DIR] [--check]

One run per scenario, each at dt = the predicted limit (fdt 1, see sweep.py; sph_tg_half at 0.5)
for 1e5 steps (--quick: 6e4 for the Taylor-Green runs, 2.8e4 for the coupled one, 2e4 for the
others; the coupled run at its damped plate-bond limit, 1.80e-6 s, needs 0.05 s for its y-momentum
transient to settle below py_rel_end) with fix
stability/guard (N 100) active, from the probe decks of this folder:

  sph_tg        in.sph_tg: periodic Taylor-Green, N 16, mu 1e-3, c0 30 (CFL-limited)
  sph_tg_half   the same at half the limit
  sph_channel   in.sph_channel: Poiseuille from rest between Adami walls, N 20, c0 1
  dem_lattice   in.dem_lattice: free bonded lattice, undamped (zeta 0), random start
  coupled       in.coupled_column: fluid column on a bonded plate on a wall, gravity

Measured (long_runs.csv, one row per quantity; long_runs.png):
  every run   total mass and atom count (relative change), non-finite values in its thermo output and
              history (none allowed); the run finishes without a guard error, except the runs of
              CAUGHT, which must be stopped by the guard on the quantity named there while every
              output is still finite (caught, not blown up)
  sph_tg      total momentum / (M U) (periodic: round-off), mean density drift, the KE decay
              rate against 4 nu k^2, KE/KE_exact at the end, the largest step-to-step KE growth,
              and the energy budget KE + E_el + W_visc - (KE + E_el)(0), relative to KE(0), with
              E_el the Tait elastic energy sum m c0^2/7 (x^6/6 + 1/x - 7/6), x = rho/rho0, and
              W_visc = int 4 nu k^2 KE dt the viscous dissipation of the Taylor-Green mode
  sph_channel   x-momentum against the start-up series M F L^2/(12 nu) [1 - sum 96/((2n+1)^4 pi^4)
              exp(-(2n+1)^2 pi^2 nu t/L^2)] (bounded by its steady value), y-momentum, mean density
  dem_lattice   total energy KE + PE: drift (mean of the last tenth less the first tenth) and largest
              excursion, relative to E(0); momentum / (M V); broken bonds
  coupled       x-momentum (bounded: the plate, velocity Verlet, takes the fluid's impulse half a step
              later; P_x - dt/2 (F_x,plate(0) - F_x,plate) is conserved to round-off) and
              y-momentum (bounded) in units of M sqrt(g H), mean fluid density drift, wall load
              against the weight (mean of the second half), kinetic energy against M g H
--check asserts the bounds in BOUNDS, with the known failures in KNOWN (reported, and an error
when they no longer fail). ctest stability.long_quick runs --quick --check.
"""
import argparse
import concurrent.futures as cf
import csv
import math
import os
import re
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))

# name: deck, variables, fdt, steps (full, quick)
RUNS = {
    'sph_tg': ('in.sph_tg', {'N': 16, 'mu': 1e-3, 'c0': 30.0, 'U': 1e-3, 'watch': 'no'}, 1.0, (100000, 60000)),
    'sph_tg_half': ('in.sph_tg', {'N': 16, 'mu': 1e-3, 'c0': 30.0, 'U': 1e-3, 'watch': 'no'}, 0.5,
                    (100000, 60000)),
    'sph_channel': ('in.sph_channel', {'N': 20, 'mu': 1e-3, 'c0': 1.0, 'F': 2e-4}, 1.0, (100000, 20000)),
    'dem_lattice': ('in.dem_lattice', {'zeta': 0.0, 'V': 1e-3}, 1.0, (100000, 20000)),
    'coupled': ('in.coupled_column', {'N': 20, 'mu': 1e-3, 'cfac': 20}, 1.0, (100000, 28000)),
}

# (run, quantity): largest allowed value of |quantity| (quantities not listed: reported only)
BOUNDS = {
    ('*', 'mass_rel_change'): 1e-14,
    ('*', 'natoms_change'): 0,
    ('*', 'nonfinite_values'): 0,
    ('sph_tg', 'momentum_rel'): 1e-10,
    ('sph_tg', 'rhomean_change_max'): 1e-5,
    ('sph_tg', 'decay_rate_err'): 0.05,
    ('sph_tg', 'ke_growth_max'): 0.0,
    ('sph_tg', 'budget_residual_max'): 0.05,
    ('sph_tg_half', 'momentum_rel'): 1e-10,
    ('sph_tg_half', 'rhomean_change_max'): 1e-5,
    ('sph_tg_half', 'decay_rate_err'): 0.05,
    ('sph_tg_half', 'ke_growth_max'): 0.0,
    ('sph_tg_half', 'budget_residual_max'): 0.05,
    ('sph_channel', 'px_err_max'): 0.05,
    ('sph_channel', 'px_over_steady_max'): 1.02,
    ('sph_channel', 'py_rel_max'): 1e-6,
    ('sph_channel', 'rhomean_change_max'): 1e-4,
    ('dem_lattice', 'energy_drift'): 2e-3,
    ('dem_lattice', 'energy_excursion_max'): 0.05,
    ('dem_lattice', 'momentum_rel'): 1e-10,
    ('dem_lattice', 'broken_bonds'): 0,
    ('coupled', 'px_corrected_rel_max'): 1e-9,
    ('coupled', 'px_rel_max'): 1e-3,
    ('coupled', 'py_rel_max'): 0.1,
    ('coupled', 'py_rel_end'): 1e-3,
    ('coupled', 'rhomean_drift_2nd_half'): 1e-3,
    ('coupled', 'wall_load_err'): 0.01,
    ('coupled', 'ke_over_mgh_max'): 0.01,
}

# Known failures (README.md "Findings"): (run, quantity, reason). --check reports them as KNOWN,
# and fails when one of them no longer fails (then README.md, the doc page and KNOWN need updating).
KNOWN = [
    ('sph_tg', q, 'at the CFL limit the single-evaluation predictor-corrector amplifies undamped '
     'modes by about (omega dt)^4/4 per step; with little viscous damping per step (c0 h/nu = 1900) '
     'a mode grows from round-off after ~4.5e4 steps (it would saturate below the guard\'s density '
     'bound; the speed bound 2 U stops it, see CAUGHT)')
    for q in ('decay_rate_err', 'ke_growth_max', 'budget_residual_max')
]

# Runs that fix stability/guard is expected to stop (README.md "Findings"): run -> (quantity named
# in the guard's error, reason). --check reports the stop as CAUGHT, and fails when the run stops on
# anything else or finishes (then README.md, the doc page and CAUGHT need updating).
CAUGHT = {
    'sph_tg': ('speed |v|', 'the growing mode of the CFL-limited Taylor-Green run is stopped by the '
               'speed bound of fix stability/guard (2 U: the vortex only decays) at ~4.78e4 steps (its '
               'local check on every step; 48500 with only the full check every 100 steps), while its '
               'density error is still far below the density bound'),
}
GUARD_ERR = re.compile(r'ERROR(?: on proc \d+)?: Fix stability/guard: atom (\d+) \(type (\d+)\) at step (\d+): '
                       r'(.+?) = (\S+)(?: > bound (\S+))? \(x = ')


def run_one(job):
    lmp, out, name, nstep, hist, nice = job
    deck, v, fdt = RUNS[name][:3]
    v = dict(v, fdt=fdt, nstep=nstep, hist=hist, guardN=100, nthermo=10)
    d = os.path.join(out, 'long', name)
    os.makedirs(d, exist_ok=True)
    for f in ('history.dat', 'watch.dat', 'log.lammps'):
        if os.path.exists(os.path.join(d, f)):
            os.remove(os.path.join(d, f))
    cmd = [lmp, '-in', os.path.join(HERE, deck), '-screen', 'none', '-log', 'log.lammps', '-nocite']
    for k, val in v.items():
        cmd += ['-var', k, '%.10g' % val if isinstance(val, float) else str(val)]
    pre = (lambda: os.nice(nice)) if nice else None
    t0 = time.time()
    p = subprocess.run(cmd, cwd=d, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                       env=dict(os.environ, OMP_NUM_THREADS='1'), preexec_fn=pre)
    return name, d, p.returncode, time.time() - t0, v


def loadhist(d):
    return np.loadtxt(os.path.join(d, 'history.dat'), comments='#', ndmin=2)


def analyse(name, d, rc, wall, v):
    log = open(os.path.join(d, 'log.lammps'), errors='replace').read()
    res = {'finished': int(rc == 0 and 'Total wall time' in log and 'ERROR' not in log), 'wall_s': round(wall, 1)}
    g = GUARD_ERR.search(log)
    if g:
        res['guard_step'] = int(g.group(3))
        res['guard_quantity'] = g.group(4)
        res['guard_value'] = float(g.group(5))
        if g.group(6):
            res['guard_bound'] = float(g.group(6))
    # caught, not blown up: every thermo value and every history row up to the stop is finite
    nonfinite = 0
    for l in log.splitlines():
        t = l.split()
        if t and t[0].isdigit() and len(t) > 1:
            try:
                vals = [float(x) for x in t]
            except ValueError:
                continue
            nonfinite += sum(not math.isfinite(x) for x in vals)
    dtline = [l for l in log.splitlines() if l.startswith('STAB timestep')]
    res['dt'] = float(dtline[-1].split()[2]) if dtline else float('nan')
    if not os.path.exists(os.path.join(d, 'history.dat')):
        return res, None
    h = loadhist(d)
    res['nonfinite_values'] = nonfinite + int(np.sum(~np.isfinite(h)))
    t = h[:, 0]
    res['steps'] = int(round(t[-1] / res['dt'])) if res['dt'] > 0 else 0
    res['t_end'] = t[-1]
    mass, nat = h[:, -2], h[:, -1]
    res['mass_rel_change'] = float(np.max(np.abs(mass - mass[0])) / mass[0])
    res['natoms_change'] = int(np.max(np.abs(nat - nat[0])))
    M = mass[0]
    half = t >= 0.5 * t[-1]

    def rho_metrics(rm, ref):
        res['rhomean_change_max'] = float(np.max(np.abs(rm - rm[0])) / ref)
        res['rhomean_drift_2nd_half'] = float((rm[-1] - rm[half][0]) / ref)

    if name.startswith('sph_tg'):
        ke, eel, px, py, rm = h[:, 1], h[:, 2], h[:, 3], h[:, 4], h[:, 5]
        nu = v['mu'] / 1000.0
        k = 2 * math.pi / 1e-3
        rate = 4 * nu * k * k
        res['momentum_rel'] = float(np.max(np.hypot(px, py)) / (M * v['U']))
        rho_metrics(rm, 1000.0)
        fit = np.polyfit(t[1:], np.log(ke[1:]), 1)
        res['decay_rate_fit'] = -fit[0]
        res['decay_rate_exact'] = rate
        res['decay_rate_err'] = -fit[0] / rate - 1
        res['ke_end_over_exact'] = ke[-1] / (ke[0] * math.exp(-rate * t[-1]))
        res['ke_growth_max'] = max(0.0, float(np.max(ke[1:] / ke[:-1]) - 1))
        w = np.concatenate([[0.0], np.cumsum(0.5 * (ke[1:] + ke[:-1]) * np.diff(t))]) * rate
        bud = (ke + eel + w - ke[0] - eel[0]) / ke[0]
        res['budget_residual_max'] = float(np.max(np.abs(bud)))
        res['budget_residual_end'] = float(bud[-1])
        res['budget_residual_kinetic_max'] = float(np.max(np.abs(ke + w - ke[0])) / ke[0])
        res['eel_over_ke0_max'] = float(np.max(np.abs(eel)) / ke[0])
    elif name == 'sph_channel':
        ke, px, py, rm = h[:, 1], h[:, 2], h[:, 3], h[:, 4]
        L, F, nu = 1e-3, v['F'], v['mu'] / 1000.0
        # mass of the fluid: rho0 dx^2 per particle, N x nx particles
        Mf = 1000.0 * (L / v['N']) ** 2 * v['N'] * 8
        steady = Mf * F * L * L / (12 * nu)
        n = np.arange(0, 200)[:, None]
        series = 1 - np.sum(96 / ((2 * n + 1) ** 4 * math.pi ** 4) *
                            np.exp(-(2 * n + 1) ** 2 * math.pi ** 2 * nu * t[None, :] / L ** 2), axis=0)
        pex = steady * series
        m = pex > 0.05 * steady
        res['px_err_max'] = float(np.max(np.abs(px[m] - pex[m]) / pex[m]))
        res['px_end_over_series'] = float(px[-1] / pex[-1])
        res['px_over_steady_max'] = float(np.max(px) / steady)
        res['py_rel_max'] = float(np.max(np.abs(py)) / steady)
        rho_metrics(rm, 1000.0)
    elif name == 'dem_lattice':
        ke, pe, px, py, br = h[:, 1], h[:, 2], h[:, 3], h[:, 4], h[:, 5]
        e = ke + pe
        n10 = max(1, len(e) // 10)
        res['energy_drift'] = float((np.mean(e[-n10:]) - np.mean(e[:n10])) / e[0])
        res['energy_excursion_max'] = float(np.max(np.abs(e - e[0])) / e[0])
        res['momentum_rel'] = float(np.max(np.hypot(px, py)) / (M * v['V']))
        res['broken_bonds'] = int(np.max(br))
    elif name == 'coupled':
        ke, px, py, rm, load, fxp = h[:, 1], h[:, 2], h[:, 3], h[:, 4], h[:, 5], h[:, 6]
        g, H = 9.81, 1e-3
        u = M * math.sqrt(g * H)
        res['px_rel_max'] = float(np.max(np.abs(px)) / u)
        # the plate takes the fluid's impulse half a step later: P_x - dt/2 (F(0) - F) is conserved
        res['px_corrected_rel_max'] = float(np.max(np.abs(px - 0.5 * res['dt'] * (fxp[0] - fxp))) / u)
        res['py_rel_max'] = float(np.max(np.abs(py)) / u)
        res['py_rel_end'] = float(abs(py[-1]) / u)
        rho_metrics(rm, rm[0])
        res['wall_load_err'] = float(np.mean(load[half]) / (M * g) - 1)
        res['ke_over_mgh_max'] = float(np.max(ke) / (M * g * H))
        res['ke_end_over_max'] = float(ke[-1] / max(np.max(ke), 1e-300))
    return res, h


def plot(hists, path, runs):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    a = ax[0, 0]
    for nm, sty in (('sph_tg', '-'), ('sph_tg_half', ':')):
        if nm in hists:
            h = hists[nm]
            a.semilogy(h[:, 0], h[:, 1] / h[0, 1], sty, label='SPH KE / KE(0), dt = %g x CFL limit' % runs[nm][2])
    if 'sph_tg' in hists or 'sph_tg_half' in hists:
        h = hists.get('sph_tg', hists.get('sph_tg_half'))
        v = runs['sph_tg'][1]
        rate = 4 * v['mu'] / 1000.0 * (2 * math.pi / 1e-3) ** 2
        a.semilogy(h[:, 0], np.exp(-rate * h[:, 0]), 'k--', label='exp(-4 nu k^2 t)')
        a.set_xlabel('t (s)')
        a.set_title('Taylor-Green, N 16, c0 30, mu 1e-3', fontsize=9)
        a.legend(fontsize=7)
    if 'sph_channel' in hists:
        h = hists['sph_channel']
        a = ax[0, 1]
        v = runs['sph_channel'][1]
        L, nu = 1e-3, v['mu'] / 1000.0
        steady = 1000.0 * (L / v['N']) ** 2 * v['N'] * 8 * v['F'] * L * L / (12 * nu)
        n = np.arange(0, 200)[:, None]
        ser = 1 - np.sum(96 / ((2 * n + 1) ** 4 * math.pi ** 4) *
                         np.exp(-(2 * n + 1) ** 2 * math.pi ** 2 * nu * h[None, :, 0] / L ** 2), axis=0)
        a.plot(h[:, 0], h[:, 2] / steady, label='SPH P_x / P_x,steady')
        a.plot(h[:, 0], ser, 'k--', label='series')
        a.set_xlabel('t (s)')
        a.set_title('channel (Adami walls), N 20, dt = CFL limit', fontsize=9)
        a.legend(fontsize=8)
    if 'dem_lattice' in hists:
        h = hists['dem_lattice']
        e = h[:, 1] + h[:, 2]
        a = ax[1, 0]
        a.plot(h[:, 0], e / e[0] - 1, lw=0.7)
        a.set_xlabel('t (s)')
        a.set_ylabel('E / E(0) - 1')
        a.set_title('DEM lattice, undamped, dt = 0.2 sqrt(m/k)', fontsize=9)
    if 'coupled' in hists:
        h = hists['coupled']
        a = ax[1, 1]
        M = h[0, -2]
        a.plot(h[:, 0], h[:, 5] / (M * 9.81), lw=0.7, label='wall load / weight')
        a.set_ylim(0.9, 1.1)
        a.set_xlabel('t (s)')
        a.set_title('column on plate, dt = DEM limit (damped plate bonds)', fontsize=9)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--quick', action='store_true', help='fewer steps per run (6e4, 2.8e4 or 2e4; ctest)')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--out', default='.')
    ap.add_argument('--results', default=None, help='folder for long_runs.csv/png (default: --out)')
    ap.add_argument('--nstep', type=int, default=None)
    ap.add_argument('--nice', type=int, default=10)
    ap.add_argument('--runs', default=','.join(RUNS))
    ap.add_argument('--no-plot', action='store_true')
    ap.add_argument('--check', action='store_true')
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    res_dir = os.path.abspath(a.results or a.out)
    os.makedirs(res_dir, exist_ok=True)
    names = a.runs.split(',')
    steps = {n: a.nstep or RUNS[n][3][1 if a.quick else 0] for n in names}
    t0 = time.time()
    print('long runs (%s): %s' % ('quick' if a.quick else 'full',
                                  ', '.join('%s %d steps' % (n, steps[n]) for n in names)), flush=True)
    jobs = [(os.path.abspath(a.lmp), out, n, steps[n], max(1, steps[n] // 500), a.nice) for n in names]
    rows, hists = [], {}
    ok = True
    known_seen = set()
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        for name, d, rc, wall, v in ex.map(run_one, jobs):
            res, h = analyse(name, d, rc, wall, v)
            if h is not None:
                hists[name] = h
            caught = (not res['finished'] and name in CAUGHT and res.get('guard_quantity') == CAUGHT[name][0])
            if caught and (not math.isfinite(res['guard_value']) or res.get('nonfinite_values', 1) != 0):
                ok = False
                print('%s: BLOWN UP: stopped by the guard on %s = %s, with %s non-finite values in its '
                      'thermo output and history' % (name, res['guard_quantity'], res['guard_value'],
                                                     res.get('nonfinite_values', 'no history, so unknown')))
            elif caught:
                print('%s: CAUGHT, not blown up, by fix stability/guard at step %d: %s = %.6g > %.6g, every '
                      'thermo value and history row finite (expected)'
                      % (name, res['guard_step'], res['guard_quantity'], res['guard_value'],
                         res.get('guard_bound', float('nan'))))
                known_seen.add((name, 'caught'))
            elif not res['finished']:
                ok = False
                print('%s: did not finish (rc %s), see %s' % (name, rc, d))
            elif name in CAUGHT:
                ok = False
                print('%s: finished, expected to be CAUGHT by the guard (%s): update CAUGHT, README.md '
                      'and doc/Howto_stability.rst' % (name, CAUGHT[name][0]))
            for q, val in res.items():
                b = BOUNDS.get((name, q), BOUNDS.get(('*', q)))
                passed = '' if b is None else int(abs(val) <= b)
                known = [k for k in KNOWN if k[0] == name and k[1] == q]
                note = ''
                if passed == 0 and known:
                    note = 'KNOWN'
                    known_seen.add((name, q))
                elif passed == 0:
                    ok = False
                    note = 'FAIL'
                elif passed == 1:
                    note = 'ok'
                rows.append({'run': name, 'quantity': q, 'value': ('%.6g' % val) if isinstance(val, float) else val,
                             'bound': '' if b is None else b, 'pass': passed, 'note': note, 'steps': steps[name],
                             'fdt': RUNS[name][2]})
                print('%-12s %-24s %-14s %s' % (name, q, rows[-1]['value'],
                                                '' if b is None else ('<= %g  %s' % (b, note))))
    for run, q, why in KNOWN:
        if run in hists and (run, q) not in known_seen:
            ok = False
            print('KNOWN failure %s %s no longer fails: update KNOWN, README.md and doc/Howto_stability.rst'
                  % (run, q))
    whys = sorted({k[2] for k in KNOWN if (k[0], k[1]) in known_seen}
                  | {CAUGHT[n][1] for n in CAUGHT if (n, 'caught') in known_seen})
    for w in whys:
        print('KNOWN: ' + w)
    with open(os.path.join(res_dir, 'long_runs.csv'), 'w', newline='') as fh:
        w = csv.DictWriter(fh, fieldnames=['run', 'fdt', 'steps', 'quantity', 'value', 'bound', 'pass', 'note'])
        w.writeheader()
        w.writerows(rows)
    if not a.no_plot and hists:
        plot(hists, os.path.join(res_dir, 'long_runs.png'), RUNS)
    print('wall time %.0f s' % (time.time() - t0))
    if a.check:
        print('long runs: all bounds hold (apart from the known failures)' if ok else 'LONG RUNS FAIL')
        return 0 if ok else 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
