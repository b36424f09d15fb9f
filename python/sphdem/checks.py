"""Pass/fail reports of the examples' check scripts.

    >>> code = report([('L2 v', 0.012, 0.05), ('L2 p', float('nan'), 0.15)])   # doctest: +SKIP
    PASS: L2 v = 0.0120, tolerance 0.05
    FAIL: L2 p = nan, tolerance 0.15
    1 passed, 1 failed
"""

__all__ = ['report']


def report(checks, word='tolerance', fmt='.4f'):
    """Print PASS or FAIL for every (name, value, bound) of ``checks`` (value <= bound passes; a
    NaN value fails) and, if there are any, the counts. Returns the exit code: 1 if one failed."""
    bad = 0
    for name, val, tol in checks:
        ok = bool(val <= tol)
        bad += not ok
        print(f"{'PASS' if ok else 'FAIL'}: {name} = {val:{fmt}}, {word} {tol}")
    if checks:
        print(f'{len(checks) - bad} passed, {bad} failed')
    return 1 if bad else 0
