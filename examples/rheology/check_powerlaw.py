#!/usr/bin/env python3
"""Compare the steady SPH profile of a power-law Poiseuille flow with the analytic solution.

    check_powerlaw.py profile.dat --n 0.5 [--mumin 0.01 --mumax 10] [--tol 0.01] [--png out.png]

profile.dat is the output of in.powerlaw_poiseuille ('fix ave/chunk ... vx f_mu', bins across
the channel). The reference is the steady solution of the bounded law that the deck gives the
pair style (physics/sphdem_viscosity.h, MODEL.md sec. 5):

  tau(y) = rho0 F (L/2 - y)                       shear stress, walls at y = 0 and L
  tau = mu_eff gdot,  mu_eff = clip(K (gdot/2)^(n-1), mu_min, mu_max)   (eII = gdot/2)

Unbounded, gdot = (|tau| / K_g)^(1/n) with K_g = K 2^(1-n), and MODEL.md's profile

  u(y) = n/(n+1) (rho0 F / K_g)^(1/n) ((L/2)^((n+1)/n) - |y - L/2|^((n+1)/n)).

Where that mu_eff lies outside the bounds, gdot = |tau| / bound (the law is monotone, so this
inversion is exact); u is the integral of gdot from the wall (adaptive quadrature, scipy). The
script prints the relative L2 error of the last profile, the change over the last output
interval (steadiness), the part of the channel the bounds act on, and the error of mu_eff
binned against the law at the analytic rate in the outer half of the channel. --tol bounds the L2 error of the last profile.
"""
import argparse
import sys

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq


def read_blocks(path):
    """Blocks of 'fix ave/chunk' with columns chunk coord count vx mu: [(step, y, vx, mu)]."""
    blocks, cur = [], None
    with open(path) as fh:
        for line in fh:
            if line.startswith('#') or not line.strip():
                continue
            w = line.split()
            if len(w) == 3:
                cur = (int(w[0]), [], [], [])
                blocks.append(cur)
            else:
                cur[1].append(float(w[1]))
                cur[2].append(float(w[3]))
                cur[3].append(float(w[4]) if len(w) > 4 else np.nan)
    return [(s, np.array(y), np.array(v), np.array(m)) for s, y, v, m in blocks]


class Law:
    """The bounded law of physics/sphdem_viscosity.h in simple shear (eII = gdot/2), with the
    Papanastasiou-regularised yield stress tauy (rate scale m) of Herschel-Bulkley."""

    def __init__(self, K, n, mumin, mumax, tauy=0.0, m=0.0):
        self.K, self.n, self.mumin, self.mumax, self.tauy, self.m = K, n, mumin, mumax, tauy, m

    def mu(self, gdot):
        e = np.maximum(np.abs(gdot) / 2.0, 1e-300)
        mu = self.K * e ** (self.n - 1.0)
        if self.tauy > 0.0:
            mu = mu - 0.5 * self.tauy * np.expm1(-self.m * e) / e
        return np.clip(mu, self.mumin, self.mumax)

    def gdot(self, tau):
        """Shear rate at shear stress tau >= 0 (the inverse of tau = mu_eff(gdot) gdot)."""
        if tau <= 0.0:
            return 0.0
        if self.tauy > 0.0:
            # tau(gdot) = mu(gdot) gdot is increasing: bracket and solve
            hi = tau / self.mumin if self.mumin > 0.0 else 1.0
            while float(self.mu(hi)) * hi < tau:
                hi *= 2.0
            return brentq(lambda g: float(self.mu(g)) * g - tau, 0.0, hi, xtol=1e-16, rtol=1e-13)
        kg = self.K * 2.0 ** (1.0 - self.n)
        g = (tau / kg) ** (1.0 / self.n)
        m = tau / g
        if m > self.mumax:
            return tau / self.mumax
        if m < self.mumin:
            return tau / self.mumin
        return g

    def bounded(self, tau):
        kg = self.K * 2.0 ** (1.0 - self.n)
        if tau <= 0.0:
            return True
        if self.tauy > 0.0:
            g = self.gdot(tau)
            return float(self.mu(g)) in (self.mumin, self.mumax)
        m = tau / (tau / kg) ** (1.0 / self.n)
        return m > self.mumax or m < self.mumin


