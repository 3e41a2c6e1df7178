"""Equations in x, y, z: the object itself (``x + 2y − z − 3 = 0``, ``x² + y² + z² = 5``), a
face of a box (``x = 5``), or a plane the shape lies on (a cylinder's cap, a triangle's plane),
each judged against the equations the facts give the object."""

from __future__ import annotations

from typing import Any

import sympy as sp

from ...core.exact import T, sign, simplest
from ...core.vector import AXES, Vec3
from ...core.working import Sym, eq
from ...errors import ParseError
from ...parse.working import Chain, Line, phrase
from ...words import noun
from .facts import Facts
from .findings import Finding, right, wrong
from .state import State
from .values import XYZ, X, Y, Z, evaluate, symbols


def face_or_plane(axis: int, value: Any, facts: Facts) -> Finding | None:
    """x = 5 in a box problem is a face; z = 0 may be the plane itself."""
    if isinstance(value, Vec3) or symbols((value,)):
        return None
    face = eq(Sym(AXES[axis]), value)
    for i, v in facts.faces():
        if i == axis and sign(simplest(v - value)) == 0:
            return right("face", "face", face=face)
    plane = facts.plane
    if plane is not None and _proportional_xyz(
        (X, Y, Z)[axis] - value, plane.value_at(Vec3(X, Y, Z))
    ):
        return right("object-equation", "equation", object=plane, shape=noun(plane.kind))
    if any(_proportional_xyz((X, Y, Z)[axis] - value, e) for e in facts.equations_xyz(XYZ)):
        return right("surface-plane", "equation", face=face, shape=noun(facts.graph.shape.kind))
    return None


def _proportional_xyz(a: sp.Expr, b: sp.Expr) -> bool:
    pa, pb = sp.Poly(sp.expand(a), X, Y, Z), sp.Poly(sp.expand(b), X, Y, Z)
    if pa.is_zero or pb.is_zero:
        return False
    return sp.expand(pa.as_expr() * pb.LC() - pb.as_expr() * pa.LC()) == 0


def space(chain: Chain, line: Line, state: State) -> Finding:
    """x + 2y − z − 3 = 0, x² + y² + z² = 5, x = 5: the object's own equation."""
    facts = state.facts
    if len(chain.members) < 2:
        raise ParseError(
            phrase("no-equals-xyz", given=chain.members[0].text),
            line.text,
            chain.members[0].column,
            phrase("no-equals-xyz-hint"),
        )
    first = evaluate(line, chain.members[0], state)[0]
    others = [evaluate(line, span, state)[0] for span in chain.members[1:]]
    return space_values(first, others, chain.text, facts)


def space_values(first: Any, others: list[Any], text: str, facts: Facts) -> Finding:
    shape = facts.plane or facts.sphere or facts.graph.shape
    for other in others:
        if isinstance(first, Vec3) or isinstance(other, Vec3) or T in symbols((first, other)):
            return wrong("mixed-equation", "equation", given=text)
        if shape is None:
            return wrong("mixed-equation", "equation", given=text)
        if not any(_proportional_xyz(first - other, o) for o in facts.equations_xyz(XYZ)):
            what = {"object": shape, "shape": noun(shape.kind)}
            return wrong("not-object-equation", "equation", given=text, **what)
    return right("object-equation", "equation", object=shape, shape=noun(shape.kind))
