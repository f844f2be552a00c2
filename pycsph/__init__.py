"""pycsph: contact SPH (Godunov-type SPH) for compressible flow.

A scene of particles and materials is handed to the C library libcsph and
advanced in time::

    import pycsph as cs

    gas = cs.IdealGas(gamma=1.4)
    scene = cs.Scene(dim=1, scheme=cs.Scheme())
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=1 / 400)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, mass=1 / 400)
    sim = cs.Simulation(scene)
    sim.run(0.2)
    print(sim.stats()["energy"], sim.drift())

All quantities are SI (or any consistent unit system).
"""

from . import _core
from .errors import InputError, PhysicsError, StateError, UnknownNameError
from .io import CheckpointError, CheckpointWarning, Checkpoints, Snapshots, load, open_run
from .materials import IdealGas, LinearElastic, Material, MieGruneisen, Prescribed, StiffenedGas
from .scene import Scene
from .scheme import Scheme
from .simulation import Simulation

__all__ = [
    "CheckpointError", "CheckpointWarning", "Checkpoints", "IdealGas", "InputError",
    "LinearElastic", "Material", "MieGruneisen", "PhysicsError", "Prescribed", "Scene", "Scheme",
    "Simulation", "Snapshots", "StateError", "StiffenedGas", "UnknownNameError", "build_info",
    "load", "open_run",
]


def build_info():
    """Build description of the compiled library: dict of version, openmp, mpi,
    precision, optimization (meson's level: "3" in a release build), sanitize ("none" or the
    sanitizers), flags (the compiler flags of the particle loops) and, in a build with
    run-time dispatch, dispatch (the instruction-set clones of the pair loops,
    "generic,v3,v4"; the one a simulation runs is its Context.isa)."""
    text = _core.build_info()
    head, _, flags = text.partition(" flags=")
    info = dict(item.split("=", 1) for item in head.split())
    info["flags"] = flags
    return info


#: The version of the compiled library, which meson.build's project() sets for the package too.
__version__ = build_info()["version"]
