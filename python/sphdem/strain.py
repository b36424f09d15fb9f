"""Strain from wall positions and the steady strain rate.

With the gap between two walls g(t) = hi(t) - lo(t) (less any constant thickness, e.g. of DEM
layers, via ``offset``):

* engineering strain  e(t) = g(t)/g(0) - 1   (negative in shortening)
* true (logarithmic) strain  eps(t) = ln(g(t)/g(0))
* the steady rate: the slope of a least-squares line of strain against time over a time window,
  with the coefficient of determination R^2 of that line (1 = exactly linear).
"""
from collections import namedtuple

import numpy as np

__all__ = ['wall_gap', 'engineering_strain', 'true_strain', 'strain_rate', 'RateFit']

#: result of :func:`strain_rate`: slope (1/s), intercept, R^2, number of points and the window used
RateFit = namedtuple('RateFit', 'rate intercept r2 n window')


def wall_gap(lo, hi, offset=0.0):
    """Gap between two walls, ``hi - lo - offset`` (offset: the constant thickness of whatever
    sits between the walls and the material, e.g. DEM plates)."""
    return np.asarray(hi, dtype=float) - np.asarray(lo, dtype=float) - offset


def _gap(lo, hi, offset):
    return wall_gap(lo, hi, offset) if hi is not None else np.asarray(lo, dtype=float) - offset


def engineering_strain(lo, hi=None, offset=0.0, ref=None):
    """Engineering strain ``gap/gap_ref - 1``. Pass either the gap itself (``lo`` = gap array,
    ``hi`` = None) or the two wall positions. ``ref`` is the reference gap (default: the first
    value)."""
    g = _gap(lo, hi, offset)
    g0 = g[0] if ref is None else ref
    return g / g0 - 1.0


def true_strain(lo, hi=None, offset=0.0, ref=None):
    """True (logarithmic) strain ``ln(gap/gap_ref)``; arguments as :func:`engineering_strain`."""
    g = _gap(lo, hi, offset)
    g0 = g[0] if ref is None else ref
    return np.log(g / g0)


def strain_rate(t, strain, window=None, fraction=None):
    """Steady strain rate by a least-squares line ``strain = rate * t + intercept``.

    window : (t0, t1): use the points with t0 <= t <= t1;
    fraction : f in (0, 1]: use the last fraction f of the time span (0.5 = the second half);
    neither: all points.
    Returns :class:`RateFit` (rate, intercept, r2, n, window). R^2 = 1 - SS_res/SS_tot (1 when
    the strain is constant too, so that a resting sample gives rate 0, R^2 1)."""
    t = np.asarray(t, dtype=float)
    s = np.asarray(strain, dtype=float)
    if window is None and fraction is not None:
        if not 0 < fraction <= 1:
            raise ValueError('strain_rate: fraction must be in (0, 1]')
        window = (t[-1] - fraction * (t[-1] - t[0]), t[-1])
    if window is None:
        window = (t.min(), t.max())
    sel = (t >= window[0]) & (t <= window[1]) & np.isfinite(s)
    n = int(sel.sum())
    if n < 2:
        raise ValueError(f'strain_rate: {n} point(s) in the window {window}, need 2')
    ts, ss = t[sel], s[sel]
    rate, icpt = np.polyfit(ts, ss, 1)
    res = ss - (rate * ts + icpt)
    sstot = float(np.sum((ss - ss.mean()) ** 2))
    r2 = 1.0 - float(np.sum(res ** 2)) / sstot if sstot > 0 else 1.0
    return RateFit(float(rate), float(icpt), r2, n, tuple(float(w) for w in window))
