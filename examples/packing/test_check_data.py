#!/usr/bin/env python3
"""check_data.py on synthetic packings with known answers: a slightly compressed hex lattice is
jammed (z = 6) and relaxed (no net force inside); the same lattice with every tenth disk
displaced by 1% of its radius is not relaxed; a dilute random set is not jammed (z < 4). In 3D:
a slightly compressed simple cubic lattice has z = 6 exactly and no net force inside, and the
same lattice shaken does (the numbers, not the verdict: its porosity, 1 - pi/6, lies at the edge
of the range of a random packing); a dilute random set of spheres is not jammed (z < 6)."""
import gzip
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))


def write(path, xy, r):
    """A data file as pk_mode make writes it; xy has 2 columns (2D, z = 0) or 3."""
    lines = ['LAMMPS data file (synthetic)', '', f'{len(r)} atoms', '1 atom types', '',
             '0 1 xlo xhi', '0 1 ylo yhi', '-0.5 0.5 zlo zhi', '', 'Atoms # hybrid', '']
    xyz = np.column_stack([xy, np.zeros(len(xy))]) if xy.shape[1] == 2 else xy
    lines += [f'{n + 1} 1 {x!r} {y!r} {z!r} {2 * rr!r} 1 0 0 1 0 0 0' for n, ((x, y, z), rr) in
              enumerate(zip(xyz, r))]
    lines += ['', 'Velocities', ''] + [f'{n + 1} 0 0 0 0 0 0' for n in range(len(r))]
    lines += ['', 'pk_exact # d_pk_r d_pk_m', ''] + [f'{n + 1} {rr!r} 1' for n, rr in enumerate(r)]
    with gzip.open(path, 'wt') as fh:
        fh.write('\n'.join(lines) + '\n')


def check(path, numbers=False):
    p = subprocess.run([sys.executable, os.path.join(HERE, 'check_data.py'), path],
                       capture_output=True, text=True)
    print(p.stdout.strip())
    if numbers:       # (z, rms of the net force)
        w = p.stdout.split()
        return float(w[w.index('z') + 1]), float(w[w.index('rms') + 1].rstrip(','))
    return p.returncode == 0


def main():
    a, nx, ny = 1.0, 30, 30
    xy = np.array([((i + 0.5 * (j % 2)) * a, j * a * np.sqrt(3) / 2) for j in range(ny)
                   for i in range(nx)])
    r = np.full(len(xy), 0.5 * a * 1.002)    # 0.2% overlaps
    results = {}
    with tempfile.TemporaryDirectory() as d:
        write(os.path.join(d, 'lattice.data.gz'), xy, r)
        results['lattice'] = check(os.path.join(d, 'lattice.data.gz'))
        shaken = xy.copy()
        shaken[::10, 0] += 0.01 * r[::10]
        write(os.path.join(d, 'shaken.data.gz'), shaken, r)
        results['shaken'] = check(os.path.join(d, 'shaken.data.gz'))
        rng = np.random.default_rng(1)
        loose = rng.uniform(0, 60, size=(400, 2))
        write(os.path.join(d, 'loose.data.gz'), loose, np.full(400, 0.5))
        results['loose'] = check(os.path.join(d, 'loose.data.gz'))
        n = 10
        sc = np.array([(i, j, k) for i in range(n) for j in range(n) for k in range(n)], float)
        rs = np.full(len(sc), 0.5 * 1.002)
        write(os.path.join(d, 'sc.data.gz'), sc, rs)
        z, rms = check(os.path.join(d, 'sc.data.gz'), numbers=True)
        results['sc3d'] = abs(z - 6.0) < 1e-9 and rms < 1e-9
        shaken = sc.copy()
        shaken[::7, 0] += 0.01 * rs[::7]      # a stride that meets the interior
        write(os.path.join(d, 'sc_shaken.data.gz'), shaken, rs)
        z, rms = check(os.path.join(d, 'sc_shaken.data.gz'), numbers=True)
        results['sc3d_shaken'] = rms > 0.05
        loose = rng.uniform(0, 30, size=(400, 3))
        write(os.path.join(d, 'loose3d.data.gz'), loose, np.full(400, 0.5))
        results['loose3d'] = check(os.path.join(d, 'loose3d.data.gz'))
    expect = {'lattice': True, 'shaken': False, 'loose': False, 'sc3d': True, 'sc3d_shaken': True,
              'loose3d': False}
    bad = [k for k in expect if results[k] != expect[k]]
    print('FAIL: ' + ', '.join(bad) if bad else f'all {len(expect)} verdicts as expected')
    sys.exit(1 if bad else 0)


if __name__ == '__main__':
    main()
