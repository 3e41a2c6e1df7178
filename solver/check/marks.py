"""What every kind of question shares: comparing pieces with exact values, and the mistakes
that can be in any point or direction (wrong coordinates, rounding, off the object)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal
from typing import Any

import sympy as sp

from ..core.entities import Ray
from ..core.results import Solution
from ..core.vector import AXES, Vec3
from .grammar import Answer, Piece
from .numbers import ZERO_TOL, Rules, Written, agree, approx, at_place, rounding, same
from .verdict import Diagnosis, Part, Remark

ONE = sp.Integer(1)
_ORDER = {"exact": 0, "digits": 1, "zero": 2, "tolerance": 3}


@dataclass(frozen=True)
class Context:
    """What a marker needs: the solved problem, the rules, and the parts the question asks."""

    solution: Solution
    rules: Rules
    require: frozenset[str] = frozenset()

    @property
    def ray(self):
        return self.solution.problem["ray"]

    @property
    def plane(self):
        return self.solution.problem["plane"]


@dataclass
class Marked:
    """One reading's marks (parts, diagnoses, remarks) before they become a Verdict."""

    reading: str | None
    expected: list[tuple[str, Any]]
    parts: list[Part] = field(default_factory=list)
    diagnoses: list[Diagnosis] = field(default_factory=list)
    remarks: list[Remark] = field(default_factory=list)

    def part(self, name: str, expected: Any, piece: Piece | None, how: str | None, **kw) -> bool:
        """Add a part: right when ``how`` is a match, else wrong (or missing when no piece)."""
        given = None if piece is None else piece.text
        if how is not None and how not in ("wrong", "missing", "extra"):
            self.parts.append(Part(name, expected, given, True, how, **kw))
            if how != "exact" and piece is not None:
                self.remarks.append(
                    Remark(f"accepted-{how}", {"given": piece.text, "exact": expected})
                )
            return True
        status = how or ("missing" if piece is None else "wrong")
        self.parts.append(Part(name, expected, given, False, status, **kw))
        return False

    def extra(self, piece: Piece, weight: sp.Rational = ONE) -> None:
        self.parts.append(Part("extra", None, piece.text, False, "extra", weight))

    def add(self, code: str, part: str | None = None, variant: str = "", **values: Any) -> None:
        self.diagnoses.append(Diagnosis(code, part, values, variant))

    @property
    def score(self) -> sp.Rational:
        total = sum((p.weight for p in self.parts), sp.Integer(0))
        right = sum((p.weight for p in self.parts if p.correct), sp.Integer(0))
        return right / total if total else sp.Integer(0)


def weakest(hows: Iterable[str | None]) -> str | None:
    """The loosest way several numbers matched (None if any did not)."""
    out = "exact"
    for how in hows:
        if how is None:
            return None
        out = max(out, how, key=_ORDER.__getitem__)
    return out


def point_how(piece: Piece, target: Vec3, rules: Rules) -> str | None:
    """How a point or direction piece is ``target``, component by component (None: it is not)."""
    if piece.kind != "point":
        return None
    return weakest(agree(w, e, rules) for w, e in zip(piece.comps, target, strict=True))


def number_how(piece: Piece, target: sp.Expr, rules: Rules) -> str | None:
    if piece.kind != "number":
        return None
    return agree(piece.comps[0], target, rules)


def slack(w: Written, rules: Rules) -> Decimal:
    """How far the written number may be from what it stands for (0 for exact forms)."""
    if rules.relative is not None:
        return abs(approx(w.value)) * Decimal(repr(rules.relative)) + ZERO_TOL
    if w.literal == "decimal" and w.place is not None:
        return w.place
    return Decimal(0)


def near_zero(piece: Piece, value: Callable[[Vec3], sp.Expr], bound: Decimal):
    """Whether ``value`` (zero on the object) is zero at the point, to the digits written."""
    if bound == 0:
        return same(sp.expand(value(piece.value)), sp.Integer(0))  # type: ignore[arg-type]
    return abs(approx(sp.expand(value(piece.value)))) <= bound  # type: ignore[arg-type]


