"""Named parts of an answer (``t``, ``point``, ``roots``, ``entry_faces`` …): how to read each
from text, how to take each from a Solution, and when two are the same. Used by the catalogue's
golden tests and by the answer checker."""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

import sympy as sp

from . import parse, problems
from .core.crossings import Line
from .core.exact import T, sign
from .core.results import Solution
from .core.shapes.sphere_working import quadratic
from .core.vector import AXES, Vec3
from .errors import ParseError

WORDS = {
    "front",
    "behind",
    "hit",
    "touch",
    "miss",
    "two",
    "tangent",
    "none",
    "parallel",
    "contained",
    "along",
    "outside",
}


def split_top(text: str) -> list[str]:
    """Split at commas that are not inside brackets: '(1, 2, 3), (4, 5, 6)' → two parts."""
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(text):
        if ch in "([":
            depth += 1
        elif ch in ")]":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts if p.strip()]


def _word(text: str) -> str:
    word = text.strip().lower()
    if word not in WORDS:
        raise ParseError(f"expected one of {', '.join(sorted(WORDS))}, not {text!r}", text, 0)
    return word


def _faces(text: str) -> frozenset[tuple[int, sp.Expr]]:
    out = set()
    for part in split_top(text):
        m = re.fullmatch(r"\s*([xyz])\s*=\s*(.+)", part)
        if not m:
            raise ParseError(f"expected a face such as 'x = 5', not {part!r}", part, 0)
        out.add((AXES.index(m.group(1)), parse.parse_number(m.group(2))))
    return frozenset(out)


def _numbers(text: str) -> list[sp.Expr]:
    return sorted((parse.parse_number(p) for p in split_top(text)), key=lambda v: float(v))


def _points(text: str) -> list[Vec3]:
    return [parse.parse_vector(p) for p in split_top(text)]


def _point_or_none(text: str) -> Vec3 | str:
    return "none" if text.strip().lower() == "none" else parse.parse_vector(text)


READERS: dict[str, Callable[[str], Any]] = {
    "t": parse.parse_number,
    "n_dot_v": parse.parse_number,
    "n_dot_l": parse.parse_number,
    "normal_divisor": parse.parse_number,
    "entry_t": parse.parse_number,
    "exit_t": parse.parse_number,
    "side": _word,
    "status": _word,
    "point": parse.parse_vector,
    "entry": parse.parse_vector,
    "exit": parse.parse_vector,
    "direction": parse.parse_vector,
    "start": parse.parse_vector,
    "normal": parse.parse_vector,
    "unit_normal": parse.parse_vector,
    "light": parse.parse_vector,
    "reflected": parse.parse_vector,
    "first": _point_or_none,
    "roots": _numbers,
    "points": _points,
    "entry_faces": _faces,
    "exit_faces": _faces,
    "facing": _faces,
    "quadratic": lambda text: parse.parse_expression(text, variables=("t",)),
}


def read(name: str, text: str) -> Any:
    """The value of answer part ``name`` written as ``text`` (parsed safely, never evaluated)."""
    return READERS[name](text)


def _faceset(faces) -> frozenset[tuple[int, sp.Expr]]:
    return frozenset((f.axis, f.value) for f in faces)


def expected(solution: Solution, name: str) -> Any:
    """Answer part ``name`` as the engine found it."""
    r, p = solution.result, solution.problem
    hit = getattr(r, "hit", None)
    form = problems.of(solution.kind).answer  # a reflection is solved again only for a root

    table: dict[str, Callable[[], Any]] = {
        "t": lambda: hit.t,
        "point": lambda: hit.point,
        "side": lambda: r.side,
        "n_dot_v": lambda: r.n_dot_v,
        "status": lambda: getattr(r, "status", None) or _LINE_STATUS[r.crossings.line],
        "entry_t": lambda: r.entry.t,
        "exit_t": lambda: r.exit.t,
        "entry": lambda: r.entry.point,
        "exit": lambda: r.exit.point,
        "entry_faces": lambda: _faceset(r.entry.faces),
        "exit_faces": lambda: _faceset(r.exit.faces),
        "facing": lambda: _faceset(p["box"].faces_ahead(p["ray"])),
        "direction": lambda: p["ray"].direction,
        "start": lambda: p["ray"].origin,
        "roots": lambda: [h.t for h in form.roots(solution)],
        "points": lambda: [h.point for h in form.roots(solution)],
        "first": lambda: _first(form.first(solution)),
        "quadratic": lambda: _poly(quadratic(p["ray"], p["sphere"])),
        "normal": lambda: r.normal,
        "unit_normal": lambda: r.unit_normal,
        "light": lambda: r.light,
        "n_dot_l": lambda: r.n_dot_l,
        "reflected": lambda: r.reflected,
        "normal_divisor": lambda: p["sphere"].radius,
    }
    return table[name]()


#: the status of a result record that has none of its own (a shape's added with its crossings
#: alone): the line's, as the built-in shapes' records say it
_LINE_STATUS = {
    Line.MEETS: "hit",
    Line.MISSES: "miss",
    Line.PARALLEL: "parallel",
    Line.LIES_IN: "contained",
    Line.ALONG: "along",
}


def _poly(coefficients: tuple[sp.Expr, sp.Expr, sp.Expr]) -> sp.Expr:
    a, b, c = coefficients
    return a * T**2 + b * T + c


def _first(hit) -> Vec3 | str:
    return "none" if hit is None else hit.point


def equal(a: Any, b: Any) -> bool:
    """Exact equality of answer parts: numbers, vectors, lists (as sets), words, polynomials."""
    if isinstance(a, str) or isinstance(b, str):
        return a == b
    if isinstance(a, Vec3) and isinstance(b, Vec3):
        return all(sign(x - y) == 0 for x, y in zip(a, b, strict=True))
    if isinstance(a, frozenset) and isinstance(b, frozenset):
        return a == b  # faces are (axis, exact value) pairs: sympy's canonical forms compare
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(any(equal(x, y) for y in b) for x in a)
    if isinstance(a, sp.Expr) and isinstance(b, sp.Expr):
        if a.free_symbols or b.free_symbols:
            return _proportional(a, b)
        return sign(a - b) == 0
    return a == b


def _proportional(a: sp.Expr, b: sp.Expr) -> bool:
    """Polynomials in t equal up to a non-zero constant factor (2t² − 6t + 4 ~ t² − 3t + 2)."""
    ratio = sp.cancel(a / b)
    return not ratio.free_symbols and ratio != 0
