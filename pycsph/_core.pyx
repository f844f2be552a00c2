# cython: language_level=3, embedsignature=True, binding=True
"""Thin binding of libcsph: contexts, simulations, field views.

This module is the only place that talks to the C library. It converts
settings and material parameters between Python values and the C structs by
the library's own tables of them (``_params.pxi``), maps status codes to
exceptions carrying the library's message, releases the GIL around the calls
that run particle loops, and hands out numpy views onto library-owned field
storage. It contains no particle loops. The user-facing API is
``pycsph.Simulation`` (``pycsph/simulation.py``), built on top of it.
"""

cimport numpy as cnp
from libc.stdint cimport int64_t, uint64_t

from pycsph cimport _csph as c

import numpy as np

from pycsph.errors import InputError, PhysicsError, StateError, UnknownNameError
from pycsph._views import ReadOnlyField

cnp.import_array()

# ---------------------------------------------------------------- name tables
DT_LIMITS = {c.CSPH_DT_CFL: "cfl", c.CSPH_DT_ACCEL: "accel", c.CSPH_DT_GROWTH: "growth",
             c.CSPH_DT_END: "end", c.CSPH_DT_USER: "user", c.CSPH_DT_VISC: "visc"}
ACCESS = {c.CSPH_FIELD_INPUT: "input", c.CSPH_FIELD_STATE: "state",
          c.CSPH_FIELD_DERIVED: "derived", c.CSPH_FIELD_INTERNAL: "internal"}
#: Shape kind of a field (csph_field_shape), as field_info reports it.
SHAPES = {c.CSPH_SHAPE_SCALAR: "scalar", c.CSPH_SHAPE_VECTOR: "vector", c.CSPH_SHAPE_MATRIX: "matrix",
          c.CSPH_SHAPE_TENSOR: "tensor", c.CSPH_SHAPE_TENSOR_GRADIENT: "tensor_gradient"}
_DTYPES = {c.CSPH_TYPE_REAL: np.float64, c.CSPH_TYPE_INT32: np.int32, c.CSPH_TYPE_INT64: np.int64}
_TYPENUMS = {c.CSPH_TYPE_REAL: cnp.NPY_FLOAT64, c.CSPH_TYPE_INT32: cnp.NPY_INT32,
             c.CSPH_TYPE_INT64: cnp.NPY_INT64}

_ERRORS = {
    c.CSPH_ERR_ARG: ValueError,
    c.CSPH_ERR_NOMEM: MemoryError,
    c.CSPH_ERR_STATE: StateError,
    c.CSPH_ERR_INPUT: InputError,
    c.CSPH_ERR_PHYSICS: PhysicsError,
    c.CSPH_ERR_NOTFOUND: UnknownNameError,
    c.CSPH_ERR_UNSUPPORTED: NotImplementedError,
}


def build_info():
    """Build description of the linked library (version, OpenMP, MPI, precision, flags).

    Returns
    -------
    str
        Space-separated ``key=value`` pairs, e.g. ``"version=0.1.0 openmp=1 ..."``.
    """
    return (<bytes>c.csph_build_info()).decode()


def term_names(int terms):
    """Space-separated names of the pair-loop terms of a mask ("" for none)."""
    cdef char buf[256]
    if c.csph_terms_name(terms, buf, sizeof(buf)) != c.CSPH_OK:
        raise ValueError(f"term mask {terms} is out of range")
    return (<bytes>buf).decode()


#: The library's value of the axisymmetric (r, z) geometry (the others are their dimension).
GEOMETRY_RZ = c.CSPH_GEOM_RZ


def pair_variants(int geometry):
    """Number of compiled pair-loop variants of this build for a geometry (1, 2, 3, 4 for r-z;
    0 for one without loops)."""
    cdef int count = 0
    c.csph_pair_variants(geometry, &count)
    return count


def isa_clones():
    """Names of the instruction-set clones of this build that this CPU runs, narrowest first
    (e.g. ``["generic", "v3", "v4"]``): the values Context.isa and CSPH_ISA accept here."""
    cdef char buf[256]
    c.csph_isa_clones(buf, sizeof(buf))
    return (<bytes>buf).decode().split()


def status_name(int status):
    """Text of a library status code (``0`` is ``"ok"``)."""
    return (<bytes>c.csph_status_name(status)).decode()


