# cython: language_level=3, embedsignature=True, binding=True
"""Thin binding of libcsph: contexts, simulations, field views.

This module is the only place that talks to the C library. It converts
settings between Python values and the C structs, maps status codes to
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

cnp.import_array()

# ---------------------------------------------------------------- name tables
#: Names accepted for each enumerated setting, mapped to the library's values.
KERNELS = {"cubic": c.CSPH_KERNEL_CUBIC, "wendland": c.CSPH_KERNEL_WENDLAND_C2}
INTEGRATORS = {"euler": c.CSPH_INT_EULER, "rk2": c.CSPH_INT_RK2}
RECONSTRUCTIONS = {"none": c.CSPH_RECON_NONE, "muscl": c.CSPH_RECON_MUSCL}
LIMITERS = {"minmod": c.CSPH_LIM_MINMOD, "vanleer": c.CSPH_LIM_VANLEER,
            "vanleer-shock": c.CSPH_LIM_VANLEER_SHOCK}
CORRECTIONS = {"none": c.CSPH_CORR_NONE, "tkc": c.CSPH_CORR_TKC}
H_MODES = {"evolve": c.CSPH_H_EVOLVE, "constant": c.CSPH_H_CONSTANT}
INTERFACES = {"open": c.CSPH_INTERFACE_OPEN, "bonded": c.CSPH_INTERFACE_BONDED}
BOUNDARIES = {"free": c.CSPH_BC_FREE, "wall": c.CSPH_BC_WALL, "periodic": c.CSPH_BC_PERIODIC}
EOS_KINDS = {"ideal": c.CSPH_EOS_IDEAL, "stiffened": c.CSPH_EOS_STIFFENED,
             "mie_gruneisen": c.CSPH_EOS_MIE_GRUNEISEN, "linear": c.CSPH_EOS_LINEAR}
#: Real-valued material parameters, as named in csph_material.
MATERIAL_PARAMS = ("gamma", "p_inf", "rho0", "c0", "s", "gamma0", "p_min", "cs_floor",
                   "shear_modulus", "yield_stress", "hardening")
DT_LIMITS = {c.CSPH_DT_CFL: "cfl", c.CSPH_DT_ACCEL: "accel", c.CSPH_DT_GROWTH: "growth",
             c.CSPH_DT_END: "end", c.CSPH_DT_USER: "user"}
ACCESS = {c.CSPH_FIELD_INPUT: "input", c.CSPH_FIELD_STATE: "state",
          c.CSPH_FIELD_DERIVED: "derived", c.CSPH_FIELD_INTERNAL: "internal"}
#: Shape kind of a field (csph_field_shape), as field_info reports it.
SHAPES = {c.CSPH_SHAPE_SCALAR: "scalar", c.CSPH_SHAPE_VECTOR: "vector", c.CSPH_SHAPE_MATRIX: "matrix",
          c.CSPH_SHAPE_TENSOR: "tensor", c.CSPH_SHAPE_TENSOR_GRADIENT: "tensor_gradient"}
_DTYPES = {c.CSPH_TYPE_REAL: np.float64, c.CSPH_TYPE_INT32: np.int32, c.CSPH_TYPE_INT64: np.int64}
_TYPENUMS = {c.CSPH_TYPE_REAL: cnp.NPY_FLOAT64, c.CSPH_TYPE_INT32: cnp.NPY_INT32,
             c.CSPH_TYPE_INT64: cnp.NPY_INT64}

_ENUM_SETTINGS = {"kernel": KERNELS, "integrator": INTEGRATORS, "reconstruction": RECONSTRUCTIONS,
                  "limiter": LIMITERS, "correction": CORRECTIONS, "h_mode": H_MODES,
                  "interfaces": INTERFACES}
_REAL_SETTINGS = ("k_h", "cfl", "dt_growth", "dt_min", "skin", "artificial_stress", "conduction")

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


# ---------------------------------------------------------------- materials
cdef int _material(dict params, c.csph_material *mat) except -1:
    """Fill mat from a dict with key eos and any of MATERIAL_PARAMS; the others keep
    the library defaults (csph_material_default)."""
    c.csph_material_default(mat)
    unknown = set(params) - set(MATERIAL_PARAMS) - {"eos"}
    if unknown:
        raise ValueError(f"unknown material parameter(s) {', '.join(sorted(unknown))}; "
                         f"known: eos, {', '.join(MATERIAL_PARAMS)}")
    eos = params.get("eos", "ideal")
    if eos not in EOS_KINDS:
        raise ValueError(f"eos {eos!r} is unknown; choose one of {', '.join(EOS_KINDS)}")
    mat.eos = EOS_KINDS[eos]
    values = _material_dict(mat)
    values.update(params)
    mat.gamma = float(values["gamma"])
    mat.p_inf = float(values["p_inf"])
    mat.rho0 = float(values["rho0"])
    mat.c0 = float(values["c0"])
    mat.s = float(values["s"])
    mat.gamma0 = float(values["gamma0"])
    mat.p_min = float(values["p_min"])
    mat.cs_floor = float(values["cs_floor"])
    mat.shear_modulus = float(values["shear_modulus"])
    mat.yield_stress = float(values["yield_stress"])
    mat.hardening = float(values["hardening"])
    return 0


cdef dict _material_dict(const c.csph_material *mat):
    eos = {v: k for k, v in EOS_KINDS.items()}[mat.eos]
    return dict(eos=eos, gamma=mat.gamma, p_inf=mat.p_inf, rho0=mat.rho0, c0=mat.c0, s=mat.s,
                gamma0=mat.gamma0, p_min=mat.p_min, cs_floor=mat.cs_floor,
                shear_modulus=mat.shear_modulus, yield_stress=mat.yield_stress,
                hardening=mat.hardening)


def material_pressure(dict params, double rho, double e):
    """Pressure of a material (dict as for ``Simulation.add_material``) at density rho
    and specific internal energy e, clamped to the material's floor p_min."""
    cdef c.csph_material mat
    cdef double out = 0.0
    _material(params, &mat)
    if c.csph_material_pressure(&mat, rho, e, &out) != c.CSPH_OK:
        raise ValueError(f"material_pressure: invalid material {params} or rho = {rho} (must be > 0)")
    return out


