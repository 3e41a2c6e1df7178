"""A box's pair of faces on one axis written as a range: ``0 ≤ x ≤ 5`` (or with <, or both > /
≥), or ``x ∈ [0, 5]`` / ``x in [0, 5]`` (a closed interval: square brackets only)."""

from __future__ import annotations

import re
from collections.abc import Callable

import sympy as sp

from ..core.vector import AXES
from .expr import Parser

_RANGE_HINT = "write each pair of faces as a ≤ x ≤ b"
_MEMBER_HINT = "write each pair of faces as x ∈ [a, b] or a ≤ x ≤ b"
_MEMBER = ("in", "∈")

Scalar = Callable[[Parser, str], sp.Expr]


def is_range(p: Parser) -> bool:
    """Whether the box's text is written as ranges (an inequality, or an axis ∈ …)."""
    kinds = {tok.kind for tok in p.tokens}
    return "rel" in kinds or any(
        tok.kind == "name" and tok.text.lower() in _MEMBER for tok in p.tokens
    )


def box_range(p: Parser, scalar: Scalar) -> list[tuple[int, sp.Expr, int]]:
    """One range → the two faces (axis, value, column): ``0 ≤ x ≤ 5`` or ``x ∈ [0, 5]``."""
    start = p.peek()
    axis_name = start.kind == "name" and start.text in AXES
    if axis_name and p.at_word_at(1, *_MEMBER):
        return _member(p, scalar)
    if axis_name and p.peek(1).kind == "rel":
        raise p.error(
            f"a range needs two bounds, as in 0 ≤ {start.text} ≤ 5",
            start,
            _RANGE_HINT,
        )
    low = scalar(p, "a bound of the box")
    first = p.accept("rel")
    axis_tok = p.peek()
    if first is None or axis_tok.kind != "name" or axis_tok.text not in AXES:
        raise p.error("expected a range such as 0 ≤ x ≤ 5", start, _RANGE_HINT)
    p.advance()
    second = p.accept("rel")
    if second is None:
        raise p.error(
            f"expected a second bound, as in 0 ≤ {axis_tok.text} ≤ 5",
            hint=_RANGE_HINT,
        )
    if (first.text[0] == "<") != (second.text[0] == "<"):
        raise p.error(
            f"the two inequalities point opposite ways ('{p.source(first)}' and "
            f"'{p.source(second)}')",
            second,
            f"write a range as a ≤ {axis_tok.text} ≤ b",
        )
    high = scalar(p, "a bound of the box")
    axis = AXES.index(axis_tok.text)
    return [(axis, low, start.pos), (axis, high, start.pos)]


def _member(p: Parser, scalar: Scalar) -> list[tuple[int, sp.Expr, int]]:
    """``x ∈ [0, 5]``: the faces x = 0 and x = 5."""
    axis_tok = p.advance()
    p.advance()  # ∈ or in
    name = axis_tok.text
    _bracket(p, "(", "[", f"expected a closed interval such as {name} ∈ [0, 5] but found {{}}")
    low = scalar(p, "a bound of the box")
    if not p.accept(","):
        raise p.error(f"expected ',' between the bounds, as in {name} ∈ [0, 5]", hint=_MEMBER_HINT)
    high = scalar(p, "a bound of the box")
    _bracket(
        p, ")", "]", f"expected ']' to close the interval, as in {name} ∈ [0, 5], but found {{}}"
    )
    axis = AXES.index(name)
    return [(axis, low, axis_tok.pos), (axis, high, axis_tok.pos)]


def _bracket(p: Parser, kind: str, text: str, message: str) -> None:
    """Take the square bracket ``text`` (a token of ``kind``), or refuse with ``message``
    naming the token found instead (only a closed interval is a pair of faces)."""
    found = p.peek()
    if found.kind != kind or found.text != text:
        raise p.error(message.format(found), found, _MEMBER_HINT)
    p.advance()


#: one axis's two faces as 'x = 0, 2' (a value, a comma, a value), the axes parted by ';'
_PAIR = r"\s*([xyzXYZ])\s*=\s*([^,;=]+?)\s*,\s*([^,;=]+?)\s*"
_PAIRED = re.compile(rf"{_PAIR};{_PAIR};{_PAIR};?\s*\Z")


def paired_faces(text: str) -> str | None:
    """'x = 0, 2; y = 0, 2; z = 0, 2' (each axis once) as the six faces 'x = 0, x = 2, y = 0, …'
    the box's reader reads, or None when ``text`` is not written so."""
    m = _PAIRED.match(text)
    if m is None or len({m[k].lower() for k in (1, 4, 7)}) != 3:
        return None
    return ", ".join(f"{m[k]} = {m[k + j]}" for k in (1, 4, 7) for j in (1, 2))