cdef int _raise(int rc, message) except -1:
    """Raise the exception class of status rc with the given message."""
    if not message:
        message = status_name(rc)
    raise _ERRORS.get(rc, RuntimeError)(message)


cdef inline int _check(Context ctx, int rc) except -1:
    """Turn a failed status into an exception carrying the context's message."""
    if rc == c.CSPH_OK:
        return 0
    return _raise(rc, (<bytes>c.csph_ctx_last_error(ctx.ptr)).decode(errors="replace"))


# ---------------------------------------------------------------- settings and parameters by name
include "_params.pxi"


# ---------------------------------------------------------------- context
cdef class Context:
    """Error state and thread count shared by the simulations created with it.

    Use one context per thread of Python code: the message of the last failure
    is stored in the context. ``comm``: the Fortran handle of an MPI
    communicator (mpi4py's ``comm.py2f()``) whose ranks share the simulations
    of the context (docs/parallel.md); None: one rank.
    """
    cdef c.csph_ctx *ptr

    def __cinit__(self, comm=None):
        if comm is None:
            if c.csph_ctx_create(&self.ptr) != c.CSPH_OK:
                raise MemoryError("cannot create a libcsph context")
            return
        rc = c.csph_ctx_create_mpi(&self.ptr, <int>comm)
        if rc == c.CSPH_ERR_UNSUPPORTED:
            raise NotImplementedError("this build of libcsph has no MPI: rebuild with MPI (docs/install.md)")
        if rc == c.CSPH_ERR_STATE:
            raise RuntimeError("MPI is not initialised (import mpi4py.MPI first)")
        if rc != c.CSPH_OK:
            raise ValueError(f"comm = {comm!r} is not a valid MPI communicator handle")

    def __dealloc__(self):
        c.csph_ctx_destroy(&self.ptr)

    @property
    def threads(self):
        """OpenMP threads the loops use; set 0 for the runtime default."""
        cdef int n = 0
        _check(self, c.csph_ctx_get_threads(self.ptr, &n))
        return n

    @threads.setter
    def threads(self, int n):
        _check(self, c.csph_ctx_set_threads(self.ptr, n))

    @property
    def ranks(self):
        """(rank, size) of the context's communicator; (0, 1) without one."""
        cdef int rank = 0, size = 1
        _check(self, c.csph_ctx_ranks(self.ptr, &rank, &size))
        return rank, size

    @property
    def isa(self):
        """Instruction-set clone the pair loops run ("generic", "v3", "v4", or "native"); set a
        clone's name, or "auto" for the CSPH_ISA environment variable if set, else the widest
        clone this CPU runs. NotImplementedError for a clone this build or CPU lacks."""
        cdef const char *name = NULL
        _check(self, c.csph_ctx_get_isa(self.ptr, &name))
        return (<bytes>name).decode()

    @isa.setter
    def isa(self, name):
        _check(self, c.csph_ctx_set_isa(self.ptr, str(name).encode()))

    @property
    def last_error(self):
        """Message of the last failed call on this context ("" if none)."""
        return (<bytes>c.csph_ctx_last_error(self.ptr)).decode(errors="replace")


