#!/usr/bin/env python3
"""Tutorial 1: a coupled SPH-DEM scene built, run and inspected entirely from Python.

A small fluid column (SPH, type 1) rests under gravity on a bonded DEM plate (type 2, triangular
lattice, pair dem/latticebond) that lies on a fixed fix wall/dem wall; periodic sideways. Fluid
and plate meet by DEM-type coupling (pair sph-dem/coupled ... dem), as in
examples/column_on_plate. Nothing is read from an input file: the scene is a string of LAMMPS
commands passed to ``lmp.commands_string()``, the run is ``lmp.command('run ...')``, and the
results come back as numpy arrays that view LAMMPS's own memory:

* SPH density:           ``lmp.numpy.extract_atom('rho')``
* SPH pressure:          ``fix pp fluid pair 1 sph-dem/coupled pressure 0``, then
                         ``lmp.numpy.extract_fix('pp', LMP_STYLE_ATOM, LMP_TYPE_VECTOR)``
* DEM bonds per atom:    ``fix nb all pair 1 dem/latticebond nbond 0``, the same way
* intact/broken bonds:   ``compute cb all pair dem/latticebond`` (global vector of 2),
                         ``lmp.numpy.extract_compute('cb', LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)``
* a fix's global vector: ``lmp.extract_fix('wall', LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 1)`` (the
                         wall's load, f_wall[2]; indices from 0). ``lmp.get_thermo()`` knows only
                         LAMMPS's built-in keywords (step, time, pe, ...): for f_/c_/v_ keywords
                         it returns 0. ``lmp.last_thermo()`` has every column of the last thermo
                         line.

The bond log the pair style writes (``bondlog bonds.dat``, in the working directory) is read
back with the sphdem analysis package and cross-checked against the in-memory counts.

The script asserts simple physics and exits non-zero if any check fails: mean fluid density
within 1% of rho0, the time-averaged pressure gradient of the column within 10% of rho0 g, 1 to 6
bonds per plate atom (a triangular lattice; mean 14/3 for three periodic rows) and none on the
fluid, intact + broken bonds = bonds formed, the plate in one piece, the wall carrying the weight
of plate + fluid within 5% on average, no NaN anywhere.

    . build/env.sh
    /usr/bin/python3 python/tutorials/tutorial_scene.py [--N 12] [--nx 8] [--tend 0.02]
"""
import argparse
import os
import sys

import numpy as np
from lammps import LMP_STYLE_ATOM, LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, LMP_TYPE_VECTOR, lammps

HERE = os.path.dirname(os.path.realpath(__file__))
sys.path.insert(0, os.path.join(HERE, '..'))          # the sphdem package, if not on PYTHONPATH
import sphdem  # noqa: E402

