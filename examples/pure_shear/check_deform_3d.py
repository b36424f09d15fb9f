#!/usr/bin/python3
"""The 3D fluid's viscous stress under homogeneous deformation (in.deform_3d) against the
Newtonian law (issue 20).

    check_deform_3d.py [RUNDIR] [--tol 0.01]

Plane strain (mode plane: rates e, -e, 0) gives sigma_xx - sigma_yy = 4 mu e; axisymmetric
extension (mode axi: -e/2, -e/2, e) gives sigma_zz - (sigma_xx + sigma_yy)/2 = 3 mu e. Two
measures, each averaged over the second half of deform.dat: the virial stress, and mu times the
particles' mean SPH strain-rate record (the pair style's 'strain_rate', 2 D - (2/3) tr D per
component, so that sigma' = mu times it). Both must lie within --tol of the law.
"""
import argparse
import os
import re
import sys

import numpy as np

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument('rundir', nargs='?', default='.')
ap.add_argument('--tol', type=float, default=0.01)
a = ap.parse_args()
meta = open(os.path.join(a.rundir, 'deform_meta.dat')).read()
mode = re.search(r'mode (\S+)', meta).group(1)
mu = float(re.search(r' mu (\S+)', meta).group(1))
e = float(re.search(r' erate (\S+)', meta).group(1))
d = np.loadtxt(os.path.join(a.rundir, 'deform.dat'), comments='#', ndmin=2)
d = d[len(d) // 2:]
sxx, syy, szz, dxx, dyy, dzz = (d[:, k].mean() for k in range(1, 7))
if mode == 'plane':
    law, virial, rate = 4.0 * mu * e, sxx - syy, mu * (dxx - dyy)
    what = 'sigma_xx - sigma_yy against 4 mu erate'
else:
    law, virial, rate = 3.0 * mu * e, szz - 0.5 * (sxx + syy), mu * (dzz - 0.5 * (dxx + dyy))
    what = 'sigma_zz - (sigma_xx + sigma_yy)/2 against 3 mu erate'
ok = True
print(f'deform 3D, {mode}: {what} = {law:.6g} Pa')
for name, val in (('virial stress', virial), ('mu x SPH strain rate', rate)):
    err = val / law - 1.0
    good = abs(err) <= a.tol
    ok = ok and good
    print(f'{"PASS" if good else "FAIL"}: {name} {val:.6g} Pa ({err:+.3e}, tolerance {a.tol})')
sys.exit(0 if ok else 1)
