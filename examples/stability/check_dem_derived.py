#!/usr/bin/env python3
"""The derived DEM limit of pair dem/latticebond (limits derived, issue 21) against the stability
edge of the free bonded lattice of in.dem_lattice, measured here by full runs.

    check_dem_derived.py --lmp build/lmp [--out DIR] [--mpiexec CMD]

For each lattice (monodisperse, and polydisperse with rmin 0.6) and bond damping ratio (0, 0.3,
1) the deck runs with ``-var limits derived`` and prints the derived limit as a multiple R of
the rule of thumb that it steps at with ``-var fdt``. Then two 2000-step runs: at fdt = 0.999 R
(just below the derived limit) it must stay stable, at fdt = 1.1 R it must go unstable (fix
stability/guard stops it), so the derived limit lies within 10% below the measured edge and not
above it. The derived value must also be the same on 2 ranks and with newton off (to the 4
printed digits). Prints PASS or FAIL per check (sphdem.report); exit 1 if any fails.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
from sphdem import frozen_copy, report  # noqa: E402

LINE = re.compile(r'derived DEM limit (\S+) \(omega_max = (\S+) 1/s, damping ratio (\S+), '
                  r'from (\d+) Lanczos steps on the linearised forces; (\S+) times the rule')


def run(cmd, cwd):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def derived(lmp, deck, cwd, var, pre=(), wrap=None):
    """The derived limit's line of a 10-step run, as (limit, omega, zeta, steps, ratio)."""
    args = list(pre) + [lmp, '-in', wrap or deck, '-echo', 'none', '-log', 'none',
                        '-var', 'limits', 'derived', '-var', 'nstep', '10']
    for k, v in var.items():
        args += ['-var', k, str(v)]
    rc, out = run(args, cwd)
    m = LINE.search(out)
    if rc != 0 or not m:
        sys.stderr.write(out[-2000:])
        raise RuntimeError(f'no derived limit from {" ".join(args)}')
    return tuple(float(g) for g in m.groups())


def stable(lmp, deck, cwd, var, fdt):
    """True if 2000 steps at fdt times the rule of thumb end without the guard's ERROR."""
    args = [lmp, '-in', deck, '-echo', 'none', '-log', 'none', '-var', 'fdt', f'{fdt:.6f}']
    for k, v in var.items():
        args += ['-var', k, str(v)]
    rc, out = run(args, cwd)
    if 'STAB end step 2000' in out and rc == 0:
        return True
    if 'Fix stability/guard' in out:
        return False
    sys.stderr.write(out[-2000:])
    raise RuntimeError(f'neither end nor guard: {" ".join(args)}')


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--lmp', required=True)
    ap.add_argument('--out', default=None, help='work folder (default: a temporary one)')
    ap.add_argument('--mpiexec', default='mpiexec -np 2 -x LAMMPS_PLUGIN_PATH',
                    help='launcher of the 2-rank run')
    a = ap.parse_args(argv)
    lmp = os.path.abspath(a.lmp)
    checks = []
    with tempfile.TemporaryDirectory() as tmp:
        cwd = a.out or tmp
        os.makedirs(cwd, exist_ok=True)
        deck = frozen_copy(os.path.join(HERE, 'in.dem_lattice'), cwd)
        wrap = os.path.join(cwd, 'in.newton_off')
        with open(wrap, 'w') as f:
            f.write(f'newton off\ninclude {deck}\n')
        for rmin in (1.0, 0.6):
            for zeta in (0.0, 0.3, 1.0):
                var = {'rmin': rmin, 'zeta': zeta}
                lim, omega, z, steps, ratio = derived(lmp, deck, cwd, var)
                tag = f'rmin {rmin} zeta {zeta}'
                print(f'{tag}: derived {lim:.4g} s, omega_max {omega:.6g} 1/s, mode ratio {z:.4g},'
                      f' {ratio:.4g} x the rule of thumb')
                below = stable(lmp, deck, cwd, var, 0.999 * ratio)
                above = stable(lmp, deck, cwd, var, 1.1 * ratio)
                checks.append((f'{tag}: the run at 0.999 x derived went unstable (0: no)',
                               float(not below), 0.0))
                checks.append((f'{tag}: the run at 1.1 x derived stayed stable (0: no)', float(above),
                               0.0))
                r2 = derived(lmp, deck, cwd, var, pre=a.mpiexec.split())[4]
                rn = derived(lmp, deck, cwd, var, wrap=wrap)[4]
                checks.append((f'{tag}: 2 ranks / 1 rank - 1', abs(r2 / ratio - 1.0), 0.0))
                checks.append((f'{tag}: newton off / on - 1', abs(rn / ratio - 1.0), 0.0))
    return report(checks, fmt='.3g')


if __name__ == '__main__':
    sys.exit(main())
