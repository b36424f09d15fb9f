#!/usr/bin/env python3
"""Analytic Stokes flow around a circular viscous inclusion in 2D pure shear (plane strain).

A disk of radius R and viscosity mu_i in an unbounded matrix of viscosity mu_m; far from it the
matrix flows in pure shear v = (e x, -e y) at zero mean pressure. Schmid & Podladchikov (2003,
Geophys. J. Int. 155, 269) give the solution in complex potentials; the same field follows from
the stream function psi = f(r) sin(2 theta) (v_r = (1/r) d psi/d theta, v_theta = -d psi/dr):

  inside (r < R):   f = B r^2,                      a uniform pure shear at rate 2B
  outside (r > R):  f = (e/2) r^2 + C + D / r^2

Continuity of velocity and of the tractions sigma_rr, sigma_rtheta at r = R gives, with
lam = (mu_i - mu_m) / (mu_i + mu_m):

  D = (e/2) lam R^4,   C = -e lam R^2,   2B = e (1 - lam) = e * 2 mu_m / (mu_m + mu_i)

so the inclusion deforms uniformly at  e_in = 2 mu_m / (mu_m + mu_i) e  (the factor of
Schmid & Podladchikov eq. 33 in 2D), and the pressures are

  inside:   p = 0
  outside:  p = 4 mu_m C cos(2 theta) / r^2 = -4 mu_m e lam (R/r)^2 cos(2 theta)

(p > 0 compressive). The rigid limit (mu_i -> inf, lam = 1): no deformation inside, and
p = -4 mu_m e (R/r)^2 cos 2theta: low pressure where the matrix stretches past the disk
(theta = 0, the extension direction), high where it converges onto it. The velocity outside:

  v_r     = (2 f / r) cos 2theta = (e r + 2C/r + 2D/r^3) cos 2theta
  v_theta = -f' sin 2theta       = -(e r - 2D/r^3) sin 2theta

`check()` verifies the formulas numerically (divergence-free, Stokes momentum balance by finite
differences, continuity of velocity and traction at r = R), independently of the derivation.

    analytic.py [--check]      prints the factors for the viscosity ratios of the benchmark
"""
import argparse
import sys

import numpy as np


def coefficients(e, R, mu_m, mu_i):
    lam = (mu_i - mu_m) / (mu_i + mu_m)
    return dict(lam=lam, C=-e * lam * R * R, D=0.5 * e * lam * R ** 4, e_in=e * (1.0 - lam))


def velocity(x, y, e, R, mu_m, mu_i):
    """(vx, vy) at points (x, y) (arrays), inclusion centred at the origin."""
    c = coefficients(e, R, mu_m, mu_i)
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    r2 = x * x + y * y
    r = np.sqrt(r2)
    rs = np.where(r > 0, r, 1.0)
    cos_t, sin_t = np.where(r > 0, x / rs, 1.0), np.where(r > 0, y / rs, 0.0)
    cos2, sin2 = cos_t * cos_t - sin_t * sin_t, 2.0 * sin_t * cos_t
    vr = (e * rs + 2.0 * c['C'] / rs + 2.0 * c['D'] / rs ** 3) * cos2
    vt = -(e * rs - 2.0 * c['D'] / rs ** 3) * sin2
    vx_out = vr * cos_t - vt * sin_t
    vy_out = vr * sin_t + vt * cos_t
    inside = r < R
    return np.where(inside, c['e_in'] * x, vx_out), np.where(inside, -c['e_in'] * y, vy_out)


def pressure(x, y, e, R, mu_m, mu_i):
    """Pressure (compressive positive, zero far away and inside)."""
    c = coefficients(e, R, mu_m, mu_i)
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    r2 = x * x + y * y
    r2s = np.where(r2 > 0, r2, 1.0)
    cos2 = (x * x - y * y) / r2s
    return np.where(r2 < R * R, 0.0, 4.0 * mu_m * c['C'] * cos2 / r2s)


def velocity_simple(x, y, gdot, R, mu_m, mu_i):
    """Simple shear v = (gdot y, 0) far away, a free (torque-free) circular inclusion: the rigid
    rotation at omega = -gdot/2 (the far field's vorticity / 2, Jeffery's rate for a circle) plus
    the pure-shear solution at rate e = gdot/2 with its extension axis at 45 degrees."""
    e = 0.5 * gdot
    c = np.sqrt(0.5)
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    xr, yr = c * (x + y), c * (y - x)
    ux, uy = velocity(xr, yr, e, R, mu_m, mu_i)
    return c * (ux - uy) + e * y, c * (ux + uy) - e * x


def pressure_simple(x, y, gdot, R, mu_m, mu_i):
    c = np.sqrt(0.5)
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    return pressure(c * (x + y), c * (y - x), 0.5 * gdot, R, mu_m, mu_i)


