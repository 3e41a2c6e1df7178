"""Bounds on the work one problem may cost, so no input can hang raysolve or exhaust the machine.

Four kinds of bound, each with its own one-line message (``docs/limits.md`` lists them all and
how to raise them):

* :func:`time_limit` — **CPU** seconds per problem (``RAYSOLVE_TIME_LIMIT``, 20 s). CPU time, not
  wall-clock time, so the same answer gets the same mark on an idle or a busy machine.
* :func:`memory_limit` — megabytes of address space per problem (``RAYSOLVE_MEMORY_LIMIT``).
* :func:`check_expression` — the size of one typed input (square roots, digits) checked on its
  tokens, before sympy is asked to do anything with it.
* :func:`check_render` — pixels × bounces × objects of a picture, before it is drawn.

Use the first two around any piece of work (a batch uses them per row)::

    with time_limit(10), memory_limit(512):
        solution = solve_text("sphere", ray=..., sphere=...)
"""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from typing import Any

from .errors import BudgetError, LimitError

#: CPU seconds one command may spend on one problem (``RAYSOLVE_TIME_LIMIT``; 0 turns it off).
DEFAULT_SECONDS = 20.0
ENV_VAR = "RAYSOLVE_TIME_LIMIT"
#: CPU seconds a whole command of many problems (a batch, a picture, a benchmark) may take
#: (``RAYSOLVE_COMMAND_LIMIT``); each problem in it still has its own limit.
COMMAND_SECONDS = 600.0
COMMAND_ENV_VAR = "RAYSOLVE_COMMAND_LIMIT"
#: megabytes of memory one problem may take beyond what raysolve holds when it starts it.
DEFAULT_MEGABYTES = 2048
MEMORY_ENV_VAR = "RAYSOLVE_MEMORY_LIMIT"
#: different square roots in one typed input (``RAYSOLVE_SURD_LIMIT``): the exact engine's cost
#: grows steeply with them (a sphere with 8 takes minutes).
MAX_DISTINCT_SURDS = 6
SURD_ENV_VAR = "RAYSOLVE_SURD_LIMIT"
MAX_SURDS = 16  # square roots in one input, the same one counted each time it is written
MAX_TOTAL_DIGITS = 160  # digits of all the numbers in one input (each number has at most 40)
#: pixels × (bounces + 1) × objects of one picture (``RAYSOLVE_RENDER_LIMIT``), about 15 s.
MAX_RENDER_WORK = 100_000_000
RENDER_ENV_VAR = "RAYSOLVE_RENDER_LIMIT"
MAX_PIXELS = 4096 * 1024  # 4 megapixels (2048x2048): the picture alone is 100 MB of floats
#: bytes of one working (``--working FILE`` or ``-``): about a thousand lines of steps
MAX_WORKING_BYTES = 100_000


#: what a limit variable may say for "no limit", besides 0 (any case)
NO_LIMIT_WORDS = frozenset({"0", "inf", "infinity", "none", "off", "no", "unlimited"})
#: CPU seconds (30 years) and megabytes (a petabyte) at or past which a limit is no limit: the
#: timer and the kernel cannot hold such numbers, and no run reaches them
FOREVER_SECONDS = 1e9
ALL_MEGABYTES = 2.0**30


def _setting(name: str, default: float) -> float:
    """A limit from the environment: a number ≥ 0, or 0 for no limit (``0``, ``inf``, ``none``,
    ``off``, ``unlimited``, or a number too big to reach); ``default`` when it is unset, empty,
    negative or not a number."""
    raw = os.environ.get(name, "").strip()
    if not raw:
        return default
    if raw.lower() in NO_LIMIT_WORDS:
        return 0.0
    try:
        value = float(raw)
    except ValueError:
        return default
    if value != value or value < 0:
        return default
    return 0.0 if value == float("inf") else value


