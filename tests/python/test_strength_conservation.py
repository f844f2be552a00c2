"""Momentum and total energy of a closed periodic box of an elastic-plastic solid are
conserved to round-off through the Python API (METHOD sec. 3.7: every stage is a sum of
antisymmetric pair terms, with shear tractions, TKC, MUSCL and the artificial stress too), in
1D, 2D and 3D.

The random state is violent enough that the Jaumann-rate deviator reaches the von Mises
yield surface (METHOD sec. 1.3-1.4) within the run: the test checks that plastic strain
accumulated, so the radial return and its energy bookkeeping are exercised.
"""

import numpy as np
import pytest

import pycsph as cs

SIDE = {1: 64, 2: 12, 3: 8}
STEPS = {1: 200, 2: 100, 3: 30}
SCHEMES = {
    "csph": dict(integrator="euler"),
    "tkc": dict(correction="tkc"),
    "muscl": dict(reconstruction="muscl", limiter="minmod"),
    "tkc-muscl": dict(correction="tkc", reconstruction="muscl", limiter="minmod"),
    # Monaghan's artificial stress: a pair term of T* with its work in T*.U*
    "csph-as": dict(integrator="euler", artificial_stress=1.0),
    "tkc-muscl-as": dict(correction="tkc", reconstruction="muscl", limiter="vanleer", artificial_stress=1.0),
}
# Steel-like Mie-Grueneisen solid with linear hardening; the yield stress is small against
# the random stresses (|p| ~ 1 GPa, random velocities ~ 50 m/s) so the box yields at once.
SOLID = cs.MieGruneisen(rho0=7850.0, c0=4570.0, s=1.49, gamma0=1.9, shear_modulus=80e9,
                        yield_stress=50e6, hardening=1e9)


def random_box(dim, scheme, seed):
    """Jittered lattice in a periodic unit box (mm), random density, pressure, velocity."""
    rng = np.random.default_rng(seed)
    n = SIDE[dim]
    side = 1e-3
    cells = np.stack(np.meshgrid(*[np.arange(n)] * dim, indexing="ij"), axis=-1).reshape(-1, dim)
    x = (cells + 0.5 + 0.4 * (rng.random(cells.shape) - 0.5)) * side / n
    rho = SOLID.rho0 * (0.97 + 0.06 * rng.random(len(x)))
    scene = cs.Scene(dim=dim, scheme=cs.Scheme(**SCHEMES[scheme]))
    scene.add_particles(SOLID, x=x, m=rho * (side / n) ** dim, rho=rho,
                        p=2e9 * (rng.random(len(x)) - 0.5), v=100.0 * (rng.random(x.shape) - 0.5))
    for axis in range(dim):
        scene.set_boundary(axis, "periodic", "periodic", bounds=(0.0, side))
    return cs.Simulation(scene, threads=1, progress=False)


@pytest.mark.parametrize("dim", sorted(SIDE))
@pytest.mark.parametrize("scheme", list(SCHEMES))
def test_solid_drift_below_round_off(dim, scheme):
    sim = random_box(dim, scheme, seed=4321 + dim)
    mass = sim.stats()["mass"]
    end = sim.run(1.0, max_steps=STEPS[dim])
    assert end["step"] == STEPS[dim]
    assert np.count_nonzero(sim.field("eps_p") > 0.0) > sim.n // 2  # plasticity was active
    assert np.any(sim.field("S") != 0.0)
    drift = sim.drift(end)
    assert abs(drift["momentum"]) < 1e-12
    assert abs(drift["energy"]) < 1e-12
    assert abs(end["mass"] - mass) <= 1e-14 * mass
