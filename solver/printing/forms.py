"""The notes' number forms and what a value is, for choosing brackets.

The surd rule (27/(19√14) rather than 27√14/266), a line in one variable written constant first
(1 + t), names split into letter and subscript (P0 → P₀), and the small tests every style uses to
decide where brackets go.
"""

from __future__ import annotations

import re
from fractions import Fraction
from typing import Any

import sympy as sp

from solver.core.vector import Vec3
from solver.core.working import Applied, Approx, Eq, Norm, PlusMinus, Relation, Scaled, Sym, Terms

_GREEK = {"alpha": "α", "beta": "β", "gamma": "γ", "delta": "δ", "theta": "θ", "lambda": "λ"}
_GREEK |= {"mu": "μ", "pi": "π", "phi": "φ", "omega": "ω", "Omega": "Ω", "Pi": "Π", "Delta": "Δ"}


def _math(x: Any) -> Any:
    """ints, Fractions and floats as sympy numbers, lists as tuples; everything else as is."""
    if isinstance(x, bool):
        raise TypeError("a truth value is not a number")
    if isinstance(x, int):
        return sp.Integer(x)
    if isinstance(x, Fraction):
        return sp.Rational(x.numerator, x.denominator)
    if isinstance(x, float):
        return sp.Float(x)
    if isinstance(x, list):
        return tuple(x)
    return x


def _is_vector(x: Any) -> bool:
    return isinstance(x, (Vec3, tuple, list))


def _sumlike(x: Any) -> bool:
    """Prints with an operator looser than a product, so needs brackets inside one."""
    return isinstance(x, (sp.Add, Terms, PlusMinus, Eq, Relation, Approx))


def _letter(x: Any) -> bool:
    """Prints as one name: t, t², v, ‖v‖, P(1); juxtaposes after a coefficient (2t, 2v)."""
    if isinstance(x, sp.Pow):
        return x.base.is_Symbol and x.exp.is_Integer and x.exp > 0
    return isinstance(x, (sp.Symbol, Sym, Norm, Applied))


def _simple(x: Any) -> bool:
    """Needs no brackets as a denominator: a name, a vector, a whole number, √k."""
    x = _math(x)
    if _letter(x) or _is_vector(x) or (isinstance(x, sp.Integer) and x >= 0):
        return True
    return isinstance(x, sp.Pow) and x.exp == sp.S.Half and _simple(x.base)


def _split_sign(x: Any) -> tuple[bool, Any]:
    """(True, −x) when the sympy value x prints with a leading minus, else (False, x)."""
    x = _math(x)
    if isinstance(x, sp.Expr) and not x.is_Add and x.could_extract_minus_sign():
        return True, -x
    if isinstance(x, Scaled):  # −4(2)(4): the sign of the innermost coefficient
        neg, coef = _split_sign(x.coef)
        if neg:
            return True, Scaled(coef, x.expr)
    return False, x


def _surd(expr: sp.Expr) -> tuple[int, int, int] | None:
    """(p, q, k) when expr = c·√k, c a rational non-integer and c·k = p/q: the notes' p/(q√k)."""
    if not isinstance(expr, sp.Mul):
        return None
    c, r = expr.as_coeff_Mul()
    if not (c.is_Rational and not c.is_Integer and r.is_Pow and r.exp == sp.S.Half):
        return None
    if not (r.base.is_Integer and r.base > 1):
        return None
    ck = c * r.base
    if ck.q != 1 and ck.p % int(r.base) == 0:
        return None  # √3/2 stays √3/2 rather than 3/(2√3); −5√14/133 becomes −10/(19√14)
    return int(ck.p), int(ck.q), int(r.base)


def _linear_first(expr: sp.Expr, terms: list) -> list:
    """A line in one variable keeps the notes' order, constant first: 1 + t, 5 − t, 10 − 3t."""
    free = expr.free_symbols
    if len(free) != 1:
        return terms
    (x,) = free
    if not expr.is_polynomial(x) or sp.degree(expr, x) != 1:
        return terms
    return [a for a in terms if not a.has(x)] + [a for a in terms if a.has(x)]


def _split_name(name: str) -> tuple[str, str]:
    """'P0' → ('P', '0'), 'L_par' → ('L', 'par'), 'theta' → ('theta', '')."""
    m = re.fullmatch(r"([^\W\d_]+)_?([0-9]+|(?<=_)\w+)?", name)
    return (m.group(1), m.group(2) or "") if m else (name, "")
