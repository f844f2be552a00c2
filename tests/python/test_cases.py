"""The case machinery of pycsph.cases: the result base, runs sampled on the way, defaults."""

import pathlib
import re

import pytest

from pycsph import cases

ROOT = pathlib.Path(__file__).resolve().parents[2] / "cases"
BARS = cases.load("bar_rebound_1d", ROOT)


def test_a_sampled_run_keeps_one_progress_line(capsys):
    """bar_rebound_1d stops 40 times to sample the bars: the live line runs from the start to
    the case's end time once, instead of restarting at every stop with its own end."""
    r = BARS.run(20, threads=1, progress=True)
    err = capsys.readouterr().err
    states = [s for s in re.split(r"[\r\n]", err) if s.strip()]
    assert len(states) >= 2 and err.count("\n") == 1 and err.endswith("\n")
    ends = {re.search(r" t \S+/(\S+) ", s).group(1) for s in states}
    assert ends == {f"{BARS.T_END:.4e}"}
    assert r.timing.steps == r.sim.step and len(r.history) == BARS.SAMPLES + 1


def test_a_verbose_sampled_run_reports_its_end_once(capsys):
    BARS.run(20, threads=1, progress="verbose")  # stderr is not a terminal here
    err = capsys.readouterr().err
    assert err.count("final: ") == 1 and err.count("wall time") == 1


def test_the_report_of_a_case_run():
    r = BARS.run(20, threads=1)
    assert isinstance(r, cases.CaseRun) and r.t == r.sim.t
    lines = r.lines()
    assert lines[0].startswith("elastic bar rebound: scheme tkc-muscl, interfaces open, 20 ")
    assert lines[-2] == r.drift_line() and lines[-1] == r.timing.line()


def test_defaults_are_read_without_running_the_case():
    assert cases.defaults("rings_2d", ROOT)["scheme"] == "tkc"
    assert cases.defaults("sod_1d", ROOT) == dict(n=400, scheme="tkc-muscl", equal_mass=False,
                                                  t_end=None, threads=None, progress=False,
                                                  cfl=None, k_h=None)


def test_the_3d_case_leaves_the_session_to_its_simulation(tmp_path):
    """Its lattice depends on the library's k_h, read without making a Simulation, so the
    options of `pycsph run --out-dir` go to the case's own simulation."""
    pytest.importorskip("h5py")
    from pycsph.io import Snapshots, open_run, session
    cyl3d = cases.load("sod_cylindrical_3d", ROOT)
    with session.defaults(output=[Snapshots(tmp_path, every_steps=1000)]):
        r = cyl3d.run(6, threads=1)
    assert r.sim.outputs and open_run(tmp_path)[-1].n == r.sim.n
