"""When a number the student wrote is the exact value: equality, the digits rule, tolerances.

* Exact forms compare exactly (``√2/2``, ``1/√2`` and ``sqrt(2)/2`` are one value).
* A decimal is read from its raw text, so its precision is the place of its last digit written
  (``0.50`` is written to hundredths). It passes when it is the exact value rounded or truncated
  to that place, and has at least two significant figures (WeBWorK's "digits" rule: for π,
  3.14, 3.141 and 3.142 pass, 3.143 and 3.15 fail).
* Near zero (``|exact| < 0.001``) a decimal passes within an absolute 0.0005.
* ``Rules(relative=REL)`` replaces the digits rule: any number within ``REL·|exact|`` passes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from decimal import ROUND_DOWN, ROUND_HALF_UP, Context, Decimal
from functools import lru_cache

import sympy as sp

from ..core.exact import sign
from ..parse import Token

ZERO_LEVEL = Decimal("0.001")
ZERO_TOL = Decimal("0.0005")
MIN_FIGURES = 2
_CTX = Context(prec=60)
_NUMBER = re.compile(r"(\d*)(?:[.\u00b7\u22c5\u2219](\d*))?(?:[eE]([+\-\u2212]?)(\d+))?\Z")


@dataclass(frozen=True)
class Rules:
    """How numbers are compared: the digits rule (default) or a relative tolerance."""

    relative: float | None = None

    @property
    def mode(self) -> str:
        return "digits" if self.relative is None else "relative"


DIGITS = Rules()


@dataclass(frozen=True)
class Written:
    """A number as the student wrote it: its exact ``value`` and, for a literal, its digits.

    ``literal`` is 'decimal' (a point or an exponent), 'integer' (bare digits) or None (an
    expression such as 1/√2). ``figures`` are its significant figures, ``place`` the value of
    its last digit (0.01 for 0.50).
    """

    value: sp.Expr
    text: str = ""
    literal: str | None = None
    figures: int = 0
    place: Decimal | None = None


def written(value: sp.Expr, tokens: list[Token]) -> Written:
    """What the tokens of one number say about how it was written."""
    text = "".join(t.text for t in tokens)
    rest = list(tokens)
    negative = False
    while rest and rest[0].kind == "op" and rest[0].text in "+-":
        negative ^= rest.pop(0).text == "-"
    if len(rest) != 1 or rest[0].kind != "num":
        return Written(value, text)
    m = _NUMBER.match(rest[0].text)
    if m is None:
        return Written(value, text)
    whole, frac, esign, exp = m.groups()
    frac = frac or ""
    exponent = int(exp or 0) * (-1 if esign in ("-", "\u2212") else 1)
    digits = (whole + frac).lstrip("0")
    literal = "integer" if rest[0].plain else "decimal"
    if literal == "integer" and digits.rstrip("0"):
        exponent += len(digits) - len(digits.rstrip("0"))  # 120 is written to the tens
        digits = digits.rstrip("0")
    place = Decimal(1).scaleb(exponent - len(frac))
    return Written(value, ("-" if negative else "") + rest[0].text, literal, len(digits), place)


@lru_cache(maxsize=65536)
def approx(value: sp.Expr) -> Decimal:
    """``value`` to 50 significant figures, for fast comparisons and rounding."""
    if value.is_Rational:
        return _CTX.divide(Decimal(int(value.p)), Decimal(int(value.q)))
    return Decimal(str(sp.N(value, 50)))


@lru_cache(maxsize=65536)
def same(a: sp.Expr, b: sp.Expr) -> bool:
    """Exact equality of two constants; a cheap 50-digit test first, a proof only when close."""
    if a.is_Rational and b.is_Rational:
        return a == b
    fa, fb = approx(a), approx(b)
    scale = max(abs(fa), abs(fb), Decimal(1))
    if abs(fa - fb) > scale * Decimal("1e-40"):
        return False
    return sign(a - b) == 0


def at_place(exact: Decimal, place: Decimal, how: str = ROUND_HALF_UP) -> Decimal:
    """``exact`` rounded (half away from zero) or truncated (``ROUND_DOWN``) to ``place``."""
    return _CTX.multiply(_CTX.divide(exact, place).to_integral_value(rounding=how), place)


def agree(w: Written, exact: sp.Expr, rules: Rules = DIGITS) -> str | None:
    """How ``w`` is the exact value: 'exact', 'digits', 'zero', 'tolerance'; None when it is not."""
    if same(w.value, exact):
        return "exact"
    e, g = approx(exact), approx(w.value)
    near_zero = abs(e) < ZERO_LEVEL
    if rules.relative is not None:
        if near_zero:
            return "zero" if abs(g - e) <= ZERO_TOL else None
        return "tolerance" if abs(g - e) <= Decimal(repr(rules.relative)) * abs(e) else None
    if w.literal != "decimal" or w.place is None:
        return None
    if near_zero:
        return "zero" if abs(g - e) <= ZERO_TOL else None
    if w.figures < MIN_FIGURES:
        return None
    for how in (ROUND_HALF_UP, ROUND_DOWN):
        if g == at_place(e, w.place, how):
            return "digits"
    return None


def rounding(w: Written, exact: sp.Expr) -> dict | None:
    """Why a literal that is not the exact value is nearly it, or None.

    'few': it is the value to the place written, but with fewer than two significant figures
    (5 for 34/7); 'whole': it is the value rounded to a whole number of two or more figures,
    which is read as exact (12 for 12.3); 'fewer': it is the value only to ``figures`` figures,
    fewer than written (4.850 for 34/7); 'early': it is off by a unit or so in its last digit
    (rounded too early). A 0 is never a rounding of a value that is not near zero.
    """
    if w.literal is None or w.place is None or same(w.value, exact):
        return None
    e, g = approx(exact), approx(w.value)
    if abs(e) < ZERO_LEVEL or g == 0:
        return None
    if any(g == at_place(e, w.place, how) for how in (ROUND_HALF_UP, ROUND_DOWN)):
        if w.literal == "integer" and w.figures >= MIN_FIGURES:
            return {"why": "whole"}
        return {"why": "few", "figures": w.figures}
    for k in range(1, max(w.figures, 1)):
        place = w.place.scaleb(k)
        if _CTX.divide(g, place) != _CTX.divide(g, place).to_integral_value():
            break
        if any(g == at_place(e, place, how) for how in (ROUND_HALF_UP, ROUND_DOWN)):
            return {"why": "fewer", "figures": w.figures - k, "written": w.figures}
    if abs(g - e) <= 2 * w.place and w.literal == "decimal":
        return {"why": "early"}
    return None
