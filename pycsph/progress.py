"""Progress of a run: a live status line on a terminal, messages, and lines for a log.

Modes (the ``progress`` argument of :class:`pycsph.Simulation`):

``"auto"``
    the live line when stderr is a terminal (default);
``True``
    the live line always;
``False`` or ``"quiet"``
    nothing on the terminal (the run log, if any, is still written);
``"verbose"``
    the live line (plain lines every ``interval`` seconds when stderr is not
    a terminal) and a message for each file written and at the end.

A :class:`Span` in place of a mode keeps one live line across several runs
(a case that stops on the way to sample its state).
"""

import math
import time

__all__ = ["MODES", "ProgressLine", "RunReport", "Span", "format_duration", "check_mode"]

#: Accepted values of the ``progress`` argument.
MODES = ("auto", True, False, "quiet", "verbose")


def check_mode(mode):
    """The mode if it is one of :data:`MODES` or a :class:`Span`, else ValueError."""
    if isinstance(mode, Span):
        return mode
    if not any(mode is m or (isinstance(m, str) and mode == m) for m in MODES):
        raise ValueError(f"progress = {mode!r} must be 'auto', True, False, 'quiet' or 'verbose'")
    return mode


def _isatty(stream):
    isatty = getattr(stream, "isatty", None)
    return bool(isatty and isatty())


