"""Reading a scene file's data with every error at its line: :class:`SceneError`, the reader
that finds where each table and key is (tomllib reports no positions, so a small scan of the
text does), and :func:`check_shape`, which bounds the TOML before tomllib reads it (tomllib
recurses once per level of nesting, and its cost grows with the square of a key's parts).
"""

from __future__ import annotations

import difflib
import re
from typing import Any

import sympy as sp

from ..core.exact import sign
from ..core.vector import Vec3
from ..errors import RaysolveError
from ..parse import MAX_DIGITS, parse_number, parse_vector

MAX_SCENE_BYTES = 256 * 1024  # a scene of 1000 objects is about 100 KB
MAX_TOML_DEPTH = 10  # arrays and inline tables inside each other (a scene needs 3)
MAX_KEY_PARTS = 8  # parts of one dotted key, a.b.c (a scene needs 3: material.glass.ior)


class SceneError(RaysolveError):
    """A scene file that cannot be used: says the file, the line and what is wrong."""

    def __init__(self, source: str, line: int | None, message: str):
        self.source, self.line, self.message = source, line, message
        where = f"{source}:{line}" if line else source
        super().__init__(f"{where}: {message}")


def scene_text(data: bytes, source: str) -> str:
    """A scene file's text: UTF-8, with the byte-order mark some editors write dropped; a text
    in another encoding (Latin-1, Windows-1252) is said to be one, with the line of its first
    such byte, and a binary file (with a NUL byte) is not text at all."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        if b"\x00" in data:
            raise SceneError(source, None, "this is not a text file (a scene is TOML)") from None
        line = data[: err.start].count(b"\n") + 1
        raise SceneError(
            source,
            line,
            f"this text is not UTF-8 (byte 0x{data[err.start]:02X}): save the file as UTF-8, "
            "which TOML requires",
        ) from None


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
        found = self.where.get((table, index, key))
        if found is None and key is not None:  # a key that is a table of its own: [key.x]
            name = f"{table}.{key}" if table else key
            found = min(
                (n for (t, _, k), n in self.where.items() if k is None and _under(t, name)),
                default=None,
            )
        return found or self.where.get((table, index, None))


def _under(table: str, name: str) -> bool:
    """Whether the table header ``table`` is ``name`` or inside it (material.glass in material)."""
    return table == name or table.startswith(name + ".")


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
                close = difflib.get_close_matches(key, sorted(allowed), n=1, cutoff=0.6)
                guess = f"did you mean {close[0]!r}? " if close else ""
                raise self.fail(
                    f"{what} has no setting {key!r} ({guess}it takes {known})", table, index, key
                )

    def one_of(self, data: dict, keys: tuple[str, str], table: str, index=None) -> str:
        """The key of ``keys`` that ``data`` uses (colour or color): both at once is an error."""
        a, b = keys
        if a in data and b in data:
            raise self.fail(f"give {a} or {b}, not both", table, index, b)
        return b if b in data else a

    def parsed(self, fn, value: Any, what: str, table: str, index=None, key=None):
        """``fn(value)`` for a string, with a parse or geometry error put at its line; a point
        or vector may also be an array of three numbers, [3, 5, 5]."""
        if fn is parse_vector and isinstance(value, list):
            return self.vector(value, what, table, index, key)
        if not isinstance(value, str):
            example = (
                '"(1, 0, 0)" or [1, 0, 0]' if fn is parse_vector else 'a string, e.g. "(1, 0, 0)"'
            )
            raise self.fail(f"{what} must be written as {example}", table, index, key)
        try:
            return fn(value)
        except RaysolveError as err:
            raise self.fail(f"{what} {value!r}: {err}", table, index, key) from None

    def vector(self, value: list, what: str, table: str, index=None, key=None) -> Vec3:
        """[3, 5, 5] or ["1/2", 0, "√2"]: three numbers, each read as :meth:`number` reads it."""
        if len(value) != 3:
            raise self.fail(
                f"{what} has {len(value)} numbers; a point or vector has 3, such as [3, 5, 5]",
                table,
                index,
                key,
            )
        return Vec3(*(self.number(v, what, table, index, key) for v in value))

    def number(self, value: Any, what: str, table: str, index=None, key=None) -> sp.Expr:
        """A TOML number (read through the parser from its digits, with the parser's limits:
        0.8 is 4/5, and 1e308 is refused as it would be typed) or a string such as "1/√2"."""
        if isinstance(value, bool):
            raise self.fail(f"{what} must be a number, not {str(value).lower()}", table, index, key)
        if isinstance(value, float):
            if value != value or value in (float("inf"), float("-inf")):
                raise self.fail(f"{what} must be a finite number, not {value}", table, index, key)
            text = repr(value)
        elif isinstance(value, int):
            text = str(value)
        elif not isinstance(value, str):
            raise self.fail(f'{what} must be a number such as 0.5 or "1/2"', table, index, key)
        else:
            return self.parsed(parse_number, value, what, table, index, key)
        try:
            return parse_number(text)
        except RaysolveError as err:
            raise self.fail(f"{what} {text}: {err}", table, index, key) from None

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

    def a_share(self, parts: tuple, kind: str, table: str, index=None, key=None) -> None:
        """Refuse a mirror's or glass's colour with a part above 1: it is the share of the light
        that goes on, and more than all of it would make the light grow at every bounce (a
        mirror of colour 5 in front of another took every bounce, and 2 GB, to draw)."""
        over = next((c for c in parts if sign(c - 1) > 0), None)
        if over is not None:
            raise self.fail(
                f"a {kind}'s colour is the share of light it passes on, each part from 0 to 1, "
                f"not {over}",
                table,
                index,
                key,
            )


def _make(r: _Reader, cls, args: list, where: tuple):
    try:
        return cls(*args)
    except RaysolveError as err:
        raise r.fail(str(err), *where) from None


def check_shape(source: str, text: str) -> None:
    """Refuse TOML that would make tomllib itself work too hard, before it reads a byte:
    arrays and tables nested more than :data:`MAX_TOML_DEPTH` deep, or a dotted key of more
    than :data:`MAX_KEY_PARTS` parts. Strings and comments are skipped as TOML defines them."""
    depth = dots = 0
    line, i, n = 1, 0, len(text)
    while i < n:
        c = text[i]
        if c == "\n":
            line, dots, i = line + 1, 0, i + 1
            continue
        if c == "#":
            end = text.find("\n", i)
            i = n if end < 0 else end
            continue
        if c in "\"'":
            end = _string_end(text, i)
            line += text.count("\n", i, end)
            i = end
            continue
        if c in "[{":
            depth += 1
            if depth > MAX_TOML_DEPTH:
                raise SceneError(
                    source,
                    line,
                    f"arrays or tables are nested more than {MAX_TOML_DEPTH} deep here; "
                    "a scene needs 3 at most",
                )
        elif c in "]}":
            depth = max(depth - 1, 0)
        elif c == ".":
            dots += 1
            if dots >= MAX_KEY_PARTS:
                raise SceneError(
                    source,
                    line,
                    f"a key here has more than {MAX_KEY_PARTS} parts (a.b.c…); a scene's keys "
                    "have 3 at most, such as material.glass.ior",
                )
        if c in "[]{}=,":
            dots = 0
        i += 1


def too_many_digits(source: str, text: str) -> SceneError:
    """The error of a scene that tomllib cannot read because an integer in it has more digits
    than Python converts (4300): on the line of its longest run of digits."""
    best = max(re.finditer(r"[0-9][0-9_]*", text), key=lambda m: len(m[0]), default=None)
    line = text.count("\n", 0, best.start()) + 1 if best else None
    digits = sum(c.isdigit() for c in best[0]) if best else 0
    return SceneError(
        source, line, f"a number here has {digits} digits; raysolve allows at most {MAX_DIGITS}"
    )


def _string_end(text: str, i: int) -> int:
    """The index just past the TOML string that starts at ``text[i]`` (a quote)."""
    quote = text[i]
    triple = text.startswith(quote * 3, i)
    close = quote * 3 if triple else quote
    j = i + len(close)
    while j < len(text):
        c = text[j]
        if c == "\\" and quote == '"':
            j += 2
            continue
        if not triple and c == "\n":
            return j  # an unclosed string: tomllib will say so
        if text.startswith(close, j):
            j += len(close)
            extra = 0
            while triple and extra < 2 and j < len(text) and text[j] == quote:
                j, extra = j + 1, extra + 1  # """a"""" ends with the last three quotes
            return j
        j += 1
    return j
