"""Command line of the output workflow: pycsph plot, pycsph inspect, run options and restarts."""

import argparse

import numpy as np
import pytest

import pycsph as cs
from pycsph.io import cli_commands, plots, riemann_metadata, session

pytest.importorskip("h5py")
pytest.importorskip("matplotlib")


def parser():
    p = argparse.ArgumentParser(prog="pycsph")
    sub = p.add_subparsers(dest="command")
    cli_commands.register(sub)
    run = sub.add_parser("run")
    cli_commands.add_run_options(run)
    run.add_argument("--quiet", action="store_true")
    return p


def call(*argv):
    args = parser().parse_args([str(a) for a in argv])
    return args.func(args)


def sod(n=100):
    scene = cs.Scene(dim=1, scheme=cs.Scheme(integrator="euler"))
    gas = cs.IdealGas()
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=1 / n)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=1 / n)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


def box():
    x, cell = cs.lattice.cell_centres((0.0, 0.0), (1.0, 1.0), 1 / 16)
    scene = cs.Scene(dim=2, scheme=cs.Scheme(integrator="euler"))
    for axis in (0, 1):
        scene.set_boundary(axis, "wall", "wall", bounds=(0.0, 1.0))
    scene.add_particles(cs.IdealGas(), x=x, m=np.prod(cell), rho=1.0,
                        p=np.where(x[:, 0] < 0.5, 2.0, 1.0))
    return scene


def test_plot_1d_profiles_with_the_exact_solution(tmp_path, capsys):
    meta = riemann_metadata((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), 1.4, view=(-0.5, 0.5))
    sim = cs.Simulation(sod(), threads=1, progress=False, metadata=meta,
                        output=cs.Snapshots(tmp_path, every=0.2))
    sim.run(0.2)
    snap = cs.load(cs.open_run(tmp_path).paths[-1])
    exact = plots.exact_profile(snap, snap["x"][0])
    # the run is near the exact solution away from the waves: it is the right problem
    assert np.median(np.abs(exact["rho"] - snap["rho"])) < 0.02
    assert call("plot", tmp_path) == 0
    png = tmp_path / "plots" / f"{snap.path.stem}_profiles.png"
    assert f"wrote {png}" in capsys.readouterr().out
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert call("plot", tmp_path, "--all", "--out", tmp_path / "all") == 0
    assert len(list((tmp_path / "all").glob("*.png"))) == 2
    assert plots.exact_profile(cs.open_run(tmp_path)[0], [0.0]) is None  # t = 0


def test_plot_2d_map_coloured_by_a_field(tmp_path, capsys):
    sim = cs.Simulation(box(), threads=1, progress=False, output=cs.Snapshots(tmp_path, every=0.1))
    sim.run(0.1)
    assert call("plot", tmp_path, "--field", "v", "--out", tmp_path / "v.png") == 0
    assert (tmp_path / "v.png").stat().st_size > 1000
    snap = cs.open_run(tmp_path)[-1]
    values, label = plots.field_values(snap, "v")
    np.testing.assert_allclose(values, np.hypot(*snap["v"]), rtol=1e-15)
    assert label == "|v| (m/s)"
    assert call("plot", tmp_path, "--t", 0.0, "--field", "p") == 0
    assert call("plot", tmp_path, "--field", "nope") == 1
    assert "has no field 'nope'" in capsys.readouterr().err
    assert call("plot", tmp_path / "missing") == 1


def test_inspect_lists_a_run_and_describes_a_file(tmp_path, capsys):
    sim = cs.Simulation(sod(), threads=1, progress=False,
                        output=[cs.Snapshots(tmp_path, every=0.1),
                                cs.Checkpoints(tmp_path / "checkpoints")])
    sim.run(0.2)
    assert call("inspect", tmp_path) == 0
    out = capsys.readouterr().out
    assert "3 snapshots" in out and "checkpoint checkpoints/checkpoint_" in out
    assert "snapshot.xdmf" in out and "run.log" in out
    ckpt = cs.open_run(tmp_path).latest_checkpoint
    assert call("inspect", ckpt) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"checkpoint {ckpt}: t = 0.2, step {sim.step}, 100 particles in 1D")
    assert "x_ref" in out and "axis 0: symmetry / symmetry" in out
    ckpt.write_bytes(ckpt.read_bytes()[:1000])
    assert call("inspect", ckpt) == 1
    assert f"checkpoint {ckpt}: truncated: 1000 bytes of the " in capsys.readouterr().err


