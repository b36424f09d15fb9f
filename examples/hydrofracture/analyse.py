#!/usr/bin/env python3
"""Crack analysis of one hydrofracture run (KAU13 sec. 5), from its break log, history and dump.

    analyse.py RUNDIR [--t-aspect T]

Times count from the start of pumping (tconf in hf_meta.dat). Crack tip (KAU13 Fig. 14): the lowest broken bond within the central half of the block
(|x - xc| < Wb/4), the deck's own criterion; depth below the notch tip y0 = Hb - dn. Break-through
(Fig. 15): the first time the tip is within 0.2 Hb of the block's bottom. Aspect ratio at time T
(Fig. 16): crack length (y0 - y_tip, zero while no bond below the notch tip has broken) over the
largest opening, the x-separation of the two crack walls (mean x-displacement of the rock in the
strip (xk, xk + Wb/4) minus that in (xk - Wb/4, xk), xk the median x of the breaks so far, per
depth bin of 2 dx, between the tip and the notch, or in the bin under the notch while there is no
crack). The displacement is taken from the dump frame at the start of pumping to the frame
nearest T: from the first frame (step 0) it would include the block's lateral compression by the
confinement stage, about -0.02 mm, as large as the openings themselves. Uses the sphdem package.
"""
import argparse
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'python'))
import sphdem  # noqa: E402

ROCK_TYPE = 2


def geometry(rundir):
    """Block width/height, notch size, spacing, confining stress, pump start and time step from
    hf_meta.dat."""
    with open(os.path.join(rundir, 'hf_meta.dat')) as fh:
        meta = fh.read()
    m = re.search(r'block (\S+) x (\S+) m .* notch (\S+) x (\S+) m', meta)
    Wb, Hb, wn, dn = (float(v) for v in m.groups())
    dx = float(re.search(r'spacing ([^,\s]+)', meta).group(1))
    m = re.search(r'confining ([^,\s]+) Pa', meta)
    sigc = float(m.group(1)) if m else float('nan')
    m = re.search(r'pump from ([^,\s]+) s', meta)
    tconf = float(m.group(1)) if m else 0.0
    dt = float(re.search(r'dt (\S+),', meta).group(1))
    # the KGD scales (E', K_Ic, Q0, K_m), where the deck wrote them
    kgd = {}
    for key, name in (('Ep', r'Ep'), ('KIc', r'K_Ic'), ('Q0', r'Q0'), ('Km', r'K_m')):
        m = re.search(r'KGD:.*\b' + name + r' ([^,\s]+)', meta)
        kgd[key] = float(m.group(1)) if m else float('nan')
    return dict(Wb=Wb, Hb=Hb, wn=wn, dn=dn, dx=dx, xc=0.5 * Wb, y0=Hb - dn, sigc=sigc,
                tconf=tconf, dt=dt, **kgd)


def analyse(rundir, t_aspect=None):
    g = geometry(rundir)
    hist = sphdem.read_history(os.path.join(rundir, 'hf_history.dat'))
    breaks = sphdem.read_breaklog(os.path.join(rundir, 'breaks.dat'))
    # the deck's own criterion: the lowest break within the central half of the block
    filt = dict(xc=g['xc'], band=0.25 * g['Wb'])
    tbt = sphdem.break_through_time(breaks, y_bottom=0.0, tol=0.2 * g['Hb'], **filt)
    th, yh = sphdem.tip_history(breaks, **filt)
    # times from the start of pumping (the piston starts at tconf)
    out = dict(geometry=g, hist=hist, breaks=breaks, t_break=tbt - g['tconf'],
               tip_times=th - g['tconf'], tip_depth=g['y0'] - yh,
               t_first=float(th[0]) - g['tconf'] if len(th) else float('nan'),
               p_peak=float(np.max(hist['pnotch'])))
    if t_aspect is not None:
        out.update(aspect_at(rundir, g, breaks, filt, t_aspect + g['tconf']))
        out['t_aspect'] -= g['tconf']
    return out


def frame_times(rundir):
    """Times of the dump frames, from the start of pumping (s), without reading the atoms."""
    g = geometry(rundir)
    steps, grab = [], False
    with open(os.path.join(rundir, 'dump.hydrofracture')) as fh:
        for line in fh:
            if grab:
                steps.append(int(line))
            grab = line.startswith('ITEM: TIMESTEP')
    return np.array(steps) * g['dt'] - g['tconf']


def aspect_at(rundir, g, breaks, filt, t):
    """Crack length, largest opening and aspect ratio at the dump frame nearest time t."""
    frames = sphdem.read_dump(os.path.join(rundir, 'dump.hydrofracture'))
    dt = g['dt']
    steps = np.array([f.timestep for f in frames])
    # the reference: the frame nearest the start of pumping, after the confinement stage. Within
    # 0.1 tconf of it the confinement has settled (its drag relaxes in tconf/4) and the piston's
    # ramp has barely begun; frames fall on the pump start only where dtdump divides tconf
    k0 = int(np.argmin(np.abs(steps * dt - g['tconf'])))
    if abs(steps[k0] * dt - g['tconf']) > 0.1 * g['tconf']:
        raise ValueError(f'{rundir}: no dump frame within 0.1 tconf of the start of pumping, '
                         f't = {g["tconf"]:g} s (choose dtdump <= 0.1 tconf, or one that divides '
                         f'tconf)')
    k = int(np.argmin(np.abs(steps * dt - t)))
    if k < k0:
        raise ValueError(f'{rundir}: aspect ratio asked at t = {t - g["tconf"]:g} s, before pumping')
    ref, cur = frames[k0], frames[k]
    tk = steps[k] * dt
    # breaks above the notch tip only (the notch's rims) are no crack below it
    length = g['y0'] - sphdem.crack_tip(breaks, t=tk, **filt)
    length = max(length, 0.0) if np.isfinite(length) else 0.0
    # depth bins of 2 dx down from the notch tip (the last one ends at y0)
    nb = int(np.floor(g['y0'] / (2.0 * g['dx']) + 1e-9))
    ybins = g['y0'] - 2.0 * g['dx'] * np.arange(nb, -1, -1)
    # the crack's axis: the median x of the breaks so far (it starts at a notch corner)
    sel = breaks['time'] <= tk
    xcr = float(np.median(breaks['x'][sel])) if sel.any() else g['xc']
    op = sphdem.crack_opening(ref, cur, xcr, 0.25 * g['Wb'], ybins,
                              mask=np.asarray(ref['type']) == ROCK_TYPE)
    # the opening along the crack: the bins between the tip and the notch
    along = (op.y >= g['y0'] - length) & (op.y <= g['y0'])
    along[-1] = True                            # the bin under the notch: the crack's mouth
    wmax = float(np.nanmax(op.opening[along]))
    # no crack yet: length 0, aspect ratio 0; a crack that has not opened: NaN
    ar = length / wmax if wmax > 0 else (0.0 if length == 0 else float('nan'))
    return dict(t_aspect=tk, length=length, opening=wmax, aspect=ar, frames=frames, frame=k)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('rundir')
    ap.add_argument('--t-aspect', type=float)
    a = ap.parse_args()
    r = analyse(a.rundir, a.t_aspect)
    print(f"first break {r['t_first']:.6g} s, break-through {r['t_break']:.6g} s, "
          f"peak notch pressure {r['p_peak']:.4g} Pa")
    if a.t_aspect is not None:
        print(f"at t = {r['t_aspect']:.6g} s: length {r['length']:.4g} m, largest opening "
              f"{r['opening']:.4g} m, aspect ratio {r['aspect']:.3g}")


if __name__ == '__main__':
    main()
