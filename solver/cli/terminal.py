"""The terminal size raysolve trusts (issue 26): COLUMNS and LINES when they are sane numbers,
80 and 25 when they are 0, garbage or absurd. Apart from :mod:`solver.cli.streams` and
:mod:`solver.cli.consoles` so that both read it and neither imports the other at load."""

from __future__ import annotations

import os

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
