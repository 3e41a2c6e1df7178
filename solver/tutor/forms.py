"""The form of an equation in t as the judge read it (a TEquation): whether its terms are
collected (one term for each power of t, as 2t² − 6t + 4 = 0 or 3t = 2, not (1 + t) − (−2t) − 3
= 0), and by what whole number it could still be divided (2 for 2t² − 6t + 4 = 0, as the notes
divide it). The tutor reads a student's equation as reaching the solution's step of the same
form (4t² − 12t + 8 = 0 is the collected quadratic, scaled), so the next hint is the step after
it, and writes the next step from the student's own equation in the form the notes' has.
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from ..core.exact import T, coefficients, proportional, rational_gcd


def collected(equation: Any) -> bool:
    """Each term a number times a power of t, and no power twice (3t = 2, 2t² − 6t = −4)."""
    powers = []
    for term, _ in equation.terms:
        if term == 0:
            continue
        coeff, power = sp.expand(term).as_coeff_exponent(T)
        if coeff.has(T) or not power.is_Integer:
            return False
        powers.append(power)
    return bool(powers) and len(powers) == len(set(powers))


def content(expr: sp.Expr) -> sp.Expr:
    """What the notes divide a collected equation by: the whole numbers' common factor (2 for
    2t² − 6t + 4), with the sign of its first coefficient; 1 when nothing divides it."""
    cs = coefficients(expr)
    if not cs or not all(c.is_Rational for c in cs) or all(c == 0 for c in cs):
        return sp.Integer(1)
    k = rational_gcd([abs(c) for c in cs if c != 0])
    return -k if cs[0] < 0 else k


def primitive(expr: sp.Expr) -> bool:
    return content(expr) == 1


def reaches(mine: Any, step: Any, true: bool, divided: bool = False) -> bool:
    """Whether the student's equation ``mine`` (a TEquation) reaches the solution's equation
    ``step``: the same form (collected or not; the notes' division of the equation before it,
    ``divided``, only when theirs needs no more dividing), and, when theirs is true of the
    problem (``true``), the same solutions."""
    if collected(mine) != collected(step):
        return False
    if divided and not primitive(mine.expr):
        return False
    return not true or proportional(mine.expr, step.expr)


__all__ = ["collected", "content", "primitive", "reaches"]
