"""Reflection, as in §1.4 of the notes: L = −v/‖v‖ towards the light, n a unit normal,
R = 2(n·L)n − L; off any shape the normal at the first hit P is the shape's own (off a sphere
(P − C)/r, the notes' remark)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ..errors import GeometryError
from .derivation import Working
from .entities import Ray
from .exact import is_unit, sign, simplest, simplest_vec
from .results import Hit, NormalResult, ReflectResult, Solution
from .shapes import Plane, Sphere
from .shapes.sphere_working import solve_sphere
from .vector import Vec3
from .working import Dot, Norm, Over, Scaled, Squared, Sym, Terms, eq

N, V, L, R = (Sym(s, vector=True) for s in "nvLR")
PT, C = Sym("P", vector=True), Sym("C", vector=True)


def _unit(v: Vec3) -> Vec3:
    return simplest_vec(v / v.norm())


@lru_cache(maxsize=4096)
def reflection(normal: Vec3, light: Vec3, n_dot_l: sp.Expr | None = None) -> Vec3:
    """R = 2(n·L)n − L for any n and L, in its simplest form. The engine's own reflection below
    takes a unit normal and writes its working; a slip (a normal that is not a unit vector, a
    rounded L) or a student's own values need the bare formula. ``n_dot_l``: the value of n·L to
    use (a student's own, or −n·L for the sign of n·L confused), else n·L itself."""
    nl = normal.dot(light) if n_dot_l is None else n_dot_l
    return simplest_vec(normal * (2 * nl) - light)


def _reflect_steps(w: Working, direction: Vec3, normal: Vec3) -> tuple[Vec3, sp.Expr, Vec3]:
    """The light vector, n·L and R, each with its working. ``normal`` must be a unit vector."""
    if is_unit(direction):
        light = -direction
        w.step("reflect-light-unit", eq(L, Scaled(-1, V), light))
    else:
        light = _unit(-direction)
        w.step("reflect-light", eq(L, Over(-direction, Norm(V)), light), norm=direction.norm())
    n_dot_l = simplest(normal.dot(light))
    w.step("reflect-dot", eq(Dot(N, L), Dot(normal, light), n_dot_l))
    two_nl = simplest(2 * n_dot_l)
    along = simplest_vec(normal * two_nl)
    reflected = simplest_vec(along - light)
    w.step(
        "reflect-formula",
        eq(
            R,
            Terms((Scaled(Scaled(2, Dot(N, L)), N), Scaled(-1, L))),
            Terms((Scaled(two_nl, normal), Scaled(-1, light))),
            Terms((along, Scaled(-1, light))),
            reflected,
        ),
    )
    if sign(n_dot_l) == 0:
        w.step("reflect-grazing", eq(R, Scaled(-1, L)))
    w.step("reflect-result", eq(R, reflected), reflected=reflected)
    return light, n_dot_l, reflected


def checked(direction: Vec3, normal: Vec3 | None, mirror: Plane | None) -> tuple[Vec3, Vec3]:
    """(the light's direction, the mirror's normal), each checked: real and non-zero."""
    if (normal is None) == (mirror is None):
        raise GeometryError("give the mirror either as a plane or as a normal vector, not both")
    if Vec3.of(direction).is_zero():
        raise GeometryError("the light's direction is the zero vector (0, 0, 0): it goes nowhere")
    direction = Ray(Vec3(0, 0, 0), direction).direction  # validates: non-zero, real
    if mirror is None and Vec3.of(normal).is_zero():
        raise GeometryError("the mirror's normal is the zero vector (0, 0, 0): it has no direction")
    return direction, mirror.normal if mirror is not None else Plane(normal).normal


def reflect_direction(direction: Vec3, normal: Vec3 | None = None, mirror: Plane | None = None):
    """Reflect light travelling along ``direction`` off a mirror plane (or a given normal)."""
    direction, raw = checked(direction, normal, mirror)
    key = "reflect" if mirror is not None else "reflect-normal"
    w = Working(key, direction=direction, mirror=mirror, normal=raw)
    if mirror is not None:
        w.step("reflect-mirror-normal", eq(N, raw), plane=mirror)
    else:
        w.step("reflect-given-normal", eq(N, raw))
    unit = raw if is_unit(raw) else _unit(raw)
    if unit != raw:
        w.step("reflect-unit-normal", eq(N, Over(raw, Norm(N)), unit), norm=raw.norm())
    light, n_dot_l, reflected = _reflect_steps(w, direction, unit)
    result = ReflectResult("reflected", unit, light, n_dot_l, reflected)
    problem = {"direction": direction, "mirror": mirror, "normal": raw}
    return Solution("reflect", problem, result, w.done())


def reflect_off(ray: Ray, shape, hit_solution: Solution) -> Solution:
    """Where the ray first meets ``shape`` (t ≥ 0; ``hit_solution`` is the shape's own solution
    for the ray), the unit normal there, and the reflected direction; the working is the
    shape's, then the reflection's."""
    first = hit_solution.result.crossings.first_hit
    kind = f"reflect-{shape.kind}"
    w = Working(kind, ray=ray, **{shape.kind: shape})
    for step in hit_solution.derivation:
        w.step(step.key, *step.lines, **step.values)
    problem = {"ray": ray, shape.kind: shape}
    if first is None:
        w.step(f"reflect-{shape.kind}-no-hit")
        found = hit_solution.result.crossings
        return Solution(kind, problem, ReflectResult("miss", crossings=found), w.done())
    unit = shape.normal_at(first.point, first.part)
    if isinstance(shape, Sphere):
        outward = first.point - shape.centre
        general = Terms((PT, Scaled(-1, C))) if not shape.at_origin() else PT
        lines = (eq(N, Over(general, Sym("r")), Over(outward, shape.radius), unit),)
    else:
        lines = (eq(N, unit),)
    w.step(f"reflect-{shape.kind}-normal", *lines, point=first.point)
    light, n_dot_l, reflected = _reflect_steps(w, ray.direction, unit)
    hit, found = Hit(first.t, first.point), hit_solution.result.crossings
    result = ReflectResult("reflected", unit, light, n_dot_l, reflected, hit, found)
    return Solution(kind, problem, result, w.done())


def reflect_off_sphere(ray: Ray, sphere: Sphere) -> Solution:
    """Where the ray first meets the sphere, the unit normal there, and the reflected direction."""
    return reflect_off(ray, sphere, solve_sphere(ray, sphere))


def sphere_normal(sphere: Sphere, point: Vec3) -> Solution:
    """The outward normal P − C at a point of the sphere, and the unit normal (P − C)/r."""
    off = simplest(sphere.value_at(point))
    if sign(off) != 0:
        where = "outside" if sign(off) > 0 else "inside"
        raise GeometryError(
            f"the point {tuple(point)} is not on the sphere: |P − C|² − r² = "
            f"{str(off).replace('-', '−')}, "
            f"so it lies {where} it"
        )
    w = Working("normal", sphere=sphere, point=point)
    normal = point - sphere.centre
    squares = Terms(tuple(Squared(c) for c in normal))
    w.step("normal-on-sphere", eq(Norm(Terms((PT, Scaled(-1, C))), True), squares, sphere.r2))
    if sphere.at_origin():
        w.step("normal-vector", eq(N, Terms((PT, Scaled(-1, C))), normal))
    else:
        shown = Terms((point, Scaled(-1, sphere.centre)))
        w.step("normal-vector", eq(N, Terms((PT, Scaled(-1, C))), shown, normal))
    unit = simplest_vec(normal / sphere.radius)
    w.step("normal-unit", eq(N, Over(normal, sphere.radius), unit), unit=unit)
    result = NormalResult(point, normal, unit)
    return Solution("normal", {"sphere": sphere, "point": point}, result, w.done())
