#!/usr/bin/env python3
"""Bond-break records of pair dem/latticebond agree between runs (ranks, newton settings).

    compare_breaks.py [--min-breaks N] A/breaks.dat B/breaks.dat ...

Each line is 'step time id_low id_high x y z'. The (step, id_low, id_high) records must be
identical, in order, and the bond midpoints agree to 1e-9 m.
"""
import argparse
import sys


def read(path):
    rec = []
    with open(path) as fh:
        for line in fh:
            if line.startswith('#') or not line.strip():
                continue
            w = line.split()
            rec.append(((int(w[0]), int(w[2]), int(w[3])), tuple(float(v) for v in w[4:7])))
    return rec


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--min-breaks', type=int, default=1)
    ap.add_argument('files', nargs='+')
    a = ap.parse_args()
    ref = read(a.files[0])
    ok = len(ref) >= a.min_breaks
    print(f'{a.files[0]}: {len(ref)} breaks (at least {a.min_breaks} required)')
    for f in a.files[1:]:
        other = read(f)
        same = [r[0] for r in ref] == [o[0] for o in other]
        dpos = max((max(abs(p - q) for p, q in zip(r[1], o[1])) for r, o in zip(ref, other)), default=0.0)
        good = same and dpos <= 1e-9
        ok &= good
        print(f'{f}: {len(other)} breaks, records {"identical" if same else "DIFFER"}, largest midpoint difference {dpos:.2e} m')
    print('1 passed, 0 failed' if ok else '0 passed, 1 failed')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
