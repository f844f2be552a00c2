"""The particles of a scene's groups, made for any range of their ids.

A group of :class:`pycsph.Scene` is either a lattice block (``add_block``), kept as its
description and materialised only for the ids asked for, or particles given as arrays
(``add_particles``), kept as those arrays. ``arrays(a, b)`` gives the fields of the group's
particles a .. b - 1 (in the group's order) and is the same, value for value, as the
corresponding rows of ``arrays(0, n)``: so each rank of a split run can make its own share of a
scene without making the others' (docs/parallel.md). The callables of a block (``rho``, ``p``,
``e``, ``v``) are then evaluated on parts of the lattice, which gives each particle the value of
the whole evaluation when they give it from its own position only (numpy's elementwise
functions do); a block whose callables do not (a normalisation by a sum over the block, random
numbers: :meth:`BlockGroup.elementwise`) is made whole when it is added, as before.
"""

from dataclasses import dataclass
from typing import Any, Optional

import numpy as np

__all__ = ["ArrayGroup", "BlockGroup"]


@dataclass
class ArrayGroup:
    """Particles given as arrays (``add_particles``)."""

    label: str
    material: int
    x: np.ndarray  # (n, dim)
    v: np.ndarray  # (n, dim)
    m: np.ndarray
    rho: np.ndarray
    energy: str  # "p" or "e"
    value: np.ndarray  # p or e
    h: Optional[np.ndarray]
    start: int

    @property
    def n(self):
        return self.x.shape[0]

    def arrays(self, a, b):
        """x, v, m, rho, the energy value and h of the particles a .. b - 1."""
        return dict(x=self.x[a:b], v=self.v[a:b], m=self.m[a:b], rho=self.rho[a:b],
                    value=self.value[a:b], h=None if self.h is None else self.h[a:b])


@dataclass
class BlockGroup:
    """A lattice block (``add_block``): the cell centres lo + (i + 1/2) spacing of the cells
    ``counts`` (last axis fastest), those where ``keep`` is true when a shape clipped it.

    ``fields(x)`` gives rho, the energy value and v of positions x (the block's callables
    evaluated there, checked); the masses are ``rho prod(spacing)`` (r-z: times 2 pi r, METHOD
    7.1) times ``mass_factor``."""

    label: str
    material: int
    lo: np.ndarray
    spacing: np.ndarray
    counts: tuple
    keep: Optional[np.ndarray]  # the lattice cells kept by shape=, or None (all)
    rings: bool  # r-z ring masses
    mass_factor: float
    energy: str
    fields: Any  # callable x -> (rho, value, v)
    start: int
    h = None

    def __post_init__(self):
        self.n = int(np.prod(self.counts)) if self.keep is None else int(np.count_nonzero(self.keep))

    def positions(self, a, b):
        """The positions (b - a, dim) of the block's particles a .. b - 1."""
        return self._at(np.arange(a, b))

    def _at(self, particles):
        """The positions of the block's particles of the given indices."""
        cells = particles if self.keep is None else np.flatnonzero(self.keep)[particles]
        index = np.unravel_index(cells, self.counts)
        return np.stack([self.lo[k] + (index[k] + 0.5) * self.spacing[k]
                         for k in range(len(self.counts))], axis=1)

    def elementwise(self, k):
        """Whether the callables give the first k particles finite values, the same when
        evaluated with particles from across the block: false for a callable that normalises by
        a sum over the block or draws random numbers, which must see the whole block at once (a
        probe: a callable can pass it and still depend on the others, e.g. a maximum that the
        particles probed do not reach)."""
        first = self._at(np.arange(k))
        spread = np.linspace(0, self.n - 1, 9).round().astype(np.int64)
        with np.errstate(all="ignore"):  # e.g. 0 / 0 of a sum over a few particles: a probe only
            alone = self.fields(first)
            together = self.fields(np.concatenate([first, self._at(spread)]))
        return all(np.all(np.isfinite(a)) and np.array_equal(a, b[:k]) for a, b in zip(alone, together))

    def as_arrays(self):
        """The whole block made now, as an :class:`ArrayGroup`."""
        whole = self.arrays(0, self.n)
        return ArrayGroup(self.label, self.material, whole["x"], whole["v"], whole["m"], whole["rho"],
                          self.energy, whole["value"], None, self.start)

    def arrays(self, a, b):
        x = self.positions(a, b)
        rho, value, v = self.fields(x)
        m = rho * float(np.prod(self.spacing))
        if self.rings:
            m = m * (2.0 * np.pi * x[:, 0])  # ring masses (METHOD 7.1)
        if self.mass_factor != 1.0:
            m = m * self.mass_factor
        return dict(x=x, v=v, m=m, rho=rho, value=value, h=None)
