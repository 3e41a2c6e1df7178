"""A span of a line as values: read with the working's names bound to the student's values (or,
not ``own``, the problem's), and the names of space (x, y, z) and t left in it."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ...core.vector import AXES, Vec3
from ...parse.working import Line, Span
from .state import State

X, Y, Z = (sp.Symbol(a, real=True) for a in AXES)
XYZ = Vec3(X, Y, Z)
Values = tuple[Any, ...]


def evaluate(line: Line, span: Span, state: State, own: bool = True) -> Values:
    """The value(s) of ``span`` (two for a span with ±): the student's names when ``own``."""
    return line.values(span, state.env(own), state.stated(own))


def symbols(values: Values) -> set[sp.Symbol]:
    """The symbols (x, y, z, t) left in values."""
    found: set[sp.Symbol] = set()
    for v in values:
        parts = v if isinstance(v, Vec3) else (v,)
        for p in parts:
            found |= p.free_symbols
    return found
