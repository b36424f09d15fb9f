#!/usr/bin/env python3
"""Checks of one in.boudinage3d run (issue 20): the walls did what the mode asks, the matrix kept
its density, and the layer's damage is ordered as the mode's extension orders it.

    check_boudinage3d.py RUNDIR --mode biaxial|uniaxial [--bands]

From bd3_history.dat (wall positions and loads) over the second half of the run:
  * servo: every force-controlled lateral wall follows its law: its load exceeds P times its
    current face area (the column's height times the other lateral gap) by its speed over the
    gain, within 2% of the target on average (P and the gain from bd3_meta.dat);
  * mode: biaxial, the x and y extensions agree within 5% of their mean at the end; uniaxial,
    the y walls did not move;
  * matrix: its mean density stays within 2% of its start in every frame (Morris' rule,
    c0^2 = 100 sigma / rho0, keeps density changes near 1%). The column's volume (the three wall
    gaps) is printed, not checked: it also falls as the matrix flows into the pores and necks of
    the damaged layer (the matrix particles inside the layer at the end are printed too).
With --bands, from the dump's last frame (analyse.py): the damage of the layer is ordered in
bands across x (significance sx > 1: p < 0.01 against the same damage shuffled among the
spheres), and across y as well in biaxial extension (sy > 1) but not in uniaxial (sy below sx/2):
one set of necks against two orthogonal sets.
"""
import argparse
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
import analyse  # noqa: E402
import sphdem  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rundir')
    ap.add_argument('--mode', required=True, choices=('biaxial', 'uniaxial'))
    ap.add_argument('--bands', action='store_true')
    a = ap.parse_args()
    meta = open(os.path.join(a.rundir, 'bd3_meta.dat')).read()
    P = float(re.search(r'P (\S+) Pa', meta).group(1))
    gain = float(re.search(r'gain (\S+)', meta).group(1))
    h = sphdem.read_history(os.path.join(a.rundir, 'bd3_history.dat'))
    X, Y, H = h['xr'] - h['xl'], h['yb'] - h['yf'], h['zt'] - h['zb']
    late = h['time'] >= 0.5 * h['time'][-1]
    checks = []     # (name, value, bound): value <= bound passes
    # the servo's law: the wall moves outward at gain x (load - P x face area), so its load
    # exceeds the target by v / gain while it moves; the check compares the two, the lag itself
    # is printed (about 10% of the target at the uniaxial walls' speed)
    t = h['time']
    for name, pos, sgn, load, area in (
            ('left', h['xl'], -1.0, h['Lleft'], H * Y), ('right', h['xr'], 1.0, h['Lright'], H * Y),
            ('front', h['yf'], -1.0, h['Lfront'], H * X), ('back', h['yb'], 1.0, h['Lback'], H * X)):
        if a.mode == 'uniaxial' and name in ('front', 'back'):
            continue
        v = sgn * np.gradient(pos, t)
        target = np.mean(P * area[late])
        lag = float(np.mean(load[late]) / target - 1.0)
        law = float(np.mean(load[late] - P * area[late] - v[late] / gain) / target)
        print(f'servo {name}: load / (P x face area) - 1 = {lag:+.4f}')
        checks.append((f'servo {name}: |mean(load - P x area - v / gain)| / target', abs(law),
                       0.02))
    exx, eyy = X[-1] / X[0] - 1.0, Y[-1] / Y[0] - 1.0
    print(f'eps_xx {exx:.4f}, eps_yy {eyy:.4f}, eps_zz {1.0 - H[-1] / H[0]:.4f}')
    if a.mode == 'biaxial':
        checks.append(('biaxial: |eps_xx - eps_yy| / their mean', abs(exx - eyy) /
                       (0.5 * (exx + eyy)), 0.05))
    else:
        checks.append(('uniaxial: the y gap moved by (m)', float(np.max(np.abs(Y - Y[0]))), 0.0))
    vol = X * Y * H
    frames = list(sphdem.iter_dump(os.path.join(a.rundir, 'dump.boudinage3d')))
    rho = [np.mean(np.asarray(f['c_rhoa'], float)[np.asarray(f['type']) == 1]) for f in frames]
    f1 = frames[-1]
    typ, z = np.asarray(f1['type']), np.asarray(f1['z'], float)
    zl = z[typ == 2]
    inside = int(np.sum((typ == 1) & (z > np.percentile(zl, 5)) & (z < np.percentile(zl, 95))))
    print(f'column volume V / V0 - 1 = {vol[-1] / vol[0] - 1.0:+.4f}; matrix particles inside '
          f'the layer (between its 5th and 95th z percentiles) at the end: {inside}')
    checks.append(('matrix: largest |mean rho / mean rho(0) - 1| over the frames',
                   float(np.max(np.abs(np.asarray(rho) / rho[0] - 1.0))), 0.02))
    if a.bands:
        r = analyse.analyse(a.rundir)[-1]
        print(f"damage at eps_zz {r['ezz']:.3f}: mean {r['damage']:.3f}; bands across x: "
              f"contrast {r['cx']:.4f}, significance {r['sx']:.2f}; across y: {r['cy']:.4f}, "
              f"{r['sy']:.2f}; connected boudins {r['boudins']}")
        checks.append(('bands across x: 1 / significance', 1.0 / max(r['sx'], 1e-300), 1.0))
        if a.mode == 'biaxial':
            checks.append(('bands across y: 1 / significance', 1.0 / max(r['sy'], 1e-300), 1.0))
        else:
            checks.append(('no bands across y: significance across y / across x', r['sy'] /
                           max(r['sx'], 1e-300), 0.5))
    sys.exit(sphdem.report(checks))


if __name__ == '__main__':
    main()
