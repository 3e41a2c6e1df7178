"""``raysolve exercise list``, answered without typer (issue 24).

Python's start-up and typer's import are most of what listing the catalogue costs, so
:func:`solver.cli.app.main` asks :func:`run` first: the exact command lines ``exercise list``,
with ``--plain`` or ``--json`` or both, are answered here by :func:`exercise_list`, the same
function the typer command calls, so the two cannot print differently; an error ends as the
typer command ends (:func:`solver.cli.common.ended`), and any other command line
is left to typer. What this path does not do is run the listing under the time and memory
budget (:func:`solver.limits.budget`): it reads the catalogue's files and nothing a user typed.
"""

from __future__ import annotations

import os
import sys

from .streams import state

#: the options ``exercise list`` takes here; any other word goes to typer
LIST_OPTIONS = frozenset({"--plain", "--json"})


def exercise_list(json: bool, plain: bool) -> None:
    """Print every example and exercise of the notes with its id: a table, or JSON."""
    from .. import catalogue
    from .streams import console, print_json

    items = list(catalogue.catalogue().values())
    if json:
        print_json(
            [
                {
                    "id": e.id,
                    "kind": e.kind,
                    "section": e.section,
                    "title": e.title,
                    "errata": len(e.errata),
                }
                for e in items
            ]
        )
        return
    from rich.table import Table

    table = Table("id", "§", "what", "errata", box=None, header_style="bold")
    for e in items:
        table.add_row(e.id, e.section, e.title, str(len(e.errata)) if e.errata else "")
    console(plain).print(table)


def _ours(args: list[str]) -> bool:
    if args[:2] != ["exercise", "list"] or not set(args[2:]) <= LIST_OPTIONS:
        return False
    if sys.stdout is None:  # typer's path says why nothing can be printed
        return False
    return not any(k.startswith("_") and k.endswith("_COMPLETE") for k in os.environ)


def run(args: list[str]) -> int | None:
    """The exit status of the command line ``args`` if it was answered here, else None."""
    if not _ours(args):
        return None
    state["json"], state["printed"] = "--json" in args, False  # as the command's own wrapper
    try:
        exercise_list("--json" in args, "--plain" in args)
    except (Exception, SystemExit) as err:  # as the typer command ends (loaded only now)
        from .common import ended

        return ended(err)
    try:
        sys.stdout.flush()
    except (OSError, ValueError):  # as the typer command's end does
        from .common import _flushed

        return _flushed(0)
    return 0
