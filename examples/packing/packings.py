"""The packings that the application decks read as data (issue 17; README.md).

A deck (../boudinage/in.boudinage, ../hydrofracture/in.hydrofracture) reads its packing from the
data file ``pkfile``. The files of the README's runs are in ``data/``; :func:`ensure` makes a
missing one, once, on one rank, by running the deck itself with ``-var pk_mode make`` (the deck
grows the packing in its own box, writes the file and stops), so that every rank count then
starts from the same disks.
"""
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, 'data')


def name(scene, **params):
    """The file name a deck gives its packing: ``scene_k1v1_k2v2....data.gz`` in the deck's order
    of the parameters (hydrofracture: res, seed; boudinage: nl, aspect, hm, seed), each value
    written as LAMMPS substitutes it (``%g``)."""
    return scene + ''.join(f'_{k}{v:g}' if isinstance(v, (int, float)) else f'_{k}{v}'
                           for k, v in params.items()) + '.data.gz'


def ensure(lmp, deck, deck_vars, filename, cache_dir):
    """The path of the packing ``filename``: the committed one in data/ if it exists, else the one
    in ``cache_dir``, made there first if missing (on one rank: ``lmp -in deck deck_vars -var
    pk_mode make``). ``deck_vars`` are the deck's ``-var`` arguments that set its geometry and
    seed, as a flat list."""
    committed = os.path.join(DATA, filename)
    if os.path.exists(committed):
        return committed
    os.makedirs(cache_dir, exist_ok=True)
    path = os.path.join(os.path.abspath(cache_dir), filename)
    if not os.path.exists(path):
        tmp = path + '.part.gz'
        cmd = [lmp, '-in', deck, *deck_vars, '-var', 'pk_mode', 'make', '-var', 'pkfile', tmp,
               '-log', 'none', '-screen', 'none']
        subprocess.run(cmd, cwd=cache_dir, check=True, env=dict(os.environ, OMP_NUM_THREADS='1'))
        os.replace(tmp, path)
    return path
