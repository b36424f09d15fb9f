"""Matplotlib helpers for SPHDEM snapshots and curves, without pyplot (Agg canvas, no display,
no change to the global backend). PNGs default to dpi 100.

* :func:`draw_particles`: particles as disks of their radius (data units) on an Axes, coloured by a
  value (``cmap``) or in one colour;
* :func:`draw_frame`: a dump frame: DEM particles coloured by their horizontal displacement with a
  diverging colormap centred on 0, SPH particles in one colour (grey or blue);
* :func:`snapshot`: one frame to a PNG; :func:`panel_row`: a row of frames (KAU13 Fig. 10 style)
  with one shared colour scale;
* :func:`line_plot`: curves, optionally on log axes, to a PNG.

    >>> from sphdem import read_dump, plot                                      # doctest: +SKIP
    >>> frames = [f.sorted('id') for f in read_dump('boudinage.dump.gz')]      # doctest: +SKIP
    >>> plot.panel_row(frames[::4], 'fig10.png', dem_types=[2], sph_types=[1],
    ...                ref=frames[0])                                         # doctest: +SKIP
"""
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import EllipseCollection
from matplotlib.colors import Normalize
from matplotlib.figure import Figure

__all__ = ['new_figure', 'save', 'draw_particles', 'draw_frame', 'snapshot', 'panel_row',
           'line_plot', 'horizontal_displacement']

SPH_GREY = '0.75'
SPH_BLUE = '#9ecae1'


def new_figure(width=6.0, height=4.0, nrows=1, ncols=1, layout=None, **kw):
    """A Figure with an Agg canvas and its Axes (array if several); ``layout='constrained'``
    fits colour bars and labels."""
    fig = Figure(figsize=(width, height), layout=layout)
    FigureCanvasAgg(fig)
    axes = fig.subplots(nrows, ncols, squeeze=True, **kw)
    return fig, axes


def save(fig, path, dpi=100):
    """Write the figure to ``path`` (PNG by extension) at ``dpi``."""
    fig.savefig(path, dpi=dpi)
    return path


def draw_particles(ax, x, y, radius, value=None, color=None, cmap='RdBu_r', norm=None, alpha=1.0,
                   zorder=1, edgecolor=None, linewidth=0.0):
    """Disks of ``radius`` (scalar or array, data units) centred at (x, y). Coloured by ``value``
    through ``cmap``/``norm`` when given, else all in ``color``; an outline of ``linewidth``
    points in ``edgecolor`` if given. Returns the collection (pass it to ``fig.colorbar``). The
    axes get an equal aspect ratio and limits that hold every disk."""
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    d = 2.0 * np.broadcast_to(np.asarray(radius, dtype=float), x.shape)
    coll = EllipseCollection(d, d, np.zeros_like(d), units='xy', offsets=np.column_stack([x, y]),
                             offset_transform=ax.transData, alpha=alpha, zorder=zorder,
                             linewidths=linewidth if edgecolor is not None else 0.0)
    if edgecolor is not None:
        coll.set_edgecolor(edgecolor)
    if value is not None:
        coll.set_array(np.asarray(value, dtype=float))
        coll.set_cmap(cmap)
        coll.set_norm(norm if norm is not None else Normalize())
    else:
        coll.set_facecolor(color or SPH_GREY)
    ax.add_collection(coll)
    ax.set_aspect('equal')
    if len(x):
        r = d.max() / 2
        ax.update_datalim(np.array([[x.min() - r, y.min() - r], [x.max() + r, y.max() + r]]))
        ax.autoscale_view()
    return coll


def horizontal_displacement(frame, ref=None):
    """x-displacement of every atom of ``frame``: the column ``c_dsp[1]`` (compute
    displace/atom) if present, else x - x_ref against ``ref`` matched by id (0 if no ref)."""
    for name in ('c_dsp[1]', 'dx', 'c_disp[1]'):
        if name in frame:
            return np.asarray(frame[name], dtype=float)
    if ref is None:
        return np.zeros(len(frame['x']))
    rid, rx = np.asarray(ref['id']), np.asarray(ref['x'], dtype=float)
    order = np.argsort(rid)
    k = np.searchsorted(rid[order], np.asarray(frame['id']))
    k = np.minimum(k, len(rid) - 1)
    ux = np.asarray(frame['x'], dtype=float) - rx[order][k]
    ux[rid[order][k] != np.asarray(frame['id'])] = 0.0
    return ux


