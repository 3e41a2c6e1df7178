"""Reading a scene file's data with every error at its line: :class:`SceneError`, and the
reader that finds where each table and key is (tomllib reports no positions, so a small scan of
the text does).
"""

from __future__ import annotations

import re
from fractions import Fraction
from typing import Any

import sympy as sp

from ..core.exact import sign
from ..core.vector import exact
from ..errors import RaysolveError
from ..parse import parse_number, parse_vector


class SceneError(RaysolveError):
    """A scene file that cannot be used: says the file, the line and what is wrong."""

    def __init__(self, source: str, line: int | None, message: str):
        self.source, self.line, self.message = source, line, message
        where = f"{source}:{line}" if line else source
        super().__init__(f"{where}: {message}")


class _Lines:
    """Where each table and key is in the text: (table, index, key) → 1-based line."""

    _ARRAY = re.compile(r"^\s*\[\[\s*([^\]\s]+)\s*\]\]")
    _TABLE = re.compile(r"^\s*\[\s*([^\]\s]+)\s*\]")
    _KEY = re.compile(r"^\s*([A-Za-z0-9_-]+|\"[^\"]*\")\s*=")

    def __init__(self, text: str):
        self.where: dict[tuple[str, int | None, str | None], int] = {}
        counts: dict[str, int] = {}
        table: tuple[str, int | None] = ("", None)
        for n, line in enumerate(text.splitlines(), start=1):
            if m := self._ARRAY.match(line):
                name = m[1]
                counts[name] = counts.get(name, -1) + 1
                table = (name, counts[name])
                self.where.setdefault((*table, None), n)
            elif m := self._TABLE.match(line):
                table = (m[1].replace('"', ""), None)
                self.where.setdefault((*table, None), n)
            elif m := self._KEY.match(line):
                self.where.setdefault((*table, m[1].strip('"')), n)

    def line(self, table: str = "", index: int | None = None, key: str | None = None) -> int | None:
        return self.where.get((table, index, key)) or self.where.get((table, index, None))


class _Reader:
    """Reads one file's data, raising :class:`SceneError` at the right line."""

    def __init__(self, source: str, text: str):
        self.source = source
        self.lines = _Lines(text)

    def fail(self, message: str, table: str = "", index: int | None = None, key: str | None = None):
        return SceneError(self.source, self.lines.line(table, index, key), message)

    def check_keys(self, data: dict, allowed: set[str], what: str, table: str, index=None) -> None:
        for key in data:
            if key not in allowed:
                known = ", ".join(sorted(allowed))
                raise self.fail(
                    f"{what} has no setting {key!r} (it takes {known})", table, index, key
                )

    def parsed(self, fn, value: Any, what: str, table: str, index=None, key=None):
        """``fn(value)`` for a string, with a parse or geometry error put at its line."""
        if not isinstance(value, str):
            raise self.fail(
                f'{what} must be written as a string, e.g. "(1, 0, 0)"', table, index, key
            )
        try:
            return fn(value)
        except RaysolveError as err:
            raise self.fail(f"{what} {value!r}: {err}", table, index, key) from None

    def number(self, value: Any, what: str, table: str, index=None, key=None) -> sp.Expr:
        if isinstance(value, bool):
            raise self.fail(f"{what} must be a number, not {str(value).lower()}", table, index, key)
        if isinstance(value, int):
            return sp.Integer(value)
        if isinstance(value, float):
            if value != value or value in (float("inf"), float("-inf")):
                raise self.fail(f"{what} must be a finite number, not {value}", table, index, key)
            return exact(Fraction(repr(value)))  # 0.8 as the student typed it: 4/5
        return self.parsed(parse_number, value, what, table, index, key)

    def colour(self, value: Any, what: str, table: str, index=None, key=None):
        if isinstance(value, str):
            vec = self.parsed(parse_vector, value, what, table, index, key)
            parts = tuple(vec)
        elif isinstance(value, list) and len(value) == 3:
            parts = tuple(self.number(v, what, table, index, key) for v in value)
        else:
            raise self.fail(
                f"{what} must be three numbers such as [0.8, 0.2, 0.2]", table, index, key
            )
        if any(sign(c) < 0 for c in parts):
            raise self.fail(f"{what} cannot have a negative part", table, index, key)
        return parts


def _make(r: _Reader, cls, args: list, where: tuple):
    try:
        return cls(*args)
    except RaysolveError as err:
        raise r.fail(str(err), *where) from None