def _no_limit(value: float, beyond: float) -> bool:
    return not 0 < value < beyond  # 0 or less, NaN, infinite or past ``beyond``: no limit


def default_seconds() -> float:
    """The CPU-time limit in force: ``RAYSOLVE_TIME_LIMIT`` (seconds; 0 turns it off) or 20 s."""
    return _setting(ENV_VAR, DEFAULT_SECONDS)


def default_command_seconds() -> float:
    """The CPU-time limit of a whole command: ``RAYSOLVE_COMMAND_LIMIT`` or 600 s."""
    return _setting(COMMAND_ENV_VAR, COMMAND_SECONDS)


def default_megabytes() -> float:
    """The memory limit in force: ``RAYSOLVE_MEMORY_LIMIT`` (MB; 0 turns it off) or 2048 MB."""
    return _setting(MEMORY_ENV_VAR, DEFAULT_MEGABYTES)


def _shown(value: float) -> str:
    return f"{value:g}"


# ----- CPU time ------------------------------------------------------------------------------


class TimeLimitError(BudgetError):
    """The work used more CPU time than its limit."""

    def __init__(self, seconds: float, what: str = "problem") -> None:
        self.seconds = seconds
        self.what = what
        said = (
            f"this {what} needed more than {_shown(seconds)} s of CPU time, so raysolve stopped it"
        )
        #: what happened, without the advice (a caller with its own way to raise the limit adds it)
        self.said = said
        if what == "command":
            super().__init__(f"{said} (raise {COMMAND_ENV_VAR} to allow more)")
        else:
            super().__init__(
                f"{said}; use smaller numbers or simpler expressions (or raise {ENV_VAR})"
            )


def available() -> bool:
    """Whether a time limit can act here (a CPU timer exists and this is the main thread)."""
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


class _Deadline:
    """One active limit: the process CPU time at which it ends, and how to describe it."""

    def __init__(self, seconds: float, what: str) -> None:
        self.seconds = seconds
        self.what = what
        self.ends = time.process_time() + seconds


_active: list[_Deadline] = []


def _on_timer(signum: int, frame: object) -> None:
    now = time.process_time()
    for deadline in _active:  # the outermost limit that has run out names the message
        if deadline.ends <= now + 1e-3:
            raise TimeLimitError(deadline.seconds, deadline.what)
    _arm()  # woken early (the timer counts all threads' CPU): wait for the nearest deadline


def _arm() -> None:
    """Set the profiling timer (it counts this process's CPU time) to the nearest deadline."""
    if not _active:
        signal.setitimer(signal.ITIMER_PROF, 0)
        return
    nearest = min(d.ends for d in _active)
    signal.setitimer(signal.ITIMER_PROF, max(nearest - time.process_time(), 1e-3))


@contextmanager
def time_limit(seconds: float | None = None, what: str = "problem") -> Iterator[None]:
    """Stop the work inside with :class:`TimeLimitError` once it has used ``seconds`` of CPU
    time (default: the limit in force; 0 or less: no limit). ``what`` names the work in the
    message. Limits nest: an inner limit never extends an outer one.

    The timer is ``ITIMER_PROF`` (SIGPROF), which counts this process's CPU time only, so a busy
    machine neither shortens nor lengthens the budget. It acts on the main thread of a system
    that has it; elsewhere it does nothing, and the input limits still apply.
    """
    if seconds is None:
        seconds = default_seconds()
    if _no_limit(seconds, FOREVER_SECONDS) or not available():
        yield
        return
    deadline = _Deadline(seconds, what)
    previous = signal.getsignal(signal.SIGPROF) if not _active else None
    if not _active:
        signal.signal(signal.SIGPROF, _on_timer)
    _active.append(deadline)
    _arm()
    try:
        yield
    finally:
        _active.remove(deadline)
        _arm()
        if not _active:
            signal.signal(signal.SIGPROF, previous or signal.SIG_DFL)


# ----- memory --------------------------------------------------------------------------------


