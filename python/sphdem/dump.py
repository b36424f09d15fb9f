"""Read LAMMPS text dumps (``dump custom``, ``dump atom``, ``write_dump custom``), plain or gzipped.

A dump file is a sequence of frames::

    ITEM: TIMESTEP
    1000
    ITEM: NUMBER OF ATOMS
    3
    ITEM: BOX BOUNDS pp ff pp          (triclinic: "ITEM: BOX BOUNDS xy xz yz pp ff pp",
    0.0 1.0                             three numbers per line: lo hi tilt)
    0.0 2.0
    -0.5 0.5
    ITEM: ATOMS id type x y c_dsp[1]
    1 1 0.1 0.2 0.0
    ...

Optional ``ITEM: UNITS`` and ``ITEM: TIME`` sections are read too. Every frame becomes a
:class:`Frame`; its columns are numpy arrays named as in the ``ITEM: ATOMS`` line (``id``,
``type``, ``x``, ``c_dsp[1]``, ``f_pp``, ``radius``, ...). Integer columns (``id``, ``type``,
``mol``, image flags ...) are int64, others float64; a column that is not numeric (``element``)
is kept as strings.

    >>> frames = read_dump('run.dump.gz')              # doctest: +SKIP
    >>> f = frames[-1].sorted('id')                     # doctest: +SKIP
    >>> f['x'], f.box, f.boundary, f.timestep           # doctest: +SKIP
"""
import glob
import gzip
import io
import os
import re
import warnings

import numpy as np

__all__ = ['Frame', 'iter_dump', 'read_dump', 'open_text']

#: columns stored as integers
INT_COLUMNS = {'id', 'type', 'mol', 'proc', 'procp1', 'ix', 'iy', 'iz'}


def open_text(path):
    """Open a text file for reading, transparently gunzipping ``.gz`` files (or any file that
    starts with the gzip magic bytes). A file object that is already open is returned as is."""
    if hasattr(path, 'read'):
        return path
    with open(path, 'rb') as fb:
        magic = fb.read(2)
    if magic == b'\x1f\x8b':
        return io.TextIOWrapper(gzip.open(path, 'rb'))
    return open(path, 'r')


class Frame:
    """One dump snapshot.

    Attributes
    ----------
    timestep : int
    natoms : int
    time : float or None (``ITEM: TIME``, written with ``dump_modify time yes``)
    units : str or None (``ITEM: UNITS``)
    box : (3, 2) float array of lo, hi per dimension (for a triclinic box: the bounding box as
        written by LAMMPS, see ``tilt``)
    tilt : (3,) float array xy xz yz, or None for an orthogonal box
    boundary : tuple of 3 strings, the flags of the BOX BOUNDS line, e.g. ``('pp', 'ff', 'pp')``
        (empty strings if the line has none)
    columns : list of column names, in file order
    data : dict column name -> numpy array of length natoms
    """

    def __init__(self, timestep, natoms, box, boundary, columns, data, tilt=None, time=None,
                 units=None):
        self.timestep = int(timestep)
        self.natoms = int(natoms)
        self.box = np.asarray(box, dtype=float).reshape(3, 2)
        self.boundary = tuple(boundary)
        self.columns = list(columns)
        self.data = dict(data)
        self.tilt = None if tilt is None else np.asarray(tilt, dtype=float)
        self.time = time
        self.units = units

    # dict-like access to the columns
    def __getitem__(self, name):
        return self.data[name]

    def __contains__(self, name):
        return name in self.data

    def __len__(self):
        return self.natoms

    def keys(self):
        return list(self.columns)

    @property
    def lengths(self):
        """Box lengths (hi - lo) per dimension."""
        return self.box[:, 1] - self.box[:, 0]

    @property
    def periodic(self):
        """Tuple of 3 bools: True where the boundary flags of a dimension are ``pp``."""
        return tuple(b == 'pp' for b in self.boundary) if any(self.boundary) else (False,) * 3

    def _subset(self, index):
        data = {k: v[index] for k, v in self.data.items()}
        n = len(next(iter(data.values()))) if data else 0
        return Frame(self.timestep, n, self.box, self.boundary, self.columns, data, self.tilt,
                     self.time, self.units)

    def sorted(self, key='id'):
        """A copy of the frame with the rows sorted by column ``key`` (stable sort)."""
        return self._subset(np.argsort(self.data[key], kind='stable'))

    def select(self, mask):
        """A copy of the frame with only the rows where ``mask`` (bool array or index array) is
        set, e.g. ``f.select(f['type'] == 2)``."""
        return self._subset(np.asarray(mask))

    def __repr__(self):
        return (f'Frame(timestep={self.timestep}, natoms={self.natoms}, '
                f'columns={self.columns})')


