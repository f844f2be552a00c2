"""Which pair loop a simulation runs is reported: a compiled variant for its term mask, or the
generic loop (slower) for a mask without one, said in the run log and by `pycsph info`; the
generic loop runs such a scene correctly (docs/architecture.md, "Compiled variants")."""

import subprocess
import sys

import numpy as np

import pycsph as cs
from pycsph import _core


def periodic_box(scheme, side=12, material=None):
    scene = cs.Scene(dim=2, scheme=scheme)
    rng = np.random.default_rng(3)
    cells = np.stack(np.meshgrid(np.arange(side), np.arange(side), indexing="ij"), axis=-1).reshape(-1, 2)
    x = (cells + 0.5 + 0.3 * (rng.random(cells.shape) - 0.5)) / side
    rho = 0.9 + 0.2 * rng.random(len(x))
    scene.add_particles(material or cs.IdealGas(), x=x, m=rho / side**2, rho=rho, p=0.5 + rng.random(len(x)),
                        v=0.3 * (rng.random(x.shape) - 0.5))
    for axis in range(2):
        scene.set_boundary(axis, "periodic", "periodic", bounds=(0.0, 1.0))
    return scene


def test_the_default_scheme_runs_a_compiled_variant():
    sim = cs.Simulation(periodic_box(cs.Scheme()), threads=1, progress=False)
    assert sim.core.pair_loop() == {"terms": "muscl vanleer tkc", "compiled": True}


def test_the_limiter_of_yielded_pairs_is_a_term_of_the_solids_that_can_yield():
    """The solids' default (superbee on the tangential components of yielded pairs) is the term
    PLASTIC, with a compiled variant; a solid without a yield stress cannot yield and runs the
    elastic loop, as does the library's own plastic_limiter "same" (docs/theory/bending.md)."""
    def loop(scheme, **solid):
        material = cs.LinearElastic(rho0=1.0, c0=1.0, shear_modulus=0.3, **solid)
        return cs.Simulation(periodic_box(scheme, material=material), threads=1, progress=False).core.pair_loop()
    assert loop(cs.Scheme(), yield_stress=0.05) == {"terms": "muscl tkc strength plastic", "compiled": True}
    assert loop(cs.Scheme()) == {"terms": "muscl tkc strength", "compiled": True}
    assert loop(cs.Scheme(plastic_limiter="same"), yield_stress=0.05) == {"terms": "muscl tkc strength",
                                                                           "compiled": True}


def test_a_mask_without_a_variant_runs_the_generic_loop_and_the_log_says_so(tmp_path):
    scheme = cs.Scheme(kernel="wendland", conduction=0.5)
    sim = cs.Simulation(periodic_box(scheme), threads=1, progress=False, log=tmp_path / "run.log")
    assert sim.core.pair_loop() == {"terms": "muscl vanleer tkc wendland conduct", "compiled": False}
    end = sim.run(1e30, max_steps=20)
    assert end["step"] == 20
    drift = sim.drift(end)
    assert abs(drift["energy"]) < 1e-12 and abs(drift["momentum"]) < 1e-12  # as every variant (test_conservation)
    log = (tmp_path / "run.log").read_text()
    assert "pair loop: GENERIC (no compiled variant: slower) for terms [muscl vanleer tkc wendland conduct]" in log


def test_info_lists_the_compiled_variants(tmp_path):
    # from a directory outside the checkout, so that the installed package runs
    done = subprocess.run([sys.executable, "-m", "pycsph.cli", "info"], capture_output=True, text=True, check=True,
                          cwd=tmp_path)
    counts = {g: _core.pair_variants(g) for g in (1, 2, 3, 4)}
    assert all(n > 0 for n in counts.values()) and counts[4] == 14  # r-z: first-order and TKC-MUSCL gas and solids (these with and without the limiter of yielded pairs), the fluid shock scheme, viscous TKC-MUSCL with and without the control, TKC-MUSCL solids on a frictionless anvil (FREESLIP)
    assert (f"compiled pair-loop variants: 1D {counts[1]}, 2D {counts[2]}, 3D {counts[3]}, "
            f"r-z {counts[4]}") in done.stdout
