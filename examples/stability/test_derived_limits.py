#!/usr/bin/env python3
"""Tests of derived_limits.py (issue 21): the predictor-corrector's stability region, the
lattice symbols' continuum limits, the code's own operator against the symbols at the
lattice's wave vectors, and the derived viscous limit against the measured edge.

    test_derived_limits.py [--no-lammps]

Each check prints PASS or FAIL (sphdem.report); exit 1 if any fails.
"""
import argparse
import math
import os
import re
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
import derived_limits as dl  # noqa: E402
from sphdem import frozen_copy, report  # noqa: E402


def match(a, b):
    """Largest distance from an eigenvalue of a to the nearest of b, over the largest |b|."""
    a, b = np.asarray(a), np.asarray(b)
    return max(np.min(np.abs(b - x)) for x in a) / np.max(np.abs(b))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--no-lammps', action='store_true')
    a = ap.parse_args(argv)
    checks = []
    # 1. the integrator: decay edge z = -1, no stable step on the imaginary axis (growth y^4/4)
    checks.append(('PC: decay edge |z| (1)', abs(dl.pc_edge(-1.0) - 1.0), 1e-8))
    checks.append(('PC: dt edge of lambda = -250/s, times 250 (1)',
                   abs(dl.pc_edge(-250.0) * 250.0 - 1.0), 1e-8))
    checks.append(('PC: edge of a purely imaginary eigenvalue (0)', dl.pc_edge(3.0j), 0.0))
    y = 0.05
    checks.append(('PC: (|m(iy)| - 1) / (y^4/4) - 1 at y = 0.05',
                   abs((dl.pc_radius(1j * y) - 1.0) / (y ** 4 / 4.0) - 1.0), 0.01))
    z = 1e-3 * (0.3 + 0.4j)
    m = max(np.roots([1.0, -(1.0 + 1.5 * z), 0.5 * z]), key=abs)
    checks.append(('PC: principal root against e^z, over |z|^3 (second order: 1/4 + 1/6)',
                   abs(abs(m - np.exp(z)) / abs(z) ** 3 - 5.0 / 12.0), 0.01))
    checks.append(('PC: radius from the roots against the matrix eigenvalues',
                   max(abs(dl.pc_radius_vec(zz) - dl.pc_radius(zz))
                       for zz in (-0.7, -1.3 + 0.2j, 0.4j, -0.01 + 0.9j)), 1e-12))
    checks.append(('Verlet: omega dt edge 2 (undamped), 2 (sqrt(2) - 1) at zeta 1',
                   max(abs(dl.verlet_edge(1.0) - 2.0),
                       abs(dl.verlet_edge(1.0, 1.0) - 2.0 * (math.sqrt(2.0) - 1.0))), 1e-12))
    # 2. the symbols' continuum limits: g(k) -> -k (grad_i W_ij = x_ij F points from j to i: the
    # sum is minus the gradient's symbol) and Lm(k) -> |k|^2, at k = 0.05 / h, on both lattices
    for kind in ('sq', 'hex'):
        dx = 1.0
        offs = dl.offsets(kind, dx, dx)
        V = dx * dx if kind == 'sq' else dx * dx * math.sqrt(3.0) / 2.0
        k = np.array([0.05, 0.02])
        J = dl.symbol(k, offs, V, dx, 1.0, 1.0, 1.0, 'morris')
        g = J[0, 1:].imag                       # i rho0 g with rho0 = 1
        Lm = -J[1, 1].real                      # nu Lm with nu = 1
        checks.append((f'{kind}: |-g(k)/k - 1| at k h = 0.054', float(np.max(np.abs(-g / k - 1.0))),
                       0.01))
        checks.append((f'{kind}: |Lm(k)/k^2 - 1| at k h = 0.054', abs(Lm / np.dot(k, k) - 1.0), 0.03))
    if not a.no_lammps:
        # 3. the code's operator (LAMMPS, pair sph/quintic/viscous) on an 8 x 8 periodic lattice:
        # its eigenvalues are the symbol's at the lattice's 64 wave vectors
        N, c0, rho0 = 8, 10.0, 1000.0
        for visc, mu in (('morris', 1e-3), ('full', 1e-3), ('morris', 10.0), ('full', 10.0)):
            lmp, p = dl.lammps_scene('sq', N, c0, mu, visc)
            ev = np.linalg.eigvals(dl.lammps_jacobian(lmp, p))
            lmp.close()
            sym = dl.box_spectrum('sq', N, p['dx'], p['h'], rho0, c0, mu / rho0, visc)
            checks.append((f'code operator = symbol, {visc}, mu {mu:g} (mismatch / max|lambda|)',
                           max(match(ev, sym), match(sym, ev)), 1e-4))
        # 4. the derived viscous limit against the measured edge (N = 12, 4000 steps): below it,
        # within 10%
        N, mu = 12, 10.0
        dx = 1.0e-3 / N
        ev = dl.symbol_spectrum('sq', dx, dx, rho0, c0, mu / rho0, 'morris')
        dstar = dl.derived_dt(ev)
        edge, how = dl.measured_edge('sq', N, c0, mu, 'morris', 4000, 0.5 * dstar, 2.0 * dstar)
        print(f'viscous-limited: derived {dstar:.5g} s, measured edge {edge:.5g} s ({how})')
        checks.append(('viscous: (edge - derived) / edge, in [0, 0.1]',
                       abs((edge - dstar) / edge - 0.05), 0.05))
        # 4b. fix sph/predcorr limits derived on a configuration that is no lattice (disorder
        # 0.25 dx, full tensor): 1/lambda_max of the code's velocity Jacobian, and within 10% below
        # the measured edge
        lmp, p = dl.lammps_scene('sq', N, c0, mu, 'full', disorder=0.25)
        J = dl.lammps_jacobian(lmp, p)
        n = p['n']
        lam = np.max(-np.linalg.eigvals(J[n:, n:]).real)
        lmp.command('fix f all sph/predcorr limits derived check none')
        lmp.command('run 0')
        fixdt = lmp.extract_fix('f', 0, 1, 9)
        lmp.close()
        edge, how = dl.measured_edge('sq', N, c0, mu, 'full', 4000, 0.5 * fixdt, 2.0 * fixdt,
                                     disorder=0.25)
        print(f'viscous-limited, disorder 0.25 dx, full: fix sph/predcorr limits derived {fixdt:.5g} s, '
              f'1/lambda_max of the code\'s Jacobian {1.0 / lam:.5g} s, measured edge {edge:.5g} s ({how})')
        checks.append(('disorder 0.25: fix derived x lambda_max(Jacobian) - 1', abs(fixdt * lam - 1.0),
                       1e-3))
        checks.append(('disorder 0.25: (edge - fix derived) / edge, in [0, 0.1]',
                       abs((edge - fixdt) / edge - 0.05), 0.05))
        # 5. sound (c0 10, mu 1e-3: CFL-limited): no strict limit at the rule of thumb; the
        # strict one (box modes) lies below it, and a 4000-step run's edge lies where the
        # linear growth rates put it (amplitude growth sqrt(10) to sqrt(30 n), derived_limits.py)
        mu = 1e-3
        ref = 0.25 * dx / c0
        evb = dl.box_spectrum('sq', N, dx, dx, rho0, c0, mu / rho0, 'morris')
        strict = dl.derived_dt(evb)
        e1 = dl.run_edge(evb, 4000, math.sqrt(10.0), 0.1 * ref, 10.0 * ref)
        e2 = dl.run_edge(evb, 4000, math.sqrt(30.0 * N * N), 0.1 * ref, 10.0 * ref)
        edge, how = dl.measured_edge('sq', N, c0, mu, 'morris', 4000, 0.5 * ref, 4.0 * ref)
        print(f'sound: strict {strict / ref:.3f}, expected {e1 / ref:.3f} to {e2 / ref:.3f}, measured '
              f'{edge / ref:.3f} x the CFL rule of thumb ({how})')
        checks.append(('sound: strict limit / CFL rule of thumb (below 1)', strict / ref, 0.99))
        checks.append(('sound: measured edge outside [expected low, high] (0)',
                       max(0.0, e1 - edge, edge - e2) / ref, 0.0))
        # 6. sound with density diffusion (delta 0.1): the diffusion damps the acoustic modes, and
        # the strict limit becomes a real edge: derived within 10% below the measured one
        evd = dl.box_spectrum('sq', N, dx, dx, rho0, c0, mu / rho0, 'morris', delta=0.1)
        dd = dl.derived_dt(evd)
        edge, how = dl.measured_edge('sq', N, c0, mu, 'morris', 4000, 0.5 * dd, 2.0 * dd, delta=0.1)
        print(f'sound, density diffusion 0.1: derived {dd / ref:.3f}, measured {edge / ref:.3f} x the '
              f'CFL rule of thumb ({how})')
        checks.append(('sound + diffusion: (edge - derived) / edge, in [0, 0.1]',
                       abs((edge - dd) / edge - 0.05), 0.05))
        # 7. a deck's own configuration: examples/pure_shear at N = 8, fluid on the
        # predictor-corrector and plates on velocity Verlet; the derived limit within 10% below
        # the edge of full runs bisected over -var dtfac
        import tempfile
        deck = os.path.join(HERE, '..', 'pure_shear', 'in.pure_shear')
        lmp_exe = os.path.join(HERE, '..', '..', 'build', 'lmp')
        if os.environ.get('SPHDEM_LMP'):
            lmp_exe = os.environ['SPHDEM_LMP']
        with tempfile.TemporaryDirectory() as tmp:
            frozen = frozen_copy(deck, tmp)
            # (the edge is bisected over dtfac, so the step is the dtfac-1 one)
            sc = dl.deck_scene(frozen, {'N': 8, 'dtfac': 1}, tmp)
            step = sc.extract_global('dt')
            p = {}
            J = dl.lammps_jacobian(sc, p, types=[1, 2, 3, 4, 5])
            pc = ~np.isin(p['dof_type'], [2, 3, 4, 5])
            keep = pc | (np.arange(J.shape[0]) >= p['n'])
            # the same limit from the code (fix sph/predcorr limits derived, the plates on
            # velocity Verlet): Lanczos on the velocity operator, without the density DOFs
            sc.command('fix flow fluid sph/predcorr limits derived verlet dem check none')
            sc.command('run 0')
            fixdt = sc.extract_fix('flow', 0, 1, 9)
            d0 = dl.derived_dt(np.linalg.eigvals(J))
            dm = dl.mixed_dt(J[np.ix_(keep, keep)], pc[keep], 0.5 * d0, 4.0 * d0)
            sc.close()
            ok, bad = dl.deck_edge(lmp_exe, frozen, {'N': 8}, 1.5, 3.0, tmp, timeout=5.0)
        fd, ff = dm / step, fixdt / step
        print(f'pure shear N = 8: derived {fd:.4f} (fix sph/predcorr limits derived: {ff:.4f}) x the '
              f'deck step, edge between {ok:.3f} and {bad:.3f}')
        checks.append(('pure shear: (edge - derived) / edge, in [0, 0.1] (edge: the stable end)',
                       abs((ok - fd) / ok - 0.05), 0.05))
        checks.append(('pure shear: (edge - fix derived) / edge, in [0, 0.1]',
                       abs((ok - ff) / ok - 0.05), 0.05))
        checks.append(('pure shear: fix derived / derived - 1 (mixed-integrator analysis)',
                       abs(ff / fd - 1.0), 0.01))
        # 8. DEM springs and dashpots on velocity Verlet: examples/stability's in.dem_lattice,
        # polydisperse (rmin 0.6), bonds damped at zeta 0.3; the derived limit from K = -df/dx and
        # C = -df/dv about rest, against the edge of full runs bisected over -var fdt
        deck = os.path.join(HERE, 'in.dem_lattice')
        with tempfile.TemporaryDirectory() as tmp:
            frozen = frozen_copy(deck, tmp)
            var = {'zeta': 0.3, 'rmin': 0.6}
            sc = dl.deck_scene(frozen, var, tmp)
            step = sc.extract_global('dt')
            sc.command('velocity all set 0.0 0.0 0.0')
            K, C, m = dl.lammps_stiffness(sc)
            sc.close()
            wmax = math.sqrt(np.max(np.linalg.eigvals(K / m[:, None]).real))
            fd = dl.verlet_dt(K, C, m, 0.02 / wmax, 4.0 / wmax) / step
            ok, bad = dl.deck_edge(lmp_exe, frozen, var, 1.0, 8.0, tmp, rounds=9, timeout=30.0,
                                   var='fdt')
            # the same limit from pair dem/latticebond limits derived (Lanczos on the code's
            # linearised forces, the top mode's damping ratio), printed in units of the rule
            out = subprocess.run([lmp_exe, '-in', frozen, '-echo', 'none', '-log', 'none',
                                  '-var', 'zeta', '0.3', '-var', 'rmin', '0.6', '-var', 'limits',
                                  'derived', '-var', 'nstep', '10'], cwd=tmp, capture_output=True,
                                 text=True).stdout
            m = re.search(r'derived DEM limit .*; (\S+) times the rule of thumb', out)
            fc = float(m.group(1)) if m else float('nan')
        print(f'DEM lattice (zeta 0.3, rmin 0.6): derived {fd:.4f} x the rule of thumb, edge '
              f'between {ok:.4f} and {bad:.4f}; pair dem/latticebond limits derived {fc:.4f}')
        checks.append(('DEM: derived limit outside the measured edge bracket (0)',
                       max(0.0, ok - fd, fd - bad), 0.0))
        checks.append(('DEM: limits derived of the code outside the measured edge bracket (0)',
                       max(0.0, ok - fc, fc - bad), 0.0))
        # the code's Rayleigh damping ratio of the top Ritz vector against the exact amplification
        # of the dense K and C (the dashpots of a polydisperse lattice are not proportional)
        checks.append(('DEM: limits derived / dense-matrix derived - 1', abs(fc / fd - 1.0),
                       0.005))
    return report(checks, fmt='.3g')


if __name__ == '__main__':
    sys.exit(main())
