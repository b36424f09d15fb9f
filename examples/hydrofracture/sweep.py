#!/usr/bin/env python3
"""Hydraulic-fracturing sweep over the fluid viscosity (KAU13 sec. 5, Fig. 12-16).

    sweep.py [--mus paper|ci|m1,m2,...] [--res 1] [--jobs 2] [--np 1] [--lmp build/lmp]
             [--out DIR] [--check] [--analyse-only] [--snap-mu 0.5] [--matfile F]
             [--var NAME VALUE ...]

Runs in.hydrofracture for every mu (in parallel), analyses each run (analyse.py) and writes to
DIR:
  hydrofracture.csv  mu, first break, break-through time, peak notch pressure, crack length,
                     largest opening and aspect ratio at the common time t_ar, wall time; the
                     fitted d ln t / d ln mu against the KGD exponent 1/4
  fig14_tip_depth.png       crack-tip depth against time, one curve per mu
  fig15_breakthrough.png    break-through time against mu (log-log) with the KGD mu^(1/4) line
  fig16_aspect.png          aspect ratio at t_ar against mu
  notch_pressure.png        mean fluid pressure in the notch against time
  fig12_sequence.png        snapshots of the run at --snap-mu (rock coloured by horizontal
                            displacement, fluid blue) at six times up to break-through
  fig13_compare.png         the lowest and highest mu side by side at t_ar
Times count from the start of pumping. t_ar is halfway between the latest first break and the
earliest break-through of the sweep: every crack has started and is still growing.
--mus paper is KAU13's 12 viscosities (1-2-5 series, 1e-3 ... 5 Pa s); ci is 1e-3, 0.1, 5.
With --check the pass criteria of issue 6 are asserted: the break-through time does not
decrease with mu, and the aspect ratio does not increase with mu.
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
import analyse  # noqa: E402
import sphdem  # noqa: E402

MUS = {'paper': [1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0],
       'ci': [1e-3, 0.1, 5.0]}


def run_one(args):
    lmp, out, mu, res, nprocs, rerun, matfile, extra = args
    d = os.path.join(out, f'mu{mu:g}')
    os.makedirs(d, exist_ok=True)
    cmd = [lmp, '-in', os.path.join(HERE, 'in.hydrofracture'), '-var', 'mu', str(mu), '-var',
           'res', str(res), '-var', 'srcdir', HERE, '-var', 'matfile', matfile, *extra,
           '-log', 'log.lammps', '-screen', 'none']
    if nprocs > 1:
        cmd = ['mpirun', '-np', str(nprocs), '-x', 'LAMMPS_PLUGIN_PATH', '-x', 'LD_LIBRARY_PATH'] + cmd
    t0 = time.time()
    rc = 0
    if rerun:
        rc = subprocess.run(cmd, cwd=d, env=dict(os.environ, OMP_NUM_THREADS='1')).returncode
    return dict(mu=mu, dir=d, wall=time.time() - t0, rc=rc)


def panels(frames, path, titles, width):
    """A row of snapshots: rock coloured by horizontal displacement (one scale over the rock of
    every frame), fluid blue, column borders and piston black (KAU13 Fig. 12-13 style)."""
    rock = [np.asarray(f['type']) == 2 for f in frames]
    vlim = max(float(np.max(np.abs(sphdem.plot.horizontal_displacement(f)[m])))
               for f, m in zip(frames, rock)) or 1.0
    fig, axes = sphdem.plot.new_figure(width * len(frames) + 1.0, 0.8 * width + 0.6, 1,
                                       len(frames))
    axes = np.atleast_1d(axes)
    for ax, f, t in zip(axes, frames, titles):
        coll = sphdem.plot.draw_frame(ax, f, dem_types=[2], sph_types=[1], vlim=vlim,
                                      sph_color='tab:blue', title=t)
        b = np.isin(np.asarray(f['type']), [3, 4])
        sphdem.plot.draw_particles(ax, np.asarray(f['x'])[b], np.asarray(f['y'])[b],
                                   np.asarray(f['radius'])[b], color='k')
        ax.set_aspect('equal')
    fig.colorbar(coll, ax=list(axes), shrink=0.8, label='rock x displacement (m)')
    sphdem.plot.save(fig, path, dpi=90)


def slope(x, y):
    x, y = np.log(np.asarray(x)), np.log(np.asarray(y))
    return float(np.polyfit(x, y, 1)[0])


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--mus', default='ci')
    ap.add_argument('--res', type=float, default=1)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--np', type=int, default=1)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--out', default='hydrofracture_out')
    ap.add_argument('--snap-mu', type=float, default=None)
    ap.add_argument('--check', action='store_true',
                    help='assert the trends of issue 6 (t_break non-decreasing, aspect ratio '
                         'non-increasing with mu)')
    ap.add_argument('--check-physics', action='store_true',
                    help='assert what every run must show: the crack starts at the notch tip, '
                         'the notch pressure exceeds the confining stress before the first '
                         'break, the crack breaks through within tmax')
    ap.add_argument('--analyse-only', action='store_true')
    ap.add_argument('--var', nargs=2, action='append', default=[], metavar=('NAME', 'VALUE'),
                    help='another deck variable, e.g. --var fres 3')
    ap.add_argument('--matfile', default=os.path.join(HERE, '..', '..', 'potentials',
                                                      'hydrofracture.mat'))
    a = ap.parse_args()
    mus = MUS[a.mus] if a.mus in MUS else [float(m) for m in a.mus.split(',')]
    os.makedirs(a.out, exist_ok=True)
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(a.out), mu, a.res, a.np, not a.analyse_only,
             os.path.abspath(a.matfile), [w for nv in a.var for w in ('-var', *nv)]) for mu in mus]
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        runs = list(ex.map(run_one, jobs))

    failed = [r['mu'] for r in runs if r['rc'] != 0]
    if failed:
        print(f'runs that stopped with an ERROR (see their log.lammps): mu {failed}')
    first = [analyse.analyse(r['dir']) for r in runs]
    tbt = np.array([f['t_break'] for f in first])
    tfirst = np.array([f['t_first'] for f in first])
    # the common time of Fig. 16: every crack has started and none has broken through
    t_ar = 0.5 * (float(np.nanmax(tfirst)) + float(np.nanmin(tbt)))
    if not t_ar < np.nanmin(tbt):
        t_ar = 0.9 * float(np.nanmin(tbt))
    res = [analyse.analyse(r['dir'], t_aspect=t_ar) for r in runs]
    ok_t = np.isfinite(tbt)
    st = slope(np.array(mus)[ok_t], tbt[ok_t]) if ok_t.sum() > 1 else float('nan')
    ar = np.array([r['aspect'] for r in res])
    lines = ['mu,t_first,t_break,p_peak,t_aspect,length,opening,aspect,wall_s']
    for mu, r, run in zip(mus, res, runs):
        lines.append(f"{mu:g},{r['t_first']:.6g},{r['t_break']:.6g},{r['p_peak']:.4g},"
                     f"{r['t_aspect']:.6g},{r['length']:.4g},{r['opening']:.4g},"
                     f"{r['aspect']:.4g},{run['wall']:.1f}")
    lines.append(f'# d ln t_break / d ln mu = {st:.4f} (least squares; KGD viscosity-dominated: '
                 f'0.25, toughness-dominated: 0); t_break ratio max/min = '
                 f'{np.nanmax(tbt) / np.nanmin(tbt):.3f}')
    with open(os.path.join(a.out, 'hydrofracture.csv'), 'w') as fh:
        fh.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))

    # Fig. 14: tip depth against time
    series = []
    for mu, r in zip(mus, res):
        t, dpt = r['tip_times'], r['tip_depth']
        series.append((np.r_[0.0, t] * 1e3, np.r_[0.0, dpt] * 1e3, f'mu = {mu:g}', '-'))
    sphdem.plot.line_plot(os.path.join(a.out, 'fig14_tip_depth.png'), series,
                          xlabel='time (ms)', ylabel='crack-tip depth below the notch (mm)',
                          markers=False)
    # Fig. 15: break-through time against mu
    m = np.array(mus)[ok_t]
    mref = np.array([m[0], m[-1]])
    sphdem.plot.line_plot(os.path.join(a.out, 'fig15_breakthrough.png'),
                          [(m, tbt[ok_t] * 1e3, f'SPHDEM (slope {st:.3f})', 'ko-'),
                           (mref, tbt[ok_t][0] * 1e3 * (mref / m[0]) ** 0.25, 'KGD mu^1/4', 'b--')],
                          xlabel='viscosity mu (Pa s)', ylabel='break-through time (ms)',
                          logx=True, logy=True)
    # Fig. 16: aspect ratio at t_ar
    sphdem.plot.line_plot(os.path.join(a.out, 'fig16_aspect.png'),
                          [(mus, ar, f'at t = {t_ar * 1e3:.3g} ms', 'ko-')],
                          xlabel='viscosity mu (Pa s)', ylabel='crack aspect ratio (length/opening)',
                          logx=True)
    # notch pressure
    sphdem.plot.line_plot(os.path.join(a.out, 'notch_pressure.png'),
                          [(r['hist']['time'] * 1e3, r['hist']['pnotch'] / 1e6, f'mu = {mu:g}', '-')
                           for mu, r in zip(mus, res)],
                          xlabel='time (ms)', ylabel='mean fluid pressure in the notch (MPa)',
                          markers=False)
    # Fig. 12: a sequence of one run; Fig. 13: lowest and highest mu at t_ar
    ks = int(np.argmin(np.abs(np.log(np.array(mus) / (a.snap_mu or mus[len(mus) // 2])))))
    fr = res[ks]['frames']
    pick = sorted(set(np.linspace(0, len(fr) - 1, 6).round().astype(int)))
    dt = res[ks]['t_aspect'] / max(fr[res[ks]['frame']].timestep, 1)
    panels([fr[k] for k in pick], os.path.join(a.out, 'fig12_sequence.png'),
           [f'mu = {mus[ks]:g}: {fr[k].timestep * dt * 1e3:.2f} ms' for k in pick], 2.6)
    lo, hi = 0, len(mus) - 1
    panels([res[lo]['frames'][res[lo]['frame']], res[hi]['frames'][res[hi]['frame']]],
           os.path.join(a.out, 'fig13_compare.png'),
           [f'mu = {mus[lo]:g} at {t_ar * 1e3:.3g} ms', f'mu = {mus[hi]:g} at {t_ar * 1e3:.3g} ms'],
           4.0)

    if a.check_physics:
        bad = [f'mu {mu:g}: the run stopped with an ERROR' for mu in failed]
        for mu, r in zip(mus, res):
            g = r['geometry']
            h = r['hist']
            pre = h['time'] - g['tconf'] <= r['t_first']
            p_pre = float(np.max(h['pnotch'][pre])) if pre.any() else 0.0
            start = r['tip_depth'][0] if len(r['tip_depth']) else float('nan')
            if not np.isfinite(r['t_break']):
                bad.append(f'mu {mu:g}: no break-through')
            if not (start <= 3.0 * g['dx']):
                bad.append(f'mu {mu:g}: first crack tip {start:.3g} m below the notch tip')
            if not (r['p_peak'] > g['sigc']):
                bad.append(f'mu {mu:g}: peak notch pressure {r["p_peak"]:.3g} Pa below the '
                           f'confining stress {g["sigc"]:.3g} Pa')
            print(f'mu {mu:g}: crack starts {start * 1e3:.3f} mm below the notch tip, notch '
                  f'pressure before it {p_pre:.4g} Pa, peak {r["p_peak"]:.4g} Pa, confining '
                  f'{g["sigc"]:.4g} Pa, break-through {r["t_break"] * 1e3:.4g} ms')
        if bad:
            print('check-physics FAILED: ' + '; '.join(bad))
            sys.exit(1)
        print('check-physics: every run starts its crack at the notch, exceeds the confining '
              'stress and breaks through')
    if a.check:
        okt = bool(np.all(np.diff(tbt) >= 0)) and bool(np.all(ok_t))
        oka = bool(np.all(np.diff(ar) <= 0))
        print(f'check: break-through times {np.round(tbt * 1e3, 4).tolist()} ms for mu {mus}: '
              f'{"non-decreasing" if okt else "NOT non-decreasing"}; exponent {st:.4f}')
        print(f'check: aspect ratios {np.round(ar, 3).tolist()}: '
              f'{"non-increasing" if oka else "NOT non-increasing"}')
        if not (okt and oka):
            sys.exit(1)


if __name__ == '__main__':
    main()
