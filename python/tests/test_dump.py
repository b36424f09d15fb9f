"""sphdem.dump: text and gzip dumps, multi-frame, sorting, boundary flags, triclinic boxes."""
import os
import tempfile
import unittest

import numpy as np

import synth
from sphdem import read_dump, iter_dump
from sphdem.dump import Frame

COLS = ['id', 'type', 'x', 'y', 'c_dsp[1]', 'f_pp', 'radius']
F1 = dict(timestep=0, box=[(0.0, 1.0), (-0.5, 2.0), (-0.1, 0.1)], boundary='pp ff pp',
          columns=COLS,
          rows=[(3, 2, 0.3, 0.1, 0.0, 5.5, 5e-4), (1, 1, 0.1, 0.2, 0.0, 1.5, 5e-4),
                (2, 1, 0.2, 0.3, 0.0, -2.5, 4e-4)])
F2 = dict(timestep=1000, time=0.25, box=[(0.0, 1.0), (-0.4, 1.9), (-0.1, 0.1)],
          boundary='pp ff pp', columns=COLS,
          rows=[(2, 1, 0.25, 0.3, 0.05, 7.0, 4e-4), (3, 2, 0.31, 0.1, 0.01, 0.0, 5e-4),
                (1, 1, 0.05, 0.2, -0.05, 1.0, 5e-4)])


