"""Base of the output series (snapshots, checkpoints): files of one directory at a cadence.

A series is given to :class:`pycsph.Simulation` (``output=``) or to
``Simulation.run`` and is called by the run loop:

``bind(sim, event)``
    once, when the series first sees the simulation: it creates the
    directory and removes the files of the series with a step beyond the
    simulation's (a run restarted from a checkpoint rewrites that future)
    and the temporaries of the series' files left by a killed writer;
``start(sim)``
    at the start of each run, writes the output of the current state if it
    is an output point (step 0, or on the cadence) not written yet;
``next_time(t)``, ``steps_to_next(step)``
    where the run must stop next for this series;
``after_advance(sim)``
    after each call of the library, writes if an output is due;
``finish(sim, reason)``
    at the end of the run ("end", "error" or "interrupt").

Files are named ``<prefix>_<step>.h5`` (the step zero-padded), so a series
is sorted by step and a restarted run overwrites exactly the files it
recomputes. ``event`` is a callable receiving one line of text per file
written or removed (the run log).
"""

import os
import pathlib
import re
import weakref

from ._files import remove_stale_temporaries
from .cadence import Cadence

__all__ = ["OutputSeries"]

_STEP_DIGITS = 9


class OutputSeries:
    """Files of one kind in one directory, written at a :class:`~pycsph.io.cadence.Cadence`.

    Subclasses set ``kind`` and implement :meth:`write_file`.
    """

    kind = "output"
    at_start = True  # write the state at the start of each run

    def __init__(self, directory, every=None, every_steps=None, at_end=True, prefix="output"):
        if not isinstance(prefix, str) or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_.-]*", prefix):
            raise ValueError(f"{type(self).__name__}: prefix = {prefix!r} must be a file-name stem "
                             "of letters, digits, '_', '.', '-'")
        self.directory = pathlib.Path(directory)
        self.cadence = Cadence(every, every_steps, owner=type(self).__name__)
        self.at_end = bool(at_end)
        self.prefix = prefix
        self._pattern = re.compile(re.escape(prefix) + r"_(\d+)\.h5$")
        self._sim = None
        self._event = print
        self._target_t = float("inf")
        self.written = []  # paths written by this object, in order

    def __repr__(self):
        c = self.cadence
        return (f"{type(self).__name__}({str(self.directory)!r}, every={c.every!r}, "
                f"every_steps={c.every_steps!r}, prefix={self.prefix!r})")

    @property
    def every(self):
        """Interval of simulated time between outputs (s), or None."""
        return self.cadence.every

    @property
    def every_steps(self):
        """Interval of steps between outputs, or None."""
        return self.cadence.every_steps

    def describe(self, relative_to=None):
        """The series as a JSON-serialisable dict (kind, directory, cadence and
        options), the directory relative to ``relative_to`` if given; stored in
        checkpoints so that a restart can recreate the outputs
        (:func:`pycsph.io.checkpoint.stored_outputs`)."""
        directory = self.directory.absolute()
        if relative_to is not None:
            directory = pathlib.Path(os.path.relpath(directory, pathlib.Path(relative_to).absolute()))
        return {"kind": self.kind, "directory": str(directory), "every": self.every,
                "every_steps": self.every_steps, "at_end": self.at_end, "prefix": self.prefix,
                **self._options()}

    def _options(self):
        return {}

    # ------------------------------------------------------------ files
    def path_for(self, step):
        """Path of the file of this series at a step."""
        return self.directory / f"{self.prefix}_{int(step):0{_STEP_DIGITS}d}.h5"

    def files(self):
        """``[(step, path), ...]`` of this series present on disk, sorted by step."""
        if not self.directory.is_dir():
            return []
        out = []
        for path in self.directory.iterdir():
            match = self._pattern.match(path.name)
            if match and path.is_file():
                out.append((int(match.group(1)), path))
        return sorted(out)

    def write_file(self, sim, path):
        """Write the output of the simulation's current state to path."""
        raise NotImplementedError

    def write(self, sim):
        """Write the output of the current state now; returns its path."""
        path = self.write_file(sim, self.path_for(sim.step))
        self.written.append(path)
        self._event(f"{self.kind} t = {sim.t:.6g} step {sim.step}: {path}")
        return path

    # ------------------------------------------------------------ run hooks
    def bind(self, sim, event=None):
        """Attach to a simulation (once); remove this series' files beyond its step and
        the temporaries of its files that a killed process left."""
        if event is not None:
            self._event = event
        bound = self._sim() if self._sim is not None else None
        if bound is sim:
            return
        if bound is not None:
            raise ValueError(f"{self!r} already writes the output of another simulation; "
                             "use one series object per simulation")
        self._sim = weakref.ref(sim)
        if getattr(sim, "comm", None) is not None and sim.comm.rank != 0:
            return  # rank 0 of a split run owns the files
        self.directory.mkdir(parents=True, exist_ok=True)
        for step, path in self.files():
            if step > sim.step:
                path.unlink()
                self._event(f"removed {path} (step {step} is after this run's step {sim.step})")
        for path in remove_stale_temporaries(self.directory, self._pattern):
            self._event(f"removed {path} (the temporary of a write that was killed)")

    def _has_current(self, sim):
        return bool(self.written) and self.written[-1] == self.path_for(sim.step)

    def start(self, sim):
        """At the start of a run: with ``at_start``, write the current state if it is
        an output point of the cadence (step 0 included) and this series has not
        written it yet. A run restarted between two output points writes its first
        output at the next one, as the uninterrupted run did."""
        if self.at_start and self.cadence.on(sim.t, sim.step) and not self._has_current(sim):
            self.write(sim)
        self._target_t = self.cadence.next_time(sim.t)

    def next_time(self, t):
        """Next output time after t."""
        return self.cadence.next_time(t)

    def steps_to_next(self, step):
        """Steps to the next output step, or None."""
        return self.cadence.steps_to_next(step)

    def after_advance(self, sim):
        """After a call of the library: write if an output is due."""
        if self.cadence.due(sim.t, sim.step, self._target_t):
            if not self._has_current(sim):
                self.write(sim)
            self._target_t = self.cadence.next_time(sim.t)

    def finish(self, sim, reason):
        """At the end of a run: with ``at_end``, write the final state if not yet written."""
        if self.at_end and not self._has_current(sim):
            self.write(sim)
