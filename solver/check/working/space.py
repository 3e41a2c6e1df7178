"""Claims about space, judged against the equations and the shape the graph gives the object:
its equations in x, y, z (``x + 2y − z − 3 = 0``, ``x² + y² + z² = 5``, a box's face ``x = 5``,
a plane the shape lies on: a cylinder's cap, a triangle's plane); a box's slab as its working
prints it (``0 ≤ x ≤ 5, t ∈ [−2, 8]``), on the student's own ray; and where a point is, said in
words: outside, inside, on the box (or the sphere), on an edge or at a corner, on the face it is
said to be on (``which is the plane z = 0``), and the faces that face the ray (``it could hit
the box at x = 5 or y = 4``)."""

from __future__ import annotations

import re
from typing import Any

import sympy as sp

from ...core.entities import Ray
from ...core.exact import T, order_key, sign, simplest
from ...core.vector import AXES, Vec3
from ...core.working import Listing, Sym, eq
from ...errors import ParseError
from ...parse.working import Chain, Line, phrase, places_of, read_line
from ...words import noun
from ..graph import Graph
from ..values import agrees
from . import subjects as S
from .findings import Finding, right, wrong
from .state import XYZ, State, Stated, X, Y, Z, evaluate, symbols


def face_or_plane(axis: int, value: Any, facts: Graph) -> Finding | None:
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
        return right("surface-plane", "equation", face=face, shape=noun(facts.shape.kind))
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


def space_values(first: Any, others: list[Any], text: str, facts: Graph) -> Finding:
    shape = facts.plane or facts.sphere or facts.shape
    for other in others:
        if isinstance(first, Vec3) or isinstance(other, Vec3) or T in symbols((first, other)):
            return wrong("mixed-equation", "equation", given=text)
        if shape is None:
            return wrong("mixed-equation", "equation", given=text)
        if not any(_proportional_xyz(first - other, o) for o in facts.equations_xyz(XYZ)):
            what = {"object": shape, "shape": noun(shape.kind)}
            return wrong("not-object-equation", "equation", given=text, **what)
    return right("object-equation", "equation", object=shape, shape=noun(shape.kind))


# ----- a box's slab: 0 ≤ x ≤ 5, t ∈ [−2, 8] -------------------------------------------------------


_LE = r"\s*(?:≤|<=)\s*"
_INTERVAL = re.compile(
    rf"\s*(?P<lo>[^,≤<]+?){_LE}(?P<axis>[xyz]){_LE}(?P<hi>[^,]+?)\s*,\s*t\s*(?:∈|in)\s*"
    r"[\[(](?P<a>[^,\])]+),(?P<b>[^,\])]+)[\])]\s*\Z"
)
_INFINITE = {"∞": 1, "+∞": 1, "inf": 1, "oo": 1, "−∞": -1, "-∞": -1, "-inf": -1, "-oo": -1}


def judge_interval(raw: str, state: State) -> list[Finding] | None:
    """The findings of an interval line, or None for a line that is not one."""
    found = _INTERVAL.match(raw)
    if found is None:
        return None
    values, places = {}, {}
    ends_given = tuple(_INFINITE.get(found.group(k).strip()) for k in ("a", "b"))
    for key in ("lo", "hi", "a", "b"):
        if key in ("a", "b") and any(ends_given):
            continue
        line = read_line(found.group(key))
        if len(line.chains) != 1 or len(line.chains[0].members) != 1 or line.words:
            return None
        span = line.chains[0].members[0]
        value = evaluate(line, span, state)[0]
        if isinstance(value, Vec3) or value.free_symbols:
            return None
        values[key], places[key] = value, places_of(line, span)
    axis = AXES.index(found.group("axis"))
    coords = state.coordinates()
    if coords is None:
        return [right("note", "face")]
    along = coords[axis]
    slope = sp.diff(along, T)
    if slope.free_symbols:
        return [right("note", "face")]
    if slope == 0 or any(ends_given):  # v has no such component: all t or none
        inside = sign(simplest(along - values["lo"])) >= 0 >= sign(simplest(along - values["hi"]))
        if slope == 0 and inside and ends_given == (-1, 1):
            return [right("follows-true", "face")]
        return (
            [right("note", "face")]
            if slope == 0 and not inside
            else [
                wrong("interval-all" if slope == 0 else "interval-finite", "face", axis=AXES[axis])
            ]
        )
    ends = sorted(
        (simplest((values[k] - along.subs(T, 0)) / slope) for k in ("lo", "hi")),
        key=order_key,
    )
    state.note_interval(axis, values["a"], values["b"], raw)  # their t_in, t_out follow
    if agrees(values["a"], ends[0], places["a"]) and agrees(values["b"], ends[1], places["b"]):
        return [right("follows-true", "face")]
    face = eq(Sym(AXES[axis]), values["lo"]), eq(Sym(AXES[axis]), values["hi"])
    return [wrong("interval-wrong", "face", lo=face[0], hi=face[1], a=ends[0], b=ends[1])]


# ----- where a point is, in words -----------------------------------------------------------------


