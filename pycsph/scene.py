"""Scene: the initial particles, their materials, the boundaries and gravity.

A scene only collects input; :class:`pycsph.Simulation` hands it to the
library, which validates every particle (finite values, positive mass,
density and smoothing length, inside walls, no overlaps) when it starts. The
scene checks what the library cannot see: array shapes, non-numeric values,
option names, and that each group of particles has exactly one of ``p`` and
``e``.

Particles keep the order in which they were added: the global particle id
(field ``id``) of the k-th particle added is k, and the library's error
messages name particles by that id. A block is kept as its description
(:mod:`pycsph.blocks`) and its particles are made when the simulation starts,
only those of a rank's share in a split run (:meth:`Scene.particles`).
"""

import numbers

import numpy as np

from . import _core, clipping
from .blocks import ArrayGroup, BlockGroup
from .errors import InputError, UnknownNameError
from .lattice import cell_centres, lattice_cells, spacing_for_mass
from .materials import Material
from .scheme import Scheme

__all__ = ["Scene"]

#: particles of a block on which its callables are tried when it is added (and again with
#: others from across the block: BlockGroup.elementwise)
_SAMPLE = 8


#: Old names of boundary kinds: the symmetry plane was called a wall.
_BOUNDARY_ALIASES = {"wall": "symmetry"}


def _numbers(where, name, value):
    """value as a float64 array, or TypeError naming the field."""
    arr = np.asarray(value)
    if arr.dtype.kind in "iuf":
        return arr.astype(np.float64, copy=False)
    if arr.dtype.kind == "O" and all(isinstance(a, numbers.Real) and not isinstance(a, bool)
                                     for a in arr.flat):
        return arr.astype(np.float64)
    raise TypeError(f"{where}: field {name!r} must be numbers, got {value!r:.80}")


def _evaluate(value, x):
    """value(x) for a callable of the positions, else value."""
    return value(x) if callable(value) else value


def _scalar_field(where, name, value, x):
    """A per-particle scalar: a number, an array of shape (n,), or a callable of x."""
    n = x.shape[0]
    arr = _numbers(where, name, _evaluate(value, x))
    if arr.shape == ():
        return np.full(n, float(arr))
    if arr.shape != (n,):
        raise InputError(f"{where}: field {name!r} must be a number or an array of shape ({n},), "
                         f"got shape {arr.shape}")
    return arr.copy()


def _vector_field(where, name, value, x):
    """A per-particle vector: shape (dim,) for all particles, (n, dim), or a callable of x."""
    n, dim = x.shape
    arr = _numbers(where, name, _evaluate(value, x))
    if dim == 1 and arr.shape in ((), (n,)):
        arr = arr.reshape(-1, 1)
    if arr.shape in ((dim,), (1, dim)):
        return np.tile(arr.reshape(1, dim), (n, 1))
    if arr.shape != (n, dim):
        raise InputError(f"{where}: field {name!r} must have shape ({dim},) or ({n}, {dim}), "
                         f"got shape {arr.shape}")
    return arr.copy()


def _energy(where, p, e):
    """Which of p and e carries the energy; exactly one must be given."""
    if p is not None and e is not None:
        raise ValueError(f"{where}: give exactly one of p= (pressure) and e= (specific internal "
                         "energy), not both")
    if p is None and e is None:
        raise ValueError(f"{where}: give one of p= (pressure) and e= (specific internal energy)")
    return ("p", p) if p is not None else ("e", e)


