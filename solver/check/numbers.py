"""When a number the student wrote is the exact value, under the number rule in force
(:mod:`solver.check.rules`), and, when it is not, whether it is nearly the value and how.

* Exact forms compare exactly (``√2/2``, ``1/√2`` and ``sqrt(2)/2`` are one value); so does a
  decimal that is exactly the value (``0.5`` for 1/2).
* A decimal is read from its raw text: its precision is the place of its last digit written
  (``0.50`` is written to hundredths). Under the digits rules it passes when it is the exact value
  rounded (half away from zero), or cut short if the rule allows it, at that place, and has enough
  significant figures (``figures``) or decimal places (``places``). For π and two figures with
  truncation: 3.14, 3.141 and 3.142 pass, 3.143 and 3.15 fail.
* Near zero (``|exact| < 0.001``) the figures and relative rules are absolute: within 0.0005.
* A tolerance rule accepts any number (a decimal, a whole number or an exact form) within it.

A value of several numbers (a point, a direction) and a line of working's values are judged
under the same rule in :mod:`.values`.

Everything here works on :class:`~decimal.Decimal` values: a literal is its exact decimal, an
exact value its 50-digit approximation, so judging a decimal never builds a sympy expression.
"""

from __future__ import annotations

from collections.abc import Callable
from decimal import ROUND_DOWN, ROUND_HALF_UP, Context, Decimal
from fractions import Fraction
from functools import lru_cache

import sympy as sp

from ..core.exact import sign
from ..parse.answer.written import KEPT, Written, literal, written
from .rules import DIGITS, Rules

ZERO_LEVEL = Decimal("0.001")
ZERO_TOL = Decimal("0.0005")
#: how many units of the tolerance a number may be off and still be called close to the value
CLOSE = 10
_CTX = Context(prec=60)


def _key(value: sp.Expr):
    """A number's key in the caches below: a Rational's (p, q), whose hash is Python's own
    (sympy's takes three Python calls, and the checker looks values up all the time); any
    other value itself."""
    return (value.p, value.q) if value.is_Rational else value


class Kept(dict):
    """A cache of at most :data:`KEPT` entries, emptied when full: a class of answers that
    each hold numbers of their own keeps no more than that, and what is met again and again
    (the exercise's own values) is back after the next answer."""

    def put(self, key, value):
        if len(self) >= KEPT:
            self.clear()
        self[key] = value
        return value


_APPROX, _FRACTION, _TERMINATES, _SAME, _AGREE, _NEAR = (Kept() for _ in range(6))


def approx(value: sp.Expr) -> Decimal:
    """``value`` to 50 significant figures, for fast comparisons and rounding."""
    if value.is_Rational:
        key = (value.p, value.q)  # _key, written out: called most
        found = _APPROX.get(key)
        if found is None:
            found = _APPROX.put(key, _CTX.divide(Decimal(int(value.p)), Decimal(int(value.q))))
        return found
    kept = _APPROX.get(id(value))  # a surd by the object itself: no sympy hash nor ==
    if kept is not None and kept[0] is value:
        return kept[1]
    found = Decimal(str(sp.N(value, 50)))
    _APPROX.put(id(value), (value, found))  # the value kept with it: its id stays its own
    return found


def _fraction(value: sp.Expr) -> Fraction | None:
    if not value.is_Rational:
        return None
    key = (value.p, value.q)
    found = _FRACTION.get(key)
    return found if found is not None else _FRACTION.put(key, Fraction(int(value.p), int(value.q)))


def is_exactly(w: Written, exact: sp.Expr) -> bool:
    """Whether the number written is exactly ``exact`` (a literal never equals a surd)."""
    if w.decimal is None:
        return same(w.value, exact)
    return _terminates(exact) and approx(exact) == w.decimal


def _terminates(value: sp.Expr) -> bool:
    """Whether ``value`` is a decimal short enough for :func:`approx` (60 digits) to hold it
    exactly: only such a value can equal a literal (which has at most 40 digits)."""
    if not value.is_Rational:
        return False
    key = (value.p, value.q)
    found = _TERMINATES.get(key)
    if found is not None:
        return found
    q = int(value.q)
    twos = fives = 0
    while q % 2 == 0:
        q //= 2
        twos += 1
    while q % 5 == 0:
        q //= 5
        fives += 1
    short = q == 1 and len(str(abs(int(value.p)))) + max(twos, fives) <= 55  # approx is exact
    return _TERMINATES.put(key, short)


def same(a: sp.Expr, b: sp.Expr) -> bool:
    """Exact equality of two constants; a cheap 50-digit test first, a proof only when close."""
    if a.is_Rational and b.is_Rational:
        return a.p == b.p and a.q == b.q
    key = (_key(a), _key(b))
    found = _SAME.get(key)
    if found is not None:
        return found
    fa, fb = approx(a), approx(b)
    scale = max(abs(fa), abs(fb), Decimal(1))
    if abs(fa - fb) > scale * Decimal("1e-40"):
        return _SAME.put(key, False)
    return _SAME.put(key, sign(a - b) == 0)


