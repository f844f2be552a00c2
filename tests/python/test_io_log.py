"""The run log and the quiet and verbose modes; what is written when a run fails or is interrupted."""

import io

import numpy as np
import pytest

import pycsph as cs
from pycsph.io.series import OutputSeries
from pycsph.progress import RunReport

pytest.importorskip("h5py")


def sod(scheme=None, n=100):
    scene = cs.Scene(dim=1, scheme=scheme or cs.Scheme(integrator="euler"))
    gas = cs.IdealGas()
    scene.add_block(gas, lo=(-0.5,), hi=(0.0,), rho=1.0, p=1.0, dx=1 / n)
    scene.add_block(gas, lo=(0.0,), hi=(0.5,), rho=0.125, p=0.1, dx=1 / n)
    scene.set_boundary(0, "wall", "wall", bounds=(-0.5, 0.5))
    return scene


def test_log_has_settings_outputs_progress_and_final_stats(tmp_path):
    out = [cs.Snapshots(tmp_path, every=0.05), cs.Checkpoints(tmp_path / "checkpoints")]
    sim = cs.Simulation(sod(), threads=1, progress=False, output=out, metadata={"case": "sod"})
    sim.run(0.1)
    text = (tmp_path / "run.log").read_text()
    print(text)
    for expected in (f"pycsph {cs.__version__}: run to t = 0.1 from t = 0, step 0",
                     "build: version=", "particles: 100 in 1D, threads 1",
                     "scheme: kernel=cubic, integrator=euler", "axis 0: symmetry / symmetry on [-0.5, 0.5]",
                     'material 0: {"eos": "ideal"', 'metadata: {"case": "sod"}',
                     "output: Snapshots(", "snapshot t = 0.05 step", "checkpoint t = 0.1 step",
                     "final: step", "wall time"):
        assert expected in text, expected
    lines = text.splitlines()
    assert all(line[:4].isdigit() and line[19:21] == "  " for line in lines)  # time stamps
    # a restart appends its section to the same log
    again = cs.Simulation.restart(out[1].latest(), threads=1, progress=False,
                                  output=cs.io.stored_outputs(out[1].latest()))
    again.run(0.15)
    text = (tmp_path / "run.log").read_text()
    assert text.count("=" * 72) == 2 and "restarted from checkpoint" in text
    assert "run to t = 0.15 from t = 0.1" in text


def test_quiet_writes_nothing_to_the_terminal_verbose_tells_each_file(tmp_path, capsys):
    sim = cs.Simulation(sod(), threads=1, progress="quiet", output=cs.Snapshots(tmp_path / "q"))
    sim.run(0.05)
    assert capsys.readouterr().err == ""
    sim = cs.Simulation(sod(), threads=1, progress="verbose",
                        output=cs.Snapshots(tmp_path / "v", every=0.025))
    sim.run(0.05)
    err = capsys.readouterr().err  # stderr is not a terminal here: plain lines, no \r
    assert "\r" not in err
    assert err.count("snapshot t = ") == 3 and "final: step" in err and "wall time" in err
    with pytest.raises(ValueError, match="progress = 'loud'"):
        cs.Simulation(sod(), progress="loud")


def test_a_quiet_report_within_its_interval_needs_no_diagnostics():
    report = RunReport("quiet", io.StringIO(), None, n=10, t_start=0.0, t_end=1.0, step_start=0,
                       log_interval=3600.0)
    assert not report.due()  # the run loop then skips its pass over the particles
    live = RunReport(True, io.StringIO(), None, n=10, t_start=0.0, t_end=1.0, step_start=0,
                     log_interval=3600.0)
    assert live.due()


def test_report_writes_periodic_progress_lines_to_the_log():
    lines = []

    class Log:
        write = staticmethod(lines.append)

    stream = io.StringIO()
    report = RunReport("verbose", stream, Log(), n=10, t_start=0.0, t_end=1.0, step_start=0,
                       log_interval=0.0)
    stats = dict(step=3, t=0.5, dt=0.1, dt_limit="cfl", mass=1.0, energy=2.0, momentum=(0.0,),
                 rebuilds=1)
    drift = dict(momentum=0.0, energy=0.0)
    assert report.due()
    report.update(stats, drift)
    report.event("snapshot written")
    report.close(stats, drift, error=RuntimeError("boom"))
    assert lines[0].startswith("step 3  t 5.0000e-01/1.0000e+00")
    assert lines[1] == "snapshot written" and lines[2].startswith("final: step 3")
    assert lines[-1] == "error: RuntimeError: boom"
    assert "snapshot written\n" in stream.getvalue() and "stopped: boom" in stream.getvalue()


def test_a_physics_error_is_logged_and_the_last_good_state_written(tmp_path):
    # dt_min above the first time step: the guard trips on step 1
    sim = cs.Simulation(sod(cs.Scheme(integrator="euler", dt_min=1.0)), threads=1, progress=False,
                        output=[cs.Snapshots(tmp_path), cs.Checkpoints(tmp_path / "c")])
    with pytest.raises(cs.PhysicsError, match="below the floor dt_min"):
        sim.run(0.1)
    text = (tmp_path / "run.log").read_text()
    assert "error: PhysicsError: step 0" in text and "below the floor dt_min" in text
    assert [p.name for _, p in cs.Checkpoints(tmp_path / "c").files()] == ["checkpoint_000000000.h5"]
    assert cs.open_run(tmp_path).steps == [0]


class _Interrupt(OutputSeries):
    """A series that presses Ctrl-C after a given step."""

    kind = "interrupt"
    at_start = False

    def __init__(self, directory, at_step):
        super().__init__(directory, every_steps=1, at_end=False)
        self.at_step = at_step

    def write_file(self, sim, path):
        if sim.step >= self.at_step:
            raise KeyboardInterrupt
        return path


def test_ctrl_c_leaves_a_checkpoint_to_continue_from(tmp_path):
    checkpoints = cs.Checkpoints(tmp_path / "c")
    sim = cs.Simulation(sod(), threads=1, progress=False,
                        output=[checkpoints, _Interrupt(tmp_path / "i", at_step=12)])
    with pytest.raises(KeyboardInterrupt):
        sim.run(0.2)
    assert sim.step == 12
    assert checkpoints.latest().name == "checkpoint_000000012.h5"
    log = (tmp_path / "c" / "run.log").read_text()
    assert "interrupted at t = " in log and "error: KeyboardInterrupt" in log
    whole = cs.Simulation(sod(), threads=1, progress=False)
    whole.run(0.2)
    again = cs.Simulation.restart(checkpoints.latest(), threads=1, progress=False)
    again.run(0.2)
    for name in ("x", "v", "e", "rho", "h"):
        assert np.array_equal(again.field(name)[..., np.argsort(again.id)],
                              whole.field(name)[..., np.argsort(whole.id)])