SCENE = """
variable        N      equal {N}
variable        nx     equal {nx}
variable        H      equal 1.0e-3
variable        rho0   equal 1000.0
variable        g      equal 9.81
variable        mu     equal 1.0e-3
variable        dx     equal ${{H}}/${{N}}
variable        dy     equal sqrt(3)/2*${{dx}}
variable        c0     equal 20*sqrt(${{g}}*${{H}})
variable        B      equal ${{rho0}}*${{c0}}*${{c0}}/7
variable        yp     equal 3*${{dy}}

units           si
dimension       2
atom_style      hybrid sphere sph
atom_modify     map array
boundary        p f p
comm_modify     vel yes
neighbor        $(0.3*v_dx) bin
neigh_modify    every 1 delay 0 check yes

region          box block 0 $(v_nx*v_dx) $(-v_yp-2*v_dx) $(v_H+6.5*v_dx) -0.5e-3 0.5e-3
create_box      2 box
lattice         sq ${{dx}} origin 0.5 0.5 0
region          rfluid block INF INF $(0.5*v_dx) $(v_H+0.5*v_dx) INF INF units box
create_atoms    1 region rfluid
lattice         hex ${{dx}} origin 0.25 0.25 0
region          rplate block INF INF $(-v_yp) $(-0.01*v_dy) INF INF units box
create_atoms    2 region rplate
group           fluid type 1
group           plate type 2
set             group all diameter ${{dx}}
set             group fluid mass $(v_rho0*v_dx*v_dx)
set             group plate density/disc 2700
variable        ytop   equal $(bound(fluid,ymax)+0.5*v_dx)
variable        rhoh   atom ${{rho0}}*(1+${{rho0}}*${{g}}*(${{ytop}}-y)/${{B}})^(1/7)
set             group fluid sph/rho v_rhoh
set             group plate sph/rho 0.0

pair_style      hybrid/overlay sph-dem/coupled dem/latticebond damp_bonds yes bondlog bonds.dat
pair_coeff      1 1 sph-dem/coupled ${{rho0}} ${{c0}} ${{mu}} ${{dx}}
pair_coeff      1 2 sph-dem/coupled dem 1e7 zeta 0.5
pair_coeff      2 2 dem/latticebond 1e9 0.5 zeta 0.5
reset_atoms     id sort yes

fix             grav all gravity ${{g}} vector 0 -1 0
fix             flow fluid sph/predcorr
fix             dem plate nve
variable        yw     equal $(bound(plate,ymin)-0.5*v_dx)
fix             wall plate wall/dem $(1e9*v_dx) ylo ${{yw}}
variable        dtc    equal 0.2*${{dx}}/${{c0}}
variable        dtd    equal 0.1*sqrt($(mass(plate)/count(plate))/(1e9*v_dx))
timestep        $((v_dtc<v_dtd)*v_dtc+(v_dtc>=v_dtd)*v_dtd)

variable        nhalf  equal round({tend}/dt/2)
variable        nstep  equal 2*${{nhalf}}

# per-atom outputs of our pair styles, through fix pair (updated every step), the pressure and
# the wall load also averaged over the second half of the run (the column rings acoustically)
fix             pp fluid pair 1 sph-dem/coupled pressure 0
fix             nb all pair 1 dem/latticebond nbond 0
fix             pavg fluid ave/atom 1 ${{nhalf}} ${{nstep}} f_pp
fix             lavg all ave/time 1 ${{nhalf}} ${{nstep}} f_wall[2]
compute         cb all pair dem/latticebond
variable        wtot   equal mass(all)*${{g}}
thermo_style    custom step time f_wall[2] c_cb[1] c_cb[2]
thermo          1000
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--N', type=int, default=12, help='fluid particles over the column height')
    ap.add_argument('--nx', type=int, default=8, help='fluid particles across')
    ap.add_argument('--tend', type=float, default=0.02, help='run time (s); ~40 acoustic times')
    a = ap.parse_args()

    lmp = lammps(cmdargs=['-nocite', '-log', 'none', '-screen', 'none'])
    for style, name in [('pair', 'sph-dem/coupled'), ('pair', 'dem/latticebond'),
                        ('fix', 'sph/predcorr'), ('fix', 'wall/dem')]:
        if not lmp.has_style(style, name):
            sys.exit(f'{style} style {name} not found: source build/env.sh so that LAMMPS finds '
                     'the SPHDEM plugin')
    lmp.commands_string(SCENE.format(N=a.N, nx=a.nx, tend=a.tend))
    nstep = int(lmp.extract_variable('nstep'))
    lmp.command(f'run {nstep}')

    # --- per-atom data, as numpy views of LAMMPS's arrays (this process owns every atom) ---
    nlocal = lmp.extract_global('nlocal')
    typ = lmp.numpy.extract_atom('type')[:nlocal]
    y = lmp.numpy.extract_atom('x')[:nlocal, 1]
    rho = lmp.numpy.extract_atom('rho')[:nlocal]
    p = lmp.numpy.extract_fix('pp', LMP_STYLE_ATOM, LMP_TYPE_VECTOR)[:nlocal]
    pavg = lmp.numpy.extract_fix('pavg', LMP_STYLE_ATOM, LMP_TYPE_VECTOR)[:nlocal]
    nbond = lmp.numpy.extract_fix('nb', LMP_STYLE_ATOM, LMP_TYPE_VECTOR)[:nlocal]
    cb = lmp.numpy.extract_compute('cb', LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
    intact, broken = int(cb[0]), int(cb[1])
    load_now = lmp.extract_fix('wall', LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR, 1)   # f_wall[2] now
    load = lmp.extract_fix('lavg', LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)   # its time average
    weight = lmp.extract_variable('wtot')                      # an equal-style variable
    time = lmp.get_thermo('time')                              # a built-in thermo keyword
    thermo = lmp.last_thermo()                                 # the last thermo line, a dict
    g, rho0, dx = 9.81, 1000.0, 1.0e-3 / a.N
    fluid, plate = typ == 1, typ == 2

    # time-averaged pressure gradient of the column's interior (3 dx from the free surface and
    # the plate), as examples/column_on_plate/check_column.py
    ytop, ybot = y[fluid].max(), y[fluid].min()
    inner = fluid & (y > ybot + 3 * dx) & (y < ytop - 3 * dx)
    slope = np.polyfit(y[inner], pavg[inner], 1)[0]

    # --- the same bonds, from the bond log, through the analysis package ---
    formed = sphdem.read_bondlog('bonds.dat')
    plate_ids = lmp.numpy.extract_atom('id')[:nlocal][plate]
    nclust, sizes = sphdem.count_clusters(plate_ids, formed['bonds'])

    print(f'scene: {int(fluid.sum())} SPH + {int(plate.sum())} DEM particles, '
          f'{nstep} steps to t = {time:.4g} s')
    print(f'density  rho: mean {rho[fluid].mean():.3f}, min {rho[fluid].min():.3f}, '
          f'max {rho[fluid].max():.3f} kg/m^3 (rho0 {rho0:g})')
    print(f'pressure p:   mean {p[fluid].mean():.4g} Pa, max {p[fluid].max():.4g} Pa now; '
          f'time-averaged interior dp/dy {slope:.5g} Pa/m (-rho0 g = {-rho0 * g:.5g})')
    print(f'bonds: intact {intact}, broken {broken}; per plate atom {nbond[plate].min():g}..'
          f'{nbond[plate].max():g} (mean {nbond[plate].mean():.3f}); bond log {len(formed["bonds"])} '
          f'bonds formed at step {formed["step"]}, plate in {nclust} cluster(s)')
    print(f'wall load {load_now:.5g} N/m now, {load:.5g} N/m averaged; weight {weight:.5g} N/m')
    print('last thermo line: ' + ', '.join(f'{k} {v:.6g}' for k, v in thermo.items()))

    checks = [
        ('no NaN in rho, p, nbond', all(np.all(np.isfinite(v)) for v in (rho, p, pavg, nbond))),
        ('mean fluid density within 1% of rho0', abs(rho[fluid].mean() / rho0 - 1) < 0.01),
        ('time-averaged pressure gradient within 10% of -rho0 g', abs(slope / (-rho0 * g) - 1) < 0.10),
        ('plate atoms have 1..6 bonds (triangular lattice), fluid none',
         nbond[plate].min() >= 1 and nbond[plate].max() <= 6 and np.all(nbond[fluid] == 0)),
        # three periodic rows: 4 bonds in the outer rows, 6 in the middle one
        ('mean bonds per plate atom = 14/3', abs(nbond[plate].mean() - 14 / 3) < 1e-12),
        ('intact bonds = sum(nbond)/2', 2 * intact == int(round(nbond.sum()))),
        ('intact + broken = bonds in the bond log', intact + broken == len(formed['bonds'])),
        ('last thermo line agrees with the compute', thermo['c_cb[1]'] == intact),
        ('the plate is one piece', nclust == 1),
        ('the wall carries the weight within 5% (time average)', abs(load / weight - 1) < 0.05),
    ]
    lmp.close()
    failed = [name for name, ok in checks if not ok]
    for name, ok in checks:
        print(f'  {"PASS" if ok else "FAIL"}: {name}')
    print(f'{len(checks) - len(failed)} passed, {len(failed)} failed')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
