"""One time limit after another on the same CPU timer, as a batch's rows take them
(:func:`solver.limits.time_limit` is one limit, its handler put in and taken out each time)."""

from __future__ import annotations

import signal
from typing import Any

from . import limits
from .limits import FOREVER_SECONDS, _active, _arm, _Deadline, _no_limit, _on_timer


class Limits:
    """:func:`~solver.limits.time_limit` for many pieces of work one after another: the timer's
    handler is put in once for them all (``with Limits("answer") as each``), and each piece is
    limited by ``each.start(seconds)`` … ``each.stop()``, which give it its own full deadline as
    a ``time_limit(seconds, what)`` around it would: the same error, the same nesting under an
    outer limit (which a piece never extends), no limit for 0 or less, none off the main
    thread. Between the pieces only an outer limit acts."""

    def __init__(self, what: str = "problem") -> None:
        self.what = what
        self.on = False  # whether the timer acts here (the main thread of a system that has it)
        self.installed = False
        self.previous: Any = None
        self.deadline: _Deadline | None = None

    def __enter__(self) -> Limits:
        self.on = limits.available()
        return self

    def start(self, seconds: float | None = None) -> None:
        """Limit the work from now on to ``seconds`` of CPU time (default: the limit in force)."""
        if seconds is None:
            seconds = limits.default_seconds()
        self.stop()
        if not self.on or _no_limit(seconds, FOREVER_SECONDS):
            return
        if not _active and not self.installed:  # no limit's handler in: ours, once
            self.previous = signal.getsignal(signal.SIGPROF)
            signal.signal(signal.SIGPROF, _on_timer)
            self.installed = True
        self.deadline = _Deadline(seconds, self.what)
        _active.append(self.deadline)
        _arm()

    def stop(self) -> None:
        """The piece started last is done: its limit is off. (Its deadline is let go only once
        it is out of the list, so a limit that runs out while it stops is taken out by the
        next ``start`` or the end.)"""
        deadline = self.deadline
        if deadline is None:
            return
        if deadline in _active:
            _active.remove(deadline)
        self.deadline = None
        _arm()

    def __exit__(self, *exc: object) -> None:
        self.stop()
        if self.installed and not _active:
            signal.signal(signal.SIGPROF, self.previous or signal.SIG_DFL)
        self.installed = False


__all__ = ["Limits"]