def test_run_options_make_the_outputs():
    args = parser().parse_args(["run", "--out-dir", "D", "--every", "0.05",
                                "--checkpoint-every-steps", "50", "--keep", "3"])
    snaps, ckpts = cli_commands.outputs_from_args(args)
    assert (snaps.directory.name, snaps.every, snaps.every_steps) == ("D", 0.05, None)
    assert (str(ckpts.directory), ckpts.every_steps, ckpts.keep) == ("D/checkpoints", 50, 3)
    assert cli_commands.outputs_from_args(parser().parse_args(["run"])) == []
    with pytest.raises(ValueError, match="need --out-dir"):
        cli_commands.outputs_from_args(parser().parse_args(["run", "--every", "0.1"]))
    with pytest.raises(SystemExit):
        parser().parse_args(["run", "--every", "-1"])


def test_session_gives_a_case_its_outputs_and_restarts_it(tmp_path):
    """What `pycsph run CASE --out-dir D --every 0.05` and `--restart CKPT` do for a case
    script that builds its own Simulation."""
    def case(t_end):  # a case script: knows nothing of outputs
        sim = cs.Simulation(sod(), threads=1, progress=False)
        sim.run(t_end)
        return sim

    argv = ["run", "--out-dir", tmp_path, "--every", "0.05", "--checkpoint-every", "0.1",
            "--quiet"]
    args = parser().parse_args([str(a) for a in argv])
    with cli_commands.run_session(args, "sod") as options:
        first = case(0.1)
        assert options["taken"] and case(0.01).outputs == ()  # only the first simulation
    assert first.metadata == {"case": "sod"} and len(first.outputs) == 2
    ckpt = cs.open_run(tmp_path).latest_checkpoint
    assert cs.load(ckpt).t == 0.1
    # restart without output options: the checkpoint's outputs continue the series
    args = parser().parse_args(["run", "--restart", str(ckpt), "--quiet"])
    with cli_commands.run_session(args, "sod"):
        resumed = case(0.2)
    assert resumed.restarted_from == ckpt and resumed.step > first.step
    whole = cs.Simulation(sod(), threads=1, progress=False,
                          output=cs.Snapshots(tmp_path / "whole", every=0.05))
    whole.run(0.2)
    run, ref = cs.open_run(tmp_path), cs.open_run(tmp_path / "whole")
    assert list(run.times) == list(ref.times) == [k * 0.05 for k in range(5)]
    for a, b in zip(run, ref):
        assert all(np.array_equal(a[k], b[k]) for k in a)
    # a restart must fit the case's scene
    with session.defaults(restart=ckpt):
        with pytest.raises(ValueError, match="not a state of this scene"):
            cs.Simulation(sod(50), progress=False)


def test_pycsph_command_has_plot_and_inspect(tmp_path):
    """Once the subcommands are wired into pycsph.cli (its parser calls register)."""
    from pycsph import cli
    try:
        code = cli.main(["inspect", str(tmp_path)])
    except SystemExit:
        pytest.skip("pycsph.cli does not register the output subcommands yet")
    assert code == 0


def test_sigterm_ends_a_cli_run_like_ctrl_c_with_its_final_checkpoint(tmp_path):
    """`pycsph run` sent SIGTERM in the middle of a run writes its final checkpoint
    and log (as Ctrl-C does), says how to continue and exits with 128 + 15."""
    import os
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "out"
    env = dict(os.environ, OMP_NUM_THREADS="1")
    child = subprocess.Popen([sys.executable, "-m", "pycsph.cli", "run", "sod_cylindrical_2d",
                              "--n", "120", "--out-dir", str(out), "--quiet"], cwd=tmp_path,
                             env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not (out / "snapshot_000000000.h5").exists() and time.monotonic() < deadline:
        assert child.poll() is None, child.communicate()
        time.sleep(0.05)
    time.sleep(0.5)  # a few steps in
    child.send_signal(signal.SIGTERM)
    stdout, stderr = child.communicate(timeout=120)
    assert child.returncode == 128 + signal.SIGTERM, stderr
    checkpoints = sorted((out / "checkpoints").glob("checkpoint_*.h5"))
    assert len(checkpoints) == 1, "no final checkpoint"
    last = cs.load(checkpoints[0])
    assert 0 < last.step and last.t < 0.25  # the end time of the case: interrupted
    assert f"interrupted by SIGTERM; continue with: pycsph run --restart {checkpoints[0]}" in stderr
    assert "Traceback" not in stderr
    log = (out / "run.log").read_text()
    assert f", step {last.step}\n" in log and "interrupted at t = " in log
    assert "error: Terminated: signal SIGTERM" in log
