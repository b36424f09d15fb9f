"""sphdem.profiles: binned profiles of a per-atom field, relative errors against analytic."""
import unittest

import numpy as np

from sphdem import bin_profile, relative_errors


class TestProfiles(unittest.TestCase):
    def test_linear_field(self):
        # two atoms per bin, symmetric about the centre: the bin mean of v = 2 y + 1 is exact
        y = np.array([0.25, 0.75, 1.25, 1.75])
        p = bin_profile(y, 2 * y + 1, [0.0, 1.0, 2.0])
        np.testing.assert_allclose(p.centres, [0.5, 1.5])
        np.testing.assert_allclose(p.mean, [2.0, 4.0])
        np.testing.assert_array_equal(p.count, [2, 2])
        np.testing.assert_allclose(p.std, [0.5, 0.5])
        e = relative_errors(p.centres, p.mean, lambda c: 2 * c + 1)
        self.assertLess(e['L2'], 1e-15)
        self.assertLess(e['Linf'], 1e-15)
        # against a(y) = 2 y: differences 1, 1 on values 1, 3
        e = relative_errors(p.centres, p.mean, lambda c: 2 * c)
        self.assertAlmostEqual(e['L2'], np.sqrt(2 / 10))
        self.assertAlmostEqual(e['Linf'], 1 / 3)
        self.assertEqual(e['n'], 2)
        e = relative_errors(p.centres, p.mean, np.array([1.0, 3.0]))      # array form
        self.assertAlmostEqual(e['Linf'], 1 / 3)

    def test_lattice_profile(self):
        # a Couette-like field on a lattice: vx = U y / H, 10 bins, 4 rows per bin
        H, U = 1.0, 2e-3
        ys = (np.arange(40) + 0.5) / 40 * H
        y = np.repeat(ys, 7)
        vx = U * y / H
        p = bin_profile(y, vx, np.linspace(0, H, 11))
        np.testing.assert_array_equal(p.count, [28] * 10)
        np.testing.assert_allclose(p.mean, U * p.centres / H, rtol=1e-12)
        e = relative_errors(p.centres, p.mean, lambda c: 1.05 * U * c / H)
        self.assertAlmostEqual(e['Linf'], 0.05 / 1.05)

    def test_empty_bins_and_edges(self):
        y = np.array([0.0, 0.1, 2.0])          # 2.0 = last edge: in the last bin
        p = bin_profile(y, [1.0, 3.0, 5.0], [0.0, 1.0, 1.5, 2.0])
        np.testing.assert_array_equal(p.count, [2, 0, 1])
        self.assertTrue(np.isnan(p.mean[1]))
        np.testing.assert_allclose(p.mean[[0, 2]], [2.0, 5.0])
        e = relative_errors(p.centres, p.mean, lambda c: np.full_like(c, 2.0))
        self.assertEqual(e['n'], 2)
        self.assertAlmostEqual(e['Linf'], 1.5)
        # outside the edges: ignored
        p = bin_profile([-1.0, 0.5, 3.0], [9.0, 1.0, 9.0], [0.0, 1.0])
        np.testing.assert_array_equal(p.count, [1])
        self.assertEqual(p.mean[0], 1.0)

    def test_int_bins_and_errors(self):
        p = bin_profile([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 2.0, 3.0], 2)
        np.testing.assert_allclose(p.centres, [0.75, 2.25])
        np.testing.assert_allclose(p.mean, [0.5, 2.5])
        with self.assertRaises(ValueError):
            bin_profile([0, 1], [0, 1], [1.0, 0.0])
        with self.assertRaises(ValueError):
            bin_profile([0, 1], [0, 1, 2], [0.0, 1.0])


if __name__ == '__main__':
    unittest.main()
