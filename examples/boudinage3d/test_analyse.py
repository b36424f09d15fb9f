#!/usr/bin/env python3
"""analyse.damage_bands and analyse.damage on synthetic layers with known answers.

A layer of random points (uniform in a 12 x 12 mm square) with a damage field made of
  * one band normal to x (a Gaussian in x, 1 mm wide, at the centre) on a noisy background:
    bands across x significant with one neck, none across y;
  * two crossing bands (normal to x and to y): one neck across each axis;
  * two bands normal to x, 4 mm apart: two necks across x;
  * pure noise (the same values, no spatial order): no significant bands, no necks.
And damage(): a sphere's damage is the fraction of the bonds it formed that are broken.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import analyse  # noqa: E402


def main():
    rng = np.random.default_rng(7)
    n, W, width = 2500, 12e-3, 1e-3
    x, y = rng.uniform(0, W, n), rng.uniform(0, W, n)
    noise = 0.05 * rng.random(n)

    def band(u, c):
        return 0.4 * np.exp(-0.5 * ((u - c) / 0.5e-3) ** 2)

    cases = {
        'one band across x': (band(x, 6e-3) + noise, (True, False), (1, 0)),
        'a cross': (np.maximum(band(x, 6e-3), band(y, 6e-3)) + noise, (True, True), (1, 1)),
        'two bands across x': (band(x, 4e-3) + band(x, 8e-3) + noise, (True, False), (2, 0)),
        'noise': (rng.permutation(band(x, 6e-3) + noise), (False, False), (0, 0)),
    }
    bad = 0
    for name, (D, (bx, by), (kx, ky)) in cases.items():
        cx, sx, nx = analyse.damage_bands(x, D, width)
        cy, sy, ny = analyse.damage_bands(y, D, width)
        ok = (sx > 1) == bx and (sy > 1) == by and nx == kx and ny == ky
        bad += not ok
        print(f"{'PASS' if ok else 'FAIL'}: {name}: across x significance {sx:.2f}, necks {nx}; "
              f"across y {sy:.2f}, {ny} (expected bands {bx}, {by}, necks {kx}, {ky})")
    ids = np.array([10, 11, 12, 13])
    formed = np.array([[10, 11], [10, 12], [11, 12], [12, 13]])
    intact = formed[[0, 2]]
    D = analyse.damage(ids, formed, intact)
    ok = np.allclose(D, [0.5, 0.0, 2.0 / 3.0, 1.0])
    bad += not ok
    print(f"{'PASS' if ok else 'FAIL'}: damage of 4 spheres, 2 of 4 bonds broken: {D}")
    print(f'{len(cases) + 1 - bad} passed, {bad} failed')
    sys.exit(1 if bad else 0)


if __name__ == '__main__':
    main()