def at_place(exact: Decimal, place: Decimal, how: str = ROUND_HALF_UP) -> Decimal:
    """``exact`` rounded (half away from zero) or truncated (``ROUND_DOWN``) to ``place``."""
    return exact.quantize(place, rounding=how, context=_CTX)


def value_of(w: Written) -> Decimal:
    """The number written, as a Decimal (exact for a literal)."""
    return w.decimal if w.decimal is not None else approx(w.value)


def allowed(exact: Decimal, rules: Rules) -> Decimal:
    """How far a number may be from ``exact`` under a tolerance rule."""
    if rules.relative is not None:
        if abs(exact) < ZERO_LEVEL:
            return ZERO_TOL
        return _tol(rules.relative) * abs(exact)
    return _tol(rules.absolute)


@lru_cache(maxsize=64)
def _tol(value: float | None) -> Decimal:
    return Decimal(repr(value))


def enough(w: Written, rules: Rules) -> bool:
    """Whether a decimal has the figures (or places) the rule asks for."""
    if rules.digits == "places":
        return w.places >= rules.at_least
    return w.figures >= rules.at_least


def agree(w: Written, exact: sp.Expr, rules: Rules = DIGITS) -> str | None:
    """How ``w`` is the exact value: 'exact', 'digits' (rounded), 'truncated' (cut short),
    'zero' (near zero) or 'tolerance'; None when it is not. Kept as :func:`_by_objects`
    keeps it, written out here: about ten calls an answer."""
    if exact.is_Rational:
        key = (id(w), id(rules), exact.p, exact.q)
        found = _AGREE.get(key)
        if found is not None and found[0] is w and found[1] is rules:
            return found[3]
    else:
        key = (id(w), id(rules), id(exact))
        found = _AGREE.get(key)
        if found is not None and found[0] is w and found[1] is rules and found[2] is exact:
            return found[3]
    result = _agree(w, exact, rules)
    _AGREE.put(key, (w, rules, exact, result))
    return result


def _by_objects(kept: Kept, w: Written, exact: sp.Expr, rules: Rules, work: Callable):
    """``work(w, exact, rules)``, kept by the objects themselves, each held in its entry so
    that its id stays its own (a Rational by its p and q): no Python ``__hash__`` nor sympy's
    ``==`` on each of the many calls."""
    rational = exact.is_Rational
    key = (id(w), id(rules), exact.p, exact.q) if rational else (id(w), id(rules), id(exact))
    found = kept.get(key)
    if (
        found is not None
        and found[0] is w
        and found[1] is rules
        and (rational or found[2] is exact)
    ):
        return found[3]
    result = work(w, exact, rules)
    kept.put(key, (w, rules, exact, result))
    return result


def _agree(w: Written, exact: sp.Expr, rules: Rules) -> str | None:
    if is_exactly(w, exact):
        return "exact"
    if w.decimal is None and rules.by_digits:
        return None  # an exact form that is not the value
    g, e = value_of(w), approx(exact)
    if not rules.by_digits:
        if abs(g - e) > allowed(e, rules):
            return None
        return "zero" if rules.relative is not None and abs(e) < ZERO_LEVEL else "tolerance"
    if w.literal != "decimal" or w.place is None:
        return None
    if rules.digits == "figures" and abs(e) < ZERO_LEVEL:
        return "zero" if abs(g - e) <= ZERO_TOL else None
    if not enough(w, rules):
        return None
    if g == at_place(e, w.place):
        return "digits"
    if rules.truncation and g == at_place(e, w.place, ROUND_DOWN):
        return "truncated"
    return None


def near_miss(w: Written, exact: sp.Expr, rules: Rules = DIGITS) -> dict | None:
    """Why a number that is not the value is nearly it (a dict the caller may change), or None
    when it is simply wrong: see :func:`_near_miss`."""
    found = _near_miss(w, exact, rules)
    return None if found is None else dict(found)


def _near_miss(w: Written, exact: sp.Expr, rules: Rules) -> dict | None:
    """Each number's near miss, worked out once (see :func:`_why_near`)."""
    return _by_objects(_NEAR, w, exact, rules, _why_near)


