"""Print the markdown table of bad inputs and the exact error each gets through pycsph.

    python tests/stress/error_table.py > table.md

Particle data are checked by the library when the Simulation starts (its message, with the
scene group of the particle appended by pycsph); materials and settings are checked by pycsph
before they reach the library. docs/robustness.md holds the output.
"""

import collections
import math
import os
import pathlib
import tempfile
import warnings

import numpy as np

import pycsph as cs

N = 8


def row_scene(field=None, index=0, value=None, comp=0, bc="wall", dim=1, energy="p", give_h=False):
    """N^dim gas particles on the cell centres of [0, 1]^dim with one value replaced."""
    axes = [(np.arange(N) + 0.5) / N] * dim
    x = np.stack([g.ravel() for g in np.meshgrid(*axes, indexing="ij")], axis=1)
    n = x.shape[0]
    data = dict(x=x, v=np.zeros((n, dim)), m=np.full(n, 1.0 / n), rho=np.ones(n))
    data[energy] = np.ones(n) * (2.5 if energy == "e" else 1.0)
    if give_h:
        data["h"] = np.full(n, 1.5 / N)
    if field is not None:
        arr = data[field]
        if arr.ndim == 2:
            arr[index, comp] = value
        else:
            arr[index] = value
    scene = cs.Scene(dim=dim)
    for k in range(dim):
        scene.set_boundary(k, bc, bc, bounds=(0.0, 1.0))
    scene.add_particles(cs.IdealGas(name="air"), **data)
    return scene


def message(make):
    try:
        make()
    except Exception as err:  # the table shows whatever is raised
        return type(err).__name__, str(err)
    return "(accepted)", ""


def start(scene):
    cs.Simulation(scene, threads=1, progress=False)


