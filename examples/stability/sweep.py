#!/usr/bin/env python3
"""Stability map of the SPHDEM styles: the time step against the predicted limit.

    sweep.py [--quick] [--jobs 2] [--lmp build/lmp] [--out DIR] [--results DIR] [--check]

Runs the probe decks of this folder (in.sph_tg, in.sph_channel, in.dem_lattice,
in.coupled_column) for dt = fdt x the predicted limit, fdt = 0.25 ... 4, and for a few values
of one other parameter per panel (viscosity, sound speed, resolution, damping, stiffness,
polydispersity, guard interval). The predicted limit is

  SPH      the smallest of the limits that fix sph/predcorr prints at setup
           ("fix sph/predcorr: timestep ..., limits: CFL ..., viscous ..., force ...");
  DEM      0.2 sqrt(m_min/k_max) (sqrt(1 + zeta^2) - zeta), zeta the bonds' damping ratio (the
           deck prints it: "STAB limits dem ...");
  coupled  the smallest of the SPH limits and the DEM limits of the plate bonds (damped, zeta
           0.5), the wall and the SPH-DEM contact (damped, zeta 0.5).
The DEM limit of the bonds is the one that pair dem/latticebond computes and prints at setup
("pair dem/latticebond: timestep ..., DEM limit ... (types i j)", TimestepLimits::dem_damped);
--check asserts that the deck's limit equals it to the 4 digits printed, and that the pair style
warned exactly on the runs above it.

Every run has fix stability/guard (interval guardN, density bound 0.05 on SPH particles, a
region where that makes sense) and fix sph/predcorr check warn. Each run is classified from its
log (-screen none -log FILE) and its watch.dat (the state at every guard check):

  stable    finished, all output finite, density within bound; "suspect" in addition when the
            state grew beyond what the physics allows (Taylor-Green kinetic energy above its
            start, DEM energy above 10x its start, an SPH speed above 0.1 c0): unstable but not
            yet caught when the run ended
  caught    stopped by the guard (or the integrator's check) with an ERROR naming the quantity,
            while every output and the watched state at that step were finite
  blown-up  non-finite output, a guard error on a non-finite value (caught too late), or any
            other error or crash (e.g. LAMMPS "Lost atoms") without our guard's message

Writes to --results (default --out): stability_map.csv (one row per run) and one PNG per family
(stability_sph.png, stability_dem.png, stability_coupled.png). --check asserts the two claims:
  1. every run at or below the predicted limit (fdt <= 1) is stable (and not suspect);
  2. no run blew up: every unstable run was caught while its state was still finite.
Violations that are known and explained in README.md (KNOWN below) are reported as such; the
check fails on any other violation, and also when a known violation no longer shows up (then
README.md, the doc page and KNOWN have to be updated).
--quick runs a reduced grid (60 runs, under a minute on 2 cores), used by ctest stability.map_quick.
The full grid (496 runs) takes 4.5-6 minutes on 2 cores.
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

HERE = os.path.dirname(os.path.abspath(__file__))

FDT_FULL = [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0]
FDT_QUICK = [0.5, 1.0, 2.0, 4.0]

# panel: family, name, deck, y variable, values (full), values (quick, None = not in quick),
#        fixed variables, y label
PANELS = [
    ('sph', 'tg_mu', 'in.sph_tg', 'mu', [1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4], [1e-3, 1e4],
     {}, 'Taylor-Green (c0 10, N 16)\nviscosity mu (Pa s)'),
    ('sph', 'tg_c0', 'in.sph_tg', 'c0', [0.3, 1.0, 3.0, 10.0, 30.0, 100.0], [100.0],
     {}, 'Taylor-Green (mu 1e-3, N 16)\nsound speed c0 (m/s)'),
    ('sph', 'tg_N', 'in.sph_tg', 'N', [12, 16, 24, 32], None,
     {}, 'Taylor-Green (mu 1e-3, c0 10)\nparticles per period N'),
    ('sph', 'tg_guardN', 'in.sph_tg', 'guardN', [1, 10, 100, 1000], [1],
     {'mu': 1e4}, 'Taylor-Green (mu 1e4)\nguard interval N'),
    ('sph', 'ch_mu', 'in.sph_channel', 'mu', [1e-3, 1e-2, 1e-1, 1.0, 1e2, 1e4], [1e-3, 1e-1],
     {}, 'channel, Adami walls (c0 1, N 20)\nviscosity mu (Pa s)'),
    ('sph', 'ch_paper_mu', 'in.sph_channel', 'mu', [1e-3, 1e-1, 1e4], None,
     {'bnd': 'paper'}, 'channel, paper walls\nviscosity mu (Pa s)'),
    ('sph', 'ch_guardN', 'in.sph_channel', 'guardN', [1, 10, 100], [1],
     {'mu': 1e-1}, 'channel (mu 0.1)\nguard interval N'),
    ('dem', 'dem_zeta', 'in.dem_lattice', 'zeta', [0.0, 0.3, 1.0, 1.5, 3.0], [0.0, 1.0, 3.0],
     {}, 'lattice (k 1e9, monodisperse)\nbond damping ratio zeta'),
    ('dem', 'dem_rmin', 'in.dem_lattice', 'rmin', [1.0, 0.8, 0.6], [0.6],
     {}, 'lattice (zeta 0)\nsmallest radius rmin (a/2)'),
    ('dem', 'dem_k', 'in.dem_lattice', 'k', [1e7, 1e9, 1e11], None,
     {'zeta': 0.3}, 'lattice (zeta 0.3)\nbond stiffness k (N/m^2)'),
    ('dem', 'dem_guardN', 'in.dem_lattice', 'guardN', [1, 10, 100], None,
     {'zeta': 1.0}, 'lattice (zeta 1)\nguard interval N'),
    ('coupled', 'cp_mu', 'in.coupled_column', 'mu', [1e-3, 1e-1, 1e1, 1e3, 1e4], [1e-3, 1e4],
     {}, 'column on plate (c0 20 sqrt(gH), N 20)\nviscosity mu (Pa s)'),
    ('coupled', 'cp_c0', 'in.coupled_column', 'cfac', [10, 20, 40], [10],
     {}, 'column on plate (mu 1e-3)\nc0 / sqrt(g H)'),
    ('coupled', 'cp_N', 'in.coupled_column', 'N', [10, 20, 30], [10],
     {}, 'column on plate (mu 1e-3)\nfluid rows N'),
    ('coupled', 'cp_guardN', 'in.coupled_column', 'guardN', [1, 10, 100], None,
     {'mu': 1e4}, 'column on plate (mu 1e4)\nguard interval N'),
]

# Known violations of the claims (README.md "Findings"): (claim, predicate on a row, reason).
# None is left. The former KNOWN #1 (damped lattices with zeta > 1 unstable at or below the
# undamped DEM limit 0.2 sqrt(m_min/k_max)) is gone since the decks predict the damped limit of
# pair dem/latticebond; the former KNOWN #1 after it (blow-ups at guard intervals N >= 100: "Lost
# atoms" or non-finite values between two checks at dt 3-4x the limit) is gone since fix
# stability/guard checks the non-finite values and the speed bounds on every step (local 1).
KNOWN = []

SPH_PC = re.compile(r'^fix sph/predcorr: timestep (\S+), limits: CFL (\S+), viscous (\S+), force (\S+)')
GUARD = re.compile(r'ERROR(?: on proc \d+)?: Fix stability/guard: atom (\d+) \(type (\d+)\) at step (\d+): '
                   r'(.+?) = (\S+)(?: > bound \S+)? \(x = ')
CHECK = re.compile(r'ERROR(?: on proc \d+)?: Fix sph/predcorr: timestep')
PAIR_DEM = re.compile(r'^pair dem/latticebond: timestep (\S+), DEM limit (\S+) \(types (\d+) (\d+)\)')
PAIR_DEM_WARN = 'WARNING: Pair dem/latticebond: timestep'
ERROR = re.compile(r'^ERROR(?: on proc \d+)?: (.*)')


def fnum(s):
    try:
        return float(s)
    except ValueError:
        return float('nan') if s.lower().lstrip('+-') in ('nan', 'inf', 'infinity') else None


def lim(s):
    return math.inf if s == 'none' else float(s)


def parse(rundir, vars_, rc):
    """Classify one run from its log and watch file."""
    log = open(os.path.join(rundir, 'log.lammps'), errors='replace').read().splitlines()
    r = {'rc': rc}
    pc = [m for m in (SPH_PC.match(l) for l in log) if m]
    lims = {}
    dt = None
    if pc:
        m = pc[-1]
        dt = float(m.group(1))
        lims.update(CFL=lim(m.group(2)), viscous=lim(m.group(3)), force=lim(m.group(4)))
    for l in log:
        if l.startswith('STAB limits dem bond'):
            t = l.split()
            lims.update(bond=float(t[4]), wall=float(t[6]), contact=float(t[8]))
        elif l.startswith('STAB limits dem '):
            lims['dem'] = float(l.split()[3])
        elif l.startswith('STAB timestep') and dt is None:
            dt = float(l.split()[2])
        elif l.startswith('STAB timestep') and 'bond' in lims:
            dt = float(l.split()[2])      # coupled: the 6-digit step against the DEM limits
    for k in ('CFL', 'viscous', 'force', 'dem', 'bond', 'wall', 'contact'):
        r['lim_' + k] = lims.get(k, '')
    if lims and dt:
        gov = min(lims, key=lims.get)
        r.update(dt=dt, limit=lims[gov], governing=gov, ratio=dt / lims[gov])
        sph = [lims[k] for k in ('CFL', 'viscous', 'force') if k in lims]
        r['ratio_sph'] = dt / min(sph) if sph else ''
    else:
        r.update(dt='', limit='', governing='', ratio='', ratio_sph='')
    r['warned'] = int(any(l.startswith('WARNING: Fix sph/predcorr: timestep') for l in log))
    # the DEM limit of pair dem/latticebond (the setup of the main run: the last line)
    pd = [m for m in (PAIR_DEM.match(l) for l in log) if m]
    r['pair_dt'] = float(pd[-1].group(1)) if pd else ''
    r['lim_pair'] = float(pd[-1].group(2)) if pd else ''
    r['warned_dem'] = int(any(l.startswith(PAIR_DEM_WARN) for l in log))
    deck = lims.get('dem', lims.get('bond'))
    r['ratio_pair'] = dt / r['lim_pair'] if pd and dt else ''
    r['lim_deck_vs_pair'] = (deck / r['lim_pair'] - 1) if pd and deck else ''

    # thermo rows of the main run and the STAB end line: all finite?
    nonfinite = []
    rows = []
    inrun = False
    for l in log:
        if l.lstrip().startswith('Step ') or l.lstrip().startswith('Step  '):
            inrun = True
            continue
        if inrun:
            t = l.split()
            if t and t[0].isdigit() and all(fnum(x) is not None for x in t):
                rows.append([fnum(x) for x in t])
                continue
            inrun = False
    for row in rows:
        if not all(math.isfinite(x) for x in row):
            nonfinite.append('thermo step %d' % row[0])
    end = [l for l in log if l.startswith('STAB end')]
    endv = {}
    if end:
        t = end[-1].split()
        endv = {t[i]: fnum(t[i + 1]) for i in range(2, len(t) - 1, 2)}
        if not all(v is not None and math.isfinite(v) for v in endv.values()):
            nonfinite.append('end state')
    watch_last = None
    wf = os.path.join(rundir, 'watch.dat')
    if os.path.exists(wf):
        wl = [l.split() for l in open(wf) if l.strip() and not l.startswith('#')]
        if wl:
            watch_last = wl[-1]
            for w in wl:
                if not all(fnum(x) is not None and math.isfinite(fnum(x)) for x in w):
                    nonfinite.append('watch step %s' % w[0])
                    break
    r['nonfinite'] = ';'.join(nonfinite[:3])
    r['thermo_rows'] = len(rows)
    r['ke0'] = rows[0][2] if rows else ''   # column 3 of every probe's thermo is c_ke
    for k in ('ke', 'drmax', 'vmax', 'etot'):
        r['end_' + k] = endv.get(k, '')
    finished = any(l.startswith('Total wall time') for l in log) and rc == 0

    g = [m for m in (GUARD.search(l) for l in log) if m]
    errs = [m.group(1) for m in (ERROR.match(l) for l in log) if m]
    r['detail'] = ''
    r['stop_step'] = ''
    r['suspect'] = 0
    if g:
        m = g[0]
        q, val = m.group(4), fnum(m.group(5))
        r['stop_step'] = int(m.group(3))
        r['detail'] = 'guard: %s = %s (atom %s)' % (q, m.group(5), m.group(1))
        late = val is None or not math.isfinite(val) or q in ('position', 'velocity', 'density')
        if late or nonfinite:
            r['class'] = 'blown-up'
            r['detail'] = 'caught late: ' + r['detail'] + ('; ' + r['nonfinite'] if nonfinite else '')
        else:
            r['class'] = 'caught'
    elif any(CHECK.search(l) for l in log):
        r['class'] = 'caught'
        r['detail'] = 'fix sph/predcorr check error'
    elif not finished or errs:
        r['class'] = 'blown-up'
        r['detail'] = (errs[0][:120] if errs else 'crash, rc %s, no error message' % rc)
        if watch_last:
            r['stop_step'] = int(watch_last[0])
    elif nonfinite:
        r['class'] = 'blown-up'
        r['detail'] = 'non-finite output: ' + r['nonfinite']
    elif endv.get('drmax') not in (None, '') and endv['drmax'] > float(vars_.get('rhob', 0.05)):
        r['class'] = 'blown-up'
        r['detail'] = 'density ratio %.3g beyond the bound, not caught' % endv['drmax']
    else:
        r['class'] = 'stable'
        r['stop_step'] = int(rows[-1][0]) if rows else ''
        why = []
        c0 = vars_.get('c0_value')
        if c0 and endv.get('vmax') and endv['vmax'] > 0.1 * c0:
            why.append('vmax %.3g > 0.1 c0' % endv['vmax'])
        if vars_['deck'] == 'in.sph_tg' and r['ke0'] and endv.get('ke', 0) > r['ke0']:
            why.append('KE grew x%.3g' % (endv['ke'] / r['ke0']))
        if vars_['deck'] == 'in.dem_lattice' and rows and endv.get('etot'):
            e0 = rows[0][4]
            if e0 > 0 and endv['etot'] > 10 * e0:
                why.append('energy grew x%.3g' % (endv['etot'] / e0))
        if why:
            r['suspect'] = 1
            r['detail'] = 'suspect: ' + ', '.join(why)
    return r


def c0_of(deck, v):
    if deck == 'in.sph_tg':
        return float(v.get('c0', 10.0))
    if deck == 'in.sph_channel':
        return float(v.get('c0', 1.0))
    if deck == 'in.coupled_column':
        return float(v.get('cfac', 20)) * math.sqrt(9.81e-3)
    return None


def run_one(job):
    lmp, out, fam, panel, deck, yvar, yval, fixed, fdt, nstep, nice = job
    v = dict(fixed)
    v[yvar] = yval
    v['fdt'] = fdt
    v['nstep'] = nstep
    d = os.path.join(out, 'runs', panel, '%s%g_fdt%g' % (yvar, yval, fdt))
    os.makedirs(d, exist_ok=True)
    for f in ('watch.dat', 'log.lammps'):
        if os.path.exists(os.path.join(d, f)):
            os.remove(os.path.join(d, f))
    cmd = [lmp, '-in', os.path.join(HERE, deck), '-screen', 'none', '-log', 'log.lammps', '-nocite']
    for k, val in v.items():
        cmd += ['-var', k, '%.10g' % val if isinstance(val, float) else str(val)]
    t0 = time.time()
    pre = (lambda: os.nice(nice)) if nice else None
    try:
        p = subprocess.run(cmd, cwd=d, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                           env=dict(os.environ, OMP_NUM_THREADS='1'), preexec_fn=pre, timeout=300)
        rc = p.returncode
    except subprocess.TimeoutExpired:
        rc = 'timeout'
    wall = time.time() - t0
    info = dict(v, deck=deck, c0_value=c0_of(deck, v))
    info.setdefault('guardN', 10)
    info.setdefault('rhob', 0.05)
    r = parse(d, info, rc)
    row = {'family': fam, 'panel': panel, 'deck': deck, 'param': yvar, 'value': yval, 'fdt': fdt,
           'nstep': nstep, 'guardN': info['guardN'], 'mu': v.get('mu', ''), 'c0': info['c0_value'] or '',
           'N': v.get('N', ''), 'zeta': v.get('zeta', ''), 'k': v.get('k', ''), 'rmin': v.get('rmin', ''),
           'bnd': v.get('bnd', ''), 'wall_s': round(wall, 2), 'dir': os.path.relpath(d, out)}
    if deck == 'in.dem_lattice':
        row['zeta'] = v.get('zeta', 0.0)
    row.update(r)
    return row


COLS = ['family', 'panel', 'deck', 'param', 'value', 'fdt', 'ratio', 'dt', 'limit', 'governing', 'lim_CFL',
        'lim_viscous', 'lim_force', 'lim_dem', 'lim_bond', 'lim_wall', 'lim_contact', 'ratio_sph', 'warned',
        'lim_pair', 'lim_deck_vs_pair', 'ratio_pair', 'warned_dem',
        'class', 'suspect', 'detail', 'stop_step', 'nstep', 'guardN', 'mu', 'c0', 'N', 'zeta', 'k', 'rmin', 'bnd',
        'ke0', 'end_ke', 'end_etot', 'end_drmax', 'end_vmax', 'nonfinite', 'rc', 'wall_s', 'dir']


def plot(rows, fam, path, fdts):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    panels = [p for p in PANELS if p[0] == fam and any(r['panel'] == p[1] for r in rows)]
    nval = [max(2, len({r['value'] for r in rows if r['panel'] == p[1]})) for p in panels]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.5, 1.3 + sum(0.32 * n + 0.55 for n in nval)),
                             squeeze=False, gridspec_kw={'height_ratios': nval})
    style = {'stable': dict(marker='o', color='tab:green', label='stable'),
             'suspect': dict(marker='o', mfc='none', color='tab:orange', label='stable, growing (suspect)'),
             'caught': dict(marker='X', color='tab:blue', label='caught by the guard'),
             'blown-up': dict(marker='*', color='tab:red', ms=12, label='blown up')}
    used = set()
    for ax, p in zip(axes[:, 0], panels):
        pr = [r for r in rows if r['panel'] == p[1]]
        vals = sorted({r['value'] for r in pr})
        for r in pr:
            key = 'suspect' if r['class'] == 'stable' and r['suspect'] else r['class']
            st = dict(style[key])
            lab = st.pop('label')
            x = r['ratio'] if r['ratio'] != '' else r['fdt']
            ax.plot([x], [vals.index(r['value'])], linestyle='none', ms=st.pop('ms', 8),
                    label=None if key in used else lab, **st)
            used.add(key)
        ax.axvline(1.0, color='k', lw=0.8, ls='--')
        ax.set_xscale('log', base=2)
        ax.set_xticks(fdts)
        ax.set_xticklabels(['%g' % f for f in fdts])
        ax.set_xlim(min(fdts) / 1.3, max(fdts) * 1.3)
        ax.set_yticks(range(len(vals)))
        ax.set_yticklabels(['%g' % v for v in vals])
        ax.set_ylim(-0.6, len(vals) - 0.4)
        ax.set_ylabel(p[7], fontsize=7)
        # governing limit of each row
        for i, v in enumerate(vals):
            g = {r['governing'] for r in pr if r['value'] == v and r['governing']}
            ax.text(1.01, i, '/'.join(sorted(g)), transform=ax.get_yaxis_transform(), fontsize=7,
                    va='center')
    axes[-1, 0].set_xlabel('dt / predicted limit')
    h, l = [], []
    for ax in axes[:, 0]:
        for hh, ll in zip(*ax.get_legend_handles_labels()):
            if ll not in l:
                h.append(hh)
                l.append(ll)
    H = fig.get_figheight()
    fig.suptitle('SPHDEM stability map: %s (right of each row: the governing limit)' % fam, fontsize=10,
                 y=1 - 0.08 / H)
    fig.legend(h, l, loc='upper center', bbox_to_anchor=(0.5, 1 - 0.3 / H), ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0, 0.92, 1 - 0.6 / H))
    fig.savefig(path, dpi=100)
    plt.close(fig)


def check(rows):
    """The two claims; returns (ok, report lines)."""
    out = []
    viol = {1: [], 2: []}
    for r in rows:
        if r['fdt'] <= 1.0 and (r['class'] != 'stable' or r['suspect']):
            viol[1].append(r)
        if r['class'] == 'blown-up':
            viol[2].append(r)
    ok = True
    for r in rows:
        # the deck must have run at fdt x the limit that the log prints (4-6 printed digits)
        if r['ratio'] == '' and r['class'] != 'blown-up' or \
                r['ratio'] != '' and abs(r['ratio'] - r['fdt']) > 2e-3 * r['fdt']:
            ok = False
            out.append('SET-UP: %s %s=%g fdt=%g: dt/limit %s from the log' % (
                r['panel'], r['param'], r['value'], r['fdt'], r['ratio']))
    for r in rows:
        # DEM: the deck's limit is the one pair dem/latticebond prints (to its 4 digits), and the
        # pair style warned exactly when dt is above it
        if r['family'] not in ('dem', 'coupled') or r['ratio'] == '':
            continue     # no limit in the log: reported above (SET-UP) unless the run blew up
        deck = r['lim_dem'] if r['family'] == 'dem' else r['lim_bond']
        if r['lim_pair'] == '' or deck == '':
            ok = False
            out.append('SET-UP: %s %s=%g fdt=%g: no DEM limit from the deck or from pair dem/latticebond' % (
                r['panel'], r['param'], r['value'], r['fdt']))
            continue
        p = r['lim_pair']
        half_ulp4 = 0.5 * 10 ** (math.floor(math.log10(p)) - 3)   # '{:.4g}' of the pair style
        if abs(deck - p) > half_ulp4 * (1 + 1e-9) + 5e-6 * deck:   # '%.6g' of the deck
            ok = False
            out.append('DEM LIMIT: %s %s=%g fdt=%g: deck %.6g, pair dem/latticebond %.4g' % (
                r['panel'], r['param'], r['value'], r['fdt'], deck, p))
        rp = r['dt'] / deck
        # (at fdt 1 the deck's step is the pair style's limit to the last bit: no warning either)
        if (rp > 1.0005 and not r['warned_dem']) or (rp <= 1.0 and r['warned_dem']):
            ok = False
            out.append('DEM WARNING: %s %s=%g fdt=%g: dt / DEM limit %.4g, pair dem/latticebond warned %d' % (
                r['panel'], r['param'], r['value'], r['fdt'], rp, r['warned_dem']))
    seen_known = set()
    for c in (1, 2):
        for r in viol[c]:
            k = [i for i, (kc, pred, _) in enumerate(KNOWN) if kc == c and pred(r)]
            tag = 'KNOWN #%d' % (k[0] + 1) if k else 'VIOLATION'
            if k:
                seen_known.add(k[0])
            else:
                ok = False
            out.append('claim %d %s: %s %s=%g fdt=%g (ratio %s, %s): %s %s' % (
                c, tag, r['panel'], r['param'], r['value'], r['fdt'], r['ratio'] if r['ratio'] == '' else
                '%.3g' % r['ratio'], r['governing'], r['class'], r['detail']))
    for i, (c, pred, why) in enumerate(KNOWN):
        if i in seen_known:
            out.append('KNOWN #%d: %s' % (i + 1, why))
        elif c == 1 and any(pred(r) and r['fdt'] <= 1.0 for r in rows):
            # the grid has points where the known violation used to show up, and it did not
            ok = False
            out.append('claim 1: KNOWN #%d no longer shows up (%s): update KNOWN, README.md and '
                       'doc/Howto_stability.rst' % (i + 1, why))
    return ok, out


def summary(rows):
    lines = []
    for fam in ('sph', 'dem', 'coupled'):
        fr = [r for r in rows if r['family'] == fam]
        if not fr:
            continue
        n = {c: sum(r['class'] == c for r in fr) for c in ('stable', 'caught', 'blown-up')}
        sus = sum(r['class'] == 'stable' and r['suspect'] for r in fr)
        low = [r for r in fr if r['fdt'] <= 1.0]
        lows = sum(r['class'] == 'stable' and not r['suspect'] for r in low)
        lines.append('%-8s runs %3d: stable %3d (suspect %d), caught %3d, blown-up %3d; at or below the '
                     'limit: %d of %d stable' % (fam, len(fr), n['stable'], sus, n['caught'], n['blown-up'],
                                                 lows, len(low)))
        first = {}
        for r in fr:
            if r['class'] != 'stable' or r['suspect']:
                key = (r['panel'], r['value'])
                first[key] = min(first.get(key, 99), r['fdt'])
        for (pn, v), f in sorted(first.items()):
            lines.append('           %-12s %-8g first unstable at fdt %g' % (pn, v, f))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--quick', action='store_true', help='reduced grid (ctest)')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--out', default='.', help='folder for the runs (runs/...)')
    ap.add_argument('--results', default=None, help='folder for the CSV and PNGs (default: --out)')
    ap.add_argument('--nstep', type=int, default=None, help='steps per run (2000)')
    ap.add_argument('--nice', type=int, default=10, help='nice increment of the LAMMPS runs')
    ap.add_argument('--families', default='sph,dem,coupled')
    ap.add_argument('--no-plot', action='store_true')
    ap.add_argument('--check', action='store_true', help='assert the two claims (exit 1 if they fail)')
    a = ap.parse_args()
    out = os.path.abspath(a.out)
    res = os.path.abspath(a.results or a.out)
    os.makedirs(out, exist_ok=True)
    os.makedirs(res, exist_ok=True)
    lmp = os.path.abspath(a.lmp)
    fdts = FDT_QUICK if a.quick else FDT_FULL
    nstep = a.nstep or 2000
    fams = a.families.split(',')
    jobs = []
    for fam, panel, deck, yvar, full, quick, fixed, _ in PANELS:
        if fam not in fams:
            continue
        vals = quick if a.quick else full
        if not vals:
            continue
        for y in vals:
            for f in fdts:
                jobs.append((lmp, out, fam, panel, deck, yvar, y, fixed, f, nstep, a.nice))
    t0 = time.time()
    print('stability sweep: %d runs (%s), %d steps each, %d jobs' % (len(jobs), 'quick' if a.quick else 'full',
                                                                     nstep, a.jobs), flush=True)
    rows = []
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        for r in ex.map(run_one, jobs):
            rows.append(r)
    wall = time.time() - t0
    with open(os.path.join(res, 'stability_map.csv'), 'w', newline='') as fh:
        w = csv.DictWriter(fh, fieldnames=COLS, extrasaction='ignore')
        w.writeheader()
        for r in rows:
            w.writerow({k: ('%.6g' % v if isinstance(v, float) else v) for k, v in r.items()})
    if not a.no_plot:
        for fam in fams:
            if any(r['family'] == fam for r in rows):
                plot(rows, fam, os.path.join(res, 'stability_%s.png' % fam), fdts)
    for l in summary(rows):
        print(l)
    nw = [r for r in rows if r['ratio_sph'] != '' and (r['ratio_sph'] > 1.0005) != bool(r['warned'])]
    print('fix sph/predcorr warned on %d runs; %d runs with a warning that does not match dt > the SPH limit'
          % (sum(r['warned'] for r in rows), len(nw)))
    pdem = [r for r in rows if r['lim_pair'] != '']
    dmatch = [r for r in pdem if r['lim_deck_vs_pair'] != '']
    print('pair dem/latticebond printed its DEM limit in %d runs (deck / pair - 1: at most %.2g) and warned '
          'on %d' % (len(pdem), max([abs(r['lim_deck_vs_pair']) for r in dmatch] or [0]),
                     sum(r['warned_dem'] for r in rows)))
    silent = [r for r in rows if r['ratio'] != '' and r['ratio'] > 1.0005 and not r['warned']
              and not r['warned_dem']]
    print('%d runs above the predicted limit without a warning (the wall and contact limits: no style '
          'checks them)' % len(silent))
    print('wall time %.0f s, %.2f s per run' % (wall, wall / max(1, len(rows))))
    ok = True
    if a.check:
        ok, lines = check(rows)
        for l in lines:
            print(l)
        if nw:
            ok = False
            print('the integrator warning does not match the printed limits in %d runs' % len(nw))
        print('claims hold (apart from the known violations)' if ok else 'CLAIMS FAIL')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
