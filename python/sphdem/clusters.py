"""Connected components of atoms through bonds: fragments, boudins.

A cluster is a set of atoms connected through intact bonds (e.g. :func:`sphdem.records.
intact_bonds`). Only the atoms in ``ids`` count, and only bonds with both ends among them: to
count the boudins of a layer, pass the ids of the layer's DEM particles and the intact bonds;
every fragment smaller than ``min_size`` atoms (single particles that broke off, small chips) is
not a boudin.

The union-find is vectorised: every round hooks the larger root of each bond that still joins two
components onto the smaller root (``np.minimum.at``), then compresses all paths by pointer
jumping; a few rounds (about log of the longest chain) suffice.
"""
import numpy as np

__all__ = ['cluster_labels', 'count_clusters', 'cluster_sizes', 'bond_counts']


def _edges(ids, bonds):
    ids = np.asarray(ids, dtype=np.int64).ravel()
    if len(np.unique(ids)) != len(ids):
        raise ValueError('cluster_labels: ids must be unique')
    b = np.asarray(bonds, dtype=np.int64).reshape(-1, 2)
    order = np.argsort(ids)
    sid = ids[order]
    pos = np.searchsorted(sid, b)
    pos = np.minimum(pos, max(len(sid) - 1, 0))
    found = (sid[pos] == b).all(axis=1) if len(sid) else np.zeros(len(b), dtype=bool)
    a = order[pos[found, 0]]
    c = order[pos[found, 1]]
    return ids, a, c


def _roots(n, a, c):
    parent = np.arange(n, dtype=np.int64)
    while True:
        ra, rc = parent[a], parent[c]
        diff = ra != rc
        if not diff.any():
            return parent
        ra, rc = ra[diff], rc[diff]
        np.minimum.at(parent, np.maximum(ra, rc), np.minimum(ra, rc))
        while True:      # pointer jumping: every node points at its root
            pp = parent[parent]
            if np.array_equal(pp, parent):
                break
            parent = pp
        a, c = a[diff], c[diff]


def cluster_labels(ids, bonds):
    """Label of the cluster of every atom in ``ids`` (same order), through ``bonds`` (an (N, 2)
    array of atom ids; bonds with an end not in ``ids`` are ignored). Labels are 0, 1, ... in
    order of decreasing cluster size (0 = the largest; equal sizes ordered by their smallest
    atom id), convenient for colouring snapshots."""
    ids, a, c = _edges(ids, bonds)
    n = len(ids)
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    root = _roots(n, a, c)
    uniq, inv, counts = np.unique(root, return_inverse=True, return_counts=True)
    minid = np.full(len(uniq), np.iinfo(np.int64).max, dtype=np.int64)
    np.minimum.at(minid, inv, ids)
    rank = np.lexsort((minid, -counts))        # by size descending, then smallest id
    newlabel = np.empty(len(uniq), dtype=np.int64)
    newlabel[rank] = np.arange(len(uniq))
    return newlabel[inv]


def cluster_sizes(ids, bonds):
    """Sizes of all clusters (singletons included), largest first."""
    labels = cluster_labels(ids, bonds)
    return np.bincount(labels) if len(labels) else np.zeros(0, dtype=np.int64)


def count_clusters(ids, bonds, min_size=1):
    """Number and sizes of the clusters with at least ``min_size`` atoms.

    Returns ``(count, sizes)``, sizes (int array) largest first. With ``min_size`` > 1 the
    fragments smaller than ``min_size`` are ignored: the boudin count of a broken layer."""
    sizes = cluster_sizes(ids, bonds)
    sizes = sizes[sizes >= min_size]
    return int(len(sizes)), sizes


def bond_counts(ids, bonds):
    """Number of bonds of every atom in ``ids`` (same order), counting the bonds with both ends
    in ``ids`` (as the clusters do)."""
    ids, a, c = _edges(ids, bonds)
    return np.bincount(np.concatenate([a, c]), minlength=len(ids))