def particle_cases():
    nan, inf = math.nan, math.inf
    cases = []
    for field, comp, index, value, kw in [
            ("x", 0, 3, nan, {}), ("x", 0, 3, inf, {}), ("v", 0, 2, nan, {}), ("v", 0, 2, -inf, {}),
            ("m", None, 5, 0.0, {}), ("m", None, 5, -1.0, {}), ("m", None, 5, nan, {}),
            ("rho", None, 1, 0.0, {}), ("rho", None, 1, -2.0, {}), ("rho", None, 1, inf, {}),
            ("h", None, 4, 0.0, dict(give_h=True)), ("h", None, 4, -0.1, dict(give_h=True)),
            ("h", None, 4, nan, dict(give_h=True)),
            ("p", None, 6, nan, {}), ("p", None, 6, inf, {}), ("p", None, 6, -1.0, {}),
            ("e", None, 0, nan, dict(energy="e")), ("e", None, 0, -1.0, dict(energy="e")),
            ("x", 0, 0, 0.0, {}), ("x", 0, 7, 1.0, {}), ("x", 0, 5, 1.5, {}),
            ("x", 0, 7, 1.0, dict(bc="periodic")), ("x", 0, 0, -1e-12, dict(bc="periodic")),
            ("x", 1, 12, 0.0, dict(dim=2)), ("v", 1, 11, inf, dict(dim=2))]:
        where = "walls" if kw.get("bc", "wall") == "wall" else "periodic box"
        label = f"{field}{'' if comp is None else f'[{comp}]'} of particle {index} = {value!r}"
        label += f" ({kw.get('dim', 1)}D, {where} [0, 1])"
        cases.append((label, lambda f=field, c=comp or 0, i=index, v=value, k=kw:
                      start(row_scene(f, i, v, c, **k))))

    def overlap():
        scene = cs.Scene(dim=1)
        scene.set_boundary(0, "wall", "wall", bounds=(0.0, 1.0))
        x = (np.arange(N) + 0.5) / N
        x[3] = x[2]
        scene.add_particles(cs.IdealGas(name="air"), x=x, m=1.0 / N, rho=1.0, p=1.0)
        start(scene)

    def origin():
        scene = cs.Scene(dim=1)
        scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
        n = 2 * N  # the box must exceed twice the list reach (2 + skin) h
        scene.add_particles(cs.IdealGas(name="air"), x=np.arange(n) / n, m=1.0 / n, rho=1.0, p=1.0)
        start(scene)

    def short_box():
        scene = cs.Scene(dim=1)
        scene.set_boundary(0, "periodic", "periodic", bounds=(0.0, 1.0))
        scene.add_particles(cs.IdealGas(name="air"), x=(np.arange(N) + 0.5) / N, m=1.0 / N,
                            rho=1.0, p=1.0, h=0.25)
        start(scene)

    def silent_gas():
        scene = row_scene()
        scene._groups[0].value[:] = 0.0  # p = 0 everywhere
        start(scene)

    def unknown_material():
        scene = row_scene()
        scene._groups[0].material = 3
        start(scene)

    def free_row(field, index, value):
        scene = cs.Scene(dim=1)
        x = (np.arange(16) + 0.5) / 16
        data = dict(x=x, v=np.zeros(16), m=1.0 / 16, rho=1.0, p=1.0)
        data[field] = np.array(data[field], dtype=float) if field in ("x", "v") else data[field]
        data[field][index] = value
        scene.add_particles(cs.IdealGas(name="air"), **data)
        return scene

    def far_particle():
        start(free_row("x", 7, 1e18))

    def flying_particle():
        cs.Simulation(free_row("v", 5, 1e150), threads=1, progress=False).run(0.01)

    for field, index, value, kw in [("h", 4, 1e-300, dict(give_h=True)), ("m", 5, 1e-320, {}),
                                    ("rho", 1, 1e-320, {}), ("p", 6, 1e300, {})]:
        cases.append((f"{field} of particle {index} = {value!r} (1D, walls [0, 1])",
                      lambda f=field, i=index, v=value, k=kw: start(row_scene(f, i, v, **k))))
    cases += [("particle 7 at x = 1e18 (1D, free)", far_particle),
              ("particle 5 at v = 1e150 (1D, free), run(0.01)", flying_particle)]
    cases += [("particles 2 and 3 at the same place", overlap),
              ("a particle at x = 0 of a periodic box [0, 1) (valid input)", origin),
              ("h = 0.25 in a periodic box of length 1", short_box),
              ("p = 0 everywhere in an ideal gas (no sound speed)", silent_gas),
              ("material id 3 with one material in the scene", unknown_material)]
    return cases


def written_cases():
    """Fields written between runs (checked at the next run) and the read-only views."""
    def written(field, value, comp=None):
        def make():
            sim = cs.Simulation(row_scene(), threads=1, progress=False)
            i = int(np.flatnonzero(sim.id == 3)[0])
            view = sim.field(field)
            if comp is None:
                view[i] = value
            else:
                view[comp, i] = value
            sim.run(0.01)
        return make

    cases = [(f"sim.{f}{'' if c is None else f'[{c}]'} of particle 3 = {v!r} after init, then run",
              written(f, v, c))
             for f, v, c in [("mat", -1000000, None), ("mat", 1, None), ("e", math.nan, None),
                             ("m", 0.0, None), ("x", 1.5, 0), ("v", math.inf, 0),
                             ("v", 1e200, 0)]]
    cases += [(f"sim.{f}[:] = 2 after init", lambda f=f: cs.Simulation(row_scene(), threads=1, progress=False)
               .field(f).__setitem__(slice(None), 2)) for f in ("rho", "p", "id")]

    def backwards():
        sim = cs.Simulation(row_scene(), threads=1, progress=False)
        sim.run(0.01)
        sim.run(-1.0)

    def text_time():
        cs.Simulation(row_scene(), threads=1, progress=False).run("0.02")

    return cases + [("run(-1) at t = 0.01", backwards), ("run('0.02')", text_time)]


