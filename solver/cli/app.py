"""The console script ``raysolve`` (:func:`main`), and the typer app it runs (``app``).

Start-up is most of a command's cost (issue 24), so :func:`main` does three things besides
running the app (:mod:`solver.cli.commands`, loaded here only when it is needed):

- ``raysolve --version`` prints the version without loading typer at all, and ``exercise
  list`` is listed without it (:mod:`solver.cli.quick`);
- a command that solves loads sympy first, with the cyclic garbage collector off, and then
  freezes what it loaded (``gc.freeze``): the collections during the run no longer walk the
  million objects of sympy's modules, which only the end of the process frees;
- once the command has finished, every output flushed and every ``finally`` run (so no
  temporary file is left: :mod:`solver.fileout`), the process leaves at once with the
  command's exit status (``os._exit``), without the interpreter's teardown, which freed those
  objects one by one (a third of a solving command's time). Where that would lose anything —
  an output that cannot be flushed, another thread still running, an exit that is not a number
  — it leaves the ordinary way instead.
"""

from __future__ import annotations

import os
import sys
from typing import Any

from .. import __version__
from .helptext import wants_help


def __getattr__(name: str) -> Any:
    """``app`` (and the rest of :mod:`solver.cli.commands`) on first use."""
    if name.startswith("__"):
        raise AttributeError(name)
    from . import commands

    try:
        return getattr(commands, name)
    except AttributeError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None


#: the Ctrl-C signals received: a KeyboardInterrupt that lands inside a library's bare
#: ``except:`` (some optional imports are guarded so) is lost, so the flag is looked at again
_interrupts: list[int] = []


def _interrupt(signum: int, frame: object) -> None:
    """Ctrl-C: as Python's own handler (a KeyboardInterrupt), and remembered."""
    _interrupts.append(signum)
    raise KeyboardInterrupt


def _honour_interrupt() -> None:
    """Stop now if a Ctrl-C came and was swallowed on its way (the caller prints the line)."""
    if _interrupts:
        raise KeyboardInterrupt


def _terminate(signum: int, frame: object) -> None:
    """SIGTERM and SIGHUP end the run as Ctrl-C does: by an exception, so every ``finally``
    runs and no temporary file is left behind."""
    raise SystemExit(128 + signum)


def _solves(args: list[str]) -> bool:
    """Whether this run will do sympy's work: a command, not help, the version, the list of
    exercises or shell completion (which load no sympy)."""
    if wants_help(args) or any(k.startswith("_") and k.endswith("_COMPLETE") for k in os.environ):
        return False
    words = [a for a in args if not a.startswith("-")]
    return bool(words) and words[:2] != ["exercise", "list"]


#: the young generation's size for a command that solves (Python's default is 700): a plane
#: solve makes about 18,000 objects, which at 700 took 26 collections (1–3 % of the command); a
#: run is short, and a batch or a picture still collects, every 20,000 new objects
GC_YOUNG = 20_000


def _load_frozen() -> None:
    """Import sympy and the commands with the collector off (:func:`main` turned it off at its
    start), then move everything loaded so far out of its reach (the objects of modules live
    until the process ends anyway)."""
    import gc

    from .lean import imported_then_frozen, leave_out_tensors

    with imported_then_frozen(always=True):
        import sympy  # noqa: F401

        leave_out_tensors()  # what sympy's Add would load on its first use, 30 ms

        from . import commands

        words = [a for a in sys.argv[1:] if not a.startswith("-")]
        if words and words[0] in commands.HOMES:  # the command's own module, frozen too
            commands.registered(commands.HOMES[words[0]])
    gc.set_threshold(GC_YOUNG, *gc.get_threshold()[1:])


def _flushed() -> bool:
    """Flush standard output and error; False if either cannot be (a closed pipe…), in which
    case the ordinary exit reports it as it always has."""
    for stream in (sys.stdout, sys.stderr):
        if stream is None:
            continue
        try:
            stream.flush()
        except (OSError, ValueError):
            return False
    return True


def _leave(code: object) -> None:
    """End the process now with exit status ``code``, if nothing can be lost by skipping the
    interpreter's teardown; otherwise return, and the caller leaves the ordinary way."""
    if code is None:
        code = 0
    if not isinstance(code, int) or isinstance(code, bool):
        return  # sys.exit("message") prints the message: the ordinary way
    threading = sys.modules.get("threading")
    if threading is not None and threading.active_count() > 1:
        return  # a thread still at work: the ordinary exit waits for it
    import atexit

    atexit._run_exitfuncs()  # what the teardown would have run (weakref finalizers among them)
    if code == 0:
        _honour_interrupt()  # a Ctrl-C a library swallowed: not a run that went well
    if not _flushed():
        return
    os._exit(code & 0xFF)


def _version() -> bool:
    """``raysolve --version``, printed as typer prints it; False if stdout would not take it."""
    if sys.stdout is None:
        return False
    try:
        sys.stdout.write(f"raysolve {__version__}\n")
    except (OSError, ValueError):
        return False
    return True


def main() -> None:
    """The console script ``raysolve``."""
    args = sys.argv[1:]
    solves = _solves(args)
    if not solves:  # solver.cli.main turned the collector off while the modules load (they
        import gc  # would only walk them: 13 collections a run); a solving run keeps it off

        gc.enable()  # until they are frozen (_load_frozen)
    import signal

    for name in ("SIGTERM", "SIGHUP"):
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), _terminate)
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, _interrupt)
    if args == ["--version"] and _version():
        _leave(0)
        return
    from . import quick

    code = quick.run(args)  # `exercise list`, without typer
    if code is None and wants_help(args):
        from .helpmodel import show

        code = show(args)  # typer's help, replayed without typer
    if code is not None:
        _leave(code)
        sys.exit(code)
    if solves:
        _load_frozen()
    from .commands import app

    _honour_interrupt()

    try:
        app()
    except SystemExit as done:
        _leave(done.code)
        raise
    _leave(0)
