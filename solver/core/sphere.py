"""Ray against sphere, as in §1.3 of the notes.

‖v‖²t² + 2(P0·v)t + ‖P0‖² − r² = 0 for a sphere about the origin; for a centre C the same
with P0 − C. Every real root is reported, and which is met first by the ray (t ≥ 0).
"""

from __future__ import annotations

import sympy as sp

from .derivation import Working
from .entities import Ray, Sphere
from .exact import T, sign, simplest
from .raylines import coordinates, evaluated_point, point_at
from .results import Hit, Solution, SphereResult
from .working import Dot, Eq, Implicit, Norm, Over, PlusMinus, Scaled, Squared, Sym, Terms, eq

P0, V, C = Sym("P0", vector=True), Sym("v", vector=True), Sym("C", vector=True)
R, A, B, CC = sp.symbols("r a b c")


def _meets_equation(ray: Ray, sphere: Sphere) -> Eq:
    """(x0 + tv1)² + … = r², or (x0 + tv1 − a)² + … for a centre (a, b, c)."""
    squares = []
    for c, centre in zip(coordinates(ray), sphere.centre, strict=True):
        inner = c if centre == 0 else Terms((c, -centre))
        squares.append(Squared(inner))
    return eq(Terms(tuple(squares)), sphere.r2)


def quadratic(ray: Ray, sphere: Sphere) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(a, b, c) of a t² + b t + c = 0."""
    f = ray.origin - sphere.centre
    v = ray.direction
    return simplest(v.norm2()), simplest(2 * f.dot(v)), simplest(f.norm2() - sphere.r2)


def solve_sphere(ray: Ray, sphere: Sphere) -> Solution:
    """Every point where the line meets the sphere, and which the ray meets first."""
    w = Working("sphere", ray=ray, sphere=sphere)
    v, f = ray.direction, ray.origin - sphere.centre
    w.step("sphere-meets", _meets_equation(ray, sphere))
    if not sphere.at_origin():
        w.step("sphere-shift", eq(Terms((P0, Scaled(-1, C))), f), centre=sphere.centre)
    start = P0 if sphere.at_origin() else Terms((P0, Scaled(-1, C)))
    vv, fv, ff = simplest(v.norm2()), simplest(f.dot(v)), simplest(f.norm2())
    general = Terms(
        (
            Implicit((Norm(V, True), T**2)),
            Implicit((Scaled(2, Dot(start, V)), T)),
            Norm(start, True),
            -(R**2),
        )
    )
    w.step("sphere-general", eq(general, 0))
    w.step(
        "sphere-coefficients",
        eq(Norm(V, True), vv),
        eq(Dot(start, V), fv),
        eq(Norm(start, True), ff),
        eq(R**2, sphere.r2),
    )
    a, b, c = vv, simplest(2 * fv), simplest(ff - sphere.r2)
    poly = a * T**2 + b * T + c
    w.step(
        "sphere-substituted",
        eq(Terms((vv * T**2, Implicit((Scaled(2, fv), T)), ff, -sphere.r2)), 0),
        eq(poly, 0),
    )
    content = sp.gcd_list([a, b, c]) if all(x.is_Rational for x in (a, b, c)) else 1
    if content not in (0, 1):  # the notes divide 14t² − 124t + 272 = 0 by 2
        a, b, c = a / content, b / content, c / content
        key, by = (
            ("sphere-divide", content) if content.is_Integer else ("sphere-multiply", 1 / content)
        )
        w.step(key, eq(a * T**2 + b * T + c, 0), by=by)
    disc = simplest(b**2 - 4 * a * c)
    where = sign(disc)
    w.step(
        {1: "sphere-disc-two", 0: "sphere-disc-tangent", -1: "sphere-disc-miss"}[where],
        eq(Terms((B**2, -4 * A * CC)), Terms((Squared(b), Scaled(Scaled(-4, a), c))), disc),
        disc=disc,
    )
    if where < 0:
        result = SphereResult("miss")
        return Solution("sphere", {"ray": ray, "sphere": sphere}, result, w.done())
    root = sp.sqrt(disc)
    ts = sorted(
        {simplest((-b - root) / (2 * a)), simplest((-b + root) / (2 * a))},
        key=lambda t: t.evalf(60),
    )
    w.step(
        "sphere-roots",
        eq(T, Over(PlusMinus(-b, root), 2 * a)),
        *(eq(T, t) for t in ts),
    )
    roots = tuple(Hit(t, point_at(ray, t)) for t in ts)
    w.step("sphere-points", *(evaluated_point(ray, r.t) for r in roots))
    result = SphereResult("two" if where > 0 else "tangent", roots)
    _first_step(w, ray, result)
    return Solution("sphere", {"ray": ray, "sphere": sphere}, result, w.done())


def _first_step(w: Working, ray: Ray, result: SphereResult) -> None:
    """Which point the ray meets first, or why it meets none (roots behind its start)."""
    first = result.first_hit
    if result.status == "tangent":
        key = "sphere-tangent" if first else "sphere-tangent-behind"
    elif first is None:
        key = "sphere-behind-start"
    elif sign(first.t) == 0:
        key = "sphere-starts-on"
    elif first is result.roots[1]:
        key = "sphere-starts-inside"
    else:
        key = "sphere-first"
    hit = first or result.roots[0]
    w.step(key, start=ray.origin, point=hit.point, t=hit.t)
