"""What every kind of question shares: the marking context, one reading's marks, comparing a
piece of the answer with an exact value under the number rule, and an answer's points as items
to match against the crossings (each point given, or, when the answer gives no point, each t
value read as the point P(t): ``t = 3, t = 6``)."""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from decimal import Decimal
from fractions import Fraction
from functools import lru_cache
from typing import Any

import sympy as sp

from ..core.exact import order_key
from ..core.results import Solution
from ..core.vector import Vec3
from ..parse.answer.pieces import Answer, Piece
from ..record import frozen, once
from .numbers import agree, approx, slack, value_of
from .rules import DIGITS, Rules
from .values import apart, near_zero
from .values import parallel as parallel  # the number rule's tests of a vector, read from here
from .values import unit_length as unit_length
from .verdict import Diagnosis, Part, Remark

_ORDER = {"exact": 0, "digits": 1, "truncated": 2, "zero": 3, "tolerance": 4}
_ONE = sp.Integer(1)  # a Part's weight before scoring: every field given, its quick __init__


@frozen
class Context:
    """What a marker needs: the solved problem, the number rule, the parts the question asks
    beyond its kind's own (``require``), and the teacher's part weights (0 leaves a part out).
    ``graph`` is the problem's solution graph (:mod:`solver.check.graph`), the one the working
    checker follows: what a claim is marked against and what follow-through recomputes."""

    solution: Solution
    rules: Rules = DIGITS
    require: frozenset[str] = frozenset()
    weights: Mapping[str, sp.Rational] = field(default_factory=dict)
    asked: frozenset[str] = frozenset()  # the kind's own parts (its answer form's ``asked``)
    graph: Any = None  # the solution graph (:func:`solver.check.graph.graph_of`)

    @property
    def ray(self):
        return self.solution.problem["ray"]

    @property
    def shape(self):
        """The problem's shape, whichever kind it is: the entity the ray meets (the graph's)."""
        return self.graph.shape

    def asks(self, name: str) -> bool:
        """Whether the question asks for part ``name`` (weights first, then the kind's own)."""
        key = "points" if name.startswith("point ") else name
        if key in self.weights:
            return self.weights[key] != 0
        return key in self.asked or key in self.require

    def kept(self, key: Any, make: Callable[[], Any]) -> Any:
        """What ``make()`` gives for this problem, worked out once and kept with its solution
        graph (nothing changes a graph once built): the work of marking that depends only on
        the exercise (the catalogue's wrong values, the target's points), not on the answer."""
        store = vars(self.graph).setdefault("_kept", {})
        if key not in store:
            store[key] = make()
        return store[key]


@dataclass
class Marked:
    """One reading's marks (parts, diagnoses, remarks) before they become a Verdict."""

    reading: str | None
    expected: list[tuple[str, Any]]
    parts: list[Part] = field(default_factory=list)
    diagnoses: list[Diagnosis] = field(default_factory=list)
    remarks: list[Remark] = field(default_factory=list)
    score: sp.Rational = sp.Integer(0)  # set by scoring.finish

    def part(
        self, name: str, expected: Any, piece: Piece | None, how: str | None, asked: bool = True
    ) -> bool:
        """Add a part: right when ``how`` is a match, else wrong (or missing when no piece)."""
        given = None if piece is None else piece.text
        if how is not None and how not in ("wrong", "missing", "extra", "follow-through"):
            self.parts.append(Part(name, expected, given, True, how, _ONE, asked))
            if how != "exact" and piece is not None:
                self.remarks.append(
                    Remark(f"accepted-{how}", {"given": piece.text, "exact": expected})
                )
            return True
        status = how or ("missing" if piece is None else "wrong")
        self.parts.append(Part(name, expected, given, False, status, _ONE, asked))
        return False

    def extra(self, piece: Piece, name: str = "extra") -> None:
        """A point (or a claim) too many: a wrong part the question did not ask for."""
        self.parts.append(Part(name, None, piece.text, False, "extra", _ONE, False))

    def add(self, code: str, part: str | None = None, variant: str = "", **values: Any) -> None:
        self.diagnoses.append(Diagnosis(code, part, values, variant))

    def has(self, code: str) -> bool:
        return any(d.code == code for d in self.diagnoses)

    def get(self, name: str) -> Part | None:
        return next((p for p in self.parts if p.name == name), None)

    def replace_part(self, name: str, **changes: Any) -> None:
        from dataclasses import replace

        self.parts = [replace(p, **changes) if p.name == name else p for p in self.parts]