def parameter_cases():
    nan = math.nan
    return [
        ("IdealGas(gamma=1.0)", lambda: cs.IdealGas(gamma=1.0)),
        ("IdealGas(gamma=nan)", lambda: cs.IdealGas(gamma=nan)),
        ("StiffenedGas(gamma=0.9, p_inf=6e8)", lambda: cs.StiffenedGas(gamma=0.9, p_inf=6e8)),
        ("StiffenedGas(gamma=4.4, p_inf=-1)", lambda: cs.StiffenedGas(gamma=4.4, p_inf=-1.0)),
        ("StiffenedGas(gamma=4.4, p_inf=1e300)", lambda: cs.StiffenedGas(gamma=4.4, p_inf=1e300)),
        ("StiffenedGas(gamma=4.4, p_inf=6e8, p_min=nan)", lambda: cs.StiffenedGas(gamma=4.4, p_inf=6e8, p_min=nan)),
        ("IdealGas(cs_floor=-1)", lambda: cs.IdealGas(cs_floor=-1.0)),
        ("IdealGas(gamma=1e300)", lambda: cs.IdealGas(gamma=1e300)),
        ("Scheme(cfl='0.3')", lambda: cs.Scheme(cfl="0.3")),
        ("Scheme(cfl=1.5)", lambda: cs.Scheme(cfl=1.5)),
        ("Scheme(cfl=0)", lambda: cs.Scheme(cfl=0.0)),
        ("Scheme(k_h=0.5)", lambda: cs.Scheme(k_h=0.5)),
        ("Scheme(skin=0)", lambda: cs.Scheme(skin=0.0)),
        ("Scheme(dt_growth=0.9)", lambda: cs.Scheme(dt_growth=0.9)),
        ("Scheme(dt_min=-1)", lambda: cs.Scheme(dt_min=-1.0)),
        ("Scheme(integrator='leapfrog')", lambda: cs.Scheme(integrator="leapfrog")),
        ("Scheme(plastic_limiter='koren')", lambda: cs.Scheme(plastic_limiter="koren")),
        ("Scene(dim=4)", lambda: cs.Scene(dim=4)),
        ("set_boundary(0, 'periodic', 'wall')",
         lambda: cs.Scene(dim=1).set_boundary(0, "periodic", "wall", bounds=(0, 1))),
        ("set_boundary(0, 'free', 'slip')",
         lambda: cs.Scene(dim=1).set_boundary(0, "free", "slip", bounds=(0, 1))),
        ("gravity = (nan,)", lambda: setattr(cs.Scene(dim=1), "gravity", (nan,))),
        ("Scene(geometry='rz').set_boundary(0, 'symmetry')",
         lambda: cs.Scene(geometry="rz").set_boundary(0, "symmetry", "free")),
        ("r-z add_block with lo = (-0.5, 0)",
         lambda: cs.Scene(geometry="rz").add_block(cs.IdealGas(), lo=(-0.5, 0), hi=(1, 1), rho=1.0, p=1.0,
                                                   dx=0.25)),
        ("IdealGas(viscosity=-1)", lambda: cs.IdealGas(viscosity=-1.0)),
        ("a solid with viscosity", lambda: _viscous(cs.LinearElastic(rho0=1.0, c0=1.0, shear_modulus=1.0,
                                                                      viscosity=1.0), "cartesian")),
        ("Scheme(continuity_blend=0.1) with the acoustic solver", _blend_acoustic),
        ("Prescribed(Prescribed(IdealGas()))", lambda: cs.Prescribed(cs.Prescribed(cs.IdealGas()))),
        ("CSPH_ISA=avx9 in the environment", _unknown_clone),
    ]


def _unknown_clone():
    os.environ["CSPH_ISA"] = "avx9"
    try:
        cs.Simulation(_tube(), progress=False, log=None)
    finally:
        del os.environ["CSPH_ISA"]


def _viscous(material, geometry):
    """A scene of a viscous material (refused for a solid: issue 19, fluids first)."""
    scene = cs.Scene(dim=2, geometry=geometry)
    scene.add_block(material, lo=(0, 0), hi=(1, 1), rho=1.0, e=1.0, dx=0.25)
    return cs.Simulation(scene, threads=1, progress=False)


