"""Rebuilding a library simulation from a checkpoint (used by ``Simulation.restart``).

The order of the calls is that of a new run, with ``resume`` in place of
``init``: create with the stored settings, add the stored materials (their
automatic sound-speed floors already resolved, so the library keeps them),
resize, write every stored field in the stored particle order, resume with
the stored clock. The library then rebuilds the neighbour lists from
``x_ref`` and ``h_ref`` exactly as the interrupted run had them.
"""

import dataclasses
import hashlib
import warnings

import numpy as np

from .. import _core
from ..errors import InputError
from .checkpoint import CheckpointError, CheckpointWarning

__all__ = ["resume_core", "check_scene", "check_order", "initial_state_digests"]

_INITIAL_FIELDS = ("x", "v", "m", "rho", "mat", "h", "p", "e")


def _settings(meta):
    return {k: v for k, v in meta["settings"].items() if k != "dim"}


def resume_core(context, state, path):
    """A ``pycsph._core.Simulation`` in the state stored by a checkpoint.

    Parameters
    ----------
    context : pycsph._core.Context
    state : dict
        :func:`pycsph.io.checkpoint.read_checkpoint` of the file, or this rank's part of it
        (:func:`pycsph.parallel.scatter_checkpoint`: ``count`` particles).
    path : str or Path
        The file, for messages.

    Warns
    -----
    CheckpointWarning
        The checkpoint was written by another build (the continuation is then
        not promised bit for bit).

    Raises
    ------
    CheckpointError
        The checkpoint does not fit this build (a field it lacks or one the
        build does not know).
    InputError
        The library refuses the stored state; the message names the file.
    """
    meta, fields = state["meta"], state["fields"]
    if meta.get("build_info") != _core.build_info():
        warnings.warn(f"checkpoint {path} was written by another build of csph "
                      f"({meta.get('build_info')}; this one is {_core.build_info()}): the run "
                      "continues, but not necessarily bit for bit as it would have in that build",
                      CheckpointWarning, stacklevel=4)
    core = _core.Simulation(context, int(meta["settings"].get("dim", meta["dim"])), _settings(meta))  # the geometry
    for record in meta["materials"]:
        core.add_material(record["library"])
    core.resize(int(state.get("count", meta["n"])))  # a split restart: this rank's (pycsph.parallel)
    needed = [name for name in core.field_names()
              if core.field_info(name)["access"] in ("input", "state")]
    missing = [name for name in needed if name not in fields]
    extra = [name for name in fields if name not in needed]
    if missing or extra:
        raise CheckpointError(f"checkpoint {path}: its fields do not match this build's scheme "
                              f"(missing: {', '.join(missing) or 'none'}; unknown: "
                              f"{', '.join(extra) or 'none'})")
    for name in needed:
        view = core.field(name)
        if view.shape != fields[name].shape:
            raise CheckpointError(f"checkpoint {path}: field {name!r} has shape "
                                  f"{fields[name].shape}, this build expects {view.shape}")
        view[...] = fields[name]
    try:
        core.resume(meta["clock"])
    except InputError as err:
        raise InputError(f"checkpoint {path}: the library refuses the stored state: {err}") from None
    return core


def check_order(python_state, canonical, path):
    """CheckpointWarning when the continuation sums over neighbours in another order than the
    run that wrote the checkpoint: the canonical order of a run with a communicator (of any size)
    against the cell order of one without (docs/parallel.md). The continuation then differs from
    the unbroken run by round-off."""
    stored = bool(python_state.get("canonical", False))
    if stored != canonical:
        mode = {True: "with a communicator", False: "without a communicator"}
        warnings.warn(f"checkpoint {path} was written by a run {mode[stored]} and continues "
                      f"{mode[canonical]}: the neighbour lists are summed in another order, so the "
                      "run continues to round-off, not bit for bit (pass comm= as the run did; "
                      "docs/parallel.md)", CheckpointWarning, stacklevel=4)


def initial_state_digests(data):
    """SHA-256 per field of a scene's particles (:meth:`pycsph.Scene.particles`), stored
    in checkpoints so that a restart can tell whether a scene is the one the run
    started from."""
    return {name: hashlib.sha256(np.ascontiguousarray(data[name]).tobytes()).hexdigest()
            for name in _INITIAL_FIELDS if data.get(name) is not None}


def check_scene(scene, meta, path):
    """ValueError unless a scene is the one a checkpoint's run started from: the same
    particle count, settings, material parameters and initial particle state (each
    difference named)."""
    problems = []
    if scene.n != int(meta["n"]):
        problems.append(f"{scene.n} particles in the scene, {meta['n']} in the checkpoint")
    if scene.dim != int(meta["dim"]):
        problems.append(f"dimension {scene.dim} in the scene, {meta['dim']} in the checkpoint")
    else:
        probe = _core.Simulation(_core.Context(), scene.geometry_code, scene.settings()).config()
        stored = meta["settings"]
        for key, value in probe.items():
            if _plain(value) != _plain(stored.get(key)):
                problems.append(f"setting {key} = {value!r} in the scene, {stored.get(key)!r} "
                                "in the checkpoint")
    problems += _material_differences(scene.materials, meta["materials"])
    if not problems:
        problems += _initial_state_differences(scene, meta["python"].get("initial_state"))
    if problems:
        raise ValueError(f"checkpoint {path} is not a state of this scene: " + "; ".join(problems))


def _material_differences(materials, records):
    given = [type(m).__name__ for m in materials]
    stored = [rec.get("type") for rec in records]
    if given != stored:
        return [f"materials {given} in the scene, {stored} in the checkpoint"]
    out = []
    for k, (mat, rec) in enumerate(zip(materials, records)):
        for key, value in dataclasses.asdict(mat).items():
            if _plain(value) != _plain(rec["params"].get(key)):
                out.append(f"material {k} ({given[k]}) {key} = {value!r} in the scene, "
                           f"{rec['params'].get(key)!r} in the checkpoint")
    return out


def _initial_state_differences(scene, stored):
    """The initial particle fields that differ from those the run started from (none
    when the checkpoint does not record them)."""
    if stored is None:
        return []
    given = initial_state_digests(scene.particles())
    differ = sorted(name for name in given.keys() | stored.keys()
                    if given.get(name) != stored.get(name))
    if not differ:
        return []
    return [f"the initial particle field(s) {', '.join(differ)} differ from those the run "
            "started from"]


def _plain(value):
    return list(value) if isinstance(value, (tuple, list)) else value
