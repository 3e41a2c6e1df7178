"""The values the expression grammar builds, and the arithmetic on them, with its limits.

A :class:`Term` is a sympy scalar together with two cheap bounds — its total degree in the
variables and how many terms it has when multiplied out — so a typed expression can never make
sympy expand something huge. A :class:`VecTerm` is three Terms. Every operation that could make a
value grow checks the limits first and raises :class:`~solver.errors.LimitError`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from functools import lru_cache, wraps
from math import comb
from typing import Any, ParamSpec, TypeVar

import sympy as sp

from ..core.vector import Vec3
from ..errors import LimitError, RaysolveError

_P = ParamSpec("_P")
_R = TypeVar("_R")

MAX_POWER = 4  # the largest exponent
MAX_DEGREE = 4  # the largest total degree of a polynomial in x, y, z, t
MAX_TERMS = 1000  # the most terms an expression may have when multiplied out
MAX_BITS = 665  # about 200 decimal digits in any numerator or denominator


@dataclass(frozen=True)
class Term:
    """A scalar: ``expr`` with bounds on its ``degree`` and its expanded ``size`` (terms)."""

    expr: sp.Expr
    degree: int = 0
    size: int = 1


@dataclass(frozen=True)
class VecTerm:
    """A vector of three Terms."""

    items: tuple[Term, Term, Term]

    def vec3(self) -> Vec3:
        return Vec3(*(c.expr for c in self.items))


Value = Term | VecTerm


def unwrap(value: Value) -> sp.Expr | Vec3:
    """The sympy scalar or the :class:`Vec3` a value stands for."""
    return value.vec3() if isinstance(value, VecTerm) else value.expr


def check_size(expr: sp.Expr) -> None:
    """Refuse numbers with more than about 200 digits."""
    if _too_big(expr):
        raise LimitError(
            "a number in this calculation has more than 200 digits: raysolve refuses "
            "numbers that large"
        )


def _too_big(expr: sp.Expr) -> bool:
    """Whether any rational in the tree has more than MAX_BITS bits above or below the line
    (a walk over ``args``: ``expr.atoms(sp.Rational)`` does the same several times slower)."""
    if expr.is_Rational:
        return expr.p.bit_length() > MAX_BITS or expr.q.bit_length() > MAX_BITS
    return any(_too_big(arg) for arg in expr.args)


def _checked(expr: sp.Expr, degree: int, size: int) -> Term:
    if degree > MAX_DEGREE:
        raise LimitError(
            f"this expression has degree {degree} in the variables: raysolve allows at most "
            f"degree {MAX_DEGREE}"
        )
    if size > MAX_TERMS:
        raise LimitError(
            f"this expression would have about {size} terms multiplied out: raysolve allows "
            f"at most {MAX_TERMS}"
        )
    if not expr.is_Atom and not expr.is_Add and (degree == 0 or not expr.free_symbols):
        expr = sp.expand(expr)  # a constant: keep it in the canonical a + b√c form
        size = len(expr.args) if expr.is_Add else 1
    check_size(expr)
    return Term(expr, degree, size)


def add(a: Term, b: Term, sign: int = 1) -> Term:
    """a + b (sign 1) or a − b (sign −1)."""
    expr = a.expr + b.expr if sign > 0 else a.expr - b.expr
    size = a.size + b.size
    if a.degree == b.degree == 0 or not expr.free_symbols:  # degree 0: no variable in it
        size = len(expr.args) if expr.is_Add else 1
    return _checked(expr, max(a.degree, b.degree), size)


def mul(a: Term, b: Term) -> Term:
    """a·b."""
    return _checked(a.expr * b.expr, a.degree + b.degree, a.size * b.size)


def div(a: Term, b: Term) -> Term:
    """a / b, where b is a non-zero constant (the caller checks)."""
    return _checked(a.expr / b.expr, a.degree, a.size)


def power(base: Term, n: int) -> Term:
    """base**n for a whole number 0 ≤ n ≤ MAX_POWER (the caller checks n)."""
    size = comb(base.size + n - 1, n) if base.size > 1 else 1
    return _checked(base.expr**n, base.degree * n, size)


def neg(a: Value) -> Value:
    """−a."""
    if isinstance(a, VecTerm):
        return VecTerm(tuple(neg(c) for c in a.items))  # type: ignore[arg-type]
    return Term(-a.expr, a.degree, a.size)


def is_zero(expr: sp.Expr) -> bool:
    """Whether a constant is exactly zero (canonical after expansion and rationalising)."""
    if expr.is_Rational:
        return expr == 0
    if expr.is_zero is not None:
        return bool(expr.is_zero)
    return sp.expand(sp.radsimp(expr)) == 0


@contextmanager
def sympy_guard() -> Iterator[None]:
    """Turn sympy 1.14's factorisation bug (sympy#28621, some integers of 19+ digits under √)
    into a LimitError instead of a bare ValueError."""
    try:
        yield
    except RaysolveError:
        raise
    except ValueError as err:
        if "is not a prime factor of" not in str(err):
            raise
        raise LimitError(
            "sympy cannot take the square root of a number this large (a known sympy bug): "
            "use smaller numbers"
        ) from err


def guarded(func: Callable[_P, _R]) -> Callable[_P, _R]:
    """Run ``func`` inside :func:`sympy_guard`."""

    @wraps(func)
    def wrapper(*args: _P.args, **kwargs: _P.kwargs) -> _R:
        with sympy_guard():
            return func(*args, **kwargs)

    return wrapper


PARSE_CACHE_SIZE = 2048  # distinct texts remembered by each entry point


def remembered(func: Callable[..., _R]) -> Callable[..., _R]:
    """Parse each distinct text once: the result for the same arguments comes from a cache.

    Parsing is pure and what it returns is immutable (sympy values, frozen entities, tuples),
    so a checker marking a class's answers, a batch of problems or a REPL asking again pays
    for the parse once. A text that fails raises every time (exceptions are not cached).
    ``variables`` (any iterable) is made a tuple, so that it can be a key.
    """
    cached = lru_cache(maxsize=PARSE_CACHE_SIZE)(func)

    @wraps(func)
    def wrapper(text: str, *args: Any, **kwargs: Any) -> _R:
        if "variables" in kwargs:
            kwargs["variables"] = tuple(kwargs["variables"])
        args = tuple(tuple(a) if not isinstance(a, str) else a for a in args)
        try:
            return cached(text, *args, **kwargs)
        except TypeError as err:  # an unhashable argument: parse it without the cache
            if "unhashable" not in str(err):
                raise
            return func(text, *args, **kwargs)

    wrapper.cache_info = cached.cache_info  # type: ignore[attr-defined]
    wrapper.cache_clear = cached.cache_clear  # type: ignore[attr-defined]
    return wrapper