def graph_value(ctx: Context, name: str, at: int | None = None) -> Any:
    """Quantity ``name`` of the solution graph (its ``at``-th value when it has several)."""
    value = ctx.graph.get(name)
    return value if at is None or value is None else value[at]


def how_of(piece: Piece | None, value: Any, rules: Rules) -> str | None:
    """How a piece of the answer is ``value`` (a graph quantity) under the number rule: a point
    or a direction component by component, a number as a number, a word as that word (None: it
    is not)."""
    if piece is None or value is None:
        return None
    if isinstance(value, Vec3):
        return point_how(piece, value, rules)
    if isinstance(value, str):
        return "exact" if piece.kind == "word" and piece.value == value else None
    return number_how(piece, value, rules)


def claim(
    m: Marked,
    ctx: Context,
    name: str,
    piece: Piece | None,
    part: str | None = None,
    asked: bool | None = None,
    at: int | None = None,
) -> bool:
    """One claim of the answer judged against quantity ``name`` of the solution graph (its
    ``at``-th value, for ``t`` and ``points``) under the number rule, the judge a working's
    lines meet: a part of the marks (``part``, else ``name``), right or wrong."""
    value = graph_value(ctx, name, at)
    part = part or name
    asked = ctx.asks(part) if asked is None else asked
    return m.part(part, value, piece, how_of(piece, value, ctx.rules), asked=asked)


def point_how(piece: Piece | None, target: Vec3, rules: Rules) -> str | None:
    """How a point or direction piece is ``target``, component by component (None: it is not)."""
    if piece is None or piece.kind != "point":
        return None
    own = vars(piece)
    kept = own.get("_how")  # asked again and again of one answer's point
    if kept is None:
        kept = own["_how"] = {}
    found = kept.get((id(target), id(rules)))
    if found is not None and found[0] is target and found[1] is rules:
        return found[2]
    out, rank = "exact", 0  # the loosest way its numbers matched
    for w, e in zip(piece.comps, target, strict=True):
        how = agree(w, e, rules)
        if how is None:
            out = None
            break
        if _ORDER[how] > rank:
            out, rank = how, _ORDER[how]
    kept[(id(target), id(rules))] = (target, rules, out)  # both kept: their ids stay theirs
    return out


def number_how(piece: Piece | None, target: sp.Expr, rules: Rules) -> str | None:
    if piece is None or piece.kind != "number":
        return None
    return agree(piece.comps[0], target, rules)


def has_surface_test(shape: Any) -> bool:
    """Whether :func:`on_surface` can test a point on the shape (one surface function, or the
    shape's own test to a slack)."""
    return getattr(shape, "value_at", None) is not None or hasattr(shape, "near_surface")


def on_surface(piece: Piece, shape: Any, rules: Rules, tight: bool = False) -> bool:
    """Whether the point is on the shape's surface f = 0 (``shape.value_at``, of degree 2 at
    most), to the digits written: f at the point is within how far f can move when each
    coordinate moves by its slack u, Σ|∂f/∂xᵢ|·uᵢ + Σ|∂²f/∂xᵢ∂xⱼ|·uᵢuⱼ/2 (for a plane
    Σ|nᵢ|·uᵢ, for a sphere Σ(2|xᵢ − cᵢ| + uᵢ)·uᵢ). A shape with no one surface function (a
    box) tests the point itself (``shape.near_surface``) to the same slack."""
    u = [slack(w, rules, tight) for w in piece.comps]
    if getattr(shape, "value_at", None) is None:
        g = [approx(c) for c in piece.value]  # type: ignore[union-attr]
        return shape.near_surface(g, [x + Decimal("1e-40") for x in u], approx)
    kept = _DERIVATIVES.get(id(shape))  # by the object: a shape's hash walks its vectors
    if kept is None or kept[0] is not shape:
        if len(_DERIVATIVES) >= 256:
            _DERIVATIVES.clear()
        d = _derivatives(shape)
        flat = not any(any(row) for row in d[2])  # a plane: no second derivatives
        kept = _DERIVATIVES[id(shape)] = (shape, d, flat)  # its id stays its own
    (f0, g0, hess), flat = kept[1], kept[2]
    at = [value_of(w) for w in piece.comps]
    if flat:  # the sums below without their zero terms: the same decimals, term by term
        return _on_plane(piece, shape, f0, g0, at, u)
    return _on_quadric(piece, shape, (f0, g0, hess), at, u)


