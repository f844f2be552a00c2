"""The pycsph command line (pycsph.cli), run as a subprocess like a user would."""

import re
import subprocess
import sys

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
    assert re.search(r"OpenMP (yes|no), MPI (yes|no), precision \w+", text)
    assert "compiler flags:" in text and "dispatch:" in text and "IdealGas" in text
    for name in ("csph", "csph-rk2", "muscl", "tkc", "tkc-muscl", "sod_1d", "toro_1d",
                 "sod_cylindrical_2d"):
        assert re.search(rf"^  {name} ", text, re.M), name


def test_scheme_names():
    from pycsph import cases
    s = cases.scheme("tkc-muscl")
    assert (s.integrator, s.reconstruction, s.limiter, s.correction) == ("rk2", "muscl", "vanleer",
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
