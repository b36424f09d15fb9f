#!/usr/bin/env python3
"""Time-step limits derived from the discrete operators (issue 21, items 1 and 2), against the
measured stability edge, for the SPH fluid of pair sph/quintic/viscous: on a periodic lattice,
or on a deck's own configuration.

    derived_limits.py [--lattice sq|hex] [--N 12] [--c0 10] [--mu 1e-3] [--visc morris|full]
                      [--disorder D] [--ddiff DELTA] [--steps 4000] [--no-lammps] [--no-measure]
    derived_limits.py --deck FILE [--var NAME VALUE ...] [--types 1] [--verlet-types 2,3]
    derived_limits.py --deck FILE --dem [--var NAME VALUE ...]        (a DEM deck on fix nve)

Three parts, each independent of the others:

1. The integrator (fix sph/predcorr, KAU13 eq. 9-10, the single-evaluation predictor-corrector
   of physics/sphdem_predcorr.h). For a rate-driven quantity y' = lambda y (v and rho) one step
   maps (y_n, dt f_prev) by the matrix P(z) = [[1 + z, z/2], [z, z/2]], z = lambda dt: its
   characteristic polynomial is m^2 - (1 + 3z/2) m + z/2. A step is stable where the spectral
   radius of P(z) is at most 1. On the negative real axis (a decaying mode: viscosity) that is
   -1 <= z <= 0: dt <= 1/|lambda|, half of forward Euler's. On the imaginary axis (an undamped
   oscillation: sound) no step is stable: the principal root is 1 + z + z^2/2 - z^3/4 - z^4/8 +
   ..., |m| = 1 + y^4/4 + O(y^6) for z = i y, a growth of (omega dt)^4 / 4 per step that only
   damping can hold. pc_edge() gives, for any eigenvalue, the largest dt of the stable interval
   that starts at dt = 0.

2. The operators on a lattice (von Neumann): for a Fourier mode exp(i k.x) of (rho, v) about
   rest, with V = m / rho0, F(r) = (1/r) dW/dr <= 0 and g(k) = sum_j V F(r_j) r_j sin(k.r_j)
   over the neighbour offsets r_j (g -> -k as k -> 0),
     continuity:  d rho/dt = i rho0 g.v        pressure:  dv/dt = i (c0^2 / rho0) g rho
     Morris:      dv/dt = -nu Lm(k) v,  Lm(k) = 2 sum_j V |F(r_j)| (1 - cos k.r_j)
     full tensor (stabiliser beta, trace factor tf): dv/dt = -nu [|g|^2 + (1 - tf) g g^T] v
                  plus the stabiliser's Morris-type term on the residual of the gradient
     density diffusion (delta): d rho/dt gains -delta h c0 Lm(k) rho
   symbol() builds the 3x3 matrix J(k) of (rho, vx, vy) by these sums; its eigenvalues over the
   Brillouin zone are the spectrum.

3. The same operator from the code (unless --no-lammps): LAMMPS in-process builds the lattice
   with pair sph/quintic/viscous and the Jacobian J = d(rates)/d(state) column by column (each
   density and velocity component perturbed in turn, one 'run 0' each, the rates read from drho
   and f/m). Its eigenvalues must be the symbol's (the test of both), and on a disordered
   configuration, where no lattice formula holds, they are what the limit is derived from.
   --deck does the same for a deck's configuration at the start of its run, over the given
   types, with the types on fix nve analysed as velocity Verlet (mixed_amplification); --dem
   takes K = -df/dx and C = -df/dv of every disk about rest and LAMMPS's velocity Verlet on
   M x'' = -K x - C v (verlet_amplification).

The derived limit is dt* = the largest step with every eigenvalue inside the region (derived_dt).
Unless --no-measure, the real edge is found: fix sph/predcorr runs of --steps steps from the
lattice with a random velocity of 1e-6 c0, bisected over dt (unstable: the kinetic energy grows
10-fold, a value turns non-finite or LAMMPS stops), with the edge that the growth rates predict
for a run of that length (run_edge). All printed beside the rule-of-thumb limits of fix
sph/predcorr (CFL 0.25 h/c0, viscous 0.125 h^2/nu).
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np

SIGMA2 = 7.0 / (478.0 * math.pi)


# --- 1. the integrator ---------------------------------------------------------------------

def pc_matrix(z):
    """One step of the single-evaluation predictor-corrector on y' = lambda y, z = lambda dt,
    acting on (y_n, dt * rate of the previous step)."""
    return np.array([[1.0 + z, 0.5 * z], [z, 0.5 * z]], dtype=complex)


def pc_radius(z):
    """Spectral radius of pc_matrix(z), from its eigenvalues (pc_radius_vec is the same from the
    roots of its characteristic polynomial m^2 - (1 + 3z/2) m + z/2)."""
    return float(np.max(np.abs(np.linalg.eigvals(pc_matrix(z)))))


def pc_edge(lam, tol=1e-10):
    """The largest dt such that every dt' in (0, dt] is stable for the eigenvalue lam (complex,
    1/s): 0 for a mode that grows at once (Re lam >= 0, lam != 0, or purely imaginary), inf for
    lam = 0 (derived_dt of the one eigenvalue)."""
    lam = complex(lam)
    if lam == 0:
        return math.inf
    return derived_dt([lam], tol)


def verlet_edge(omega, zeta=0.0):
    """Velocity Verlet (fix nve, DEM) on a spring of angular frequency omega with damping ratio
    zeta: stable for omega dt < 2 (sqrt(1 + zeta^2) - zeta)."""
    return 2.0 * (math.sqrt(1.0 + zeta * zeta) - zeta) / omega


# --- 2. the lattice symbols ----------------------------------------------------------------

def kernel_F(r, h):
    """(1/r) dW/dr of the 2D quintic kernel (physics/sphdem_kernel_quintic.h), 1/m^4."""
    R = r / h
    t3, t2 = 3.0 - R, 2.0 - R
    if R >= 3.0:
        w = 0.0
    elif R >= 2.0:
        w = -5.0 * t3 ** 4 / R
    elif R >= 1.0:
        w = -5.0 * (t3 ** 4 - 6.0 * t2 ** 4) / R
    else:
        w = -120.0 + R * R * (120.0 - 50.0 * R)
    return SIGMA2 / h ** 4 * w


def lattice(kind, dx, N):
    """Positions of an N x N periodic lattice (sq: square of spacing dx; hex: triangular, rows
    dx sqrt(3)/2 apart, N even), the box lengths, and the area per particle."""
    if kind == 'sq':
        i, j = np.meshgrid(np.arange(N), np.arange(N), indexing='ij')
        x = np.c_[(i.ravel() + 0.5) * dx, (j.ravel() + 0.5) * dx]
        return x, (N * dx, N * dx), dx * dx
    dy = dx * math.sqrt(3.0) / 2.0
    i, j = np.meshgrid(np.arange(N), np.arange(N), indexing='ij')
    x = np.c_[(i.ravel() + 0.25 + 0.5 * (j.ravel() % 2)) * dx, (j.ravel() + 0.5) * dy]
    return x, (N * dx, N * dy), dx * dy


def offsets(kind, dx, h):
    """Neighbour offsets r_j of one lattice site within the support 3h (the site itself left
    out)."""
    n = int(math.ceil(3.0 * h / dx)) + 2
    out = []
    for a in range(-n, n + 1):
        for b in range(-n, n + 1):
            if kind == 'sq':
                r = np.array([a * dx, b * dx])
            else:
                r = np.array([(a + 0.5 * (b % 2)) * dx, b * dx * math.sqrt(3.0) / 2.0])
            d = math.hypot(*r)
            if 0.0 < d < 3.0 * h:
                out.append(r)
    return np.array(out)


def symbol(k, offs, V, h, rho0, c0, nu, visc='morris', beta=1.0, tf=1.0, F=None, delta=0.0):
    """The 3x3 matrix J(k) of (rho, vx, vy) for a Fourier mode exp(i k.x) about rest. The
    full form's velocity gradient of the mode is G = -i g v^T (sum_j V d_a W v_ji^b), its
    stabiliser acts on r_ij = v_ij - (G_i + G_j)^T x_ij / 2 with the pair weight of Morris."""
    if F is None:
        F = np.array([kernel_F(math.hypot(*r), h) for r in offs])
    kr = offs @ k
    s, c = np.sin(kr), np.cos(kr)
    g = (V * F * s) @ offs                                  # sum_j V F r_j sin(k.r_j)
    Lm = 2.0 * np.sum(V * np.abs(F) * (1.0 - c))
    J = np.zeros((3, 3), dtype=complex)
    # density diffusion (delta-SPH): drho_i/dt += 2 delta h c0 sum_j V (rho_j - rho_i) |F|
    J[0, 0] = -delta * h * c0 * Lm
    J[0, 1:] = 1j * rho0 * g
    J[1:, 0] = 1j * c0 * c0 / rho0 * g
    if visc == 'morris':
        J[1:, 1:] = -nu * Lm * np.eye(2)
        return J
    # full tensor: dv/dt = -nu [|g|^2 v + (1 - tf) g (g.v)]
    A = -nu * (np.dot(g, g) * np.eye(2) + (1.0 - tf) * np.outer(g, g))
    # stabiliser: beta sum_j m_j 2 mu / rho0^2 F_ij r_ij, r_ij = v_ij - (G_i + G_j)^T x_ij / 2;
    # for the mode, with x_ij = -r_j: v_ij = v (1 - e^{i k.r_j}), G_i = G, G_j = G e^{i k.r_j},
    # (G_i + G_j)^T x_ij / 2 = -(1 + e^{i k.r_j}) / 2 (G^T r_j), G^T r_j = -i v (g.r_j)
    e = np.exp(1j * kr)
    coef = 2.0 * nu * V * F                                  # per neighbour, <= 0
    # sum_j coef_j [(1 - e_j) v - i (1 + e_j)/2 (g.r_j) v]
    S = np.sum(coef * ((1.0 - e) - 0.5j * (1.0 + e) * (offs @ g)))
    A = A + beta * S * np.eye(2)
    J[1:, 1:] = A
    return J


def brillouin(kind, dx, M=48):
    """Wave vectors of an M x M grid over the Brillouin zone of the lattice."""
    if kind == 'sq':
        b1, b2 = np.array([2 * math.pi / dx, 0.0]), np.array([0.0, 2 * math.pi / dx])
    else:
        a1 = np.array([dx, 0.0])
        a2 = np.array([0.5 * dx, dx * math.sqrt(3.0) / 2.0])
        A = np.array([a1, a2])
        B = 2 * math.pi * np.linalg.inv(A).T
        b1, b2 = B[0], B[1]
    u = np.arange(M) / M - 0.5    # includes the zone boundary (the Nyquist mode)
    return [a * b1 + b * b2 for a in u for b in u]


def spectrum_at(kind, dx, h, ks, rho0, c0, nu, visc, beta=1.0, tf=1.0, delta=0.0):
    """The eigenvalues of symbol() at every wave vector of ks, on the lattice of spacing dx."""
    offs = offsets(kind, dx, h)
    V = dx * dx if kind == 'sq' else dx * dx * math.sqrt(3.0) / 2.0
    F = np.array([kernel_F(math.hypot(*r), h) for r in offs])
    return np.concatenate([np.linalg.eigvals(symbol(k, offs, V, h, rho0, c0, nu, visc, beta, tf,
                                                    F, delta)) for k in ks])


def symbol_spectrum(kind, dx, h, rho0, c0, nu, visc, beta=1.0, tf=1.0, M=48, delta=0.0):
    """The spectrum over an M x M grid of the Brillouin zone."""
    return spectrum_at(kind, dx, h, brillouin(kind, dx, M), rho0, c0, nu, visc, beta, tf, delta)


def pc_radius_vec(z):
    """pc_radius for an array of z: the larger modulus of the roots of
    m^2 - (1 + 3z/2) m + z/2, by the quadratic formula."""
    z = np.asarray(z, dtype=complex)
    T = 1.0 + 1.5 * z
    d = np.sqrt(T * T - 2.0 * z)
    return np.maximum(np.abs(0.5 * (T + d)), np.abs(0.5 * (T - d)))


def bisect(bad, lo, hi, rounds, geometric=False, rel=0.0):
    """Shrink [lo, hi], lo stable and hi not (bad(hi)), by at most ``rounds`` bisections at the
    arithmetic (or geometric) midpoint, stopping once hi - lo <= rel hi; returns (lo, hi)."""
    for _ in range(rounds):
        if rel and hi - lo <= rel * hi:
            break
        mid = math.sqrt(lo * hi) if geometric else 0.5 * (lo + hi)
        if bad(mid):
            hi = mid
        else:
            lo = mid
    return lo, hi


def derived_dt(eigs, tol=1e-10):
    """The largest dt such that every step dt' <= dt is stable for every eigenvalue (pc_edge
    of the whole spectrum at once); eigenvalues below 1e-9 of the largest (rest modes) are
    skipped."""
    eigs = np.asarray(eigs, dtype=complex).ravel()
    scale = np.max(np.abs(eigs))
    eigs = eigs[np.abs(eigs) >= 1e-9 * scale]
    if eigs.size == 0:
        return math.inf
    if np.any(eigs.real >= 0.0):
        return 0.0

    def bad(dt):
        return bool(np.any(pc_radius_vec(eigs * dt) > 1.0 + 1e-13))

    grid = np.geomspace(1e-6 / scale, 4.0 / scale, 200)
    prev = 0.0
    for dt in grid:
        if bad(dt):
            return bisect(bad, prev, dt, 200, rel=tol)[0]
        prev = dt
    return grid[-1]


def run_edge(eigs, nsteps, growth, lo, hi):
    """The largest dt in [lo, hi] at which no eigencomponent grows by more than the factor
    ``growth`` in amplitude over nsteps steps (spectral radius^nsteps <= growth): the edge a
    run of finite length sees, above the strict limit derived_dt when the fastest-growing modes
    are weakly unstable (sound)."""
    eigs = np.asarray(eigs, dtype=complex).ravel()
    target = math.log(growth) / nsteps

    def rate(dt):
        return float(np.max(np.log(pc_radius_vec(eigs * dt))))

    if rate(hi) <= target:
        return hi
    if rate(lo) > target:
        return lo
    return bisect(lambda dt: rate(dt) > target, lo, hi, 60)[0]


def box_spectrum(kind, N, dx, h, rho0, c0, nu, visc, beta=1.0, tf=2.0 / 3.0, delta=0.0):
    """The symbol's eigenvalues at the wave vectors of an N x N periodic square lattice (the
    modes a run in that box has)."""
    if kind != 'sq':
        raise ValueError('box_spectrum: square lattices only')
    L = N * dx
    ks = [2 * math.pi * np.array([n1, n2]) / L for n1 in range(N) for n2 in range(N)]
    return spectrum_at(kind, dx, h, ks, rho0, c0, nu, visc, beta, tf, delta)


# --- 3. the code's operator, and the measured edge ------------------------------------------

def lammps_scene(kind, N, c0, mu, visc, hfac=1.0, rho0=1000.0, L=1.0e-3, disorder=0.0, seed=1,
                 delta=0.0):
    from lammps import lammps
    lmp = lammps(cmdargs=['-log', 'none', '-screen', 'none', '-nocite'])
    dx = L / N
    x, (Lx, Ly), area = lattice(kind, dx, N)
    rng = np.random.default_rng(seed)
    x = x + disorder * dx * rng.uniform(-1.0, 1.0, x.shape)
    cmds = f"""
