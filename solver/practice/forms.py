"""The form an answer must have at each level, checked on what the engine found.

``easy``: whole numbers and halves (and, for reflections, unit vectors a/√k with whole a);
``notes``: small fractions as in the notes (2/3, 11/3, 7/10) and single surds such as 1/√6;
``hard``: surds too (1/2 − 2√6/3, a sum of at most two surd terms), still of a size to work by
hand. A problem whose engine answer is not of its level's form is drawn again.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import sympy as sp

from ..core.vector import Vec3


@dataclass(frozen=True)
class Form:
    max_den: int  # largest denominator of a rational part (of a in a/√k for a surd)
    max_abs: int  # largest size of any number
    max_terms: int  # 1: a rational or one surd term; 2: r + q√k
    surds: bool  # surds allowed at all
    max_radicand: int = 100


FORMS = {
    "easy": Form(max_den=2, max_abs=20, max_terms=1, surds=False),
    "notes": Form(max_den=12, max_abs=40, max_terms=1, surds=True),
    "hard": Form(max_den=60, max_abs=200, max_terms=2, surds=True, max_radicand=2000),
}


def numbers(value: Any) -> Iterator[sp.Expr]:
    """Every number inside an answer part (a vector's components, a list's items, faces)."""
    if isinstance(value, str) or value is None:
        return
    if isinstance(value, Vec3 | list | tuple | frozenset | set):
        for item in value:
            yield from numbers(item)
        return
    if isinstance(value, sp.Basic):
        yield value
    # anything else (a face's axis number) is not part of the answer's form


def _term_ok(term: sp.Expr, form: Form, surds: bool) -> bool:
    q, rest = term.as_coeff_Mul()
    if not q.is_Rational:
        return False
    if rest == 1:
        return q.q <= form.max_den
    if not (surds and rest.is_Pow and rest.exp == sp.S.Half and rest.base.is_Integer):
        return False
    k = int(rest.base)
    return k <= form.max_radicand and min(q.q, (q * k).q) <= form.max_den


def fits(value: sp.Expr, level: str, surds: bool | None = None) -> bool:
    """True when the number is of the level's form (``surds`` overrides the level's default)."""
    form = FORMS[level]
    allow = form.surds if surds is None else surds
    value = sp.nsimplify(value) if isinstance(value, sp.Float) else value
    if not value.is_number or value.is_real is False or value.has(sp.oo, -sp.oo, sp.zoo, sp.nan):
        return False
    terms = sp.Add.make_args(sp.expand(value))
    if len(terms) > form.max_terms:
        return False
    if not all(_term_ok(t, form, allow) for t in terms):
        return False
    return abs(float(value)) <= form.max_abs


def all_fit(parts: dict[str, Any], level: str, surds: bool | None = None) -> bool:
    return all(fits(x, level, surds) for v in parts.values() for x in numbers(v))


def has_surd(parts: dict[str, Any]) -> bool:
    return any(not x.is_Rational for v in parts.values() for x in numbers(v))
