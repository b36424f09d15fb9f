#!/usr/bin/env python3
"""Run in.calibration's tests on several packings and print the material table (calibrate.py).

    run_calibration.py --out DIR [--seeds 2013,1,2] [--cracks 1.25,2.5,3.75] [--ntr 20]
                       [--jobs 2] [--lmp build/lmp] [--matfile FILE] [--extra-var NAME=VALUE ...] [--check]

For each seed: the uniaxial and the biaxial test and one crack test per half-length (mm). A
missing packing file is made first, once, on one rank (-var pk_mode make). The deck is copied
into DIR before the runs start, so that editing it meanwhile does not change them (LAMMPS reads
a deck as it runs). Writes DIR/calibration.csv and prints calibrate.py's table.
"""
import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, '..', '..'))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, 'python'))
import calibrate  # noqa: E402
from sphdem import frozen_copy, run_deck, run_many  # noqa: E402

SRCDIR = ('-var', 'srcdir', HERE)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', required=True)
    ap.add_argument('--seeds', default='2013,1,2')
    ap.add_argument('--cracks', default='1.25,2.5,3.75')
    ap.add_argument('--tests', default='uniaxial,biaxial,crack')
    ap.add_argument('--ntr', default='20')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--lmp', default=os.path.join(ROOT, 'build', 'lmp'))
    ap.add_argument('--matfile', default=None)
    ap.add_argument('--extra-var', action='append', default=[])
    ap.add_argument('--check', action='store_true', help="calibrate.py --check on the runs")
    args = ap.parse_args()
    out = os.path.abspath(args.out)
    deck = frozen_copy(os.path.join(HERE, 'in.calibration'), out)
    base = {'ntr': args.ntr}
    if args.matfile:
        base['matfile'] = os.path.abspath(args.matfile)
    for kv in args.extra_var:
        k, v = kv.split('=', 1)
        base[k] = v
    seeds = [int(s) for s in args.seeds.split(',')]
    tests = args.tests.split(',')
    # packings first (one rank each, serial: the file must exist before its runs)
    for s in seeds:
        pk = os.path.join(ROOT, 'examples', 'packing', 'data', f'calibration_W15_H30_res1_seed{s}.data.gz')
        if 'pkfile' not in base and not os.path.exists(pk):
            print(f'making the packing of seed {s}', flush=True)
            run_deck(args.lmp, deck, out, f'make_s{s}', dict(base, seed=s, pk_mode='make'), SRCDIR)
    jobs = []
    for s in seeds:
        if 'uniaxial' in tests:
            jobs.append((f'uniaxial_s{s}', dict(base, seed=s, test='uniaxial')))
        if 'biaxial' in tests:
            jobs.append((f'biaxial_s{s}', dict(base, seed=s, test='biaxial')))
        if 'crack' in tests:
            for a in args.cracks.split(','):
                jobs.append((f'crack_a{a}_s{s}', dict(base, seed=s, test='crack', a=float(a) * 1e-3)))
    t0 = time.time()
    for tag, dt in run_many(args.lmp, deck, out, jobs, args.jobs, SRCDIR):
        print(f'{tag}: {dt:.1f} s', flush=True)
    print(f'{len(jobs)} runs in {time.time() - t0:.0f} s ({args.jobs} at a time)')
    calibrate.main([out, '--csv', os.path.join(out, 'calibration.csv')] + (['--check'] if args.check else []))


if __name__ == '__main__':
    main()
