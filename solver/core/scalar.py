"""Exact scalars: turning Python numbers into sympy ones, and deciding a sign exactly."""

from __future__ import annotations

import contextlib

import sympy as sp

Scalar = sp.Expr


def _guard_factor_cache() -> None:
    """sympy 1.14's factorint(limit=…) can hand its cache a composite as a prime factor, and
    the cache raises ValueError (sympy#28621, fixed upstream by #28624): √ of some large
    rationals failed. The cache keeps only what it can check; the factorisation goes on."""
    try:
        from sympy.ntheory.factor_ import factor_cache
    except ImportError:  # a sympy without the cache
        return
    add = type(factor_cache).add

    def add_checked(n: int, factors) -> None:
        with contextlib.suppress(ValueError):
            add(factor_cache, n, factors)

    factor_cache.add = add_checked  # type: ignore[method-assign]


_guard_factor_cache()


def exact(value: object) -> sp.Expr:
    """A sympy number from an int, Fraction, str-free value or sympy Expr (never parses text)."""
    if isinstance(value, sp.Basic):
        return value  # type: ignore[return-value]
    if isinstance(value, bool):
        raise TypeError("a truth value is not a coordinate")
    if isinstance(value, int):
        return sp.Integer(value)
    if isinstance(value, float):
        return sp.Rational(value)
    from fractions import Fraction

    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    raise TypeError(f"cannot use {type(value).__name__} as an exact number")


def _surd_term(term: sp.Expr) -> tuple[sp.Rational, int] | None:
    """(q, m) for a term q·√m (m a whole number > 1, q rational), else None."""
    if term.is_Pow:
        coeff, root = sp.S.One, term
    elif term.is_Mul and len(term.args) == 2 and term.args[0].is_Rational:
        coeff, root = term.args
    else:
        return None
    if root.is_Pow and root.exp is sp.S.Half and root.base.is_Integer and root.base > 1:
        m = int(root.base)
        return None if sp.integer_nthroot(m, 2)[1] else (coeff, m)  # √4 left unevaluated
    return None


def one_surd(value: sp.Expr) -> tuple[sp.Rational, sp.Rational, int] | None:
    """(p, q, m) when ``value`` is the sympy number p + q·√m (p, q rational, m a whole number
    > 1, as sympy writes such a sum itself), else None. A ray problem's numbers are mostly of
    this form (a sphere's roots), and for them signs and forms are decided with rationals."""
    if value.is_Rational:
        return value, sp.S.Zero, 1
    if value.is_Add:
        if len(value.args) != 2 or not value.args[0].is_Rational:
            return None
        found = _surd_term(value.args[1])
        return None if found is None else (value.args[0], found[0], found[1])
    found = _surd_term(value)
    return None if found is None else (sp.S.Zero, found[0], found[1])


def _rational_sign(p: sp.Rational) -> int:
    return (p.p > 0) - (p.p < 0)  # plain ints: a sympy relational costs an import


def _one_surd_sign(p: sp.Rational, q: sp.Rational, m: int) -> int:
    """The sign of p + q·√m (m > 1 not a square, so p + q·√m = 0 only when p = q = 0)."""
    sp_, sq = _rational_sign(p), _rational_sign(q)
    if sp_ == 0 or sq == 0 or sp_ == sq:
        return sp_ or sq
    return sp_ * _rational_sign(p * p - q * q * m)  # |p| against |q|·√m


#: the precisions (bits) of the interval rungs of :func:`sign`: 2×, 4× and 8× a double's
PRECISIONS = (106, 212, 424)
#: how many signs each rung of :func:`sign` decided in this process ('rational', 'surd',
#: 'interval-106' …, 'proof'), for the bench
RUNGS: dict[str, int] = {}


def _count(rung: str) -> None:
    RUNGS[rung] = RUNGS.get(rung, 0) + 1


def _interval(value: sp.Expr, iv):
    """``value`` as an mpmath interval at iv's precision (every operation rounded outward, so
    the exact value is inside), or None for a node this evaluator does not know."""
    if value.is_Rational:
        return iv.mpf(int(value.p)) / iv.mpf(int(value.q))
    if value.is_Add or value.is_Mul:
        parts = [_interval(a, iv) for a in value.args]
        if any(p is None for p in parts):
            return None
        out = parts[0]
        for p in parts[1:]:
            out = out + p if value.is_Add else out * p
        return out
    if value.is_Pow:
        base, e = _interval(value.base, iv), value.exp
        if base is None or not e.is_Rational:
            return None
        if e.q == 1:
            return base ** int(e.p) if e.p > 0 else 1 / base ** int(-e.p)
        if e.q == 2 and base.a >= 0:
            root = iv.sqrt(base)
            return root ** int(e.p) if e.p > 0 else 1 / root ** int(-e.p)
    return None


def _filtered_sign(value: sp.Expr) -> int | None:
    """The sign of ``value`` where an interval evaluation at 2×, 4× or 8× a double's precision
    excludes 0 (the filtered predicates of CGAL's lazy kernel and Shewchuk); None where every
    interval holds 0 (the value may be 0: only a proof decides) or the value is not a sum
    and product of rationals and their powers and square roots."""
    from mpmath import iv

    old = iv.prec
    try:
        for prec in PRECISIONS:
            iv.prec = prec
            try:
                box = _interval(value, iv)
            except (ZeroDivisionError, ValueError):
                return None
            if box is None:
                return None
            if box.a > 0 or box.b < 0:
                _count(f"interval-{prec}")
                return 1 if box.a > 0 else -1
        return None
    finally:
        iv.prec = old


def sign(value: sp.Expr) -> int:
    """−1, 0 or 1, decided exactly: rationals and p + q√m by rational arithmetic; otherwise
    intervals at rising precision where they exclude 0, then sympy's assumptions, a proof of
    zero, and 60 digits."""
    if not isinstance(value, sp.Basic):
        value = exact(value)
    if value.is_Rational:  # the commonest: the numerator's sign, counted, without more calls
        RUNGS["rational"] = RUNGS.get("rational", 0) + 1
        return (value.p > 0) - (value.p < 0)
    surd = one_surd(value)
    if surd is not None:
        _count("surd")
        return _one_surd_sign(*surd)
    filtered = _filtered_sign(value)
    if filtered is not None:
        return filtered
    _count("proof")
    if value.is_zero:
        return 0
    if value.is_positive:
        return 1
    if value.is_negative:
        return -1
    if value.equals(0):
        return 0
    approx = value.evalf(60)
    if approx.is_comparable:
        return 1 if approx > 0 else -1
    raise ValueError(f"cannot decide the sign of {value}")
