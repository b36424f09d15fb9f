#!/usr/bin/env python3
"""How long runs of one deck on different numbers of ranks stay identical (issue 17).

    rank_agreement.py [--tconf T] DIR_REF DIR ...

Each DIR holds a run's breaks.dat (the break log: step time id_low id_high x y z) and, if the
deck writes one, hf_breakthrough.dat. For every DIR against DIR_REF it prints the number of
leading break records that are identical (same step, same bond, in the same order), the step and
time of the first break that differs, the total number of breaks of each, and the break-through
times with their relative difference (times less --tconf, the pump start).
"""
import argparse
import os
import re


def breaks(d):
    out = []
    with open(os.path.join(d, 'breaks.dat')) as fh:
        for line in fh:
            if line.startswith('#') or not line.strip():
                continue
            w = line.split()
            out.append((int(w[0]), float(w[1]), int(w[2]), int(w[3])))
    return out


def breakthrough(d):
    p = os.path.join(d, 'hf_breakthrough.dat')
    if not os.path.exists(p):
        return None
    m = re.search(r'time\s+(\S+)', open(p).read())
    return float(m.group(1)) if m else None


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--tconf', type=float, default=0.0)
    ap.add_argument('dirs', nargs='+')
    a = ap.parse_args()
    ref = breaks(a.dirs[0])
    tref = breakthrough(a.dirs[0])
    print(f'{a.dirs[0]}: {len(ref)} breaks'
          + (f', break-through {1e3 * (tref - a.tconf):.4f} ms' if tref else ''))
    for d in a.dirs[1:]:
        other = breaks(d)
        same = 0
        for x, y in zip(ref, other):
            if (x[0], x[2], x[3]) != (y[0], y[2], y[3]):
                break
            same += 1
        first = (f'first difference at break {same + 1}: step {ref[same][0]} (t = '
                 f'{1e3 * (ref[same][1] - a.tconf):.4f} ms) against step {other[same][0]}'
                 if same < min(len(ref), len(other)) else 'no difference in the common records')
        t = breakthrough(d)
        bt = ''
        if t and tref:
            bt = (f', break-through {1e3 * (t - a.tconf):.4f} ms '
                  f'({100 * (t - tref) / (tref - a.tconf):+.1f}%)')
        print(f'{d}: {len(other)} breaks, {same} leading breaks identical; {first}{bt}')


if __name__ == '__main__':
    main()
