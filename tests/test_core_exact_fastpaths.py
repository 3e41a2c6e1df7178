"""The rational fast paths of the exact solves (issue 24) give sympy's own values, node for
node: √ of a rational, p + v·t at a root p + q·√m, c·t² + b·t + a, the content of a quadratic,
comparisons of rationals, a sphere's roots and points; and the entities still refuse what
cannot exist."""

from __future__ import annotations

import random

import pytest
import sympy as sp

from solver.core import solve_sphere
from solver.core.entities import Ray, real
from solver.core.exact import (
    T,
    compare,
    line_at,
    rational_gcd,
    sign,
    simplest,
    sqrt_rational,
    surd,
    t_poly,
    times_t,
)
from solver.core.raylines import coordinate, point_at
from solver.core.scalar import one_surd
from solver.core.shapes.sphere import Quadratic, Sphere
from solver.core.vector import Vec3
from solver.errors import GeometryError


def same(found: sp.Basic, want: sp.Basic) -> None:
    assert sp.srepr(found) == sp.srepr(want)
    assert found == want and hash(found) == hash(want)


def _rational(rng: random.Random, digits: int = 3) -> sp.Rational:
    pick = rng.choice(
        [0, 1, -1, rng.randint(-(10**digits), 10**digits), rng.randint(-99, 99)],
    )
    return sp.Rational(pick, rng.choice([1, 1, 2, 3, 4, 9, rng.randint(1, 10**digits)]))


@pytest.mark.parametrize("seed", range(3))
def test_sqrt_of_a_rational_is_sympys(seed: int) -> None:
    rng = random.Random(seed)
    values = [
        sp.Rational(
            rng.randint(1, 10 ** rng.randint(1, 14)), rng.randint(1, 10 ** rng.randint(0, 7))
        )
        for _ in range(1500)
    ]
    for value in values:
        same(sqrt_rational(value), sp.sqrt(value))


@pytest.mark.parametrize(
    "value",
    [
        1,
        4,
        8,
        12,
        1728,
        6**7,
        2**40 * 3,
        32771**2 * 2,
        32771 * 32779,
        10**40 + 1,
        (10**20 + 39) ** 2,
    ],
)
def test_sqrt_of_powers_and_big_primes_is_sympys(value: int) -> None:
    for v in (sp.Integer(value), sp.Rational(value, 35), sp.Rational(3, value)):
        same(sqrt_rational(v), sp.sqrt(v))


@pytest.mark.parametrize("seed", range(3))
def test_a_point_on_the_line_at_a_root_is_sympys(seed: int) -> None:
    rng = random.Random(seed)
    for _ in range(800):
        p, v = _rational(rng), _rational(rng, 1)
        root = sqrt_rational(sp.Integer(rng.randint(2, 300)))
        t = simplest(_rational(rng) + rng.choice([0, 1, -1, _rational(rng, 1)]) * root)
        found = one_surd(t)
        assert found is not None
        same(line_at(p, v, found), simplest(p + v * t))


def test_surd_builds_sympys_sums() -> None:
    r5 = sp.sqrt(5)
    for p in (sp.S.Zero, sp.Rational(2, 3), sp.Integer(-4)):
        for q in (sp.S.Zero, sp.S.One, sp.S.NegativeOne, sp.Rational(-3, 7)):
            same(surd(p, q, 5), p + q * r5)


@pytest.mark.parametrize("seed", range(3))
def test_a_polynomial_in_t_is_sympys(seed: int) -> None:
    rng = random.Random(seed)
    for _ in range(1500):
        coeffs = [_rational(rng, rng.choice([1, 3, 30])) for _ in range(rng.randint(1, 3))]
        want = sum((c * T**k for k, c in enumerate(reversed(coeffs))), sp.S.Zero)
        same(t_poly(*coeffs), want)
    k = sp.Symbol("k")
    same(t_poly(k, sp.Integer(2), sp.Integer(1)), k * T**2 + 2 * T + 1)


@pytest.mark.parametrize("seed", range(3))
def test_the_content_of_rationals_is_sympys_gcd_list(seed: int) -> None:
    rng = random.Random(seed)
    for _ in range(1500):
        values = [_rational(rng, rng.choice([1, 3, 20])) for _ in range(3)]
        same(rational_gcd(values), sp.gcd_list(values))


@pytest.mark.parametrize("seed", range(3))
def test_comparing_rationals_is_the_sign_of_the_difference(seed: int) -> None:
    rng = random.Random(seed)
    for _ in range(1500):
        a, b = _rational(rng), _rational(rng)
        assert compare(a, b) == sign(a - b)
    assert compare(sp.sqrt(2), sp.Rational(141, 100)) == 1


def test_v_t_is_sympys() -> None:
    for v in (sp.S.One, sp.S.NegativeOne, sp.Rational(-5, 2), sp.Integer(3), sp.sqrt(2)):
        same(times_t(v), v * T)
        same(coordinate(sp.S.Zero, v), v * T)
    assert coordinate(sp.Integer(4), sp.S.Zero) == 4


@pytest.mark.parametrize("seed", range(4))
def test_a_spheres_roots_and_points_are_sympys_arithmetic(seed: int) -> None:
    """The roots (−b ∓ √disc)/2a and P(t) the solve gives are the values of sympy's own
    arithmetic and ``simplest`` on the same numbers."""
    rng = random.Random(seed)
    met = 0
    for _ in range(150):
        p0 = Vec3(*(sp.Integer(rng.randint(-9, 9)) for _ in range(3)))
        v = Vec3(*(sp.Rational(rng.randint(-9, 9), rng.choice([1, 2, 3])) for _ in range(3)))
        if v.is_zero():
            continue
        centre = Vec3(*(sp.Rational(rng.randint(-9, 9), rng.choice([1, 2])) for _ in range(3)))
        sphere = Sphere(centre, sp.Rational(rng.randint(1, 200), rng.choice([1, 4, 9])))
        ray = Ray(p0, v)
        q = Quadratic.of(ray, sphere)
        a, b, _ = q.reduced
        if sign(q.disc) <= 0:
            continue
        met += 1
        root = sp.sqrt(q.disc)
        want = sorted(
            (simplest((-b - root) / (2 * a)), simplest((-b + root) / (2 * a))),
            key=lambda x: float(x),
        )
        found = q.roots()
        for f, w in zip(found, want, strict=True):
            same(f, w)
            for got, expected in zip(point_at(ray, f), ray.origin + ray.direction * w, strict=True):
                same(got, simplest(expected))
        assert solve_sphere(ray, sphere).result.roots
    assert met > 20  # the loop checked real roots, not only misses


@pytest.mark.parametrize("bad", [sp.nan, sp.oo, -sp.oo, sp.zoo, sp.Symbol("k"), sp.I, 1 + sp.I])
def test_real_still_refuses_what_is_not_a_finite_real(bad: sp.Expr) -> None:
    with pytest.raises(GeometryError):
        real(bad, "the value")


def test_real_keeps_rationals_and_surds() -> None:
    for value in (sp.Rational(33, 2), sp.Integer(-4), 1 + sp.sqrt(2), -sp.sqrt(3) / 2, sp.pi):
        assert real(value, "the value") is value
