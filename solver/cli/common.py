"""What every command shares: its output options, printing a solution, and one-line errors."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from functools import wraps
from typing import Annotated, Any

import typer
from rich.console import Console

from ..errors import ParseError, RaysolveError
from ..limits import time_limit

JsonOpt = Annotated[
    bool, typer.Option("--json", help="Print one JSON object instead of the working.")
]
PlainOpt = Annotated[
    bool, typer.Option("--plain", help="ASCII only and no colour (also when NO_COLOR is set).")
]

state = {"debug": False}


def console(plain: bool = False) -> Console:
    """Standard output; ``plain``: no colour and no styles at all (NO_COLOR is honoured too)."""
    if plain:
        return Console(color_system=None, highlight=False, emoji=False)
    return Console(highlight=False, emoji=False)


def err_console() -> Console:
    return Console(stderr=True, highlight=False, emoji=False)


def print_json(obj: Any) -> None:
    sys.stdout.write(json.dumps(obj, indent=2, ensure_ascii=False) + "\n")


def fail(message: str, detail: str = "") -> typer.Exit:
    """Print ``raysolve: error: message`` (and an optional caret display) to stderr; exit 2."""
    out = err_console()
    out.print(f"raysolve: error: {message}", markup=False, soft_wrap=True)
    if detail:
        out.print(detail, markup=False, soft_wrap=True)
    return typer.Exit(2)


def _caret(err: BaseException) -> str:
    while err is not None and not isinstance(err, ParseError):
        err = getattr(err, "error", None)
    return err.caret() if isinstance(err, ParseError) else ""


def friendly(fn: Callable | None = None, *, seconds: float | None = None) -> Callable:
    """Turn raysolve's own errors into one clear line on stderr and exit code 2.

    The command runs under :func:`~solver.limits.time_limit` (``seconds``; default the limit in
    force, 20 s or ``RAYSOLVE_TIME_LIMIT``), so no typed problem can hang it. A command that
    works through many problems (a batch, a picture) passes ``seconds=0`` and limits each one.
    Use as ``@friendly`` or ``@friendly(seconds=0)``.
    """
    if fn is None:
        return lambda f: friendly(f, seconds=seconds)

    @wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            with time_limit(seconds):
                return fn(*args, **kwargs)
        except RaysolveError as err:
            raise fail(str(err), _caret(err)) from None
        except (typer.Exit, typer.Abort, KeyboardInterrupt):
            raise
        except Exception as err:  # a bug: say so plainly, keep the traceback for --debug
            if state["debug"]:
                raise
            raise fail(
                f"internal error ({type(err).__name__}: {err}); run with --debug for the details"
            ) from None

    return wrapper
