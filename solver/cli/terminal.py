"""The terminal size raysolve trusts (issue 26): COLUMNS and LINES when they are sane numbers,
80 and 25 when they are 0, garbage or absurd. Apart from :mod:`solver.cli.streams` and
:mod:`solver.cli.consoles` so that both read it and neither imports the other at load."""

from __future__ import annotations

import builtins
import os
import sys

#: the terminal size when COLUMNS or LINES is 0, not a number or absurd (issue 26)
FALLBACK_WIDTH, FALLBACK_HEIGHT, MOST_COLUMNS = 80, 25, 4096


def _size(name: str, fallback: int) -> int | None:
    """COLUMNS or LINES when it is a sane number; ``fallback`` when it is set but 0, garbage or
    absurd (rich would print nothing at width 0); None when unset (rich asks the terminal)."""
    raw = os.environ.get(name)
    if raw is None:
        return None
    raw = raw.strip()
    if raw.isascii() and raw.isdigit() and 0 < int(raw) <= MOST_COLUMNS:
        return int(raw)
    return fallback


def sane_size() -> None:
    """Set COLUMNS and LINES to 80 and 25 where they are 0, garbage or absurd, for the consoles
    raysolve does not make itself (typer's help)."""
    for name, fallback in (("COLUMNS", FALLBACK_WIDTH), ("LINES", FALLBACK_HEIGHT)):
        size = _size(name, fallback)
        if size is not None and os.environ.get(name) != str(size):
            os.environ[name] = str(size)


def taken_for_terminal(stream) -> bool | None:
    """Whether rich takes ``stream`` for a terminal (its ``Console.is_terminal``), decided as rich
    decides it but without loading rich: IDLE is not one; TTY_COMPATIBLE=0 is not and 1 is; else
    FORCE_COLOR set is one unless empty; else ``isatty()``. None inside IPython or Jupyter, where
    rich looks further (its notebook test)."""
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
    stream = getattr(stream, "rich_proxied_file", stream)
    isatty = getattr(stream, "isatty", None)
    try:
        return False if isatty is None else bool(isatty())
    except ValueError:  # a closed stream
        return False


def piped_width() -> int | None:
    """The width a raysolve console has when standard output is no terminal, or None when rich
    would take it for one or decides it another way (:func:`taken_for_terminal`; Windows; no
    stdout). The width is then COLUMNS when it is set (sane, or 80: see :func:`_size`), else the
    size of whichever of stdin, stdout and stderr is a terminal, else 80.
    """
    if os.name == "nt" or sys.stdout is None or taken_for_terminal(sys.stdout) is not False:
        return None
    width = _size("COLUMNS", FALLBACK_WIDTH)
    if width is not None:
        return width
    for fd in (0, 1, 2):
        try:
            width = os.get_terminal_size(fd).columns
        except (AttributeError, ValueError, OSError):
            continue
        break
    return width or FALLBACK_WIDTH
