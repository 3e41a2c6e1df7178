"""Exact decisions on algebraic numbers: signs and comparisons that never guess; and equations in t
compared as the notes compare them (the same step when they have the same solutions)."""

from __future__ import annotations

import math
from collections.abc import Iterable
from functools import lru_cache

import sympy as sp
from sympy.core.add import _addsort

from .scalar import RUNGS, exact, one_surd, sign
from .vector import Vec3

__all__ = [
    "MAX_DEGREE",
    "T",
    "coefficients",
    "compare",
    "degree",
    "equivalent",
    "exact",
    "integer",
    "is_unit",
    "is_zero",
    "order_key",
    "poly",
    "proportional",
    "rational",
    "rational_gcd",
    "real_roots",
    "same",
    "sign",
    "simplest",
    "simplest_vec",
    "t_poly",
    "times_t",
    "sqrt_rational",
    "surd",
    "unit_vec",
]

T = sp.Symbol("t", real=True)


def simplest(value: sp.Expr) -> sp.Expr:
    """A canonical simplified form of an exact constant (radicals denested and rationalised)."""
    value = sp.nsimplify(value) if isinstance(value, sp.Float) else value
    if value.is_Rational or one_surd(value) is not None:
        return value  # p + q·√m is its own simplest form: denesting and radsimp keep it
    # expand + radsimp is enough for the sums and products of surds a ray problem makes, and
    # avoids sp.simplify, whose first call imports sympy.physics (a quarter of a second).
    value = sp.expand(value)
    if one_surd(value) is not None:
        return value
    return sp.radsimp(sp.sqrtdenest(value))


def discriminant(a: sp.Expr, b: sp.Expr, c: sp.Expr) -> sp.Expr:
    """b² − 4ac of a t² + b t + c, in its simplest form."""
    if all(getattr(v, "is_Rational", False) for v in (a, b, c)):  # in whole numbers: sympy's
        den = b.q * b.q * a.q * c.q  # Rational arithmetic gives this value, more slowly
        return rational(b.p * b.p * a.q * c.q - 4 * a.p * c.p * b.q * b.q, den)
    return simplest(b**2 - 4 * a * c)


#: trial division below this bound (sympy's own, for the square root of a whole number)
_LIMIT = 2**15
_PRIMES: list[int] = []


def _primes() -> list[int]:
    if not _PRIMES:
        sieve = bytearray([1]) * _LIMIT
        sieve[0:2] = b"\0\0"
        for i in range(2, int(_LIMIT**0.5) + 1):
            if sieve[i]:
                sieve[i * i :: i] = bytearray(len(range(i * i, _LIMIT, i)))
        _PRIMES.extend(i for i in range(_LIMIT) if sieve[i])
    return _PRIMES


