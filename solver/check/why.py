"""Why a value is wrong, decided once for answers and workings: which coordinates are off (and
whether only their sign is), which root a t is but for its sign, where on the ray a point is,
why a point is not the first hit (from the problem's crossings), and which root a decimal t is
cut short or rounded from (rounded too early). Each checker matches the student's value under
its number rule (the callables passed in) and says the finding in its own sentences
(templates/steps-check.toml for an answer, templates/steps-working.toml for a line)."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal
from functools import lru_cache

import sympy as sp

from ..core.crossings import Crossing
from ..core.entities import Ray
from ..core.exact import sign
from ..core.raylines import t_through
from ..core.vector import Vec3
from ..printing import fmt
from ..words import wording
from .mistakes import T_SIGN
from .numbers import approx, at_place, same, slack, value_of

PLACES = tuple(Decimal(1).scaleb(-k) for k in range(0, 5))


def off_coordinates(
    right: Callable[[int], bool], negated: Callable[[int], bool], skip: Iterable[int] = ()
) -> tuple[list[int], str]:
    """The components of a point or a direction that are not ``right(i)`` (but for ``skip``,
    said to be nearly right), and their variant of the code ``coordinate``: 'sign' or
    'sign-two' when one or two are right but for their sign (``negated(i)``), '' or 'two' when
    one or two are wrong, 'all' when every one is."""
    left = set(skip)
    off = [i for i in range(3) if i not in left and not right(i)]
    if len(off) >= 3:
        return off, "all"
    if all(negated(i) for i in off):
        return off, "sign-two" if len(off) == 2 else "sign"
    return off, "two" if len(off) == 2 else ""


def negated_root(roots: Iterable[sp.Expr], matches: Callable[[sp.Expr], bool]) -> sp.Expr | None:
    """The root whose sign alone the student's t gets wrong (the catalogue's ``T_SIGN``):
    ``matches(w)`` says whether their value is ``w`` under their checker's rule."""
    return next((r for r in roots if any(matches(w) for w, _ in T_SIGN.wrong(r))), None)


def not_first(
    crossings: Iterable[Crossing], first: Vec3 | None, given: Callable[[Vec3], bool]
) -> tuple[str, Crossing | None] | None:
    """Why a point given as the first hit is not it, read from the problem's crossings: ('none',
    c) the ray meets nothing ahead (c: the crossing behind the start the point is, if any),
    ('behind', c) it is where the line meets the shape behind the ray's start, ('far', c) a
    crossing further along the ray; None when it is none of these (``given(p)``: whether the
    student's point is ``p``)."""
    hit = next((c for c in crossings if c.point != first and given(c.point)), None)
    if first is None:
        return "none", hit
    if hit is None:
        return None
    return ("behind" if not hit.ahead else "far"), hit


def along_ray(
    ray: Ray, point: Vec3, crossings: Iterable[Crossing], tried: Iterable[sp.Expr] = ()
) -> tuple[sp.Expr, str] | None:
    """Where a point the student gives is on the ray's line: its t, and 'crossing' (a t where
    the line meets the shape), 'behind' (t < 0), 'tried' (where the line meets a surface the
    shape's working tries, extended) or 'other'; None when it is off the line."""
    t = t_through(ray, point)
    if t is None:
        return None
    if any(same(t, c.t) for c in crossings):
        return t, "crossing"
    if sign(t) < 0:
        return t, "behind"
    return t, "tried" if any(same(t, u) for u in tried) else "other"


def normal_way(graph, along: int) -> str:
    """How a vector ``along`` the problem's normal is judged (1: the same way, −1: the other
    way, 0: not along it), decided once for answers and workings: 'right'; 'reversed' on a
    shape with a front and a back (a plane or a triangle whose side is asked: ``graph.sided``),
    where the notes' normal is read from the coefficients or (B − A) × (C − A) and the other
    way is a normal that gives the wrong side; 'wrong' when it is not along it. A mirror's
    reflection is the same either way (R = 2(n·L)n − L), so there either way is right."""
    if along == 0:
        return "wrong"
    return "reversed" if along < 0 and graph.sided else "right"


