# Included by _core.pyx: the library's tables of settings (csph_config) and material
# parameters (csph_material) by name, the checks made with them, and the EOS on arrays.
# No setting, parameter, rule or default is repeated here: they come from
# csph_param_describe.

def _table(int table):
    """Every row of a library table (csph_param_describe) by name, in the struct's order:
    kind ("choice" or "real"), ncomp (3: one value per axis, named "name[k]"), choices
    (the names of the values 0, 1, ...), rule (as the messages state it), automatic
    (0 selects a value the library derives), lo, hi and doc."""
    cdef c.csph_param_info info
    rows = {}
    for r in range(c.csph_param_count(table)):
        c.csph_param_describe(table, r, &info)
        choices = tuple([(<bytes>c.csph_param_choice(table, r, k)).decode()
                         for k in range(info.nchoices)])
        rows[(<bytes>info.name).decode()] = dict(
            kind="choice" if info.kind == c.CSPH_PARAM_CHOICE else "real", ncomp=info.ncomp,
            choices=choices, rule=(<bytes>info.rule).decode(), automatic=bool(info.automatic),
            lo=info.lo, hi=info.hi, doc=(<bytes>info.doc).decode())
    return rows


#: The settings of csph_config (but the geometry, the dimension) by name.
SETTINGS = _table(c.CSPH_PARAMS_CONFIG)
#: The parameters of csph_material by name; "eos" is the choice of the equation of state.
MATERIAL_PARAMS = _table(c.CSPH_PARAMS_MATERIAL)
#: Names of the equations of state, boundary kinds, limiters and interface kinds, in the order
#: of their values.
EOS_KINDS = MATERIAL_PARAMS["eos"]["choices"]
BOUNDARIES = SETTINGS["bc_lo"]["choices"]
LIMITERS = SETTINGS["limiter"]["choices"]
INTERFACES = SETTINGS["interfaces"]["choices"]


cdef int _set(Context ctx, void *obj, bint material, str name, value) except -1:
    """Set one member of a csph_config, or (material) of a csph_material, by name
    ("gravity[1]" for a component): a choice by the name of its value, a real by a number."""
    cdef bytes key = name.encode()
    cdef bytes choice
    cdef double x
    cdef int rc
    row = (MATERIAL_PARAMS if material else SETTINGS).get(name.partition("[")[0])
    if row is None or row["kind"] == "choice":  # an unknown name: the library names the known
        choice = str(value).encode()
        rc = (c.csph_material_set_choice(ctx.ptr, <c.csph_material *>obj, key, choice) if material
              else c.csph_config_set_choice(ctx.ptr, <c.csph_config *>obj, key, choice))
    else:
        x = value
        rc = (c.csph_material_set(ctx.ptr, <c.csph_material *>obj, key, x) if material
              else c.csph_config_set(ctx.ptr, <c.csph_config *>obj, key, x))
    return _check(ctx, rc)


cdef int _apply(Context ctx, void *obj, bint material, dict values) except -1:
    """Set every member named in values; a per-axis one from a sequence of up to 3 values."""
    table = MATERIAL_PARAMS if material else SETTINGS
    for name, value in values.items():
        if name in table and table[name]["ncomp"] > 1:
            for k, item in enumerate(value):
                _set(ctx, obj, material, f"{name}[{k}]", item)
        else:
            _set(ctx, obj, material, name, value)
    return 0


cdef dict _values(Context ctx, const void *obj, bint material, int axes):
    """Every member by name: a choice as the name of its value, a per-axis member as a
    tuple of its first ``axes`` values."""
    cdef double x = 0.0
    cdef bytes key
    table = MATERIAL_PARAMS if material else SETTINGS
    out = {}
    for name, row in table.items():
        items = []
        for component in [name] if row["ncomp"] == 1 else [f"{name}[{k}]" for k in range(axes)]:
            key = component.encode()
            _check(ctx, c.csph_material_get(ctx.ptr, <const c.csph_material *>obj, key, &x)
                   if material else c.csph_config_get(ctx.ptr, <const c.csph_config *>obj, key, &x))
            items.append(row["choices"][<int>x] if row["kind"] == "choice" else x)
        out[name] = items[0] if row["ncomp"] == 1 else tuple(items)
    return out


