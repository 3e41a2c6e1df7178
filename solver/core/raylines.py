"""Working lines about the ray itself, shared by every solver: P(t) coordinate by coordinate."""

from __future__ import annotations

import math

import sympy as sp

from .entities import Ray
from .exact import T, line_at, rational, same, simplest, simplest_vec, times_t
from .scalar import one_surd
from .vector import AXES, Vec3
from .working import Applied, Eq, Math, Scaled, Sym, Terms, eq, sym

P = Sym("P")


def coordinate(p: sp.Expr, v: sp.Expr) -> Math:
    """p + v·t written as the notes write it: 1 + t, 9 − t, 5 − 2t, t/2, 0."""
    if _zero(v):
        return p
    vt = times_t(v)
    return vt if _zero(p) else Terms((p, vt))


def _zero(x: sp.Expr) -> bool:
    """x == 0, structurally (a rational's numerator read at once)."""
    return x.p == 0 if getattr(x, "is_Rational", False) else x == 0


def coordinates(ray: Ray) -> tuple[Math, Math, Math]:
    return tuple(coordinate(p, v) for p, v in zip(ray.origin, ray.direction, strict=True))


def parametric_lines(ray: Ray) -> list[Eq]:
    """x = 1 + t, y = 0, z = −2t."""
    return [eq(sym(a), c) for a, c in zip(AXES, coordinates(ray), strict=True)]


def parametric_point(ray: Ray, coords: tuple[Math, Math, Math] | None = None) -> Eq:
    """P(t) = (9 − t, t/2, −t/2) (``coords``: the ray's coordinates, if already written)."""
    return eq(Applied(P, T), coordinates(ray) if coords is None else coords)


def point_lines(ray: Ray, t: sp.Expr) -> list[Eq]:
    """x = 1 + 2/3 = 5/3, y = 0, z = −2(2/3) = −4/3: each coordinate with t put in."""
    lines = []
    for axis, p, v, value in zip(AXES, ray.origin, ray.direction, point_at(ray, t), strict=True):
        moved = t if v == 1 else Scaled(v, t)
        shown = p if _zero(v) else moved if _zero(p) else Terms((p, moved))
        lines.append(eq(sym(axis), value) if shown == value else eq(sym(axis), shown, value))
    return lines


def point_at(ray: Ray, t: sp.Expr) -> Vec3:
    """P(t), each coordinate in its simplest form (in rationals when the ray's numbers are
    rational and t is p + q·√m, as a sphere's roots are)."""
    found = one_surd(t) if isinstance(t, sp.Expr) else None
    if found is None or not ray.rational:
        return simplest_vec(ray.at(t))
    o, d = ray.origin, ray.direction
    if found[2] == 1:  # a rational t = n/m: p + v·t = (p.p·v.q·m + v.p·n·p.q) / (p.q·v.q·m)
        n, m = t.p, t.q
        pairs = ((o.x, d.x), (o.y, d.y), (o.z, d.z))
        return Vec3(*[rational(p.p * v.q * m + v.p * n * p.q, p.q * v.q * m) for p, v in pairs])
    return Vec3(*(line_at(p, v, found) for p, v in zip(o, d, strict=True)))


def t_through(ray: Ray, point: Vec3) -> sp.Expr | None:
    """The t with P0 + t·v = ``point`` (the foot of the point on the line), or None when the
    point is not on the ray's line. In whole numbers when every number is rational (an
    answer's point, the notes' rays): each scaled by their common denominator, Q = O + t·V,
    so t is (Q − O)·V / V·V, the same t, without sympy's arithmetic."""
    p0, v = ray.origin, ray.direction
    nums = (point.x, point.y, point.z, p0.x, p0.y, p0.z, v.x, v.y, v.z)
    if all([c.is_Rational for c in nums]):
        d = math.lcm(*[int(c.q) for c in nums])
        n = [int(c.p) * (d // int(c.q)) for c in nums]  # Q, O and V over the one denominator
        a, b, c = n[0] - n[3], n[1] - n[4], n[2] - n[5]  # Q − O
        vx, vy, vz = n[6], n[7], n[8]
        num = a * vx + b * vy + c * vz
        den = vx * vx + vy * vy + vz * vz  # t = num / den where Q − O = t·V
        if a * den != num * vx or b * den != num * vy or c * den != num * vz:
            return None
        return sp.Rational(num, den)
    t = simplest((point - p0).dot(v) / v.norm2())
    return t if same(simplest_vec(p0 + v * t), point) else None


def coordinates_at(coords: Vec3, t: sp.Expr) -> Vec3:
    """P(t) = (x(t), y(t), z(t)) at a value of t, each coordinate in its simplest form."""
    return simplest_vec(Vec3(*(c.subs(T, t) for c in coords)))


def evaluated_point(ray: Ray, t: sp.Expr, point: Vec3 | None = None) -> Eq:
    """P(1) = (−3, 0, 0) + 1(1, 1, 0) = (−2, 1, 0) (``point``: P(t), if already worked out)."""
    point = point_at(ray, t) if point is None else point
    return eq(Applied(P, t), Terms((ray.origin, Scaled(t, ray.direction))), point)
