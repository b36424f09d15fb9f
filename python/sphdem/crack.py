"""Crack analysis of hydraulic fracturing runs from the break log and dumps.

The crack grows downward (towards -y) from the surface where the fluid enters, at ``y_top`` (or
``y_start``). From the break log (:func:`sphdem.records.read_breaklog`, or any dict with ``time``,
``x``, ``y`` arrays of the bond midpoints):

* **crack tip** at time t: the lowest y of the broken bonds up to t, optionally only of breaks
  within a vertical band ``|x - xc| < band``. Robust against stray breaks: with a distance ``d``,
  a break counts only once at least ``min_neighbours`` other (counted) breaks lie within ``d`` of
  it; a lone break far ahead of the crack (a defect, a rattler) is ignored until the crack reaches
  it. A break's *support time* is the time from which it counts: the later of its own time and the
  time of its ``min_neighbours``-th neighbour.
* **tip depth** ``y_top - y_tip(t)`` and **crack length** ``y_start - y_tip(t)``;
* **break-through time**: the first time the tip reaches ``y_bottom + tol``.

From two dump frames of the DEM particles (reference and current, matched by id):

* **crack opening** per depth bin: the mean x-displacement of the particles with reference x in
  (xc, xc + band) minus that of the particles in (xc - band, xc), so the separation of the two
  crack walls (a rigid split with the left half moved by -u and the right half by +u opens by 2u);
* **aspect ratio** ``length / max(opening)``: the full crack length (start surface to tip)
  over the largest full opening (wall separation) along it. For a crack of length L whose walls
  separate by at most w it is L/w (an elliptical crack of half-axes a, b gives 2a/2b = a/b).
"""
from collections import namedtuple

import numpy as np

__all__ = ['support_times', 'tip_history', 'crack_tip', 'tip_depth', 'crack_length',
           'break_through_time', 'crack_opening', 'aspect_ratio', 'Opening']

#: result of :func:`crack_opening`: bin centres (y), opening per bin, particle counts per side
Opening = namedtuple('Opening', 'y opening n_left n_right')


def _select(breaks, xc, band):
    x = np.asarray(breaks['x'], dtype=float)
    y = np.asarray(breaks['y'], dtype=float)
    t = np.asarray(breaks['time'], dtype=float)
    z = np.asarray(breaks['z'], dtype=float) if 'z' in breaks else np.zeros_like(x)
    sel = np.ones(len(x), dtype=bool)
    if band is not None:
        if xc is None:
            raise ValueError('crack: band needs xc')
        sel = np.abs(x - xc) < band
    return x[sel], y[sel], z[sel], t[sel]


