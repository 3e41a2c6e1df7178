"""The one catalogue of the mistakes a student makes with n, L and R (§1.4), each defined once:
the wrong value it produces from the problem's quantities (read from its solution graph), its
stable code (``code`` and ``variant``: the answer checker's diagnosis, docs/diagnoses.md) and its
two sentences (``[diagnosis]`` of templates/steps-check.toml for a final answer, ``[working]`` of
templates/steps-working.toml for a line). The answer checker (:mod:`solver.check.reflect`) and
the working checker (:mod:`solver.check.working.slips`) take the same walk of it (:func:`first`),
each matching a student's value under its own number rule, so one slip gets one code wherever
it is written.

Mistakes of an equation in t (a square expanded without its middle term, a term moved across
'=' with its sign unchanged, the quadratic formula's slips) only a working shows; they are found
in :mod:`solver.check.working.tslips`, and their codes are their [working] keys (``CODES``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import field
from typing import Any

import sympy as sp

from ..core.exact import coefficients, degree, sign, simplest, unit_vec
from ..core.reflect import reflection
from ..core.shapes import Sphere
from ..core.vector import Vec3
from ..core.working import Squared, Terms
from ..record import frozen


@frozen
class Known:
    """The quantities a mistake is worked from: R, L, v, the unit normal n at the hit and the
    normal before it is made a unit vector (``raw``), the hit P, the crossings ahead of it (the
    far points), and, in a working, the student's own n (``own_n``) when it is not a unit
    vector. ``outward``: only the outward normal is a normal (a solid's)."""

    R: Vec3 | None
    L: Vec3 | None
    v: Vec3 | None
    n: Vec3 | None
    raw: Vec3 | None
    sphere: Sphere | None = None
    shape: Any = None
    hit: Vec3 | None = None
    t_hit: Any = None
    start: Vec3 | None = None
    far: tuple = ()
    own_n: Vec3 | None = None
    outward: bool = True

    def values(self) -> dict[str, Any]:
        """The values every mistake's sentences may name."""
        v = self.v
        return {
            "reflected": self.R,
            "light": self.L,
            "incoming": v,
            "unit": self.n,
            "norm": sp.sqrt(simplest(v.norm2())) if isinstance(v, Vec3) else None,
            "r": self.sphere.radius if self.sphere is not None else None,
            "radius": self.raw.norm() if isinstance(self.raw, Vec3) else None,
            "first": self.hit,
            "t_first": self.t_hit,
            "start": self.start,
        }


def known_of(graph: Any, own: Mapping[str, Any] | None = None, outward: bool = True) -> Known:
    """The quantities of a problem's solution graph, with the student's own n and L in place of
    the true ones (``own``: a working's values) for the mistakes worked out from them."""
    own = own or {}
    g, shape = graph, graph.shape
    problem = g.solution.problem
    sphere = shape if isinstance(shape, Sphere) else problem.get("sphere")
    hit = g.get("P")
    first = g.crossings.first_hit if g.crossings is not None else None
    far = tuple(
        c
        for c in (g.crossings.items if g.crossings is not None and g.ray is not None else ())
        if c.ahead and hit is not None and c.point != hit
    )
    n_own, l_own = own.get("n"), own.get("L")
    unit_own = isinstance(n_own, Vec3) and sign(simplest(n_own.norm2() - 1)) == 0
    return Known(
        R=g.get("R"),
        L=l_own if isinstance(l_own, Vec3) else g.get("L"),
        v=g.get("v"),
        n=g.get("n"),
        raw=g.raw_normal(),
        sphere=sphere,
        shape=shape if g.ray is not None else None,
        hit=hit,
        t_hit=first.t if first is not None else None,
        start=g.ray.origin if g.ray is not None else None,
        far=far,
        own_n=n_own if isinstance(n_own, Vec3) and not unit_own and not n_own.is_zero() else None,
        outward=outward,
    )


# ----- the catalogue ------------------------------------------------------------------------

#: (a wrong value, the values its sentences name beyond ``Known.values``)
Wrong = tuple[Vec3, dict[str, Any]]


@frozen
class Mistake:
    """One mistake: the quantity it is a wrong value ``of`` (R, n or L), its ``code`` and
    ``variant`` (the answer's sentence is ``code.variant`` of [diagnosis]), its ``working``
    sentence key, and the wrong values it gives (``wrong(known)``). ``along``: 'exact' (the
    value itself), 'positive' (any positive multiple of it) or 'longer' (a positive multiple
    that cannot be a unit vector)."""

    of: str
    code: str
    variant: str
    working: str
    wrong: Callable[[Any], Iterable[Any]] = field(compare=False)
    along: str = "exact"

    @property
    def key(self) -> str:
        return f"{self.code}.{self.variant}" if self.variant else self.code


def _dot_sign(k: Known) -> Iterator[Wrong]:
    n_l = simplest(k.n.dot(k.L))
    if sign(n_l) != 0:
        wrong = reflection(k.n, k.L, -k.n.dot(k.L))  # −2(n·L)n − L: the sign of n·L dropped
        for w in (wrong, -wrong):
            yield w, {"n_dot_l": n_l}


def _far_reflected(k: Known) -> Iterator[Wrong]:
    if k.shape is not None:
        for c in k.far:
            yield reflection(k.shape.normal_at(c.point, c.part), k.L), _far(c)


def _far(c) -> dict[str, Any]:
    return {"point": c.point, "t_given": c.t}


def _not_unit_normal(k: Known) -> Iterator[Wrong]:
    """R worked out with a normal that is not a unit vector: the raw normal (either way) or,
    in a working, the student's own n."""
    if k.own_n is not None:
        yield reflection(k.own_n, k.L), {"normal": k.own_n, "unit": unit_vec(k.own_n)}
    raw = k.raw  # (−raw gives the same R: 2(n·L)n is even in n)
    if raw is not None and sign(simplest(raw.norm2() - 1)) != 0:
        yield reflection(raw, k.L), {"normal": raw}


def _divisors(k: Known) -> list[tuple[str, sp.Expr]]:
    """The wrong lengths a normal is divided by: ‖v‖ (the notes' slip, off a sphere), and its
    length squared; each only when it is not its length."""
    raw = k.raw
    if raw is None:
        return []
    out = [("squared", simplest(raw.norm2()))]
    if k.sphere is not None and isinstance(k.v, Vec3):
        out.insert(0, ("v", sp.sqrt(simplest(k.v.norm2()))))
    return [(name, d) for name, d in out if sign(d - raw.norm()) != 0 and sign(d) != 0]


def _over(name: str, to_r: bool) -> Callable[[Known], Iterator[Wrong]]:
    """R from the normal over a wrong length (``to_r``), or that normal itself (either way
    round where the inward normal is a normal too)."""

    def wrong(k: Known) -> Iterator[Wrong]:
        for normal, d in ((k.raw / d, d) for which, d in _divisors(k) if which == name):
            shown = {"normal": normal, "divisor": d}
            yield from [(reflection(normal, k.L), shown)] if to_r else _ways(k, normal, shown)

    return wrong


def _ways(k: Known, normal: Vec3, shown: dict[str, Any]) -> list[Wrong]:
    return [(normal, shown)] + ([] if k.outward else [(-normal, shown)])


def _either(normal: Callable[[Known], Vec3]) -> Callable[[Known], list[Wrong]]:
    return lambda k: _ways(k, normal(k), {})


def _inward(k: Known) -> Iterator[Wrong]:
    if k.outward:
        yield -k.n, {"normal": k.raw}


def _far_normal(k: Known) -> Iterator[Wrong]:
    if k.shape is not None:
        for c in k.far:
            yield k.shape.normal_at(c.point, c.part), _far(c)


#: every mistake with n, L and R, in the order the notes' mistakes are likeliest
CATALOGUE: tuple[Mistake, ...] = (
    Mistake("R", "reflected-sign", "", "R-negated", lambda k: [(-k.R, {})]),
    Mistake("R", "reflected-sign", "n-dot-l", "R-n-dot-l", _dot_sign),
    Mistake("R", "incoming-not-reflected", "v", "R-is-v", lambda k: [(k.v, {})], "positive"),
    Mistake("R", "incoming-not-reflected", "L", "R-is-L", lambda k: [(k.L, {})], "positive"),
    Mistake("R", "far-root", "reflected", "R-far-point", _far_reflected),
    Mistake("R", "normal-not-unit", "", "R-n-not-unit", _not_unit_normal),
    Mistake("R", "wrong-divisor", "v", "n-over-v", _over("v", True)),
    Mistake("R", "wrong-divisor", "squared", "R-n-not-unit", _over("squared", True)),
    Mistake("R", "not-unit", "", "R-not-unit", lambda k: [(k.R, {})], "longer"),
    Mistake("n", "wrong-divisor", "normal-v", "n-over-v", _over("v", False)),
    Mistake("n", "wrong-divisor", "normal-squared", "n-not-unit-sphere", _over("squared", False)),
    Mistake("n", "not-unit", "normal", "n-not-unit-sphere", _either(lambda k: k.n), "longer"),
    Mistake("n", "inward-normal", "", "n-inward", _inward, "positive"),
    Mistake("n", "far-root", "normal", "n-far-point", _far_normal, "positive"),
    Mistake("L", "reflected-sign", "light", "L-sign", lambda k: [(-k.L, {})], "positive"),
    Mistake("L", "not-unit", "light", "L-not-unit", lambda k: [(k.L, {"unit": k.L})], "longer"),
)


def _t_negated(t: sp.Expr) -> Iterator[tuple[sp.Expr, dict[str, Any]]]:
    if sign(t) != 0:
        yield -t, {}


#: a root given with the wrong sign (worked from the root itself, not from ``Known``)
T_SIGN = Mistake("t", "wrong-value", "t-sign", "t-sign", _t_negated)


def wrong_values(of: str, known: Known) -> Iterator[tuple[Mistake, Vec3, dict[str, Any]]]:
    """Each mistake with quantity ``of``, in the catalogue's order, with its wrong value and its
    sentences' values (none when the problem lacks the mistake's quantities). Lazily: a working's
    walk stops at its first hit; the answer checker keeps them all, once per exercise."""
    needs = {"R": ("R", "L", "n"), "n": ("n",), "L": ("L",)}[of]
    if any(getattr(known, name) is None for name in needs):
        return
    base = known.values()
    for mistake in (m for m in CATALOGUE if m.of == of):
        for w, extra in mistake.wrong(known):
            if isinstance(w, Vec3):
                yield mistake, w, {**base, **extra}


def first(
    candidates: Iterable[tuple[Mistake, Vec3, dict[str, Any]]],
    equal: Callable[[Vec3], bool],
    along: Callable[[Vec3], bool],
    unit: Callable[[], bool],
) -> tuple[Mistake, dict[str, Any]] | None:
    """The one walk of the catalogue, for answers and workings: the first of the candidates
    (:func:`wrong_values`) whose wrong value the student's is (``equal(w)``, or a positive
    multiple: ``along(w)``, ``unit()``: theirs is a unit vector, each under its checker's number
    rule), with its sentences' values; None when none is."""
    for mistake, w, values in candidates:
        if mistake.along == "longer":
            hit = along(w) and not unit()
        else:
            hit = equal(w) or (mistake.along == "positive" and along(w))
        if hit:
            return mistake, values
    return None


# ----- mistakes of an equation in t (only a working shows them: their code is their key) ----


def _moved(before: Any) -> Iterator[tuple[sp.Expr, dict[str, Any]]]:
    """A term taken across '=' with its sign unchanged: the equation (L − R) − 2·side·term, for
    a term as written or for the collected constant (3t − 2 = 0 → 3t = −2); a number first,
    the likelier slip. ``before`` is the equation it was worked from (its ``expr``, ``terms``)."""
    out = [side * term for term, side in before.terms if term != 0 and (degree(term) or 0) < 2]
    constant = (coefficients(before.expr) or (0,))[-1]
    if constant != 0:
        out.append(constant)
    out.sort(key=lambda term: bool(term.free_symbols))
    for term in dict.fromkeys(out):
        shown = next((w for w, side in before.terms if sp.expand(side * w - term) == 0), term)
        yield sp.expand(before.expr - 2 * term), {"term": shown}  # as it stood on its side


def _expanded(before: Any) -> Iterator[tuple[sp.Expr, dict[str, Any]]]:
    """(a + b)² expanded without 2ab, with −2ab or with ab, for one square (or its equal
    copies) or for every square alike: the equation ``before`` so changed."""
    every = sp.expand(sum(sgn * 2 * a * b for a, b, sgn in before.squares))
    for k in (-1, -2, sp.Rational(-1, 2)):  # 2ab left out, −2ab, or ab
        for a, b, sgn in before.squares:
            cross = sp.expand(2 * a * b)
            copies = sum(1 for x, y, s in before.squares if _same((x, y, s), (a, b, sgn)))
            given = Terms(tuple(t for t in (a**2, sp.expand((1 + k) * cross), b**2) if t != 0))
            values = {
                "square": Squared(Terms((a, b))),
                "given": given,
                "right": Terms((sp.expand(a**2), cross, sp.expand(b**2))),
            }
            for change in [sgn * m * k * cross for m in range(1, copies + 1)] + [k * every]:
                yield sp.expand(before.expr + change), values


def _same(one: tuple, other: tuple) -> bool:
    """The same square: (a, b, its sign) alike."""
    (a, b, s), (x, y, t) = one, other
    return s == t and sp.expand(a - x) == 0 and sp.expand(b - y) == 0


def _divided(before: Any) -> Iterator[tuple[sp.Expr, dict[str, Any]]]:
    """αt + β = 0 solved as t = −α/β: divided the wrong way round."""
    alpha, beta = coefficients(before.expr)
    if beta != 0:
        yield simplest(-alpha / beta), {"right": simplest(-beta / alpha), "by": alpha}


MOVED = Mistake("equation", "moved-sign", "", "moved-sign", _moved)
EXPAND = Mistake("equation", "expand", "", "expand", _expanded)
DIVIDED = Mistake("t", "divided-wrong-way", "", "divided-wrong-way", _divided)
#: the mistakes only a working shows (an equation, or t read from a linear one)
EQUATIONS = (MOVED, EXPAND, DIVIDED)


#: the code of each working slip that is not a mistake of n, L or R but has an answer's code
CODES = {
    "coordinate": "coordinate",
    "component": "coordinate",
    "first-far": "far-root",
    "first-none": "behind-start",
    "first-behind": "behind-start",
    "entry-exit-swapped": "entry-exit-swapped",
    "point-not-a-crossing": "not-on-object",
    "point-at-other-t": "wrong-value",
    "side-front": "wrong-side",
    "side-behind": "wrong-side",
    "miss-wrong": "miss-claimed",
    "touch-wrong": "touch-claimed",
    "touch-wrong-behind": "touch-claimed",
    "touch-wrong-none": "touch-claimed",
    "t-signs": T_SIGN.key,
}


# ----- R written as a formula in n, L (and v) that is not the notes' R = 2(n·L)n − L ---------

_N, _L, _V = sp.Symbol("n"), sp.Symbol("L"), sp.Symbol("v")
_NOTES_R = 2 * _L * _N**2 - _L  # every name a symbol
#: each formula's [working] key and code; one that gives a value of the catalogue has its code
FORMULAS = {
    sp.expand(2 * _L * _N**2 + _L): ("R-sign-L", "reflected-sign.n-dot-l"),  # −(−2(n·L)n − L)
    sp.expand(_L - 2 * _L * _N**2): ("R-reversed", "reflected-sign"),  # −R
    sp.expand(_L * _N**2 - _L): ("R-no-2", ""),
    sp.expand(2 * _N * _L - _L): ("R-no-n", ""),
}


def formula_slip(f: sp.Expr) -> tuple[str, str]:
    """The [working] key and code of R written as ``f`` (expanded): a formula of
    :data:`FORMULAS`, v where the formula has L (either sign), or simply another formula."""
    if f in FORMULAS:
        return FORMULAS[f]
    if f.has(_V) and (
        sp.expand(f.subs(_V, -_L)) in (_NOTES_R, sp.expand(-_NOTES_R))
        or sp.expand(f.subs(_V, _L)) == _NOTES_R
    ):
        return "R-v-for-L", ""
    return "R-formula", ""
