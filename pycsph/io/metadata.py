"""Run metadata stored with every snapshot and checkpoint.

The description of a run is a JSON-serialisable dict: versions and build,
the library settings (scheme, boundaries, box, gravity), the materials as
the library uses them (with the automatic ``cs_floor`` resolved) and as the
Python objects were given, and the user's own ``Simulation.metadata``.
HDF5 files store each entry as a root attribute: numbers and strings as they
are, nested values as JSON strings.

The user metadata key ``"riemann"`` marks a 1D shock tube, so that plots
can draw the exact solution; :func:`riemann_metadata` builds it.
"""

import dataclasses
import datetime
import math

from .. import _core, materials as _materials

__all__ = ["run_metadata", "material_records", "materials_from_records", "scheme_from_record",
           "riemann_metadata", "boundaries"]

_MATERIAL_CLASSES = {cls.__name__: cls for cls in (_materials.IdealGas, _materials.StiffenedGas,
                                                   _materials.MieGruneisen, _materials.LinearElastic,
                                                   _materials.Prescribed)}


def _params(mat):
    """The constructor arguments of a Python material; a Prescribed one holds its material's
    type and arguments."""
    if isinstance(mat, _materials.Prescribed):
        return {"material": {"type": type(mat.material).__name__, "params": _params(mat.material)},
                "name": mat.name}
    return dataclasses.asdict(mat)


def _material(kind, params, where):
    """A Python material from its type name and constructor arguments (:func:`_params`)."""
    cls = _MATERIAL_CLASSES.get(kind)
    if cls is None:
        raise ValueError(f"{where}: unknown material type {kind!r}")
    if cls is _materials.Prescribed:
        inner = params["material"]
        return cls(_material(inner.get("type"), inner["params"], where), name=params["name"])
    return cls(**params)


def boundaries(settings, dim):
    """Boundary kinds and positions per axis from library settings: a list of
    ``{"axis", "lo", "hi", "bounds"}`` (bounds None on free axes)."""
    out = []
    for k in range(dim):
        lo, hi = settings["bc_lo"][k], settings["bc_hi"][k]
        free = lo == "free" and hi == "free"
        bounds = None if free else [settings["box_lo"][k], settings["box_hi"][k]]
        out.append({"axis": k, "lo": lo, "hi": hi, "bounds": bounds})
    return out


def material_records(sim):
    """The materials of a simulation: per id the library parameters (``library``,
    cs_floor resolved) and the Python material (``type``, ``params``)."""
    records = []
    for k in range(sim.core.material_count):
        record = {"id": k, "library": sim.core.material(k)}
        mats = sim.materials
        if k < len(mats):
            mat = mats[k]
            record.update(type=type(mat).__name__, label=mat.label, params=_params(mat))
        records.append(record)
    return records


def materials_from_records(records):
    """Python material objects rebuilt from :func:`material_records`."""
    return tuple(_material(record.get("type"), record["params"], f"material {record.get('id')}")
                 for record in records)


def scheme_from_record(record):
    """A :class:`pycsph.Scheme` from its stored dict."""
    from ..scheme import Scheme
    return Scheme(**record)


def run_metadata(sim):
    """Description of a simulation's run and current state (a JSON-serialisable dict).

    Keys: ``csph_version``, ``build_info``, ``created`` (UTC, ISO 8601),
    ``dim``, ``n``, ``t``, ``step``, ``clock`` (t, step, dt_prev, rebuilds, dt_last, dt_limit, dt_particle),
    ``settings`` (library settings), ``scheme`` (the Scheme's fields),
    ``materials`` (:func:`material_records`), ``boundaries``, ``gravity``,
    ``metadata`` (the simulation's user metadata).
    """
    from .. import __version__
    settings = sim.core.config()
    clock = sim.core.clock()
    return {
        "csph_version": __version__,
        "build_info": _core.build_info(),
        "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "dim": sim.dim,
        "n": sim.n,
        "t": clock["t"],
        "step": clock["step"],
        "clock": clock,
        "settings": settings,
        "scheme": dataclasses.asdict(sim.scheme),
        "materials": material_records(sim),
        "boundaries": boundaries(settings, sim.dim),
        "gravity": list(settings["gravity"]),
        "metadata": dict(sim.metadata),
    }


def riemann_metadata(left, right, gamma, x0=0.0, view=None):
    """User metadata marking a run as a 1D shock tube of an ideal gas.

    Parameters
    ----------
    left, right : (rho, u, p)
        The initial states left and right of x0.
    gamma : float
    x0 : float
        Initial discontinuity.
    view : (lo, hi), optional
        Window where the exact solution applies (before waves reach walls).

    Returns
    -------
    dict
        ``{"riemann": {...}}``, to merge into ``Simulation.metadata``; plots of
        the run then show :func:`pycsph.analytic.riemann.sample` with it.
    """
    values = [float(v) for v in (*left, *right, gamma, x0)]
    if not all(math.isfinite(v) for v in values):
        raise ValueError("riemann_metadata: the states, gamma and x0 must be finite")
    rec = {"left": values[0:3], "right": values[3:6], "gamma": values[6], "x0": values[7]}
    if view is not None:
        rec["view"] = [float(view[0]), float(view[1])]
    return {"riemann": rec}