def _square_part(n: int) -> tuple[int, int] | None:
    """(k, m) with n = k²·m and m square-free, when trial division below 2¹⁵ factors n fully
    (what is left is 1 or a prime); None otherwise (sympy is asked then)."""
    k = m = 1
    for p in _primes():
        if p * p > n:
            break
        if n % p == 0:
            e = 0
            while n % p == 0:
                n //= p
                e += 1
            k *= p ** (e // 2)
            if e % 2:
                m *= p
    else:
        return None
    return k, m * n


def rational(n: int, d: int = 1) -> sp.Rational:
    """sp.Rational(n, d) of whole numbers (d ≠ 0), the same value, made from the pair in
    lowest terms: sympy's constructor reads every kind of argument and caches each new number
    (2 µs a fresh one on this machine, against 0.6)."""
    if d < 0:
        n, d = -n, -d
    g = math.gcd(n, d)
    if g != 1:
        n, d = n // g, d // g
    return integer(n) if d == 1 else sp.Rational.from_coprime_ints(n, d)


@lru_cache(maxsize=4096)
def integer(n: int) -> sp.Integer:
    """sympy's Integer of ``n``, the same object sympy's own cache gives, found faster."""
    return sp.Integer(n)


def _root(m: int) -> sp.Expr:
    """√m of a square-free m > 1, as sympy writes it."""
    return sp.Pow(sp.Integer(m), sp.S.Half, evaluate=False)


def surd(p: sp.Rational, q: sp.Rational, m: int) -> sp.Expr:
    """The sympy number p + q·√m (p, q rational, m > 1 square-free) built directly: the same
    tree as sympy's arithmetic makes (a sum's number first, a product's coefficient first)."""
    if q == 0:
        return p
    term = _root(m) if q == 1 else sp.Mul._from_args((q, _root(m)), True)
    return term if p == 0 else sp.Add._from_args((p, term), True)


def sqrt_rational(value: sp.Rational) -> sp.Expr:
    """sp.sqrt of a positive rational p/q: √(pq)/q = (k/q)·√m for pq = k²m, built directly
    where the whole numbers factor by trial division (sympy's own sqrt otherwise)."""
    p, q = int(value.p), int(value.q)
    found = _square_part(p * q) if p > 0 else None
    if found is None:
        return sp.sqrt(value)
    k, m = found
    g = math.gcd(k, q)
    coeff = rational(k // g, q // g)
    return coeff if m == 1 else surd(sp.S.Zero, coeff, m)


def line_at(p: sp.Rational, v: sp.Rational, t: tuple[sp.Rational, sp.Rational, int]) -> sp.Expr:
    """p + v·t for rational p, v and t = r + s·√m (``one_surd``'s triple), as sympy's
    arithmetic and :func:`simplest` give it."""
    r, s, m = t
    pn, pd, vn, vd = int(p.p), int(p.q), int(v.p), int(v.q)
    rn, rd = int(r.p), int(r.q)
    rat = rational(pn * vd * rd + vn * rn * pd, pd * vd * rd)
    if m == 1 or vn == 0 or not s.p:
        return rat
    return surd(rat, rational(vn * int(s.p), vd * int(s.q)), m)


#: t², made once
T2 = T**2


def times_t(v: sp.Expr) -> sp.Expr:
    """v·t as sympy writes it (``t_poly(v, 0)``): for a rational v ≠ 0 built directly."""
    if getattr(v, "is_Rational", False) and v.p:
        return T if v.p == v.q == 1 else sp.Mul._from_args((v, T), True)
    return v * T


def t_poly(*coeffs: sp.Expr) -> sp.Expr:
    """c0·tⁿ + … + cn (highest power first, n ≤ 2) as sympy's arithmetic writes it; for
    rational coefficients the sum is put together as ``Add.flatten`` does (each c·tᵏ, sorted
    by ``_addsort``, the number first), without its general machinery."""
    coeffs = tuple(sp.Integer(c) if type(c) is int else c for c in coeffs)
    if len(coeffs) > 3 or not all(getattr(c, "is_Rational", False) for c in coeffs):
        return sp.Add(*(c * T**k for k, c in enumerate(reversed(coeffs))))
    *varying, constant = coeffs
    terms = []
    for c, power in zip(reversed(varying), (T, T2), strict=False):
        if c.p:
            terms.append(power if c.p == c.q == 1 else sp.Mul._from_args((c, power), True))
    if len(terms) > 1:
        _addsort(terms)
    if constant.p:
        terms.insert(0, constant)
    if not terms:
        return sp.S.Zero
    return terms[0] if len(terms) == 1 else sp.Add._from_args(terms, True)


def rational_gcd(values: list[sp.Rational]) -> sp.Rational:
    """sp.gcd_list of rationals, in whole numbers: as sympy's, the first value, then the gcd
    with each next (numerators' gcd over denominators' lcm), stopping once it is 1."""
    n, d = int(values[0].p), int(values[0].q)
    for x in values[1:]:
        n = math.gcd(n, int(x.p))
        d = d * int(x.q) // math.gcd(d, int(x.q))
        if n == d == 1:
            break
    return rational(n, d)


def simplest_vec(v: Vec3) -> Vec3:
    """Each component of ``v`` in its simplest form."""
    return Vec3(*(simplest(c) for c in v))


def unit_vec(v: Vec3) -> Vec3:
    """v/‖v‖, each component in its simplest form (‖v‖² is simplified before its root)."""
    n = sp.sqrt(simplest(v.norm2()))
    return Vec3(*(simplest(c / n) for c in v))


def is_unit(v: Vec3) -> bool:
    """‖v‖ = 1, decided exactly."""
    return sign(v.norm2() - 1) == 0


def compare(a: sp.Expr, b: sp.Expr) -> int:
    """The sign of a − b (of two rationals, by whole numbers: a − b is not made)."""
    if getattr(a, "is_Rational", False) and getattr(b, "is_Rational", False):
        RUNGS["rational"] = RUNGS.get("rational", 0) + 1  # as sign() counts it
        x, y = a.p * b.q, b.p * a.q  # a sympy Rational's p and q are Python ints
        return (x > y) - (x < y)
    return sign(a - b)


def order_key(value: sp.Expr) -> sp.Float:
    """A sort key for exact reals (t values, roots): the value to 30 digits."""
    return sp.N(value, 30)


def nearest(values: Iterable[sp.Expr], x: sp.Expr) -> sp.Expr:
    """The one of ``values`` closest to ``x`` (the root a rounded t stands for)."""
    return min(values, key=lambda v: abs(float(v - x)))


def is_zero(value: sp.Expr) -> bool:
    return sign(value) == 0


def same(a: sp.Expr | Vec3, b: sp.Expr | Vec3) -> bool:
    """Exact equality of two numbers, two vectors or two expressions in t."""
    if isinstance(a, Vec3) != isinstance(b, Vec3):
        return False
    if isinstance(a, Vec3):
        return all(same(p, q) for p, q in zip(a, b, strict=True))  # type: ignore[arg-type]
    diff = sp.expand(a - b)
    return not diff.free_symbols and is_zero(diff)


# ----- polynomials in t ---------------------------------------------------------------------

MAX_DEGREE = 4


def poly(expr: sp.Expr) -> sp.Poly | None:
    """``expr`` as a polynomial in t (None when it is not one, or is of degree above 4)."""
    if expr.free_symbols - {T}:
        return None
    p = sp.Poly(sp.expand(expr), T)
    return p if p.degree() <= MAX_DEGREE else None


def proportional(a: sp.Expr, b: sp.Expr) -> bool:
    """a = k·b for a constant k ≠ 0 (as polynomials in t)."""
    pa, pb = poly(a), poly(b)
    if pa is None or pb is None or pa.is_zero or pb.is_zero or pa.degree() != pb.degree():
        return False
    cross = sp.Poly(sp.expand(pa.as_expr() * pb.LC() - pb.as_expr() * pa.LC()), T)
    return all(is_zero(simplest(c)) for c in cross.all_coeffs())


def real_roots(expr: sp.Expr) -> tuple[sp.Expr, ...] | None:
    """The real solutions of expr = 0, smallest first (None: not a polynomial in t, or 0 = 0)."""
    p = poly(expr)
    if p is None or p.is_zero:
        return None
    if p.degree() == 0:
        return ()
    found = sp.roots(p, T)
    if sum(found.values()) != p.degree():  # a quartic sympy cannot solve in radicals
        return None
    real = {simplest(r) for r in found if r.is_real}
    return tuple(sorted(real, key=order_key))


def equivalent(a: sp.Expr, b: sp.Expr) -> bool:
    """Same solutions: proportional, or the same non-empty set of real roots."""
    if proportional(a, b):
        return True
    ra, rb = real_roots(a), real_roots(b)
    if not ra or not rb or len(ra) != len(rb):
        return False
    return all(is_zero(simplest(x - y)) for x, y in zip(ra, rb, strict=True))


def degree(expr: sp.Expr) -> int | None:
    """The degree in t of a polynomial (None: not one, or zero)."""
    p = poly(expr)
    return None if p is None or p.is_zero else p.degree()


def coefficients(expr: sp.Expr) -> tuple[sp.Expr, ...]:
    """(a, b, c) of a t² + b t + c (or (a, b) of a linear one), highest power first."""
    p = poly(expr)
    return tuple(p.all_coeffs()) if p is not None else ()
