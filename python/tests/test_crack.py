"""sphdem.crack: crack tip from breaks (with stray breaks), depth, break-through, opening."""
import os
import tempfile
import unittest

import numpy as np

import synth
from sphdem import (aspect_ratio, break_through_time, crack_length, crack_opening, crack_tip,
                    read_breaklog, tip_depth, tip_history)
from sphdem.dump import Frame


def breaks_dict(rows):
    a = np.array(rows, dtype=float)
    return {'time': a[:, 0], 'x': a[:, 1], 'y': a[:, 2], 'z': np.zeros(len(a))}


# a crack along x = 0.5 growing down from y_top = 1 by 0.1 per unit time (y = 0.9 at t = 1 ...
# y = 0.1 at t = 9), plus two stray breaks: one far to the side and deep (x = 2, y = 0, t = 1),
# one ahead of the tip on the crack line (x = 0.5, y = 0.05, t = 2)
CRACK = [(k, 0.5, 1.0 - 0.1 * k) for k in range(1, 10)]
STRAY = [(1.0, 2.0, 0.0), (2.0, 0.5, 0.05)]
B = breaks_dict(CRACK + STRAY)
ROBUST = dict(d=0.12, min_neighbours=1)


class TestCrackTip(unittest.TestCase):
    def test_naive_tip_is_fooled(self):
        self.assertAlmostEqual(crack_tip(B, t=5.0), 0.0)                       # the far stray
        self.assertAlmostEqual(crack_tip(B, t=5.0, xc=0.5, band=0.2), 0.05)    # the near one

    def test_robust_tip(self):
        # a break counts once another lies within d: the first break (t = 1) alone does not
        # count until the second (t = 2); each later break has its predecessor 0.1 above it
        self.assertAlmostEqual(crack_tip(B, t=5.0, **ROBUST), 0.5)
        self.assertAlmostEqual(crack_tip(B, t=5.5, xc=0.5, band=0.2, **ROBUST), 0.5)
        self.assertTrue(np.isnan(crack_tip(B, t=1.0, **ROBUST)))               # one break alone
        self.assertAlmostEqual(crack_tip(B, t=2.0, **ROBUST), 0.8)
        # the crack reaches the stray at y = 0.05 at t = 9 (0.1 - 0.05 < d, while at t = 8
        # 0.2 - 0.05 > d): from then it counts
        self.assertAlmostEqual(crack_tip(B, t=8.9, **ROBUST), 0.2)
        self.assertAlmostEqual(crack_tip(B, t=9.0, **ROBUST), 0.05)
        self.assertAlmostEqual(crack_tip(B, **ROBUST), 0.05)
        # two neighbours needed: the first two breaks count only from the third one (t = 3)
        self.assertAlmostEqual(crack_tip(B, t=2.5, d=0.12), 0.8)
        self.assertTrue(np.isnan(crack_tip(B, t=2.5, d=0.25, min_neighbours=2)))
        self.assertAlmostEqual(crack_tip(B, t=3.0, d=0.25, min_neighbours=2), 0.7)
        # a distance that no neighbour satisfies: no crack at all
        self.assertTrue(np.isnan(crack_tip(B, d=0.03)))

    def test_tip_depth_and_length(self):
        depth = tip_depth(B, 1.0, [0.5, 1.0, 2.0, 3.5, 9.0], **ROBUST)
        np.testing.assert_allclose(depth[1:], [np.nan, 0.2, 0.3, 0.95], atol=1e-12)
        self.assertTrue(np.isnan(depth[0]) and np.isnan(depth[1]))
        d0 = tip_depth(B, 1.0, [0.5, 4.0], empty=0.0, **ROBUST)
        np.testing.assert_allclose(d0, [0.0, 0.4], atol=1e-12)
        self.assertAlmostEqual(crack_length(B, 0.9, t=4.0, **ROBUST), 0.3)

    def test_history_monotonic(self):
        t, y = tip_history(B, **ROBUST)
        self.assertTrue(np.all(np.diff(t) > 0))
        self.assertTrue(np.all(np.diff(y) <= 0))
        np.testing.assert_allclose(t, np.arange(2.0, 10.0))

    def test_break_through(self):
        self.assertAlmostEqual(break_through_time(B, 0.0, tol=0.06, **ROBUST), 9.0)
        self.assertTrue(np.isnan(break_through_time(B, 0.0, tol=0.01, **ROBUST)))
        self.assertAlmostEqual(break_through_time(B, 0.0, tol=0.01), 1.0)    # naive: the stray
        self.assertAlmostEqual(break_through_time(B, 0.45, **ROBUST), 6.0)

    def test_from_breaklog_file(self):
        rec = [(int(1000 * t), t, 2 * k + 1, 2 * k + 2, x, y, 0.0)
               for k, (t, x, y) in enumerate(CRACK + STRAY)]
        with tempfile.TemporaryDirectory() as d:
            b = read_breaklog(synth.write_breaklog(os.path.join(d, 'breaks.dat'), rec))
        self.assertAlmostEqual(crack_tip(b, t=5.0, **ROBUST), 0.5)
        self.assertEqual(len(b['x']), 11)

    def test_blocked_neighbour_search(self):
        # many breaks: the row-blocked distance search gives the same answer as one block
        rng = np.random.default_rng(3)
        n = 600
        x, y = rng.uniform(0, 1, n), rng.uniform(0, 1, n)
        t = rng.uniform(0, 1, n)
        from sphdem.crack import support_times
        s1 = support_times(x, y, t, 0.05, 2, block=7)
        s2 = support_times(x, y, t, 0.05, 2, block=n)
        np.testing.assert_array_equal(s1, s2)
        # brute force for a few
        for i in (0, 17, 599):
            r = np.hypot(x - x[i], y - y[i])
            nb = np.sort(t[(r <= 0.05) & (np.arange(n) != i)])
            ref = max(t[i], nb[1]) if len(nb) >= 2 else np.inf
            self.assertEqual(s1[i], ref)