def profile(y, L, rho0, F, law):
    """Steady u(y) of the bounded law, y in [0, L]."""
    out = np.empty_like(y)
    for k, yy in enumerate(y):
        s = min(yy, L - yy)    # distance from the nearer wall
        out[k], _ = quad(lambda z: law.gdot(rho0 * F * (L / 2.0 - z)), 0.0, s, limit=200,
                         epsabs=0.0, epsrel=1e-11)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('profile')
    ap.add_argument('--n', type=float, required=True, help='flow index of the deck')
    ap.add_argument('--mumin', type=float, default=0.01, help='mu_min / mu_ref, as the deck')
    ap.add_argument('--mumax', type=float, default=5.0, help='mu_max / mu_ref, as the deck')
    ap.add_argument('--L', type=float, default=1e-3)
    ap.add_argument('--rho0', type=float, default=1000.0)
    ap.add_argument('--F', type=float, default=2e-4)
    ap.add_argument('--muref', type=float, default=1e-3)
    ap.add_argument('--tauy', type=float, default=0.0, help='yield stress / wall shear stress, as the deck')
    ap.add_argument('--mreg', type=float, default=2000.0, help='Papanastasiou m (s), as the deck')
    ap.add_argument('--tol', type=float, default=None, help='max relative L2 error of the last profile')
    ap.add_argument('--steady', type=float, default=None,
                    help='max relative L2 change of the profile over the last output interval')
    ap.add_argument('--coarse', nargs=2, metavar=('PROFILE', 'N'), default=None,
                    help='the profile of a coarser run and its N: prints the observed order')
    ap.add_argument('--min-order', type=float, default=None, help='with --coarse: the least order')
    ap.add_argument('--png', default=None)
    a = ap.parse_args()

    eIIw = a.rho0 * a.F * a.L / 2.0 / a.muref / 2.0
    K = a.muref / eIIw ** (a.n - 1.0)
    law = Law(K, a.n, a.mumin * a.muref, a.mumax * a.muref,
              a.tauy * a.rho0 * a.F * a.L / 2.0, a.mreg)
    blocks = read_blocks(a.profile)
    if len(blocks) < 2:
        sys.exit('need at least two profile blocks in ' + a.profile)
    step, y, v, mu = blocks[-1]
    ue = profile(y, a.L, a.rho0, a.F, law)
    err = np.sqrt(np.sum((v - ue) ** 2) / np.sum(ue ** 2))
    vprev = blocks[-2][2]
    change = np.sqrt(np.sum((v - vprev) ** 2) / np.sum(v ** 2))
    tau = a.rho0 * a.F * np.abs(a.L / 2.0 - y)
    frac = np.mean([law.bounded(t) for t in tau])
    gd = np.array([law.gdot(t) for t in tau])
    mue = law.mu(gd)
    # mu_eff against the law at the analytic rate, in the outer half of the channel (|tau| above
    # half the wall stress: at the centre eII -> 0 and the law is singular for n != 1)
    outer = (tau > 0.25 * a.rho0 * a.F * a.L) & np.array([not law.bounded(t) for t in tau])
    muerr = np.sqrt(np.mean(((mu - mue) / mue)[outer] ** 2)) if np.any(outer) and np.all(np.isfinite(mu)) else np.nan
    print(f'power-law Poiseuille: n {a.n} K {K:.6g} Pa s^n  bins {len(y)}  step {step}')
    print(f'  bounded part of the channel {frac:.3f}  centre speed SPH {np.max(v):.6g} analytic {np.max(ue):.6g} m/s')
    print(f'  relative L2 error {err:.6f}  change over the last interval {change:.2e}  '
          f'mu_eff rms error (outer half) {muerr:.4f}')
    order = None
    if a.coarse:
        sc, yc, vc, _ = read_blocks(a.coarse[0])[-1]
        uc = profile(yc, a.L, a.rho0, a.F, law)
        errc = np.sqrt(np.sum((vc - uc) ** 2) / np.sum(uc ** 2))
        order = np.log(errc / err) / np.log(len(y) / float(a.coarse[1]))
        print(f'  coarse N {a.coarse[1]}: error {errc:.6f}; observed order {order:.3f}')
    if a.png:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 4))
        yy = np.linspace(0.0, a.L, 201)
        ax.plot(yy * 1e3, profile(yy, a.L, a.rho0, a.F, law) * 1e6, '-', lw=1, label='analytic')
        ax.plot(y * 1e3, v * 1e6, 'o', ms=3, label='SPH')
        ax.set_xlabel('y (mm)')
        ax.set_ylabel('v_x (µm/s)')
        ax.set_title(f'power-law Poiseuille, n = {a.n:g}')
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print('wrote', a.png)
    ok = True
    if a.tol is not None and not err <= a.tol:
        print(f'FAIL: error {err:.6f} above {a.tol}')
        ok = False
    if a.steady is not None and not change <= a.steady:
        print(f'FAIL: not steady, change {change:.2e} above {a.steady}')
        ok = False
    if a.min_order is not None and not (order is not None and order >= a.min_order):
        print(f'FAIL: order {order} below {a.min_order}')
        ok = False
    if a.tol is not None or a.steady is not None or a.min_order is not None:
        print('PASS' if ok else 'FAIL')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