def _why_near(w: Written, exact: sp.Expr, rules: Rules) -> dict | None:
    """Why a number that is not the value is nearly it, or None when it is simply wrong.

    ``why`` is 'few' (a decimal right to the digit written, but too few figures or places),
    'truncated' (cut short where the rule asks for rounding), 'whole' (a whole number that is
    the value rounded, however few its figures: whole numbers are exact, so one that is not the
    value rounded is simply wrong), 'fewer' (right only to fewer figures than written),
    'last-digit' (one unit out in its last digit) or 'tolerance' (close, outside the
    tolerance). A sign slip, a number of another size, and a value the student could have
    written exactly to the digits given are never near misses.
    """
    if w.literal is None or w.place is None or is_exactly(w, exact):
        return None
    g, e = value_of(w), approx(exact)
    if g == 0 or (abs(e) < ZERO_LEVEL and rules.kind != "places"):
        return None
    if (g > 0) != (e > 0):
        return None  # the sign is wrong: not a rounding slip
    if not rules.by_digits:
        off, limit = abs(g - e), allowed(e, rules)
        if off <= CLOSE * limit:
            shown_off, shown_limit = _apart(off, limit)
            return {"why": "tolerance", "off": shown_off, "allowed": shown_limit}
        return None
    if w.place > Decimal(1).scaleb(e.adjusted()):
        return None  # written to a place above the value's first digit: another size of number
    rounded, cut = at_place(e, w.place), at_place(e, w.place, ROUND_DOWN)
    if w.literal == "integer":  # exact, never 'right to the digits written' (number-rules.md)
        return {"why": "whole"} if g == rounded else None
    if g in (rounded, cut):
        if not enough(w, rules):
            return _few(w, e, rules)
        if g != rounded and not rules.truncation:
            return {"why": "truncated", "suggest": _plain(rounded)}
        return None
    for k in range(1, max(w.figures, 1)):
        place = w.place.scaleb(k)
        if g != at_place(g, place):
            break
        if g in (at_place(e, place), at_place(e, place, ROUND_DOWN)):
            return {"why": "fewer", "figures": w.figures - k, "written": w.figures}
    if _fraction(exact) is not None and e == rounded:
        return None  # the value is exact to the digits written: nothing to round
    if abs(g - rounded) == w.place and w.literal == "decimal":
        return {"why": "last-digit", "suggest": _plain(rounded)}
    return None


def _few(w: Written, e: Decimal, rules: Rules) -> dict:
    return {
        "why": "few-places" if rules.digits == "places" else "few",
        "figures": w.figures,
        "places": w.places,
        "at_least": rules.at_least,
        "suggest": written_to(e, rules, w),
    }


def written_to(e: Decimal, rules: Rules, w: Written | None = None) -> str:
    """``e`` as the rule asks it written (at least the digits ``w`` shows): 0.4082 → 0.41."""
    if e == 0:
        return "0"
    if rules.digits == "places":
        place = Decimal(1).scaleb(-rules.at_least)
    else:
        place = Decimal(1).scaleb(e.adjusted() - max(rules.at_least, 1) + 1)
    if w is not None and w.place is not None and w.place < place:
        place = w.place
    return _plain(at_place(e, place))


def suggestion(exact: sp.Expr, rules: Rules, w: Written | None = None) -> str:
    """The exact value as the rule asks it written: itself when it is a short decimal."""
    f = _fraction(exact)
    if f is not None and f.denominator == 1:
        return str(f.numerator)
    return written_to(approx(exact), rules, w)


def rounded_to(exact: sp.Expr, places: int) -> str:
    """The exact value rounded to ``places`` decimal places, as a sentence shows it (−0.380)."""
    shown = _plain(at_place(approx(exact), Decimal(1).scaleb(-places)))
    return "−" + shown[1:] if shown.startswith("-") else shown


def _plain(d: Decimal) -> str:
    """A Decimal in positional notation (no exponent): 0.0017, 1.70, 12."""
    return format(d, "f")


def _apart(off: Decimal, limit: Decimal) -> tuple[str, str]:
    """How far a number is and how far it may be, each to the same place, with the figures
    that make the one larger than the other as it is: 0.0103… beyond ±0.01 is "0.0103" and
    "0.0100" (both "0.010" said it was no further than allowed)."""
    for figures in range(2, 30):
        place = Decimal(1).scaleb(off.adjusted() - figures + 1)
        shown_off, shown_limit = at_place(off, place), at_place(limit, place)
        if shown_off > shown_limit:
            break
    return _plain(shown_off), _plain(shown_limit)


def slack(w: Written, rules: Rules, tight: bool = False) -> Decimal:
    """How far the written number may be from what it stands for (0 for exact forms): a unit
    in its last place (rounded or cut short), or half of one when ``tight`` (rounded only)."""
    if rules.relative is not None:
        return abs(approx(w.value)) * Decimal(repr(rules.relative)) + ZERO_TOL
    if rules.absolute is not None:
        return Decimal(repr(rules.absolute))
    if w.literal == "decimal" and w.place is not None:
        return w.place / 2 if tight else w.place
    return Decimal(0)


__all__ = [
    "ZERO_LEVEL",
    "ZERO_TOL",
    "Written",
    "agree",
    "approx",
    "at_place",
    "is_exactly",
    "literal",
    "near_miss",
    "rounded_to",
    "same",
    "suggestion",
    "value_of",
    "written",
]
