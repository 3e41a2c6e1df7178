"""Scenes: loading (errors with the file's line), exact hand-checked paths, and effect counts."""

import pytest
import sympy as sp

from solver.core import Ray, Vec3
from solver.core.refract import fresnel_split, refract
from solver.core.shapes.cylinder import Cylinder
from solver.core.shapes.cylinder_working import solve_cylinder
from solver.core.shapes.triangle import Triangle, solve_triangle
from solver.resources import exercises_dir
from solver.scene import SceneError, effects_for, load_scene, parse_scene, trace_ray, trace_scene
from solver.scene.tracer import Tracer
from solver.scene.working import verdict

SCENES = exercises_dir() / "scenes"
R = sp.Rational


def scene(name):
    return load_scene(SCENES / f"{name}.toml")


def path(result):
    return [(s.hit.name if s.hit else None, s.effect) for s in result.segments]


# --- hand-checked paths -------------------------------------------------------------------


def test_two_parallel_mirrors():
    r = trace_scene(scene("two-mirrors"))
    assert path(r) == [
        ("upper mirror", "reflection"),
        ("lower mirror", "reflection"),
        ("upper mirror", "reflection"),
        ("wall", "matte"),
    ]
    assert [s.point for s in r.segments] == [
        Vec3(3, 4, 0),
        Vec3(7, 0, 0),
        Vec3(11, 4, 0),
        Vec3(12, 3, 0),
    ]
    s2 = 1 / sp.sqrt(2)
    assert r.segments[1].ray.direction == Vec3(s2, -s2, 0)
    assert r.segments[2].ray.direction == Vec3(s2, s2, 0)
    assert r.colour == (R(1, 2),) * 3
    assert r.counts.effects() == {
        "lambert": 0,
        "shadow-ray": 0,
        "reflection": 3,
        "refraction": 0,
        "total-internal-reflection": 0,
        "fresnel-split": 0,
    }


def test_glass_slab_ray_comes_out_parallel():
    r = trace_scene(scene("glass-slab"))
    assert path(r) == [("slab", "refraction"), ("slab", "refraction"), ("floor", "matte")]
    inside = r.segments[1].ray.direction
    assert inside == Vec3(sp.sqrt(2) / 3, -sp.sqrt(7) / 3, 0)
    assert r.segments[1].point == Vec3(1 + sp.sqrt(14) / 7, 0, 0)
    out = r.segments[2].ray.direction
    incoming = Vec3(1, -1, 0) / sp.sqrt(2)
    assert all(sp.simplify(a - b) == 0 for a, b in zip(out, incoming, strict=True))
    assert r.segments[2].point == Vec3(2 + sp.sqrt(14) / 7, -1, 0)


def test_total_internal_reflection_inside_a_glass_sphere():
    r = trace_scene(scene("tir-sphere"))
    assert path(r) == [
        ("glass ball", "total-internal-reflection"),
        ("glass ball", "total-internal-reflection"),
        ("glass ball", "max-bounces"),
    ]
    assert r.segments[0].point == Vec3(R(6, 5), R(8, 5), 0)
    assert r.segments[1].ray.direction == Vec3(R(7, 25), R(-24, 25), 0)
    assert r.segments[1].t == R(12, 5)
    assert r.segments[1].point == Vec3(R(234, 125), R(-88, 125), 0)
    assert r.colour == (0, 0, 0)
    assert r.counts["total-internal-reflection"] == 2 and r.counts["refraction"] == 0


def test_shadow_cast_by_a_box():
    r = trace_scene(scene("box-shadow"))
    (seg,) = r.segments
    assert seg.hit.name == "ground" and seg.point == Vec3(0, 0, 0)
    overhead, side = seg.shadows
    assert overhead.blocker.name == "block" and overhead.s == R(1, 5)
    assert side.blocker is None and side.cos == 5 / sp.sqrt(41)
    assert r.colour == (R(1, 10) + 5 / sp.sqrt(41),) * 3
    assert r.counts["shadow-ray"] == 2 and r.counts["lambert"] == 1


def test_surface_left_is_excluded_exactly_at_t_zero():
    r = trace_scene(scene("glass-slab"))
    prim, found = r.segments[2].candidates[0]
    assert prim.name == "slab"
    assert tuple(c.t for c in found) == (-sp.sqrt(2), 0)
    assert found.ahead == () and verdict(found) == "left"


# --- only the effects the scene calls for -------------------------------------------------

MATTE_ONLY = """
ray = "(0, 1, 5) + t(0, -1/5, -1)"
[[object]]
plane = "y = 0"
[[object]]
sphere = "x^2 + (y - 1)^2 + z^2 = 1"
colour = [0.9, 0.1, 0.1]
"""