def grid_frame(ids, x, y, step=0, box=((0, 1), (0, 1), (-0.1, 0.1)), boundary=('ff', 'ff', 'pp')):
    return Frame(step, len(ids), box, boundary, ['id', 'type', 'x', 'y'],
                 {'id': np.asarray(ids), 'type': np.full(len(ids), 2), 'x': np.asarray(x, float),
                  'y': np.asarray(y, float)})


class TestOpening(unittest.TestCase):
    def setUp(self):
        xs, ys = np.meshgrid(np.arange(0.025, 1.0, 0.05), np.arange(0.025, 1.0, 0.05))
        self.x, self.y = xs.ravel(), ys.ravel()
        self.ids = np.arange(1, len(self.x) + 1)
        self.ref = grid_frame(self.ids, self.x, self.y)

    def split(self, u, only_above=None):
        ux = np.where(self.x < 0.5, -u, u)
        if only_above is not None:
            ux = np.where(self.y > only_above, ux, 0.0)
        return self.x + ux

    def test_rigid_split(self):
        u = 0.004
        cur = grid_frame(self.ids, self.split(u), self.y + 0.001, step=10)
        op = crack_opening(self.ref, cur, xc=0.5, band=0.2, ybins=np.linspace(0, 1, 5))
        np.testing.assert_allclose(op.opening, 2 * u, rtol=1e-12)
        np.testing.assert_allclose(op.y, [0.125, 0.375, 0.625, 0.875])
        # 4 columns each side within the band (x = 0.325 ... 0.475), 5 rows per bin
        np.testing.assert_array_equal(op.n_left, [20] * 4)
        np.testing.assert_array_equal(op.n_right, [20] * 4)

    def test_partial_crack_shuffled(self):
        # the crack opens in the upper half only; the current frame is in another order
        u = 0.01
        rng = np.random.default_rng(5)
        p = rng.permutation(len(self.ids))
        xc = self.split(u, only_above=0.5)
        cur = grid_frame(self.ids[p], xc[p], self.y[p])
        op = crack_opening(self.ref, cur, 0.5, 0.1, [0.0, 0.5, 1.0])
        np.testing.assert_allclose(op.opening, [0.0, 2 * u], atol=1e-15)
        self.assertAlmostEqual(aspect_ratio(0.5, op), 25.0)

    def test_mask_and_empty_bins(self):
        cur = grid_frame(self.ids, self.split(0.002), self.y)
        mask = self.y < 0.5            # only the lower half are "DEM"
        op = crack_opening(self.ref, cur, 0.5, 0.2, [0.0, 0.5, 1.0], mask=mask)
        self.assertAlmostEqual(op.opening[0], 0.004)
        self.assertTrue(np.isnan(op.opening[1]))
        self.assertAlmostEqual(aspect_ratio(0.4, op.opening), 100.0)

    def test_periodic_wrap(self):
        # x periodic, length 1: a particle that crossed the boundary is not a jump of 1
        ref = grid_frame(self.ids, self.x, self.y, boundary=('pp', 'ff', 'pp'))
        xcur = self.split(0.003)
        xcur = np.where(self.x > 0.9, xcur - 1.0, xcur)      # wrapped image of the right edge
        cur = grid_frame(self.ids, xcur, self.y, boundary=('pp', 'ff', 'pp'))
        op = crack_opening(ref, cur, 0.95, 0.1, [0.0, 1.0])
        self.assertAlmostEqual(op.opening[0], 0.0, places=12)    # both strips moved right by u
        op = crack_opening(ref, cur, 0.5, 0.45, [0.0, 1.0])
        self.assertAlmostEqual(op.opening[0], 0.006, places=12)
        op = crack_opening(ref, cur, 0.5, 0.45, [0.0, 1.0], period=0.0)   # no wrapping
        self.assertGreater(abs(op.opening[0] - 0.006), 0.05)


if __name__ == '__main__':
    unittest.main()
