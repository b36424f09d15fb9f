#!/usr/bin/env python3
"""Boudin count of one boudinage run (KAU13 sec. 4), from its dump, bond log and break log.

    analyse.py RUNDIR [--min-size N] [--csv out.csv]

A boudin is a connected cluster of the layer (type 2) through intact bonds (the bonds formed,
bonds.dat, less those broken by the frame's step, breaks.dat); fragments of fewer than
--min-size particles are ignored. For every dump frame: step, time, the wall strains
eps_xx = W/W0 - 1 and eps_yy = 1 - H/H0 (engineering, from bd_history.dat), the broken bonds and
the boudin count. Uses the sphdem package (python/sphdem).
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
import sphdem  # noqa: E402

LAYER_TYPE = 2


def strains(hist):
    """eps_xx, eps_yy (engineering) and step of every history row."""
    W = hist['xr'] - hist['xl']
    H = hist['yt'] - hist['yb']
    return hist['step'], W / W[0] - 1.0, 1.0 - H / H[0]


def analyse(rundir, min_size=5):
    """Rows (dicts) per dump frame: step, time, exx, eyy, broken, boudins, sizes."""
    hist = sphdem.read_history(os.path.join(rundir, 'bd_history.dat'))
    bonds = sphdem.read_bondlog(os.path.join(rundir, 'bonds.dat'))
    breaks = sphdem.read_breaklog(os.path.join(rundir, 'breaks.dat'))
    hstep, exx, eyy = strains(hist)
    rows = []
    for f in sphdem.iter_dump(os.path.join(rundir, 'dump.boudinage')):
        ids = np.asarray(f['id'])[np.asarray(f['type']) == LAYER_TYPE]
        intact = sphdem.intact_bonds(bonds, breaks, step=f.timestep)
        n, sizes = sphdem.count_clusters(ids, intact, min_size=min_size)
        rows.append(dict(step=f.timestep, time=float(np.interp(f.timestep, hstep, hist['time'])),
                         exx=float(np.interp(f.timestep, hstep, exx)),
                         eyy=float(np.interp(f.timestep, hstep, eyy)),
                         broken=int(np.sum(breaks['step'] <= f.timestep)), boudins=n,
                         sizes=' '.join(str(s) for s in sizes)))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rundir')
    ap.add_argument('--min-size', type=int, default=5)
    ap.add_argument('--csv')
    a = ap.parse_args()
    rows = analyse(a.rundir, a.min_size)
    lines = ['step,time,exx,eyy,broken,boudins,sizes']
    lines += [f"{r['step']},{r['time']:.6g},{r['exx']:.4f},{r['eyy']:.4f},{r['broken']},"
              f"{r['boudins']},{r['sizes']}" for r in rows]
    print('\n'.join(lines))
    if a.csv:
        with open(a.csv, 'w') as fh:
            fh.write('\n'.join(lines) + '\n')


if __name__ == '__main__':
    main()
