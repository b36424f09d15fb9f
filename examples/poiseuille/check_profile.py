#!/usr/bin/env python3
"""Compare an SPH Poiseuille (or Couette) velocity profile with the series solution.

    check_profile.py profile.dat --L 1e-3 --nu 1e-6 --F 2e-4 [--dt DT] [--tol 0.05] [--png out.png]

profile.dat is the output of 'fix ave/chunk ... cy vx' (bins across the channel). The relative
L2 error  sqrt(sum (v - v_exact)^2 / sum v_exact^2)  is printed for every output time; the
largest over all times t > 0 (start-up included) must be below --tol. The series (Morris, Fox & Zhu 1997; MODEL.md sec. 5):

  v(y,t) = F/(2 nu) y (L - y)
           - sum_n 4 F L^2 / (nu pi^3 (2n+1)^3) sin((2n+1) pi y / L) exp(-(2n+1)^2 pi^2 nu t / L^2)
"""
import argparse
import sys

import numpy as np


def poiseuille(y, t, L, nu, F, nterms=200):
    v = F / (2.0 * nu) * y * (L - y)
    for n in range(nterms):
        k = 2 * n + 1
        v -= 4.0 * F * L**2 / (nu * np.pi**3 * k**3) * np.sin(k * np.pi * y / L) * np.exp(-k**2 * np.pi**2 * nu * t / L**2)
    return v


def couette(y, t, L, nu, V0, nterms=400):
    v = V0 * y / L
    for n in range(1, nterms + 1):
        v += 2.0 * V0 * (-1) ** n / (n * np.pi) * np.sin(n * np.pi * y / L) * np.exp(-n**2 * np.pi**2 * nu * t / L**2)
    return v


def read_ave_chunk(path):
    """Blocks of 'fix ave/chunk': returns [(step, coord[], value[])]."""
    blocks, cur = [], None
    with open(path) as fh:
        for line in fh:
            if line.startswith('#') or not line.strip():
                continue
            w = line.split()
            if len(w) == 3:
                cur = (int(w[0]), [], [])
                blocks.append(cur)
            else:
                cur[1].append(float(w[1]))
                cur[2].append(float(w[3]))
    return [(s, np.array(c), np.array(v)) for s, c, v in blocks]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('profile')
    ap.add_argument('--flow', choices=['poiseuille', 'couette'], default='poiseuille')
    ap.add_argument('--L', type=float, default=1e-3)
    ap.add_argument('--nu', type=float, default=1e-6)
    ap.add_argument('--F', type=float, default=2e-4, help='body force (poiseuille)')
    ap.add_argument('--V0', type=float, default=1.25e-5, help='plate velocity (couette)')
    ap.add_argument('--dt', type=float, required=True, help='time step of the run, s')
    ap.add_argument('--tol', type=float, default=None, help='max relative L2 error at the last output')
    ap.add_argument('--png', default=None)
    a = ap.parse_args()

    blocks = read_ave_chunk(a.profile)
    if not blocks:
        sys.exit('no profile blocks in ' + a.profile)
    errs = []
    for step, y, v in blocks:
        t = step * a.dt
        ve = poiseuille(y, t, a.L, a.nu, a.F) if a.flow == 'poiseuille' else couette(y, t, a.L, a.nu, a.V0)
        err = np.sqrt(np.sum((v - ve) ** 2) / np.sum(ve**2))
        errs.append((t, err))
        print(f'{a.flow}: t = {t:.6g} s  bins {len(y)}  L2 relative error {err:.5f}')
    if a.png:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 4))
        yy = np.linspace(0, a.L, 200)
        for step, y, v in blocks:
            t = step * a.dt
            ve = poiseuille(yy, t, a.L, a.nu, a.F) if a.flow == 'poiseuille' else couette(yy, t, a.L, a.nu, a.V0)
            line, = ax.plot(yy * 1e3, ve * 1e6, '-', lw=1)
            ax.plot(y * 1e3, v * 1e6, 'o', ms=3, color=line.get_color(), label=f't = {t:.3g} s')
        ax.set_xlabel('y (mm)')
        ax.set_ylabel('v_x (µm/s)')
        ax.set_title(f'{a.flow}: SPH (points) vs series (lines)')
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print('wrote', a.png)
    if a.tol is not None:
        later = [(e, t) for t, e in errs if t > 0.0]    # at t = 0 both are zero
        if not later:
            sys.exit('no output at t > 0')
        err, t = max(later)
        ok = err <= a.tol
        print(f'{"PASS" if ok else "FAIL"}: largest error {err:.5f} (at t = {t:.6g} s) over '
              f'{len(later)} outputs, tolerance {a.tol}')
        sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