def one_root(piece) -> str:
    """A t as a sentence names it: the value of its own root when it is one of a ± (``4 (from
    (6 ± 2)/2)``: the text alone is both roots, one of them right)."""
    if not any(pm in piece.text for pm in ("±", "∓", "+/-", "+-")):
        return piece.text
    return wording()["check"]["one-root"].format(value=fmt(piece.value), written=piece.text)


# ----- rounded too early ------------------------------------------------------------------------


def on_ray(piece, ctx) -> bool:
    """Whether an answer's point is P(t) for some t, to its digits: exactly, when every number
    is an exact form (−3 + √2 is no decimal: 50 figures of it are not the point), else the foot
    of the point on the line, P(t*) with t* = (Q − P₀)·v / v·v, agrees with it under the rule
    (or its slack)."""
    ray = ctx.solution.problem.get("ray")
    if ray is None or piece.kind != "point":
        return True
    if not any(slack(w, ctx.rules) for w in piece.comps):
        return t_through(ray, Vec3(*(w.value for w in piece.comps))) is not None
    g = [value_of(w) for w in piece.comps]
    o = [approx(c) for c in ray.origin]
    v = [approx(c) for c in ray.direction]
    t_star = sum((a - b) * c for a, b, c in zip(g, o, v, strict=True)) / sum(c * c for c in v)
    for w, gi, oi, vi in zip(piece.comps, g, o, v, strict=True):
        if abs(gi - (oi + t_star * vi)) > slack(w, ctx.rules) + Decimal("1e-30"):
            return False
    return True


@lru_cache(maxsize=4096)
def short_values(value: sp.Expr, least: int = 2) -> tuple[tuple[str, sp.Rational], ...]:
    """``value`` rounded and cut short to 0–4 decimal places (each with ``least`` figures or
    more; a whole number always with two), each once, as (how it is written, the Rational)."""
    exact = approx(value)
    out: list[tuple[str, sp.Rational]] = []
    seen: set[Decimal] = set()
    for place in PLACES:
        for how in (ROUND_HALF_UP, ROUND_DOWN):
            short = at_place(exact, place, how)
            if short in seen:
                continue
            seen.add(short)
            shown = str(short.normalize())
            as_rational = sp.Rational(shown)
            figures = len(shown.lstrip("-").strip("0."))
            if same(as_rational, value) or figures < (least if place < 1 else 2):
                continue
            out.append((shown, as_rational))
    return tuple(out)


def how_short(short: sp.Rational, exact: sp.Expr) -> str:
    """'rounded' when ``short`` is ``exact`` rounded at its last digit, else 'cut short' (the
    words of [rules]): a sentence names only what the number really was."""
    d = approx(short).normalize()
    place = Decimal(1).scaleb(min(d.as_tuple().exponent, 0))
    key = "rounded" if at_place(approx(exact), place) == approx(short) else "cut"
    return wording()["rules"][key]


def shortened(value: sp.Expr, roots: Iterable[sp.Expr], near: bool = False) -> sp.Expr | None:
    """The root a decimal t is written short for: the root it is rounded or cut short from
    (:func:`short_values`), the one test of a t rounded too early for answers and workings;
    with ``near``, or the root it is one unit out from in its last place (t = 1.179 for
    1.1784…: a slip, but the t the student goes on to work with)."""
    if not getattr(value, "is_Rational", False):
        return None
    roots = tuple(roots)
    found = next((r for r in roots if any(s == value for _, s in short_values(r))), None)
    places = approx(value).normalize().as_tuple().exponent
    if found is not None or not near or not isinstance(places, int) or places >= 0:
        return found  # near: a decimal, one unit of its last place from a root, not the root
    unit = Decimal(1).scaleb(places)
    near_root = (r for r in roots if not same(r, value) and abs(approx(r) - approx(value)) <= unit)
    return next(near_root, None)
