#!/usr/bin/env python3
"""Stress-strain curve and bond breaks of in.lattice_tension.

    plot_tension.py tension.dat [--png tension.png]

Prints the peak stress, the strain at the peak, the initial modulus (fit below 40% of the
peak) and the number of broken bonds; draws the curve and the broken-bond count.
"""
import argparse

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('dat')
    ap.add_argument('--png', default=None)
    a = ap.parse_args()
    d = np.loadtxt(a.dat, comments='#')
    t, eps, sig, intact, broken = d.T
    ipk = int(np.argmax(sig))
    low = (sig < 0.4 * sig[ipk]) & (np.arange(len(sig)) < ipk) & (eps > 0)
    E = np.polyfit(eps[low], sig[low], 1)[0] if low.sum() > 2 else float('nan')
    print(f'peak stress {sig[ipk]:.4g} N/m at strain {eps[ipk]:.4g}; initial modulus {E:.4g} N/m; '
          f'broken bonds {int(broken[-1])} of {int(intact[0] + broken[0])}')
    if a.png:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5.2, 3.6))
        ax.plot(eps * 1e3, sig, '-', color='k', lw=1.2, label='stress')
        ax.set_xlabel('strain (1e-3)')
        ax.set_ylabel('stress (N/m, per unit depth)')
        ax2 = ax.twinx()
        ax2.plot(eps * 1e3, broken, '-', color='tab:red', lw=1, label='broken bonds')
        ax2.set_ylabel('broken bonds', color='tab:red')
        ax.set_title('bonded polydisperse packing in tension')
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print('wrote', a.png)


if __name__ == '__main__':
    main()
