"""The exact engine on its own (no parsing): every case of every solver, with exact values."""

import sys

import pytest
import sympy as sp

from solver.core import (
    Box,
    Plane,
    Ray,
    Sphere,
    Vec3,
    reflect_direction,
    reflect_off_sphere,
    solve_box,
    solve_plane,
    solve_sphere,
    sphere_normal,
)
from solver.errors import GeometryError

H = sp.Rational(1, 2)
S6 = sp.sqrt(6)


def test_core_imports_no_ui_or_numeric_libraries():
    import subprocess

    heavy = "('rich', 'typer', 'jinja2', 'numpy', 'matplotlib')"
    code = f"import sys, solver.core; print(sorted(m for m in {heavy} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_plane_example_of_the_notes():
    r = solve_plane(Ray((1, 0, 0), (1, 0, -2)), Plane((1, 2, -1), -3, 0)).result
    assert r.status == "hit"
    assert r.hit.t == sp.Rational(2, 3)
    assert r.hit.point == Vec3(sp.Rational(5, 3), 0, sp.Rational(-4, 3))
    assert r.n_dot_v == 3
    assert r.side == "behind"
    assert r.hit.ahead is True


def test_plane_front_and_behind_start():
    r = solve_plane(Ray((5, 5, 5), (1, 3, -2)), Plane((0, 0, 1))).result
    assert (r.hit.t, r.side) == (sp.Rational(5, 2), "front")
    r = solve_plane(Ray((0, 0, 5), (0, 0, 1)), Plane((0, 0, 1))).result
    assert r.hit.t == -5 and r.hit.ahead is False and r.side == "behind"


def test_plane_parallel_and_contained():
    assert solve_plane(Ray((0, 0, 1), (1, 0, 0)), Plane((0, 0, 1))).result.status == "parallel"
    res = solve_plane(Ray((0, 0, 0), (1, 0, 0)), Plane((0, 0, 1))).result
    assert res.status == "contained" and res.side is None and res.hit is None


def test_plane_working_shows_the_unsimplified_substitution():
    keys = solve_plane(Ray((1, 0, 0), (1, 0, -2)), Plane((1, 2, -1), -3, 0)).derivation.keys()
    assert keys == [
        "plane-parametric",
        "plane-substitute",
        "plane-collect",
        "plane-t",
        "plane-point",
        "plane-normal",
        "plane-side-behind",
        "plane-ahead",
    ]


def test_box_touches_an_edge():
    r = solve_box(Ray((9, 0, 0), (-1, H, -H)), Box((0, 0, -2), (5, 4, 0))).result
    assert r.status == "touch"
    assert r.entry.t == r.exit.t == 4
    assert r.entry.point == Vec3(5, 2, -2)
    assert [(f.axis, f.value) for f in r.entry.faces] == [(0, 5)]
    assert [(f.axis, f.value) for f in r.exit.faces] == [(2, -2)]


def test_box_entry_and_exit():
    r = solve_box(Ray((1, 3, 5), (H, 1, -1)), Box((0, 0, -3), (5, 10, 0))).result
    assert r.status == "hit"
    assert (r.entry.t, r.entry.point) == (5, Vec3(sp.Rational(7, 2), 8, 0))
    assert (r.exit.t, r.exit.point) == (7, Vec3(sp.Rational(9, 2), 10, -2))


def test_box_miss_and_zero_component_slabs():
    assert solve_box(Ray((2, 2, 2), (1, 0, 0)), Box((0, 0, 0), (1, 1, 1))).result.status == "miss"
    r = solve_box(Ray((H, -1, H), (0, 1, 0)), Box((0, 0, 0), (1, 1, 1))).result
    assert (r.status, r.entry.t, r.exit.t) == ("hit", 1, 2)


def test_box_ray_lying_in_a_face_still_hits():
    lo = Vec3(sp.Rational(3223, 1000), sp.Rational(241, 1000), sp.Rational(2119, 1000))
    hi = Vec3(sp.Rational(3225, 1000), sp.Rational(243, 1000), sp.Rational(2121, 1000))
    ray = Ray(
        (sp.Rational(3225, 1000), sp.Rational(243, 1000), sp.Rational(2221, 1000)), (0, 0, -1)
    )
    r = solve_box(ray, Box(lo, hi)).result
    assert (r.status, r.entry.t, r.exit.t) == ("hit", sp.Rational(1, 10), sp.Rational(51, 500))


def test_box_edge_graze_is_a_touch():
    r = solve_box(Ray((-1, 0, H), (1, 1, 0)), Box((0, 0, 0), (1, 1, 1))).result
    assert (r.status, r.entry.t) == ("touch", 1)


def test_sphere_two_roots_and_first():
    r = solve_sphere(Ray((-3, 0, 0), (1, 1, 0)), Sphere((0, 0, 0), 5)).result
    assert r.status == "two"
    assert [h.t for h in r.roots] == [1, 2]
    assert r.first_hit.point == Vec3(-2, 1, 0)