class MemoryLimitError(BudgetError):
    """The work asked for more memory than its limit."""

    def __init__(self, megabytes: float, what: str = "problem") -> None:
        self.megabytes = megabytes
        self.what = what
        super().__init__(
            f"this {what} needed more than {_shown(megabytes)} MB of memory, so raysolve stopped "
            f"it (raise {MEMORY_ENV_VAR} to allow more)"
        )


def _address_space() -> int | None:
    """Bytes of address space this process has mapped now (None where it cannot be read)."""
    try:
        with open("/proc/self/statm", "rb") as f:
            return int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return None


@contextmanager
def memory_limit(megabytes: float | None = None, what: str = "problem") -> Iterator[None]:
    """Let the work inside map at most ``megabytes`` more memory (default: the limit in force;
    0: no limit); past it, allocation fails and :class:`MemoryLimitError` is raised instead.

    It sets the soft ``RLIMIT_AS`` for the duration and puts it back after, so it nests (an
    inner limit never extends an outer one) and works per row of a batch. Where ``RLIMIT_AS``
    or ``/proc`` is missing it does nothing.
    """
    if megabytes is None:
        megabytes = default_megabytes()
    try:
        import resource
    except ImportError:  # not a Unix
        resource = None  # type: ignore[assignment]
    now = _address_space()
    if (
        _no_limit(megabytes, ALL_MEGABYTES)
        or resource is None
        or now is None
        or not hasattr(resource, "RLIMIT_AS")
    ):
        yield
        return
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    own = now + int(megabytes * 2**20)
    cap = min([own] + [b for b in (soft, hard) if b != resource.RLIM_INFINITY])
    resource.setrlimit(resource.RLIMIT_AS, (cap, hard))
    failed = False
    try:
        yield
    except MemoryError:
        if cap < own:  # an outer limit is the tighter one: it names itself
            raise
        failed = True
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
    if failed:
        raise MemoryLimitError(megabytes, what)


@contextmanager
def budget(seconds: float | None = None, megabytes: float | None = None, what: str = "problem"):
    """:func:`time_limit` and :func:`memory_limit` together (the CLI runs each command so)."""
    with memory_limit(megabytes, what), time_limit(seconds, what):
        yield


# ----- the size of typed input ----------------------------------------------------------------


def _ordinal(n: int) -> str:
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def _radicand(tokens: list[Any], k: int) -> str:
    """The text of what the square root at ``tokens[k]`` is taken of (its next atom)."""
    j = k + 1
    while j < len(tokens) and tokens[j].kind == "op" and tokens[j].text in "+-":
        j += 1
    if j >= len(tokens):
        return ""
    if tokens[j].kind != "(":
        return tokens[j].text
    depth, parts = 0, []
    for tok in tokens[j:]:
        depth += {"(": 1, ")": -1}.get(tok.kind, 0)
        parts.append(tok.text)
        if depth == 0:
            break
    return "".join(parts)


def _is_surd(tok: Any) -> bool:
    return tok.kind == "sqrt" or (tok.kind == "name" and tok.text.lower() == "sqrt")


