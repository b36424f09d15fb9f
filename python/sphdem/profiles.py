"""Profiles for flow benchmarks (Couette, Poiseuille, ...).

:func:`bin_profile` bins a per-atom quantity (e.g. vx) against a coordinate (e.g. y): with bin
edges e_0 < e_1 < ... < e_n, atom i falls in bin k when e_k <= coord_i < e_{k+1} (the last bin
also takes coord == e_n). :func:`relative_errors` compares a profile with an analytic solution:

* L2 = sqrt(sum_k (m_k - a_k)^2 / sum_k a_k^2)
* Linf = max_k |m_k - a_k| / max_k |a_k|

over the bins with data (m_k the binned mean, a_k the analytic value at the bin centre).
"""
from collections import namedtuple

import numpy as np

__all__ = ['bin_profile', 'relative_errors', 'Profile']

#: result of :func:`bin_profile`: bin centres, mean, count and standard deviation per bin
Profile = namedtuple('Profile', 'centres mean count std')


def bin_profile(coord, value, edges):
    """Mean of ``value`` per bin of ``coord``. ``edges``: increasing bin edges (array), or an
    int n for n equal bins over [min, max] of coord. Returns :class:`Profile`; mean and std are
    NaN in empty bins."""
    coord = np.asarray(coord, dtype=float).ravel()
    value = np.asarray(value, dtype=float).ravel()
    if coord.shape != value.shape:
        raise ValueError('bin_profile: coord and value differ in length')
    if np.isscalar(edges):
        edges = np.linspace(coord.min(), coord.max(), int(edges) + 1)
    edges = np.asarray(edges, dtype=float)
    if np.any(np.diff(edges) <= 0):
        raise ValueError('bin_profile: edges must increase')
    nb = len(edges) - 1
    k = np.searchsorted(edges, coord, side='right') - 1
    k[coord == edges[-1]] = nb - 1
    ok = (k >= 0) & (k < nb)
    cnt = np.bincount(k[ok], minlength=nb)
    s1 = np.bincount(k[ok], weights=value[ok], minlength=nb)
    s2 = np.bincount(k[ok], weights=value[ok] ** 2, minlength=nb)
    with np.errstate(invalid='ignore', divide='ignore'):
        mean = np.where(cnt > 0, s1 / cnt, np.nan)
        var = np.where(cnt > 0, s2 / cnt - mean ** 2, np.nan)
    std = np.sqrt(np.maximum(var, 0.0))
    return Profile(0.5 * (edges[1:] + edges[:-1]), mean, cnt, std)


def relative_errors(centres, mean, analytic):
    """Relative L2 and Linf errors of a profile against ``analytic`` (a callable of the bin
    centres, or an array of its values there). Bins where the mean is NaN are skipped. Returns
    ``{'L2': ..., 'Linf': ..., 'n': number of bins used}``."""
    if isinstance(centres, Profile):
        raise TypeError('relative_errors: pass profile.centres, profile.mean')
    c = np.asarray(centres, dtype=float)
    m = np.asarray(mean, dtype=float)
    a = np.asarray(analytic(c) if callable(analytic) else analytic, dtype=float)
    ok = np.isfinite(m)
    m, a = m[ok], a[ok]
    if not ok.any():
        raise ValueError('relative_errors: no bins with data')
    l2 = float(np.sqrt(np.sum((m - a) ** 2) / np.sum(a ** 2)))
    linf = float(np.max(np.abs(m - a)) / np.max(np.abs(a)))
    return {'L2': l2, 'Linf': linf, 'n': int(ok.sum())}
