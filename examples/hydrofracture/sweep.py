#!/usr/bin/env python3
"""Hydraulic-fracturing sweep over the fluid viscosity (KAU13 sec. 5, Fig. 12-16), on one or more
random packings.

    sweep.py [--mus paper|ci|m1,m2,...] [--seeds 2013[,1,2...]] [--res 1] [--jobs 2] [--np 1]
             [--lmp build/lmp] [--out DIR] [--check] [--check-trend] [--check-physics]
             [--analyse-only] [--snap-mu 0.5] [--matfile F] [--var NAME VALUE ...]

Runs in.hydrofracture for every mu (in parallel) and packing seed, analyses each run
(analyse.py) and writes, per seed (in DIR, or in DIR/seedS with several seeds):
  hydrofracture.csv  mu, first break, break-through time, peak notch pressure, crack length,
                     largest opening and aspect ratio at the common time t_ar, wall time; the
                     fitted d ln t / d ln mu against the KGD exponent 1/4, and against what
                     KGD gives at the runs' K_m (the deck's hf_meta.dat: E', K_Ic, Q0):
                     K_m per mu and the exponent of a KGD crack reaching a fixed length
  fig14_tip_depth.png       crack-tip depth against time, one curve per mu
  fig15_breakthrough.png    break-through time against mu (log-log) with the KGD mu^(1/4) line
  fig16_aspect.png          aspect ratio at t_ar against mu
  notch_pressure.png        mean fluid pressure in the notch against time
  fig12_sequence.png        snapshots of the run at --snap-mu (rock coloured by horizontal
                            displacement, fluid blue) at six times up to break-through
  fig13_compare.png         the lowest and highest mu side by side at t_ar
and, with several seeds, in DIR:
  ensemble.csv       per mu the effect t(mu)/t(mu_0) for the same packing (the two-way fit
                     ln t = a_seed + b_mu of sphdem.stats), its standard error, every seed's time;
                     the pooled d ln t / d ln mu with its standard error; the largest decrease
                     between neighbouring mu in standard errors; the same for the aspect ratio
                     with the additive fit AR = a_seed + c_mu (AR is 0 before a crack starts)
  fig15_ensemble.png        the effect against mu, each seed divided by its offset, KGD mu^(1/4)
  fig16_ensemble.png        the aspect ratio against mu, each seed less its offset, and the effect
Times count from the start of pumping. t_ar is the last dump frame before the earliest
break-through of the seed's sweep: no crack has broken through yet, and a crack that has not
started has length and aspect ratio 0 (KAU13's Fig. 16 starts at 0). The sweep dumps every
0.025 ms (deck default 0.1 ms; --var dtdump overrides it).
--mus paper is KAU13's 12 viscosities (1-2-5 series, 1e-3 ... 5 Pa s); ci is 1e-3, 0.1, 5.
--check asserts the pass criteria of issue 6 literally: the break-through time (with several
seeds: its effect) does not decrease with mu, and the aspect ratio does not increase with mu.
--check-trend (several seeds) asserts their statistical form: the pooled exponent lies in
[0, 0.25] and exceeds 2 standard errors, and no decrease between neighbouring mu exceeds 2
standard errors; the aspect ratio (additive fit, packing offsets removed) does not rise: the
pooled d AR / d ln mu is not above 0 by 2 standard errors, and no rise between neighbouring mu
exceeds 2 standard errors (whether it falls significantly is printed). --check-physics asserts
that every run starts its crack at the notch after the pump started, exceeds the confining
stress and breaks through, without an ERROR.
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
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
sys.path.insert(0, os.path.join(HERE, '..', 'packing'))
sys.path.append(os.path.join(HERE, '..', 'kgd'))    # after HERE: kgd has an analyse.py too
import analyse  # noqa: E402
import kgd_reference  # noqa: E402
import packings  # noqa: E402
import sphdem  # noqa: E402

MUS = {'paper': [1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0],
       'ci': [1e-3, 0.1, 5.0]}
# dump interval of the sweep's runs (s): fine enough that the common time of Fig. 16 falls on a
# frame close before the earliest break-through (0.48-0.72 ms after the pump start)
DTDUMP = 2.5e-5


def kgd_expectation(mus, Ep, KIc, Q0):
    """What KGD gives at the sweep's K_m (examples/kgd/kgd_reference.py, the self-similar
    solution): K_m per mu, the time a KGD crack needs to reach one fixed length relative to the
    first mu (l = gamma(K_m) (E' Q0^3 t^4 / mu')^(1/6), so t ~ gamma^(-3/2) mu'^(1/4)), and its
    least-squares d ln t / d ln mu over the sweep."""
    km = np.array([kgd_reference.km_of(Ep, KIc, mu, Q0) for mu in mus])
    l1 = np.array([float(kgd_reference.kgd(Ep, KIc, mu, Q0, 1.0)['l']) for mu in mus])
    t = l1 ** -1.5
    return km, t / t[0], sphdem.pooled_slope(mus, t[None, :])[0]


def run_one(args):
    lmp, out, mu, res, nprocs, rerun, matfile, extra, deck = args
    d = os.path.join(out, f'mu{mu:g}')
    os.makedirs(d, exist_ok=True)
    cmd = [lmp, '-in', deck, '-var', 'mu', str(mu), '-var',
           'res', f'{res:g}', '-var', 'srcdir', HERE, '-var', 'matfile', matfile, *extra,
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


def parse():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--mus', default='ci')
    ap.add_argument('--seeds', default='2013',
                    help='packing seeds, comma separated (default 2013); with more than one, each '
                         'seed is a sweep in DIR/seedS and DIR/ensemble.csv gives the statistics')
    ap.add_argument('--res', type=float, default=1)
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--np', type=int, default=1)
    ap.add_argument('--lmp', default=os.path.join(HERE, '..', '..', 'build', 'lmp'))
    ap.add_argument('--out', default='hydrofracture_out')
    ap.add_argument('--snap-mu', type=float, default=None)
    ap.add_argument('--check', action='store_true',
                    help='assert the trends of issue 6 literally: t_break (with several seeds: '
                         'its effect, packing offsets removed) non-decreasing and the aspect '
                         'ratio (with several seeds: its effect) non-increasing in mu')
    ap.add_argument('--check-trend', action='store_true',
                    help='with several seeds: assert that the pooled d ln t_break / d ln mu '
                         '(packing offsets removed) lies in [0, 0.25] and exceeds 2 standard '
                         'errors, that no decrease between neighbouring mu exceeds 2 '
                         'standard errors, and that the aspect ratio does not rise by more than 2 '
                         'standard errors (pooled d AR / d ln mu, or between neighbouring mu)')
    ap.add_argument('--check-physics', action='store_true',
                    help='assert what every run must show: the crack starts at the notch tip, '
                         'the notch pressure exceeds the confining stress before the first '
                         'break, the crack breaks through within tmax')
    ap.add_argument('--analyse-only', action='store_true')
    ap.add_argument('--var', nargs=2, action='append', default=[], metavar=('NAME', 'VALUE'),
                    help='another deck variable, e.g. --var fres 3')
    ap.add_argument('--matfile', default=os.path.join(HERE, '..', '..', 'potentials',
                                                      'hydrofracture.mat'))
    return ap.parse_args()


def sweep(a, mus, out, seed):
    """One packing (seed): run every mu, analyse, write DIR/hydrofracture.csv and the figures."""
    os.makedirs(out, exist_ok=True)
    # the runs read a copy of the deck: LAMMPS reads its input as it runs, so that an edit of the
    # original during a sweep would change the runs under way
    deck = sphdem.frozen_copy(os.path.join(HERE, 'in.hydrofracture'), out)
    extra = [w for nv in a.var for w in ('-var', *nv)] + ['-var', 'seed', str(seed)]
    # the packing, as data: the committed file, or one made once on one rank (packings.py)
    if not a.analyse_only and 'pkfile' not in [nv[0] for nv in a.var]:
        geometry = ['-var', 'srcdir', HERE, '-var', 'res', f'{a.res:g}', '-var', 'seed',
                    str(seed), '-var', 'matfile', os.path.abspath(a.matfile)]
        pk = packings.ensure(os.path.abspath(a.lmp), deck,
                             geometry, packings.name('hydrofracture', res=a.res, seed=seed),
                             os.path.join(os.path.abspath(a.out), 'packings'))
        extra += ['-var', 'pkfile', pk]
    if 'dtdump' not in [nv[0] for nv in a.var]:
        extra += ['-var', 'dtdump', str(DTDUMP)]
    jobs = [(os.path.abspath(a.lmp), os.path.abspath(out), mu, a.res, a.np, not a.analyse_only,
             os.path.abspath(a.matfile), extra, deck) for mu in mus]
    with cf.ThreadPoolExecutor(max_workers=a.jobs) as ex:
        runs = list(ex.map(run_one, jobs))

    failed = [r['mu'] for r in runs if r['rc'] != 0]
    if failed:
        print(f'seed {seed}: runs that stopped with an ERROR (see their log.lammps): mu {failed}')
    first = [analyse.analyse(r['dir']) for r in runs]
    tbt = np.array([f['t_break'] for f in first])
    # the common time of Fig. 16: the last frame before the earliest break-through
    kmin = int(np.nanargmin(tbt)) if np.isfinite(tbt).any() else 0
    ft = analyse.frame_times(runs[kmin]['dir'])
    ft = ft[(ft > 0.0) & (ft < tbt[kmin])] if np.isfinite(tbt[kmin]) else ft[ft > 0.0]
    t_ar = float(ft[-1])
    res = [analyse.analyse(r['dir'], t_aspect=t_ar) for r in runs]
    ok_t = np.isfinite(tbt)
    st = sphdem.pooled_slope(mus, tbt[None, :])[0] if ok_t.sum() > 1 else float('nan')
    ar = np.array([r['aspect'] for r in res])
    lines = ['mu,t_first,t_break,p_peak,t_aspect,length,opening,aspect,wall_s']
    for mu, r, run in zip(mus, res, runs):
        lines.append(f"{mu:g},{r['t_first']:.6g},{r['t_break']:.6g},{r['p_peak']:.4g},"
                     f"{r['t_aspect']:.6g},{r['length']:.4g},{r['opening']:.4g},"
                     f"{r['aspect']:.4g},{run['wall']:.1f}")
    lines.append(f'# seed {seed}: d ln t_break / d ln mu = {st:.4f} (least squares; KGD '
                 f'viscosity-dominated: 0.25, toughness-dominated: 0); t_break ratio max/min = '
                 f'{np.nanmax(tbt) / np.nanmin(tbt):.3f}')
    g = analyse.geometry(runs[0]['dir'])
    kgd = None
    if all(np.isfinite([g['Ep'], g['KIc'], g['Q0']])):
        km, tk, sk = kgd_expectation(mus, g['Ep'], g['KIc'], g['Q0'])
        kgd = dict(km=km, t=tk, st=sk)
        lines.append(f"# KGD at the runs' K_m (E' {g['Ep']:.4g} Pa, K_Ic {g['KIc']:.4g} Pa m^0.5, "
                     f"Q0 {g['Q0']:.4g} m^2/s): K_m = " + ', '.join(f'{k:.3g}' for k in km)
                     + f'; a KGD crack reaching a fixed length: d ln t / d ln mu = {sk:.4f}, t '
                     f'ratio max/min = {tk.max() / tk.min():.3f}; SPHDEM - KGD = {st - sk:+.4f}')
    with open(os.path.join(out, 'hydrofracture.csv'), 'w') as fh:
        fh.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))

    # Fig. 14: tip depth against time
    series = []
    for mu, r in zip(mus, res):
        t, dpt = r['tip_times'], r['tip_depth']
        series.append((np.r_[0.0, t] * 1e3, np.r_[0.0, dpt] * 1e3, f'mu = {mu:g}', '-'))
    sphdem.plot.line_plot(os.path.join(out, 'fig14_tip_depth.png'), series,
                          xlabel='time (ms)', ylabel='crack-tip depth below the notch (mm)',
                          markers=False)
    # Fig. 15: break-through time against mu
    m = np.array(mus)[ok_t]
    if len(m):
        mref = np.array([m[0], m[-1]])
        sphdem.plot.line_plot(os.path.join(out, 'fig15_breakthrough.png'),
                              [(m, tbt[ok_t] * 1e3, f'SPHDEM (slope {st:.3f})', 'ko-'),
                               (mref, tbt[ok_t][0] * 1e3 * (mref / m[0]) ** 0.25, 'KGD mu^1/4',
                                'b--')],
                              xlabel='viscosity mu (Pa s)', ylabel='break-through time (ms)',
                              logx=True, logy=True)
    # Fig. 16: aspect ratio at t_ar
    sphdem.plot.line_plot(os.path.join(out, 'fig16_aspect.png'),
                          [(mus, ar, f'at t = {t_ar * 1e3:.3g} ms', 'ko-')],
                          xlabel='viscosity mu (Pa s)', ylabel='crack aspect ratio (length/opening)',
                          logx=True)
    # notch pressure
    sphdem.plot.line_plot(os.path.join(out, 'notch_pressure.png'),
                          [(r['hist']['time'] * 1e3, r['hist']['pnotch'] / 1e6, f'mu = {mu:g}', '-')
                           for mu, r in zip(mus, res)],
                          xlabel='time (ms)', ylabel='mean fluid pressure in the notch (MPa)',
                          markers=False)
    # Fig. 12: a sequence of one run; Fig. 13: lowest and highest mu at t_ar
    ks = int(np.argmin(np.abs(np.log(np.array(mus) / (a.snap_mu or mus[len(mus) // 2])))))
    fr = res[ks]['frames']
    pick = sorted(set(np.linspace(0, len(fr) - 1, 6).round().astype(int)))
    dt = res[ks]['t_aspect'] / max(fr[res[ks]['frame']].timestep, 1)
    panels([fr[k] for k in pick], os.path.join(out, 'fig12_sequence.png'),
           [f'mu = {mus[ks]:g}: {fr[k].timestep * dt * 1e3:.2f} ms' for k in pick], 2.6)
    lo, hi = 0, len(mus) - 1
    panels([res[lo]['frames'][res[lo]['frame']], res[hi]['frames'][res[hi]['frame']]],
           os.path.join(out, 'fig13_compare.png'),
           [f'mu = {mus[lo]:g} at {t_ar * 1e3:.3g} ms', f'mu = {mus[hi]:g} at {t_ar * 1e3:.3g} ms'],
           4.0)

    bad = [f'seed {seed} mu {mu:g}: the run stopped with an ERROR' for mu in failed]
    if a.check_physics:
        for mu, r in zip(mus, res):
            g = r['geometry']
            h = r['hist']
            pre = h['time'] - g['tconf'] <= r['t_first']
            p_pre = float(np.max(h['pnotch'][pre])) if pre.any() else 0.0
            start = r['tip_depth'][0] if len(r['tip_depth']) else float('nan')
            if not np.isfinite(r['t_break']):
                bad.append(f'seed {seed} mu {mu:g}: no break-through')
            if not (start <= 3.0 * g['dx']):
                bad.append(f'seed {seed} mu {mu:g}: first crack tip {start:.3g} m below the '
                           f'notch tip')
            if not (r['t_first'] > 0.0):
                bad.append(f'seed {seed} mu {mu:g}: first break {r["t_first"]:.3g} s, before '
                           f'pumping started')
            if not (r['p_peak'] > g['sigc']):
                bad.append(f'seed {seed} mu {mu:g}: peak notch pressure {r["p_peak"]:.3g} Pa '
                           f'below the confining stress {g["sigc"]:.3g} Pa')
            print(f'seed {seed} mu {mu:g}: crack starts {start * 1e3:.3f} mm below the notch tip '
                  f'{r["t_first"] * 1e3:.4g} ms after the pump started, notch pressure before it '
                  f'{p_pre:.4g} Pa, peak {r["p_peak"]:.4g} Pa, confining {g["sigc"]:.4g} Pa, '
                  f'break-through {r["t_break"] * 1e3:.4g} ms')
    return dict(seed=seed, tbt=tbt, ar=ar, st=st, bad=bad, t_ar=t_ar, kgd=kgd)


def _finish(fig, ax, ylabel, path):
    """The ensemble figures' common axes: log mu, legend, grid; saved at 100 dpi."""
    ax.set_xscale('log')
    ax.set_xlabel('viscosity mu (Pa s)')
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7)
    ax.grid(True, which='both', alpha=0.3)
    fig.tight_layout()
    sphdem.plot.save(fig, path, dpi=100)


