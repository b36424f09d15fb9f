#!/usr/bin/env python3
"""Summary of an ovito_output run, read from the files it wrote; optional checks and snapshot.

Run it in the directory the deck ran in:

    /usr/bin/python3 <repo>/examples/ovito_output/analyse.py [--check] [--png crack.png]

It uses the ``sphdem`` analysis package (``<repo>/python``; found through PYTHONPATH, or next to
this script). ``--png`` draws the last frame (matplotlib). ``--check`` compares the outputs with
one another, each against an independent source, and exits 1 if one disagrees:

* the dump has the named columns the viewers map (id type x y z vx vy vz radius mass rho
  pressure nbond);
* in every frame, the per-particle bond counts (nbond) add up to twice the bonds that the bond
  log minus the break log leave intact at that step;
* the last thermo values (thermo_last.ovito_output, from fix sph/predcorr, compute pair
  dem/latticebond and fix wall/dem) against the last dump frame: fluid mass = sum of the fluid's
  masses, fluid kinetic energy = sum 1/2 m v^2, density error = max |rho/rho0 - 1|, largest
  speed = max |v|, intact and broken bonds = the logs, floor position = the plate's lowest
  particle at the start less one radius (the floor does not move).
"""
import argparse
import os
import sys

import numpy as np

try:
    import sphdem
except ImportError:    # not on PYTHONPATH: the package of this repository
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..',
                                    'python'))
    import sphdem

RHO0 = 1000.0    # the fluid's rho0 in the deck (kg/m^3)
COLUMNS = ['id', 'type', 'x', 'y', 'z', 'vx', 'vy', 'vz', 'radius', 'mass', 'rho', 'pressure',
           'nbond']
THERMO = ['step', 'fluid_mass', 'fluid_ke', 'rho_err', 'vmax', 'bonds', 'broken', 'floor_y',
          'floor_load']


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--check', action='store_true', help='check the outputs against each other')
    ap.add_argument('--png', help='draw the last frame into this PNG file')
    ap.add_argument('--dir', default='.', help='where the run wrote its files (default: here)')
    a = ap.parse_args()
    path = lambda name: os.path.join(a.dir, name)

    frames = [f.sorted('id') for f in sphdem.read_dump(path('dump.ovito_output'))]
    first, last = frames[0], frames[-1]
    bondlog = sphdem.read_bondlog(path('bonds.ovito_output'))
    breaks = sphdem.read_breaklog(path('breaks.ovito_output'))
    fluid = last.select(last['type'] == 1)
    plate = last.select(last['type'] == 2)
    intact = sphdem.intact_bonds(bondlog, breaks, step=last.timestep)
    pieces, sizes = sphdem.count_clusters(plate['id'], intact, min_size=1)
    speed = np.sqrt(fluid['vx'] ** 2 + fluid['vy'] ** 2 + fluid['vz'] ** 2)

    print(f'{len(frames)} frames, steps {first.timestep}..{last.timestep}, '
          f't = {last.time:.4g} s; columns: {" ".join(last.columns)}')
    print(f'fluid: {len(fluid)} particles, mass {fluid["mass"].sum():.6g} kg/m, largest '
          f'|rho/rho0 - 1| {np.max(np.abs(fluid["rho"] / RHO0 - 1)):.4g}, pressure '
          f'{fluid["pressure"].min():.4g} to {fluid["pressure"].max():.4g} Pa, largest speed '
          f'{speed.max():.4g} m/s')
    print(f'plate: {len(plate)} particles, {len(bondlog["bonds"])} bonds formed, '
          f'{len(breaks["step"])} broken, {len(intact)} intact; {pieces} piece(s) of sizes '
          f'{list(sizes)}')
    if len(breaks['step']):
        print(f'breaks: first at t = {breaks["time"][0]:.4g} s, at x = '
              f'{breaks["x"].min() * 1e3:.3f} to {breaks["x"].max() * 1e3:.3f} mm')
    below = int(np.sum(fluid['y'] < plate['y'].max()))
    print(f'fluid particles below the top of the plate (in the crack): {below}')

    if a.png:
        from sphdem import plot
        plot.snapshot(last, a.png, dem_types=[2], sph_types=[1], ref=first,
                      title=f't = {last.time * 1e3:.2f} ms: plate coloured by x displacement')
        print(f'wrote {a.png}')

    if not a.check:
        return 0
    failed = []

    def check(name, ok, detail=''):
        print(f'{"ok  " if ok else "FAIL"} {name}{": " + detail if detail else ""}')
        if not ok:
            failed.append(name)

    def close(a_, b_, rtol=1e-8, atol=0.0):
        return bool(abs(a_ - b_) <= atol + rtol * abs(b_))

    check('dump columns', last.columns == COLUMNS, ' '.join(last.columns))
    bad = [f.timestep for f in frames
           if int(f['nbond'].sum()) != 2 * len(sphdem.intact_bonds(bondlog, breaks,
                                                                 step=f.timestep))]
    check('nbond column = bond log - break log, every frame', not bad,
          f'{len(frames)} frames' + (f', differ at steps {bad}' if bad else ''))

    with open(path('thermo_last.ovito_output')) as fh:
        t = dict(zip(THERMO, (float(v) for v in fh.read().split())))
    check('thermo_last is the last dump frame', int(t['step']) == last.timestep,
          f'step {int(t["step"])} vs {last.timestep}')
    m = fluid['mass']
    ke = 0.5 * np.sum(m * speed ** 2)
    derr = float(np.max(np.abs(fluid['rho'] / RHO0 - 1)))
    # the dump writes 10 significant digits
    check('fluid mass = sum of masses', close(t['fluid_mass'], m.sum()),
          f'{t["fluid_mass"]:.10g} vs {m.sum():.10g}')
    check('fluid kinetic energy = sum 1/2 m v^2', close(t['fluid_ke'], ke, 1e-7),
          f'{t["fluid_ke"]:.10g} vs {ke:.10g}')
    check('density error = max |rho/rho0 - 1|', close(t['rho_err'], derr, 1e-6),
          f'{t["rho_err"]:.10g} vs {derr:.10g}')
    check('largest speed = max |v|', close(t['vmax'], speed.max(), 1e-8),
          f'{t["vmax"]:.10g} vs {speed.max():.10g}')
    check('intact bonds = logs', int(t['bonds']) == len(intact),
          f'{int(t["bonds"])} vs {len(intact)}')
    check('broken bonds = break log', int(t['broken']) == len(breaks['step']),
          f'{int(t["broken"])} vs {len(breaks["step"])}')
    p0 = first.select(first['type'] == 2)
    y0 = float(p0['y'].min() - p0['radius'][np.argmin(p0['y'])])
    check('floor position', close(t['floor_y'], y0, 1e-8), f'{t["floor_y"]:.10g} vs {y0:.10g}')
    check('floor carries a load', t['floor_load'] > 0.0, f'{t["floor_load"]:.6g} N/m')
    check('bonds broke', len(breaks['step']) > 0,
          f'{len(breaks["step"])} breaks, {pieces} piece(s) of plate')
    print(f'{len(failed)} failed' if failed else 'all checks passed')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
