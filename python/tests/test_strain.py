"""sphdem.strain: strain from wall positions, steady strain rate by a least-squares line."""
import unittest

import numpy as np

from sphdem import engineering_strain, strain_rate, true_strain, wall_gap


class TestStrain(unittest.TestCase):
    def test_linear_wall_motion(self):
        # walls close symmetrically at 1 mm/s each from a 20 mm gap: gap = 0.02 - 2e-3 t
        t = np.linspace(0.0, 2.0, 41)
        lo, hi = 1e-3 * t, 0.02 - 1e-3 * t
        e = engineering_strain(lo, hi)
        np.testing.assert_allclose(e, -0.1 * t, atol=1e-15)
        fit = strain_rate(t, e)
        self.assertAlmostEqual(fit.rate, -0.1, places=12)
        self.assertAlmostEqual(fit.intercept, 0.0, places=12)
        self.assertAlmostEqual(fit.r2, 1.0, places=12)
        self.assertEqual(fit.n, 41)
        np.testing.assert_allclose(true_strain(lo, hi), np.log(1 - 0.1 * t), rtol=1e-12)

    def test_offset_and_gap(self):
        # 2 mm of plates between walls and sample: sample 10 mm -> 9 mm
        g = wall_gap([0.0, 0.5e-3], [12e-3, 11.5e-3], offset=2e-3)
        np.testing.assert_allclose(g, [10e-3, 9e-3])
        self.assertAlmostEqual(engineering_strain(g)[1], -0.1, places=12)
        self.assertAlmostEqual(engineering_strain([0.0, 0.5e-3], [12e-3, 11.5e-3], offset=2e-3)[1],
                               -0.1, places=12)
        self.assertAlmostEqual(true_strain(g, ref=20e-3)[0], np.log(0.5), places=12)

    def test_window_picks_steady_part(self):
        # ramp up to steady rate -0.05 after t = 1: strain = -0.025 t^2 (t<1), then linear
        t = np.linspace(0, 4, 401)
        s = np.where(t < 1, -0.025 * t ** 2, -0.025 - 0.05 * (t - 1))
        full = strain_rate(t, s)
        self.assertGreater(abs(full.rate + 0.05), 1e-3)     # the ramp biases a fit over all
        half = strain_rate(t, s, fraction=0.5)
        self.assertAlmostEqual(half.rate, -0.05, places=12)
        self.assertAlmostEqual(half.r2, 1.0, places=12)
        self.assertEqual(half.window, (2.0, 4.0))
        win = strain_rate(t, s, window=(1.0, 3.0))
        self.assertAlmostEqual(win.rate, -0.05, places=12)
        self.assertAlmostEqual(win.intercept, 0.025, places=12)

    def test_r2_of_noisy_data(self):
        t = np.arange(10.0)
        s = 0.1 * t + np.array([1, -1] * 5) * 0.05
        fit = strain_rate(t, s)
        # slope bias = sum((t - 4.5) n_i) / sum((t - 4.5)^2) = 0.05 * (-5) / 82.5
        self.assertAlmostEqual(fit.rate, 0.1 - 0.25 / 82.5, places=12)
        self.assertLess(fit.r2, 0.999)
        self.assertGreater(fit.r2, 0.95)

    def test_errors(self):
        with self.assertRaises(ValueError):
            strain_rate([0, 1, 2], [0, 1, 2], window=(5, 6))
        with self.assertRaises(ValueError):
            strain_rate([0, 1, 2], [0, 1, 2], fraction=0)


if __name__ == '__main__':
    unittest.main()