def ensemble(out, mus, per):
    """Statistics over the seeds (sphdem.stats): the packing's offset removed by the two-way fit
    ln t = a_seed + b_mu, the effect exp(b) = t(mu)/t(mu_0) for the same packing, the pooled slope
    d ln t / d ln mu and the largest decrease between neighbouring mu in standard errors; for the
    aspect ratio the additive fit AR = a_seed + c_mu, its pooled d AR / d ln mu and largest rise.
    Writes DIR/ensemble.csv, DIR/fig15_ensemble.png and DIR/fig16_ensemble.png."""
    T = np.array([p['tbt'] for p in per])                   # seeds x mus
    A = np.array([p['ar'] for p in per])
    seeds = [p['seed'] for p in per]
    fe = sphdem.fixed_effects(T)
    beta, se = sphdem.pooled_slope(mus, T)
    z, kz = sphdem.largest_decrease(fe)
    se_b = np.sqrt(np.diag(fe['cov']))
    n = np.sum(np.isfinite(T), axis=0)
    # the aspect ratio is 0 for a crack that has not started: the additive fit, not the logarithm
    fa = sphdem.fixed_effects(A, log=False)
    beta_a, se_a = sphdem.pooled_slope(mus, A, log=False)
    za, kza = sphdem.largest_decrease(fa, sign=-1)
    se_fa = np.sqrt(np.diag(fa['cov']))
    na = np.sum(np.isfinite(A), axis=0)
    lines = ['mu,n,effect,effect_se,' + ','.join(f't_break_seed{s}' for s in seeds)
             + ',n_aspect,aspect_effect,aspect_effect_se,'
             + ','.join(f'aspect_seed{s}' for s in seeds)]
    for k, mu in enumerate(mus):
        lines.append(f'{mu:g},{n[k]},{fe["effect"][k]:.4f},{fe["effect"][k] * se_b[k]:.4f},'
                     + ','.join(f'{T[i, k]:.6g}' for i in range(len(seeds)))
                     + f',{na[k]},{fa["effect"][k]:.3f},{se_fa[k]:.3f},'
                     + ','.join(f'{A[i, k]:.4g}' for i in range(len(seeds))))
    sub = ''
    if len(mus) >= 6:
        h = len(mus) // 2
        b1, s1 = sphdem.pooled_slope(mus, T, 0, h)
        b2, s2 = sphdem.pooled_slope(mus, T, h)
        sub = (f'; mu {mus[0]:g}-{mus[h - 1]:g}: {b1:.4f} +- {s1:.4f}, mu {mus[h]:g}-{mus[-1]:g}: '
               f'{b2:.4f} +- {s2:.4f}')
    lines.append(f'# effect = t_break(mu) / t_break(mu {mus[0]:g}) for the same packing (fit ln t '
                 f'= a_seed + b_mu over {int(n.sum())} runs, residual sd of ln t {fe["sigma"]:.4f}, '
                 f'packing offsets ' + ', '.join(f'{o:.3f}' for o in fe['offset'] / fe['offset'][0])
                 + ')')
    lines.append(f'# pooled d ln t_break / d ln mu = {beta:.4f} +- {se:.4f}{sub}; KGD '
                 f'viscosity-dominated 0.25, toughness-dominated 0; per seed: '
                 + ', '.join(f'{p["seed"]}: {p["st"]:.4f}' for p in per))
    kgd = per[0]['kgd']
    if kgd is not None:
        lines.append(f"# KGD at the runs' K_m ({kgd['km'][0]:.3g} to {kgd['km'][-1]:.3g}): d ln t / "
                     f"d ln mu = {kgd['st']:.4f}; pooled SPHDEM - KGD = {beta - kgd['st']:+.4f} "
                     f"({(beta - kgd['st']) / se:+.1f} standard errors)")
    lines.append(f'# largest decrease between neighbouring mu: {z:.2f} standard errors (mu '
                 f'{mus[kz]:g} to {mus[kz + 1]:g})')
    lines.append(f'# aspect ratio at each packing\'s t_ar ('
                 + ', '.join(f'{p["seed"]}: {p["t_ar"] * 1e3:.3f} ms' for p in per)
                 + f'): aspect_effect = AR(mu) - AR(mu {mus[0]:g}) for the same packing (fit AR = '
                 f'a_seed + c_mu over {int(na.sum())} runs, 0 where no crack has started, a '
                 f'crack without measurable opening left out; residual sd {fa["sigma"]:.3f}); '
                 f'pooled d AR / d ln mu = {beta_a:.3f} +- {se_a:.3f}; largest rise between '
                 f'neighbouring mu: {za:.2f} standard errors (mu {mus[kza]:g} to '
                 f'{mus[kza + 1]:g})')
    with open(os.path.join(out, 'ensemble.csv'), 'w') as fh:
        fh.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))
    fig, ax = sphdem.plot.new_figure(5.0, 3.5)
    for p, o in zip(per, fe['offset']):
        ax.plot(mus, p['tbt'] / o, '.', ms=4, alpha=0.7, label=f'seed {p["seed"]} / its offset')
    ax.errorbar(mus, fe['effect'], yerr=fe['effect'] * se_b, fmt='ko-', ms=3, capsize=2,
                label=f'effect of mu (pooled slope {beta:.3f} ± {se:.3f})')
    mref = np.array([mus[0], mus[-1]])
    ax.plot(mref, fe['effect'][-1] * (mref / mus[-1]) ** 0.25, 'b--', label='KGD mu^1/4')
    _finish(fig, ax, f't_break / t_break(mu = {mus[0]:g}), same packing',
            os.path.join(out, 'fig15_ensemble.png'))
    fig, ax = sphdem.plot.new_figure(5.0, 3.5)
    base = float(np.mean(fa['offset']))
    for p, o in zip(per, fa['offset']):
        ax.plot(mus, p['ar'] - o + base, '.', ms=4, alpha=0.7,
                label=f'seed {p["seed"]} at {p["t_ar"] * 1e3:.3f} ms, offset removed')
    ax.errorbar(mus, base + fa['effect'], yerr=se_fa, fmt='ko-', ms=3, capsize=2,
                label=f'effect of mu (d AR / d ln mu {beta_a:.2f} ± {se_a:.2f})')
    _finish(fig, ax, 'crack aspect ratio (length / opening)',
            os.path.join(out, 'fig16_ensemble.png'))
    return dict(fe=fe, beta=beta, se=se, z=z, fa=fa, beta_a=beta_a, se_a=se_a, za=za)


