"""Writers of small synthetic LAMMPS dumps and SPHDEM records for the tests."""
import gzip
import os


def dump_text(frames):
    """Text of a dump. frames: list of dicts with timestep, box ((lo, hi) x 3), boundary
    (string like 'pp ff pp'), columns (list of names), rows (list of tuples), optional time."""
    out = []
    for f in frames:
        out.append('ITEM: TIMESTEP')
        out.append(str(f['timestep']))
        if 'time' in f:
            out.append('ITEM: TIME')
            out.append(repr(f['time']))
        out.append('ITEM: NUMBER OF ATOMS')
        out.append(str(len(f['rows'])))
        tilt = f.get('tilt')
        head = 'ITEM: BOX BOUNDS ' + ('xy xz yz ' if tilt else '') + f.get('boundary', 'pp pp pp')
        out.append(head.rstrip())
        for k, (lo, hi) in enumerate(f['box']):
            out.append(f'{lo!r} {hi!r}' + (f' {tilt[k]!r}' if tilt else ''))
        out.append('ITEM: ATOMS ' + ' '.join(f['columns']))
        for r in f['rows']:
            out.append(' '.join(str(v) for v in r))
    return '\n'.join(out) + '\n'


def write(path, text, gz=False):
    if gz:
        with gzip.open(path, 'wt') as fh:
            fh.write(text)
    else:
        with open(path, 'w') as fh:
            fh.write(text)
    return path


def write_breaklog(path, records):
    """records: (step, time, id_low, id_high, x, y, z) tuples."""
    lines = ['# bond breaks of pair dem/latticebond: step time id_low id_high x y z '
             '(x y z: bond midpoint)']
    lines += [' '.join(repr(v) if isinstance(v, float) else str(v) for v in r) for r in records]
    return write(path, '\n'.join(lines) + '\n')


def write_bondlog(path, bonds, step=0, r0=1e-3):
    lines = [f'# bonds of pair dem/latticebond formed at step {step}: id_low id_high r0']
    lines += [f'{min(a, b)} {max(a, b)} {r0!r}' for a, b in bonds]
    return write(path, '\n'.join(lines) + '\n')


def tmpfile(d, name):
    return os.path.join(d, name)