def _radius(frame, default):
    if 'radius' in frame:
        return np.asarray(frame['radius'], dtype=float)
    if 'diameter' in frame:
        return 0.5 * np.asarray(frame['diameter'], dtype=float)
    return np.full(len(frame['x']), default)


def draw_frame(ax, frame, dem_types=None, sph_types=None, ref=None, vlim=None, cmap='RdBu_r',
               sph_color=SPH_GREY, radius=None, title=None, dem_edge='0.35', dem_linewidth=0.3):
    """Draw a dump frame: DEM particles (types ``dem_types``) coloured by horizontal displacement
    (diverging ``cmap``, symmetric limits ``[-vlim, vlim]``, default the largest |ux|), SPH
    particles (``sph_types``) in ``sph_color``. With neither type list every particle is DEM.
    DEM disks get a thin outline (``dem_edge``, ``dem_linewidth`` points; None for none), so that
    the undisplaced ones, white in a diverging map, stay visible.
    ``radius``: disk radius where the frame has no radius/diameter column (default: half the
    mean spacing, sqrt(area/natoms)/2 over the frame's extent). Returns the DEM collection
    (or None)."""
    typ = np.asarray(frame['type']) if 'type' in frame else np.ones(len(frame['x']), dtype=int)
    x, y = np.asarray(frame['x'], float), np.asarray(frame['y'], float)
    if radius is None:
        area = max(np.ptp(x) * np.ptp(y), 1e-300) if len(x) > 1 else 1.0
        radius = 0.5 * np.sqrt(area / max(len(x), 1))
    rad = _radius(frame, radius)
    dem = np.isin(typ, dem_types) if dem_types is not None else (
        ~np.isin(typ, sph_types) if sph_types is not None else np.ones(len(x), bool))
    sph = np.isin(typ, sph_types) if sph_types is not None else np.zeros(len(x), bool)
    if sph.any():
        draw_particles(ax, x[sph], y[sph], rad[sph], color=sph_color, zorder=1)
    coll = None
    if dem.any():
        ux = horizontal_displacement(frame, ref)[dem]
        v = vlim if vlim is not None else (float(np.max(np.abs(ux))) or 1.0)
        coll = draw_particles(ax, x[dem], y[dem], rad[dem], value=ux, cmap=cmap,
                              norm=Normalize(-v, v), zorder=2, edgecolor=dem_edge,
                              linewidth=dem_linewidth)
    ax.set_xticks([])
    ax.set_yticks([])
    if title is not None:
        ax.set_title(title, fontsize=9)
    return coll


FRAGMENT_COLOURS = ('#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
                    '#17becf')


def draw_fragments(ax, frame, labels, dem_types, sph_types=None, min_size=1, sph_color=SPH_GREY,
                   radius=None, title=None, small_color='0.25', dem_edge='0.35', dem_linewidth=0.3):
    """Draw a dump frame with every DEM fragment in its own colour: ``labels`` is the cluster label
    of every DEM particle (types ``dem_types``, in the frame's order; e.g.
    :func:`sphdem.clusters.cluster_labels` over the intact bonds). Fragments are numbered from
    left to right (by mean x) and coloured in turn from ``FRAGMENT_COLOURS``, so that neighbours
    differ; fragments of fewer than ``min_size`` particles are drawn in ``small_color``. SPH
    particles (``sph_types``) in ``sph_color``. Returns the number of fragments of at least
    ``min_size`` particles."""
    typ = np.asarray(frame['type'])
    x, y = np.asarray(frame['x'], float), np.asarray(frame['y'], float)
    if radius is None:
        area = max(np.ptp(x) * np.ptp(y), 1e-300) if len(x) > 1 else 1.0
        radius = 0.5 * np.sqrt(area / max(len(x), 1))
    rad = _radius(frame, radius)
    dem = np.isin(typ, dem_types)
    labels = np.asarray(labels)
    if len(labels) != int(dem.sum()):
        raise ValueError(f'draw_fragments: {len(labels)} labels for {int(dem.sum())} DEM particles')
    if sph_types is not None:
        sph = np.isin(typ, sph_types)
        if sph.any():
            draw_particles(ax, x[sph], y[sph], rad[sph], color=sph_color, zorder=1)
    nfrag = 0
    if len(labels):
        uniq, inv, counts = np.unique(labels, return_inverse=True, return_counts=True)
        xd = x[dem]
        meanx = np.bincount(inv, weights=xd) / counts
        big = counts >= min_size
        order = np.argsort(np.where(big, meanx, np.inf), kind='stable')
        colour_of = np.empty(len(uniq), dtype=object)
        colour_of[:] = small_color
        for k, u in enumerate(order[:int(big.sum())]):
            colour_of[u] = FRAGMENT_COLOURS[k % len(FRAGMENT_COLOURS)]
        nfrag = int(big.sum())
        cols = colour_of[inv]
        rd = rad[dem]
        for c in set(cols):
            m = cols == c
            draw_particles(ax, xd[m], y[dem][m], rd[m], color=c, zorder=2, edgecolor=dem_edge,
                           linewidth=dem_linewidth)
    ax.set_xticks([])
    ax.set_yticks([])
    if title is not None:
        ax.set_title(title, fontsize=9)
    return nfrag