# ---------------------------------------------------------------- simulation
cdef class Simulation:
    """One libcsph simulation: settings, materials, particles, time stepping.

    Parameters
    ----------
    context : Context
        Error state and threads; kept alive by the simulation.
    dim : int
        The geometry: its dimension 1, 2 or 3, or 4 (``GEOMETRY_RZ``) for the
        axisymmetric (r, z) one, whose ``dim`` attribute is then 2.
    settings : dict, optional
        Overrides of the library defaults, keys of ``SETTINGS``: a choice by the name
        of its value (``SETTINGS[key]["choices"]``), a real by a number, a per-axis
        setting (``ncomp`` 3: ``bc_lo``, ``bc_hi``, ``box_lo``, ``box_hi``,
        ``gravity``) by a sequence of up to 3 of those. The library checks them.

    Notes
    -----
    Field arrays returned by :meth:`field` are views onto library memory that
    stay valid only while the generation counter is unchanged: particles are
    reordered (and storage may move) at neighbour-list rebuilds during
    :meth:`advance`, and by :meth:`resize` and :meth:`init`. Fetch a new view
    after each of those calls.
    """
    cdef c.csph_sim *ptr
    cdef readonly Context context
    cdef readonly int dim
    cdef const char *busy  # the call running without the GIL, or NULL

    cdef int _enter(self, const char *what) except -1:
        """Mark the simulation busy with what for a call that releases the GIL; StateError if
        another thread's call is under way (the library is not reentrant on one simulation)."""
        if self.busy != NULL:
            raise StateError(f"libcsph simulation: {what.decode()} called while "
                             f"{self.busy.decode()} runs in another thread")
        self.busy = what
        return 0

    def __cinit__(self, Context context not None, int dim, dict settings=None):
        cdef c.csph_config cfg
        self.context = context
        if c.csph_config_default(&cfg, dim) != c.CSPH_OK:
            raise ValueError(f"dim = {dim}: the dimension must be 1, 2 or 3 (4: axisymmetric r-z)")
        self.dim = 2 if dim == c.CSPH_GEOM_RZ else dim
        _apply(context, &cfg, False, settings or {})
        _check(context, c.csph_sim_create(context.ptr, &cfg, &self.ptr))

    def __dealloc__(self):
        c.csph_sim_destroy(&self.ptr)

    def config(self):
        """Settings in use, as a dict of the keys accepted by the constructor and dim."""
        cdef c.csph_config cfg
        _check(self.context, c.csph_sim_get_config(self.ptr, &cfg))
        return dict(dim=cfg.geometry, **_values(self.context, &cfg, False, self.dim))

    # ------------------------------------------------------------ materials
    def add_material(self, dict params):
        """Register a material (before :meth:`init`); returns its id 0, 1, ...

        ``params`` has any of ``MATERIAL_PARAMS``, the ``eos`` by a name of
        ``EOS_KINDS``; missing keys take the library defaults (ideal
        gas, gamma 1.4, p_min 0, cs_floor 0 = automatic, no strength).
        Solids (shear_modulus > 0) must be added before :meth:`resize`.
        """
        cdef c.csph_material mat
        cdef int mid = -1
        _material(self.context, params, &mat)
        _check(self.context, c.csph_sim_add_material(self.ptr, &mat, &mid))
        return mid

    @property
    def material_count(self):
        """Number of registered materials."""
        cdef int count = 0
        _check(self.context, c.csph_sim_material_count(self.ptr, &count))
        return count

    def material(self, int mid):
        """Parameters of material mid as a dict (cs_floor as resolved by init)."""
        cdef c.csph_material mat
        _check(self.context, c.csph_sim_get_material(self.ptr, mid, &mat))
        return _values(self.context, &mat, True, 1)

    # ------------------------------------------------------------ particles and fields
    def resize(self, int64_t n):
        """Set the number of particles (before :meth:`init`); fields are zeroed."""
        _check(self.context, c.csph_sim_resize(self.ptr, n))

    def memory_estimate(self, int64_t n):
        """Bytes that n particles will take once initialised (fields, neighbour lists of a uniform
        lattice, cells, scratch), before anything is allocated: ``csph_sim_memory_estimate``.
        Add the materials first."""
        cdef int64_t nbytes = 0
        _check(self.context, c.csph_sim_memory_estimate(self.ptr, n, &nbytes))
        return nbytes

    @property
    def n(self):
        """Number of real particles."""
        cdef int64_t n = 0
        _check(self.context, c.csph_sim_count(self.ptr, &n))
        return n

    @property
    def generation(self):
        """Counter that changes whenever field storage or particle order may have changed."""
        cdef uint64_t gen = 0
        _check(self.context, c.csph_sim_generation(self.ptr, &gen))
        return gen

    def pair_loop(self):
        """The pair loop this simulation runs: dict with terms (the names of its term mask, e.g.
        "muscl vanleer tkc") and compiled (False: no compiled variant in this build, the slower
        generic loop runs). Valid after :meth:`resize`."""
        cdef int terms = 0, compiled = 0
        _check(self.context, c.csph_sim_pair_loop(self.ptr, &terms, &compiled))
        return dict(terms=term_names(terms), compiled=bool(compiled))

    cdef int _lookup(self, name) except -1:
        cdef int fid = -1
        cdef int rc
        if not isinstance(name, str):
            raise TypeError(f"field name must be a str, got {type(name).__name__}")
        rc = c.csph_field_lookup(self.ptr, name.encode(), &fid)
        if rc == c.CSPH_ERR_NOTFOUND:
            raise UnknownNameError(f"unknown field {name!r}; fields of this simulation: "
                                   f"{', '.join(self.field_names())}")
        _check(self.context, rc)
        return fid

    def field_names(self, bint allocated_only=True):
        """Names of the fields, in registry order.

        Parameters
        ----------
        allocated_only : bool
            Only the fields this simulation's scheme uses (default), or all.
        """
        cdef c.csph_field_info info
        names = []
        for f in range(c.csph_field_count()):
            _check(self.context, c.csph_sim_field_info(self.ptr, f, &info))
            if info.allocated or not allocated_only:
                names.append((<bytes>info.name).decode())
        return names

    def field_info(self, name):
        """Description of a field: dict with name, units, doc, ncomp, shape
        ('scalar', 'vector', 'matrix', 'tensor' (symmetric 3x3, 6 components) or
        'tensor_gradient' (6 x dim)), dtype, access ('input', 'state', 'derived', 'internal'),
        allocated and writable (bool: whether :meth:`field` gives a writable view now)."""
        cdef c.csph_field_info info
        cdef int fid = self._lookup(name)
        _check(self.context, c.csph_sim_field_info(self.ptr, fid, &info))
        fname = (<bytes>info.name).decode()
        return dict(name=fname, units=(<bytes>info.units).decode(), doc=(<bytes>info.doc).decode(),
                    ncomp=info.ncomp, shape=SHAPES[info.shape], dtype=np.dtype(_DTYPES[info.type]),
                    access=ACCESS[info.access], allocated=bool(info.allocated),
                    writable=bool(info.writable))

    def field(self, name):
        """A numpy view onto the current storage of a field.

        Returns
        -------
        numpy.ndarray
            Shape ``(n,)`` for scalar fields, ``(ncomp, n)`` for vector,
            matrix and tensor fields (components in the library's order,
            matrices row-major); dtype float64, int32
            or int64. The view keeps this simulation alive. It is writable
            when ``field_info(name)["writable"]``: before :meth:`init` the
            input and state fields, after it x, v, m, e, mat, S and (h_mode
            constant) h, which the next :meth:`advance` checks and takes
            (the library's ``csph_field_info.writable``). Valid until
            :attr:`generation` changes: fetch a fresh view after
            ``advance``, ``init``, ``resize``.
        """
        cdef c.csph_field_info info
        cdef void *data = NULL
        cdef int64_t stride = 0
        cdef int64_t n = 0
        cdef cnp.npy_intp dims[2]
        cdef int fid = self._lookup(name)
        if self.busy != NULL:
            raise StateError(f"libcsph simulation: field {name!r} requested while {self.busy.decode()} "
                             "runs in another thread (its storage may move)")
        _check(self.context, c.csph_sim_field_info(self.ptr, fid, &info))
        _check(self.context, c.csph_sim_field(self.ptr, fid, &data, &stride))
        _check(self.context, c.csph_sim_count(self.ptr, &n))
        dims[0] = info.ncomp
        dims[1] = stride
        whole = cnp.PyArray_SimpleNewFromData(2, dims, _TYPENUMS[info.type], data)
        cnp.set_array_base(whole, self)
        if info.shape == c.CSPH_SHAPE_SCALAR:
            view = whole[0, :n]
        else:
            view = whole[:, :n]
        if not info.writable:  # a write names the field (numpy would say only "read-only")
            view = view.view(ReadOnlyField)
            view.field_name = name
            view.flags.writeable = False
        return view

    # ------------------------------------------------------------ running
    def init(self, bint from_pressure):
        """Validate the particle data and prepare the run (t = 0, step = 0).

        Parameters
        ----------
        from_pressure : bool
            True if field ``p`` carries the thermodynamic state (``e`` is
            derived from the EOS), False if field ``e`` does.

        Raises
        ------
        InputError
            Bad particle data; the message names the particle and the field.
        """
        cdef int rc
        cdef int mode = c.CSPH_INIT_FROM_PRESSURE if from_pressure else c.CSPH_INIT_FROM_ENERGY
        self._enter(b"init")
        with nogil:
            rc = c.csph_sim_init(self.ptr, mode)
        self.busy = NULL
        _check(self.context, rc)

    def advance(self, double t_end, int64_t max_steps=0, double dt_max=0.0):
        """Advance to t_end or by max_steps steps (<= 0: no limit), whichever
        comes first; dt_max > 0 caps the step. The GIL is released.

        Raises
        ------
        PhysicsError
            A run-time guard tripped; the state is left at the last good step.
        """
        cdef int rc
        self._enter(b"advance")
        with nogil:
            rc = c.csph_sim_advance(self.ptr, t_end, max_steps, dt_max)
        self.busy = NULL
        _check(self.context, rc)

    def set_velocity(self, int material, v):
        """The velocity (dim numbers) of every particle of prescribed material id ``material``
        from now on (csph_sim_set_velocity)."""
        cdef double vel[3]
        values = [float(x) for x in v]
        if len(values) != self.dim:
            raise ValueError(f"set_velocity: {len(values)} components for a {self.dim}D simulation")
        for k in range(self.dim):
            vel[k] = values[k]
        _check(self.context, c.csph_sim_set_velocity(self.ptr, material, vel))

    def stats(self):
        """Diagnostics: dict with t, step, dt, dt_limit (name), dt_particle
        (global id or -1), rebuilds, pairs, ghosts, mass, momentum (tuple of
        dim floats), energy (sum m E), kinetic, potential (sum -m g.x), work (of the
        prescribed particles on the others since the start); the sums leave the
        prescribed particles out."""
        cdef c.csph_stats s
        cdef int rc
        self._enter(b"stats")
        with nogil:
            rc = c.csph_sim_stats(self.ptr, &s)
        self.busy = NULL
        _check(self.context, rc)
        return dict(t=s.t, step=s.step, dt=s.dt, dt_limit=DT_LIMITS.get(s.dt_limit, "unknown"),
                    dt_particle=s.dt_particle, rebuilds=s.rebuilds, pairs=s.pairs, ghosts=s.ghosts,
                    mass=s.mass, momentum=tuple(s.momentum[k] for k in range(self.dim)),
                    energy=s.energy, kinetic=s.kinetic, potential=s.potential, work=s.work)

    def comm_stats(self):
        """This rank's communication in a split run (csph_sim_comm_stats; not collective): dict
        seconds (wall time in the exchanges and reductions of the context so far), bytes_sent
        (to the other ranks so far) and imports (other ranks' particles in the halo of the last
        neighbour build), zeros without a communicator; and pairs (the entries of this rank's
        neighbour lists, its particles' pairs, from the last build)."""
        cdef c.csph_comm_stats s
        _check(self.context, c.csph_sim_comm_stats(self.ptr, &s))
        return dict(seconds=s.seconds, bytes_sent=s.bytes_sent, imports=s.imports, pairs=s.pairs)

    def clock(self):
        """The integrator's private state for a checkpoint: dict t, step, dt_prev, rebuilds,
        and the last step as :meth:`stats` reports it, dt_last, dt_limit (a csph_dt_limit
        value), dt_particle, work (of the prescribed particles)."""
        cdef c.csph_clock clk
        _check(self.context, c.csph_sim_get_clock(self.ptr, &clk))
        return dict(t=clk.t, step=clk.step, dt_prev=clk.dt_prev, rebuilds=clk.rebuilds,
                    dt_last=clk.dt_last, dt_limit=clk.dt_limit, dt_particle=clk.dt_particle,
                    work=clk.work)

    def resume(self, dict clock):
        """Continue from a checkpoint: every state/input field and ``x_ref``,
        ``h_ref`` must have been written in the stored particle order; clock is
        a dict as returned by :meth:`clock` (checkpoints older than dt_last, dt_limit and
        dt_particle resume with 0, CFL and -1 there, older than work with 0). Validates like
        :meth:`init`."""
        cdef c.csph_clock clk
        cdef int rc
        clk.t = float(clock["t"])
        clk.step = int(clock["step"])
        clk.dt_prev = float(clock["dt_prev"])
        clk.rebuilds = int(clock["rebuilds"])
        clk.dt_last = float(clock.get("dt_last", 0.0))
        clk.dt_limit = int(clock.get("dt_limit", c.CSPH_DT_CFL))
        clk.dt_particle = int(clock.get("dt_particle", -1))
        clk.work = float(clock.get("work", 0.0))
        self._enter(b"resume")
        with nogil:
            rc = c.csph_sim_resume(self.ptr, &clk)
        self.busy = NULL
        _check(self.context, rc)
