#!/usr/bin/env python3
"""Kinetic-energy decay of the 2D Taylor-Green vortex against exp(-4 nu k^2 t), or of another
decaying field against exp(-F nu k^2 t) (--rate-factor F: 2 for the 3D ABC flow of in.abc_3d).

    check_decay.py ke.dat --nu 1e-6 --L 1e-3 [--tol 0.02] [--png ke.png] [--step-change R]
                   [--rate-factor 4]

ke.dat is written by in.taylor_green (columns: time, KE, KE_exact). The decay rate is the
least-squares slope of ln KE against t; its relative error against 4 nu k^2 (k = 2 pi/L) must
be below --tol (MODEL.md sec. 5, issue 3: 2% at 64 particles per period). --step-change R (with
-var adapt, fix sph/predcorr adapt) also asserts that the time step changed by at least the
factor R: the rows come every nout steps, so their time spacings scale with the step. It also
asserts the final KE within --tol of KE_exact at the run's own time.
"""
import argparse
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('ke')
    ap.add_argument('--nu', type=float, default=1e-6)
    ap.add_argument('--L', type=float, default=1e-3)
    ap.add_argument('--tol', type=float, default=None)
    ap.add_argument('--png', default=None)
    ap.add_argument('--step-change', type=float, default=None)
    ap.add_argument('--rate-factor', type=float, default=4.0,
                    help='the exact KE decay rate in units of nu k^2 (4: 2D Taylor-Green)')
    a = ap.parse_args()

    d = np.loadtxt(a.ke, comments='#', ndmin=2)
    t, ke = d[:, 0], d[:, 1]
    k = 2 * np.pi / a.L
    rate_exact = a.rate_factor * a.nu * k**2
    fs = f'{a.rate_factor:g} nu k^2'
    rate = -np.polyfit(t, np.log(ke), 1)[0]
    err = abs(rate - rate_exact) / rate_exact
    print(f'decay: KE decay rate {rate:.6g} 1/s, exact {fs} = {rate_exact:.6g} 1/s, '
          f'relative error {err:.5f} ({len(t)} samples to t = {t[-1]:.4g} s)')
    if a.png:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 3.6))
        ax.semilogy(t * 1e3, ke / ke[0], 'o', ms=3, label='SPH (sph/quintic/viscous)')
        ax.semilogy(t * 1e3, np.exp(-rate_exact * t), '-', label=f'exp(-{fs} t)')
        ax.set_xlabel('t (ms)')
        ax.set_ylabel('KE / KE(0)')
        ax.set_title(f'KE decay: rate error {100 * err:.2f}%')
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print('wrote', a.png)
    ok = True
    if a.step_change is not None:
        dts = np.diff(t)
        ratio = dts.max() / dts.min()
        good = ratio >= a.step_change
        ok = ok and good
        print(f'{"PASS" if good else "FAIL"}: the spacing of the rows (the time step) changed by '
              f'{ratio:.4g}, at least {a.step_change}')
        # the time itself: the final KE against KE_exact at the run's own time (a time that booked
        # the steps before a change at the new step would be off by their difference, and
        # KE_exact with it: 5% at the deck's first change)
        fin = abs(ke[-1] / d[-1, 2] - 1.0)
        good = a.tol is None or fin <= a.tol
        ok = ok and good
        print(f'{"PASS" if good else "FAIL"}: final KE / exp(-{fs} t) - 1 = {fin:.5f} at '
              f't = {t[-1]:.5g} s')
    if a.tol is not None:
        good = err <= a.tol
        ok = ok and good
        print(f'{"PASS" if good else "FAIL"}: decay-rate error {err:.5f}, tolerance {a.tol}')
    if a.tol is not None or a.step_change is not None:
        sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
