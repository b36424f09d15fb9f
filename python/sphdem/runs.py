"""Running decks: one LAMMPS run per call, several at a time.

    >>> jobs = [('w4', {'wh': 4}), ('w2', {'wh': 2})]                       # doctest: +SKIP
    >>> for tag, seconds in run_many('build/lmp', 'out/in.deck', 'out', jobs, nproc=2):
    ...     print(tag, seconds)

The deck should be a copy in the output folder (:func:`frozen_copy`): LAMMPS reads a deck as it
runs, so that editing the original meanwhile would change runs under way.
"""
import os
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

__all__ = ['frozen_copy', 'run_deck', 'run_many']


def frozen_copy(deck, outdir):
    """Copy ``deck`` into ``outdir`` (made if needed) and return the copy's path."""
    os.makedirs(outdir, exist_ok=True)
    dest = os.path.join(outdir, os.path.basename(deck))
    shutil.copy(deck, dest)
    return dest


def run_deck(lmp, deck, cwd, tag, variables, extra_args=()):
    """Run ``lmp -in deck`` in ``cwd`` with ``-var tag TAG`` and one ``-var`` per item of
    ``variables``, the log in ``cwd/log.TAG``, no screen output. Returns (tag, wall seconds);
    raises RuntimeError, with the end of the output on stderr, if LAMMPS fails."""
    cmd = [lmp, '-in', deck, '-log', os.path.join(cwd, f'log.{tag}'), '-screen', 'none',
           '-var', 'tag', tag] + list(extra_args)
    for k, v in variables.items():
        cmd += ['-var', k, str(v)]
    t0 = time.time()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.stderr.write(p.stdout[-2000:] + p.stderr[-2000:])
        raise RuntimeError(f'{tag}: lmp exited with {p.returncode}')
    return tag, time.time() - t0


def run_many(lmp, deck, cwd, jobs, nproc=2, extra_args=()):
    """Run every (tag, variables) of ``jobs`` with :func:`run_deck`, ``nproc`` at a time; yields
    (tag, wall seconds) in the order of ``jobs``."""
    with ThreadPoolExecutor(nproc) as ex:
        yield from ex.map(lambda j: run_deck(lmp, deck, cwd, j[0], j[1], extra_args), jobs)
