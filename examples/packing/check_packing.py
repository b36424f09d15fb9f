#!/usr/bin/env python3
"""A generated packing is jammed and relaxed.

    check_packing.py packing_stats.dat            (in.packing, 2D disks)
    check_packing.py packing3d_stats.dat --dim 3  (in.packing_3d, 3D spheres)

The stats file: particles, porosity, coordination number z, kinetic energy, and the loads on the
xlo, xhi, ylo, yhi [, zlo, zhi] walls. Checks: z within 10% of the isostatic value of
frictionless particles, 2d (4 for disks, 6 for spheres: a jammed packing; rattlers lower it, the
bonding tolerance's near contacts raise it a little); opposite walls carry equal loads within 1%
(static equilibrium); the porosity within the range of random packings, 0.10-0.22 for 2D
polydisperse disks and 0.33-0.45 for spheres (random close packing near 0.36, random loose
near 0.45, the wall layers of a small box lowering the volume fraction a few %): a loose or
overlapped packing falls outside.
"""
import argparse
import sys

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('stats')
ap.add_argument('--dim', type=int, choices=[2, 3], default=2)
a = ap.parse_args()
w = [float(x) for x in open(a.stats).read().split()]
n, por, z, ke = w[:4]
loads = w[4:4 + 2 * a.dim]
zi = 2.0 * a.dim
plo, phi = (0.10, 0.22) if a.dim == 2 else (0.33, 0.45)
pairs = [(loads[2 * k], loads[2 * k + 1]) for k in range(a.dim)]
checks = [
    (f'coordination {z:.3f} within 10% of {zi:g}', abs(z - zi) <= 0.1 * zi),
    ('wall loads ' + ', '.join(f'{"xyz"[k]} {lo:.5g} / {hi:.5g}' for k, (lo, hi) in enumerate(pairs)) +
     ' balanced within 1%', all(abs(lo - hi) <= 0.01 * max(lo, hi) for lo, hi in pairs)),
    (f'porosity {por:.4f} in [{plo}, {phi}]', plo <= por <= phi),
]
ok = True
for text, good in checks:
    ok &= good
    print(('PASS: ' if good else 'FAIL: ') + text)
print(f'{int(n)} {"disks" if a.dim == 2 else "spheres"}, kinetic energy {ke:.3g} J')
print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
sys.exit(0 if ok else 1)