def main():
    a = parse()
    mus = MUS[a.mus] if a.mus in MUS else [float(m) for m in a.mus.split(',')]
    seeds = [int(s) for s in a.seeds.split(',')]
    per = [sweep(a, mus, a.out if len(seeds) == 1 else os.path.join(a.out, f'seed{s}'), s)
           for s in seeds]
    e = ensemble(a.out, mus, per) if len(seeds) > 1 else None
    if e is not None:
        tbt, ar, st = e['fe']['effect'], e['fa']['effect'], e['beta']
    else:
        tbt, ar, st = per[0]['tbt'], per[0]['ar'], per[0]['st']
    bad = [b for p in per for b in p['bad']]
    if a.check_physics:
        if bad:
            print('check-physics FAILED: ' + '; '.join(bad))
            sys.exit(1)
        print('check-physics: every run starts its crack at the notch after the pump started, '
              'exceeds the confining stress and breaks through')
    fails = []
    if a.check:
        okt = bool(np.all(np.diff(tbt) >= 0)) and bool(np.all(np.isfinite(tbt)))
        oka = bool(np.all(np.diff(ar) <= 0))
        what = (f'break-through times {np.round(tbt * 1e3, 4).tolist()} ms' if e is None else
                f'break-through time effects {np.round(tbt, 4).tolist()}')
        print(f'check: {what} for mu {mus}: '
              f'{"non-decreasing" if okt else "NOT non-decreasing"}; exponent {st:.4f}')
        print(f'check: aspect ratios {np.round(ar, 3).tolist()}: '
              f'{"non-increasing" if oka else "NOT non-increasing"}')
        if not (okt and oka):
            fails.append('check')
    if a.check_trend:
        if e is None:
            print('check-trend needs at least two seeds')
            sys.exit(2)
        okb = 0.0 <= e['beta'] <= 0.25 and e['beta'] > 2.0 * e['se']
        okz = e['z'] < 2.0
        print(f'check-trend: pooled d ln t_break / d ln mu = {e["beta"]:.4f} +- {e["se"]:.4f}: '
              f'{"in [0, 0.25] and above 2 standard errors" if okb else "NOT in [0, 0.25] above 2 standard errors"}; '
              f'largest decrease between neighbouring mu {e["z"]:.2f} standard errors: '
              f'{"below 2" if okz else "NOT below 2"}')
        # "does not increase": no rise by more than 2 standard errors, overall or between
        # neighbours; whether the fall itself is significant is reported, not asserted (the
        # reduced sweep's 9 runs are too few to show it, the full sweep's 36 show it)
        oka = e['beta_a'] < 2.0 * e['se_a']
        okr = e['za'] < 2.0
        falls = e['beta_a'] < -2.0 * e['se_a']
        print(f'check-trend: pooled d AR / d ln mu = {e["beta_a"]:.3f} +- {e["se_a"]:.3f}: '
              f'{"not above 0 by 2 standard errors" if oka else "NOT below 2 standard errors above 0"} '
              f'({"a fall by more than 2 standard errors" if falls else "no significant fall"}); '
              f'largest rise between neighbouring mu {e["za"]:.2f} standard errors: '
              f'{"below 2" if okr else "NOT below 2"}')
        if not (okb and okz and oka and okr):
            fails.append('check-trend')
    if fails:
        sys.exit(1)


if __name__ == '__main__':
    main()
