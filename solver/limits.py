"""A bound on the time one problem or one answer may take, so typed input can never hang raysolve.

The input limits (length, digits, exponents, nesting depth, surds in surds) live in
:mod:`solver.parse`; this module adds the one they cannot give: wall-clock time. Use
:func:`time_limit` around any piece of work::

    with time_limit(10):
        solution = solve_text("sphere", ray=..., sphere=...)

When the time runs out the work is interrupted with a :class:`~solver.errors.LimitError`
("this problem took longer than 10 s …"). It uses ``signal.setitimer`` (SIGALRM), so it acts
only on the main thread of a process on a system that has it; elsewhere it does nothing, and the
input limits still apply. Limits nest: an inner limit never extends an outer one.
"""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

from .errors import LimitError

#: Seconds one command may take on one problem (``RAYSOLVE_TIME_LIMIT`` overrides it).
DEFAULT_SECONDS = 20.0
ENV_VAR = "RAYSOLVE_TIME_LIMIT"


class TimeLimitError(LimitError):
    """The work took longer than its time limit."""

    def __init__(self, seconds: float, what: str = "problem") -> None:
        self.seconds = seconds
        self.what = what
        super().__init__(
            f"this {what} took longer than {_shown(seconds)} s, so raysolve stopped it; "
            "use smaller numbers or simpler expressions"
        )


def _shown(seconds: float) -> str:
    return f"{seconds:g}"


def default_seconds() -> float:
    """The time limit in force: ``RAYSOLVE_TIME_LIMIT`` (seconds; 0 turns it off) or 20 s."""
    raw = os.environ.get(ENV_VAR, "").strip()
    if not raw:
        return DEFAULT_SECONDS
    try:
        value = float(raw)
    except ValueError:
        return DEFAULT_SECONDS
    return value if value >= 0 and value == value else DEFAULT_SECONDS


def available() -> bool:
    """Whether a time limit can act here (SIGALRM exists and this is the main thread)."""
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


class _Deadline:
    """One active limit: when it ends, and how to describe it."""

    def __init__(self, seconds: float, what: str) -> None:
        self.seconds = seconds
        self.what = what
        self.ends = time.monotonic() + seconds


_active: list[_Deadline] = []


def _on_alarm(signum: int, frame: object) -> None:
    now = time.monotonic()
    for deadline in _active:  # the outermost limit that has run out names the message
        if deadline.ends <= now + 1e-3:
            raise TimeLimitError(deadline.seconds, deadline.what)
    _arm()  # woken early (an outer timer was re-armed): wait for the nearest deadline


def _arm() -> None:
    if not _active:
        signal.setitimer(signal.ITIMER_REAL, 0)
        return
    nearest = min(d.ends for d in _active)
    signal.setitimer(signal.ITIMER_REAL, max(nearest - time.monotonic(), 1e-3))


@contextmanager
def time_limit(seconds: float | None = None, what: str = "problem") -> Iterator[None]:
    """Stop the work inside with :class:`TimeLimitError` after ``seconds`` (default: the
    limit in force; 0 or less: no limit). ``what`` names the work in the message."""
    if seconds is None:
        seconds = default_seconds()
    if seconds <= 0 or not available():
        yield
        return
    deadline = _Deadline(seconds, what)
    previous = signal.getsignal(signal.SIGALRM) if not _active else None
    if not _active:
        signal.signal(signal.SIGALRM, _on_alarm)
    _active.append(deadline)
    _arm()
    try:
        yield
    finally:
        _active.remove(deadline)
        _arm()
        if not _active:
            signal.signal(signal.SIGALRM, previous or signal.SIG_DFL)


__all__ = [
    "DEFAULT_SECONDS",
    "ENV_VAR",
    "TimeLimitError",
    "available",
    "default_seconds",
    "time_limit",
]
