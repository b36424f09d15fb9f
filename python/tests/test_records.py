"""sphdem.records: break log, bond log, fix print and fix ave/time files, intact bonds."""
import os
import tempfile
import unittest

import numpy as np

import synth
from sphdem import intact_bonds, read_ave_time, read_bondlog, read_breaklog, read_history

BREAKS = [(100, 0.001, 3, 4, 0.0035, 0.001, 0.0),
          (250, 0.0025, 7, 8, 0.0075, 0.002, 0.0),
          (250, 0.0025, 1, 9, 0.0050, 0.003, 0.0)]
BONDS = [(1, 2), (2, 3), (3, 4), (4, 5), (7, 8), (1, 9), (6, 7)]


class TestRecords(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.breaks = synth.write_breaklog(os.path.join(self.d, 'breaks.dat'), BREAKS)
        self.bonds = synth.write_bondlog(os.path.join(self.d, 'bonds.dat'), BONDS, step=0)

    def tearDown(self):
        self.tmp.cleanup()

    def test_breaklog(self):
        b = read_breaklog(self.breaks)
        self.assertEqual(sorted(b), sorted(['step', 'time', 'id_low', 'id_high', 'x', 'y', 'z']))
        np.testing.assert_array_equal(b['step'], [100, 250, 250])
        self.assertEqual(b['step'].dtype, np.int64)
        np.testing.assert_array_equal(b['id_low'], [3, 7, 1])
        np.testing.assert_array_equal(b['id_high'], [4, 8, 9])
        np.testing.assert_array_equal(b['y'], [0.001, 0.002, 0.003])
        np.testing.assert_array_equal(b['time'], [0.001, 0.0025, 0.0025])

    def test_empty_breaklog(self):
        p = synth.write_breaklog(os.path.join(self.d, 'none.dat'), [])
        b = read_breaklog(p)
        self.assertEqual(len(b['step']), 0)
        self.assertEqual(len(b['x']), 0)
        # nothing broken: every bond intact
        self.assertEqual(len(intact_bonds(self.bonds, p)), len(BONDS))

    def test_bad_breaklog(self):
        p = synth.write(os.path.join(self.d, 'bad.dat'), '# header\n1 0.1 2 3 0.5\n')
        with self.assertRaises(ValueError):
            read_breaklog(p)

    def test_bondlog(self):
        b = read_bondlog(self.bonds)
        self.assertEqual(b['step'], 0)
        self.assertEqual(b['bonds'].shape, (7, 2))
        np.testing.assert_array_equal(b['id_low'], [1, 2, 3, 4, 7, 1, 6])
        np.testing.assert_array_equal(b['id_high'], [2, 3, 4, 5, 8, 9, 7])
        np.testing.assert_array_equal(b['r0'], np.full(7, 1e-3))
        p = synth.write_bondlog(os.path.join(self.d, 'b2.dat'), [(5, 2)], step=1234)
        b2 = read_bondlog(p)
        self.assertEqual(b2['step'], 1234)
        np.testing.assert_array_equal(b2['bonds'], [[2, 5]])

    def test_intact_bonds(self):
        np.testing.assert_array_equal(intact_bonds(self.bonds, self.breaks, step=99), BONDS)
        left = intact_bonds(self.bonds, self.breaks, step=100)
        np.testing.assert_array_equal(left, [(1, 2), (2, 3), (4, 5), (7, 8), (1, 9), (6, 7)])
        left = intact_bonds(self.bonds, self.breaks, step=250)
        np.testing.assert_array_equal(left, [(1, 2), (2, 3), (4, 5), (6, 7)])
        np.testing.assert_array_equal(intact_bonds(self.bonds, self.breaks), left)
        # by time, and from already-read dicts
        left_t = intact_bonds(read_bondlog(self.bonds), read_breaklog(self.breaks), time=0.002)
        np.testing.assert_array_equal(left_t, [(1, 2), (2, 3), (4, 5), (7, 8), (1, 9), (6, 7)])

    def test_intact_bonds_unknown_break(self):
        # a break of a bond that is not in the bond log changes nothing
        p = synth.write_breaklog(os.path.join(self.d, 'x.dat'), [(5, 0.1, 40, 41, 0., 0., 0.)])
        self.assertEqual(len(intact_bonds(self.bonds, p)), len(BONDS))

    def test_fix_print_history(self):
        text = ('# time xl xr yb yt\n'
                '0 0.0 1.0 0.0 2.0\n'
                '0.5 0.01 0.99 0.02 1.98\n'
                '1.0 0.02 0.98 0.04 1.96\n')
        p = synth.write(os.path.join(self.d, 'hist.dat'), text)
        h = read_history(p)
        self.assertEqual(list(h), ['time', 'xl', 'xr', 'yb', 'yt'])
        np.testing.assert_array_equal(h['time'], [0, 0.5, 1.0])
        np.testing.assert_array_equal(h['yt'], [2.0, 1.98, 1.96])
        gz = synth.write(os.path.join(self.d, 'hist.dat.gz'), text, gz=True)
        np.testing.assert_array_equal(read_history(gz)['xr'], h['xr'])

    def test_fix_print_repeated_title_and_unnamed(self):
        # a comment after the data started (a restarted run's title) does not rename columns
        text = ('# time a\n1 2\n# t b\n3 4\n')
        h = read_history(synth.write(os.path.join(self.d, 'h2.dat'), text))
        self.assertEqual(list(h), ['time', 'a'])
        np.testing.assert_array_equal(h['a'], [2, 4])
        text = ('# Fix print output for fix hist\n1 2 3\n4 5 6\n')
        h = read_history(synth.write(os.path.join(self.d, 'h3.dat'), text))
        self.assertEqual(list(h), ['c0', 'c1', 'c2'])
        np.testing.assert_array_equal(h['c2'], [3, 6])
        with self.assertRaises(ValueError):
            read_history(synth.write(os.path.join(self.d, 'h4.dat'), '# a b\n1 2\n3\n'))

    def test_ave_time_scalar(self):
        text = ('# Time-averaged data for fix lavg\n'
                '# TimeStep f_wall[2] c_ke\n'
                '500 1.25 3e-9\n'
                '1000 1.5 2e-9\n')
        p = synth.write(os.path.join(self.d, 'ave.dat'), text)
        for h in (read_history(p), read_ave_time(p)):
            self.assertEqual(list(h), ['TimeStep', 'f_wall[2]', 'c_ke'])
            np.testing.assert_array_equal(h['f_wall[2]'], [1.25, 1.5])
            np.testing.assert_array_equal(h['TimeStep'], [500, 1000])

    def test_ave_time_vector(self):
        text = ('# Time-averaged data for fix prof\n'
                '# TimeStep Number-of-rows\n'
                '# Row c_vx c_n\n'
                '100 2\n1 0.5 10\n2 1.5 12\n'
                '200 2\n1 0.7 10\n2 1.9 11\n')
        h = read_ave_time(synth.write(os.path.join(self.d, 'vec.dat'), text))
        np.testing.assert_array_equal(h['TimeStep'], [100, 200])
        self.assertEqual(h['c_vx'].shape, (2, 2))
        np.testing.assert_array_equal(h['c_vx'], [[0.5, 1.5], [0.7, 1.9]])
        np.testing.assert_array_equal(h['c_n'][:, 1], [12, 11])

    def test_ave_chunk(self):
        # fix ave/chunk: block lines carry the step, the chunk count and the total count
        text = ('# Chunk-averaged data for fix prof and group fluid\n'
                '# Timestep Number-of-chunks Total-count\n'
                '# Chunk Coord1 Ncount vx\n'
                '500 3 64\n  1 0.1 0 0\n  2 0.3 32 1.5e-4\n  3 0.5 32 2.5e-4\n'
                '1000 3 64\n  1 0.1 0 0\n  2 0.3 32 1.6e-4\n  3 0.5 32 2.6e-4\n')
        h = read_ave_time(synth.write(os.path.join(self.d, 'chunk.dat'), text))
        np.testing.assert_array_equal(h['TimeStep'], [500, 1000])
        np.testing.assert_array_equal(h['Coord1'][-1], [0.1, 0.3, 0.5])
        np.testing.assert_array_equal(h['Ncount'][0], [0, 32, 32])
        np.testing.assert_array_equal(h['vx'][:, 2], [2.5e-4, 2.6e-4])


if __name__ == '__main__':
    unittest.main()
