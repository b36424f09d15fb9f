#!/usr/bin/env python3
"""LAMMPS's Python module, as set up by build/env.sh, finds liblammps and the SPHDEM styles,
and gives numpy access to the SPH density of a tiny scene."""
import sys

import lammps

L = lammps.lammps(cmdargs=['-nocite', '-log', 'none', '-screen', 'none'])
ok = True
for style, name in [('pair', 'sph/quintic/viscous'), ('fix', 'sph/predcorr')]:
    found = L.has_style(style, name)
    print(f'{style} {name}: {"found" if found else "MISSING"}')
    ok &= bool(found)
L.commands_string("""
units si
dimension 2
atom_style sph
region box block 0 1e-3 0 1e-3 -1e-4 1e-4
create_box 1 box
lattice sq 1e-4 origin 0.5 0.5 0
create_atoms 1 box
mass 1 1e-5
set group all sph/rho 1000
""")
rho = L.numpy.extract_atom('rho')
n = L.get_natoms()
print(f'atoms {n}, rho min/max {rho.min()} {rho.max()}')
ok &= (n == 100 and abs(rho.min() - 1000) < 1e-12 and abs(rho.max() - 1000) < 1e-12)
L.close()
print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
sys.exit(0 if ok else 1)
