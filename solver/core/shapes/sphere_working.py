"""The working of a ray against a sphere, the way §1.3 of the notes sets it out.

‖v‖²t² + 2(P0·v)t + ‖P0‖² − r² = 0 for a sphere about the origin; for a centre C the same
with P0 − C. Every real root is shown; which the ray meets first, and what it does when it
starts inside or on the sphere, is read from :meth:`Sphere.crossings`.
"""

from __future__ import annotations

import sympy as sp

from ..crossings import Crossings, Event, Where
from ..derivation import Working
from ..entities import Ray
from ..exact import T2, T, sign, simplest, sqrt_rational, t_poly
from ..raylines import coordinates, evaluated_point
from ..results import Solution, SphereResult
from ..working import Dot, Eq, Implicit, Norm, Over, PlusMinus, Scaled, Squared, Sym, Terms, eq
from .sphere import Quadratic, Sphere

P0, V, C = Sym("P0", vector=True), Sym("v", vector=True), Sym("C", vector=True)
R, A, B, CC = sp.symbols("r a b c")
R2, MINUS_R2, B2, MINUS_4AC = R**2, -(R**2), B**2, -4 * A * CC


def _sqrt(value: sp.Expr) -> sp.Expr:
    return sqrt_rational(value) if value.is_Rational else sp.sqrt(value)


def discriminant_line(a: sp.Expr, b: sp.Expr, c: sp.Expr, worked: bool = True) -> Eq:
    """b² − 4ac = b² − 4·a·c (with ``worked``) = its value, for a t² + b t + c = 0."""
    disc = b**2 - 4 * a * c
    if not worked:
        return eq(Terms((B2, MINUS_4AC)), disc)
    return eq(Terms((B2, MINUS_4AC)), Terms((Squared(b), Scaled(Scaled(-4, a), c))), disc)


def roots_line(a: sp.Expr, b: sp.Expr, disc: sp.Expr) -> Eq:
    """t = (−b ± √(b² − 4ac))/2a, its square root worked out; ``disc`` ≥ 0."""
    return eq(T, Over(PlusMinus(-b, _sqrt(disc)), 2 * a))


def _meets_equation(ray: Ray, sphere: Sphere) -> Eq:
    """(x0 + tv1)² + … = r², or (x0 + tv1 − a)² + … for a centre (a, b, c)."""
    squares = []
    for c, centre in zip(coordinates(ray), sphere.centre, strict=True):
        inner = c if centre == 0 else Terms((c, -centre))
        squares.append(Squared(inner))
    return eq(Terms(tuple(squares)), sphere.r2)


def quadratic(ray: Ray, sphere: Sphere) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(a, b, c) of a t² + b t + c = 0."""
    q = Quadratic.of(ray, sphere)
    return q.a, q.b, q.c


def solve_sphere(ray: Ray, sphere: Sphere) -> Solution:
    """Every point where the line meets the sphere, and which the ray meets first."""
    q = Quadratic.of(ray, sphere)
    found = sphere.crossings(ray, q)
    w = Working("sphere", ray=ray, sphere=sphere)
    v, f = ray.direction, ray.origin - sphere.centre
    w.step("sphere-meets", _meets_equation(ray, sphere))
    if not sphere.at_origin():
        w.step("sphere-shift", eq(Terms((P0, Scaled(-1, C))), f), centre=sphere.centre)
    start = P0 if sphere.at_origin() else Terms((P0, Scaled(-1, C)))
    if all(x.is_Rational for x in (*v, *f, sphere.r2)):  # Quadratic.of worked them out
        vv, fv, ff = q.a, q.b / 2, q.c + sphere.r2
    else:
        vv, fv, ff = simplest(v.norm2()), simplest(f.dot(v)), simplest(f.norm2())
    general = Terms(
        (
            Implicit((Norm(V, True), T2)),
            Implicit((Scaled(2, Dot(start, V)), T)),
            Norm(start, True),
            MINUS_R2,
        )
    )
    w.step("sphere-general", eq(general, 0))
    w.step(
        "sphere-coefficients",
        eq(Norm(V, True), vv),
        eq(Dot(start, V), fv),
        eq(Norm(start, True), ff),
        eq(R2, sphere.r2),
    )
    poly = t_poly(q.a, q.b, q.c)
    w.step(
        "sphere-substituted",
        eq(Terms((t_poly(vv, 0, 0), Implicit((Scaled(2, fv), T)), ff, -sphere.r2)), 0),
        eq(poly, 0),
    )
    a, b, c = q.reduced
    if q.content != 1:  # the notes divide 14t² − 124t + 272 = 0 by 2
        key, by = (
            ("sphere-divide", q.content)
            if q.content.is_Integer
            else ("sphere-multiply", 1 / q.content)
        )
        w.step(key, eq(t_poly(a, b, c), 0), by=by)
    disc = q.disc
    where = sign(disc)
    w.step(
        {1: "sphere-disc-two", 0: "sphere-disc-tangent", -1: "sphere-disc-miss"}[where],
        discriminant_line(a, b, c),
        disc=disc,
    )
    result = SphereResult(found)
    problem = {"ray": ray, "sphere": sphere}
    if not found.items:
        return Solution("sphere", problem, result, w.done())
    w.step(
        "sphere-roots",
        roots_line(a, b, disc),
        *(eq(T, x.t) for x in found.items),
    )
    w.step("sphere-points", *(evaluated_point(ray, x.t, x.point) for x in found.items))
    conclude(w, ray, sphere, result)
    return Solution("sphere", problem, result, w.done())


def first_step(w: Working, ray: Ray, found: Crossings) -> None:
    """Which point the ray meets first, or why it meets none, read from the crossings."""
    first, nxt, here = found.first_hit, found.next, found.at_start
    if found.items[0].event is Event.TOUCH:
        c = found.items[0]
        key = {Where.AHEAD: "sphere-tangent", Where.START: "sphere-tangent-start"}
        w.step(key.get(c.where, "sphere-tangent-behind"), start=ray.origin, point=c.point, t=c.t)
    elif first is None:
        w.step("sphere-behind-start", start=ray.origin)
    elif here is not None and nxt is not None:
        w.step("sphere-starts-on-going-in", start=ray.origin, point=nxt.point, t=nxt.t)
    elif here is not None:
        other = found.items[0]
        w.step("sphere-starts-on-leaving", start=ray.origin, point=other.point, t=other.t)
    elif first is found.items[1]:
        w.step("sphere-starts-inside", start=ray.origin, point=first.point, t=first.t)
    else:
        w.step("sphere-first", start=ray.origin, point=first.point, t=first.t)


def conclude(w: Working, ray: Ray, sphere: Sphere, result: SphereResult) -> None:
    """Which point the ray meets first, or that it meets none."""
    if not result.roots:
        w.step("sphere-misses")
    else:
        first_step(w, ray, result.crossings)