def snapshot(frame, path, dem_types=None, sph_types=None, ref=None, vlim=None, width=6.0,
             dpi=100, title=None, colorbar=True, **kw):
    """One frame to a PNG (see :func:`draw_frame`). Returns ``path``."""
    x, y = np.asarray(frame['x'], float), np.asarray(frame['y'], float)
    aspect = (np.ptp(y) / np.ptp(x)) if len(x) > 1 and np.ptp(x) > 0 else 1.0
    fig, ax = new_figure(width, max(1.5, width * aspect * 0.8 + 0.6), layout='constrained')
    coll = draw_frame(ax, frame, dem_types, sph_types, ref, vlim, title=title, **kw)
    if colorbar and coll is not None:
        fig.colorbar(coll, ax=ax, shrink=0.9, label='x displacement')
    return save(fig, path, dpi)


def panel_row(frames, path, dem_types=None, sph_types=None, ref=None, titles=None, vlim=None,
              panel_width=2.5, dpi=100, **kw):
    """A row of panels, one per frame (KAU13 Fig. 10 style), with one colour scale for all (the
    largest |ux| of every frame unless ``vlim``) and one colour bar. ``titles`` default to the
    time (if the frames have it) or the timestep. Returns ``path``."""
    frames = list(frames)
    n = len(frames)
    if vlim is None:
        vlim = max((float(np.max(np.abs(horizontal_displacement(f, ref)))) for f in frames
                    if len(f['x'])), default=1.0) or 1.0
    x0 = frames[0]
    ext = np.ptp(np.asarray(x0['y'], float)) / max(np.ptp(np.asarray(x0['x'], float)), 1e-300)
    fig, axes = new_figure(panel_width * n + 1.2, max(1.2, panel_width * ext + 0.6), 1, n,
                           layout='constrained')
    axes = np.atleast_1d(axes)
    coll = None
    for k, (ax, f) in enumerate(zip(axes, frames)):
        if titles is not None:
            t = titles[k]
        else:
            t = f'time {f.time:.3g}' if getattr(f, 'time', None) is not None else \
                f'step {getattr(f, "timestep", k)}'
        c = draw_frame(ax, f, dem_types, sph_types, ref, vlim, title=t, **kw)
        coll = c or coll
    if coll is not None:
        fig.colorbar(coll, ax=list(axes), shrink=0.9, label='x displacement')
    return save(fig, path, dpi)


def line_plot(path, series, xlabel='', ylabel='', logx=False, logy=False, title=None,
              width=5.0, height=3.5, dpi=100, markers=True):
    """Curves to a PNG. ``series``: a list of (x, y, label) or (x, y, label, style) tuples (style
    a matplotlib format string such as 'o-' or 'k--'). Returns ``path``."""
    fig, ax = new_figure(width, height)
    for s in series:
        x, y, label = s[0], s[1], s[2]
        style = s[3] if len(s) > 3 else ('o-' if markers else '-')
        ax.plot(x, y, style, label=label, ms=3)
    if logx:
        ax.set_xscale('log')
    if logy:
        ax.set_yscale('log')
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if any(s[2] for s in series):
        ax.legend(fontsize=8)
    ax.grid(True, which='both', alpha=0.3)
    fig.tight_layout()
    return save(fig, path, dpi)