units si
dimension 2
atom_style sph
boundary p p p
comm_modify vel yes
atom_modify map array
neighbor {0.3 * dx} bin
neigh_modify every 1 delay 0 check yes
region box block 0 {Lx} 0 {Ly} -0.5e-3 0.5e-3
create_box 1 box
"""
    lmp.commands_string(cmds)
    for xi in x:
        lmp.command(f'create_atoms 1 single {xi[0] % Lx:.17g} {xi[1] % Ly:.17g} 0.0 units box')
    lmp.commands_string(f"""
mass 1 {rho0 * area}
set group all sph/rho {rho0}
pair_style sph/quintic/viscous viscosity {visc} density_diffusion {delta}
pair_coeff 1 1 {rho0} {c0} {mu} {hfac * dx} gamma 1
timestep 1.0e-12
run 0
""")
    return lmp, dict(dx=dx, h=hfac * dx, area=area, rho0=rho0, n=len(x), m=rho0 * area)


def lammps_jacobian(lmp, p, eps_rho=1e-6, eps_v=1e-6, types=None):
    """d(drho, a)/d(rho, v) at the current state, column by column, over the atoms of the given
    types (all if None): state order rho, vx, vy of those atoms in id order. The rates of the
    unperturbed state are subtracted (a state at rest has none). One rank."""
    nlocal = lmp.extract_global('nlocal')
    ids = np.array(lmp.numpy.extract_atom('id')[:nlocal])
    typ = np.array(lmp.numpy.extract_atom('type')[:nlocal])
    sel = np.ones(nlocal, bool) if types is None else np.isin(typ, types)
    order = np.where(sel)[0][np.argsort(ids[sel])]
    n = len(order)
    rmass = lmp.numpy.extract_atom('rmass') if lmp.extract_setting('rmass_flag') else None
    m = (np.array(rmass[:nlocal])[order] if rmass is not None
         else np.array([lmp.extract_atom('mass')[t] for t in typ[order]]))
    rho = lmp.numpy.extract_atom('rho')
    v = lmp.numpy.extract_atom('v')
    rho_ref = np.array(rho[:nlocal])[order]

    def rates():
        lmp.command('run 0')
        drho = np.array(lmp.numpy.extract_atom('drho')[:nlocal], dtype=float)
        f = np.array(lmp.numpy.extract_atom('f')[:nlocal, :2], dtype=float)
        return np.r_[drho[order], f[order, 0] / m, f[order, 1] / m]

    base = rates()
    J = np.zeros((3 * n, 3 * n))
    for col in range(3 * n):
        q, kind = col % n, col // n
        a = order[q]
        if kind == 0:
            d = eps_rho * rho_ref[q]
            rho[a] = rho_ref[q] + d
            J[:, col] = (rates() - base) / d
            rho[a] = rho_ref[q]
        else:
            v0 = v[a, kind - 1]
            v[a, kind - 1] = v0 + eps_v
            J[:, col] = (rates() - base) / eps_v
            v[a, kind - 1] = v0
    if p is not None:
        p['n'] = n
        p['dof_type'] = np.tile(typ[order], 3)
    return J


def mixed_amplification(J, pc, dt):
    """One step of the linear system y' = J y (velocities and densities at fixed positions)
    with the predictor-corrector on the DOFs where pc is True and LAMMPS's velocity Verlet
    (fix nve) on the others, acting on (y_n, the rates of the previous force evaluation r):
    both evaluate the rates at y_h = y + dt r / 2; the predictor-corrector then sets
    y' = y + dt r', velocity Verlet y' = y_h + dt r' / 2."""
    n = J.shape[0]
    I = np.eye(n)
    Rn_y, Rn_r = J, 0.5 * dt * J                     # r' = J y + (dt/2) J r
    Y_y = I + dt * Rn_y                              # PC rows
    Y_r = dt * Rn_r
    ver = ~np.asarray(pc)
    Y_y[ver] = (I + 0.5 * dt * Rn_y)[ver]            # Verlet rows: y + dt/2 r + dt/2 r'
    Y_r[ver] = (0.5 * dt * I + 0.5 * dt * Rn_r)[ver]
    return np.block([[Y_y, Y_r], [Rn_y, Rn_r]])


def mixed_dt(J, pc, lo, hi, rounds=30):
    """The largest dt in [lo, hi] with the spectral radius of mixed_amplification at most 1
    (bisection; stable at lo is assumed and checked)."""
    def bad(dt):
        return np.max(np.abs(np.linalg.eigvals(mixed_amplification(J, pc, dt)))) > 1.0 + 1e-9

    if bad(lo):
        return lo
    if not bad(hi):
        return hi
    return bisect(bad, lo, hi, rounds, geometric=True, rel=1e-4)[0]


def lammps_stiffness(lmp, eps_x=1e-9, eps_v=1e-9):
    """The DEM linearisation at the current state, one rank, 2D: K = -df/dx and C = -df/dv over
    every atom (state order x0, y0, x1, y1, ... in id order), by finite differences of the
    forces of 'run 0' (eps_x relative to the box size), and the masses."""
    nlocal = lmp.extract_global('nlocal')
    ids = np.array(lmp.numpy.extract_atom('id')[:nlocal])
    order = np.argsort(ids)
    x = lmp.numpy.extract_atom('x')
    v = lmp.numpy.extract_atom('v')
    rmass = lmp.numpy.extract_atom('rmass')
    m = np.array(rmass[:nlocal])[order]
    boxlo, boxhi = lmp.extract_box()[:2]
    dx = eps_x * max(boxhi[0] - boxlo[0], boxhi[1] - boxlo[1])

    def forces():
        lmp.command('run 0')
        f = np.array(lmp.numpy.extract_atom('f')[:nlocal, :2], dtype=float)
        return f[order].ravel()

    base = forces()
    n2 = 2 * nlocal
    K = np.zeros((n2, n2))
    C = np.zeros((n2, n2))
    for col in range(n2):
        a, c = order[col // 2], col % 2
        x0 = x[a, c]
        x[a, c] = x0 + dx
        K[:, col] = -(forces() - base) / dx
        x[a, c] = x0
        v0 = v[a, c]
        v[a, c] = v0 + eps_v
        C[:, col] = -(forces() - base) / eps_v
        v[a, c] = v0
    return K, C, np.repeat(m, 2)


def verlet_amplification(K, C, m, dt):
    """One step of LAMMPS's velocity Verlet (fix nve) on M x'' = -K x - C v, on (x, v, a): the
    half kick v_h = v + dt a/2, the drift x' = x + dt v_h, the force at (x', v_h) (LAMMPS
    evaluates it with the half-step velocities), the second half kick v' = v_h + dt a'/2."""
    n = K.shape[0]
    I, Z = np.eye(n), np.zeros((n, n))
    A, B = -K / m[:, None], -C / m[:, None]
    Vh = np.block([[Z, I, 0.5 * dt * I]])                      # v_h from (x, v, a)
    Xn = np.block([[I, Z, Z]]) + dt * Vh                        # x'
    An = A @ Xn + B @ Vh                                        # a'
    Vn = Vh + 0.5 * dt * An                                     # v'
    return np.vstack([Xn, Vn, An])


def verlet_dt(K, C, m, lo, hi, rounds=40):
    """The largest dt in [lo, hi] at which verlet_amplification has spectral radius at most 1
    (bisection)."""
    # neutral modes (undamped springs, the free lattice's rigid and floppy motions) sit at
    # |m| = 1 to the finite differences' noise, or grow at the rate of a negative stiffness
    # 1e-9 of the largest (|omega^2| ~ 4/s^2 against 1.5e9 in a polydisperse lattice), which no
    # run of the fast modes' time scale sees; past the edge |m| grows at once. The tolerance is
    # 1e-5 plus 1e-3 omega_max dt.
    wmax = math.sqrt(max(np.max(np.linalg.eigvals(K / m[:, None]).real), 0.0))

    def bad(dt):
        rad = np.max(np.abs(np.linalg.eigvals(verlet_amplification(K, C, m, dt))))
        return rad > 1.0 + 1e-5 + 1e-3 * wmax * dt

    if bad(lo):
        return lo
    if not bad(hi):
        return hi
    return bisect(bad, lo, hi, rounds, geometric=True, rel=1e-5)[0]


def deck_scene(deck, variables, workdir):
    """A deck, in-process, up to its first 'run' of a number of steps other than 0 (a line
    starting with 'run'), then 'run 0': the configuration the deck would start its run from.
    Runs in workdir (the deck's output files go there)."""
    from lammps import lammps
    args = ['-log', 'none', '-screen', 'none', '-nocite']
    for k, val in variables.items():
        args += ['-var', k, str(val)]
    lines = open(deck).read().split('\n')
    cut = next(i for i, ln in enumerate(lines)
               if ln.startswith('run ') and ln.split()[1] not in ('0',))
    here = os.getcwd()
    os.chdir(workdir)
    try:
        lmp = lammps(cmdargs=args)
        lmp.commands_string('\n'.join(lines[:cut]))
        lmp.command('run 0')
    finally:
        os.chdir(here)
    return lmp


def measured_edge(kind, N, c0, mu, visc, steps, lo, hi, hfac=1.0, seed=1, disorder=0.0,
                  rounds=10, delta=0.0):
    """Bisection over dt of fix sph/predcorr runs from rest plus a random velocity of 1e-6 c0:
    unstable when the kinetic energy grows 10-fold over the run or turns non-finite."""
    def unstable(dt):
        lmp, p = lammps_scene(kind, N, c0, mu, visc, hfac, disorder=disorder, seed=seed,
                              delta=delta)
        rng = np.random.default_rng(seed + 7)
        v = lmp.numpy.extract_atom('v')
        v[:p['n'], :2] = 1e-6 * c0 * rng.standard_normal((p['n'], 2))
        lmp.commands_string(f"""
fix int all sph/predcorr
thermo_style custom step ke
timestep {dt}
run 0
""")
        ke0 = lmp.get_thermo('ke')
        try:
            lmp.command(f'run {steps}')
            ke1 = lmp.get_thermo('ke')
        except Exception:    # LAMMPS stopped the run (lost atoms): unstable
            ke1 = math.inf
        lmp.close()
        return not (math.isfinite(ke1) and ke1 <= 10.0 * ke0)

    if unstable(lo):
        return lo, 'unstable at the lower bound'
    if not unstable(hi):
        return hi, 'stable at the upper bound'
    lo, hi = bisect(unstable, lo, hi, rounds, geometric=True)
    return lo, f'between {lo:.4g} and {hi:.4g}'


def deck_edge(lmp_exe, deck, variables, lo, hi, workdir, rounds=8, timeout=60.0, var='dtfac'):
    """Bisection over -var dtfac (or var) of full runs of a deck (build/lmp, one rank): a run is
    unstable when LAMMPS stops with an error (lost atoms, too many neighbour bins, a guard) or
    runs past timeout seconds (in a shrink-wrapped box an unstable run can grow the box and its
    neighbour bins without stopping). Returns (dtfac stable, dtfac unstable)."""
    import subprocess

    def unstable(f):
        cmd = [lmp_exe, '-in', deck, '-log', 'none', '-screen', 'none', '-var', var, str(f)]
        for k, val in variables.items():
            cmd += ['-var', k, str(val)]
        try:
            return subprocess.run(cmd, cwd=workdir, capture_output=True,
                                  timeout=timeout).returncode != 0
        except subprocess.TimeoutExpired:
            return True

    if unstable(lo):
        return 0.0, lo
    if not unstable(hi):
        return hi, math.inf
    return bisect(unstable, lo, hi, rounds)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--lattice', default='sq', choices=['sq', 'hex'])
    ap.add_argument('--N', type=int, default=12)
    ap.add_argument('--c0', type=float, default=10.0)
    ap.add_argument('--mu', type=float, default=1e-3)
    ap.add_argument('--visc', default='morris', choices=['morris', 'full'])
    ap.add_argument('--disorder', type=float, default=0.0)
    ap.add_argument('--ddiff', type=float, default=0.0, help='density_diffusion delta')
    ap.add_argument('--deck', default=None,
                    help='derive the limit of this deck\'s configuration instead (its fluid: --types)')
    ap.add_argument('--types', default='1', help='with --deck: the types whose density and '
                    'velocity enter, e.g. 1 (the fluid) or 1,2,3')
    ap.add_argument('--verlet-types', default='',
                    help='with --deck: of those, the types integrated by fix nve (velocity '
                    'Verlet) instead of fix sph/predcorr, e.g. the plates 2,3,4,5')
    ap.add_argument('--var', nargs=2, action='append', default=[], metavar=('NAME', 'VALUE'),
                    help='with --deck: a deck variable')
    ap.add_argument('--dem', action='store_true',
                    help='with --deck: a DEM deck on fix nve: the limit of its springs and '
                    'dashpots (positions and velocities of every atom)')
    ap.add_argument('--steps', type=int, default=4000)
    ap.add_argument('--no-lammps', action='store_true')
    ap.add_argument('--no-measure', action='store_true')
    a = ap.parse_args(argv)
    if a.deck:
        return deck_main(a)
    rho0, L = 1000.0, 1.0e-3
    dx = L / a.N
    h = dx
    nu = a.mu / rho0
    dt_cfl, dt_vis = 0.25 * h / a.c0, (0.125 * h * h / nu if nu > 0 else math.inf)
    print(f'lattice {a.lattice} N {a.N} dx {dx:.4g} h/dx 1 c0 {a.c0:g} mu {a.mu:g} '
          f'({a.visc}); rule of thumb: CFL {dt_cfl:.4g} s, viscous {dt_vis:.4g} s')
    # the trace factor of pair sph/quintic/viscous's default, 2/3
    ev_sym = symbol_spectrum(a.lattice, dx, h, rho0, a.c0, nu, a.visc, tf=2.0 / 3.0,
                             delta=a.ddiff)
    dsym = derived_dt(ev_sym)
    print(f'symbol: max |Im| {np.max(np.abs(ev_sym.imag)):.6g} 1/s (sound: c0 max|g| ), '
          f'max |Re| {np.max(np.abs(ev_sym.real)):.6g} 1/s; derived dt {dsym:.4g} s '
          f'= {dsym / min(dt_cfl, dt_vis):.3f} x the rule of thumb')
    if not a.no_lammps:
        lmp, p = lammps_scene(a.lattice, a.N, a.c0, a.mu, a.visc, disorder=a.disorder,
                              delta=a.ddiff)
        J = lammps_jacobian(lmp, p)
        lmp.close()
        ev = np.linalg.eigvals(J)
        dl = derived_dt(ev)
        print(f'code operator: max |Im| {np.max(np.abs(ev.imag)):.6g}, max |Re| '
              f'{np.max(np.abs(ev.real)):.6g}; derived dt {dl:.4g} s '
              f'= {dl / min(dt_cfl, dt_vis):.3f} x the rule of thumb')
    if not a.no_measure:
        ref = min(dt_cfl, dt_vis)
        if a.lattice == 'sq' and a.disorder == 0.0:
            # what the linear analysis expects of a run of this length: the random start puts a
            # share between all and 1/(3 n) of the kinetic energy in the fastest-growing modes,
            # so a 10-fold rise of the kinetic energy is an amplitude growth of sqrt(10) to
            # sqrt(30 n) there
            evb = box_spectrum('sq', a.N, dx, h, rho0, a.c0, nu, a.visc, delta=a.ddiff)
            e1 = run_edge(evb, a.steps, math.sqrt(10.0), 0.1 * ref, 10.0 * ref)
            e2 = run_edge(evb, a.steps, math.sqrt(30.0 * a.N * a.N), 0.1 * ref, 10.0 * ref)
            print(f'expected edge of a {a.steps}-step run: {e1 / ref:.3f} to {e2 / ref:.3f} x the '
                  f'rule of thumb (strict limit of the box modes {derived_dt(evb) / ref:.3f})')
        edge, how = measured_edge(a.lattice, a.N, a.c0, a.mu, a.visc, a.steps, 0.5 * ref,
                                  8.0 * ref, disorder=a.disorder, delta=a.ddiff)
        print(f'measured edge ({a.steps} steps): {edge:.4g} s = {edge / ref:.3f} x the rule of '
              f'thumb ({how})')
    return 0


def deck_main(a):
    """--deck: the spectrum of the deck's fluid at the start of its run, from the code's
    operator, and the derived limit against the step the deck takes."""
    if a.dem:
        with tempfile.TemporaryDirectory() as tmp:
            lmp = deck_scene(os.path.abspath(a.deck), dict(a.var), tmp)
            dt = lmp.extract_global('dt')
            # linearise about rest: with the deck's velocities the dashpots' dependence on the
            # pair directions would add a position term of the moving state
            lmp.command('velocity all set 0.0 0.0 0.0')
            K, C, m = lammps_stiffness(lmp)
            lmp.close()
        w2 = np.linalg.eigvals(K / m[:, None]).real
        wmax = math.sqrt(max(w2.max(), 0.0))
        d = verlet_dt(K, C, m, 0.01 * 2.0 / wmax, 2.0 * 2.0 / wmax)
        print(f'deck {a.deck} {" ".join(f"{k}={v}" for k, v in a.var)}: {len(m) // 2} disks, '
              f'omega_max {wmax:.6g} 1/s (undamped Verlet edge 2/omega_max = {2.0 / wmax:.6g} s); '
              f'derived limit with the dashpots {d:.6g} s; the deck steps {dt:.6g} s = '
              f'{dt / d:.3f} of it')
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        lmp = deck_scene(os.path.abspath(a.deck), dict(a.var), tmp)
        dt = lmp.extract_global('dt')
        p = {}
        J = lammps_jacobian(lmp, p, types=[int(t) for t in a.types.split(',')])
        lmp.close()
    ev = np.linalg.eigvals(J)
    d = derived_dt(ev)
    print(f'deck {a.deck} {" ".join(f"{k}={v}" for k, v in a.var)}: {p["n"]} particles of types '
          f'{a.types}, max |Re| {np.max(np.abs(ev.real)):.6g} 1/s, max |Im| '
          f'{np.max(np.abs(ev.imag)):.6g} 1/s; derived limit (all on the predictor-corrector) '
          f'{d:.6g} s; the deck steps {dt:.6g} s = {dt / d:.3f} of it')
    if a.verlet_types:
        vt = [int(t) for t in a.verlet_types.split(',')]
        pc = ~np.isin(p['dof_type'], vt)
        # the densities of types on fix nve are not integrated (virtual particles: extrapolated)
        keep = pc | (np.arange(J.shape[0]) >= p['n'])
        Jk = J[np.ix_(keep, keep)]
        dm = mixed_dt(Jk, pc[keep], 0.5 * d, 4.0 * d)
        print(f'  with types {a.verlet_types} on velocity Verlet: derived limit {dm:.6g} s; the '
              f'deck steps {dt / dm:.3f} of it')
    return 0


if __name__ == '__main__':
    sys.exit(main())
