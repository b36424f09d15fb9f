#!/usr/bin/env python3
"""analyse.py on a synthetic hydrofracture run (no LAMMPS): a square lattice of rock disks that
the confinement stage compresses laterally by a uniform strain, then a straight crack of known
length and opening below the notch. The aspect ratio must see the crack, not the compression.

    /usr/bin/python3 examples/hydrofracture/test_analyse.py      (ctest deck.hydrofracture.analyse)
"""
import os
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python', 'tests'))
import analyse  # noqa: E402
import synth  # noqa: E402

WB, HB, WN, DN, DX = 15e-3, 5e-3, 2e-3, 0.75e-3, 0.25e-3
XC, Y0 = 0.5 * WB, HB - DN
DT, TCONF = 1e-7, 2e-4
EPS_CONF = 5e-3          # lateral strain of the confinement stage
W, L = 1e-4, 2e-3        # crack opening and length below the notch tip
COLS = ['id', 'type', 'x', 'y', 'z', 'radius', 'c_dsp[1]', 'c_dsp[2]', 'f_pp', 'f_nb']


def lattice():
    g = np.arange(0.5 * DX, WB, DX)
    h = np.arange(0.5 * DX, HB, DX)
    x, y = (a.ravel() for a in np.meshgrid(g, h))
    keep = ~((abs(x - XC) < 0.5 * WN) & (y > Y0))         # the notch
    return x[keep], y[keep]


def frame(step, x, y):
    rows = [(i + 1, 2, x[i], y[i], 0.0, 0.5 * DX, 0.0, 0.0, 0.0, 4) for i in range(len(x))]
    return dict(timestep=step, box=((0, WB), (0, HB), (-5e-4, 5e-4)), boundary='ff ff pp',
                columns=COLS, rows=rows)


def make_run(d, breaks):
    x0, y0 = lattice()
    xc = x0 - EPS_CONF * (x0 - XC)                         # compressed at the pump start
    side = np.sign(x0 - XC)
    xk = xc + np.where(y0 > Y0 - L, 0.5 * W * side, 0.0)   # the crack's walls, from the notch
    steps = [0, round(TCONF / DT), round((TCONF + 4e-4) / DT)]
    synth.write(os.path.join(d, 'dump.hydrofracture'),
                synth.dump_text([frame(steps[0], x0, y0), frame(steps[1], xc, y0),
                                 frame(steps[2], xk, y0)]))
    with open(os.path.join(d, 'hf_meta.dat'), 'w') as fh:
        fh.write(f'hydrofracture: mu 0.1 Pa s, block {WB} x {HB} m (1 disks), notch {WN} x {DN} m, '
                 f'spacing {DX}, fluid spacing {DX / 2}, confining 250000 Pa, pump from {TCONF} s, '
                 f'fluid 1, rho0 1000, c0 326, piston 1 m/s, dt {DT}, at most 1 steps\n')
    with open(os.path.join(d, 'hf_history.dat'), 'w') as fh:
        fh.write('# step time pnotch\n0 0 0\n1 1e-4 1e6\n')
    synth.write_breaklog(os.path.join(d, 'breaks.dat'), breaks)
    return steps


class TestAspect(unittest.TestCase):
    def test_crack_seen_without_the_confinement(self):
        with tempfile.TemporaryDirectory() as d:
            # breaks down the axis to the tip, before the last frame; one rim break above y0
            brk = [(2100, 2.1e-4, 1, 2, XC - 0.5 * WN, Y0 + 0.3e-3, 0.0)]
            brk += [(2500 + k, 2.5e-4 + k * 1e-6, 10 + k, 11 + k, XC, Y0 - y, 0.0)
                    for k, y in enumerate(np.linspace(0.1e-3, L, 8))]
            make_run(d, brk)
            self.assertTrue(np.allclose(analyse.frame_times(d), [-TCONF, 0.0, 4e-4]))
            r = analyse.analyse(d, t_aspect=4e-4)
            self.assertAlmostEqual(r['length'], L, delta=1e-12)
            # from the pump-start frame the opening is the crack's own; from step 0 it would be
            # W - EPS_CONF * (distance of the strips' centres, Wb/4) = W - 1.9e-5
            self.assertAlmostEqual(r['opening'], W, delta=1e-9)
            self.assertAlmostEqual(r['aspect'], L / W, delta=1e-6)

    def test_rim_breaks_only_are_no_crack(self):
        with tempfile.TemporaryDirectory() as d:
            make_run(d, [(2100, 2.1e-4, 1, 2, XC - 0.5 * WN, Y0 + 0.3e-3, 0.0)])
            r = analyse.analyse(d, t_aspect=4e-4)
            self.assertEqual(r['length'], 0.0)
            self.assertEqual(r['aspect'], 0.0)

    def test_no_frame_near_the_pump_start_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            make_run(d, [])
            txt = open(os.path.join(d, 'dump.hydrofracture')).read()
            # move the pump-start frame 0.15 tconf later
            txt = txt.replace(f'TIMESTEP\n{round(TCONF / DT)}\n',
                              f'TIMESTEP\n{round(1.15 * TCONF / DT)}\n')
            synth.write(os.path.join(d, 'dump.hydrofracture'), txt)
            with self.assertRaises(ValueError):
                analyse.analyse(d, t_aspect=4e-4)

    def test_before_pumping_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            make_run(d, [])
            with self.assertRaises(ValueError):
                analyse.analyse(d, t_aspect=-1.5e-4)


if __name__ == '__main__':
    unittest.main()