def coordinate(m: Marked, piece: Piece, target: Vec3, part: str, rules: Rules) -> None:
    """Name the coordinates of a point (or components of a direction) that are wrong."""
    wrong = [
        a for a, w, e in zip(AXES, piece.comps, target, strict=True) if agree(w, e, rules) is None
    ]
    if wrong and len(wrong) < 3:
        variant = "two" if len(wrong) == 2 else ""
        m.add("coordinate", part, variant, names=_names(wrong), given=piece.text, expected=target)
    elif wrong:
        m.add("coordinate", part, "all", given=piece.text, expected=target)


def _names(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def rounded(m: Marked, piece: Piece, target: Vec3 | sp.Expr, part: str, rules: Rules) -> bool:
    """A 'rounding' diagnosis when a wrong number is the exact value to fewer digits.

    Only when every wrong number of the point is nearly right: one rounded coordinate among
    others that are simply wrong is not what went wrong.
    """
    targets = list(target) if isinstance(target, Vec3) else [target]
    reasons = [
        rounding(w, e) for w, e in zip(piece.comps, targets, strict=True) if not agree(w, e, rules)
    ]
    if not reasons or None in reasons:
        return False
    for w, e in zip(piece.comps, targets, strict=True):
        why = None if agree(w, e, rules) else rounding(w, e)
        if why is not None:
            m.add("rounding", part, why.pop("why"), given=w.text, exact=e, **why)
            return True
    return False


PLACES = tuple(Decimal(1).scaleb(-k) for k in range(0, 5))


def early_t(piece: Piece, ray: Ray, ts: Iterable[sp.Expr], rules: Rules):
    """(t', t) when the point is P(t') for t' the root t rounded or truncated too early."""
    for t in ts:
        exact_t = approx(t)
        seen = set()
        for place in PLACES:
            for how in (ROUND_HALF_UP, ROUND_DOWN):
                short = at_place(exact_t, place, how)
                if short in seen:
                    continue
                seen.add(short)
                t_short = sp.Rational(str(short.normalize()))
                if same(t_short, t) or len(str(abs(short.normalize())).strip("0.")) < 2:
                    continue
                if point_how(piece, ray.at(t_short), rules) is not None:
                    return t_short, t
    return None


def early(m: Marked, piece: Piece, ray: Ray, ts: Iterable[sp.Expr], part: str, rules: Rules):
    """The 'rounding' diagnosis for a point worked out from a root rounded too early."""
    found = early_t(piece, ray, ts, rules)
    if found is not None:
        short = str(approx(found[0]).normalize())
        m.add("rounding", part, "early-t", given=piece.text, short=short, t=found[1])
    return found


def parallel(piece: Piece, target: Vec3, rules: Rules) -> int:
    """1 when the piece points along ``target`` (any length), −1 when opposite, 0 otherwise.

    Each component may be off by what its digits allow (its last place), no more.
    """
    if piece.kind != "point":
        return 0
    g: Vec3 = piece.value  # type: ignore[assignment]
    if all(w.literal != "decimal" for w in piece.comps) and rules.relative is None:
        if not (g.cross(target)).is_zero():
            return 0
        return 1 if approx(sp.expand(g.dot(target))) > 0 else -1
    gs = [approx(c) for c in g]
    ts = [approx(c) for c in target]
    norm_g = sum(c * c for c in gs).sqrt()
    norm_t = sum(c * c for c in ts).sqrt()
    if norm_g == 0 or norm_t == 0:
        return 0
    u = [slack(w, rules) + Decimal("1e-30") for w in piece.comps]
    for s in (1, -1):
        k = s * norm_g / norm_t
        if all(abs(a - k * b) <= e for a, b, e in zip(gs, ts, u, strict=True)):
            return s
    return 0


def pieces_for(answer: Answer, kind: str, labels: tuple[str | None, ...]) -> list[Piece]:
    return [p for p in answer.pieces if p.kind == kind and p.label in labels]


def dedupe(pieces: list[Piece]) -> list[Piece]:
    """The same point given twice counts once (a tangent's double root)."""
    out: list[Piece] = []
    for p in pieces:
        if not any(q.kind == p.kind and q.value == p.value for q in out):
            out.append(p)
    return out
