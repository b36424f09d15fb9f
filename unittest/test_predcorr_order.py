#!/usr/bin/env python3
"""Order of convergence in dt of fix sph/predcorr, measured in LAMMPS (issue 3).

2D Taylor-Green vortex, 32 particles per period, run to t = 2 ms at dt = 8e-5, 4e-5, 2e-5 s
(all below the viscous limit 1.2e-4 s) and at a reference dt = 5e-6 s. The largest velocity
difference against the reference must fall by 4x per halving: observed order in [1.8, 2.3].
"""
import sys

import numpy as np
from lammps import lammps

DECK = """
units si
dimension 2
atom_style sph
boundary p p p
comm_modify vel yes
neighbor 9.375e-6 bin
region box block 0 1e-3 0 1e-3 -5e-4 5e-4
create_box 1 box
lattice sq 3.125e-5 origin 0.5 0.5 0
create_atoms 1 box
mass 1 9.765625e-07
set group all sph/rho 1000
variable vx atom 1e-3*sin(2*PI/1e-3*x)*cos(2*PI/1e-3*y)
variable vy atom -1e-3*cos(2*PI/1e-3*x)*sin(2*PI/1e-3*y)
velocity all set v_vx v_vy 0.0 units box
pair_style sph/quintic/viscous
pair_coeff 1 1 1000 0.01 1e-3 3.125e-5
reset_atoms id sort yes
fix int all sph/predcorr check none
"""


def run(dt):
    L = lammps(cmdargs=['-nocite', '-log', 'none', '-screen', 'none'])
    L.commands_string(DECK)
    L.command(f'timestep {dt}')
    L.command(f'run {round(2e-3 / dt)}')
    n = L.extract_global('nlocal')
    tag = L.numpy.extract_atom('id')[:n]
    v = L.numpy.extract_atom('v')[:n, :2].copy()
    out = v[np.argsort(tag)]
    L.close()
    return out


ref = run(5e-6)
errs = []
for dt in (8e-5, 4e-5, 2e-5):
    e = np.abs(run(dt) - ref).max() / 1e-3
    errs.append(e)
    print(f'dt = {dt:.1e} s: largest velocity error / U = {e:.3e}')
orders = [np.log2(errs[k] / errs[k + 1]) for k in range(2)]
print('observed orders:', ' '.join(f'{o:.3f}' for o in orders))
ok = all(1.8 <= o <= 2.3 for o in orders)
print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
sys.exit(0 if ok else 1)
