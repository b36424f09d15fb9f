#!/usr/bin/env python3
"""Terminal velocity of the settling disk (in.settling) against the periodic square array.

    check_settling.py [RUNDIR] [--tol-u 0.05] [--tol-steady 0.02] [--tol-rho 0.01]

Reads RUNDIR/settling_meta.dat and settling.dat (time, U_rel/U0, disk centre y, largest fluid
density error, fluid particles inside the disk). U0 = F K(phi) / (4 pi mu) is the terminal speed
of a square array of cylinders of area fraction phi (Sangani & Acrivos 1982, from Hasimoto 1959:
F = 4 pi mu U / (-ln(phi)/2 - 0.738 + phi - 0.887 phi^2 + 2.038 phi^3)). Reports, over the part of
the run after the disk has fallen its first 2 diameters:
  U/U0      the mean disk velocity relative to the mean fluid velocity, over U0;
  steady    the difference between the means over the first and the second half of that part,
            over U/U0 (the speed does not depend on where the disk is);
  rho       the largest fluid density error |rho/rho0 - 1| over that part;
  inside    the largest number of fluid particles found inside the disk (closer to its centre than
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
    ap.add_argument('rundir', nargs='?', default='.')
    ap.add_argument('--tol-u', type=float)
    ap.add_argument('--tol-steady', type=float)
    ap.add_argument('--tol-rho', type=float)
    a = ap.parse_args()
    r = measure(a.rundir)
    m = r['meta']
    print(f"settling disk R/dx = {m['Rdx']:g}, phi = {m['phi']:.4f}, {m.get('coupling', 'sph')} coupling, "
          f"boundary {m.get('bnd', '?')}, body {m.get('body', 'bonds')}: U/U0 = {r['u']:.4f} "
          f"(mean after {r['window']:.1f} diameters, fallen {r['fallen']:.1f} in all), steady to {r['steady']:.4f}, "
          f"largest density error {r['rho']:.4f}, fluid particles inside {r['inside']}")
    print(f"csv: {m['Rdx']:g},{m.get('bnd', '')},{r['u']:.6g},{r['steady']:.6g},{r['rho']:.6g},{r['inside']},"
          f"{r['fallen']:.3g}")
    checks = []
    if a.tol_u is not None:
        checks.append(('|U/U0 - 1|', abs(r['u'] - 1), a.tol_u))
    if a.tol_steady is not None:
        checks.append(('steady', r['steady'], a.tol_steady))
    if a.tol_rho is not None:
        checks.append(('density error', r['rho'], a.tol_rho))
    if checks:
        checks.append(('fluid inside', r['inside'], 0))
    sys.exit(sphdem.report(checks, word='bound', fmt='.4g'))


if __name__ == '__main__':
    main()
