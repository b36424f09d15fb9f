#!/usr/bin/env python3
"""Compare the final state of robustness runs (unittest/robustness/in.*).

    compare_runs.py [--rtol R] [--min-breaks N] REF_DIR OTHER_DIR [OTHER_DIR ...]
    compare_runs.py [--rtol R] [--min-breaks N] --restart WHOLE_DIR FIRST_DIR SECOND_DIR

Each directory holds final.dump ('write_dump ... modify sort id format float %.17g'), state.dat
(one line of global numbers) and optionally breaks.dat (the breaklog of pair dem/latticebond).
Per-atom columns must agree to rtol relative to the largest magnitude of their column (so that
values that should be zero are judged on the column's scale), state.dat entries to rtol
relative to themselves, and the bond-break records (step, id_low, id_high) must be identical,
in order, with midpoints within rtol relative of the lattice coordinates. With --restart, the
second half of a split run (SECOND_DIR) is compared with the unbroken run (WHOLE_DIR), and the
break records of both halves (FIRST_DIR then SECOND_DIR) with the unbroken run's. rtol 0
demands bitwise equality (--state-rtol sets the tolerance of state.dat apart). Prints the
largest differences found.
"""
import argparse
import os
import sys

import numpy as np


def dump(path):
    with open(path) as fh:
        lines = fh.read().splitlines()
    k = max(i for i, l in enumerate(lines) if l.startswith('ITEM: ATOMS'))
    cols = lines[k].split()[2:]
    return cols, np.array([[float(w) for w in l.split()] for l in lines[k + 1:] if l.strip()])


def state(path):
    with open(path) as fh:
        rows = [l.split() for l in fh if l.strip() and not l.startswith('#')]
    return np.array([float(w) for w in rows[-1]])


def breaks(*paths):
    rec = []
    for p in paths:
        if not os.path.exists(p):
            return None
        with open(p) as fh:
            for line in fh:
                if line.startswith('#') or not line.strip():
                    continue
                w = line.split()
                rec.append(((int(w[0]), int(w[2]), int(w[3])), tuple(float(v) for v in w[4:7])))
    return rec


def compare(ref_dir, other_dir, first_dir, rtol, min_breaks, state_rtol=None):
    state_rtol = rtol if state_rtol is None else state_rtol
    ok = True
    cols, a = dump(os.path.join(ref_dir, 'final.dump'))
    c2, b = dump(os.path.join(other_dir, 'final.dump'))
    if c2 != cols or a.shape != b.shape:
        print(f'FAIL {other_dir}: dump columns {c2} shape {b.shape}, reference {cols} {a.shape}')
        return False
    scale = np.maximum(np.abs(a).max(axis=0), 1e-300)
    rel = (np.abs(b - a) / scale).max(axis=0)
    nbit = int(np.count_nonzero(a != b))
    worst = float(rel.max())
    ok &= worst <= rtol
    print(f'{other_dir}: per-atom largest column-relative difference {worst:.3e} ('
          + ' '.join(f'{c}={r:.1e}' for c, r in zip(cols, rel)) + f'); {nbit} of {a.size} values '
          + ('differ' if nbit else 'differ: bitwise identical'))
    sa = state(os.path.join(ref_dir, 'state.dat'))
    sb = state(os.path.join(other_dir, 'state.dat'))
    if sa.shape != sb.shape:
        print(f'FAIL {other_dir}: state.dat has {sb.size} entries, reference {sa.size}')
        return False
    srel = np.abs(sb - sa) / np.maximum(np.abs(sa), 1e-300)
    srel[(sa == 0) & (sb == 0)] = 0.0
    ok &= float(srel.max()) <= state_rtol
    print(f'{other_dir}: state.dat largest relative difference {srel.max():.3e} '
          f'(reference {" ".join(f"{v:.10g}" for v in sa)})')
    ra = breaks(os.path.join(ref_dir, 'breaks.dat'))
    if ra is not None:
        parts = ([os.path.join(first_dir, 'breaks.dat')] if first_dir else []) + \
                [os.path.join(other_dir, 'breaks.dat')]
        rb = breaks(*parts)
        if rb is None:
            print(f'FAIL {other_dir}: no breaks.dat')
            return False
        same = [r[0] for r in ra] == [r[0] for r in rb]
        dpos = max((max(abs(p - q) for p, q in zip(r[1], o[1])) for r, o in zip(ra, rb)),
                   default=0.0)
        pscale = max((max(abs(p) for p in r[1]) for r in ra), default=1.0)
        good = same and len(ra) >= min_breaks and dpos <= rtol * pscale
        ok &= good
        steps = sorted({r[0][0] for r in ra})
        print(f'{other_dir}: {len(rb)} bond breaks (reference {len(ra)}, at least {min_breaks} '
              f'required, steps {steps[0] if steps else "-"}..{steps[-1] if steps else "-"}), '
              f'records {"identical" if same else "DIFFER"}, largest midpoint difference '
              f'{dpos:.2e} m')
    return ok


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--rtol', type=float, default=1e-10)
    ap.add_argument('--min-breaks', type=int, default=0)
    ap.add_argument('--restart', action='store_true')
    ap.add_argument('--state-rtol', type=float, default=None,
                    help='tolerance of the state.dat entries (default: rtol); sums over atoms '
                         'that only thermo reads (kinetic energy, centre-of-mass velocity) '
                         'depend on the decomposition at round-off even when every atom agrees')
    ap.add_argument('dirs', nargs='+')
    a = ap.parse_args()
    if a.restart:
        if len(a.dirs) != 3:
            ap.error('--restart needs WHOLE_DIR FIRST_DIR SECOND_DIR')
        ok = compare(a.dirs[0], a.dirs[2], a.dirs[1], a.rtol, a.min_breaks, a.state_rtol)
    else:
        ok = True
        for d in a.dirs[1:]:
            ok &= compare(a.dirs[0], d, None, a.rtol, a.min_breaks, a.state_rtol)
    print(f'rtol {a.rtol:g}: ' + ('1 passed, 0 failed' if ok else '0 passed, 1 failed'))
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
