#!/usr/bin/env python3
"""A generated packing is jammed and relaxed.

    check_packing.py packing_stats.dat

packing_stats.dat (from in.packing): disks, porosity, coordination number z, kinetic energy,
and the loads on the xlo, xhi, ylo, yhi walls. Checks: z within 10% of the isostatic value of
frictionless disks, 2d = 4 (a jammed packing; rattlers lower it a little); opposite walls carry
equal loads within 1% (static equilibrium); porosity within the range of 2D polydisperse
random close packings of disks, 0.10-0.22 (a loose or overlapped packing falls outside).
"""
import sys

n, por, z, ke, lxlo, lxhi, lylo, lyhi = (float(w) for w in open(sys.argv[1]).read().split()[:8])
checks = [
    (f'coordination {z:.3f} within 10% of 4', abs(z - 4.0) <= 0.4),
    (f'wall loads x {lxlo:.5g} / {lxhi:.5g}, y {lylo:.5g} / {lyhi:.5g} balanced within 1%',
     abs(lxlo - lxhi) <= 0.01 * max(lxlo, lxhi) and abs(lylo - lyhi) <= 0.01 * max(lylo, lyhi)),
    (f'porosity {por:.4f} in [0.10, 0.22]', 0.10 <= por <= 0.22),
]
ok = True
for text, good in checks:
    ok &= good
    print(('PASS: ' if good else 'FAIL: ') + text)
print(f'{int(n)} disks, kinetic energy {ke:.3g} J')
print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
sys.exit(0 if ok else 1)
