#!/usr/bin/env python3
"""Application decks on 1 thread, 2 OpenMP threads and 2 MPI ranks (issue 18).

    run_bench.py [--lmp build/lmp] [--reps 3] [--out DIR] [--decks hydrofracture,boudinage,pure_shear]

Runs short versions of the three application decks (hydrofracture at res 2, boudinage at full
resolution, pure shear at N = 40) in every mode, the modes interleaved and each repeated --reps
times, and takes the fastest repetition (the machine's load varies). The time per step is the
sum of LAMMPS's "Loop time" lines over their steps (the runs of a deck, without the set-up).
Writes DIR/app_decks.csv (deck, mode, particles, steps, us per step, particle-steps per second,
speed-up over 1 thread, the Pair and the Modify sections of LAMMPS's timing breakdown per step
(average over the ranks) of the fastest repetition, and the time per step of every
repetition) and prints it. Modify is the fixes: where it does not shrink with threads, the
fixes run serially while the other thread waits. The threads use the /omp variants (-sf omp -pk omp 2):
sph-dem/coupled/omp, dem/latticebond/omp and LAMMPS's own (fix nve/omp); fix sph/predcorr and
fix wall/dem have none.
"""
import argparse
import os
import re
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
EX = os.path.join(HERE, '..', '..')

DECKS = {
    'hydrofracture': ('hydrofracture/in.hydrofracture',
                      ['-var', 'mu', '0.5', '-var', 'res', '2', '-var', 'tmax', '3e-4']),
    'boudinage': ('boudinage/in.boudinage',
                  ['-var', 'mu', '2', '-var', 'nl', '8', '-var', 'strain', '0.05']),
    'pure_shear': ('pure_shear/in.pure_shear',
                   ['-var', 'N', '40', '-var', 'mu', '1000', '-var', 'sdiff', '100', '-var',
                    'strain', '0.01']),
}
MODES = {'1 thread': ([], 1, 1), '2 threads': (['-sf', 'omp', '-pk', 'omp', '2'], 2, 1),
         '2 ranks': ([], 1, 2)}


def run(lmp, deck, args, flags, nthreads, nranks):
    path, dvars = DECKS[deck]
    src = os.path.join(EX, os.path.dirname(path))
    with tempfile.TemporaryDirectory() as d:
        cmd = [lmp, *flags, '-in', os.path.join(EX, path), '-var', 'srcdir', src, *dvars,
               '-log', 'log.lammps', '-screen', 'none']
        if nranks > 1:
            cmd = ['mpiexec', '-np', str(nranks)] + cmd
        env = dict(os.environ, OMP_NUM_THREADS=str(nthreads), OMPI_ALLOW_RUN_AS_ROOT='1',
                   OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
        subprocess.run(cmd, cwd=d, env=env, check=True)
        log = open(os.path.join(d, 'log.lammps')).read()
    loops = re.findall(r'^Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms', log,
                       re.M)
    # the deck's own runs: those after the packing is read (every run here)
    t = sum(float(a) for a, s, n in loops)
    steps = sum(int(s) for a, s, n in loops)
    natoms = int(loops[-1][2])
    sect = {k: sum(float(v) for v in re.findall(rf'^{k} +\| +\S+ +\| +(\S+)', log, re.M))
            for k in ('Pair', 'Modify')}
    return t, steps, natoms, sect


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--lmp', default=os.path.join(EX, '..', 'build', 'lmp'))
    ap.add_argument('--reps', type=int, default=3)
    ap.add_argument('--out', default='.')
    ap.add_argument('--decks', default='hydrofracture,boudinage,pure_shear')
    a = ap.parse_args()
    lmp = os.path.abspath(a.lmp)
    rows = []
    for deck in a.decks.split(','):
        best, allreps = {}, {m: [] for m in MODES}
        for rep in range(a.reps):
            for mode, (flags, nt, nr) in MODES.items():
                t, steps, natoms, sect = run(lmp, deck, None, flags, nt, nr)
                us = 1e6 * t / steps
                allreps[mode].append(us)
                if mode not in best or us < best[mode][0]:
                    best[mode] = (us, steps, natoms, 1e6 * sect['Pair'] / steps,
                                  1e6 * sect['Modify'] / steps)
                print(f'{deck} {mode} rep {rep + 1}: {us:.1f} us/step', flush=True)
        base = best['1 thread'][0]
        for mode, (us, steps, natoms, pair, modify) in best.items():
            rows.append((deck, mode, natoms, steps, us, natoms / us * 1e6, base / us, pair, modify,
                         ' '.join(f'{x:.0f}' for x in allreps[mode])))
    os.makedirs(a.out, exist_ok=True)
    lines = ['deck,mode,particles,steps,us_per_step,particle_steps_per_s,speedup,pair_us,'
             'modify_us,every_rep_us']
    lines += [f'{d},{m},{n},{s},{us:.1f},{ps:.3g},{sp:.2f},{pa:.1f},{mo:.1f},{r}'
              for d, m, n, s, us, ps, sp, pa, mo, r in rows]
    with open(os.path.join(a.out, 'app_decks.csv'), 'w') as fh:
        fh.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


if __name__ == '__main__':
    main()