class Scene:
    """Initial particles, materials, boundaries and gravity of a simulation.

    Parameters
    ----------
    dim : int
        Dimension, 1, 2 or 3 (Cartesian); may be left out with ``geometry="rz"``.
    scheme : Scheme, optional
        Numerical settings; default ``Scheme()``.
    geometry : {"cartesian", "rz"}
        ``"rz"``: axisymmetric, coordinates (r, z) of the meridional half-plane
        r >= 0 (dim 2; docs/theory/axisymmetric.md). Each particle is a ring: its
        mass ``m`` is the full ring's, 2 pi r rho times its area in the
        (r, z) plane, and :meth:`add_block` gives the lattice particles those
        masses. Axis 0 (r) starts at the axis r = 0, a mirror boundary; the
        other boundaries are set as in Cartesian scenes. Gas, stiffened gas
        and strength materials (the hoop stress S_tt is the zz component of
        the field ``S``), heat conduction with the ring weights, physical
        viscosity of fluids and its control (the hoop rate u_r / r in the
        viscous stress). Snapshots name the coordinates r and z (docs/output.md).

    Attributes
    ----------
    dim : int
    geometry : str
    scheme : Scheme
    """

    def __init__(self, dim=None, scheme=None, geometry="cartesian"):
        if geometry not in ("cartesian", "rz"):
            raise ValueError(f"Scene: geometry = {geometry!r} must be 'cartesian' or 'rz'")
        if geometry == "rz" and dim is None:
            dim = 2
        if isinstance(dim, bool) or not isinstance(dim, (int, np.integer)) or dim not in (1, 2, 3):
            raise ValueError(f"Scene: dim = {dim!r} must be 1, 2 or 3")
        if geometry == "rz" and dim != 2:
            raise ValueError(f"Scene: the r-z geometry has 2 coordinates (r, z), not dim = {dim}")
        if scheme is not None and not isinstance(scheme, Scheme):
            raise TypeError(f"Scene: scheme must be a pycsph.Scheme, got {type(scheme).__name__}")
        self.dim = int(dim)
        self.geometry = geometry
        self.scheme = scheme if scheme is not None else Scheme()
        self._materials = []
        self._groups = []
        self._clipped = []  # blocks clipped by shape= whose mass is checked (clipping.check_blocks)
        self._bc = [("free", "free") for _ in range(self.dim)]
        self._bounds = [None] * self.dim
        self._gravity = (0.0,) * self.dim
        if geometry == "rz":  # the axis r = 0: mirror ghosts (METHOD 7.5)
            self._bc[0] = ("symmetry", "free")

    @property
    def geometry_code(self):
        """The library's geometry: the dimension, or ``_core.GEOMETRY_RZ``."""
        return _core.GEOMETRY_RZ if self.geometry == "rz" else self.dim

    # ------------------------------------------------------------ materials
    @property
    def materials(self):
        """Materials in id order (the order of first use)."""
        return tuple(self._materials)

    def material_id(self, material):
        """Id of a material of this scene; a new material object is registered.

        Parameters
        ----------
        material : Material or str
            A material object (equal objects are the same material) or the
            name of a material already used in this scene.

        Raises
        ------
        UnknownNameError
            No material of this scene has that name.
        TypeError
            Neither a material nor a name.
        ValueError
            A different material with the same name is already in the scene.
        """
        if isinstance(material, str):
            for k, known in enumerate(self._materials):
                if known.name == material:
                    return k
            names = ", ".join(repr(m.name) for m in self._materials if m.name) or "none"
            raise UnknownNameError(f"unknown material {material!r}; named materials of this "
                                   f"scene: {names}")
        if not isinstance(material, Material):
            raise TypeError(f"material must be a pycsph material (IdealGas, StiffenedGas) or the "
                            f"name of one already in the scene, got {material!r:.80}")
        for k, known in enumerate(self._materials):
            if known == material:
                return k
        if material.name and any(m.name == material.name for m in self._materials):
            raise ValueError(f"material name {material.name!r} is already used by a different "
                             "material of this scene")
        self._materials.append(material)
        return len(self._materials) - 1

    # ------------------------------------------------------------ particles
    @property
    def n(self):
        """Number of particles added so far."""
        return sum(g.n for g in self._groups)

    def add_block(self, material, lo, hi, rho, p=None, e=None, v=None, dx=None, mass=None,
                  shape=None, exact_mass=False):
        """Fill a box with particles on a cell-centred lattice.

        Parameters
        ----------
        material : Material or str
            The material, or the name of one already in the scene.
        lo, hi : sequence of float
            Corners of the box (m), ``dim`` values each.
        rho : float or callable
            Density (kg/m^3); a callable gets the positions (n, dim) and
            returns n values.
        p, e : float or callable
            Pressure (Pa) or specific internal energy (J/kg): exactly one.
        v : sequence of float or callable, optional
            Velocity (m/s), ``dim`` values or a callable returning (n, dim);
            default at rest.
        dx : float or sequence of float
            Equal spacing: the lattice spacing (m); particle masses are
            ``rho * prod(spacing)``, in r-z the ring masses
            ``2 pi r rho * prod(spacing)`` (METHOD 7.1).
        mass : float
            Equal mass: the particle mass (kg), spacing ``(mass/rho)^(1/dim)``;
            needs a constant rho. Give exactly one of dx and mass (in r-z,
            dx: ring masses are not equal).
        shape : callable, optional
            Mask ``shape(x) -> bool array (n,)`` keeping only the particles
            where it is true, e.g. a disc cut out of the box. Each particle
            keeps its lattice cell's mass, so the body's mass is that of the
            cells kept, which differs from rho times the shape's volume (by a
            few per cent at 10 particles per radius of a disc): the simulation
            warns when it does by more than 0.5 %, unless the clipped blocks
            of one lattice tile their box (``shape`` and ``~shape``: their sum
            is exact). The shape's volume in the box is estimated by sampling
            the cells its surface cuts (:mod:`pycsph.clipping`).
        exact_mass : bool
            With ``shape``, scale the block's particle masses so that its
            volume is the shape's (default False: the lattice cells' masses).

        Returns
        -------
        slice
            Global ids of the new particles.

        Notes
        -----
        The box is split into ``round(length / spacing)`` cells per axis, so
        the spacing is adjusted to fill the box exactly (see
        :func:`pycsph.lattice.cell_centres`); with ``mass=`` the particle
        mass is then ``rho * prod(spacing)``, which equals ``mass`` when the
        box length is a whole multiple of the spacing.
        """
        where = f"add_block #{len(self._groups)}"
        dim = self.dim
        lo_a = np.atleast_1d(_numbers(where, "lo", lo))
        hi_a = np.atleast_1d(_numbers(where, "hi", hi))
        for name, arr in (("lo", lo_a), ("hi", hi_a)):
            if arr.shape != (dim,):
                raise InputError(f"{where}: {name} must have {dim} values, got shape {arr.shape}")
        if (dx is None) == (mass is None):
            raise ValueError(f"{where}: give exactly one of dx= (equal spacing) and mass= (equal mass)")
        if self.geometry == "rz" and mass is not None:
            raise ValueError(f"{where}: mass= (equal mass) does not exist in r-z, where a ring's mass "
                             "grows with r; give dx=")
        if self.geometry == "rz" and not lo_a[0] >= 0.0:
            raise InputError(f"{where}: lo[0] = r = {float(lo_a[0])!r} must be >= 0 in r-z (the axis is r = 0)")
        if mass is not None:
            if callable(rho):
                raise ValueError(f"{where}: mass= needs a constant rho (a varying density with "
                                 "equal masses is not a regular lattice)")
            rho_c = _numbers(where, "rho", rho)
            if rho_c.shape != ():
                raise InputError(f"{where}: with mass=, rho must be a single number")
            m_c = _numbers(where, "mass", mass)
            if m_c.shape != ():
                raise InputError(f"{where}: mass must be a single number")
            dx = spacing_for_mass(float(m_c), float(rho_c), dim)
        else:
            dx = _numbers(where, "dx", dx)
        try:
            counts, spacing = lattice_cells(lo_a, hi_a, dx)
            keep = None
            if shape is not None:  # the mask of the whole lattice (1 byte a cell is kept)
                keep = np.asarray(shape(cell_centres(lo_a, hi_a, dx)[0]))
        except ValueError as err:
            raise InputError(f"{where}: {err}") from None
        factor = 1.0
        if shape is not None:
            n_cells = int(np.prod(counts))
            if keep.shape != (n_cells,):
                raise InputError(f"{where}: shape(x) must return a bool array of shape "
                                 f"({n_cells},), got shape {keep.shape}")
            keep = keep.astype(bool)
            if not keep.any():
                raise InputError(f"{where}: no particle of the lattice lies inside shape")
            factor = self._clipped_block(where, shape, lo_a, hi_a, spacing, keep, exact_mass)
        kind, value = _energy(where, p, e)
        mid = self.material_id(material)

        def fields(x):
            return (_scalar_field(where, "rho", rho, x), _scalar_field(where, kind, value, x),
                    np.zeros_like(x) if v is None else _vector_field(where, "v", v, x))

        block = BlockGroup(f"{where} ({self._materials[mid].label})", mid, lo_a, spacing,
                           tuple(int(c) for c in counts), keep, self.geometry == "rz", factor,
                           kind, fields, self.n)
        try:  # the callables' errors now, on a few particles (the block's own message if any)
            local = block.elementwise(min(block.n, _SAMPLE))
        except (InputError, TypeError, ValueError):
            block.arrays(0, block.n)
            raise
        self._groups.append(block if local else block.as_arrays())
        return slice(block.start, block.start + block.n)

    def _clipped_block(self, where, shape, lo, hi, spacing, keep, exact_mass):
        """The factor of a clipped block's masses (1, or with exact_mass the shape's
        volume over the cells'); the block is recorded for the check of particles()."""
        try:
            volume, error = clipping.clipped_volume(shape, lo, hi, spacing)
        except ValueError as err:
            raise InputError(f"{where}: {err}") from None
        lattice_volume = int(np.count_nonzero(keep)) * float(np.prod(spacing))
        if exact_mass:
            return volume / lattice_volume
        box = (tuple(lo), tuple(hi), tuple(spacing))
        self._clipped.append(dict(where=where, box=box, keep=keep.astype(bool), volume=volume,
                                  error=error, lattice_volume=lattice_volume))
        return 1.0

    def add_particles(self, material, x, m, rho, p=None, e=None, v=None, h=None):
        """Add particles given as arrays.

        Parameters
        ----------
        material : Material or str
            The material, or the name of one already in the scene.
        x : array_like, shape (n, dim)
            Positions (m); shape (n,) is accepted in 1D.
        m, rho : float or array_like (n,)
            Masses (kg) and densities (kg/m^3); in r-z the full ring masses
            2 pi r rho A (A the particle's area in the (r, z) plane).
        p, e : float or array_like (n,)
            Pressure (Pa) or specific internal energy (J/kg): exactly one.
        v : array_like, shape (n, dim) or (dim,), optional
            Velocities (m/s); default at rest.
        h : float or array_like (n,), optional
            Smoothing lengths (m); default ``k_h (m/rho)^(1/dim)``. Give h
            for every particle of the scene or for none.

        Returns
        -------
        slice
            Global ids of the new particles.
        """
        where = f"add_particles #{len(self._groups)}"
        dim = self.dim
        xa = _numbers(where, "x", x)
        if dim == 1 and xa.ndim == 1:
            xa = xa.reshape(-1, 1)
        if xa.ndim != 2 or xa.shape[1] != dim or xa.shape[0] == 0:
            raise InputError(f"{where}: field 'x' must have shape (n, {dim}) with n >= 1, "
                             f"got shape {xa.shape}")
        xa = xa.copy()
        m_a = _scalar_field(where, "m", m, xa)
        rho_a = _scalar_field(where, "rho", rho, xa)
        h_a = None if h is None else _scalar_field(where, "h", h, xa)
        return self._add(where, material, xa, m_a, rho_a, p, e, v, h_a)

    def _add(self, where, material, x, m, rho, p, e, v, h):
        kind, value = _energy(where, p, e)
        values = _scalar_field(where, kind, value, x)
        vel = np.zeros_like(x) if v is None else _vector_field(where, "v", v, x)
        mid = self.material_id(material)
        start = self.n
        label = f"{where} ({self._materials[mid].label})"
        self._groups.append(ArrayGroup(label, mid, x, vel, m, rho, kind, values, h, start))
        return slice(start, start + x.shape[0])

    def describe_particle(self, index):
        """Where global particle id ``index`` came from, e.g. "add_block #1 (air), its particle 5"."""
        for g in self._groups:
            if g.start <= index < g.start + g.n:
                return f"{g.label}, its particle {index - g.start}"
        return f"no particle {index} in this scene"

    # ------------------------------------------------------------ boundaries and gravity
    def set_boundary(self, axis, lo="free", hi="free", bounds=None):
        """Boundary conditions of one axis.

        Parameters
        ----------
        axis : int
            0 .. dim-1.
        lo, hi : {"free", "symmetry", "rigid", "periodic"}
            Kind at the lower and upper end (docs/boundaries.md). "symmetry" is
            a symmetry plane (mirror particles: free slip, and it carries
            tension, so a body sticks to it); "wall" is its old name, still
            accepted. "rigid" is a rigid free-slip wall that pushes but never
            pulls, so a body can rebound from it (in scenes with strength; in
            fluid scenes it is the symmetry plane). "periodic" must be set at
            both ends.
        bounds : (float, float)
            Position of the lower and upper end (m); needed by walls and
            periodic axes. Particles must lie strictly inside walls and in
            ``[lo, hi)`` on periodic axes.

        Notes
        -----
        In r-z, the lower end of axis 0 is always the axis r = 0 (lo "axis", or
        left at "free"); bounds, if given, start at 0.
        """
        if isinstance(axis, bool) or not isinstance(axis, (int, np.integer)) or not 0 <= axis < self.dim:
            raise ValueError(f"set_boundary: axis = {axis!r} must be an integer in [0, {self.dim})")
        on_axis = self.geometry == "rz" and axis == 0
        if on_axis:
            if lo not in ("free", "axis"):
                raise ValueError(f"set_boundary: in r-z the lower end of axis 0 is the axis r = 0 "
                                 f"(lo='axis'), not {lo!r}")
            lo = "free"  # checked as a free end, then made the axis below
        lo, hi = (_BOUNDARY_ALIASES.get(kind, kind) if isinstance(kind, str) else kind for kind in (lo, hi))
        for end, kind in (("lo", lo), ("hi", hi)):
            if kind not in _core.BOUNDARIES:
                raise ValueError(f"set_boundary: {end} = {kind!r} is not a boundary kind; choose "
                                 f"one of {', '.join(repr(k) for k in _core.BOUNDARIES)}")
        if (lo == "periodic") != (hi == "periodic"):
            raise ValueError(f"set_boundary: axis {axis} is periodic at one end only; set "
                             "lo='periodic' and hi='periodic'")
        if bounds is not None:
            b = _numbers("set_boundary", "bounds", bounds)
            if b.shape != (2,) or not np.all(np.isfinite(b)) or not b[0] < b[1]:
                raise ValueError(f"set_boundary: bounds = {bounds!r} must be two finite numbers "
                                 "(lo, hi) with lo < hi")
            bounds = (float(b[0]), float(b[1]))
        elif lo != "free" or hi != "free":
            raise ValueError(f"set_boundary: axis {axis} has a {lo if lo != 'free' else hi} "
                             "boundary, so bounds=(lo, hi) are needed")
        if on_axis:
            if bounds is not None and bounds[0] != 0.0:
                raise ValueError(f"set_boundary: in r-z axis 0 starts at the axis: bounds = {bounds!r} "
                                 "must start at 0")
            lo = "symmetry"
        self._bc[axis] = (lo, hi)
        self._bounds[axis] = bounds

    def boundary(self, axis):
        """``(lo, hi, bounds)`` of an axis, as given to :meth:`set_boundary`."""
        return self._bc[axis] + (self._bounds[axis],)

    @property
    def gravity(self):
        """Body acceleration (m/s^2), ``dim`` components; default zero."""
        return self._gravity

    @gravity.setter
    def gravity(self, g):
        arr = np.atleast_1d(_numbers("gravity", "gravity", g))
        if arr.shape != (self.dim,) or not np.all(np.isfinite(arr)):
            raise ValueError(f"gravity = {g!r} must be {self.dim} finite numbers")
        self._gravity = tuple(float(a) for a in arr)

    # ------------------------------------------------------------ hand-over to the library
    def settings(self):
        """Scheme, boundaries and gravity as library settings (for ``pycsph._core``)."""
        strength = any(getattr(m, "shear_modulus", 0.0) > 0.0 for m in self.materials)
        s = self.scheme.settings(has_strength=strength)
        s["bc_lo"] = tuple(bc[0] for bc in self._bc)
        s["bc_hi"] = tuple(bc[1] for bc in self._bc)
        s["box_lo"] = tuple(b[0] if b else 0.0 for b in self._bounds)
        s["box_hi"] = tuple(b[1] if b else 0.0 for b in self._bounds)
        s["gravity"] = self._gravity
        return s

    def particles(self, start=0, stop=None):
        """The particles of global ids start .. stop - 1 (default all) as arrays, in id order.

        Only the particles asked for are made (a split run makes each rank's share alone,
        docs/parallel.md); they are the same, value for value, as those rows of the whole
        scene's arrays.

        Returns
        -------
        dict
            ``x``, ``v`` (n, dim); ``m``, ``rho``, ``mat`` (n,); ``h`` (n,)
            or None; and either ``p`` or ``e`` (n,), with ``from_pressure``
            telling which. When some groups give p and others e, p is turned
            into e by the library's EOS, which checks p as it checks initial
            particles (InputError naming the first bad particle by its id).

        Warns
        -----
        UserWarning
            The first call after a block clipped by ``shape=`` whose mass is
            off by more than 0.5 % (see :meth:`add_block`).
        """
        if not self._groups:
            raise InputError("the scene has no particles: add_block or add_particles first")
        stop = self.n if stop is None else stop
        if not 0 <= start <= stop <= self.n:
            raise ValueError(f"particles({start}, {stop}): the scene has ids 0 .. {self.n - 1}")
        clipping.check_blocks(self._clipped)
        self._clipped = []  # warned once
        with_h = [g for g in self._groups if g.h is not None]
        if with_h and len(with_h) != len(self._groups):
            missing = next(g for g in self._groups if g.h is None)
            raise InputError(f"field 'h' is given for {with_h[0].label} but not for "
                             f"{missing.label}: give h for every particle or for none")
        kinds = {g.energy for g in self._groups}
        from_pressure = kinds == {"p"}
        parts, mats = [], []
        for g in self._groups:
            a, b = max(start - g.start, 0), min(stop - g.start, g.n)
            if a >= b and parts:
                continue
            a, b = (a, b) if a < b else (0, 0)  # an empty part keeps the arrays' shapes
            part = g.arrays(a, b)
            if g.energy == "p" and not from_pressure:
                part["value"] = self._energy_from_pressure(g, part, a)
            parts.append(part)
            mats.append(np.full(b - a, g.material, dtype=np.int32))
        cat = np.concatenate
        out = dict(
            x=cat([part["x"] for part in parts]),
            v=cat([part["v"] for part in parts]),
            m=cat([part["m"] for part in parts]),
            rho=cat([part["rho"] for part in parts]),
            mat=cat(mats),
            h=cat([part["h"] for part in parts]) if with_h else None,
            from_pressure=from_pressure,
        )
        out["p" if from_pressure else "e"] = cat([part["value"] for part in parts])
        return out

    def _energy_from_pressure(self, g, part, offset):
        """e of the particles part of a group given by p, its particles offset ..
        (csph_material_eval: the checks of csph_sim_init)."""
        params = self._materials[g.material].params()
        try:
            return _core.material_eval(params, "energy", part["rho"], part["value"])
        except InputError as err:
            raise InputError(f"particle {g.start + offset + err.index}: {err}") from None
