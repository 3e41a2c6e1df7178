"""Small structured values for the working the notes show unsimplified.

sympy simplifies as it builds (``2*0`` is ``0``, ``1/sqrt(6)`` is ``sqrt(6)/6``), but the notes
write ``(1 + t) + 2(0) − (−2t) − 3 = 0``. These values keep such lines as structure; each output
format prints them once, in :mod:`solver.printing`. None of them is ever a pre-formatted string.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from ..record import frozen

Math = Any  # a sympy Expr, a Vec3, or one of the classes below


@frozen
class Sym:
    """A named quantity: ``t``, ``x``; with ``vector=True`` a vector such as n, v, L, R, P0, C."""

    name: str
    vector: bool = False


@frozen
class Norm:
    """‖expr‖, or ‖expr‖² with ``squared=True``."""

    expr: Math
    squared: bool = False


@frozen
class Scaled:
    """coef(expr) written as the notes write it: 2(0), −(−2t), (1/√3)(1, 1, 1)."""

    coef: Math
    expr: Math


@frozen
class Squared:
    """(expr)², brackets kept."""

    expr: Math


@frozen
class Terms:
    """a + b − c …: the terms in this order, a negative term joined with a minus sign."""

    items: tuple[Math, ...]


@frozen
class Dot:
    """a·b, unevaluated."""

    left: Math
    right: Math


@frozen
class Product:
    """a·b·c for scalars, unevaluated (√14·√57)."""

    items: tuple[Math, ...]


@frozen
class Over:
    """numerator / denominator, unevaluated: (1, 1, 1)/‖v‖, (4, 0, 0)/4."""

    numerator: Math
    denominator: Math


@frozen
class Applied:
    """f(arg): P(1), P(11/3)."""

    name: Math
    arg: Math


@frozen
class Eq:
    """a = b = c …: a chain of equal things, as the notes align them."""

    items: tuple[Math, ...]


@frozen
class Relation:
    """left op right for op in '<', '>', '≤', '≥', '≠', '∈'."""

    left: Math
    op: str
    right: Math


@frozen
class Range:
    """The closed interval [lo, hi] of t (lo may be −∞, hi may be ∞)."""

    lo: Math
    hi: Math


@frozen
class Approx:
    """A decimal beside an exact value: ≈ 0.6667."""

    value: Math


@frozen
class PlusMinus:
    """a ± b (the quadratic formula)."""

    left: Math
    right: Math


@lru_cache(maxsize=512)
def sym(name: str, vector: bool = False) -> Sym:
    """Sym(name, vector), made once for each name (the working names x, y, z, t … often)."""
    return Sym(name, vector)


def eq(*items: Math) -> Eq:
    return Eq(tuple(items))


def terms(*items: Math) -> Terms:
    return Terms(tuple(items))


@frozen
class Implicit:
    """A product written by juxtaposition, no sign between: ‖v‖²t², 2(P0·v)t, 2(−3)t."""

    items: tuple[Math, ...]


@frozen
class Listing:
    """Items separated by commas, no brackets: x = 0, x = 5, y = 0 …"""

    items: tuple[Math, ...]


@frozen
class Phrase:
    """Words inside a sentence, by key (``[phrases]`` in templates/): 'the edge where x = 5
    and z = −2 meet'. ``values`` fill its {placeholders} as a step's values fill a sentence."""

    key: str
    values: dict
