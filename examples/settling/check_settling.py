#!/usr/bin/env python3
"""Terminal velocity of the settling disk (in.settling) or sphere (in.settling_3d) against the
periodic array.

    check_settling.py [RUNDIR ...] [--tol-u 0.05] [--tol-steady 0.02] [--tol-rho 0.01]
                      [--tol-spread 0.02]

Reads RUNDIR/settling_meta.dat and settling.dat (time, U_rel/U_ref, body centre y, largest fluid
density error, fluid particles inside the body). U_ref is the deck's reference terminal speed:
F K(phi) / (4 pi mu (1 - phi)^2) for a square array of cylinders (Sangani & Acrivos 1982, from
Hasimoto 1959: K = -ln(phi)/2 - 0.738 + phi - 0.887 phi^2 + 2.038 phi^3) and
F K(c) / (6 pi mu a (1 - c)^2) for a simple cubic array of spheres (K = 1 - 1.7601 c^(1/3) + c
- 1.5593 c^2 + 3.9799 c^(8/3) - 3.0734 c^(10/3)), phi, c and a from the body's particles (the
decks' headers give the factor (1 - phi)^-2). Reports, over the part of the run after the body has
fallen its first 2 diameters (else the second half of the run):
  U/U_ref   the mean velocity of the body relative to the mean fluid velocity, over U_ref;
  steady    the difference between the means over the first and the second half of that part,
            over U/U_ref (the speed does not depend on where the body is);
  rho       the largest fluid density error |rho/rho0 - 1| over that part;
  inside    the largest number of fluid particles found inside the body (closer to its centre than
            R - dx/2) at any output;
and the distance fallen, in diameters. With tolerances, exits 1 if one is exceeded (inside must be 0).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
import sphdem  # noqa: E402


def measure(rundir):
    w = open(os.path.join(rundir, 'settling_meta.dat')).read().split()
    meta = {}
    for k, v in zip(w[0::2], w[1::2]):
        try:
            meta[k] = float(v)
        except ValueError:
            meta[k] = v
    d = np.loadtxt(os.path.join(rundir, 'settling.dat'), comments='#', ndmin=2)
    t, u, y, rho, nin = d.T
    D = 2 * meta['R']
    fallen = (y[0] - y) / D
    # the disk crosses the periodic box: unwrap its centre
    L = meta['L']
    dy = np.diff(y)
    y_unw = y.copy()
    y_unw[1:] = y[0] + np.cumsum(dy - L * np.round(dy / L))
    fallen = (y_unw[0] - y_unw) / D
    sel = fallen >= 2.0
    if sel.sum() < 10:
        sel = t >= 0.5 * t[-1]
    us = u[sel]
    half = len(us) // 2
    a, b = us[:half].mean(), us[half:].mean()
    return dict(meta=meta, u=float(us.mean()), steady=float(abs(b - a) / us.mean()), rho=float(rho[sel].max()),
                inside=int(nin.max()), fallen=float(fallen[-1]), window=float(fallen[sel][0]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rundir', nargs='*', default=['.'])
    ap.add_argument('--tol-u', type=float)
    ap.add_argument('--tol-steady', type=float)
    ap.add_argument('--tol-rho', type=float)
    ap.add_argument('--tol-spread', type=float,
                    help='several RUNDIRs (the same body in cells of other sizes): the largest '
                         'difference of their U/U_ref must be within this')
    a = ap.parse_args()
    checks, us = [], []
    for rundir in a.rundir:
        r = measure(rundir)
        m = r['meta']
        us.append(r['u'])
        body = 'sphere' if m.get('dim') == 3 else 'disk'
        print(f"settling {body} R/dx = {m['Rdx']:g}, L = {m['L'] / m['R']:g} R, "
              f"phi = {m.get('phi_a', m['phi']):.4f}, {m.get('coupling', 'sph')} coupling, "
              f"boundary {m.get('bnd', '?')}, body {m.get('body', 'bonds')}: U/U_ref = {r['u']:.4f} "
              f"(mean after {r['window']:.1f} diameters, fallen {r['fallen']:.1f} in all), "
              f"steady to {r['steady']:.4f}, largest density error {r['rho']:.4f}, "
              f"fluid particles inside {r['inside']}")
        print(f"csv: {m['Rdx']:g},{m.get('bnd', '')},{r['u']:.6g},{r['steady']:.6g},{r['rho']:.6g},"
              f"{r['inside']},{r['fallen']:.3g}")
        tag = f' ({rundir})' if len(a.rundir) > 1 else ''
        if a.tol_u is not None:
            checks.append((f'|U/U_ref - 1|{tag}', abs(r['u'] - 1), a.tol_u))
        if a.tol_steady is not None:
            checks.append((f'steady{tag}', r['steady'], a.tol_steady))
        if a.tol_rho is not None:
            checks.append((f'density error{tag}', r['rho'], a.tol_rho))
        if a.tol_u is not None or a.tol_steady is not None or a.tol_rho is not None:
            checks.append((f'fluid inside{tag}', r['inside'], 0))
    if a.tol_spread is not None:
        checks.append(('spread of U/U_ref over the cells', max(us) - min(us), a.tol_spread))
    sys.exit(sphdem.report(checks, word='bound', fmt='.4g'))


if __name__ == '__main__':
    main()