def material_energy(dict params, double rho, double p):
    """Specific internal energy of a material at density rho and pressure p."""
    cdef c.csph_material mat
    cdef double out = 0.0
    _material(params, &mat)
    if c.csph_material_energy(&mat, rho, p, &out) != c.CSPH_OK:
        raise ValueError(f"material_energy: invalid material {params} or rho = {rho} (must be > 0)")
    return out


def material_sound_speed(dict params, double rho, double e):
    """Bulk sound speed of a material at density rho and specific internal energy e
    (the cs_floor of the material applies)."""
    cdef c.csph_material mat
    cdef double out = 0.0
    _material(params, &mat)
    if c.csph_material_sound_speed(&mat, rho, e, &out) != c.CSPH_OK:
        raise ValueError(f"material_sound_speed: invalid material {params} or rho = {rho} (must be > 0)")
    return out


# ---------------------------------------------------------------- context
cdef class Context:
    """Error state and thread count shared by the simulations created with it.

    Use one context per thread of Python code: the message of the last failure
    is stored in the context.
    """
    cdef c.csph_ctx *ptr

    def __cinit__(self):
        if c.csph_ctx_create(&self.ptr) != c.CSPH_OK:
            raise MemoryError("cannot create a libcsph context")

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
    def last_error(self):
        """Message of the last failed call on this context ("" if none)."""
        return (<bytes>c.csph_ctx_last_error(self.ptr)).decode(errors="replace")


# ---------------------------------------------------------------- simulation
cdef int _set_config(c.csph_config *cfg, str key, object value) except -1:
    """Assign one scalar member of a csph_config by name."""
    if key == "kernel":
        cfg.kernel = value
    elif key == "integrator":
        cfg.integrator = value
    elif key == "reconstruction":
        cfg.reconstruction = value
    elif key == "limiter":
        cfg.limiter = value
    elif key == "correction":
        cfg.correction = value
    elif key == "h_mode":
        cfg.h_mode = value
    elif key == "interfaces":
        cfg.interfaces = value
    elif key == "k_h":
        cfg.k_h = value
    elif key == "cfl":
        cfg.cfl = value
    elif key == "dt_growth":
        cfg.dt_growth = value
    elif key == "dt_min":
        cfg.dt_min = value
    elif key == "skin":
        cfg.skin = value
    elif key == "artificial_stress":
        cfg.artificial_stress = value
    elif key == "conduction":
        cfg.conduction = value
    else:
        raise ValueError(f"unknown setting {key!r}")
    return 0


