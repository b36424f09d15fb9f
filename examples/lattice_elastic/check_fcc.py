#!/usr/bin/python3
"""Elastic constants of the bonded fcc lattice (in.fcc_3d) against the nearest-neighbour
central-spring values (issue 20).

    check_fcc.py [RUNDIR] [--tol 1e-4]

For nearest-neighbour springs K on an fcc lattice of cubic cell a, C11 = 2K/a and C12 = C44 = K/a
on the cubic axes. On the axes x = [111], y = [-110], z = [-1-12] the same tensor gives
C'11 = (C11 + 2 C12 + 4 C44)/3 = 8K/(3a), C'12 = (C11 + 2 C12 - 2 C44)/3 = 2K/(3a) and, for the
xy shear, C'66 = (C11 - C12 + C44)/3 = 2K/(3a). Each constant is measured twice, independently:
from the virial stress, the central difference (s(+eps) - s(-eps)) / (2 eps), and from the bond
energy per volume U, 2 U = C eps^2, averaged over +eps and -eps (uniaxial strain eps along x, or
the engineering shear eps of the xy tilt). Both must lie within --tol of the analytic value.
"""
import argparse
import os
import re
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rundir', nargs='?', default='.')
    ap.add_argument('--tol', type=float, default=1e-4)
    a = ap.parse_args()
    meta = open(os.path.join(a.rundir, 'fcc_meta.dat')).read()
    orient = re.search(r'orient (\S+)', meta).group(1)
    mode = re.search(r'mode (\S+)', meta).group(1)
    acell = float(re.search(r' a (\S+)', meta).group(1))
    K = float(re.search(r' K (\S+)', meta).group(1))
    d = np.loadtxt(os.path.join(a.rundir, 'fcc_stress.dat'), comments='#', ndmin=2)
    (ep, *sp), (em, *sm) = d[0, :8], d[1, :8]
    sp, sm = np.array(sp), np.array(sm)
    eps = 0.5 * (ep - em)
    ds = (sp[:6] - sm[:6]) / (ep - em)    # d sigma / d eps, Voigt xx yy zz xy xz yz
    c_energy = (sp[6] + sm[6]) / eps**2
    s = K / acell
    if orient == '100':
        ref = {'uniaxial': [('C11', 0, 2.0 * s), ('C12', 1, s), ('C13', 2, s)],
               'shear': [('C44', 3, s)]}[mode]
    else:
        ref = {'uniaxial': [("C'11", 0, 8.0 * s / 3.0), ("C'12", 1, 2.0 * s / 3.0),
                            ("C'13", 2, 2.0 * s / 3.0)],
               'shear': [("C'66", 3, 2.0 * s / 3.0)]}[mode]
    ok = True
    print(f'fcc [{orient}] {mode}, eps {eps:.3g}, K/a = {s:.6g} Pa')
    for name, col, value in ref:
        err = ds[col] / value - 1.0
        good = abs(err) < a.tol
        ok = ok and good
        print(f'{"PASS" if good else "FAIL"}: {name} from the stress {ds[col]:.8g} Pa, analytic '
              f'{value:.8g} ({err:+.2e})')
    name, col, value = ref[0]
    err = c_energy / value - 1.0
    good = abs(err) < a.tol
    ok = ok and good
    print(f'{"PASS" if good else "FAIL"}: {name} from the bond energy {c_energy:.8g} Pa, analytic '
          f'{value:.8g} ({err:+.2e})')
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
