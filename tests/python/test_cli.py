"""The pycsph command line (pycsph.cli), run as a subprocess like a user would."""

import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest


def pycsph(*args, cwd):
    return subprocess.run([sys.executable, "-m", "pycsph.cli", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


def test_default_run_prints_errors_and_writes_the_plot(tmp_path):
    done = pycsph("run", "--quiet", "--threads", "1", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    png = tmp_path / "csph-out" / "sod_1d.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    errors = dict(re.findall(r"(rho|u|p|e) ([0-9.e+-]+)", done.stdout.split("L1 error")[1]
                             .splitlines()[0]))
    assert set(errors) == {"rho", "u", "p", "e"}
    # default: Sod, 400 particles, tkc-muscl; measured L1(rho) = 2.98e-3 (cases/sod_1d/README.md)
    assert float(errors["rho"]) < 3.3e-3
    assert "particle-steps/s" in done.stdout and "h/dx = 1.45" in done.stdout
    assert done.stderr == ""  # --quiet: no progress line


def test_case_options_and_out(tmp_path):
    out = tmp_path / "plots" / "t2.png"
    done = pycsph("run", "toro_1d", "--test", "2", "--n", "100", "--scheme", "csph",
                  "--threads", "1", "--quiet", "--out", str(out), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "Toro test 2" in done.stdout and "scheme csph" in done.stdout
    assert out.is_file()


def test_shock_scheme_with_k_h(tmp_path):
    # cases/sod_1d/README.md: tkc-muscl-shock at k_h 1.3, n = 200, L1(rho) 6.03e-3
    done = pycsph("run", "sod_1d", "--n", "200", "--scheme", "tkc-muscl-shock", "--k-h", "1.3",
                  "--threads", "1", "--quiet", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "h/dx = 1.3" in done.stdout
    rho = float(re.search(r"L1 error.*?rho ([0-9.e+-]+)", done.stdout).group(1))
    assert rho < 1.1 * 6.03e-3


@pytest.mark.parametrize("args,message", [
    (("run", "toro_1d", "--k-h", "1.3"), "case toro_1d has no option --k-h"),
    (("run", "no_such_case"), "unknown case 'no_such_case'"),
    (("run", "sod_1d", "--test", "2"), "case sod_1d has no option --test"),
    (("run", "toro_1d", "--test", "7", "--quiet"), "test = 7 must be one of"),
])
def test_bad_requests_fail_with_a_message(tmp_path, args, message):
    done = pycsph(*args, cwd=tmp_path)
    assert done.returncode != 0
    assert message in done.stderr
    assert not (tmp_path / "csph-out").exists()


def test_unknown_scheme_is_an_argparse_error(tmp_path):
    done = pycsph("run", "--scheme", "sph", cwd=tmp_path)
    assert done.returncode == 2 and "invalid choice: 'sph'" in done.stderr


def test_info(tmp_path):
    done = pycsph("info", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    text = done.stdout
    assert re.search(r"pycsph \d+\.\d+\.\d+", text)
    # MPI is detected at build time but nothing uses it yet
    assert re.search(r"OpenMP (yes|no), MPI (found, not used|no), precision \w+", text)
    assert "compiler flags:" in text and "dispatch:" in text and "IdealGas" in text
    for name in ("csph", "csph-rk2", "muscl", "tkc", "tkc-muscl", "sod_1d", "toro_1d",
                 "sod_cylindrical_2d"):
        assert re.search(rf"^  {name} ", text, re.M), name
    # each case with its own default scheme and resolution
    assert re.search(r"^  rings_2d +tkc, n 5: ", text, re.M)
    assert re.search(r"^  sod_1d +tkc-muscl, n 400: ", text, re.M)


def test_info_into_a_closed_pipe_ends_quietly(tmp_path):
    """`pycsph info | head -1`: the reader has gone when the output is written; no traceback."""
    read, write = os.pipe()
    os.close(read)  # every write to the pipe fails (EPIPE)
    try:
        done = subprocess.run([sys.executable, "-m", "pycsph.cli", "info"], cwd=tmp_path,
                              stdout=write, stderr=subprocess.PIPE, text=True, timeout=120)
    finally:
        os.close(write)
    assert done.stderr == "" and done.returncode == 1


def test_scheme_names():
    from pycsph import cases
    s = cases.scheme("tkc-muscl")
    # the limiter is the materials' default (pycsph.Scheme), not part of the name
    assert (s.integrator, s.reconstruction, s.limiter, s.correction) == ("rk2", "muscl", None,
                                                                         "tkc")
    assert s.k_h is None  # the library's per-dimension default
    assert cases.scheme("csph").integrator == "euler"
    assert cases.scheme("csph", cfl=0.2).cfl == 0.2
    with pytest.raises(ValueError, match="unknown scheme 'sph'"):
        cases.scheme("sph")


def test_run_writes_snapshots_with_out_dir(tmp_path):
    pytest.importorskip("h5py")
    done = pycsph("run", "--n", "50", "--quiet", "--threads", "1", "--out-dir", "run",
                  "--every", "0.1", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "run" / "snapshot.xdmf").is_file()
    assert len(list((tmp_path / "run").glob("snapshot_*.h5"))) == 3  # t = 0, 0.1, 0.2


@pytest.mark.parametrize("args,message", [
    (("run", "--bogus"), "pycsph run: error: unrecognized arguments: --bogus"),
    (("run", "--n", "abc"), "argument --n: 'abc' is not an integer"),
    (("run", "--n", "0"), "argument --n: 0 is not an integer >= 1"),
    (("run", "--t-end", "-1"), "argument --t-end: -1 is not a time > 0"),
    (("run", "--every", "x"), "argument --every: 'x' is not a number"),
    (("plot", "--bogus", "run"), "pycsph plot: error: unrecognized arguments: --bogus"),
])
def test_bad_options_name_the_option_and_the_subcommand(tmp_path, args, message):
    done = pycsph(*args, cwd=tmp_path)
    assert done.returncode == 2
    assert message in done.stderr
    usage = done.stderr.splitlines()[0]
    assert usage.startswith(f"usage: pycsph {args[0]} "), usage  # the subcommand's usage


def test_run_without_matplotlib_reports_and_exits_0(tmp_path):
    """After `pip install .` without the plot extra: the results, a notice, status 0."""
    block = ("import sys; sys.modules['matplotlib'] = None; "  # `import matplotlib` fails
             "from pycsph.cli import main; sys.exit(main(sys.argv[1:]))")
    done = subprocess.run([sys.executable, "-c", block, "run", "--n", "50", "--quiet",
                           "--threads", "1"], cwd=tmp_path, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert "L1 error" in done.stdout and "wrote" not in done.stdout
    assert "no plot written: plotting needs matplotlib" in done.stderr
    assert not (tmp_path / "csph-out").exists()


@pytest.mark.slow
def test_out_dir_holds_the_plot_and_the_snapshots_mark_the_tube(tmp_path):
    pytest.importorskip("h5py")
    done = pycsph("run", "sod_1d", "--n", "50", "--quiet", "--threads", "1", "--out-dir", "run",
                  cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert f"wrote {pathlib.Path('run') / 'sod_1d.png'}" in done.stdout
    assert not (tmp_path / "csph-out").exists()
    # the snapshots carry the Riemann problem, so `pycsph plot` draws the exact solution
    from pycsph.io import load, open_run, plots
    snap = load(open_run(tmp_path / "run").paths[-1])
    exact = plots.exact_profile(snap, snap["x"][0])
    assert exact is not None and np.median(np.abs(exact["rho"] - snap["rho"])) < 0.02
    done = pycsph("plot", "run", cwd=tmp_path)
    assert done.returncode == 0, done.stderr


@pytest.mark.slow
def test_restart_takes_the_case_and_its_options_from_the_checkpoint(tmp_path):
    pytest.importorskip("h5py")
    first = pycsph("run", "toro_1d", "--test", "2", "--n", "60", "--scheme", "csph", "--quiet",
                   "--threads", "1", "--out-dir", "run", "--checkpoint-every", "0.05", cwd=tmp_path)
    assert first.returncode == 0, first.stderr
    from pycsph.io import load, open_run
    checkpoint = open_run(tmp_path / "run").checkpoints[0]
    assert load(checkpoint).metadata["case_options"] == {"test": 2, "n": 60, "scheme": "csph"}
    plot = tmp_path / "run" / "toro_1d_test2.png"
    plot.unlink(missing_ok=True)
    again = pycsph("run", "--restart", str(checkpoint), "--quiet", "--threads", "1", cwd=tmp_path)
    assert again.returncode == 0, again.stderr
    if "no plot written" not in again.stderr:  # the PNG joins the run's outputs, not ./csph-out
        assert plot.exists() and not (tmp_path / "csph-out").exists()
    # the same final state: walls and time, errors, minima (the heading has h/dx at the start
    # of each run, at the checkpoint for the continuation)
    assert again.stdout.splitlines()[1:4] == first.stdout.splitlines()[1:4]
    wrong = pycsph("run", "toro_1d", "--test", "2", "--n", "80", "--restart", str(checkpoint),
                   "--quiet", cwd=tmp_path)
    assert wrong.returncode == 1
    assert "written by: pycsph run toro_1d --scheme csph --n 60 --test 2" in wrong.stderr
    other = pycsph("run", "sod_1d", "--restart", str(checkpoint), cwd=tmp_path)
    assert other.returncode == 2 and "is of case toro_1d, not sod_1d" in other.stderr


def test_named_schemes_mean_the_same_for_every_material():
    """A name leaves the limiter to the materials, as pycsph.Scheme() does: van Leer for a
    gas, minmod for a solid; only a name that says so (tkc-muscl-shock) sets one."""
    import pycsph as cs
    from pycsph import cases
    gas = cs.IdealGas()
    solid = cs.LinearElastic(rho0=1.0, c0=1.0, shear_modulus=1.0)
    for material, limiter in ((gas, "vanleer"), (solid, "minmod")):
        for name in ("muscl", "tkc-muscl"):
            scene = cs.Scene(dim=1, scheme=cases.scheme(name))
            scene.add_particles(material, x=[[0.0]], m=1.0, rho=1.0, e=1.0)
            default = cs.Scene(dim=1, scheme=cs.Scheme())
            default.add_particles(material, x=[[0.0]], m=1.0, rho=1.0, e=1.0)
            assert scene.settings()["limiter"] == default.settings()["limiter"] == limiter
    assert cases.scheme("tkc-muscl-shock").limiter == "vanleer-shock"


@pytest.mark.slow
def test_scheme_tkc_muscl_on_the_command_line_gives_a_solid_minmod(tmp_path):
    """`pycsph run rings_2d --scheme tkc-muscl` (elastic rings): the run's settings, as
    its checkpoint stores them, have the limiter Scheme() gives a solid."""
    import pycsph as cs
    done = pycsph("run", "rings_2d", "--scheme", "tkc-muscl", "--n", "2", "--t-end", "1e-5",
                  "--threads", "1", "--out-dir", "out", "--quiet", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    checkpoint = sorted((tmp_path / "out" / "checkpoints").glob("checkpoint_*.h5"))[-1]
    settings = cs.io.read_checkpoint(checkpoint)["meta"]["settings"]
    assert (settings["reconstruction"], settings["correction"], settings["limiter"]) == \
        ("muscl", "tkc", "minmod")
