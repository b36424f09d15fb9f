#!/usr/bin/env python3
"""Crack analysis of one hydrofracture run (KAU13 sec. 5), from its break log, history and dump.

    analyse.py RUNDIR [--t-aspect T]

Times count from the start of pumping (tconf in hf_meta.dat). Crack tip (KAU13 Fig. 14): the lowest broken bond within the central half of the block
(|x - xc| < Wb/4), the deck's own criterion; depth below the notch tip y0 = Hb - dn. Break-through
(Fig. 15): the first time the tip is within 0.2 Hb of the block's bottom. Aspect ratio at time T
(Fig. 16): crack length (y0 - y_tip) over the largest opening, the x-separation of the two crack
walls (mean x-displacement of the rock in the strip (xk, xk + Wb/4) minus that in (xk - Wb/4, xk),
xk the median x of the breaks so far, per depth bin of 2 dx, from the first dump frame to the
frame nearest T). Uses the sphdem package.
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
    """Block width/height, notch depth, spacing from hf_meta.dat."""
    meta = open(os.path.join(rundir, 'hf_meta.dat')).read()
    m = re.search(r'block (\S+) x (\S+) m .* notch (\S+) x (\S+) m', meta)
    Wb, Hb, wn, dn = (float(v) for v in m.groups())
    dx = float(re.search(r'spacing ([^,\s]+)', meta).group(1))
    m = re.search(r'confining ([^,\s]+) Pa', meta)
    sigc = float(m.group(1)) if m else float('nan')
    m = re.search(r'pump from ([^,\s]+) s', meta)
    tconf = float(m.group(1)) if m else 0.0
    return dict(Wb=Wb, Hb=Hb, wn=wn, dn=dn, dx=dx, xc=0.5 * Wb, y0=Hb - dn, sigc=sigc,
                tconf=tconf)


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


def aspect_at(rundir, g, breaks, filt, t):
    """Crack length, largest opening and aspect ratio at the dump frame nearest time t."""
    frames = sphdem.read_dump(os.path.join(rundir, 'dump.hydrofracture'))
    meta = open(os.path.join(rundir, 'hf_meta.dat')).read()
    dt = float(re.search(r'dt (\S+),', meta).group(1))
    steps = np.array([f.timestep for f in frames])
    k = int(np.argmin(np.abs(steps * dt - t)))
    ref, cur = frames[0], frames[k]
    tk = steps[k] * dt
    length = g['y0'] - sphdem.crack_tip(breaks, t=tk, **filt)
    if not np.isfinite(length):
        length = 0.0
    ybins = np.arange(0.0, g['y0'] + 1e-12, 2.0 * g['dx'])
    # the crack's axis: the median x of the breaks so far (it starts at a notch corner)
    sel = breaks['time'] <= tk
    xcr = float(np.median(breaks['x'][sel])) if sel.any() else g['xc']
    op = sphdem.crack_opening(ref, cur, xcr, 0.25 * g['Wb'], ybins,
                              mask=np.asarray(ref['type']) == ROCK_TYPE)
    # the opening along the crack: the bins between the tip and the notch
    along = (op.y >= g['y0'] - length) & (op.y <= g['y0'])
    wmax = float(np.nanmax(op.opening[along])) if along.any() and length > 0 else 0.0
    # no crack yet: length 0, aspect ratio 0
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
