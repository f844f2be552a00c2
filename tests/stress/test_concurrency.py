"""One Simulation used from two threads: the second caller gets a clear StateError at once
(run() twice at once segfaulted; a checkpoint written during a run restarted into a wrong state),
and the run of the first thread is not disturbed."""

import threading
import time

import numpy as np
import pytest

import pycsph as cs

import stresslib as sl

N = 2000  # 1D particles: a run to T takes ~1-2 s on one thread, long enough to overlap
T = 0.05


def scene():
    return sl.tube((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), cs.IdealGas(), cs.IdealGas(), 2.0 / N, cs.Scheme())


def test_second_thread_is_refused_while_a_run_is_under_way(tmp_path):
    sim = sl.start(scene())
    errors = []

    def first():
        try:
            sim.run(T)
        except Exception as err:  # noqa: BLE001 - reported by the assertion below
            errors.append(err)

    runner = threading.Thread(target=first)
    runner.start()
    deadline = time.monotonic() + 30.0
    while sim.step == 0 and time.monotonic() < deadline:  # wait until the run has really begun
        time.sleep(0.01)
    with pytest.raises(cs.StateError, match=r"run\(\) called while run\(\) is under way in another thread"):
        sim.run(2 * T)
    with pytest.raises(cs.StateError, match=r"checkpoint\(\) called while run\(\) is under way"):
        sim.checkpoint(tmp_path / "torn.h5")
    assert runner.is_alive(), "the run ended before the second thread tried: make the scene larger"
    runner.join()
    assert not errors, errors
    assert not (tmp_path / "torn.h5").exists()
    # the first run is what it would have been alone, bit for bit
    alone = sl.start(scene())
    alone.run(T)
    assert sim.t == alone.t and sim.step == alone.step
    order, order_alone = np.argsort(sim.id), np.argsort(alone.id)
    for name in ("x", "v", "e", "rho"):
        assert np.array_equal(np.atleast_2d(sim.field(name))[:, order],
                              np.atleast_2d(alone.field(name))[:, order_alone]), name


def test_one_thread_after_another_is_fine():
    sim = sl.start(scene())
    for t in (T / 4, T / 2):
        worker = threading.Thread(target=sim.run, args=(t,))
        worker.start()
        worker.join()
    assert sim.t == T / 2


def test_binding_refuses_a_second_call_while_the_library_steps():
    """The binding's own guard, for code that drives pycsph._core directly: while one thread is in
    advance (without the GIL), field() and advance() from another raise StateError."""
    sim = sl.start(scene())
    core = sim.core
    worker = threading.Thread(target=core.advance, args=(T, 0, 0.0))
    worker.start()
    refused = []
    while worker.is_alive() and len(refused) < 2:
        for call in (lambda: core.field("x"), lambda: core.advance(T, 1, 0.0)):  # never past T
            try:
                call()
            except cs.StateError as err:
                refused.append(str(err))
        time.sleep(0.001)
    worker.join()
    assert any("field 'x' requested while advance runs in another thread" in r for r in refused), refused
    assert any("advance called while advance runs in another thread" in r for r in refused), refused
    assert core.clock()["t"] == T