def _on_quadric(piece: Piece, shape: Any, derivatives: tuple, at: list, u: list) -> bool:
    """:func:`on_surface` from f's Taylor terms at the origin (``derivatives``), at most
    quadratic: decimals first, exactly only near the bound."""
    f0, g0, hess = derivatives
    bound = Decimal(0)
    for i in range(3):  # ∂f/∂xᵢ at the point: its value at 0 plus Σⱼ Hᵢⱼ·xⱼ (f is quadratic)
        grad = g0[i] + sum((hess[i][j] * at[j] for j in range(3)), Decimal(0))
        bound += abs(grad) * u[i] + sum(abs(hess[i][j]) * u[i] * u[j] / 2 for j in range(3))
    if bound != 0 and f0 is not None:  # f in decimals first; exactly only near the bound
        terms = [f0] + [g0[i] * at[i] for i in range(3)]
        terms += [hess[i][j] * at[i] * at[j] / 2 for i in range(3) for j in range(3)]
        found = abs(sum(terms, Decimal(0)))
        margin = _MARGIN * (1 + sum(abs(t) for t in terms) + bound)
        if found < bound - margin:
            return True
        if found > bound + margin:
            return False
    return near_zero(piece, shape.value_at, bound)


def _on_plane(piece: Piece, shape: Any, f0, g0, at: list, u: list) -> bool:
    """:func:`_on_quadric` for f of degree 1: the bound Σ|∂f/∂xᵢ|·uᵢ and f's terms summed in
    the same order and context, without the second derivatives' terms, each an exact zero
    (adding one rounds nothing the unary plus does not): the same decimals, the same answer."""
    bound = Decimal(0)
    for i in range(3):
        bound += abs(+g0[i]) * u[i]
    if bound != 0 and f0 is not None:
        terms = (f0, g0[0] * at[0], g0[1] * at[1], g0[2] * at[2])
        found = abs(Decimal(0) + terms[0] + terms[1] + terms[2] + terms[3])
        size = Decimal(0) + abs(terms[0]) + abs(terms[1]) + abs(terms[2]) + abs(terms[3])
        margin = _MARGIN * (1 + size + bound)
        if found < bound - margin:
            return True
        if found > bound + margin:
            return False
    return near_zero(piece, shape.value_at, bound)


#: how far f in decimals (28 digits) may be from f worked out exactly, relative to its terms
_MARGIN = Decimal("1e-18")


_DERIVATIVES: dict[int, tuple] = {}
_XYZ = sp.symbols("x y z", real=True)


@lru_cache(maxsize=256)
def _derivatives(shape: Any):
    """The surface function's value and gradient at the origin and its (constant) second
    derivatives, as decimals."""
    f = sp.expand(shape.value_at(Vec3(*_XYZ)))
    grad = [sp.diff(f, x) for x in _XYZ]
    origin = dict.fromkeys(_XYZ, 0)
    g0 = tuple(approx(g.subs(origin)) for g in grad)
    hess = tuple(tuple(approx(sp.diff(g, x)) for x in _XYZ) for g in grad)
    quadratic = sp.Poly(f, *_XYZ).total_degree() <= 2  # else f is not its Taylor terms
    return (approx(f.subs(origin)) if quadratic else None), g0, hess


def pieces_for(answer: Answer, kind: str, labels: tuple[str | None, ...]) -> list[Piece]:
    return [p for p in answer.pieces if p.kind == kind and p.label in labels]


#: the labels that say which end of a solid a point is (another on the same point: two claims)
_ENDS = ("entry", "exit")


