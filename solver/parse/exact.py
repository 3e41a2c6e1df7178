"""The grammar's exact arithmetic in plain Python: polynomials in x, y, z, t whose coefficients
are sums of rationals times square roots, and the sympy value each stands for, built once.

A polynomial is a dict ``{(monomial, radicand): coefficient}``: the monomial is the powers of
x, y, z and t, the radicand the whole number under the square root (1 for none) and the
coefficient a rational, never zero: an ``int`` while it is whole (Python's ints are much faster),
else a :class:`~fractions.Fraction`. ``3 + 2√2·x`` is
``{((0, 0, 0, 0), 1): 3, ((1, 0, 0, 0), 2): 2}``.

:func:`build` makes the sympy value: the sum of ``q·√s·xᵃyᵇzᶜtᵈ`` over the terms, which is what
sympy's own arithmetic gives for the same sums and products whenever it keeps them multiplied
out (see :mod:`.values` for when it does). Each square root is sympy's ``sqrt`` of the whole
number (cached), so a radicand is always in the form sympy gives it (√8 is 2√2, √(1/6) is √6/6).
Nothing here reads text.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import sympy as sp

from ..core.exact import integer

Monomial = tuple[int, int, int, int]
Key = tuple[Monomial, int]
Poly = dict[Key, int | Fraction]

ONE: Monomial = (0, 0, 0, 0)
_RATIONAL: Key = (ONE, 1)  # the key of a rational number's one term
#: radicands at most this big are split exactly by sympy's trial division (up to 2**15), so
#: a product of two is again in sympy's form; a bigger one leaves the arithmetic to sympy
MAX_RADICAND = 2**30
_NAMES = ("x", "y", "z", "t")
_SYMBOLS = tuple(sp.Symbol(n, real=True) for n in _NAMES)


def constant(q: int | Fraction) -> Poly:
    """A rational number (an int while it is whole: Python's ints are much faster)."""
    return {(ONE, 1): q} if q else {}  # type: ignore[dict-item]


_UNIT_MONOMIALS = ((1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1))


def variable(index: int) -> Poly:
    return {(_UNIT_MONOMIALS[index], 1): 1}  # type: ignore[dict-item]


def is_constant(p: Poly) -> bool:
    for mono, _ in p:  # noqa: SIM110 - a loop: all() over a generator is slower here
        if mono != ONE:
            return False
    return True


def rational_value(p: Poly) -> int | Fraction | None:
    """The rational number ``p`` is, or None (a variable or a root in it)."""
    if not p:
        return 0  # type: ignore[return-value]
    if len(p) == 1:
        q = p.get((ONE, 1))
        if q is not None:
            return q
    return None


def variables(p: Poly) -> frozenset[int]:
    """The indices (0 x … 3 t) of the variables with a non-zero term."""
    return INDEX_SETS[variable_mask(p)]


def variable_mask(p: Poly) -> int:
    """:func:`variables` as bits: 1 x, 2 y, 4 z, 8 t."""
    mask = 0
    for mono, _ in p:
        if mono != ONE:
            a, b, c, d = mono
            mask |= (a and 1) | (b and 2) | (c and 4) | (d and 8)
    return mask


#: the set of variable indices for each mask of :func:`variable_mask`
INDEX_SETS = tuple(frozenset(k for k in range(4) if mask >> k & 1) for mask in range(16))


def times(p: int | Fraction, q: int | Fraction) -> int | Fraction:
    """p·q, the value and type ``p * q`` gives (an int for two ints, else a Fraction in lowest
    terms), made in one step: Fraction's own operators convert an int operand to a Fraction
    first (and check its type against numbers.Rational), several times slower."""
    if p.__class__ is int:
        if q.__class__ is int:
            return p * q
        return Fraction(p * q.numerator, q.denominator)
    if q.__class__ is int:
        return Fraction(p.numerator * q, p.denominator)
    return Fraction(p.numerator * q.numerator, p.denominator * q.denominator)


def plus(p: int | Fraction, q: int | Fraction) -> int | Fraction:
    """p + q, as :func:`times` makes p·q."""
    if p.__class__ is int and q.__class__ is int:
        return p + q
    return Fraction(
        p.numerator * q.denominator + q.numerator * p.denominator, p.denominator * q.denominator
    )


def add(a: Poly, b: Poly, sign: int = 1) -> Poly:
    out = dict(a)
    for key, q in b.items():
        before = out.get(key)
        if sign <= 0:  # a − b
            q = -q
        total = q if before is None else plus(before, q)
        if total:
            out[key] = total
        else:
            del out[key]
    return out


def neg(a: Poly) -> Poly:
    return {key: -q for key, q in a.items()}


def mul(a: Poly, b: Poly) -> Poly | None:
    """a·b, or None when a product of roots leaves the radicands sympy splits exactly."""
    if len(a) == 1 and _RATIONAL in a:  # a rational times b: b's terms, each scaled
        q = a[_RATIONAL]
        return {key: times(q, c) for key, c in b.items()}
    if len(b) == 1 and _RATIONAL in b:
        q = b[_RATIONAL]
        return {key: times(c, q) for key, c in a.items()}
    out: Poly = {}
    for (ma, sa), qa in a.items():
        for (mb, sb), qb in b.items():
            k, s = _root_product(sa, sb)
            if s == 0:
                return None
            mono = (ma[0] + mb[0], ma[1] + mb[1], ma[2] + mb[2], ma[3] + mb[3])
            key = (mono, s)
            if qa.__class__ is int and qb.__class__ is int and k.__class__ is int:
                product = qa * qb * k  # what times() gives, without its calls
            else:
                product = times(times(qa, qb), k)
            before = out.get(key)
            total = product if before is None else plus(before, product)
            if total:
                out[key] = total
            else:
                del out[key]
    return out


def power(a: Poly, n: int) -> Poly | None:
    out: Poly | None = constant(1)
    for _ in range(n):
        out = mul(out, a) if out is not None else None
    return out


def inverse(a: Poly) -> Poly | None:
    """1/a for a constant of one term q·√s (√s/(q·s)); None for anything else."""
    if len(a) != 1:
        return None
    ((mono, s), q) = next(iter(a.items()))
    if mono != ONE:
        return None
    if s == 1 and q.__class__ is int:  # 1/q: the same Fraction, made in one step
        return {_RATIONAL: Fraction(1, q)}
    return {(ONE, s): Fraction(1, 1) / (q * s)}


def root(q: int | Fraction) -> Poly | None:
    """√q for a rational q ≥ 0 in sympy's form k·√s; None for a radicand too big."""
    if not q:
        return {}
    k, s = _root(q.numerator, q.denominator)
    return {(ONE, s): k} if s else None


def too_big(p: Poly, most: int) -> bool:
    """Whether a numerator, a denominator or a radicand has more than ``most`` bits (``bits(p)
    > most``, stopping at the first): n has more than ``most`` bits when |n| ≥ 2^most."""
    limit = 1 << most
    for (_, s), q in p.items():
        if q.__class__ is int:
            if not -limit < q < limit:
                return True
        elif not (-limit < q.numerator < limit and q.denominator < limit):
            return True
        if s >= limit:
            return True
    return False


def bits(p: Poly) -> int:
    """The most bits of a numerator, a denominator or a radicand in ``p``."""
    most = 0
    for (_, s), q in p.items():
        if q.__class__ is int:  # a whole number (never 0): its denominator's 1 bit is no more
            n = q.bit_length()  # type: ignore[union-attr]
        else:
            n = max(q.numerator.bit_length(), q.denominator.bit_length())
        n = max(n, s.bit_length())
        if n > most:
            most = n
    return most


def sympy_rational(q: int | Fraction) -> sp.Rational:
    if q.__class__ is int:
        return integer(q)  # type: ignore[arg-type]
    if q.denominator == 1:
        return integer(q.numerator)
    # a Fraction is in lowest terms, its denominator positive: sympy's Rational of the pair,
    # without sympy's constructor (it reads any kind of argument and caches each new number)
    return sp.Rational.from_coprime_ints(q.numerator, q.denominator)


def build(p: Poly) -> sp.Expr:
    """The sympy value of ``p``: the sum of its terms q·√s·monomial."""
    terms = [_term(q, s, mono) for (mono, s), q in p.items()]
    if not terms:
        return sp.S.Zero
    return terms[0] if len(terms) == 1 else sp.Add(*terms)


def _term(q: int | Fraction, s: int, mono: Monomial) -> sp.Expr:
    value = sympy_rational(q)
    if s != 1:
        value = value * _sqrt(s)
    if mono != ONE:
        value = value * _monomial(mono)
    return value


@lru_cache(maxsize=4096)
def _sqrt(s: int) -> sp.Expr:
    return sp.sqrt(sp.Integer(s))


@lru_cache(maxsize=1024)
def _monomial(mono: Monomial) -> sp.Expr:
    out: sp.Expr = sp.S.One
    for symbol, n in zip(_SYMBOLS, mono, strict=True):
        if n:
            out = out * symbol**n
    return out


@lru_cache(maxsize=4096)
def _root(p: int, q: int) -> tuple[int | Fraction, int]:
    """√(p/q) = k·√s as sympy writes it; s is 0 when the radicand is too big to be sure."""
    if p * q > MAX_RADICAND:
        return 0, 0
    return _split(sp.sqrt(sp.Rational(p, q)))


@lru_cache(maxsize=4096)
def _root_product(a: int, b: int) -> tuple[int | Fraction, int]:
    """√a·√b = k·√s as sympy writes it (s 0: too big to be sure)."""
    if a == 1 or b == 1:
        return 1, a * b
    if a * b > MAX_RADICAND:
        return 0, 0
    return _split(_sqrt(a) * _sqrt(b))


def _split(value: sp.Expr) -> tuple[int | Fraction, int]:
    if value.is_Rational:
        return _python(value), 1
    k, rest = value.as_coeff_Mul()
    if rest.is_Pow and rest.exp == sp.S.Half and rest.base.is_Integer and k.is_Rational:
        return _python(k), int(rest.base)
    return 0, 0


def _python(q: sp.Rational) -> int | Fraction:
    return int(q.p) if q.q == 1 else Fraction(int(q.p), int(q.q))
