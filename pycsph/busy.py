"""One thread at a time: the guard that makes a Simulation used from a second thread fail
clearly instead of corrupting its state (the library releases the GIL while it steps)."""

import contextlib
import threading

from .errors import StateError

__all__ = ["BusyGuard"]


class BusyGuard:
    """Marks an object busy for the duration of a ``with guard("what"):`` block.

    The thread holding it may enter again (a run writes checkpoints through the
    same methods); another thread gets :class:`~pycsph.StateError` naming what
    is going on, at once (it does not wait: a second run of the same simulation
    is a bug of the caller, not a queue).
    """

    def __init__(self, owner):
        self._owner = owner
        self._lock = threading.Lock()
        self._thread = None
        self._what = None

    @contextlib.contextmanager
    def __call__(self, what):
        me = threading.get_ident()
        if self._thread == me:  # re-entered by the thread that holds it
            yield
            return
        if not self._lock.acquire(blocking=False):
            raise StateError(f"{self._owner}: {what} called while {self._what} is under way in another "
                             "thread; use a simulation from one thread at a time")
        self._thread, self._what = me, what
        try:
            yield
        finally:
            self._thread = self._what = None
            self._lock.release()
