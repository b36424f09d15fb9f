"""Trends of a sweep repeated over several random packings (seeds), with the packing's own offset
removed.

A sweep over a parameter p (e.g. the fluid viscosity) gives one value t[s, k] per seed s and
parameter value p_k. Discrete fracture in a random packing scatters strongly between packings, and
part of that scatter is a property of the packing (a slow packing is slow at every p). The
additive model on the logarithm,

    ln t[s, k] = a_s + b_k,     b_0 = 0                                    (two-way fixed effects)

separates the packing's offset a_s from the effect of the parameter, exp(b_k) = t(p_k) / t(p_0)
for the same packing. It is fitted by least squares over the finite entries (a run that failed is
NaN and simply left out). The residual standard deviation sigma measures the scatter that is
neither packing nor parameter; the standard error of a difference b_k - b_j comes from the fit's
covariance. The pooled slope d ln t / d ln p (one slope, one offset per seed) is

    ln t[s, k] = a_s + beta ln p_k.

* :func:`fixed_effects`: exp(b_k), sigma, the covariance of b, the per-seed offsets;
* :func:`pooled_slope`: beta and its standard error (over all p or a sub-range);
* :func:`largest_decrease`: the largest drop of b between neighbouring p, in units of its standard
  error (a trend "does not decrease" at the 2-sigma level when this is below 2; with
  ``sign=-1``, the largest rise, for a trend that should not increase).

A quantity that can be zero (a crack aspect ratio before the crack starts) cannot be fitted on its
logarithm: with ``log=False`` both fits use the value itself, t[s, k] = a_s + b_k and
t[s, k] = a_s + beta ln p_k; the effect is then the difference b_k = t(p_k) - t(p_0).

Dimensionless, no units.
"""
import numpy as np

__all__ = ['fixed_effects', 'pooled_slope', 'largest_decrease']


def _fit(A, y):
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    resid = y - A @ coef
    dof = len(y) - np.linalg.matrix_rank(A)
    s2 = float(resid @ resid) / dof if dof > 0 else float('nan')
    cov = s2 * np.linalg.pinv(A.T @ A)
    return coef, cov, np.sqrt(s2), dof


def _values(t, log):
    """The fitted values: ln t over the finite, positive entries (log) or t over the finite ones;
    NaN where an entry is left out."""
    t = np.asarray(t, dtype=float)
    if not log:
        return t
    with np.errstate(divide='ignore', invalid='ignore'):
        return np.where(np.isfinite(t) & (t > 0), np.log(t), np.nan)


def fixed_effects(t, log=True):
    """Fit ln t[s, k] = a_s + b_k (b_0 = 0) over the finite, positive entries of the 2-D array t
    (seeds x parameter values). Returns a dict: effect = exp(b) (length K, effect[0] = 1),
    b, cov (K x K covariance of b, zero row/column for b_0), sigma (residual standard deviation
    of ln t), dof, offset = exp(a_s). With log=False the fit is t[s, k] = a_s + b_k over the
    finite entries, effect = b and offset = a_s."""
    v = _values(t, log)
    S, K = v.shape
    rows, y = [], []
    for s in range(S):
        for k in range(K):
            if np.isfinite(v[s, k]):
                r = np.zeros(S + K - 1)
                r[s] = 1.0
                if k > 0:
                    r[S + k - 1] = 1.0
                rows.append(r)
                y.append(v[s, k])
    coef, cov, sigma, dof = _fit(np.array(rows), np.array(y))
    b = np.r_[0.0, coef[S:]]
    cb = np.zeros((K, K))
    cb[1:, 1:] = cov[S:, S:]
    back = np.exp if log else (lambda v: v)
    return dict(effect=back(b), b=b, cov=cb, sigma=sigma, dof=dof, offset=back(coef[:S]))


def pooled_slope(p, t, lo=0, hi=None, log=True):
    """The pooled slope beta of ln t[s, k] = a_s + beta ln p_k over the parameter values
    p[lo:hi] (finite, positive entries only). With log=False: t[s, k] = a_s + beta ln p_k over
    the finite entries. Returns (beta, standard error)."""
    p = np.asarray(p, dtype=float)
    v = _values(t, log)
    hi = len(p) if hi is None else hi
    S = v.shape[0]
    rows, y = [], []
    for s in range(S):
        for k in range(lo, hi):
            if np.isfinite(v[s, k]):
                r = np.zeros(S + 1)
                r[s] = 1.0
                r[S] = np.log(p[k])
                rows.append(r)
                y.append(v[s, k])
    coef, cov, _, _ = _fit(np.array(rows), np.array(y))
    return float(coef[S]), float(np.sqrt(cov[S, S]))


def largest_decrease(fe, sign=1):
    """The largest drop b_k - b_{k+1} between neighbouring parameter values, in standard errors of
    that difference, from a :func:`fixed_effects` result. Returns (z, k): z <= 0 when b never
    decreases; k is the index of the left value of the worst pair. sign=-1 gives the largest
    rise b_{k+1} - b_k instead."""
    b, cov = sign * fe['b'], fe['cov']
    z = []
    for k in range(len(b) - 1):
        var = cov[k, k] + cov[k + 1, k + 1] - 2.0 * cov[k, k + 1]
        d = b[k] - b[k + 1]
        z.append(d / np.sqrt(var) if var > 0 else (np.inf * np.sign(d) if d != 0 else 0.0))
    k = int(np.nanargmax(z))
    return float(z[k]), k