def check_expression(tokens: Iterable[Any]) -> None:
    """Refuse one input whose exact working would be too big, from its tokens alone (kind,
    text, pos): too many square roots, too many different ones, or too many digits.

    The parser calls this before it builds anything, so the limit is met in microseconds
    instead of after minutes of sympy (the cost of exact working grows steeply with the number
    of different surds: see docs/limits.md).
    """
    tokens = list(tokens)
    most_distinct = int(_setting(SURD_ENV_VAR, MAX_DISTINCT_SURDS)) or len(tokens)
    seen: dict[str, int] = {}
    surds = digits = 0
    for k, tok in enumerate(tokens):
        if tok.kind == "num":
            digits += sum(c.isdigit() for c in tok.text)
            if digits > MAX_TOTAL_DIGITS:
                raise LimitError(
                    f"the numbers in this input have more than {MAX_TOTAL_DIGITS} digits in all "
                    f"(the limit is passed at column {tok.pos + 1}); use fewer or shorter numbers"
                )
        elif _is_surd(tok):
            surds += 1
            if surds > MAX_SURDS:
                raise LimitError(
                    f"this input has more than {MAX_SURDS} square roots (the "
                    f"{_ordinal(MAX_SURDS + 1)} is at column {tok.pos + 1}); "
                    "exact working is kept to fewer"
                )
            seen.setdefault(_radicand(tokens, k).replace(" ", ""), tok.pos)
            if len(seen) > most_distinct:
                raise LimitError(
                    f"this input has more than {most_distinct} different square roots (the "
                    f"{_ordinal(most_distinct + 1)} is at column {tok.pos + 1}); exact working "
                    f"with so many takes too long (raise {SURD_ENV_VAR} to allow more)"
                )


# ----- pictures --------------------------------------------------------------------------------


def check_render(scene: Any, size: tuple[int, int]) -> None:
    """Refuse a picture too big to draw within the budget: more than :data:`MAX_PIXELS` pixels,
    or pixels × (max_bounces + 1) × objects over ``RAYSOLVE_RENDER_LIMIT`` (100 million)."""
    w, h = size
    if w * h > MAX_PIXELS:
        raise LimitError(
            f"a {w}x{h} picture has {w * h:,} pixels; raysolve draws at most {MAX_PIXELS:,} "
            "(2048x2048): choose a smaller --size"
        )
    objects = len(scene.primitives)
    work = w * h * (scene.max_bounces + 1) * objects
    most = _setting(RENDER_ENV_VAR, MAX_RENDER_WORK) or work
    if work > most:
        raise LimitError(
            f"drawing {w}x{h} pixels with {objects} objects and max_bounces = "
            f"{scene.max_bounces} is {work:,} ray tests, more than the {int(most):,} allowed: "
            f"choose a smaller --size or fewer bounces (or raise {RENDER_ENV_VAR})"
        )


def counted_render(counts: Any, scene: Any, size: tuple[int, int]) -> Any:
    """``counts`` (the tracer's Counter) made to stop the drawing once the ray tests actually
    made pass ``RAYSOLVE_RENDER_LIMIT``: each split at glass (Fresnel) is a ray more than
    :func:`check_render` foresees, so only counting them as they are traced bounds the work."""
    most = _setting(RENDER_ENV_VAR, MAX_RENDER_WORK)
    if not most:
        return counts
    w, h = size

    class Counted(type(counts)):  # type: ignore[misc, valid-type]
        def __setitem__(self, key: Any, value: Any) -> None:
            if key == "intersection" and value > most:
                raise LimitError(
                    f"drawing {w}x{h} pixels stopped after {int(most):,} ray tests: the rays "
                    f"split at glass and bounce (max_bounces = {scene.max_bounces}) more than "
                    f"pixels x bounces x objects foresaw; choose a smaller --size or fewer "
                    f"bounces (or raise {RENDER_ENV_VAR})"
                )
            super().__setitem__(key, value)

    return Counted(counts)


__all__ = [
    "DEFAULT_MEGABYTES",
    "DEFAULT_SECONDS",
    "COMMAND_ENV_VAR",
    "COMMAND_SECONDS",
    "ENV_VAR",
    "MAX_DISTINCT_SURDS",
    "MAX_PIXELS",
    "MAX_RENDER_WORK",
    "MAX_SURDS",
    "MAX_WORKING_BYTES",
    "MAX_TOTAL_DIGITS",
    "MEMORY_ENV_VAR",
    "MemoryLimitError",
    "TimeLimitError",
    "available",
    "budget",
    "check_expression",
    "check_render",
    "counted_render",
    "default_command_seconds",
    "default_megabytes",
    "default_seconds",
    "memory_limit",
    "time_limit",
]
