"""A progress bar on stderr for the long commands (``generate --all``, ``check --batch``,
``render``; bench uses rich's own, its tasks nested, with the same rule): shown only when
stderr is a terminal and the output is not JSON, so piped output, files and ``--json`` stay
clean."""

from __future__ import annotations

import sys
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING, Protocol

from .terminal import taken_for_terminal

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
    known = taken_for_terminal(sys.stderr)
    if known is not None:
        return known
    from rich.console import Console

    return Console(stderr=True).is_terminal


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
