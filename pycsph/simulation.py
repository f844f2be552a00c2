"""Simulation: a scene handed to the library, advanced in time, written out and restarted."""

import dataclasses
import math
import numbers
import pathlib
import re
import sys
import time

import numpy as np

from . import _core, memory
from .busy import BusyGuard
from .errors import InputError, PhysicsError
from .io import session
from .progress import RunReport, check_mode
from .scene import Scene
from .viscosity import viscosity_lines

__all__ = ["Simulation"]

_CHUNK_SECONDS = 0.25  # wall time of one advance call, hence of one progress update


def _number(name, value):
    """value of run's argument name as a float; TypeError for a non-number (a str included)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"run: {name} must be a number, got {value!r}")
    return float(value)


class Simulation:
    """A scene, initialised in libcsph and ready to run.

    The particles, materials and settings of the scene are copied into the
    library when the simulation is created; changing the scene afterwards
    does not affect it. The library validates every particle here and raises
    :class:`~pycsph.InputError` naming the first bad one.

    Parameters
    ----------
    scene : Scene
    threads : int, optional
        OpenMP threads of the particle loops; default: the OpenMP runtime's
        default (``OMP_NUM_THREADS`` or all cores).
    progress : {"auto", True, False, "quiet", "verbose"}
        Live progress line on stderr during :meth:`run`: "auto" shows it when
        stderr is a terminal, False or "quiet" never, "verbose" also tells
        every file written (see :mod:`pycsph.progress`).
    output : series or list of series, optional
        Output written by every :meth:`run`: :class:`pycsph.io.Snapshots`,
        :class:`pycsph.io.Checkpoints`.
    log : "auto", str, Path or None
        The run log (:mod:`pycsph.io.runlog`): "auto" writes ``run.log`` in
        the directory of the run's snapshots (or other output) when there is
        output; a path writes there; None writes none.
    metadata : dict, optional
        JSON-serialisable description of the run stored in every snapshot
        and checkpoint (e.g. ``{"case": "sod_1d"}``); the key "riemann"
        (:func:`pycsph.io.metadata.riemann_metadata`) marks a shock tube for
        the plots. Kept in :attr:`metadata`.
    comm : mpi4py communicator, optional
        Split the particles over the ranks of ``comm`` (e.g.
        ``MPI.COMM_WORLD``; docs/parallel.md): every rank makes the same
        calls and builds the same scene, of which it makes only its share
        of the particles (a contiguous range of ids); each rank then owns
        the particles of its region. :attr:`n` and the
        diagnostics are global, field views hold the rank's own particles,
        snapshots are written by every rank (parallel HDF5) or gathered to
        rank 0, checkpoints gathered to rank 0; a checkpoint of any
        number of ranks continues on any number (:meth:`restart`). mpi4py is
        imported only then.
    scatter : bool
        With ``comm``: rank 0 makes all the particles of its scene and sends
        each rank its share (the other ranks' scenes give only the settings
        and materials), for a small scene that only rank 0 builds. Default
        False: every rank makes its own share.

    Notes
    -----
    The field properties (``x``, ``rho``, ...) and :meth:`field` return
    numpy views onto the library's storage, fresh at each access. The
    library reorders particles (and may move storage) while it runs, so a
    view taken before :meth:`run` must not be used after it: access the
    property again, or keep a ``.copy()``. Use the ``id`` field to follow
    particles: particle ``id = k`` is the k-th particle added to the scene.

    The views of ``x``, ``v``, ``m``, ``e``, ``mat``, ``S`` and (with
    ``h_mode="constant"``) ``h`` are writable: the next :meth:`run` checks
    what was written as the scene's particles are checked (InputError naming
    the particle id and the field) and takes it; a written ``e`` or ``v``
    keeps the other and sets the total energy. The others are read-only:
    they are derived from the evolved state (``rho``, ``p``, ``cs``, ...)
    or identify the particles (``id``).

    Inside a :func:`pycsph.io.session.defaults` block the first simulation
    created takes its output, log, metadata and restart options.
    """

    def __init__(self, scene, threads=None, progress="auto", output=None, log="auto",
                 metadata=None, comm=None, scatter=False):
        if not isinstance(scene, Scene):
            raise TypeError(f"Simulation needs a pycsph.Scene, got {type(scene).__name__}")
        options = session.take()
        restart = None
        if options:
            output = options["output"] if output is None else output
            log = options["log"] if log == "auto" else log
            metadata = {**options["metadata"], **(metadata or {})}
            progress = options["progress"] if options["progress"] is not None else progress
            restart = options["restart"]
        self._configure(threads, progress, output, log, metadata, comm)
        self.scene = scene
        self.scheme = dataclasses.replace(scene.scheme)
        self.materials = scene.materials
        if restart is not None:
            self._resume(self._read_restart(restart, scene, comm), restart)
            return
        try:
            self._init_core(scene, scatter)
        except InputError as err:
            raise InputError(self._locate(str(err))) from None
        self._initial = self.stats()
        v = self.v
        self._momentum_scale = self._sum(np.sum(self.m * np.sqrt(np.sum(v * v, axis=0))))
        if self._momentum_scale == 0.0:  # at rest: from the energy, or (E0 <= 0) the sound speed
            energy = self._initial["energy"]
            self._momentum_scale = (math.sqrt(2.0 * self._initial["mass"] * energy) if energy > 0.0
                                    else self._sum(np.sum(self.m * self.cs)))

    def _sum(self, local):
        """A sum over the particles: this rank's, and with a communicator the ranks' in rank order."""
        if self.comm is None:
            return float(local)
        return float(sum(self.comm.allgather(float(local))))

    def _init_core(self, scene, scatter=False):
        """The library simulation of the scene, initialised: its settings, materials and
        particles (the library checks them all). MemoryError before anything large is
        allocated if the library's estimate and the scene's arrays exceed the free memory."""
        from .io.restart import initial_state_digests
        self.core = _core.Simulation(self._context, scene.geometry_code, scene.settings())
        for mat in self.materials:
            self.core.add_material(mat.params())
        n = scene.n
        if self.comm is not None and not scatter:
            from .parallel import share
            a, b = share(self.comm, scene)
            n = b - a
        if n > 0:  # the library's storage and the scene's arrays joined for it: x, v, m, rho, e or p, h, mat
            memory.check_fits(self.core.memory_estimate(n) + n * 8 * (2 * scene.dim + 5), n)
        if self.comm is None:
            data = scene.particles()
            self._initial_state = initial_state_digests(data)  # checked by a restart given a scene
        elif scatter:
            from .parallel import scatter_particles
            data, self._initial_state = scatter_particles(self.comm, scene)
        else:
            from .parallel import split_particles
            data, self._initial_state = split_particles(self.comm, scene)
        self.core.resize(data["x"].shape[0])
        names = ["x", "v", "m", "rho", "mat", "p" if data["from_pressure"] else "e"]
        if data["h"] is not None:
            names.append("h")
        for name in names:
            self.core.field(name)[...] = data[name].T
        self.core.init(data["from_pressure"])
        if self.comm is not None:  # a split run keeps its particle count, summed once
            self._n_all = self.comm.allreduce(self.core.n)

    def _configure(self, threads, progress, output, log, metadata, comm=None):
        """Check and keep the options shared by a new and a restarted simulation."""
        check_mode(progress)
        if threads is not None and (isinstance(threads, bool) or not isinstance(threads, (int, np.integer))
                                    or threads < 1):
            raise ValueError(f"threads = {threads!r} must be None or an integer >= 1")
        if not (log is None or log == "auto" or isinstance(log, (str, pathlib.Path))):
            raise ValueError(f"log = {log!r} must be 'auto', a path or None")
        if metadata is not None and not isinstance(metadata, dict):
            raise TypeError(f"metadata must be a dict, got {type(metadata).__name__}")
        self.progress = progress
        self.outputs = self._series(output, "output")
        self.log = log
        self.metadata = dict(metadata or {})
        self.restarted_from = None
        self._active = ()  # the output series of the run going on
        self._busy = BusyGuard("Simulation")
        self.comm = comm
        if comm is not None:
            from .parallel import check_comm
            check_comm(comm)
            if comm.rank != 0:  # rank 0 reports and logs for all
                self.progress, self.log = False, None
        self._context = _core.Context(None if comm is None else comm.py2f())
        self._context.threads = 0 if threads is None else int(threads)

    @staticmethod
    def _series(output, where):
        """A tuple of output series from None, one series or a sequence of them."""
        from .io.series import OutputSeries
        if output is None:
            return ()
        items = (output,) if isinstance(output, OutputSeries) else tuple(output)
        for item in items:
            if not isinstance(item, OutputSeries):
                raise TypeError(f"{where}: expected pycsph.io.Snapshots or Checkpoints, "
                                f"got {item!r:.80}")
        return items

    # ------------------------------------------------------------ restart
    @classmethod
    def restart(cls, path, threads=None, progress="auto", output=None, log="auto", scene=None,
                comm=None):
        """Continue a run from a checkpoint written by :meth:`checkpoint`.

        Parameters
        ----------
        path : str or Path
            The checkpoint file.
        threads, progress, output, log
            As for :class:`Simulation` (they are not part of the checkpoint).
        scene : Scene, optional
            The scene the run started from: checked against the checkpoint
            (particle count, settings, materials) and used to name the scene
            group of a particle in error messages.
        comm : mpi4py communicator, optional
            Continue split over its ranks (as :class:`Simulation`), on any
            number of ranks whatever the number that wrote the checkpoint:
            rank 0 reads the file and sends every rank a part of the
            particles. Every rank passes the same path.

        Returns
        -------
        Simulation
            At the checkpoint's time and step, with its scheme, materials
            and metadata; :meth:`run` continues bit for bit as the
            interrupted run would have (with the same outputs in simulated
            time, see :class:`pycsph.io.Checkpoints`). A checkpoint of a run
            with a communicator continues bit for bit with a communicator of
            any size; without one (or the other way round) the neighbour
            order differs and the run continues to round-off only (a
            CheckpointWarning says so; docs/parallel.md).

        Raises
        ------
        pycsph.io.CheckpointError
            The file is missing, truncated, corrupt or of another format;
            the message names it and the problem (on every rank).
        ValueError
            The scene is not the one the run started from; with ``comm``:
            the ranks name different files, or the checkpoint holds fewer
            particles than there are ranks (on every rank).
        """
        from .io import metadata as meta_io
        state = cls._read_restart(path, scene, comm)
        meta = state["meta"]
        self = cls.__new__(cls)
        self._configure(threads, progress, output, log, meta.get("metadata"), comm)
        self.scene = scene
        self.scheme = meta_io.scheme_from_record(meta["scheme"])
        self.materials = meta_io.materials_from_records(meta["materials"])
        self._resume(state, path)
        return self

    @staticmethod
    def _read_restart(path, scene, comm):
        """The checkpoint's state (this rank's part of it with comm), checked against scene."""
        from .io import checkpoint, restart as resume
        if comm is not None:
            from .parallel import check_comm, scatter_checkpoint
            check_comm(comm)
            return scatter_checkpoint(comm, path, scene)
        state = checkpoint.read_checkpoint(path)
        if scene is not None:
            resume.check_scene(scene, state["meta"], path)
        return state

    def _resume(self, state, path):
        from .io import restart as resume
        self.core = resume.resume_core(self._context, state, path)
        py = state["meta"]["python"]
        resume.check_order(py, self.comm is not None, path)
        if self.comm is not None:
            self._n_all = int(state["meta"]["n"])
        self._initial = dict(py["initial"], momentum=tuple(py["initial"]["momentum"]))
        self._momentum_scale = float(py["momentum_scale"])
        self._initial_state = py.get("initial_state")
        self.restarted_from = pathlib.Path(path)

    def checkpoint(self, path):
        """Write a checkpoint of the current state, from which :meth:`restart`
        continues bit for bit (see :mod:`pycsph.io.checkpoint`).

        The file is written under a temporary name and renamed, so it is
        complete or absent. Returns its Path. StateError if another thread
        is running the simulation (the state would be torn). In a split run
        every rank calls it (collective): rank 0 writes every particle, in id
        order.
        """
        from .io.checkpoint import write_checkpoint
        path = pathlib.Path(path)
        with self._busy("checkpoint()"):
            state = {"initial": self._initial, "momentum_scale": self._momentum_scale,
                     "initial_state": self._initial_state, "canonical": self.comm is not None,
                     "ranks": 1 if self.comm is None else self.comm.size,
                     "outputs": [s.describe(relative_to=path.parent) for s in self._active or self.outputs]}
            return pathlib.Path(write_checkpoint(self, path, python_state=state))

    def _locate(self, message):
        """The library's message, with the scene group of the particle it names."""
        match = re.search(r"\bparticles? (\d+)", message)
        if match and self.scene is not None:
            return f"{message} [{self.scene.describe_particle(int(match.group(1)))}]"
        return message

    def __repr__(self):
        return f"<pycsph.Simulation dim={self.dim} n={self.n} t={self.t:.6g} step={self.step}>"

    # ------------------------------------------------------------ state
    dim = property(lambda self: self.core.dim, doc="Dimension, 1, 2 or 3.")
    n = property(lambda self: self.core.n if self.comm is None else self._n_all,
                 doc="Number of particles (of all ranks; the field views hold the rank's own).")
    t = property(lambda self: self.core.clock()["t"], doc="Simulated time (s).")
    step = property(lambda self: self.core.clock()["step"], doc="Steps taken since the start.")

    def field(self, name):
        """View of a field by name: shape (n,) for scalars, (ncomp, n) otherwise;
        writable when ``field_info(name)["writable"]`` (see the class notes).

        Raises
        ------
        UnknownNameError
            No such field; the message lists the valid names.
        StateError
            The field exists but this scheme does not use it.
        """
        return self.core.field(name)

    def field_names(self):
        """Names of the fields this simulation's scheme uses."""
        return self.core.field_names()

    def field_info(self, name):
        """Units, description, shape, dtype and access of a field (dict)."""
        return self.core.field_info(name)

    x = property(lambda self: self.core.field("x"), doc="Positions (m), shape (dim, n).")
    v = property(lambda self: self.core.field("v"), doc="Velocities (m/s), shape (dim, n).")
    rho = property(lambda self: self.core.field("rho"), doc="Densities (kg/m^3), shape (n,), read-only.")
    p = property(lambda self: self.core.field("p"), doc="Pressures (Pa), shape (n,), read-only.")
    e = property(lambda self: self.core.field("e"), doc="Specific internal energies (J/kg), shape (n,).")
    m = property(lambda self: self.core.field("m"), doc="Masses (kg), shape (n,).")
    h = property(lambda self: self.core.field("h"),
                 doc="Smoothing lengths (m), shape (n,); writable with h_mode 'constant' only.")
    cs = property(lambda self: self.core.field("cs"), doc="Sound speeds (m/s), shape (n,), read-only.")
    id = property(lambda self: self.core.field("id"),
                  doc="Global particle ids (input order), shape (n,), read-only.")
    mat = property(lambda self: self.core.field("mat"), doc="Material ids, shape (n,).")

    def set_velocity(self, material, v):
        """Give the particles of a prescribed material a new velocity (m/s, dim numbers) from
        now on, keeping their internal energy: between runs, e.g. a piston that speeds up
        (``for t in times: sim.set_velocity("piston", (u(t),)); sim.run(t + dt)``).

        Parameters
        ----------
        material : Material, str or int
            A :class:`pycsph.Prescribed` material of the scene, its name, or its id.

        Raises
        ------
        UnknownNameError
            No material of the scene has that name.
        ValueError
            The material is not in the scene or not prescribed, or v has the wrong length
            or is not finite.
        """
        if isinstance(material, (int, np.integer)) and not isinstance(material, bool):
            mid = int(material)
        elif self.scene is not None and (isinstance(material, str) or material in self.scene.materials):
            mid = self.scene.material_id(material)
        else:
            raise ValueError(f"set_velocity: {material!r:.80} is not a material of this scene")
        values = np.asarray(v, dtype=float).reshape(-1)
        if values.shape != (self.dim,) or not np.all(np.isfinite(values)):
            raise ValueError(f"set_velocity: v = {v!r} must be {self.dim} finite numbers")
        self.core.set_velocity(mid, values)

    def stats(self):
        """Diagnostics of the current state.

        Returns
        -------
        dict
            ``t``, ``step``, ``dt`` (last step, 0 before the first),
            ``dt_limit`` (what set it: "cfl", "accel", "visc", "growth", "end",
            "user"; "none" before the first step), ``dt_particle`` (id of the
            limiting particle or -1), ``rebuilds``, ``pairs``, ``ghosts``,
            ``mass``, ``momentum`` (tuple), ``energy`` (sum m E, kinetic +
            internal), ``kinetic``, ``potential`` (sum -m g.x), ``work`` (done
            on the other particles by the prescribed ones since the start,
            :class:`pycsph.Prescribed`). The sums leave the prescribed
            particles out.
        """
        s = self.core.stats()
        if s["step"] == 0:
            s["dt"], s["dt_limit"], s["dt_particle"] = 0.0, "none", -1
        return s

    def drift(self, stats=None):
        """Conservation errors since the start.

        Returns
        -------
        dict
            ``momentum``: ``|P - P0|`` divided by ``sum m|v|`` at the start,
            or by ``sqrt(2 M E0)`` (M total mass, E0 initial energy) if
            everything started at rest, by ``sum m c_s`` if also E0 <= 0 (a
            compressed solid at p = 0 has e < 0); ``energy``:
            ``(E + W - A) - (E0 + W0)`` divided by ``|E0|``, with E = sum m E
            (kinetic + internal), W the potential energy of gravity and A the
            work of the prescribed particles (``stats()["work"]``). Both are
            NaN where the scale is zero. Walls, prescribed particles and
            gravity exchange momentum with the outside, so the momentum drift
            measures conservation only without them. In r-z only the
            axial (z) momentum is conserved: the radial one has the hoop force
            as a source and is left out.
        """
        s = self.stats() if stats is None else stats
        s0 = self._initial
        dp = np.subtract(s["momentum"], s0["momentum"])
        if self.core.config()["dim"] == _core.GEOMETRY_RZ:
            dp = dp[1:]
        scale_p = self._momentum_scale
        scale_e = s0["energy"]
        de = (s["energy"] + s["potential"] - s["work"]) - (s0["energy"] + s0["potential"] - s0.get("work", 0.0))
        return dict(momentum=math.hypot(*dp) / scale_p if scale_p > 0 else math.nan,
                    energy=de / abs(scale_e) if scale_e != 0 else math.nan)

    # ------------------------------------------------------------ running
    def _open_log(self, series):
        """The RunLog of a run, or None."""
        from .io.runlog import LOG_NAME, RunLog
        if self.log is None:
            return None
        if self.log != "auto":
            return RunLog(self.log)
        if not series:
            return None
        from .io.snapshots import Snapshots
        first = next((s for s in series if isinstance(s, Snapshots)), series[0])
        return RunLog(first.directory / LOG_NAME)

    def run(self, t_end, max_steps=None, dt_max=None, output=None):
        """Advance to time t_end, writing the outputs on the way.

        Parameters
        ----------
        t_end : float
            End time (s); the last step is shortened to land on it.
        max_steps : int, optional
            Stop after this many steps even if t_end is not reached.
        dt_max : float, optional
            Largest time step (s).
        output : series or list of series, optional
            Output of this run only, besides the simulation's ``output``.

        Returns
        -------
        dict
            :meth:`stats` at the end.

        Raises
        ------
        PhysicsError
            A run-time guard tripped; the state is the last good step
            (written by outputs with ``at_end``, and the error is logged).
        TypeError
            t_end or dt_max is not a number (a str is not).
        ValueError
            t_end is not finite or before the current time :attr:`t`;
            max_steps or dt_max out of range.
        InputError
            A field written since the last step (see :meth:`field`) holds
            a bad value; the message names the particle and the field.
        StateError
            Another thread is running this simulation or writing its
            checkpoint.

        Notes
        -----
        The library is called in chunks of steps sized to about 0.25 s of
        wall time, which refreshes the progress line and lets Ctrl-C
        interrupt between chunks; the result is the same as one call.
        Chunks also end on the output steps and times; a run stops exactly
        on each output time (the step landing there is shortened).

        A simulation runs in one thread at a time: :meth:`run` or
        :meth:`checkpoint` called from another thread while it runs raises
        StateError.
        """
        with self._busy("run()"):
            return self._run(t_end, max_steps, dt_max, output)

    def _run(self, t_end, max_steps, dt_max, output):
        t_end = _number("t_end", t_end)
        if not math.isfinite(t_end):
            raise ValueError(f"run: t_end = {t_end!r} must be finite")
        if t_end < self.t:
            raise ValueError(f"run: t_end = {t_end!r} is before the current time t = {self.t!r}; "
                             "a simulation only runs forward")
        if max_steps is not None and (isinstance(max_steps, bool) or
                                      not isinstance(max_steps, (int, np.integer)) or max_steps < 1):
            raise ValueError(f"run: max_steps = {max_steps!r} must be None or an integer >= 1")
        dt_cap = 0.0 if dt_max is None else _number("dt_max", dt_max)
        if dt_max is not None and not dt_cap > 0.0:
            raise ValueError(f"run: dt_max = {dt_max!r} must be None or > 0")
        series = self.outputs + self._series(output, "run: output")
        log = self._open_log(series)
        start = self.core.clock()
        report = RunReport(self.progress, sys.stderr, log, self.n, start["t"], t_end, start["step"],
                           max_steps)
        reason, error = "end", None
        self._active = series
        try:
            if log:
                log.header(self, t_end, max_steps, series, self.restarted_from)
            # the estimates read the fields (handing out mat marks it written: the library would
            # check every particle before the first step), so only where a line is shown
            lines, viscous = viscosity_lines(self) if report.shows_setup() else ([], False)
            for line in lines:  # on the terminal too in a scene with a viscous material
                (report.notice if viscous else report.event)(line)
            for s in series:
                s.bind(self, report.event)
                s.start(self)
            self._advance(t_end, max_steps, dt_cap, series, report)
        except (PhysicsError, InputError) as err:
            reason, error = "error", err
            raise
        except KeyboardInterrupt as err:
            reason, error = "interrupt", err
            raise
        finally:
            try:
                self._finish(series, reason, error, report, log)
            finally:
                self._active = ()
        return self.stats()

    def _advance(self, t_end, max_steps, dt_cap, series, report):
        """The loop of :meth:`run`: library calls in chunks, outputs when due."""
        left = max_steps
        chunk = 1
        while self.t < t_end and (left is None or left > 0):
            t_stop = min([t_end] + [s.next_time(self.t) for s in series])
            k = chunk if left is None else min(chunk, left)
            for s in series:
                to_next = s.steps_to_next(self.step)
                if to_next is not None:
                    k = min(k, to_next)
            if self.comm is not None:  # every rank the same call
                k = self.comm.bcast(k, root=0)
            step0, wall0 = self.step, time.perf_counter()
            try:
                self.core.advance(t_stop, k, dt_cap)
            except (PhysicsError, InputError) as err:  # a guard, or a bad value written to a field:
                raise type(err)(self._locate(str(err))) from None  # in a split run on every rank
            taken, wall = self.step - step0, time.perf_counter() - wall0
            if taken == 0:
                break
            if left is not None:
                left -= taken
            per_step = wall / taken
            chunk = max(1, min(4 * chunk, int(_CHUNK_SECONDS / per_step) if per_step > 0 else 4 * chunk))
            for s in series:
                s.after_advance(self)
            due = report.due() if self.comm is None else self.comm.bcast(report.due(), root=0)
            if due:  # a pass over the particles (on every rank): only when shown or logged
                stats = self.stats()
                report.update(stats, self.drift(stats))

    def _finish(self, series, reason, error, report, log):
        """End of a run: final outputs, report and log. A failed write propagates after a
        normal end; after an error or interruption it is logged and the first exception wins."""
        failure = None
        for s in series:
            try:
                s.finish(self, reason)
            except Exception as err:  # noqa: BLE001 - reported, re-raised below if nothing else is
                report.event(f"{s.kind} at the end of the run failed: {type(err).__name__}: {err}")
                failure = failure or err
        stats = self.stats()
        if reason == "interrupt":
            report.event(f"interrupted at t = {stats['t']:.9g}, step {stats['step']}")
        report.close(stats, self.drift(stats), error)
        if log:
            log.close()
        if failure is not None and error is None:
            raise failure
