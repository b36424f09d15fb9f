#!/usr/bin/python3
"""Break-through times of two hydrofracture sweeps, packing by packing (issue 21).

    compare_sweeps.py RUN REF [--seeds 2013,1,2] [--check]

RUN and REF are sweep outputs: a directory with seedS/hydrofracture.csv per seed (sweep.py
--seeds ...), or, for REF, the committed tables (examples/hydrofracture/results, whose files are
paper_sweep_seedS.csv). Per viscosity it prints the break-through time of every seed in both,
the mean over the seeds, and the spread of REF (the standard deviation over its seeds); then
the run-by-run relative change (mean, standard deviation, largest) and the runs of RUN with no
break-through (a run that stopped with an ERROR before it). --check exits 1 unless every run of
RUN broke through and, at every viscosity, the mean of RUN lies within one standard deviation of
REF's packings from REF's mean ("within the packing spread").
"""
import argparse
import csv
import math
import os
import statistics
import sys


def read_sweep(path, seed):
    """{mu: t_break (nan where the run did not break through)} of one seed."""
    for name in (os.path.join(path, f'seed{seed}', 'hydrofracture.csv'),
                 os.path.join(path, f'paper_sweep_seed{seed}.csv')):
        if os.path.exists(name):
            with open(name) as fh:
                rows = [r for r in csv.reader(fh) if r and not r[0].startswith('#')]
            head = rows[0]
            i_mu, i_t = head.index('mu'), head.index('t_break')
            out = {}
            for r in rows[1:]:
                t = float(r[i_t]) if r[i_t] not in ('', 'nan') else math.nan
                out[float(r[i_mu])] = t
            return out
    sys.exit(f'no sweep table for seed {seed} in {path}')


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('run')
    ap.add_argument('ref')
    ap.add_argument('--seeds', default='2013,1,2')
    ap.add_argument('--check', action='store_true')
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(',')]
    run = {s: read_sweep(a.run, s) for s in seeds}
    ref = {s: read_sweep(a.ref, s) for s in seeds}
    mus = sorted(ref[seeds[0]])
    print('mu (Pa s) | t_break (ms) run, seeds ' + ', '.join(map(str, seeds)) +
          ' | ref | mean run | mean ref +- sd | within')
    changes, missing, outside = [], [], []
    for mu in mus:
        tr = [run[s].get(mu, math.nan) for s in seeds]
        tf = [ref[s][mu] for s in seeds]
        missing += [(s, mu) for s, t in zip(seeds, tr) if not math.isfinite(t)]
        changes += [t / f - 1.0 for t, f in zip(tr, tf) if math.isfinite(t) and math.isfinite(f)]
        okr = [t for t in tr if math.isfinite(t)]
        mr = statistics.mean(okr) if okr else math.nan
        mf, sf = statistics.mean(tf), statistics.stdev(tf)
        within = math.isfinite(mr) and abs(mr - mf) <= sf
        if not within:
            outside.append(mu)
        print(f'{mu:g} | ' + ', '.join(f'{t * 1e3:.3f}' for t in tr) + ' | ' +
              ', '.join(f'{t * 1e3:.3f}' for t in tf) +
              f' | {mr * 1e3:.3f} | {mf * 1e3:.3f} +- {sf * 1e3:.3f} | {"yes" if within else "NO"}')
    print(f'run by run: {100 * statistics.mean(changes):+.1f}% +- {100 * statistics.stdev(changes):.1f}% '
          f'(largest {100 * max(changes, key=abs):+.1f}%, {len(changes)} runs)')
    print(f'runs without break-through: {len(missing)}' + (f' {missing}' if missing else ''))
    print(f'viscosities whose mean lies outside the reference packings\' spread: {outside or "none"}')
    if a.check:
        ok = not missing and not outside
        print('PASS' if ok else 'FAIL')
        return 0 if ok else 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
