"""The notes' number forms and what a value is, for choosing brackets.

The surd rule (27/(19√14) rather than 27√14/266), a line in one variable written constant first
(1 + t), names split into letter and subscript (P0 → P₀), and the small tests every style uses to
decide where brackets go.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterator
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


def _surd_parts(expr: Any) -> tuple[sp.Rational, int] | None:
    """(c, k) when expr = c·√k with c a rational non-integer and k a whole number > 1."""
    if not isinstance(expr, sp.Mul):
        return None
    c, r = expr.as_coeff_Mul()
    if not (c.is_Rational and not c.is_Integer and r.is_Pow and r.exp == sp.S.Half):
        return None
    if not (r.base.is_Integer and r.base > 1):
        return None
    return c, int(r.base)


def _surd(expr: Any, forced: frozenset[int] = frozenset()) -> tuple[int, int, int] | None:
    """(p, q, k) when expr = c·√k, c a rational non-integer and c·k = p/q: the notes' p/(q√k).

    √3/2 stays √3/2 rather than 3/(2√3), unless k is in ``forced`` (a vector whose other
    components are written over √k: (−8/(19√14), −8/(19√14), 28/(19√14))).
    """
    parts = _surd_parts(expr)
    if parts is None:
        return None
    c, k = parts
    ck = c * k
    if ck.q != 1 and ck.p % k == 0 and k not in forced:
        return None  # √3/2 stays √3/2 rather than 3/(2√3); −5√14/133 becomes −10/(19√14)
    return int(ck.p), int(ck.q), k


def _common_surds(items: Any) -> frozenset[int]:
    """The radicands k for which some component of a vector takes the p/(q√k) form: then
    every component that is a fraction times √k takes it too."""
    return frozenset(form[2] for x in items if (form := _surd(_math(x))) is not None)


def _vectors(value: Any) -> Iterator[tuple]:
    """Every vector in a value (a line of working may hold several): their components."""
    if isinstance(value, Vec3):
        yield value.as_tuple()
    elif isinstance(value, (tuple, list)):
        yield tuple(value)
    elif dataclasses.is_dataclass(value) and not isinstance(value, type):
        for f in dataclasses.fields(value):
            part = getattr(value, f.name)
            if f.name == "items":  # a tuple of items (Eq, Terms …), not a vector
                for item in part:
                    yield from _vectors(item)
            else:
                yield from _vectors(part)


def _line_surds(value: Any) -> frozenset[int]:
    """The radicands written over √k in any vector of a line: every vector of the line then
    writes its fractions of √k over √k, so (−√2/5, −2√2/5, 0) − (−1/√2, 0, −1/√2) reads
    (−2/(5√2), −4/(5√2), 0) − (−1/√2, 0, −1/√2), as the result (3/(5√2), −4/(5√2), 1/√2) does."""
    return frozenset().union(*(_common_surds(v) for v in _vectors(value)))


def _radicand(term: sp.Expr) -> int:
    """k for a term c·√k (c rational), else 0: the order of the surd terms of a number."""
    _, r = term.as_coeff_Mul()
    if r.is_Pow and r.exp == sp.S.Half and r.base.is_Integer:
        return int(r.base)
    return 0


def _number_order(expr: sp.Expr, terms: list) -> list:
    """A number's terms with its rational part first, then the surds by radicand: −1 + √7,
    3 − √5, √2 − √7 (sympy would write √5/2 + 3/2 and −√7 − 1)."""
    if not (expr.is_number and expr.is_Add):
        return terms
    rational = [a for a in terms if a.is_Rational]
    rest = sorted((a for a in terms if not a.is_Rational), key=_radicand)
    return rational + rest


def _over_one_denominator(expr: Any) -> tuple[sp.Expr, sp.Integer] | None:
    """(a, d) when the number expr (a sum such as 3/2 − √5/2) is a/d with whole coefficients in
    a and d > 1 the largest denominator of its terms: the roots (3 ± √5)/2 print as (3 − √5)/2
    and (3 + √5)/2, 1/2 + √6/6 as (3 + √6)/6. Terms whose denominators do not all divide the
    largest (1/10 + 5/√41) stay apart: None."""
    if not (isinstance(expr, sp.Add) and expr.is_number):
        return None
    coefficients = [term.as_coeff_Mul()[0] for term in expr.args]
    if not all(c.is_Rational for c in coefficients):
        return None
    denominators = [int(c.q) for c in coefficients]
    d = max(denominators)
    if d == 1 or any(d % q for q in denominators):
        return None
    return sp.Add(*(d * term for term in expr.args)), sp.Integer(d)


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
