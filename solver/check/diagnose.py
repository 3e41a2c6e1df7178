"""The diagnoses of a wrong claim that every kind shares: which coordinates are wrong (and
whether only their sign is), whether a point is on the object or on the ray, and answers that are
nearly right, told apart so that every message about decimals is true:

* too few figures (or decimal places) for the rule, though right to the digits written;
* cut short where the rule asks for rounding;
* wrong in the last digit (one unit out), or outside the tolerance but close;
* rounded too early: only when the answer is reproduced from a rounded intermediate value (a
  point P(t) from t rounded, R from n or L rounded), so the claim is never a guess;
* a sign slip is never a rounding slip, and a value the student could have written exactly to
  the digits given has nothing to round: it is simply wrong (the coordinate diagnosis says so).

And follow-through credit: a part wrong, but right from the student's own earlier wrong value.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from decimal import ROUND_HALF_UP, Decimal
from functools import lru_cache

import sympy as sp

from ..core.crossings import Line
from ..core.entities import Ray
from ..core.exact import unit_vec
from ..core.raylines import t_through
from ..core.vector import AXES, Vec3
from ..parse.answer.pieces import Piece
from ..words import noun
from .marks import Context, Marked, number_how, point_how, unit_length
from .mistakes import T_SIGN, first, known_of, wrong_values
from .numbers import ZERO_TOL, agree, approx, at_place, near_miss, suggestion
from .rules import DIGITS, Rules
from .values import parallel
from .why import (
    PLACES,
    along_ray,
    how_short,
    negated_root,
    off_coordinates,
    on_ray,
    one_root,
    short_values,
)

#: point-level reasons first: they describe the whole answer, not one of its numbers
_POINT_LEVEL = ("few", "few-places", "truncated")


def rounded(m: Marked, piece: Piece, target: Vec3 | sp.Expr, part: str, rules: Rules) -> bool:
    """A 'rounding' diagnosis when every wrong number of the piece is nearly its value.

    One rounded coordinate among others that are simply wrong is not what went wrong, so then
    nothing is said here (the coordinate diagnosis names the wrong ones).
    """
    targets = list(target) if isinstance(target, Vec3) else [target]
    wrong = [
        (w, e) for w, e in zip(piece.comps, targets, strict=True) if agree(w, e, rules) is None
    ]
    reasons = [near_miss(w, e, rules) for w, e in wrong]
    if not reasons or None in reasons:
        return False
    whys = [r["why"] for r in reasons]  # type: ignore[index]
    for why in _POINT_LEVEL:
        if why in whys:
            first = reasons[whys.index(why)]
            values = {k: v for k, v in first.items() if k in ("at_least",)}  # type: ignore[union-attr]
            alone = why != "truncated" and len(wrong) == 1 < len(targets)
            one = wrong[0][0].text if alone else piece.text
            m.add(
                "rounding",
                part,
                why,
                given=one,  # the one number too short, where the others count
                exact=target,
                suggest=_suggest(piece, targets, rules, why),
                **values,
            )
            return True
    (w, e), reason = wrong[0], dict(reasons[0])  # type: ignore[arg-type]
    m.add("rounding", part, reason.pop("why"), given=w.text, exact=e, **reason)
    return True


def _suggest(piece: Piece, targets: list[sp.Expr], rules: Rules, why: str) -> str:
    """The value as the rule asks it written: (0.41, -0.41, 0.82) for (0.4, -0.4, 0.8)."""
    if why == "truncated":
        shown = [_rounded_at(w, e) for w, e in zip(piece.comps, targets, strict=True)]
    else:
        shown = [  # a number that counts as written is kept as written
            w.text if agree(w, e, rules) else suggestion(e, rules, w)
            for w, e in zip(piece.comps, targets, strict=True)
        ]
    return shown[0] if len(shown) == 1 else "(" + ", ".join(shown) + ")"


def _rounded_at(w, e: sp.Expr) -> str:
    if w.place is None or w.literal != "decimal":
        return w.text
    return format(at_place(approx(e), w.place), "f")


# ----- rounded too early, reproduced ------------------------------------------------------------


@lru_cache(maxsize=4096)
def _points_from_short_t(ray: Ray, t: sp.Expr) -> tuple[tuple[str, Vec3, tuple], ...]:
    """P(t') for each t' of :func:`short_values`, with its decimals (for :func:`_surely_not`):
    a t' of one figure too (t = 2/3 cut short to 0.6), since the point, not the t', is judged."""
    out = []
    for shown, short in short_values(t, least=1):
        point = ray.at(short)
        out.append((shown, point, tuple(approx(c) for c in point)))
    return tuple(out)


def _short_t_points(ray: Ray, t: sp.Expr) -> tuple:
    """:func:`_points_from_short_t`, kept by the objects (a ray's hash is six sympy hashes),
    each held in its entry so that its id stays its own."""
    kept = _SHORT_T.get((id(ray), id(t)))
    if kept is not None and kept[0] is ray and kept[1] is t:
        return kept[2]
    found = _points_from_short_t(ray, t)
    if len(_SHORT_T) >= 4096:
        _SHORT_T.clear()
    _SHORT_T[(id(ray), id(t))] = (ray, t, found)
    return found


_SHORT_T: dict[tuple[int, int], tuple] = {}


def early_rules(rules: Rules, piece: Piece, exact: Vec3) -> Rules | None:
    """The rule to say ``piece`` is from a value rounded too early by: the course's digits
    rule, or the digits written (a tolerance calls any point near P(t') P(t')); None when to
    its digits the piece is ``exact`` itself ((1.66, 0, −1.33): 5/3 and −4/3 cut short)."""
    mine = rules if rules.by_digits else DIGITS
    return mine if rules.by_digits or point_how(piece, exact, DIGITS) is None else None


def early_t(piece: Piece, ray: Ray, ts: Iterable[sp.Expr], rules: Rules):
    """(t', t): the point is P(t') for t' the root t rounded (or cut short) too early."""
    course = rules
    for t in ts:
        rules = early_rules(course, piece, ray.at(t))
        if rules is None:
            continue
        for shown, point, decimals in _short_t_points(ray, t):
            if _surely_not(piece, decimals, rules):
                continue
            if point_how(piece, point, rules) is not None:
                return sp.Rational(shown), t
    return None


def early(m: Marked, piece: Piece, ray: Ray, ts: Iterable[sp.Expr], part: str, rules: Rules):
    """The 'rounding' diagnosis for a point worked out from a root rounded too early."""
    found = early_t(piece, ray, ts, rules)
    if found is not None:
        short = str(approx(found[0]).normalize())
        how = how_short(found[0], found[1])
        m.add("rounding", part, "early-t", given=piece.text, short=short, t=found[1], how=how)
    return found


@lru_cache(maxsize=4096)
def short_vectors(vector: Vec3) -> tuple[tuple[str, Vec3], ...]:
    """``vector`` with every component rounded to 1–4 decimal places (rounded, never cut short:
    a sentence that says a value was rounded to it names only what it really rounds to)."""
    out: list[tuple[str, Vec3]] = []
    seen: set[tuple[Decimal, ...]] = set()
    for place in PLACES[1:]:
        comps = tuple(at_place(approx(c), place, ROUND_HALF_UP) for c in vector)
        if comps in seen:
            continue
        seen.add(comps)
        short = Vec3(*(sp.Rational(str(c.normalize())) for c in comps))
        if short != vector:
            out.append(("(" + ", ".join(format(c, "f") for c in comps) + ")", short))
    return tuple(out)


def coordinate(m: Marked, piece: Piece, target: Vec3, part: str, rules: Rules) -> None:
    """Name the coordinates of a point (or components of a direction) that are wrong, and
    whether only their sign is (the catalogue's ``coordinate`` mistake)."""
    comps = list(zip(piece.comps, target, strict=True))
    off, variant = off_coordinates(
        lambda i: agree(comps[i][0], comps[i][1], rules) is not None,
        lambda i: agree(comps[i][0].negated(), comps[i][1], rules) is not None,
    )
    if not off:
        return
    names = {} if variant == "all" else {"names": _names([AXES[i] for i in off])}
    m.add("coordinate", part, variant, given=piece.text, expected=target, **names)


def wrong_t(m: Marked, part: str, piece: Piece, expected: sp.Expr, rules: Rules) -> None:
    """A t that is not the root: the root but for its sign (the catalogue's ``T_SIGN``, the
    working's ``t-sign``), else simply a wrong value."""
    negated = negated_root([expected], lambda w: bool(number_how(piece, w, rules)))
    variant = T_SIGN.variant if negated is not None else "t"
    m.add("wrong-value", part, variant, given=one_root(piece), expected=expected)


def named(m: Marked, piece: Piece, of: str, part: str, ctx: Context, outward: bool = True):
    """The first mistake of the catalogue (:mod:`solver.check.mistakes`) with quantity ``of``
    (R, n or L) whose wrong value the piece is, under the number rule: added with its code.
    The wrong values (and their decimals) are the exercise's: worked out once (``Context.kept``)."""
    rules = ctx.rules
    found, decimals = ctx.kept(
        ("mistakes", of, outward), lambda: _wrong_values(of, ctx.graph, outward)
    )
    hit = first(
        found,
        lambda w: (
            not _surely_not(piece, decimals[id(w)], rules)
            and point_how(piece, w, rules) is not None
        ),
        lambda w: parallel(piece, w, rules) == 1,
        lambda: unit_length(piece, rules),
    )
    if hit is not None:
        mistake, values = hit
        m.add(mistake.code, part, mistake.variant, **{**values, "given": piece.text})
    return hit is not None


def _wrong_values(of: str, graph, outward: bool) -> tuple:
    """Each mistake with quantity ``of``, its wrong value and its sentences' values; and each
    wrong value's decimals (:func:`~solver.check.numbers.approx`), by the value object."""
    found = tuple(wrong_values(of, known_of(graph, outward=outward)))
    return found, {id(w): tuple(approx(c) for c in w) for _, w, _ in found}  # w kept in found


def _surely_not(piece: Piece, decimals: tuple[Decimal, ...], rules: Rules) -> bool:
    """Whether a decimal of the piece is further from its value than any digits rule allows
    (its last place, or the zero band): then :func:`point_how` is None, found without it."""
    if not rules.by_digits or piece.kind != "point":
        return False
    for w, e in zip(piece.comps, decimals, strict=True):
        exact, place = w.decimal, w.place
        known = w.literal == "decimal" and place is not None and exact is not None
        if known and abs(exact - e) > place + ZERO_TOL:  # type: ignore[operator]
            return True
    return False


def _names(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


#: near misses in which no number is wrong, only written to too few digits (or cut short)
IMPRECISE = frozenset({"few", "few-places", "truncated"})


def near_whys(piece: Piece, target, rules: Rules) -> set[str] | None:
    """The kinds of near miss among the piece's wrong numbers; None when one is simply wrong."""
    targets = list(target) if isinstance(target, Vec3) else [target]
    whys: set[str] = set()
    for w, e in zip(piece.comps, targets, strict=True):
        if agree(w, e, rules) is not None:
            continue
        reason = near_miss(w, e, rules)
        if reason is None:
            return None
        whys.add(reason["why"])
    return whys or None


def nearly_right(piece: Piece, target, rules: Rules) -> bool:
    """Whether every wrong number of the piece is a near miss (too few figures, last digit …)."""
    return near_whys(piece, target, rules) is not None


def nearly(m: Marked, piece: Piece, target, part: str, rules: Rules) -> bool:
    """The near-miss diagnoses of a piece whose every wrong number is nearly right: the wrong
    coordinates (unless none is wrong, only too short), then what is near about them."""
    whys = near_whys(piece, target, rules)
    if whys is None:
        return False
    if not whys <= IMPRECISE and isinstance(target, Vec3):
        coordinate(m, piece, target, part, rules)
    rounded(m, piece, target, part, rules)
    return True


def wrong_point(
    m: Marked,
    piece: Piece,
    target: Vec3,
    part: str,
    ctx: Context,
    on_object: Callable[..., bool],
    variant: str,
    **values,
) -> None:
    """Off the object, or on it but off the ray; then the wrong coordinates, then rounding.

    A point that is nearly right is not said to be off the object: its digits are the trouble.
    ``on_object(piece, tight)`` allows each decimal a unit in its last place (half a unit when
    ``tight``): the point is said to be off the object only when it is off by more than its
    digits allow, and off the ray only when it is on the object even to half a unit.
    """
    if nearly(m, piece, target, part, ctx.rules):
        return
    if not on_object(piece):
        if not at_another_t(m, piece, target, part, ctx):
            m.add("not-on-object", part, variant, given=piece.text, **values)
    elif on_object(piece, True) and not on_ray(piece, ctx):
        m.add("not-on-ray", part, variant, given=piece.text, start=ctx.ray.origin, **values)
    coordinate(m, piece, target, part, ctx.rules)


def at_another_t(m: Marked, piece: Piece, target: Vec3, part: str, ctx: Context) -> bool:
    """A point of the ray at a t where the line does not meet the shape, where the answer is
    its point at another t (P(1) for P(2/3): the t is the slip): said so, with both t."""
    found = ctx.graph.crossings
    if piece.kind != "point" or found is None or found.line is not Line.MEETS:
        return False  # a line that runs in the surface meets it at every t of a stretch
    tried = ctx.graph.get("t tried", ())  # where the line meets its surfaces, extended
    on = along_ray(ctx.ray, piece.value, found.items, tried)
    kept = ctx.kept(("t through", id(target)), lambda: (target, t_through(ctx.ray, target)))
    right_t = kept[1] if kept[0] is target else t_through(ctx.ray, target)  # by the object
    if on is None or right_t is None or on[1] == "crossing":
        return False
    given_t, where = on
    at = {"at": given_t, "t": right_t, "shape": noun(getattr(ctx.shape, "kind", None))}
    variant = {"behind": "at-t-behind", "tried": "at-t-tried"}.get(where, "at-t")
    m.add("not-on-object", part, variant, given=piece.text, **at)
    return True


# ----- follow-through credit (error carried forward) -------------------------------------------
# A later part that is wrong, but right from the student's own earlier wrong value, earns its
# marks and says so (code ``follow-through``). Each two-part answer has its pair: a point and the
# t it is P(t) of; R and the hit point it reflects at; R and the answer's own n or L; a unit
# normal and the normal it is the unit vector of. The later value is worked out again from the
# student's own by the solution graph (:meth:`solver.check.graph.Graph.value`, the recompute
# the working checker follows through with), and compared under the number rule.


def credit(m: Marked, part: str, variant: str, **values) -> None:
    """Turn part ``part`` (wrong) into follow-through: it earns its marks, with its sentence."""
    m.replace_part(part, how="follow-through")
    m.add("follow-through", part, variant, **values)


def point_from_t(m: Marked, ctx: Context, part: str, piece: Piece, t_piece: Piece | None, t):
    """The point is P(t') for the answer's own t' (which is not the root ``t``)."""
    if t_piece is None or t_piece.kind != "number" or not _is_wrong(m, part):
        return False
    t_given: sp.Expr = t_piece.value  # type: ignore[assignment]
    if point_how(piece, _own(ctx, "points", t=(t_given,))[0], ctx.rules) is None:
        return False
    credit(m, part, "point-t", given=piece.text, t_given=t_piece.text, t=t)
    return True


def reflected_from(
    m: Marked, ctx: Context, piece: Piece, own: tuple[Vec3, Vec3], variant: str, **values
) -> bool:
    """R is 2(n'·L')n' − L' for ``own`` = (n', L'): the answer's own n or L (or the normal at
    its own hit point), the other the engine's."""
    n_own, l_own = own
    if not _is_wrong(m, "reflected") or n_own.is_zero():
        return False
    follow = _own(ctx, "R", n=n_own, L=l_own)
    if point_how(piece, follow, ctx.rules) is None:
        return False
    credit(m, "reflected", variant, given=piece.text, follow=follow, **values)
    return True


def _own(ctx: Context, name: str, **own):
    """Quantity ``name`` of the solution graph worked out again from the student's own values."""
    return ctx.graph.value(name, own)


def normal_at(point: Vec3, centre: Vec3) -> Vec3 | None:
    """The unit normal a student's own hit point gives: (P' − C)/‖P' − C‖."""
    raw = point - centre
    return None if raw.is_zero() else unit_vec(raw)


def unit_from(m: Marked, ctx: Context, piece: Piece, normal_piece: Piece) -> bool:
    """The unit normal is the answer's own (wrong) normal over its length."""
    raw: Vec3 = normal_piece.value  # type: ignore[assignment]
    if not _is_wrong(m, "unit_normal") or raw.is_zero():
        return False
    if point_how(piece, unit_vec(raw), ctx.rules) is None:
        return False
    credit(m, "unit_normal", "unit-normal", given=piece.text, normal_given=normal_piece.text)
    return True


def _is_wrong(m: Marked, part: str) -> bool:
    found = m.get(part)
    return found is not None and found.how == "wrong"
