"""sphdem: analysis of SPHDEM runs (LAMMPS dumps, break/bond logs, history files).

Pure numpy (matplotlib for :mod:`sphdem.plot` only, imported on demand); no LAMMPS needed.

Modules: :mod:`~sphdem.dump` (dump frames), :mod:`~sphdem.records` (break log, bond log, fix print
and fix ave/time files, intact bonds), :mod:`~sphdem.clusters` (fragments, boudins),
:mod:`~sphdem.strain` (strain and strain rate from walls), :mod:`~sphdem.crack` (crack tip,
length, opening), :mod:`~sphdem.profiles` (binned profiles and errors), :mod:`~sphdem.stats`
(trends over seeds with the packing's offset removed), :mod:`~sphdem.checks` (pass/fail reports of
the check scripts), :mod:`~sphdem.runs` (deck runs, several at a time), :mod:`~sphdem.plot`
(snapshots, panel rows, line plots).
"""
from .checks import report
from .clusters import bond_counts, cluster_labels, cluster_sizes, count_clusters
from .crack import (aspect_ratio, break_through_time, crack_length, crack_opening, crack_tip,
                    tip_depth, tip_history)
from .dump import Frame, iter_dump, read_dump
from .profiles import bin_profile, relative_errors
from .records import (intact_bonds, read_ave_time, read_bondlog, read_breaklog, read_history)
from .runs import frozen_copy, run_deck, run_many
from .stats import fixed_effects, largest_decrease, pooled_slope
from .strain import engineering_strain, strain_rate, true_strain, wall_gap

__version__ = '0.1.0'

__all__ = ['Frame', 'iter_dump', 'read_dump',
           'read_breaklog', 'read_bondlog', 'read_history', 'read_ave_time', 'intact_bonds',
           'cluster_labels', 'cluster_sizes', 'count_clusters', 'bond_counts',
           'wall_gap', 'engineering_strain', 'true_strain', 'strain_rate',
           'crack_tip', 'tip_history', 'tip_depth', 'crack_length', 'break_through_time',
           'crack_opening', 'aspect_ratio',
           'bin_profile', 'relative_errors',
           'fixed_effects', 'pooled_slope', 'largest_decrease', 'report',
           'frozen_copy', 'run_deck', 'run_many']


def __getattr__(name):
    # sphdem.plot on first use, so that importing sphdem does not import matplotlib
    if name == 'plot':
        import importlib
        return importlib.import_module('.plot', __name__)
    raise AttributeError(f'module {__name__!r} has no attribute {name!r}')
