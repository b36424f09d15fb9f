#!/usr/bin/python3
"""Hagen-Poiseuille start-up in a round pipe (in.pipe_3d) against the Bessel series (issue 20).

    check_pipe.py final.dump N [--dtfac 1] [--D 1e-3] [--nu 1e-6] [--G 2e-4] [--tol E]
                  [--coarse DUMP NC --min-order P]

The exact axial velocity of a pipe of radius R started from rest by a body force G at t = 0
(Szymanski 1932; Batchelor sec. 4.3) is

    u(r, t) = G R^2 / (4 nu) [1 - (r/R)^2 - 8 sum_n J0(l_n r/R) / (l_n^3 J1(l_n)) exp(-l_n^2 nu t / R^2)]

with l_n the zeros of J0 (200 terms). The run's time is its last step times the deck's step,
dt = dtfac 0.1 (D/N)^2/nu. The pipe's radius R is D/2 (--radius nominal, the default: the ring
arrangement, whose wall is that circle), or for the cubic arrangement (-var arr cubic) the
area-equivalent radius of the discrete pipe, R = dx sqrt(n/pi) with n the fluid particles per
layer (--radius area: the lattice cut at D/2 fills 1-4% more or less than pi D^2/4, and the flow
rate goes as R^4). Two measures, independent of each other: the relative L2 error of
the fluid particles' vz against u(r_i, t), and the relative error of the mean velocity (the flow
rate per area) against the series' mean over the particles. The transverse velocities vx, vy
must stay below 1e-3 of the axial scale. --tol bounds the L2 error; --coarse with --min-order
asserts the observed order between two resolutions.
"""
import argparse
import math
import os
import sys

import numpy as np
from scipy.special import j0, j1, jn_zeros

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
from sphdem.dump import read_dump  # noqa: E402


def pipe_exact(r, t, R, nu, G, nterms=200):
    lam = jn_zeros(0, nterms)
    s = np.zeros_like(r)
    for ln in lam:
        s += j0(ln * r / R) / (ln**3 * j1(ln)) * math.exp(-ln**2 * nu * t / R**2)
    return G * R**2 / (4.0 * nu) * (1.0 - (r / R) ** 2 - 8.0 * s)


def errors(path, N, a):
    f = read_dump(path)[-1]
    dt = a.dtfac * 0.1 * (a.D / N) ** 2 / a.nu
    t = f.timestep * dt
    dx = a.D / N
    zlo, zhi = f.box[2][0], f.box[2][1]
    per_layer = len(f['vz']) * dx / (zhi - zlo)
    R = dx * math.sqrt(per_layer / math.pi) if a.radius == 'area' else 0.5 * a.D
    r = np.hypot(f['x'], f['y'])
    ue = pipe_exact(r, t, R, a.nu, a.G)
    vz = f['vz']
    l2 = math.sqrt(((vz - ue) ** 2).sum() / (ue**2).sum())
    mean = vz.mean() / ue.mean() - 1.0
    transverse = float(np.max(np.hypot(f['vx'], f['vy']))) / (a.G * R**2 / (4.0 * a.nu))
    return dict(t=t, l2=l2, mean=mean, transverse=transverse, n=len(vz), R=R)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('dump')
    ap.add_argument('N', type=int)
    ap.add_argument('--dtfac', type=float, default=1.0)
    ap.add_argument('--D', type=float, default=1.0e-3)
    ap.add_argument('--nu', type=float, default=1.0e-6)
    ap.add_argument('--G', type=float, default=2.0e-4)
    ap.add_argument('--tol', type=float, default=None)
    ap.add_argument('--coarse', nargs=2, metavar=('DUMP', 'NC'), default=None)
    ap.add_argument('--min-order', type=float, default=None)
    ap.add_argument('--radius', choices=['nominal', 'area'], default='nominal')
    a = ap.parse_args()
    e = errors(a.dump, a.N, a)
    print(f'pipe N = {a.N}: {e["n"]} fluid particles at t = {e["t"]:.5g} s, R = {e["R"] / (0.5 * a.D):.5f} D/2 '
          f'({a.radius}), L2 error of vz '
          f'{e["l2"]:.4e}, mean velocity {e["mean"]:+.4e} relative, largest transverse speed '
          f'{e["transverse"]:.2e} of G R^2/(4 nu)')
    ok = e['transverse'] < 1e-3
    print(f'{"PASS" if ok else "FAIL"}: transverse speed {e["transverse"]:.2e} below 1e-3')
    if a.tol is not None:
        good = e['l2'] < a.tol
        ok = ok and good
        print(f'{"PASS" if good else "FAIL"}: L2 error {e["l2"]:.4e} below {a.tol}')
    if a.coarse:
        ec = errors(a.coarse[0], int(a.coarse[1]), a)
        order = math.log(ec['l2'] / e['l2']) / math.log(a.N / int(a.coarse[1]))
        good = a.min_order is None or order >= a.min_order
        ok = ok and good
        print(f'{"PASS" if good else "FAIL"}: order {order:.3f} between N = {a.coarse[1]} '
              f'({ec["l2"]:.4e}) and N = {a.N} (at least {a.min_order})')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