def dedupe(pieces: list[Piece]) -> list[Piece]:
    """The same point given twice counts once (a tangent's double root), unless each time it
    is given as another part (``enters (5, 4, 3) leaves (5, 4, 3)`` says where it leaves)."""
    out: list[Piece] = []
    for p in pieces:
        if not any(q.kind == p.kind and q.value == p.value and not _apart(p, q) for q in out):
            out.append(p)
    return out


def _apart(p: Piece, q: Piece) -> bool:
    """Two claims: the point as one end and as the other (or as an end and as a point)."""
    ends = {p.label, q.label} & set(_ENDS)
    return bool(ends) and p.label != q.label and {p.label, q.label} <= {*_ENDS, None, "point"}


#: the labels a t value of an answer may carry
T_LABELS = (None, "t", "entry", "exit", "first")


class Item:
    """A point of the answer: a point piece, or a t value (``as_t`` is then that t, and
    ``point`` the point P(t), worked out only when it is needed)."""

    def __init__(self, piece: Piece, ray=None) -> None:
        self.piece = piece
        self.as_t: sp.Expr | None = piece.value if ray is not None else None  # type: ignore[assignment]
        self._ray = ray
        if ray is None:
            self.__dict__["point"] = piece.value  # a point piece: its point is itself

    @once
    def point(self) -> Vec3:
        return self._ray.at(self.as_t)

    @property
    def label(self) -> str | None:
        return self.piece.label

    def matches(self, t: sp.Expr, point: Vec3, rules: Rules) -> str | None:
        """How the item is the crossing at ``t`` (``point``): its t, or its point."""
        if self.as_t is not None:
            return number_how(self.piece, t, rules)
        return point_how(self.piece, point, rules)


def items_of(answer: Answer, ray, labels: tuple[str | None, ...]) -> tuple[list[Item], list[Piece]]:
    """The items of an answer, and the t values it gives beside its points (for follow-through).

    With no point given, the t values are the items, in increasing order of t. A t given with
    a point (``Piece.at``: ``P(2) = (…)``, ``(…) at t = 2``) is one of them, each time it is given.
    """
    points = dedupe(pieces_for(answer, "point", labels))
    numbers = dedupe(pieces_for(answer, "number", T_LABELS))
    if points:
        given_with = {p.at.column: p.at for p in points if p.at is not None}
        ts = [p for p in numbers if p.column not in given_with] + list(given_with.values())
        return [Item(p) for p in points], sorted(ts, key=lambda p: p.column)
    ordered = in_order(numbers)
    return [Item(p, ray) for p in ordered], []


def in_order(numbers: list[Piece]) -> list[Piece]:
    """The number pieces in order of their values to 30 digits (``order_key``), the first given
    first among equals: rationals by their exact values, the same order unless two are equal to
    30 digits (then sympy's)."""
    values = [p.value for p in numbers]
    if len(values) > 1 and all(v.is_Rational for v in values):  # type: ignore[union-attr]
        exact = [Fraction(int(v.p), int(v.q)) for v in values]  # type: ignore[union-attr]
        ranked = sorted(range(len(numbers)), key=exact.__getitem__)
        pairs = [(exact[a], exact[b]) for a, b in itertools.pairwise(ranked)]
        if all(x == y or y - x > max(abs(x), abs(y)) * _APART for x, y in pairs):
            return [numbers[i] for i in ranked]
    return sorted(numbers, key=lambda p: order_key(p.value))  # type: ignore[arg-type]


_APART = Fraction(1, 10**25)  # two values this far apart (relative) are apart to 30 digits


def nearest_pairs(unmatched: list[tuple[str, Any]], left: list[Item]) -> dict[str, Item]:
    """Each wrong point given paired with the expected point nearest it, nearest pairs first
    (so (1.83, 0.83, 0) is told about the point near it, not about the first in t)."""
    if len(unmatched) == 1 and len(left) == 1:  # one of each: paired, however far apart
        return {unmatched[0][0]: left[0]}
    ranked = sorted(
        (
            (apart(g.point, hit.point), i, k)
            for i, (_, hit) in enumerate(unmatched)
            for k, g in enumerate(left)
        ),
        key=lambda x: x[0],
    )
    out: dict[str, Item] = {}
    used: set[int] = set()
    for _, i, k in ranked:
        name = unmatched[i][0]
        if name not in out and k not in used:
            out[name] = left[k]
            used.add(k)
    return out
