"""Regular particle lattices for filling boxes."""

import math

import numpy as np

from . import memory

__all__ = ["cell_centres", "lattice_cells", "spacing_for_mass"]


def _per_axis(name, value, dim):
    """value as dim floats (one value is used for every axis)."""
    arr = np.asarray(value, dtype=np.float64).reshape(-1)
    if arr.shape not in ((1,), (dim,)):
        raise ValueError(f"{name} must have 1 or {dim} values, got {arr.size}")
    arr = np.broadcast_to(arr, (dim,)).copy()
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} = {tuple(arr.tolist())} must be finite")
    return arr


def lattice_cells(lo, hi, dx):
    """The cells of the lattice of :func:`cell_centres`, without its positions.

    Returns
    -------
    counts : ndarray of int64, shape (dim,)
        Cells per axis.
    spacing : ndarray, shape (dim,)
        Spacing used on each axis.
    """
    lo = np.atleast_1d(np.asarray(lo, dtype=np.float64))
    dim = lo.shape[0]
    lo = _per_axis("lo", lo, dim)
    hi = _per_axis("hi", hi, dim)
    dx = _per_axis("dx", dx, dim)
    if np.any(hi <= lo):
        raise ValueError(f"box lo = {tuple(lo.tolist())}, hi = {tuple(hi.tolist())}: need lo < hi "
                         "on every axis")
    if np.any(dx <= 0.0):
        raise ValueError(f"dx = {tuple(dx.tolist())} must be > 0")
    counts = np.maximum(1, np.rint((hi - lo) / dx)).astype(np.int64)
    if np.prod(counts.astype(float)) > 2.0**31:
        raise ValueError(f"a lattice of {' x '.join(map(str, counts))} particles is too large")
    return counts, (hi - lo) / counts


def cell_centres(lo, hi, dx):
    """Particles at the centres of a regular grid of cells filling a box.

    Each axis k is split into ``n_k = max(1, round((hi_k - lo_k) / dx_k))``
    equal cells, so the lattice fills the box exactly; the spacing actually
    used, ``(hi_k - lo_k) / n_k``, differs from dx_k when the box length is
    not a whole multiple of it.

    Parameters
    ----------
    lo, hi : sequence of float
        Corners of the box, one value per axis, lo < hi.
    dx : float or sequence of float
        Requested spacing, > 0 (one value for all axes, or one per axis).

    Returns
    -------
    x : ndarray, shape (n, dim)
        Positions; the last axis varies fastest.
    spacing : ndarray, shape (dim,)
        Spacing used on each axis; every particle stands for the volume
        ``prod(spacing)``.
    """
    counts, spacing = lattice_cells(lo, hi, dx)
    lo = np.atleast_1d(np.asarray(lo, dtype=np.float64))
    dim = counts.shape[0]
    # the coordinate grids and the stacked positions, 2 dim doubles a particle, before they exist (a
    # block of 1e9 particles was killed by the OS while numpy filled them)
    n = int(np.prod(counts))
    memory.check_fits(16 * dim * n, n, subject="the lattice")
    axes = [lo[k] + (np.arange(counts[k]) + 0.5) * spacing[k] for k in range(dim)]
    grids = np.meshgrid(*axes, indexing="ij")
    x = np.stack([g.ravel() for g in grids], axis=1)
    return x, spacing


def spacing_for_mass(mass, rho, dim):
    """Lattice spacing that gives particles of the given mass at density rho:
    ``dx = (mass / rho) ** (1 / dim)``."""
    mass, rho = float(mass), float(rho)
    if not (mass > 0.0 and math.isfinite(mass)):
        raise ValueError(f"mass = {mass!r} must be positive and finite")
    if not (rho > 0.0 and math.isfinite(rho)):
        raise ValueError(f"rho = {rho!r} must be positive and finite")
    return (mass / rho) ** (1.0 / dim)
