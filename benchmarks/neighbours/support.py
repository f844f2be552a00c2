"""Brute-force count of the pairs inside the kernel support, r_ab < 2 h_ab with h_ab the mean of
the two smoothing lengths (METHOD 2.2), in a periodic unit box: the neighbours a pair loop does
work for, against which the neighbour-list entries (stats()["pairs"]) are compared. Independent of
the library's lists: a cell grid of side >= 2 max(h), every particle against the 3^d cells around
its own, the minimum image for the periodic wrap."""
import itertools

import numpy as np


def support_pairs(x, h):
    """Number of ordered pairs (a, b), a != b, with |x_a - x_b| < h_a + h_b (periodic unit box)."""
    x = np.asarray(x, dtype=float) % 1.0
    h = np.asarray(h, dtype=float)
    n, dim = x.shape
    cells = max(3, int(1.0 / (2.0 * np.max(h))))  # cell side >= the largest support, >= 3 cells
    c = np.minimum((x * cells).astype(np.int64), cells - 1)
    key = np.ravel_multi_index(c.T, (cells,) * dim)
    order = np.argsort(key, kind="stable")
    starts = np.searchsorted(key[order], np.arange(cells**dim + 1))
    total = 0
    for offset in itertools.product((-1, 0, 1), repeat=dim):
        other = np.ravel_multi_index(((c + offset) % cells).T, (cells,) * dim)
        count = starts[other + 1] - starts[other]
        a = np.repeat(np.arange(n), count)
        first = np.repeat(starts[other], count)
        b = order[first + np.arange(len(a)) - np.repeat(np.cumsum(count) - count, count)]
        d = x[b] - x[a]
        d -= np.round(d)  # minimum image
        r2 = np.sum(d * d, axis=1)
        total += int(np.count_nonzero((r2 < (h[a] + h[b]) ** 2) & (a != b)))
    return total