def location(where: str, line: Line, clause: Line, state: State, word: str) -> Finding:
    """Outside, inside, on the box (or the sphere), on an edge or at a corner."""
    point, facts = S.subject_point(line, state, clause, word), state.facts
    if not isinstance(point, Vec3):
        return right("note", "location")
    actual = S.where(point, facts)
    if actual is None or (facts.box is None and facts.sphere is None and where != "outside"):
        return right("note", "location")  # of another shape only 'outside' is judged: met there
    ok = (
        where == actual
        or (where == "on" and actual in ("on", "edge", "corner"))
        or (where == "edge" and actual == "corner")
    )
    if ok:
        return right("follows-true", "location")
    slip = _own_edges(state, where)
    if slip is not None:  # "AB = −128 < 0, so it is outside": their edge test, marked there
        state.off_shape = Stated(point, state.number, where)
        return right("follows-own", "location", line=slip)
    if facts.box is None and facts.sphere is None:  # met there: on the shape, whatever it is
        return wrong("location-shape-on", "location", point=point, shape=facts.noun)
    shape = "" if facts.box is not None else "sphere-"  # the words name the object's shape
    return wrong(f"location-{shape}{actual}", "location", point=point)


#: a triangle's edge tests: the point is inside where every one is ≥ 0
EDGE_TESTS = ("AB", "BC", "CA")


def _own_edges(state: State, where: str) -> int | None:
    """The line of the student's wrong edge test (AB, BC, CA) when their own tests say the point
    is ``where`` ('outside': one is negative; 'inside': none is): the claim follows from it."""
    tests = [state.names[n] for n in EDGE_TESTS if n in state.names]
    wrong_at = [s.line for s in tests if s.line in state.wrong_lines]
    if not wrong_at or any(isinstance(s.value, Vec3) or symbols((s.value,)) for s in tests):
        return None
    outside = any(sign(simplest(s.value)) < 0 for s in tests)
    return max(wrong_at) if where == ("outside" if outside else "inside") else None


def on_faces(line: Line, state: State) -> list[Finding]:
    """P(5) = (3.5, 8, 0) which is the plane z = 0: the point's z is 0."""
    out = []
    point = None
    parts = line.parts
    for n, part in enumerate(parts):
        if not isinstance(part, Chain):
            continue
        value = evaluate(line, part.members[-1], state)[0]
        if part.label is not None and part.label.name in AXES:
            at = _said_at(line, parts[n + 1 : n + 3], state)  # 'y = 10, at (4.5, 10, −2)'
            if at is not None:
                point = at
            if point is not None and not isinstance(value, Vec3) and not value.free_symbols:
                i = AXES.index(part.label.name)
                if sign(simplest(point[i] - value)) != 0:
                    out.append(
                        wrong("not-on-face", "location", point=point, face=eq(Sym(AXES[i]), value))
                    )
        elif isinstance(value, Vec3) and not any(c.free_symbols for c in value):
            point = None if state.restates(value) else value  # "along (1, −1, 0) off y = 0"
    return out


def _said_at(line: Line, after: tuple, state: State) -> Vec3 | None:
    """The point a face goes with when the words after it are 'at' and a point, as the answer
    reader pairs them (``parse.answers.with_points``): the point after it, not the one before."""
    if len(after) != 2 or isinstance(after[0], Chain) or not isinstance(after[1], Chain):
        return None
    if after[0].words != ("at",):  # "y = 10, at (…)", not "… meet at (…)"
        return None
    value = evaluate(line, after[1].members[-1], state)[0]
    return value if isinstance(value, Vec3) and not any(c.free_symbols for c in value) else None


def facing(line: Line, roles: dict[int, str], state: State) -> list[Finding]:
    """'it could hit the box at x = 5 or y = 4 or z = −2': the faces that face the ray."""
    faces = []
    for i, part in enumerate(line.parts):
        if roles.get(i) != "facing" or not isinstance(part, Chain) or part.label is None:
            continue
        value = evaluate(line, part.members[-1], state)[0]
        if part.label.name in AXES and not isinstance(value, Vec3) and not value.free_symbols:
            faces.append((AXES.index(part.label.name), value))
    facts = state.facts
    if not faces or facts.box is None or facts.ray is None:
        return []
    true = _facing_faces(facts.ray, facts.box)
    own_v = state.value("v")
    own = _facing_faces(Ray(facts.ray.origin, own_v), facts.box) if _moving(own_v) else true
    given = {(i, simplest(v)) for i, v in faces}
    if given == true:
        return [right("follows-true", "facing")]
    if given == own and "v" in state.names:
        return [right("follows-own", "facing", line=state.names["v"].line)]

    def listing(items: set) -> Listing:
        return Listing(tuple(eq(Sym(AXES[i]), v) for i, v in sorted(items, key=lambda f: f[0])))

    away = {(i, v) for i, v in given if (i, v) not in true}
    return [
        wrong(
            "facing",
            "facing",
            v=facts.ray.direction,
            right=listing(true),
            away=listing(away) if away else listing(given),
        )
    ]


def _facing_faces(ray: Ray, box: Any) -> set[tuple[int, sp.Expr]]:
    """The faces the ray can cross, as the box decides them (the first face plane of each
    axis met after the start: which depends on where the ray starts, not only on v)."""
    return {(f.axis, simplest(f.value)) for f in box.faces_ahead(ray)}


def _moving(v: Any) -> bool:
    return isinstance(v, Vec3) and not v.is_zero()
