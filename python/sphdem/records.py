"""Readers for the text records of SPHDEM runs and LAMMPS output files.

* :func:`read_breaklog`: ``pair_style dem/latticebond ... breaklog FILE``, one line per broken
  bond after a header::

      # bond breaks of pair dem/latticebond: step time id_low id_high x y z (x y z: bond midpoint)
      1200 0.0012 17 18 0.0105 0.0021 0

* :func:`read_bondlog`: ``pair_style dem/latticebond ... bondlog FILE``, every bond formed at
  set-up::

      # bonds of pair dem/latticebond formed at step 0: id_low id_high r0
      1 2 0.001

* :func:`read_history`: ``fix print ... title "# time xl xr ..."`` files and ``fix ave/time``
  files (scalar mode; vector mode is read by :func:`read_ave_time`): whitespace columns, named by
  the last comment line before the data.

* :func:`intact_bonds`: the bonds formed minus those broken at or before a step (or time).

All readers accept plain or gzipped files (see :func:`sphdem.dump.open_text`).
"""
import re

import numpy as np

from .dump import open_text

__all__ = ['read_breaklog', 'read_bondlog', 'read_history', 'read_ave_time', 'intact_bonds',
           'bond_keys']

BREAK_COLUMNS = ('step', 'time', 'id_low', 'id_high', 'x', 'y', 'z')


def _split_lines(path):
    """(comment lines, data rows as lists of tokens)."""
    comments, rows = [], []
    with open_text(path) as fh:
        for line in fh:
            s = line.strip()
            if not s:
                continue
            if s.startswith('#'):
                comments.append(s)
            else:
                rows.append(s.split())
    return comments, rows


def read_breaklog(path):
    """Read a break log. Returns a dict of numpy arrays with keys ``step``, ``id_low``,
    ``id_high`` (int64) and ``time``, ``x``, ``y``, ``z`` (float), one entry per broken bond, in
    file order (by step). A log with the header only gives arrays of length 0."""
    _, rows = _split_lines(path)
    for k, r in enumerate(rows):
        if len(r) != 7:
            raise ValueError(f'{path}: break record {k + 1} has {len(r)} fields, expected 7 '
                             f'(step time id_low id_high x y z)')
    a = np.array(rows, dtype=float).reshape(-1, 7)
    out = {name: a[:, k] for k, name in enumerate(BREAK_COLUMNS)}
    for name in ('step', 'id_low', 'id_high'):
        out[name] = np.rint(out[name]).astype(np.int64)
    return out


def read_bondlog(path):
    """Read a bond log. Returns a dict: ``id_low``, ``id_high`` (int64 arrays), ``r0`` (float
    array), ``bonds`` (the (N, 2) int64 array of id_low, id_high) and ``step`` (the step the
    bonds formed at, from the header; None if the header does not say)."""
    comments, rows = _split_lines(path)
    step = None
    for c in comments:
        m = re.search(r'formed at step\s+(\d+)', c)
        if m:
            step = int(m.group(1))
    for k, r in enumerate(rows):
        if len(r) != 3:
            raise ValueError(f'{path}: bond record {k + 1} has {len(r)} fields, expected 3 '
                             f'(id_low id_high r0)')
    a = np.array(rows, dtype=float).reshape(-1, 3)
    ids = np.rint(a[:, :2]).astype(np.int64)
    return {'id_low': ids[:, 0], 'id_high': ids[:, 1], 'r0': a[:, 2], 'bonds': ids, 'step': step}


def _column_names(comments, ncol):
    """Names from the last comment line whose word count (less '#') matches ncol."""
    for c in reversed(comments):
        words = c.lstrip('#').split()
        if len(words) == ncol:
            return words
    return [f'c{k}' for k in range(ncol)]