cdef class Simulation:
    """One libcsph simulation: settings, materials, particles, time stepping.

    Parameters
    ----------
    context : Context
        Error state and threads; kept alive by the simulation.
    dim : int
        Dimension, 1, 2 or 3.
    settings : dict, optional
        Overrides of the library defaults: ``kernel``, ``integrator``,
        ``reconstruction``, ``limiter``, ``correction``, ``h_mode``, ``interfaces`` (names from
        the tables ``KERNELS``, ...), ``k_h``, ``cfl``, ``dt_growth``,
        ``dt_min``, ``skin``, ``artificial_stress``, ``conduction`` (floats), ``bc_lo``, ``bc_hi`` (sequences of
        boundary names per axis), ``box_lo``, ``box_hi``, ``gravity``
        (sequences of floats per axis).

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

    def __cinit__(self, Context context not None, int dim, dict settings=None):
        cdef c.csph_config cfg
        self.context = context
        if c.csph_config_default(&cfg, dim) != c.CSPH_OK:
            raise ValueError(f"dim = {dim}: the dimension must be 1, 2 or 3")
        self.dim = dim
        for key, value in (settings or {}).items():
            if key in _ENUM_SETTINGS:
                table = _ENUM_SETTINGS[key]
                if value not in table:
                    raise ValueError(f"{key} = {value!r} is unknown; choose one of {', '.join(table)}")
                _set_config(&cfg, key, table[value])
            elif key in _REAL_SETTINGS:
                _set_config(&cfg, key, float(value))
            elif key in ("bc_lo", "bc_hi"):
                kinds = list(value)
                if len(kinds) > 3:
                    raise ValueError(f"{key}: at most 3 axes, got {len(kinds)}")
                for k, kind in enumerate(kinds):
                    if kind not in BOUNDARIES:
                        raise ValueError(f"{key}[{k}] = {kind!r} is not a boundary kind; "
                                         f"choose one of {', '.join(BOUNDARIES)}")
                    if key == "bc_lo":
                        cfg.bc_lo[k] = BOUNDARIES[kind]
                    else:
                        cfg.bc_hi[k] = BOUNDARIES[kind]
            elif key in ("box_lo", "box_hi", "gravity"):
                vals = [float(x) for x in value]
                if len(vals) > 3:
                    raise ValueError(f"{key}: at most 3 components, got {len(vals)}")
                for k, x in enumerate(vals):
                    if key == "box_lo":
                        cfg.box_lo[k] = x
                    elif key == "box_hi":
                        cfg.box_hi[k] = x
                    else:
                        cfg.gravity[k] = x
            else:
                raise ValueError(f"unknown setting {key!r}")
        _check(context, c.csph_sim_create(context.ptr, &cfg, &self.ptr))

    def __dealloc__(self):
        c.csph_sim_destroy(&self.ptr)

    def config(self):
        """Settings in use, as a dict of the keys accepted by the constructor."""
        cdef c.csph_config cfg
        _check(self.context, c.csph_sim_get_config(self.ptr, &cfg))
        names = {key: {v: k for k, v in table.items()} for key, table in _ENUM_SETTINGS.items()}
        bnames = {v: k for k, v in BOUNDARIES.items()}
        d = self.dim
        return dict(
            dim=cfg.geometry,
            kernel=names["kernel"][cfg.kernel], integrator=names["integrator"][cfg.integrator],
            reconstruction=names["reconstruction"][cfg.reconstruction],
            limiter=names["limiter"][cfg.limiter], correction=names["correction"][cfg.correction],
            h_mode=names["h_mode"][cfg.h_mode], interfaces=names["interfaces"][cfg.interfaces],
            k_h=cfg.k_h, cfl=cfg.cfl,
            dt_growth=cfg.dt_growth, dt_min=cfg.dt_min, skin=cfg.skin,
            artificial_stress=cfg.artificial_stress, conduction=cfg.conduction,
            bc_lo=tuple(bnames[cfg.bc_lo[k]] for k in range(d)),
            bc_hi=tuple(bnames[cfg.bc_hi[k]] for k in range(d)),
            box_lo=tuple(cfg.box_lo[k] for k in range(d)),
            box_hi=tuple(cfg.box_hi[k] for k in range(d)),
            gravity=tuple(cfg.gravity[k] for k in range(d)))

    # ------------------------------------------------------------ materials
    def add_material(self, dict params):
        """Register a material (before :meth:`init`); returns its id 0, 1, ...

        ``params`` has the key ``eos`` (a name of ``EOS_KINDS``) and any of
        ``MATERIAL_PARAMS``; missing keys take the library defaults (ideal
        gas, gamma 1.4, p_min 0, cs_floor 0 = automatic, no strength).
        Solids (shear_modulus > 0) must be added before :meth:`resize`.
        """
        cdef c.csph_material mat
        cdef int mid = -1
        _material(params, &mat)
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
        return _material_dict(&mat)

    # ------------------------------------------------------------ particles and fields
    def resize(self, int64_t n):
        """Set the number of particles (before :meth:`init`); fields are zeroed."""
        _check(self.context, c.csph_sim_resize(self.ptr, n))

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
        'tensor_gradient' (6 x dim)), dtype, access ('input', 'state', 'derived', 'internal')
        and allocated (bool)."""
        cdef c.csph_field_info info
        cdef int fid = self._lookup(name)
        _check(self.context, c.csph_sim_field_info(self.ptr, fid, &info))
        fname = (<bytes>info.name).decode()
        return dict(name=fname, units=(<bytes>info.units).decode(), doc=(<bytes>info.doc).decode(),
                    ncomp=info.ncomp, shape=SHAPES[info.shape], dtype=np.dtype(_DTYPES[info.type]),
                    access=ACCESS[info.access], allocated=bool(info.allocated))

    def field(self, name):
        """A numpy view onto the current storage of a field.

        Returns
        -------
        numpy.ndarray
            Shape ``(n,)`` for scalar fields, ``(ncomp, n)`` for vector,
            matrix and tensor fields (components in the library's order,
            matrices row-major); dtype float64, int32
            or int64. The view keeps this simulation alive. Derived and
            internal fields are read-only. Valid until :attr:`generation`
            changes: fetch a fresh view after ``advance``, ``init``, ``resize``.
        """
        cdef c.csph_field_info info
        cdef void *data = NULL
        cdef int64_t stride = 0
        cdef int64_t n = 0
        cdef cnp.npy_intp dims[2]
        cdef int fid = self._lookup(name)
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
        if info.access in (c.CSPH_FIELD_DERIVED, c.CSPH_FIELD_INTERNAL):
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
        with nogil:
            rc = c.csph_sim_init(self.ptr, mode)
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
        with nogil:
            rc = c.csph_sim_advance(self.ptr, t_end, max_steps, dt_max)
        _check(self.context, rc)

    def stats(self):
        """Diagnostics: dict with t, step, dt, dt_limit (name), dt_particle
        (global id or -1), rebuilds, pairs, ghosts, mass, momentum (tuple of
        dim floats), energy (sum m E), kinetic, potential (sum -m g.x)."""
        cdef c.csph_stats s
        cdef int rc
        with nogil:
            rc = c.csph_sim_stats(self.ptr, &s)
        _check(self.context, rc)
        return dict(t=s.t, step=s.step, dt=s.dt, dt_limit=DT_LIMITS.get(s.dt_limit, "unknown"),
                    dt_particle=s.dt_particle, rebuilds=s.rebuilds, pairs=s.pairs, ghosts=s.ghosts,
                    mass=s.mass, momentum=tuple(s.momentum[k] for k in range(self.dim)),
                    energy=s.energy, kinetic=s.kinetic, potential=s.potential)

    def clock(self):
        """The integrator's private state for a checkpoint: dict t, step, dt_prev, rebuilds,
        and the last step as :meth:`stats` reports it, dt_last, dt_limit (a csph_dt_limit
        value), dt_particle."""
        cdef c.csph_clock clk
        _check(self.context, c.csph_sim_get_clock(self.ptr, &clk))
        return dict(t=clk.t, step=clk.step, dt_prev=clk.dt_prev, rebuilds=clk.rebuilds,
                    dt_last=clk.dt_last, dt_limit=clk.dt_limit, dt_particle=clk.dt_particle)

    def resume(self, dict clock):
        """Continue from a checkpoint: every state/input field and ``x_ref``,
        ``h_ref`` must have been written in the stored particle order; clock is
        a dict as returned by :meth:`clock` (checkpoints older than dt_last, dt_limit and
        dt_particle resume with 0, CFL and -1 there). Validates like :meth:`init`."""
        cdef c.csph_clock clk
        cdef int rc
        clk.t = float(clock["t"])
        clk.step = int(clock["step"])
        clk.dt_prev = float(clock["dt_prev"])
        clk.rebuilds = int(clock["rebuilds"])
        clk.dt_last = float(clock.get("dt_last", 0.0))
        clk.dt_limit = int(clock.get("dt_limit", c.CSPH_DT_CFL))
        clk.dt_particle = int(clock.get("dt_particle", -1))
        with nogil:
            rc = c.csph_sim_resume(self.ptr, &clk)
        _check(self.context, rc)
