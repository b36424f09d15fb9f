#!/usr/bin/env python3
"""Observed order of convergence of a channel flow between two resolutions.

    convergence.py COARSE_PROFILE N_COARSE FINE_PROFILE N_FINE --flow poiseuille
                   [--min-order P] [--max-order Q] [--dtfac F] [--max-fine-error E]

Each profile is the 'fix ave/chunk' output of in.poiseuille or in.couette, run with
dt = F 0.1 dx^2/nu (dx = L/N; F the deck's dtfac, 1 by default), or the deck's final.dump
(a file name ending in .dump: the fluid particles' vx at their y, at the run's last step). The relative L2 error at the last output of each run is taken
against the series solution (check_profile.py), and the order is
log(e_coarse/e_fine) / log(N_fine/N_coarse).
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_profile as cp  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'python'))
from sphdem.dump import read_dump  # noqa: E402


def final_error(path, N, flow, L, nu, F, V0, dtfac=1.0):
    dt = dtfac * 0.1 * (L / N) ** 2 / nu
    if path.endswith('.dump'):
        frame = read_dump(path)[-1]
        step, y, v = frame.timestep, frame['y'], frame['vx']
        fluid = (y > 0.0) & (y < L)    # the walls are the particles outside the channel
        y, v = y[fluid], v[fluid]
    else:
        step, y, v = cp.read_ave_chunk(path)[-1]
    t = step * dt
    ve = cp.poiseuille(y, t, L, nu, F) if flow == 'poiseuille' else cp.couette(y, t, L, nu, V0)
    return math.sqrt(((v - ve) ** 2).sum() / (ve**2).sum()), t


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('coarse')
    ap.add_argument('ncoarse', type=int)
    ap.add_argument('fine')
    ap.add_argument('nfine', type=int)
    ap.add_argument('--flow', choices=['poiseuille', 'couette'], default='poiseuille')
    ap.add_argument('--L', type=float, default=1e-3)
    ap.add_argument('--nu', type=float, default=1e-6)
    ap.add_argument('--F', type=float, default=2e-4)
    ap.add_argument('--V0', type=float, default=2.5e-5)
    ap.add_argument('--min-order', type=float, default=None)
    ap.add_argument('--max-order', type=float, default=None)
    ap.add_argument('--dtfac', type=float, default=1.0, help="the decks' dtfac (1)")
    ap.add_argument('--max-fine-error', type=float, default=None,
                    help='also require the fine run\'s error below this')
    a = ap.parse_args()
    e1, t1 = final_error(a.coarse, a.ncoarse, a.flow, a.L, a.nu, a.F, a.V0, a.dtfac)
    e2, t2 = final_error(a.fine, a.nfine, a.flow, a.L, a.nu, a.F, a.V0, a.dtfac)
    order = math.log(e1 / e2) / math.log(a.nfine / a.ncoarse)
    print(f'{a.flow}: N={a.ncoarse} error {e1:.5g} (t={t1:.4g} s), N={a.nfine} error {e2:.5g} '
          f'(t={t2:.4g} s), observed order {order:.3f}')
    ok = (a.min_order is None or order >= a.min_order) and (a.max_order is None or order <= a.max_order)
    print(f'{"PASS" if ok else "FAIL"}: order {order:.3f} in [{a.min_order}, {a.max_order}]')
    if a.max_fine_error is not None:
        okf = e2 < a.max_fine_error
        print(f'{"PASS" if okf else "FAIL"}: N={a.nfine} error {e2:.4g} below {a.max_fine_error}')
        ok = ok and okf
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