def check(e=0.03, R=1.0, mu_m=2.0, ratios=(1e-2, 0.1, 1.0, 10.0, 100.0), verbose=True):
    """Numerical checks of the formulas; returns the largest relative residual."""
    worst = 0.0
    rng = np.random.default_rng(1)
    hfd = 1e-4
    for q in ratios:
        mu_i = q * mu_m
        V = lambda x, y: velocity(x, y, e, R, mu_m, mu_i)  # noqa: E731
        Pf = lambda x, y: pressure(x, y, e, R, mu_m, mu_i)  # noqa: E731
        res = []
        for region, (rlo, rhi), mu in (('outside', (1.2 * R, 3 * R), mu_m), ('inside', (0.1 * R, 0.8 * R), mu_i)):
            rr = rng.uniform(rlo, rhi, 50)
            th = rng.uniform(0, 2 * np.pi, 50)
            x, y = rr * np.cos(th), rr * np.sin(th)
            ux = (V(x + hfd, y)[0] - V(x - hfd, y)[0]) / (2 * hfd)
            vy = (V(x, y + hfd)[1] - V(x, y - hfd)[1]) / (2 * hfd)
            div = np.abs(ux + vy).max() / e
            # Stokes: mu lap v = grad p
            lap = [(V(x + hfd, y)[k] + V(x - hfd, y)[k] + V(x, y + hfd)[k] + V(x, y - hfd)[k] - 4 * V(x, y)[k])
                   / hfd ** 2 for k in (0, 1)]
            gp = [(Pf(x + hfd, y) - Pf(x - hfd, y)) / (2 * hfd), (Pf(x, y + hfd) - Pf(x, y - hfd)) / (2 * hfd)]
            mom = max(np.abs(mu * lap[k] - gp[k]).max() for k in (0, 1)) / (mu_m * e / R)
            res += [div, mom]
        # interface: velocity and traction continuity at r = R (one-sided differences)
        th = np.linspace(0, 2 * np.pi, 37)

        def traction(rad, mu, side):
            x, y = rad * np.cos(th), rad * np.sin(th)
            n = np.array([np.cos(th), np.sin(th)])
            g = np.zeros((2, 2, len(th)))
            for a, (dx, dy) in enumerate(((hfd, 0), (0, hfd))):
                vp, vm = V(x + dx, y + dy), V(x - dx, y - dy)
                for b in range(2):
                    g[b, a] = (vp[b] - vm[b]) / (2 * hfd)     # d v_b / d x_a
            p = Pf(x, y)
            sig = np.array([[-p + 2 * mu * g[0, 0], mu * (g[0, 1] + g[1, 0])],
                            [mu * (g[0, 1] + g[1, 0]), -p + 2 * mu * g[1, 1]]])
            return np.einsum('abk,bk->ak', sig, n), np.array(V(x, y))

        # each side's value at r = R by linear extrapolation from two radii on that side
        d = 1e-3 * R
        t1, v1 = traction(R + d, mu_m, 'out')
        t2, v2 = traction(R + 2 * d, mu_m, 'out')
        t_out, v_out = 2 * t1 - t2, 2 * v1 - v2
        t1, v1 = traction(R - d, mu_i, 'in')
        t2, v2 = traction(R - 2 * d, mu_i, 'in')
        t_in, v_in = 2 * t1 - t2, 2 * v1 - v2
        res += [np.abs(v_out - v_in).max() / (e * R), np.abs(t_out - t_in).max() / (mu_m * e)]
        c = coefficients(e, R, mu_m, mu_i)
        w = max(res)
        worst = max(worst, w)
        if verbose:
            print(f"mu_i/mu_m = {q:g}: e_in/e = {c['e_in'] / e:.6f} (2 mu_m/(mu_m+mu_i) = {2 / (1 + q):.6f}), "
                  f"surface pressure amplitude / (4 mu_m e) = {-c['lam']:.4f}; residuals: div {res[0]:.1e}, "
                  f"{res[2]:.1e}, momentum {res[1]:.1e}, {res[3]:.1e}, interface v {res[4]:.1e}, "
                  f"traction {res[5]:.1e}")
    # simple shear: the far field (gdot y, 0) and the rigid rotation inside
    g = 2 * e
    xf, yf = np.array([40.0 * R, 0.0, -30 * R]), np.array([0.0, 50.0 * R, 25 * R])
    vx, vy = velocity_simple(xf, yf, g, R, mu_m, 100 * mu_m)
    # the disturbance decays as (R/r)^2 < 1e-3 there
    far = max(np.abs(vx - g * yf).max(), np.abs(vy).max()) / (g * 50 * R)
    vx, vy = velocity_simple(np.array([0.3 * R]), np.array([0.2 * R]), g, R, mu_m, 1e12 * mu_m)
    rot = max(abs(vx[0] - 0.5 * g * 0.2 * R), abs(vy[0] + 0.5 * g * 0.3 * R)) / (g * R)
    worst = max(worst, far, rot)
    if verbose:
        print(f"simple shear: far field residual {far:.1e} (of gdot r at r = 50 R), rigid rotation inside "
              f"at -gdot/2: residual {rot:.1e}")
    return worst


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--check', action='store_true', help='exit 1 unless every residual is below 1e-3')
    a = ap.parse_args()
    w = check()
    if a.check:
        ok = w < 1e-3
        print(f"{'PASS' if ok else 'FAIL'}: largest residual {w:.2e} (bound 1e-3)")
        sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
