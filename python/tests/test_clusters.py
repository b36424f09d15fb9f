"""sphdem.clusters: connected components through bonds; the boudin count."""
import os
import tempfile
import unittest

import numpy as np

import synth
from sphdem import cluster_labels, cluster_sizes, count_clusters, intact_bonds


def chain(first, n):
    return [(i, i + 1) for i in range(first, first + n - 1)]


class TestClusters(unittest.TestCase):
    def setUp(self):
        # chain A: 1-2-3-4-5, chain B: 6-7-8-9, atom 10 alone
        self.ids = np.arange(1, 11)
        self.bonds = np.array(chain(1, 5) + chain(6, 4))

    def test_two_chains_one_broken(self):
        broken = self.bonds[~((self.bonds[:, 0] == 3) & (self.bonds[:, 1] == 4))]
        n, sizes = count_clusters(self.ids, broken)
        self.assertEqual(n, 4)                       # {1,2,3} {4,5} {6..9} {10}
        np.testing.assert_array_equal(sizes, [4, 3, 2, 1])
        n, sizes = count_clusters(self.ids, broken, min_size=2)
        self.assertEqual(n, 3)                       # the singleton is not a boudin
        np.testing.assert_array_equal(sizes, [4, 3, 2])
        n, sizes = count_clusters(self.ids, broken, min_size=3)
        self.assertEqual(n, 2)
        n, _ = count_clusters(self.ids, self.bonds, min_size=2)
        self.assertEqual(n, 2)                       # intact: the two chains

    def test_labels(self):
        broken = self.bonds[1:]                      # 1-2 broken: {1} {2..5} {6..9} {10}
        lab = cluster_labels(self.ids, broken)
        self.assertEqual(len(lab), 10)
        # same size 4: {2..5} (smallest id 2) before {6..9}; then the singletons 1, 10
        np.testing.assert_array_equal(lab, [2, 0, 0, 0, 0, 1, 1, 1, 1, 3])
        np.testing.assert_array_equal(cluster_sizes(self.ids, broken), [4, 4, 1, 1])

    def test_order_of_ids_and_bonds(self):
        rng = np.random.default_rng(1)
        perm = rng.permutation(10)
        ids = self.ids[perm]
        bonds = self.bonds[rng.permutation(len(self.bonds))][:, ::-1]   # reversed pairs too
        lab = cluster_labels(ids, bonds)
        self.assertTrue(np.all(lab[np.isin(ids, [1, 2, 3, 4, 5])] == 0))
        self.assertTrue(np.all(lab[np.isin(ids, [6, 7, 8, 9])] == 1))
        self.assertEqual(lab[ids == 10][0], 2)

    def test_subset_ignores_outside_bonds(self):
        # only the layer atoms 1..5 count; the bond 5-6 to the matrix does not join chain B
        bonds = np.vstack([self.bonds, [[5, 6]]])
        n, sizes = count_clusters([1, 2, 3, 4, 5, 6, 7], bonds)
        self.assertEqual(n, 1)
        np.testing.assert_array_equal(sizes, [7])
        n, sizes = count_clusters([1, 2, 4, 5], bonds)   # 3 missing: 1-2 and 4-5
        np.testing.assert_array_equal(sizes, [2, 2])

    def test_long_chain_and_random_graph(self):
        n = 20000
        rng = np.random.default_rng(7)
        ids = rng.permutation(n) + 100
        order = rng.permutation(n) + 100               # a chain in random id order
        bonds = np.column_stack([order[:-1], order[1:]])
        cut = bonds[np.arange(len(bonds)) % 5000 != 4999]   # 3 cuts -> 4 pieces of 5000
        cnt, sizes = count_clusters(ids, cut)
        self.assertEqual(cnt, 4)
        np.testing.assert_array_equal(sizes, [5000] * 4)
        # random sparse graph against a breadth-first search
        m = 300
        b = rng.integers(0, m, size=(250, 2))
        lab = cluster_labels(np.arange(m), b)
        adj = [[] for _ in range(m)]
        for a, c in b:
            adj[a].append(c)
            adj[c].append(a)
        seen, comps = set(), []
        for s in range(m):
            if s in seen:
                continue
            stack, comp = [s], []
            seen.add(s)
            while stack:
                u = stack.pop()
                comp.append(u)
                for v in adj[u]:
                    if v not in seen:
                        seen.add(v)
                        stack.append(v)
            comps.append(comp)
        self.assertEqual(len(set(lab)), len(comps))
        for comp in comps:
            self.assertEqual(len(set(lab[comp])), 1)
        np.testing.assert_array_equal(np.sort(cluster_sizes(np.arange(m), b))[::-1],
                                      sorted((len(c) for c in comps), reverse=True))

    def test_from_logs(self):
        with tempfile.TemporaryDirectory() as d:
            bl = synth.write_bondlog(os.path.join(d, 'bonds.dat'), chain(1, 5) + chain(6, 4))
            br = synth.write_breaklog(os.path.join(d, 'breaks.dat'),
                                      [(10, 0.1, 3, 4, 0., 0., 0.), (20, 0.2, 7, 8, 0., 0., 0.)])
            ids = np.arange(1, 10)
            self.assertEqual(count_clusters(ids, intact_bonds(bl, br, step=5))[0], 2)
            self.assertEqual(count_clusters(ids, intact_bonds(bl, br, step=10))[0], 3)
            self.assertEqual(count_clusters(ids, intact_bonds(bl, br, step=20))[0], 4)

    def test_duplicate_ids_rejected(self):
        with self.assertRaises(ValueError):
            cluster_labels([1, 2, 2], [(1, 2)])

    def test_empty(self):
        self.assertEqual(count_clusters([], np.zeros((0, 2), int))[0], 0)
        n, sizes = count_clusters([4, 5, 6], np.zeros((0, 2), int))
        self.assertEqual(n, 3)


if __name__ == '__main__':
    unittest.main()