def test_sphere_roots_behind_start_and_tangent():
    r = solve_sphere(Ray((1, 1, 0), (4, 4, 4)), Sphere((0, 0, 0), 1)).result
    assert [h.t for h in r.roots] == [sp.Rational(-1, 4), sp.Rational(-1, 12)]
    assert r.first_hit is None
    r = solve_sphere(Ray((-3, 2, 1), (1, 0, 0)), Sphere((0, 0, 0), 5)).result
    assert r.status == "tangent" and [h.point for h in r.roots] == [Vec3(0, 2, 1)]


def test_sphere_miss_and_off_centre():
    assert solve_sphere(Ray((0, 5, 0), (1, 0, 0)), Sphere((0, 0, 0), 1)).result.status == "miss"
    r = solve_sphere(Ray((0, 0, 0), (1, 0, 0)), Sphere((1, -2, 0), 9)).result
    assert [h.t for h in r.roots] == [1 - sp.sqrt(5), 1 + sp.sqrt(5)]


def test_reflect_example_and_exercise():
    r = reflect_direction(Vec3(1 / S6, 1 / S6, 2 / S6), mirror=Plane((0, 1, 0), 0, 4)).result
    assert r.reflected == Vec3(1 / S6, -1 / S6, 2 / S6)
    assert r.n_dot_l == -1 / S6
    v = Vec3(H, -1 / sp.sqrt(2), H)
    r = reflect_direction(v, mirror=Plane((2, 0, -1), 0, -2)).result
    assert r.reflected == Vec3(sp.Rational(1, 10), -1 / sp.sqrt(2), sp.Rational(7, 10))


def test_reflect_grazing_and_conflicting_mirror():
    r = reflect_direction(Vec3(1, 0, 0), normal=Vec3(0, 1, 0)).result
    assert r.grazing and r.reflected == Vec3(1, 0, 0)
    with pytest.raises(GeometryError, match="not both"):
        reflect_direction(Vec3(1, 0, 0), normal=Vec3(0, 1, 0), mirror=Plane((0, 1, 0)))


def test_reflect_off_sphere_examples():
    r = reflect_off_sphere(Ray((5, 1, 1), (-1, -1, -1)), Sphere((0, 0, 0), 16)).result
    s3 = sp.sqrt(3)
    assert r.hit.point == Vec3(4, 0, 0) and r.normal == Vec3(1, 0, 0)
    assert r.reflected == Vec3(1 / s3, -1 / s3, -1 / s3)
    r = reflect_off_sphere(Ray((2, 10, 15), (-1, -3, -2)), Sphere((0, 0, 0), 57)).result
    s14 = sp.sqrt(14)
    assert r.hit.point == Vec3(-2, -2, 7)
    assert r.reflected == Vec3(-27 / (19 * s14), -65 / (19 * s14), -10 / (19 * s14))
    assert sp.simplify(r.reflected.norm2()) == 1


def test_reflect_off_sphere_that_is_missed():
    r = reflect_off_sphere(Ray((0, 5, 0), (1, 0, 0)), Sphere((0, 0, 0), 1)).result
    assert r.status == "miss" and r.reflected is None


def test_sphere_normal_and_point_off_sphere():
    r = sphere_normal(Sphere((0, 0, 0), 25), Vec3(0, 3, 4)).result
    assert r.normal == Vec3(0, 3, 4) and r.unit_normal == Vec3(
        0, sp.Rational(3, 5), sp.Rational(4, 5)
    )
    with pytest.raises(
        GeometryError, match=r"not on the sphere: \|P − C\|² − r² = 9, so it lies outside"
    ):
        sphere_normal(Sphere((0, 0, 0), 25), Vec3(0, 3, 5))


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: Ray((0, 0, 0), (0, 0, 0)), "the ray's direction is the zero vector"),
        (lambda: Plane((0, 0, 0)), "the plane's normal is the zero vector"),
        (lambda: Sphere((0, 0, 0), 0), "r² must be positive, but it is 0"),
        (lambda: Sphere((0, 0, 0), -4), "r² must be positive, but it is -4"),
        (lambda: Box((0, 0, 0), (1, 0, 1)), "zero thickness in y"),
    ],
)
def test_impossible_entities_are_refused(make, message):
    with pytest.raises(GeometryError, match=message.replace("(", r"\(").replace(")", r"\)")):
        make()


def test_box_zero_component_outside_its_slab_concludes_with_that_slab():
    solution = solve_box(Ray((0, 5, 0), (1, 0, 1)), Box((1, 1, 1), (2, 2, 2)))
    assert solution.result.status == "miss"
    assert solution.derivation.keys()[-1] == "box-miss-slab"
    assert "box-miss" not in solution.derivation.keys()  # noqa: SIM118 (a list of step keys)
