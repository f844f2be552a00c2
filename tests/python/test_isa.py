"""Instruction-set clones of the pair loops (docs/architecture.md, "Instruction-set clones").

The widest clone the CPU runs is the default; CSPH_ISA or Context.isa forces one, and a clone the
build or the CPU lacks is refused with a message naming it. The generic clone (the x86-64
baseline, no FMA) is the reference arithmetic; a clone with FMA rounds a fused a*b+c once, so its
runs agree with the generic clone's to rounding, not bit for bit. Any one clone gives the same
bits on one thread and on two (test_threads.py checks this for the default clone)."""

import numpy as np
import pytest

import pycsph as cs
from pycsph import _core, cases

CLONES = _core.isa_clones()
DISPATCH = "dispatch=" in _core.build_info()


def box(dim, strength, side):
    """A periodic jittered box with a pressure bump and a shear flow, TKC-MUSCL: every stage of
    the pair loop and the gradient pre-pass has work to do."""
    rng = np.random.default_rng(11)
    axes = np.meshgrid(*[np.arange(side)] * dim, indexing="ij")
    x = (np.stack(axes, axis=-1).reshape(-1, dim) + 0.5 + 0.3 * (rng.random((side**dim, dim)) - 0.5)) / side
    r2 = np.sum((x - 0.5) ** 2, axis=1)
    v = 0.2 * np.sin(2 * np.pi * x[:, ::-1])
    if strength:
        mat = cs.LinearElastic(rho0=1.0, c0=4.0, shear_modulus=2.0, name="solid")
        state = dict(rho=1.0 + 0.01 * np.exp(-20 * r2), e=np.zeros(len(x)))
    else:
        mat = cs.IdealGas()
        state = dict(rho=np.ones(len(x)), p=1.0 + 2.0 * np.exp(-20 * r2))
    scene = cs.Scene(dim=dim, scheme=cases.scheme("tkc-muscl"))
    scene.add_particles(mat, x=x, m=np.full(len(x), side ** -float(dim)), v=v, **state)
    for axis in range(dim):
        scene.set_boundary(axis, "periodic", "periodic", bounds=(0.0, 1.0))
    return scene


def test_the_default_is_the_widest_clone(monkeypatch):
    monkeypatch.delenv("CSPH_ISA", raising=False)
    assert CLONES and CLONES[0] in ("generic", "native")
    sim = cs.Simulation(box(2, False, 8), threads=1, progress=False, log=None)
    assert sim.core.context.isa == CLONES[-1]


@pytest.mark.skipif(not DISPATCH, reason="a build without dispatch has one clone")
def test_the_environment_forces_a_clone(monkeypatch):
    for name in CLONES:
        monkeypatch.setenv("CSPH_ISA", name)
        sim = cs.Simulation(box(2, False, 8), threads=1, progress=False, log=None)
        assert sim.core.context.isa == name


def test_an_unknown_clone_is_refused_by_name(monkeypatch):
    monkeypatch.setenv("CSPH_ISA", "avx9")
    with pytest.raises(NotImplementedError, match="CSPH_ISA = 'avx9': not a clone of this build"):
        cs.Simulation(box(2, False, 8), threads=1, progress=False, log=None)
    monkeypatch.delenv("CSPH_ISA")
    context = cs.Simulation(box(2, False, 8), threads=1, progress=False, log=None).core.context
    with pytest.raises(NotImplementedError, match="isa = 'avx9': not a clone of this build"):
        context.isa = "avx9"


@pytest.mark.skipif(not DISPATCH or CLONES[-1] == "v4", reason="this CPU runs every clone of the build")
def test_a_clone_the_cpu_lacks_is_refused(monkeypatch):
    monkeypatch.delenv("CSPH_ISA", raising=False)
    context = cs.Simulation(box(2, False, 8), threads=1, progress=False, log=None).core.context
    with pytest.raises(NotImplementedError, match="isa = 'v4': this CPU lacks AVX-512"):
        context.isa = "v4"


@pytest.mark.skipif(len(CLONES) < 2 or "generic" not in CLONES, reason="no clone besides the generic one")
@pytest.mark.parametrize("dim,strength", [(2, False), (3, False), (3, True)])
def test_every_clone_agrees_with_the_generic_one_to_rounding(dim, strength):
    """Five RK2 steps: the FMA clones' fields agree with the generic clone's to 1e-13 of each
    field's largest value. One evaluation of the rates agrees to 64 ulps (tests/c/test_variants);
    five steps of two stages each carry that rounding (a state's own ulps plus dt times the rates'
    differences, with little growth in five steps): worst seen 5e-15 of the scale (3D elastic), so
    1e-13 has a margin of twenty and is far below any change of the scheme."""
    runs = {}
    for name in CLONES:
        sim = cs.Simulation(box(dim, strength, {2: 24, 3: 10}[dim]), threads=1, progress=False, log=None)
        sim.core.context.isa = name
        sim.run(1e30, max_steps=5)
        runs[name] = {f: np.array(getattr(sim, f)) for f in ("x", "v", "rho", "e", "p")}
    reference = runs["generic"]
    for name, fields in runs.items():
        for f, data in fields.items():
            scale = np.max(np.abs(reference[f]))
            assert np.max(np.abs(data - reference[f])) <= 1e-13 * scale, (name, f)
