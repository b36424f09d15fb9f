#!/usr/bin/python3
"""E and nu of a bonded 3D sphere packing (in.calibrate_3d) against the affine estimate (issue 20).

    check_calib3d.py [RUNDIR ...] [--check]

Per run directory (calib3d_meta.dat, calib3d.dump): the interior strains are the least-squares
slopes of the displacements, u_x against x, u_y against y, u_z against z, over the particles
between the two held strips; the stress is the force on the right strip over the packing's
cross-section (between its extreme sphere surfaces in y and z). E = sigma / eps_xx and
nu = -(eps_yy + eps_zz) / (2 eps_xx). The affine estimate of an isotropic packing of central
springs K between spheres of mean diameter d, with Z bonds per sphere at volume fraction phi,
is E_aff = Z phi K / (2 pi d), nu_aff = 1/4 (every bond stretched as the mean strain says); a
relaxed packing is softer, so E < E_aff. With several runs (seeds) the mean and standard
deviation are printed. --check asserts, for every run, 0 < E < E_aff, 0 < nu < 1/2, equal and
opposite forces on the two strips within 1e-6, and an interior strain within 20% of the applied
one.
"""
import argparse
import math
import os
import statistics
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
from sphdem.dump import read_dump  # noqa: E402


def one(rundir):
    w = open(os.path.join(rundir, 'calib3d_meta.dat')).read().split()
    n, nb = int(w[0]), int(float(w[1]))
    rbar, vs = float(w[2]), float(w[3])
    xlo, xhi, ylo, yhi, zlo, zhi = (float(v) for v in w[4:10])    # the packing's faces
    fr, fl, eps, k = float(w[10]), float(w[11]), float(w[12]), float(w[13])
    f = read_dump(os.path.join(rundir, 'calib3d.dump'))[-1]
    slope = {}
    for c, u in (('x', 'c_dsp[1]'), ('y', 'c_dsp[2]'), ('z', 'c_dsp[3]')):
        slope[c] = np.polyfit(f[c], f[u], 1)[0]
    d = 2.0 * rbar
    area = (yhi - ylo) * (zhi - zlo)
    vol = (xhi - xlo) * area
    sigma = -fr / area
    E = sigma / slope['x']
    nu = -(slope['y'] + slope['z']) / (2.0 * slope['x'])
    Z = 2.0 * nb / n
    phi = vs / vol
    K = k * rbar
    Eaff = Z * phi * K / (2.0 * math.pi * d)
    return dict(E=E, nu=nu, Eaff=Eaff, Z=Z, phi=phi, exx=slope['x'], eps=eps,
                balance=abs(fr + fl) / max(abs(fr), 1e-300))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rundirs', nargs='*', default=['.'])
    ap.add_argument('--check', action='store_true')
    a = ap.parse_args()
    rows, ok = [], True
    for d in a.rundirs:
        r = one(d)
        rows.append(r)
        print(f'{d}: E = {r["E"]:.5g} Pa, nu = {r["nu"]:.4f}, E / E_aff = {r["E"] / r["Eaff"]:.4f} '
              f'(E_aff = {r["Eaff"]:.5g} Pa: Z = {r["Z"]:.3f}, phi = {r["phi"]:.4f}), interior '
              f'strain {r["exx"]:.4g} of the applied {r["eps"]:.3g}, strip forces balanced to '
              f'{r["balance"]:.1e}')
        if a.check:
            for text, good in [
                    (f'0 < E < E_aff ({r["E"]:.4g}, {r["Eaff"]:.4g})', 0.0 < r['E'] < r['Eaff']),
                    (f'0 < nu < 1/2 ({r["nu"]:.4f})', 0.0 < r['nu'] < 0.5),
                    (f'strip forces equal and opposite ({r["balance"]:.1e} <= 1e-6)', r['balance'] <= 1e-6),
                    (f'interior strain within 20% of the applied ({r["exx"] / r["eps"]:.3f})',
                     abs(r['exx'] / r['eps'] - 1.0) <= 0.2)]:
                ok = ok and good
                print(f'  {"PASS" if good else "FAIL"}: {text}')
    if len(rows) > 1:
        for q in ('E', 'nu'):
            v = [r[q] for r in rows]
            print(f'{q}: mean {statistics.mean(v):.5g}, standard deviation {statistics.stdev(v):.3g} '
                  f'over {len(v)} runs')
        v = [r['E'] / r['Eaff'] for r in rows]
        print(f'E / E_aff: mean {statistics.mean(v):.4f}, standard deviation {statistics.stdev(v):.3g}')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
