"""Mass of lattice blocks clipped by a shape (``Scene.add_block(shape=...)``).

A block's particles each carry the mass of their lattice cell, ``rho *
prod(spacing)``. A box filled whole has exactly its mass; a block clipped by
a shape keeps the cells whose centres lie inside, and their volume differs
from the shape's by the cells cut by its surface: for a disc of radius R the
error is a few per cent at R / dx = 6 ... 10, of either sign. This module
estimates the volume of the shape inside the block, so that the scene can
warn (:func:`check_blocks`) or rescale the masses (``exact_mass=True``).

The estimate: the cells of the block whose centre and the centres of all
their 3^dim neighbours lie on the same side of the shape count whole (inside)
or not at all; each other cell is sampled by ``k = s^dim`` stratified points
(one uniform random point in each of the s^dim sub-cells, from a fixed seed,
so a scene is reproducible) and counts the fraction inside. The standard
error of the sum is at most ``cell volume * sqrt(sum_i f_i (1 - f_i) / k)``
(the error of plain Monte Carlo with k points per cell, which stratified
sampling never exceeds), f_i the fraction of cut cell i. Features of the
shape smaller than a cell that fall between the cell centres are not seen.
"""

import os
import sys
import warnings

import numpy as np

__all__ = ["clipped_volume", "check_blocks", "TOLERANCE"]

#: relative difference of a clipped block's lattice volume and the shape's volume
#: above which the scene warns
TOLERANCE = 0.005
_SAMPLES = 500_000  # budget of sample points over the cut cells of one block
_SEED = 20261224


def _mask(shape, points):
    keep = np.asarray(shape(points))
    if keep.shape != (points.shape[0],):
        raise ValueError(f"shape(x) must return a bool array of shape ({points.shape[0]},), "
                         f"got shape {keep.shape}")
    return keep.astype(bool)


def clipped_volume(shape, lo, hi, spacing):
    """Volume of the part of the box [lo, hi] where ``shape`` is true.

    Parameters
    ----------
    shape : callable
        ``shape(x) -> bool array (n,)`` for positions x (n, dim); it is also
        called on the cell centres one cell beyond the box.
    lo, hi, spacing : arrays (dim,)
        The block's box and the lattice spacing that tiles it.

    Returns
    -------
    volume, error : float
        The estimate and its standard error (see the module notes).
    """
    lo, hi, spacing = (np.asarray(a, dtype=np.float64) for a in (lo, hi, spacing))
    dim = lo.shape[0]
    counts = np.rint((hi - lo) / spacing).astype(np.int64)
    axes = [lo[k] + (np.arange(-1, counts[k] + 1) + 0.5) * spacing[k] for k in range(dim)]
    grid = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1)
    inside = _mask(shape, grid).reshape(counts + 2)
    core = tuple(slice(1, -1) for _ in range(dim))
    all_in, any_in = inside[core].copy(), inside[core].copy()
    for offset in np.ndindex(*(3,) * dim):
        shifted = inside[tuple(slice(o, o + c) for o, c in zip(offset, counts))]
        all_in &= shifted
        any_in |= shifted
    cut = any_in & ~all_in
    cell = float(np.prod(spacing))
    n_cut = int(cut.sum())
    if n_cut == 0:
        return cell * int(all_in.sum()), 0.0
    s = int(np.clip(np.floor((_SAMPLES / n_cut) ** (1.0 / dim)), 2, 64))
    k = s**dim
    rng = np.random.default_rng(_SEED)
    corners = lo + np.argwhere(cut) * spacing  # (n_cut, dim) lower corners of the cut cells
    sub = np.stack([g.ravel() for g in np.meshgrid(*[np.arange(s)] * dim, indexing="ij")], axis=1)
    fractions = np.empty(n_cut)
    chunk = max(1, _SAMPLES // k)
    for start in range(0, n_cut, chunk):
        c = corners[start:start + chunk]
        jitter = rng.random((c.shape[0], k, dim))
        points = c[:, None, :] + (sub[None, :, :] + jitter) * (spacing / s)
        inside_points = _mask(shape, points.reshape(-1, dim)).reshape(-1, k)
        fractions[start:start + chunk] = inside_points.mean(axis=1)
    volume = cell * (int(all_in.sum()) + float(fractions.sum()))
    error = cell * float(np.sqrt(np.sum(fractions * (1.0 - fractions)) / k))
    return volume, error


def _caller_outside_pycsph():
    """The warnings stacklevel of the first caller outside this package."""
    package = os.path.dirname(os.path.abspath(__file__)) + os.sep
    level, frame = 1, sys._getframe(1)
    while frame is not None and frame.f_code.co_filename.startswith(package):
        frame, level = frame.f_back, level + 1
    return level


def check_blocks(blocks):
    """Warn about each clipped block whose particles' volume (cells kept times the
    cell volume) differs from the shape's volume by more than :data:`TOLERANCE`.

    ``blocks`` are dicts with ``where``, ``box`` (a hashable key of the lattice:
    lo, hi, spacing), ``keep`` (the mask of the lattice cells kept), ``volume``,
    ``error`` (:func:`clipped_volume`) and ``lattice_volume``. Blocks on the same
    lattice whose masks together take every cell exactly once tile their box, so
    their sum is exact: they are not warned about. The warning points at the
    first caller outside pycsph (e.g. the line creating the Simulation).
    """
    by_box = {}
    for block in blocks:
        by_box.setdefault(block["box"], []).append(block)
    for group in by_box.values():
        if len(group) > 1 and np.all(sum(b["keep"].astype(np.int64) for b in group) == 1):
            continue
        for b in group:
            rel = b["lattice_volume"] / b["volume"] - 1.0
            if abs(rel) > TOLERANCE:
                warnings.warn(
                    f"{b['where']}: the volume of the lattice cells kept by shape= differs by "
                    f"{rel:+.2%} from that of the shape inside the block ({b['lattice_volume']:.6g} against "
                    f"{b['volume']:.6g} +- {b['error']:.2g}), so the body's mass is off by as "
                    "much; pass exact_mass=True to scale its particle masses to the shape's "
                    "volume, or refine dx", UserWarning, stacklevel=_caller_outside_pycsph())
