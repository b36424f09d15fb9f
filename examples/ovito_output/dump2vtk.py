#!/usr/bin/env python3
"""Convert a LAMMPS text dump (dump custom) into VTK XML PolyData files for ParaView.

    /usr/bin/python3 dump2vtk.py [dump.ovito_output] [--out vtk/ovito_output]

writes one ``<out>_NNNN.vtp`` per frame (ASCII, every particle a vertex) and ``<out>.pvd``, the
collection that gives ParaView the simulation time of every frame. Open the .pvd in ParaView.
Every dump column except x y z becomes a point array of the same name; vx vy vz also become the
3-component array ``velocity``. In ParaView, show the points with the *Point Gaussian*
representation and scale them by the ``radius`` array (see README.md).

Uses the ``sphdem`` package (``<repo>/python``: PYTHONPATH, or next to this script) and numpy
only; no VTK installation is needed to write the files.
"""
import argparse
import os
import sys

import numpy as np

try:
    import sphdem
except ImportError:
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..',
                                    'python'))
    import sphdem

INT_COLUMNS = ('id', 'type', 'nbond', 'mol', 'proc', 'ix', 'iy', 'iz')


def data_array(name, values, ncomp=1, integer=None):
    values = np.asarray(values)
    if integer is None:
        integer = name in INT_COLUMNS
    if integer:
        vtype, text = 'Int64', ' '.join(str(int(v)) for v in np.rint(values).ravel())
    else:
        vtype, text = 'Float64', ' '.join(f'{v:.10g}' for v in values.ravel())
    comp = f' NumberOfComponents="{ncomp}"' if ncomp > 1 else ''
    return (f'        <DataArray type="{vtype}" Name="{name}"{comp} format="ascii">\n'
            f'          {text}\n        </DataArray>\n')


def write_vtp(frame, path):
    n = len(frame)
    pts = np.column_stack([frame['x'], frame['y'],
                           frame['z'] if 'z' in frame else np.zeros(n)])
    arrays = [c for c in frame.columns if c not in ('x', 'y', 'z')]
    with open(path, 'w') as fh:
        fh.write('<?xml version="1.0"?>\n'
                 '<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n'
                 '  <PolyData>\n'
                 f'    <Piece NumberOfPoints="{n}" NumberOfVerts="{n}" NumberOfLines="0" '
                 'NumberOfStrips="0" NumberOfPolys="0">\n')
        fh.write('      <PointData>\n')
        for c in arrays:
            fh.write(data_array(c, frame[c]))
        if all(c in frame for c in ('vx', 'vy', 'vz')):
            fh.write(data_array('velocity',
                                np.column_stack([frame['vx'], frame['vy'], frame['vz']]), 3))
        fh.write('      </PointData>\n')
        fh.write('      <Points>\n' + data_array('Points', pts, 3) + '      </Points>\n')
        fh.write('      <Verts>\n'
                 + data_array('connectivity', np.arange(n), integer=True)
                 + data_array('offsets', np.arange(1, n + 1), integer=True)
                 + '      </Verts>\n')
        fh.write('    </Piece>\n  </PolyData>\n</VTKFile>\n')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('dump', nargs='?', default='dump.ovito_output')
    ap.add_argument('--out', default=os.path.join('vtk', 'ovito_output'),
                    help='prefix of the output files (default: vtk/ovito_output)')
    a = ap.parse_args()
    d = os.path.dirname(a.out)
    if d:
        os.makedirs(d, exist_ok=True)
    entries = []
    for k, f in enumerate(sphdem.iter_dump(a.dump)):
        path = f'{a.out}_{k:04d}.vtp'
        write_vtp(f, path)
        t = f.time if f.time is not None else float(f.timestep)
        entries.append((t, os.path.basename(path)))
    with open(a.out + '.pvd', 'w') as fh:
        fh.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                 '  <Collection>\n')
        for t, name in entries:
            fh.write(f'    <DataSet timestep="{t:.10g}" part="0" file="{name}"/>\n')
        fh.write('  </Collection>\n</VTKFile>\n')
    print(f'wrote {len(entries)} frames: {a.out}_0000.vtp ... and {a.out}.pvd (open it in '
          f'ParaView)')


if __name__ == '__main__':
    sys.exit(main())