def support_times(x, y, t, d=None, min_neighbours=1, z=None, block=None):
    """Support time of every break: ``max(t_i, T_i)``, T_i the ``min_neighbours``-th smallest
    time among the other breaks within distance ``d`` of break i (inf if there are fewer).
    Without ``d`` (or with min_neighbours 0) every break counts from its own time.
    Pairwise distances are taken in blocks of rows (memory ~ block * n)."""
    t = np.asarray(t, dtype=float)
    n = len(t)
    if d is None or min_neighbours <= 0 or n == 0:
        return t.copy()
    pts = np.column_stack([np.asarray(x, float), np.asarray(y, float),
                           np.zeros(n) if z is None else np.asarray(z, float)])
    block = block or max(1, int(2e6 // max(n, 1)))
    k = int(min_neighbours)
    s = np.empty(n)
    for i0 in range(0, n, block):
        i1 = min(n, i0 + block)
        d2 = sum((pts[i0:i1, c, None] - pts[None, :, c]) ** 2 for c in range(3))
        near = d2 <= d * d
        near[np.arange(i1 - i0), np.arange(i0, i1)] = False      # not itself
        tt = np.where(near, t[None, :], np.inf)
        if k > n - 1:
            kth = np.full(i1 - i0, np.inf)
        else:
            kth = np.partition(tt, k - 1, axis=1)[:, k - 1]
        s[i0:i1] = np.maximum(t[i0:i1], kth)
    return s


def tip_history(breaks, xc=None, band=None, d=None, min_neighbours=1):
    """The crack tip as a step function of time: ``(times, y_tip)``, y_tip[k] the tip from
    times[k] on (times increasing; before times[0] there is no crack). Arguments as
    :func:`crack_tip`."""
    x, y, z, t = _select(breaks, xc, band)
    s = support_times(x, y, t, d, min_neighbours, z=z)
    ok = np.isfinite(s)
    s, y = s[ok], y[ok]
    order = np.lexsort((y, s))
    s, y = s[order], y[order]
    ymin = np.minimum.accumulate(y) if len(y) else y
    # keep the last entry of every distinct time
    last = np.r_[s[1:] != s[:-1], True] if len(s) else np.zeros(0, dtype=bool)
    return s[last], ymin[last]


def crack_tip(breaks, t=None, xc=None, band=None, d=None, min_neighbours=1):
    """y of the crack tip at time ``t`` (default: the end of the log): the lowest y of the
    breaks up to t [within ``|x - xc| < band``] [that have ``min_neighbours`` other breaks within
    ``d`` by then]. NaN if there is none."""
    times, ytip = tip_history(breaks, xc, band, d, min_neighbours)
    if len(times) == 0:
        return float('nan')
    if t is None:
        return float(ytip[-1])
    k = np.searchsorted(times, t, side='right') - 1
    return float(ytip[k]) if k >= 0 else float('nan')


def _tip_at(breaks, times, xc, band, d, min_neighbours):
    th, yh = tip_history(breaks, xc, band, d, min_neighbours)
    times = np.atleast_1d(np.asarray(times, dtype=float))
    k = np.searchsorted(th, times, side='right') - 1
    out = np.full(len(times), np.nan)
    ok = k >= 0
    out[ok] = yh[k[ok]]
    return out


def tip_depth(breaks, y_top, times, xc=None, band=None, d=None, min_neighbours=1,
              empty=np.nan):
    """Depth of the crack tip below ``y_top`` at each of ``times``: ``y_top - y_tip(t)``;
    ``empty`` (default NaN) where there is no crack yet. Filters as :func:`crack_tip`."""
    depth = y_top - _tip_at(breaks, times, xc, band, d, min_neighbours)
    return np.where(np.isnan(depth), empty, depth)


def crack_length(breaks, y_start, t=None, xc=None, band=None, d=None, min_neighbours=1):
    """Crack length ``y_start - y_tip(t)`` (NaN before the first counted break)."""
    return y_start - crack_tip(breaks, t, xc, band, d, min_neighbours)


def break_through_time(breaks, y_bottom, tol=0.0, xc=None, band=None, d=None,
                       min_neighbours=1):
    """First time the crack tip reaches ``y_bottom + tol`` (the crack crosses the sample); NaN if
    it never does. Filters as :func:`crack_tip`."""
    th, yh = tip_history(breaks, xc, band, d, min_neighbours)
    hit = np.nonzero(yh <= y_bottom + tol)[0]
    return float(th[hit[0]]) if len(hit) else float('nan')


def _xy_id(frame):
    return (np.asarray(frame['id']), np.asarray(frame['x'], dtype=float),
            np.asarray(frame['y'], dtype=float))


def crack_opening(ref, cur, xc, band, ybins, mask=None, period=None):
    """Crack opening per depth bin from a reference and a current frame.

    ref, cur : :class:`sphdem.dump.Frame` (or dicts) with ``id``, ``x``, ``y`` columns; rows are
        matched by id (any order; atoms missing from either frame are skipped).
    xc, band : crack axis and half-width of the two strips (xc - band, xc) and (xc, xc + band),
        by reference x.
    ybins : bin edges in reference y (increasing).
    mask : optional bool array over the rows of ``ref`` (e.g. ``ref['type'] == 2``, the DEM
        particles).
    period : box length in x for minimum-image displacements (default: from ``ref`` if it is a
        Frame with periodic x, else none).
    Returns :class:`Opening` (y: bin centres, opening: mean ux right - mean ux left, NaN where a
    side is empty, n_left, n_right)."""
    rid, rx, ry = _xy_id(ref)
    cid, cx, _ = _xy_id(cur)
    if mask is not None:
        mask = np.asarray(mask, dtype=bool)
        rid, rx, ry = rid[mask], rx[mask], ry[mask]
    common, ir, ic = np.intersect1d(rid, cid, assume_unique=True, return_indices=True)
    rx, ry, ux = rx[ir], ry[ir], cx[ic] - rx[ir]
    if period is None and getattr(ref, 'periodic', (False,))[0]:
        period = float(ref.lengths[0])
    if period:
        ux = ux - period * np.round(ux / period)
    edges = np.asarray(ybins, dtype=float)
    nb = len(edges) - 1
    b = np.searchsorted(edges, ry, side='right') - 1
    inbin = (b >= 0) & (b < nb)
    left = inbin & (rx > xc - band) & (rx < xc)
    right = inbin & (rx > xc) & (rx < xc + band)
    nl = np.bincount(b[left], minlength=nb)
    nr = np.bincount(b[right], minlength=nb)
    sl = np.bincount(b[left], weights=ux[left], minlength=nb)
    sr = np.bincount(b[right], weights=ux[right], minlength=nb)
    with np.errstate(invalid='ignore', divide='ignore'):
        opening = np.where((nl > 0) & (nr > 0), sr / np.maximum(nr, 1) - sl / np.maximum(nl, 1),
                           np.nan)
    return Opening(0.5 * (edges[1:] + edges[:-1]), opening, nl, nr)


def aspect_ratio(length, opening):
    """Crack aspect ratio ``length / max(opening)`` (NaN bins ignored): the full crack length over
    the largest wall separation (see the module docstring). ``opening`` may be an
    :class:`Opening` or an array."""
    w = opening.opening if isinstance(opening, Opening) else np.asarray(opening, dtype=float)
    if w.size == 0 or np.all(np.isnan(w)):
        return float('nan')
    return float(length / np.nanmax(w))
