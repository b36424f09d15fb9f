"""sphdem.plot: snapshots coloured by displacement, panel rows, line plots (Agg, PNG)."""
import os
import tempfile
import unittest

import numpy as np

from sphdem import plot
from sphdem.dump import Frame


def scene(u=1e-4):
    """SPH layer (type 1) on top of a DEM layer (type 2) split at x = 0: left moved by -u,
    right by +u, as c_dsp[1]."""
    xs = np.arange(-9.5, 10.0, 1.0) * 1e-3
    rows = []
    for j, yv in enumerate(np.arange(0.5, 8.0, 1.0) * 1e-3):
        for xv in xs:
            t = 2 if j < 4 else 1
            rows.append((len(rows) + 1, t, xv, yv, (-u if xv < 0 else u) if t == 2 else 0.0))
    a = np.array(rows)
    data = {'id': a[:, 0].astype(int), 'type': a[:, 1].astype(int), 'x': a[:, 2], 'y': a[:, 3],
            'c_dsp[1]': a[:, 4], 'radius': np.full(len(a), 0.5e-3)}
    return Frame(100, len(a), [(-0.01, 0.01), (0, 0.008), (-5e-4, 5e-4)], ('pp', 'ff', 'pp'),
                 list(data), data)


def pixel(fig, ax, x, y):
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())
    px, py = ax.transData.transform((x, y))
    h = img.shape[0]
    return img[int(round(h - py)), int(round(px)), :3].astype(int)


class TestPlot(unittest.TestCase):
    def test_colours(self):
        f = scene()
        fig, ax = plot.new_figure(4, 2)
        coll = plot.draw_frame(ax, f, dem_types=[2], sph_types=[1], sph_color=plot.SPH_GREY)
        self.assertIsNotNone(coll)
        left, right, fluid = pixel(fig, ax, -5.5e-3, 1.5e-3), pixel(fig, ax, 5.5e-3, 1.5e-3), \
            pixel(fig, ax, 0.5e-3, 6.5e-3)
        # RdBu_r: negative displacement blue, positive red, the fluid grey (191, 191, 191)
        self.assertGreater(left[2], left[0] + 60, f'left {left}')
        self.assertGreater(right[0], right[2] + 60, f'right {right}')
        self.assertTrue(np.all(np.abs(fluid - 191) <= 2), f'fluid {fluid}')
        # the colour scale is symmetric about zero
        self.assertAlmostEqual(coll.norm.vmin, -1e-4)
        self.assertAlmostEqual(coll.norm.vmax, 1e-4)

    def test_fragments(self):
        # the DEM layer split at x = 0 into two fragments, and one lone particle at the far right
        f = scene()
        dem = f['type'] == 2
        xd = f['x'][dem]
        labels = np.where(xd < 0, 7, 3)
        labels[np.argmax(xd)] = 99
        fig, ax = plot.new_figure(4, 2)
        n = plot.draw_fragments(ax, f, labels, dem_types=[2], sph_types=[1], min_size=2)
        self.assertEqual(n, 2)
        left, right, lone = (pixel(fig, ax, -5.5e-3, 1.5e-3), pixel(fig, ax, 5.5e-3, 1.5e-3),
                             pixel(fig, ax, 9.5e-3, 0.5e-3))
        c0 = np.array([int(plot.FRAGMENT_COLOURS[0][k:k + 2], 16) for k in (1, 3, 5)])
        c1 = np.array([int(plot.FRAGMENT_COLOURS[1][k:k + 2], 16) for k in (1, 3, 5)])
        # numbered from the left, whatever the labels: the left fragment gets the first colour
        self.assertTrue(np.all(np.abs(left - c0) <= 3), f'left {left}')
        self.assertTrue(np.all(np.abs(right - c1) <= 3), f'right {right}')
        self.assertTrue(np.all(np.abs(lone - 64) <= 3), f'lone {lone}')    # small_color 0.25
        with self.assertRaises(ValueError):
            plot.draw_fragments(ax, f, labels[:-1], dem_types=[2])

    def test_displacement_from_reference(self):
        f = scene()
        ref = Frame(0, f.natoms, f.box, f.boundary, ['id', 'x', 'y'],
                    {'id': f['id'][::-1], 'x': f['x'][::-1] - 2e-5, 'y': f['y'][::-1]})
        g = Frame(100, f.natoms, f.box, f.boundary, ['id', 'x', 'y'],
                  {'id': f['id'], 'x': f['x'], 'y': f['y']})
        np.testing.assert_allclose(plot.horizontal_displacement(g, ref), 2e-5, rtol=1e-9)
        np.testing.assert_allclose(plot.horizontal_displacement(f), f['c_dsp[1]'])

    def test_png_files(self):
        with tempfile.TemporaryDirectory() as d:
            f = scene()
            p1 = plot.snapshot(f, os.path.join(d, 'snap.png'), dem_types=[2], sph_types=[1])
            p2 = plot.panel_row([scene(1e-4), scene(2e-4), scene(3e-4)], os.path.join(d, 'row.png'),
                                dem_types=[2], sph_types=[1], titles=['a', 'b', 'c'])
            t = np.logspace(-3, 0, 10)
            p3 = plot.line_plot(os.path.join(d, 'lines.png'), [(t, t ** 2, 'x^2'), (t, t, 'x', 'k--')],
                                'time', 'value', logx=True, logy=True)
            import matplotlib.image as mpimg
            for p in (p1, p2, p3):
                with open(p, 'rb') as fh:
                    self.assertEqual(fh.read(8), b'\x89PNG\r\n\x1a\n')
                self.assertLess(os.path.getsize(p), 300_000)
            img = mpimg.imread(p2)
            # 3 panels of 2.5 in + 1.2 in at dpi 100
            self.assertLessEqual(abs(img.shape[1] - 870), 1)
            self.assertGreater(img[..., :3].std(), 0.05)           # not a blank image


if __name__ == '__main__':
    unittest.main()