def _blend_acoustic():
    """The continuity blend without the two-shock solver it needs (its impedances)."""
    scene = cs.Scene(dim=1, scheme=cs.Scheme(continuity_blend=0.1))
    scene.add_block(cs.IdealGas(), lo=(0.0,), hi=(1.0,), rho=1.0, p=1.0, dx=0.25)
    return cs.Simulation(scene, threads=1, progress=False)


def _tube(gamma=1.4, p_left=1.0):
    gas = cs.IdealGas(gamma=gamma)
    scene = cs.Scene(dim=1)
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=p_left, dx=1 / 40)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=1 / 40)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


def file_cases(directory):
    """Checkpoints damaged, of another scene or build, a full disk, a clipped block (warnings
    are raised as errors here)."""
    from pycsph.io import _files

    sim = cs.Simulation(_tube(), threads=1, progress=False)
    sim.run(0.01)
    good = sim.checkpoint(directory / "c.h5")
    data = good.read_bytes()

    def damaged(name, content):
        path = directory / name
        path.write_bytes(content)
        return lambda: cs.Simulation.restart(path, progress=False)

    def flipped(name, offset):
        content = bytearray(data)
        content[offset] ^= 4
        return damaged(name, content)

    def changed_field():
        import h5py
        path = directory / "changed.h5"
        path.write_bytes(data)
        with h5py.File(path, "r+") as f:
            f["fields/e"][3] += 1e-9
        cs.Simulation.restart(path, progress=False)

    def other_build():
        original = cs._core.build_info
        cs._core.build_info = lambda: "version=0.0.9 optimization=0"
        try:
            path = sim.checkpoint(directory / "other.h5")
        finally:
            cs._core.build_info = original
        cs.Simulation.restart(path, progress=False)

    def full_disk():
        usage = collections.namedtuple("usage", "total used free")
        original = _files.shutil.disk_usage
        _files.shutil.disk_usage = lambda p: usage(10**9, 10**9 - 1024, 1024)
        try:
            sim.checkpoint(directory / "full.h5")
        finally:
            _files.shutil.disk_usage = original

    def clipped_disc():
        scene = cs.Scene(dim=2)
        scene.add_block(cs.IdealGas(), lo=(-1, -1), hi=(1, 1), rho=1.0, p=1.0, dx=1 / 8,
                        shape=lambda x: np.sum(x**2, axis=1) < 1.0)
        start(scene)

    return [
        ("checkpoint truncated to half its size", damaged("half.h5", data[:len(data) // 2])),
        ("checkpoint with a bit flipped in its HDF5 superblock (byte 520)", flipped("flipped.h5", 520)),
        ("checkpoint with a bit flipped in its integrity block (byte 200)", flipped("block.h5", 200)),
        ("checkpoint whose field e was changed by 1e-9", changed_field),
        ("restart with a scene of gamma 1.67 (checkpoint: 1.4)",
         lambda: cs.Simulation.restart(good, scene=_tube(gamma=1.67), progress=False)),
        ("restart with a scene of another initial pressure",
         lambda: cs.Simulation.restart(good, scene=_tube(p_left=2.0), progress=False)),
        ("checkpoint written by another build (a warning)", other_build),
        ("checkpoint on a disk with 1 KiB free", full_disk),
        ("a disc of 8 particles per radius cut out by shape= (a warning)", clipped_disc),
    ]


def escape(text):
    return text.replace("|", "\\|").replace("\n", " ")


def main():
    print("| bad input | raises | message |")
    print("| --- | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp, warnings.catch_warnings():
        warnings.simplefilter("error")
        directory = pathlib.Path(tmp)
        for label, make in particle_cases() + written_cases() + parameter_cases() + file_cases(directory):
            kind, text = message(make)
            text = text.replace(str(directory), "<dir>")
            print(f"| {escape(label)} | {kind} | `{escape(text)}` |")


if __name__ == "__main__":
    main()
