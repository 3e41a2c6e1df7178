"""Ray against plane, as in §1.1 of the notes: substitute, solve for t, then the side from n·v."""

from __future__ import annotations

from .derivation import Working
from .entities import Plane, Ray
from .exact import T, sign, simplest
from .raylines import P, coordinates, parametric_lines, point_at, point_lines
from .results import Hit, PlaneResult, Solution
from .working import Applied, Dot, Eq, Scaled, Sym, Terms, eq

N, V = Sym("n", vector=True), Sym("v", vector=True)


def substitution(ray: Ray, plane: Plane) -> Eq:
    """The plane's equation with x, y, z replaced by the ray's coordinates, unsimplified."""
    items = [
        Scaled(a, c) if a != 1 or isinstance(c, Terms) else c
        for a, c in zip(plane.normal, coordinates(ray), strict=True)
        if a != 0
    ]
    if len(items) == 1 and isinstance(items[0], Scaled) and items[0].coef == 1:
        items = [items[0].expr]
    if plane.constant != 0:
        items.append(plane.constant)
    lhs = Terms(tuple(items)) if len(items) > 1 else items[0]
    return eq(lhs, plane.rhs)


def solve_plane(ray: Ray, plane: Plane) -> Solution:
    """Where the line P0 + t·v meets the plane, and whether the ray hits its front or back."""
    w = Working("plane", ray=ray, plane=plane)
    n, v, p0 = plane.normal, ray.direction, ray.origin
    w.step("plane-parametric", *parametric_lines(ray), ray=ray)
    w.step("plane-substitute", substitution(ray, plane), plane=plane)
    n_dot_v = simplest(n.dot(v))
    k = simplest(plane.offset - n.dot(p0))  # (n·v) t = k − n·P0
    w.step("plane-collect", eq(n_dot_v * T, k))
    if sign(n_dot_v) == 0:
        status = "contained" if sign(k) == 0 else "parallel"
        w.step(f"plane-{status}", eq(Dot(N, V), Dot(n, v), 0))
        return Solution(
            "plane", {"ray": ray, "plane": plane}, PlaneResult(status, n_dot_v), w.done()
        )
    t = simplest(k / n_dot_v)
    w.step("plane-t", eq(T, t))
    point = point_at(ray, t)
    w.step("plane-point", *point_lines(ray, t), eq(Applied(P, t), point), point=point)
    w.step("plane-normal", eq(Dot(N, V), Dot(n, v), n_dot_v), normal=n)
    result = PlaneResult("hit", n_dot_v, Hit(t, point))
    w.step(f"plane-side-{result.side}", n_dot_v=n_dot_v)
    where = sign(t)
    w.step(
        "plane-ahead" if where > 0 else "plane-at-start" if where == 0 else "plane-behind-start",
        t=t,
    )
    return Solution("plane", {"ray": ray, "plane": plane}, result, w.done())
