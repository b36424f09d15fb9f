#!/usr/bin/env python3
"""Young's modulus and tensile strength of a bonded packing from in.calibrate's calib.dat.

    calibrate.py calib.dat [more.dat ...]

E: least-squares slope of stress against strain over the pre-peak points with stress between 0.2
and 0.6 of the peak (the tangent modulus of the loading branch, free of the start-up transient);
sigma_t: the peak stress; eps_peak: its strain. Prints one line per file.
"""
import sys

import numpy as np


def calibrate(path):
    a = np.loadtxt(path, comments='#', ndmin=2)
    strain, stress = a[:, 0], a[:, 1]
    k = int(np.argmax(stress))
    pre = np.arange(len(strain)) < k
    lin = pre & (stress > 0.2 * stress[k]) & (stress < 0.6 * stress[k])
    E = float(np.polyfit(strain[lin], stress[lin], 1)[0])
    return E, float(stress[k]), float(strain[k])


if __name__ == '__main__':
    for p in sys.argv[1:]:
        E, st, ep = calibrate(p)
        head = open(p).readline().strip()
        print(f'{p}: E = {E:.4g} Pa, sigma_t = {st:.4g} Pa at strain {ep:.4g}  {head}')
