"""A plane written as the notes' n·P = d: ``(1, 1, 1)·P = 6``, ``(1, 1, 1)·(x, y, z) = 6``,
``P·(1, 1, 1) = 6``, or ``n·P = 6`` with ``n = (1, 1, 1)`` beside it (before or after, parted by
a comma, a semicolon, 'with', 'where' or 'and'). P is the point (x, y, z) of the plane. Only
the form is found here; the plane's reader reads the normal and d (:func:`..objects.parse_plane`).
"""

from __future__ import annotations

import re

#: the point P of the plane: the letter P (or P⃗), or (x, y, z)
_POINT = r"(?:P|\(\s*x\s*,\s*y\s*,\s*z\s*\))"
_DOT = r"\s*[·.*]\s*"
_SEP = r"\s*(?:[,;]|\b(?:with|where|and)\b)\s*"
#: n·P = d (or P·n = d), the n a letter
_NAMED = re.compile(r"(?:n" + _DOT + _POINT + "|" + _POINT + _DOT + r"n)\s*=\s*(?P<d>[^,;=]+?)")
_GIVEN = re.compile(r"n\s*=\s*(?P<n>\(.*\))")


def dot_form(text: str) -> tuple[tuple[str, int], tuple[str, int]] | None:
    """((the normal's text, its column), (d's text, its column)) of a plane written n·P = d,
    or None when it is not written so."""
    if not any(c in text for c in "·.*"):
        return None
    return _written(text)


def _written(text: str) -> tuple[tuple[str, int], tuple[str, int]] | None:
    """((the normal's text, its column), (d's text, its column)), or None."""
    stripped = text.strip()
    lead = len(text) - len(text.lstrip())
    vector = _bracket(stripped)
    if vector is not None:  # (1, 1, 1)·P = d
        m = re.compile(_DOT + _POINT + r"\s*=\s*(?P<d>.+)\Z").match(stripped, len(vector))
        if m:
            return (vector, lead), (m["d"], lead + m.start("d"))
    m = re.compile(_POINT + _DOT).match(stripped)
    if m:  # P·(1, 1, 1) = d
        vector = _bracket(stripped[m.end() :])
        if vector is not None:
            rest = re.compile(r"\s*=\s*(?P<d>.+)\Z").match(stripped, m.end() + len(vector))
            if rest:
                return (vector, lead + m.end()), (rest["d"], lead + rest.start("d"))
    for first, second in ((_NAMED, _GIVEN), (_GIVEN, _NAMED)):  # n·P = d with n = (…)
        pattern = re.compile(first.pattern + _SEP + second.pattern + r"\Z")
        m = pattern.fullmatch(stripped)
        if m and _bracket(m["n"]) == m["n"]:
            return (m["n"], lead + m.start("n")), (m["d"], lead + m.start("d"))
    return None


def _bracket(text: str) -> str | None:
    """The bracketed group ``text`` starts with, '(' to its matching ')', or None."""
    if not text.startswith("("):
        return None
    depth = 0
    for k, c in enumerate(text):
        depth += {"(": 1, ")": -1}.get(c, 0)
        if depth == 0:
            return text[: k + 1]
    return None