class TestDump(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        self.text = synth.dump_text([F1, F2])
        self.plain = synth.write(os.path.join(self.d, 'two.dump'), self.text)
        self.gz = synth.write(os.path.join(self.d, 'two.dump.gz'), self.text, gz=True)

    def tearDown(self):
        self.tmp.cleanup()

    def test_frames_header(self):
        fr = read_dump(self.plain)
        self.assertEqual(len(fr), 2)
        self.assertEqual([f.timestep for f in fr], [0, 1000])
        self.assertEqual([f.natoms for f in fr], [3, 3])
        self.assertEqual(fr[0].boundary, ('pp', 'ff', 'pp'))
        self.assertEqual(fr[0].periodic, (True, False, True))
        np.testing.assert_array_equal(fr[1].box, [[0.0, 1.0], [-0.4, 1.9], [-0.1, 0.1]])
        np.testing.assert_allclose(fr[1].lengths, [1.0, 2.3, 0.2])
        self.assertIsNone(fr[0].time)
        self.assertEqual(fr[1].time, 0.25)
        self.assertIsNone(fr[0].tilt)
        self.assertEqual(fr[0].columns, COLS)
        # ITEM: TIME belongs to its own frame only
        p = synth.write(os.path.join(self.d, 'rev.dump'), synth.dump_text([F2, F1]))
        self.assertEqual([f.time for f in read_dump(p)], [0.25, None])

    def test_columns(self):
        f = read_dump(self.plain)[0]
        self.assertEqual(f['id'].dtype, np.int64)
        self.assertEqual(f['type'].dtype, np.int64)
        self.assertEqual(f['x'].dtype, np.float64)
        np.testing.assert_array_equal(f['id'], [3, 1, 2])
        np.testing.assert_array_equal(f['f_pp'], [5.5, 1.5, -2.5])
        np.testing.assert_array_equal(f['radius'], [5e-4, 5e-4, 4e-4])
        self.assertIn('c_dsp[1]', f)

    def test_sorted_and_select(self):
        f = read_dump(self.plain)[1].sorted('id')
        np.testing.assert_array_equal(f['id'], [1, 2, 3])
        np.testing.assert_array_equal(f['x'], [0.05, 0.25, 0.31])
        np.testing.assert_array_equal(f['c_dsp[1]'], [-0.05, 0.05, 0.01])
        g = f.select(f['type'] == 1)
        self.assertEqual(g.natoms, 2)
        np.testing.assert_array_equal(g['id'], [1, 2])
        self.assertEqual(g.timestep, 1000)
        by_x = read_dump(self.plain)[0].sorted('x')
        np.testing.assert_array_equal(by_x['id'], [1, 2, 3])

    def test_gzip_same_as_plain(self):
        a, b = read_dump(self.plain), read_dump(self.gz)
        self.assertEqual(len(a), len(b))
        for fa, fb in zip(a, b):
            self.assertEqual(fa.timestep, fb.timestep)
            self.assertEqual(fa.boundary, fb.boundary)
            np.testing.assert_array_equal(fa.box, fb.box)
            self.assertEqual(fa.columns, fb.columns)
            for c in COLS:
                np.testing.assert_array_equal(fa[c], fb[c])

    def test_gzip_detected_by_content(self):
        # a gzip file whose name does not end in .gz
        p = synth.write(os.path.join(self.d, 'noext'), self.text, gz=True)
        self.assertEqual([f.timestep for f in read_dump(p)], [0, 1000])

    def test_iter_is_lazy(self):
        it = iter_dump(self.plain)
        first = next(it)
        self.assertIsInstance(first, Frame)
        self.assertEqual(first.timestep, 0)
        self.assertEqual(next(it).timestep, 1000)
        with self.assertRaises(StopIteration):
            next(it)

    def test_glob_natural_order(self):
        for step in (1000, 200, 30):
            f = dict(F1, timestep=step)
            synth.write(os.path.join(self.d, f'snap.{step}.dump'), synth.dump_text([f]))
        fr = read_dump(os.path.join(self.d, 'snap.*.dump'))
        self.assertEqual([f.timestep for f in fr], [30, 200, 1000])
        fr = read_dump([os.path.join(self.d, 'snap.1000.dump'), self.plain])
        self.assertEqual([f.timestep for f in fr], [1000, 0, 1000])

    def test_triclinic(self):
        f = dict(F1, tilt=(0.1, 0.0, 0.0), boundary='pp fs fm')
        p = synth.write(os.path.join(self.d, 'tri.dump'), synth.dump_text([f]))
        fr = read_dump(p)[0]
        np.testing.assert_array_equal(fr.tilt, [0.1, 0.0, 0.0])
        self.assertEqual(fr.boundary, ('pp', 'fs', 'fm'))
        self.assertEqual(fr.periodic, (True, False, False))
        np.testing.assert_array_equal(fr.box[1], [-0.5, 2.0])

    def test_no_boundary_flags_and_zero_atoms(self):
        f = dict(timestep=5, box=[(0, 1), (0, 1), (0, 1)], boundary='', columns=['id', 'x'],
                 rows=[])
        p = synth.write(os.path.join(self.d, 'empty.dump'), synth.dump_text([f, F1]))
        fr = read_dump(p)
        self.assertEqual(fr[0].natoms, 0)
        self.assertEqual(len(fr[0]['x']), 0)
        self.assertEqual(fr[0].boundary, ('', '', ''))
        self.assertEqual(fr[1].natoms, 3)

    def test_string_column(self):
        f = dict(timestep=1, box=[(0, 1), (0, 1), (0, 1)], columns=['id', 'element', 'x'],
                 rows=[(1, 'Si', 0.5), (2, 'O', 0.25)])
        p = synth.write(os.path.join(self.d, 'el.dump'), synth.dump_text([f]))
        fr = read_dump(p)[0]
        self.assertEqual(list(fr['element']), ['Si', 'O'])
        np.testing.assert_array_equal(fr['x'], [0.5, 0.25])
        np.testing.assert_array_equal(fr['id'], [1, 2])

    def test_nan_and_inf(self):
        # a run that blew up writes nan/-nan/inf; they must read as such, not stop the parse
        f = dict(timestep=1, box=[(0, 1), (0, 1), (0, 1)], columns=['id', 'x', 'f_pp'],
                 rows=[(1, 'nan', 2.0), (2, 0.5, '-nan'), (3, 'inf', 1e-300)])
        fr = read_dump(synth.write(os.path.join(self.d, 'nan.dump'), synth.dump_text([f])))[0]
        self.assertTrue(np.isnan(fr['x'][0]) and np.isnan(fr['f_pp'][1]))
        self.assertEqual(fr['x'][2], np.inf)
        np.testing.assert_array_equal(fr['id'], [1, 2, 3])
        self.assertEqual(fr['f_pp'][2], 1e-300)

    def test_truncated_raises(self):
        lines = self.text.splitlines()
        p = synth.write(os.path.join(self.d, 'cut.dump'), '\n'.join(lines[:-1]) + '\n')
        with self.assertRaises(ValueError):
            read_dump(p)


if __name__ == '__main__':
    unittest.main()
