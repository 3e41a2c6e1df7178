"""Which numbers a Moodle numerical blank accepts: exactly the numbers ``check`` accepts under
the same number rule, said as Moodle can say it.

Moodle compares a value with each answer of a blank in turn (within its tolerance, the first
that matches wins); it cannot see how a number was written. So a blank lists:

* under the tolerance rules (relative, absolute), one answer: the value with the rule's tolerance;
* under the figures rule near zero (|exact| < 0.001), the value within ±0.0005;
* under the digits rules otherwise, one exact answer (tolerance 0) per value the checker accepts
  when written at some decimal place (rounded, or cut short when the rule allows it, with enough
  figures or places), from the coarsest place down to :data:`FIGURES` significant figures. Each
  is asked of the checker's own number rule (:func:`solver.check.numbers.agree`), so the two
  cannot drift apart. 1.76 is not 5/3 to two figures, so it is not listed; 1.7, 1.66, 1.67 … are.

What Moodle cannot say: a number whose verdict depends on how it is written rather than its value
(1.70 is refused by ``check``, which reads it as claiming a hundredth, but it is the value 1.7; a
whole number 17 is exact to ``check`` while 17.0 is a rounding). Moodle gives such a value the
marks of its right writing. Numbers of more than :data:`FIGURES` figures are beyond what a
double (Moodle's arithmetic) tells apart at 10⁻¹⁴.
"""

from __future__ import annotations

from decimal import ROUND_DOWN, Decimal
from functools import lru_cache

import sympy as sp

from ..check.numbers import ZERO_LEVEL, ZERO_TOL, agree, approx, at_place, literal
from ..check.rules import Rules

#: the most significant figures a listed answer has
FIGURES = 12
#: significant digits of the value a tolerance answer is given (far beyond any tolerance)
DIGITS = 17


def value(exact: sp.Expr) -> Decimal:
    """``exact`` to :data:`DIGITS` significant digits."""
    e = approx(exact)
    if e == 0:
        return Decimal(0)
    return e.quantize(Decimal(1).scaleb(e.adjusted() - DIGITS + 1)).normalize()


def tolerance(exact: sp.Expr, rules: Rules) -> Decimal:
    """The tolerance of the one answer of a tolerance rule (or of the figures rule near zero)."""
    e = approx(exact)
    if rules.relative is not None:
        return ZERO_TOL if abs(e) < ZERO_LEVEL else Decimal(repr(rules.relative)) * abs(e)
    if rules.absolute is not None:
        return Decimal(repr(rules.absolute))
    return ZERO_TOL


def _written(d: Decimal) -> str:
    return format(d, "f")


def passes(text: str, exact: sp.Expr, rules: Rules) -> bool:
    """Whether ``check`` accepts the number typed as ``text`` (a plain decimal) for ``exact``."""
    negative = text.startswith("-")
    digits = text[1:] if negative else text
    w = literal(sp.Rational(digits) * (-1 if negative else 1), digits, "." not in digits, negative)
    return agree(w, exact, rules) is not None


@lru_cache(maxsize=4096)
def answers(exact: sp.Expr, rules: Rules) -> tuple[tuple[Decimal, Decimal], ...]:
    """The (value, tolerance) answers of a blank for ``exact`` under ``rules``, in order."""
    e = approx(exact)
    near_zero = rules.digits == "figures" and abs(e) < ZERO_LEVEL
    if not rules.by_digits or near_zero:
        return ((value(exact), tolerance(exact, rules)),)
    top = e.adjusted() + 1 if e != 0 else 0
    finest = top - FIGURES
    if rules.digits == "places":
        finest = min(finest, -rules.at_least)
    out: dict[Decimal, Decimal] = {}  # each value once, as it is rightly written
    for k in range(top, finest - 1, -1):
        place = Decimal(1).scaleb(k)
        ways = [at_place(e, place)]
        if rules.truncation:
            ways.append(at_place(e, place, ROUND_DOWN))
        for c in ways:
            if c.normalize() not in out and passes(_written(c), exact, rules):
                out[c.normalize()] = c
    return tuple((c, Decimal(0)) for c in out.values())