def _parse_atoms(lines, columns):
    ncol = len(columns)
    data = {}
    text = ' '.join(lines)
    with warnings.catch_warnings():
        warnings.simplefilter('ignore', DeprecationWarning)
        flat = np.fromstring(text, dtype=float, sep=' ')     # fast C parser, numbers only
    if flat.size == ncol * len(lines):
        arr = flat.reshape(len(lines), ncol)
        for k, name in enumerate(columns):
            data[name] = arr[:, k]
    else:       # a non-numeric column (or a malformed line): token by token
        tokens = text.split()
        if len(tokens) != ncol * len(lines):
            raise ValueError(f'dump: expected {ncol} columns per atom line, got {len(tokens)} '
                             f'tokens for {len(lines)} lines')
        arr = np.array(tokens, dtype=object).reshape(len(lines), ncol)
        for k, name in enumerate(columns):
            try:
                data[name] = arr[:, k].astype(float)
            except ValueError:
                data[name] = arr[:, k].astype(str)
    for name in columns:
        if name in INT_COLUMNS and data[name].dtype.kind == 'f':
            data[name] = np.rint(data[name]).astype(np.int64)
    if not lines:
        for name in columns:
            data[name] = np.zeros(0, dtype=np.int64 if name in INT_COLUMNS else float)
    return data


def _iter_file(fh):
    timestep = natoms = time = units = None
    box = tilt = None
    boundary = ('', '', '')
    line = fh.readline()
    while line:
        s = line.strip()
        if not s:
            line = fh.readline()
            continue
        if not s.startswith('ITEM:'):
            raise ValueError(f'dump: expected an ITEM: line, got {s[:60]!r}')
        item = s[5:].strip()
        if item.startswith('TIMESTEP'):
            timestep = int(fh.readline().split()[0])
        elif item.startswith('TIME'):
            time = float(fh.readline().split()[0])
        elif item.startswith('UNITS'):
            units = fh.readline().strip()
        elif item.startswith('NUMBER OF ATOMS'):
            natoms = int(fh.readline().split()[0])
        elif item.startswith('BOX BOUNDS'):
            words = item.split()[2:]
            triclinic = words[:3] == ['xy', 'xz', 'yz']
            flags = words[3:] if triclinic else words
            boundary = tuple(flags) if len(flags) == 3 else ('', '', '')
            rows = [[float(v) for v in fh.readline().split()] for _ in range(3)]
            box = [r[:2] for r in rows]
            tilt = [r[2] for r in rows] if triclinic else None
        elif item.startswith('ATOMS'):
            columns = item.split()[1:]
            if natoms is None or timestep is None or box is None:
                raise ValueError('dump: ITEM: ATOMS before TIMESTEP, NUMBER OF ATOMS or BOX BOUNDS')
            lines = [fh.readline() for _ in range(natoms)]
            if lines and not lines[-1]:
                raise ValueError(f'dump: truncated frame at timestep {timestep}')
            data = _parse_atoms(lines, columns)
            yield Frame(timestep, natoms, box, boundary, columns, data, tilt, time, units)
            time = units = None
        else:
            raise ValueError(f'dump: unknown section ITEM: {item}')
        line = fh.readline()


def _natural_key(path):
    return [int(t) if t.isdigit() else t for t in re.split(r'(\d+)', os.path.basename(path))]


def _expand(paths):
    if isinstance(paths, (str, os.PathLike)):
        p = os.fspath(paths)
        if any(c in p for c in '*?['):
            found = sorted(glob.glob(p), key=_natural_key)
            if not found:
                raise FileNotFoundError(p)
            return found
        return [p]
    if hasattr(paths, 'read'):
        return [paths]
    return list(paths)


def iter_dump(paths):
    """Iterate over the frames of one dump file, a list of files, or a glob pattern (``dump.*.gz``,
    sorted by the numbers in the names, so ``dump.1000`` comes after ``dump.200``). Yields
    :class:`Frame` objects one at a time (memory for one frame only)."""
    for p in _expand(paths):
        fh = open_text(p)
        try:
            yield from _iter_file(fh)
        finally:
            if fh is not p:
                fh.close()


def read_dump(paths):
    """All frames of a dump (file, list of files or glob pattern) as a list of :class:`Frame`."""
    return list(iter_dump(paths))
