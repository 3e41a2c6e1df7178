"""Every error raysolve raises on purpose: one family, so the CLI can print one line and exit 2."""

from __future__ import annotations


class RaysolveError(ValueError):
    """Base of raysolve's own errors; ``str(err)`` is the one-line message a student sees."""


class GeometryError(RaysolveError):
    """An entity that cannot exist: zero direction, zero normal, r² ≤ 0, a flat box…"""


class ParseError(RaysolveError):
    """Text that does not parse. Knows the text and the 0-based column of the problem."""

    def __init__(self, message: str, text: str = "", column: int | None = None, hint: str = ""):
        self.message = message
        self.text = text
        self.column = column
        self.hint = hint
        super().__init__(self.one_line())

    def one_line(self) -> str:
        where = f" at column {self.column + 1}" if self.column is not None and self.text else ""
        hint = f"; {self.hint}" if self.hint else ""
        return f"{self.message}{where}{hint}"

    def caret(self) -> str:
        """Two lines: the text, and a caret under the offending column ('' when unknown)."""
        if self.column is None or not self.text:
            return ""
        return f"  {self.text}\n  {' ' * self.column}^"


class LimitError(RaysolveError):
    """Input that would make the engine work too hard (huge numbers, deep nesting, time)."""
