"""A progress bar on stderr for the long commands (``generate --all``, ``check --batch``; render
and bench use rich's own with the same rule): shown only when stderr is a terminal and the output
is not JSON, so piped output, files and ``--json`` stay clean."""

from __future__ import annotations

import builtins
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:  # rich loads with the first bar, not with this module (issue 24)
    from rich.text import Text


class Done(Protocol):
    def __call__(self, done: int, total: int | None = None) -> None: ...


def _nothing(done: int, total: int | None = None) -> None:
    """Where no bar shows."""


def shows(quiet: bool = False) -> bool:
    """True when a progress bar would show: stderr is a terminal and nothing asked for quiet."""
    if quiet:
        return False
    known = _stderr_terminal()
    if known is not None:
        return known
    from rich.console import Console

    return Console(stderr=True).is_terminal


def _stderr_terminal() -> bool | None:
    """Whether rich takes standard error for a terminal (``Console(stderr=True).is_terminal``),
    decided as rich decides it but without loading rich: IDLE is not one; TTY_COMPATIBLE=0 is
    not and 1 is; else FORCE_COLOR set is one unless empty; else ``isatty()``. None inside
    IPython or Jupyter, where rich looks further (its notebook test)."""
    if getattr(sys.stdin, "__module__", "").startswith("idlelib"):
        return False
    if hasattr(builtins, "get_ipython"):
        return None
    tty = os.environ.get("TTY_COMPATIBLE", "")
    if tty in ("0", "1"):
        return tty == "1"
    force = os.environ.get("FORCE_COLOR")
    if force is not None:
        return force != ""
    stream = getattr(sys.stderr, "rich_proxied_file", sys.stderr)
    isatty = getattr(stream, "isatty", None)
    try:
        return False if isatty is None else bool(isatty())
    except ValueError:  # a closed stream
        return False


@contextmanager
def progress(what: str, total: int | None, unit: str, quiet: bool = False) -> Iterator[Done]:
    """``with progress("checking", rows, "answers") as done: … done(n)``: n of ``total`` done
    (``done(n, total)`` when the total is known only once the work has begun).

    The bar is transient (it is gone when the work ends) and, where it would not show, ``done``
    does nothing.
    """
    if total == 0 or not shows(quiet):
        yield _nothing
        return
    from rich.console import Console
    from rich.progress import BarColumn, Progress, ProgressColumn, TextColumn, TimeElapsedColumn
    from rich.text import Text

    class Count(ProgressColumn):
        """``3/10 answers``, or ``3 answers`` while the total is not known (never ``3/None``)."""

        def render(self, task) -> Text:
            done = f"{task.completed:g}"
            total = f"/{task.total:g}" if task.total is not None else ""
            return Text(f"{done}{total} {unit}")

    with Progress(
        TextColumn(what),
        BarColumn(),
        Count(),
        TimeElapsedColumn(),
        console=Console(stderr=True),
        transient=True,
    ) as bar:
        task = bar.add_task(what, total=total)

        def done(n: int, total: int | None = None) -> None:
            bar.update(task, completed=n, **({"total": total} if total is not None else {}))

        yield done