def test_matte_only_scene_runs_no_reflection_refraction_or_shadow(monkeypatch):
    from solver.scene import arith

    def boom(*a, **k):
        raise AssertionError("an effect the scene does not call for was computed")

    for name in ("reflect_direction", "refract", "fresnel_split"):
        monkeypatch.setattr(arith, name, boom)
    sc = parse_scene(MATTE_ONLY)
    tracer = Tracer(sc)
    assert effects_for(sc) == () and set(tracer.handlers) == {"matte"}
    r = trace_ray(sc, sc.ray)
    assert path(r) == [("sphere 2", "matte")]
    assert all(v == 0 for v in r.counts.effects().values())
    keys = r.derivation.keys()
    assert "scene-no-effects" in keys
    assert not any(k.startswith(("reflect", "refract", "fresnel")) for k in keys)


def test_mirror_scene_without_light_casts_no_shadow_rays():
    sc = scene("two-mirrors")
    assert effects_for(sc) == ("reflection",)
    r = trace_scene(sc)
    assert r.counts["shadow-ray"] == 0 and r.counts["lambert"] == 0


def test_fresnel_off_removes_the_split():
    text = (SCENES / "sample.toml").read_text()
    on, off = parse_scene(text), parse_scene(text.replace("fresnel = true", "fresnel = false"))
    assert "fresnel-split" in effects_for(on) and "fresnel-split" not in effects_for(off)
    from solver.parse import parse_ray

    ray = parse_ray("(0, 1, 6) + t(1/5, -1/25, -1)")  # into the glass ball
    r = trace_ray(off, ray)
    assert r.counts["fresnel-split"] == 0 and r.counts["refraction"] >= 1
    assert all(s.effect != "fresnel-split" for s in r.segments)


# --- refraction, cylinder, triangle -------------------------------------------------------


def test_refract_snell_and_schlick():
    r = refract(Vec3(1, -1, 0), Vec3(0, 1, 0), R(3, 2)).result
    assert r.entering and r.eta == R(2, 3) and r.k == R(7, 9)
    assert r.refracted == Vec3(sp.sqrt(2) / 3, -sp.sqrt(7) / 3, 0)
    f = fresnel_split(r).result
    r0 = R(1, 25)
    expected = r0 + (1 - r0) * (1 - 1 / sp.sqrt(2)) ** 5
    assert sp.simplify(f.reflectance - expected) == 0
    assert sp.simplify(f.reflectance + f.transmittance - 1) == 0


def test_cylinder_capped_and_infinite():
    ray = Ray(Vec3(-5, 1, 0), Vec3(1, 0, 0))
    hits = solve_cylinder(ray, Cylinder(Vec3(0, 0, 0), Vec3(0, 1, 0), 4)).result.hits
    assert [(h.t, h.point, h.part) for h in hits] == [
        (3, Vec3(-2, 1, 0), ("side",)),
        (7, Vec3(2, 1, 0), ("side",)),
    ]
    down = Ray(Vec3(0, 5, 0), Vec3(1, -4, 0))
    capped = solve_cylinder(down, Cylinder(Vec3(0, 0, 0), Vec3(0, 2, 0), 4, True)).result
    assert [(h.t, h.part) for h in capped.hits] == [(R(3, 4), ("top",)), (R(5, 4), ("base",))]


def test_triangle_inside_and_outside():
    tri = Triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0))
    hit = solve_triangle(Ray(Vec3(R(1, 4), R(1, 4), 5), Vec3(0, 0, -1)), tri).result
    assert hit.status == "hit" and hit.hit.t == 5 and hit.hit.point == Vec3(R(1, 4), R(1, 4), 0)
    miss = solve_triangle(Ray(Vec3(1, 1, 5), Vec3(0, 0, -1)), tri).result
    assert miss.status == "outside" and miss.hit is None


# --- errors with the file's line ----------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        (
            'ray = "(0,0,0) + t(1,0,0)"\n[[object]]\nplane = "y = 0"\nmaterial = "chrome"\n',
            4,
            "unknown material 'chrome'",
        ),
        ('ray = "(0,0,0) + t(1,0,0)"\n[[object]]\n\nsphere = "x^2 + y^2 = "\n', 4, "the sphere"),
        (
            'ray = "(0,0,0) + t(1,0,0)"\n[[object]]\nsphere = "x^2+y^2+z^2=1"\n'
            'material = "glass"\nior = -1.5\n',
            5,
            "must be positive",
        ),
        (
            'ray = "(0,0,0) + t(1,0,0)"\n[[object]]\nplane = "y = 0"\ncolr = [1, 1, 1]\n',
            4,
            "no setting 'colr'",
        ),
        ('ray = "(0,0,0) + t(1,0,0)"\n[[object]\nplane = "y = 0"\n', 2, "not valid TOML"),
        ('[[object]]\nplane = "y = 0"\n', None, "needs a ray"),
    ],
)
def test_errors_name_the_line(text, line, words):
    with pytest.raises(SceneError) as err:
        parse_scene(text, "bad.toml")
    assert err.value.line == line
    where = f"bad.toml:{line}: " if line else "bad.toml: "
    assert str(err.value).startswith(where) and words in str(err.value)


def test_every_shipped_scene_loads():
    names = sorted(p.stem for p in SCENES.glob("*.toml"))
    assert {"sample", "two-mirrors", "glass-slab", "tir-sphere", "box-shadow", "shapes"} <= set(
        names
    )
    for n in names:
        assert scene(n).primitives