def read_history(path):
    """Read a ``fix print`` history file or a scalar-mode ``fix ave/time`` file.

    Returns a dict column name -> float array; the names are those of the last comment line
    before the first data line (``# time xl xr yb yt ...`` of ``fix print ... title``, ``#
    TimeStep c_x f_y`` of ``fix ave/time``); if no comment line has as many words as there are
    columns, the columns are named ``c0``, ``c1``, .... Comment lines after the data started (a
    title written again by a restarted run) are skipped. Rows with a different number of fields
    than the first are an error."""
    comments, rows = [], []
    with open_text(path) as fh:
        for line in fh:
            s = line.strip()
            if not s:
                continue
            if s.startswith('#'):
                if not rows:
                    comments.append(s)
                continue
            rows.append(s.split())
    if not rows:
        names = comments[-1].lstrip('#').split() if comments else []
        return {n: np.zeros(0) for n in names}
    ncol = len(rows[0])
    for k, r in enumerate(rows):
        if len(r) != ncol:
            raise ValueError(f'{path}: data row {k + 1} has {len(r)} fields, expected {ncol}')
    a = np.array(rows, dtype=float)
    names = _column_names(comments, ncol)
    return {n: a[:, k] for k, n in enumerate(names)}


def read_ave_time(path):
    """Read a ``fix ave/time`` file, scalar or vector mode, or a ``fix ave/chunk`` file.

    Scalar mode (one line per output): as :func:`read_history`.
    Vector mode (``# TimeStep Number-of-rows`` then ``# Row c_a c_b`` and blocks of rows) and
    ``fix ave/chunk`` (``# Timestep Number-of-chunks Total-count`` then ``# Chunk Coord1 Ncount
    ...``): returns ``{'TimeStep': (nblock,) array, name: (nblock, nrows) array for each
    column}``."""
    comments, rows = _split_lines(path)
    head = comments[-2].lstrip('#').split()[:2] if len(comments) >= 2 else []
    vector = head in (['TimeStep', 'Number-of-rows'], ['Timestep', 'Number-of-chunks'])
    if not vector:
        return read_history(path)
    names = comments[-1].lstrip('#').split()
    steps, blocks, k = [], [], 0
    while k < len(rows):
        step, n = int(rows[k][0]), int(rows[k][1])
        block = np.array(rows[k + 1:k + 1 + n], dtype=float).reshape(n, len(names))
        steps.append(step)
        blocks.append(block)
        k += n + 1
    out = {'TimeStep': np.array(steps, dtype=np.int64)}
    if blocks:
        arr = np.stack(blocks)
        for j, name in enumerate(names):
            out[name] = arr[:, :, j]
    return out


def bond_keys(bonds, base=None):
    """Encode bonds (an (N, 2) array of atom ids, either order) as one int64 per bond,
    ``min(id) * base + max(id)``; ``base`` defaults to one more than the largest id. Two bond
    lists are comparable only when encoded with the same base."""
    b = np.asarray(bonds, dtype=np.int64).reshape(-1, 2)
    lo, hi = b.min(axis=1), b.max(axis=1)
    if base is None:
        base = int(hi.max()) + 1 if len(hi) else 1
    return lo * base + hi


def intact_bonds(bondlog, breaklog, step=None, time=None):
    """Bonds intact at a step: those formed (``bondlog``) minus those broken (``breaklog``) at or
    before ``step`` (or at or before ``time``; with neither, every break counts).

    ``bondlog``/``breaklog`` are file paths or the dicts of :func:`read_bondlog` and
    :func:`read_breaklog`. Returns the (N, 2) int64 array of (id_low, id_high) of the intact
    bonds, in bond-log order. A bond broken but not in the bond log is ignored."""
    formed = read_bondlog(bondlog) if not isinstance(bondlog, dict) else bondlog
    breaks = read_breaklog(breaklog) if not isinstance(breaklog, dict) else breaklog
    bonds = np.asarray(formed['bonds'], dtype=np.int64).reshape(-1, 2)
    sel = np.ones(len(breaks['step']), dtype=bool)
    if step is not None:
        sel &= breaks['step'] <= step
    if time is not None:
        sel &= breaks['time'] <= time
    broken = np.column_stack([breaks['id_low'][sel], breaks['id_high'][sel]])
    if len(bonds) == 0 or len(broken) == 0:
        return bonds.copy()
    base = int(max(bonds.max(), broken.max())) + 1
    keep = ~np.isin(bond_keys(bonds, base), bond_keys(broken, base))
    return bonds[keep]
