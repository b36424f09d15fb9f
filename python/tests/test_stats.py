"""sphdem.stats: seed offsets and parameter effects recovered from synthetic sweeps."""
import unittest

import numpy as np

from sphdem.stats import fixed_effects, largest_decrease, pooled_slope

P = np.array([1e-3, 1e-2, 0.1, 1.0, 10.0])
OFFSET = np.array([0.5, 0.8, 1.3])              # three packings, slow and fast
EFFECT = np.array([1.0, 1.0, 1.1, 1.3, 1.6])      # the parameter's effect, same for every packing


class TestFixedEffects(unittest.TestCase):
    def test_exact_model_is_recovered(self):
        t = OFFSET[:, None] * EFFECT[None, :]
        fe = fixed_effects(t)
        np.testing.assert_allclose(fe['effect'], EFFECT, rtol=1e-12)
        np.testing.assert_allclose(fe['offset'], OFFSET, rtol=1e-12)
        self.assertLess(fe['sigma'], 1e-12)

    def test_missing_run_is_left_out(self):
        t = OFFSET[:, None] * EFFECT[None, :]
        t[1, 2] = np.nan                           # a run that stopped with an ERROR
        fe = fixed_effects(t)
        np.testing.assert_allclose(fe['effect'], EFFECT, rtol=1e-12)
        # the plain mean over seeds would be biased by the missing fast or slow packing
        self.assertNotAlmostEqual(np.nanmean(t[:, 2]) / np.mean(t[:, 0]), EFFECT[2], places=3)

    def test_noise_gives_sigma_and_standard_errors(self):
        rng = np.random.default_rng(1)
        t = OFFSET[:, None] * EFFECT[None, :] * np.exp(0.05 * rng.standard_normal((3, 5)))
        fe = fixed_effects(t)
        self.assertEqual(fe['dof'], 15 - 7)
        self.assertTrue(0.01 < fe['sigma'] < 0.12)
        # b's standard error for 3 seeds: sigma sqrt(2/3) for every k > 0
        se = np.sqrt(np.diag(fe['cov'])[1:])
        np.testing.assert_allclose(se, fe['sigma'] * np.sqrt(2.0 / 3.0), rtol=1e-10)

    def test_decrease_in_standard_errors(self):
        # balanced design, S seeds: Var(b_k - b_j) = 2 sigma^2 / S for any k != j
        rng = np.random.default_rng(3)
        t = OFFSET[:, None] * EFFECT[None, :] * np.exp(0.05 * rng.standard_normal((3, 5)))
        t[:, 3] *= 0.75                             # the largest drop is between p_2 and p_3
        fe = fixed_effects(t)
        z, k = largest_decrease(fe)
        self.assertEqual(k, 2)
        expect = (fe['b'][k] - fe['b'][k + 1]) / (fe['sigma'] * np.sqrt(2.0 / 3.0))
        self.assertAlmostEqual(z, expect, places=10)
        zs = [(fe['b'][j] - fe['b'][j + 1]) / (fe['sigma'] * np.sqrt(2.0 / 3.0)) for j in range(4)]
        self.assertAlmostEqual(z, max(zs), places=10)

    def test_largest_decrease(self):
        t = OFFSET[:, None] * EFFECT[None, :]
        rng = np.random.default_rng(2)
        noisy = t * np.exp(0.01 * rng.standard_normal(t.shape))
        z, _ = largest_decrease(fixed_effects(noisy))
        self.assertLess(z, 2.0)                    # a rising effect with small noise
        down = noisy.copy()
        down[:, 3] *= 0.7                           # every packing 30% faster at p_3
        z, k = largest_decrease(fixed_effects(down))
        self.assertGreater(z, 10.0)
        self.assertEqual(k, 2)


class TestLinearModel(unittest.TestCase):
    """log=False: an additive model for values that may be zero (an aspect ratio before the crack
    starts), t[s, k] = a_s + b_k."""
    SHIFT = np.array([0.0, 2.0, 5.0])            # additive packing offsets
    DROP = np.array([20.0, 18.0, 12.0, 4.0, 0.0])  # falling with p, zero at the end

    def test_additive_effects_with_zeros(self):
        t = self.DROP[None, :] + self.SHIFT[:, None]
        t[1:, 4] = np.nan                           # only packing 0 has p_4, and there t = 0
        self.assertEqual(t[0, 4], 0.0)
        fe = fixed_effects(t, log=False)
        np.testing.assert_allclose(fe['effect'], self.DROP - self.DROP[0], atol=1e-10)
        np.testing.assert_allclose(fe['offset'], self.DROP[0] + self.SHIFT, atol=1e-10)
        # the log model drops the zero, and then has no entry at p_4 at all
        self.assertFalse(np.any(np.isfinite(np.log(np.where(t[:, 4] > 0, t[:, 4], np.nan)))))

    def test_linear_slope_in_log_p(self):
        t = self.SHIFT[:, None] - 2.5 * np.log(P)[None, :]
        beta, se = pooled_slope(P, t, log=False)
        self.assertAlmostEqual(beta, -2.5, places=10)
        self.assertLess(se, 1e-10)

    def test_largest_rise(self):
        rng = np.random.default_rng(4)
        t = self.DROP[None, :] + self.SHIFT[:, None] + 0.3 * rng.standard_normal((3, 5))
        fe = fixed_effects(t, log=False)
        z, _ = largest_decrease(fe, sign=-1)
        self.assertLess(z, 0.0)                     # falling everywhere: no rise at all
        t[:, 2] += 10.0                             # every packing rises from p_1 to p_2
        z, k = largest_decrease(fixed_effects(t, log=False), sign=-1)
        self.assertGreater(z, 10.0)
        self.assertEqual(k, 1)


class TestPooledSlope(unittest.TestCase):
    def test_power_law_with_offsets(self):
        t = OFFSET[:, None] * P[None, :] ** 0.25
        beta, se = pooled_slope(P, t)
        self.assertAlmostEqual(beta, 0.25, places=12)
        self.assertLess(se, 1e-10)

    def test_sub_range(self):
        # flat up to p = 0.1, then t ~ p^(1/2)
        t = OFFSET[:, None] * np.maximum(P / 0.1, 1.0)[None, :] ** 0.5
        self.assertAlmostEqual(pooled_slope(P, t, 0, 3)[0], 0.0, places=12)
        self.assertAlmostEqual(pooled_slope(P, t, 2, 5)[0], 0.5, places=12)


if __name__ == '__main__':
    unittest.main()
