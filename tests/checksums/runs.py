"""Small reference runs whose final states are recorded bit for bit (tests/checksums/).

Each run is a scene of a few hundred particles that exercises one group of pair terms (first
order, TKC-MUSCL, the shock scheme's limiter and conduction, strength with MUSCL and TKC, open
interfaces and the artificial stress, Wendland) in 1D, 2D or 3D, advanced a fixed number of
steps on one thread. Its state is taken twice, after the first step (one step of each rate:
differences stay at the round-off of the arithmetic that changed) and after the last (what a
user sees). The initial states come from an integer generator, so they are the same bits on
every machine and numpy version.

``python tests/checksums/record.py`` writes the reference; tests/python/test_checksums.py
compares a fresh run with it.
"""

import numpy as np

import pycsph as cs
from pycsph import cases

#: The instruction-set clone the runs are recorded with and compared in: the x86-64 baseline,
#: without FMA, which every x86-64 CPU runs (docs/architecture.md, "Instruction-set clones").
CLONE = "generic"

#: Fields recorded (those a scene has), in global-id order.
FIELDS = ("x", "v", "rho", "e", "E", "eps", "h", "p", "S", "eps_p", "dv", "deps", "dE")


def uniform(seed, count):
    """count numbers in [0, 1) from a 64-bit linear congruential generator (Knuth's MMIX)."""
    state = np.uint64(seed * 2654435761 + 1)
    out = np.empty(count)
    a, c = np.uint64(6364136223846793005), np.uint64(1442695040888963407)
    with np.errstate(over="ignore"):
        for k in range(count):
            state = a * state + c
            out[k] = float(state >> np.uint64(11)) / float(1 << 53)
    return out


def jittered_box(dim, side, seed):
    """Cell centres of side^dim cells in the unit box, each moved by up to 0.2 cells."""
    cells = np.stack(np.meshgrid(*[np.arange(side)] * dim, indexing="ij"), axis=-1).reshape(-1, dim)
    jitter = uniform(seed, cells.size).reshape(cells.shape)
    return (cells + 0.5 + 0.4 * (jitter - 0.5)) / side


def periodic(scene):
    for axis in range(scene.dim):
        scene.set_boundary(axis, "periodic", "periodic", bounds=(0.0, 1.0))


def gas_box(dim, side, scheme, seed, **options):
    scene = cs.Scene(dim=dim, scheme=cases.scheme(scheme, **options))
    x = jittered_box(dim, side, seed)
    n = len(x)
    rho = 0.8 + 0.4 * uniform(seed + 1, n)
    scene.add_particles(cs.IdealGas(), x=x, m=rho / side**dim, rho=rho,
                        p=0.5 + uniform(seed + 2, n),
                        v=0.6 * (uniform(seed + 3, n * dim).reshape(n, dim) - 0.5))
    periodic(scene)
    return scene


def solid_box(dim, side, scheme, seed, two_bodies=False, **options):
    """An elastic-plastic periodic box with random velocities (tension and compression)."""
    scene = cs.Scene(dim=dim, scheme=cases.scheme(scheme, **options))
    x = jittered_box(dim, side, seed)
    n = len(x)
    steel = cs.MieGruneisen(rho0=7.9, c0=4.6, s=1.5, gamma0=2.0, shear_modulus=8.0,
                            yield_stress=0.3, hardening=0.1, name="steel")
    rho = 7.9 * (0.98 + 0.04 * uniform(seed + 1, n))
    v = 0.3 * (uniform(seed + 3, n * dim).reshape(n, dim) - 0.5)
    if two_bodies:
        other = cs.MieGruneisen(rho0=7.9, c0=4.6, s=1.5, gamma0=2.0, shear_modulus=8.0,
                                name="steel 2")
        left = x[:, 0] < 0.5
        for keep, mat in ((left, steel), (~left, other)):
            scene.add_particles(mat, x=x[keep], m=rho[keep] / side**dim, rho=rho[keep],
                                p=0.1 * uniform(seed + 2, n)[keep], v=v[keep])
    else:
        scene.add_particles(steel, x=x, m=rho / side**dim, rho=rho,
                            p=0.1 * uniform(seed + 2, n), v=v)
    periodic(scene)
    return scene


def sod(scheme, n=200):
    scene = cs.Scene(dim=1, scheme=cases.scheme(scheme))
    gas = cs.IdealGas(gamma=1.4)
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=1.0 / n)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=1.0 / n)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


#: name -> (scene builder, steps)
RUNS = {
    "sod_1d_csph": (lambda: sod("csph"), 60),
    "sod_1d_tkc_muscl": (lambda: sod("tkc-muscl"), 60),
    "sod_1d_shock": (lambda: sod("tkc-muscl-shock"), 60),
    "gas_2d_tkc_muscl": (lambda: gas_box(2, 16, "tkc-muscl", 11), 20),
    "gas_2d_muscl_wendland": (lambda: gas_box(2, 16, "muscl", 12, kernel="wendland"), 20),
    "gas_2d_shock": (lambda: gas_box(2, 16, "tkc-muscl-shock", 13), 20),
    "gas_3d_csph_rk2": (lambda: gas_box(3, 7, "csph-rk2", 14), 10),
    "gas_3d_tkc_muscl": (lambda: gas_box(3, 7, "tkc-muscl", 15), 10),
    "solid_2d_tkc_muscl": (lambda: solid_box(2, 16, "tkc-muscl", 16, limiter="minmod"), 20),
    "solid_2d_tkc_artstress_open": (lambda: solid_box(2, 16, "tkc", 17, two_bodies=True,
                                                      artificial_stress=1.0), 20),
    # van Leer with strength, spelled out: the named scheme leaves solids at minmod
    "solid_3d_tkc_muscl": (lambda: solid_box(3, 6, "tkc-muscl", 18, limiter="vanleer"), 10),
    "solid_3d_csph": (lambda: solid_box(3, 6, "csph", 19), 10),
}


def state(sim):
    """The recorded fields of sim in global-id order, as float64 arrays of shape (ncomp, n)."""
    order = np.argsort(sim.id)
    out = {}
    for name in FIELDS:
        if name in sim.field_names():
            data = np.atleast_2d(np.asarray(sim.field(name), dtype=np.float64))
            out[name] = data[:, order].copy()
    return out


def run(name):
    """{"first": state after step 1, "last": state after the run's steps} of run name."""
    build, steps = RUNS[name]
    sim = cs.Simulation(build(), threads=1, progress=False, log=None)
    sim.core.context.isa = CLONE
    sim.run(1e30, max_steps=1)
    first = state(sim)
    sim.run(1e30, max_steps=steps - 1)
    return {"first": first, "last": state(sim)}