def format_duration(seconds):
    """Seconds as H:MM:SS (or M:SS under an hour); "--" when unknown."""
    if seconds is None or not math.isfinite(seconds) or seconds < 0:
        return "--"
    s = int(round(seconds))
    h, rest = divmod(s, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class ProgressLine:
    """One status line on a text stream, rewritten with a carriage return.

    Shows the step, t / t_end, the time step and what limits it, particle-steps
    per second, the estimated time to completion and the momentum and energy
    drift. Updates are throttled to ``interval`` seconds; :meth:`close`
    writes the final state and a newline.

    Parameters
    ----------
    stream : text stream
        Where to write, usually ``sys.stderr``.
    n : int
        Number of particles (for the particle-steps rate).
    t_start, t_end : float
        Simulated time at the start and the end of the run.
    step_start : int
        Step count at the start of the run.
    max_steps : int or None
        Step budget of the run, if any (for the ETA).
    interval : float
        Smallest wall time between two updates, in seconds.
    """

    def __init__(self, stream, n, t_start, t_end, step_start, max_steps=None, interval=0.25):
        self.stream = stream
        self.n = n
        self.t_start, self.t_end = t_start, t_end
        self.step_start = step_start
        self.max_steps = max_steps
        self.interval = interval
        self.wall_start = time.perf_counter()
        self._last = -math.inf
        self._width = 0
        self._line = ""

    def text(self, stats, drift, wall):
        """The status line for the given stats, drift and elapsed wall time."""
        steps = stats["step"] - self.step_start
        rate = self.n * steps / wall if wall > 0 else math.nan
        done = stats["t"] - self.t_start
        etas = []  # the run ends at t_end or after max_steps, whichever comes first
        if done > 0:
            etas.append((self.t_end - stats["t"]) * wall / done)
        if self.max_steps and steps > 0:
            etas.append((self.max_steps - steps) * wall / steps)
        eta = min(etas) if etas else None
        return (f"step {stats['step']}  t {stats['t']:.4e}/{self.t_end:.4e}  "
                f"dt {stats['dt']:.3e} ({stats['dt_limit']})  {rate:.3g} particle-steps/s  "
                f"ETA {format_duration(eta)}  drift p {drift['momentum']:.1e} E {drift['energy']:+.1e}")

    def update(self, stats, drift, final=False):
        """Rewrite the line, unless the last update is less than ``interval`` ago."""
        now = time.perf_counter()
        if not final and now - self._last < self.interval:
            return
        self._last = now
        line = self.text(stats, drift, now - self.wall_start)
        pad = " " * max(0, self._width - len(line))
        self._width = len(line)
        self._line = line
        self.stream.write("\r" + line + pad)
        self.stream.flush()

    def message(self, text):
        """Write a line of text above the status line (which is redrawn)."""
        if self._width:
            self.stream.write("\r" + " " * self._width + "\r")
        self.stream.write(text + "\n")
        if self._line:
            self.stream.write(self._line)
        self.stream.flush()

    def close(self, stats, drift):
        """Write the final state and end the line."""
        self.update(stats, drift, final=True)
        self.stream.write("\n")
        self.stream.flush()


class Span:
    """Progress of one run made of several ``Simulation.run`` calls: a progress mode that
    keeps one live line, from t_start to t_end, across the calls.

    Set it as the simulation's ``progress`` for the calls and :meth:`close` it after the
    last (``pycsph.cases.sampled_run``). The terminal shows what ``mode`` shows for one run;
    the run log still gets a section per call.

    Parameters
    ----------
    mode : one of :data:`MODES`
    stream : text stream
        The terminal stream, usually ``sys.stderr``.
    n, t_start, t_end, step_start
        As for :class:`ProgressLine`, for the whole run.
    """

    def __init__(self, mode, stream, n, t_start, t_end, step_start):
        check_mode(mode)
        if isinstance(mode, Span):
            raise ValueError("a Span cannot hold another Span")
        self.mode, self.stream = mode, stream
        self.verbose = mode == "verbose"
        self.line = ProgressLine(stream, n, t_start, t_end, step_start) \
            if _live(mode, _isatty(stream)) else None
        self._text = ProgressLine(stream, n, t_start, t_end, step_start)

    def close(self, stats, drift):
        """The end of the whole run: the final line (verbose: the final state and wall time)."""
        if self.line:
            self.line.close(stats, drift)
        if self.verbose:
            if not self.line:
                self.stream.write(f"final: {self._text.text(stats, drift, self._elapsed())}\n")
            self.stream.write(f"wall time {format_duration(self._elapsed())}\n")
            self.stream.flush()

    def _elapsed(self):
        return time.perf_counter() - self._text.wall_start


def _live(mode, tty):
    """Whether a mode shows the live line on a stream (tty: it is a terminal)."""
    return mode is True or (mode == "auto" and tty) or (mode == "verbose" and tty)


class RunReport:
    """Everything a run reports while it goes: terminal output by mode, and the log.

    Parameters
    ----------
    mode : one of :data:`MODES`, or a :class:`Span` (its live line, which this run does
        not end, and its mode)
    stream : text stream
        The terminal stream, usually ``sys.stderr``.
    log : object with a ``write(text)`` method, or None
        The run log (:class:`pycsph.io.runlog.RunLog`); it gets a progress
        line every ``log_interval`` seconds, every event and the end.
    n, t_start, t_end, step_start, max_steps
        As for :class:`ProgressLine`.
    log_interval : float
        Wall time between two progress lines in the log (and on a verbose
        non-terminal stream), in seconds.
    """

    def __init__(self, mode, stream, log, n, t_start, t_end, step_start, max_steps=None,
                 log_interval=10.0):
        check_mode(mode)
        self.span = mode if isinstance(mode, Span) else None
        mode = self.span.mode if self.span else mode
        self.stream, self.log = stream, log
        self.verbose = mode == "verbose"
        tty = _isatty(stream)
        if self.span:
            self.line = self.span.line
        else:
            self.line = ProgressLine(stream, n, t_start, t_end, step_start, max_steps) \
                if _live(mode, tty) else None
        self._text = ProgressLine(stream, n, t_start, t_end, step_start, max_steps)
        self._plain = self.verbose and not tty
        self.log_interval = log_interval
        self._last_log = time.perf_counter()

    def _elapsed(self):
        return time.perf_counter() - self._text.wall_start

    def due(self):
        """Whether :meth:`update` would show or write anything now (the caller may skip
        gathering the diagnostics otherwise)."""
        return self.line is not None or time.perf_counter() - self._last_log >= self.log_interval

    def update(self, stats, drift):
        """After a chunk of steps: refresh the live line; a log line when the interval is up."""
        if self.line:
            self.line.update(stats, drift)
        now = time.perf_counter()
        if now - self._last_log >= self.log_interval:
            self._last_log = now
            text = self._text.text(stats, drift, self._elapsed())
            if self.log:
                self.log.write(text)
            if self._plain:
                self.stream.write(text + "\n")
                self.stream.flush()

    def notice(self, text):
        """A fact of the run's setup (e.g. the numerical viscosity estimate): to the log, and to
        the terminal when it shows the live line or is verbose."""
        if self.log:
            self.log.write(text)
        if self.line:
            self.line.message(text)
        elif self.verbose:
            self.stream.write(text + "\n")
            self.stream.flush()

    def shows_setup(self):
        """Whether notice or event lines reach anything (a log, the live line or a verbose
        terminal): where none does, the run start does not compute them (they read fields)."""
        return bool(self.log or self.line or self.verbose)

    def event(self, text):
        """Something happened (a file written): to the log, and to the terminal if verbose."""
        if self.log:
            self.log.write(text)
        if self.verbose:
            if self.line:
                self.line.message(text)
            else:
                self.stream.write(text + "\n")
                self.stream.flush()

    def close(self, stats, drift, error=None):
        """The end of the run: the final line, the error if any (a span's line stays open)."""
        if self.line and self.span:
            self.line.update(stats, drift, final=True)
        elif self.line:
            self.line.close(stats, drift)
        text = self._text.text(stats, drift, self._elapsed())
        wall = format_duration(self._elapsed())
        if self.log:
            self.log.write(f"final: {text}")
            self.log.write(f"wall time {wall}; mass {stats['mass']:.17g}, energy "
                           f"{stats['energy']:.17g}, momentum {tuple(stats['momentum'])}, "
                           f"rebuilds {stats['rebuilds']}")
            if error is not None:
                self.log.write(f"error: {type(error).__name__}: {error}")
        if self.verbose and not self.span:
            if not self.line:
                self.stream.write(f"final: {text}\n")
            self.stream.write(f"wall time {wall}" + (f"; stopped: {error}" if error else "") + "\n")
            self.stream.flush()
