"""What a scene file may say (points as arrays, a camera by fov) and the mistakes it is told
about at their line (a mistyped table, colour and color, TOML nested or dotted too far)."""

from __future__ import annotations

import pytest
import sympy as sp

from solver.core.vector import Vec3
from solver.errors import RaysolveError
from solver.scene import load_scene, parse_scene

CAMERA = """
[[object]]
plane = "y = 0"

[camera]
eye = [0, 1, 6]
look_at = "(0, 1, 0)"
"""


def test_points_may_be_arrays_as_well_as_strings():
    sc = parse_scene(
        """
ray = { origin = [0, 1, 6], direction = [0, "-1/2", -1] }
[[object]]
triangle = [[0, 0, 0], [1, 0, 0], ["0", 1, 0.5]]
[[object]]
cylinder = { from = [0, 0, 0], to = [0, 2, 0], radius = 1 }
[[light]]
position = [3, 5.5, 5]
"""
    )
    assert sc.ray.origin == Vec3(0, 1, 6)
    assert sc.ray.direction == Vec3(0, sp.Rational(-1, 2), -1)
    assert sc.lights[0].position == Vec3(3, sp.Rational(11, 2), 5)


@pytest.mark.parametrize(
    ("fov", "width"),
    [
        ("90", sp.Integer(2)),
        ("60", 2 * sp.sqrt(3) / 3),
        ("45", 2 * sp.sqrt(2) - 2),
        ("40", sp.Rational(521688, 716663)),  # 2·tan 20° to six digits' denominator
    ],
)
def test_a_camera_by_its_field_of_view(fov, width):
    sc = parse_scene(CAMERA + f"fov = {fov}\n")
    assert sc.camera.width == width
    assert abs(float(width) - 2 * float(sp.tan(sp.pi * int(fov) / 360))) < 1e-11


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            CAMERA + "fov = 60\nwidth = 1\n",
            "scene.toml:8: give the camera's fov or its width, not both",
        ),
        (
            CAMERA + "fov = 180\n",
            "scene.toml:8: fov is the field of view in degrees, more than 0 and at most 179, "
            "not 180",
        ),
        (
            CAMERA + "width = 1e308\n",
            "scene.toml:8: the width 1e+308: the exponent in 1e+308 is too large: raysolve allows "
            "at most e±40",
        ),
        (
            CAMERA + "width = 5000\n",
            "scene.toml:8: the image plane's width must be more than 0 and at most 1000 (one unit "
            "ahead of the eye)",
        ),
        (
            'ray = "(0, 1, 6) + t(0, 0, -1)"\n\n[[objects]]\nplane = "y = 0"\n',
            "scene.toml:3: a scene has no [[objects]] table (did you mean [[object]]? it has "
            "[[object]], [[light]], [material.NAME], [camera], [ray])",
        ),
        (
            CAMERA + "\n[camara]\nfov = 1\n",
            "scene.toml:9: a scene has no [camara] table (did you mean [camera]? it has "
            "[[object]], [[light]], [material.NAME], [camera], [ray])",
        ),
        (
            'ray = "(0, 1, 6) + t(0, 0, -1)"\n[[object]]\nplane = "y = 0"\ncolour = [1, 0, 0]\n'
            "color = [0, 1, 0]\n",
            "scene.toml:5: give colour or color, not both",
        ),
        (
            'ray = "(0, 1, 6) + t(0, 0, -1)"\n[[object]]\nplane = "y = 0"\ncolr = [1, 0, 0]\n',
            "scene.toml:4: object 1 has no setting 'colr' (did you mean 'color'? it takes box, "
            "color, colour, cylinder, fresnel, ior, material, name, plane, sphere, triangle)",
        ),
        (
            'ray = "(0, 1, 6) + t(0, 0, -1)"\n[object]\nplane = "y = 0"\n',
            "scene.toml:2: each object is an [[object]] table (two brackets)",
        ),
        (
            'ray = "(0, 1, 6) + t(0, 0, -1)"\n[[object]]\nplane = "y = 0"\n[[light]]\n'
            "position = [1, 2]\n",
            "scene.toml:5: the light's position has 2 numbers; a point or vector has 3, such as "
            "[3, 5, 5]",
        ),
    ],
)
def test_a_scene_mistake_is_named_at_its_line(text, message):
    with pytest.raises(RaysolveError) as info:
        parse_scene(text)
    assert str(info.value) == message


@pytest.mark.parametrize(
    "text",
    [
        "x = " + "[" * 5000 + "]" * 5000,  # tomllib: RecursionError
        "x = " + "{a = " * 3000 + "1" + "}" * 3000,
        "a" + ".a" * 30000 + " = 1",  # a 60 KB dotted key: tomllib took 3 GB
        "[" + "a." * 20000 + "a]",
    ],
)
def test_toml_that_would_make_tomllib_work_too_hard_is_refused_first(text, monkeypatch):
    """Refused before tomllib reads a character of it (tomllib is not called at all)."""
    import solver.scene.load as load

    def unread(*args, **kwargs):
        raise AssertionError("tomllib was asked to read it")

    monkeypatch.setattr(load.tomllib, "loads", unread)
    with pytest.raises(RaysolveError, match=r"^scene\.toml:1: (arrays or tables are nested|a key)"):
        parse_scene(text)


def test_brackets_and_dots_inside_strings_and_comments_are_not_counted():
    text = (
        'name = "[[[[[[[[[[[[a.b.c.d.e.f.g.h.i.j]"  # [[[[[[[[[[[[ a.b.c.d.e.f.g.h.i.j\n'
        "notes = '''\n{{{{{{{{{{{{ \"\"\" '''\n"
        'ray = "(0, 1, 6) + t(0, 0, -1)"\n[[object]]\nplane = "y = 0"\n'
    )
    with pytest.raises(RaysolveError, match="a scene has no setting 'notes'"):
        parse_scene(text)  # read through: only the unknown setting is wrong


def test_a_huge_scene_file_is_not_read_into_memory(tmp_path):
    big = tmp_path / "big.toml"
    big.write_bytes(b"# " + b"x" * (300 * 1024))
    with pytest.raises(RaysolveError, match=r"big.toml: the file is larger than 256 KB"):
        load_scene(big)


def test_too_many_objects_are_refused_before_they_are_parsed(monkeypatch):
    import solver.scene.load as load

    def unread(*args, **kwargs):
        raise AssertionError("an object was read")

    monkeypatch.setattr(load, "_object", unread)
    text = 'ray = "(0, 1, 6) + t(0, 0, -1)"\n' + '[[object]]\nplane = "y = 0"\n' * 1001
    with pytest.raises(
        RaysolveError, match=r"the scene has 1001 objects; raysolve takes at most 1000"
    ):
        parse_scene(text)


@pytest.mark.parametrize(
    "name", ["sample", "shapes", "box-shadow", "glass-slab", "tir-sphere", "two-mirrors"]
)
def test_every_shipped_scene_has_a_camera(name):
    assert load_scene(name).camera is not None