cdef object _fault(Context ctx, int rc, int row, dict table):
    """None for a passed check, else (the name of the row at fault or None, the message)."""
    if rc == c.CSPH_OK:
        return None
    return (list(table)[row] if row >= 0 else None), ctx.last_error


def check_settings(dict settings, int dim=1):
    """The library's verdict on settings (keys as for :class:`Simulation`) in dimension dim:
    None, or (name, message) for the first it refuses, the message naming the setting and
    its rule; name is None for a fault between settings (the boundaries of an axis)."""
    cdef Context ctx = Context()
    cdef c.csph_config cfg
    cdef int row = -1, rc
    if c.csph_config_default(&cfg, dim) != c.CSPH_OK:
        raise ValueError(f"dim = {dim}: the dimension must be 1, 2 or 3")
    for name, value in settings.items():
        try:
            _apply(ctx, &cfg, False, {name: value})
        except (ValueError, UnknownNameError) as err:  # an unknown name or choice
            return name, str(err)
    rc = c.csph_config_check(ctx.ptr, &cfg, &row)
    return _fault(ctx, rc, row, SETTINGS)


cdef int _material(Context ctx, dict params, c.csph_material *mat) except -1:
    """Fill mat from a dict of MATERIAL_PARAMS (the eos by name); the others keep the
    library defaults (csph_material_default)."""
    c.csph_material_default(mat)
    return _apply(ctx, mat, True, params)


def check_material(dict params):
    """The library's verdict on a material (dict as for ``Simulation.add_material``): None,
    or (name, message) for the first parameter its eos uses that breaks the rule
    ``MATERIAL_PARAMS[name]["rule"]``; name is None for a fault between parameters."""
    cdef Context ctx = Context()
    cdef c.csph_material mat
    cdef int row = -1, rc
    _material(ctx, params, &mat)
    rc = c.csph_material_check(ctx.ptr, &mat, &row)
    return _fault(ctx, rc, row, MATERIAL_PARAMS)


_QUANTITIES = {"pressure": c.CSPH_EVAL_PRESSURE, "energy": c.CSPH_EVAL_ENERGY,
               "sound_speed": c.CSPH_EVAL_SOUND_SPEED}


cdef inline const double *_data(const double[::1] a) noexcept nogil:
    return &a[0] if a.shape[0] > 0 else NULL


def material_eval(dict params, str quantity, rho, x):
    """The EOS of a material (dict as for ``Simulation.add_material``) at the states
    (rho, x), broadcast together: "pressure" and "sound_speed" (no automatic floor) from
    x = e, "energy" from x = p. One library call for all states, checked as
    ``csph_sim_init`` checks particles.

    Returns
    -------
    numpy.ndarray
        float64 of the broadcast shape.

    Raises
    ------
    InputError
        A bad state; the message names the field, value and rule, and the attribute
        ``index`` is the state's index in the flattened broadcast arrays.
    """
    cdef Context ctx = Context()
    cdef c.csph_material mat
    cdef int64_t bad = -1
    cdef int rc
    cdef int q = _QUANTITIES[quantity]
    _material(ctx, params, &mat)
    r, v = np.broadcast_arrays(np.asarray(rho, dtype=np.float64), np.asarray(x, dtype=np.float64))
    out = np.empty(r.shape)
    cdef const double[::1] rr = np.ascontiguousarray(r).reshape(-1)
    cdef const double[::1] xx = np.ascontiguousarray(v).reshape(-1)
    cdef double[::1] oo = out.reshape(-1)
    cdef double *values = &oo[0] if oo.shape[0] > 0 else NULL
    with nogil:
        rc = c.csph_material_eval(ctx.ptr, &mat, q, oo.shape[0], _data(rr), _data(xx), values, &bad)
    if rc == c.CSPH_ERR_INPUT:
        err = InputError(ctx.last_error)
        err.index = int(bad)
        raise err
    _check(ctx, rc)
    return out
