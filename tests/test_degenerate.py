"""Degenerate geometry in every mode: refused, or handled and said plainly, never a traceback.

Zero direction, zero normal, r² ≤ 0 and zero-thickness boxes are refused before any solving, so
they get the same message in exact, float and adaptive mode; a grazing mirror ray (R = v), a
line inside a plane, a tangent ray and a corner touch are solved and said; conflicting options
are refused; coincident objects in a scene are traced.
"""

from __future__ import annotations

import json

import pytest
from hostile_support import assert_own_error, invoke

MODES = ["exact", "float", "adaptive"]


def _ids(value: object) -> str:
    return " ".join(value)[:60] if isinstance(value, list) else "-"


R = "(1, 0, 0) + t(1, 0, -2)"
ZERO_RAY = "(1, 0, 0) + t(0, 0, 0)"
ZERO_DIRECTION = "--ray: the ray's direction is the zero vector (0, 0, 0): it goes nowhere"
R2_NEGATIVE = (
    "--sphere: the sphere's r² must be positive, but it is {}: there is no sphere with r² ≤ 0"
)

REFUSED = [
    (["plane", "--ray", ZERO_RAY, "--plane", "z = 0"], ZERO_DIRECTION),
    (["box", "--ray", ZERO_RAY, "--box", "(0,0,0) to (1,1,1)"], ZERO_DIRECTION),
    (["sphere", "--ray", ZERO_RAY, "--sphere", "x^2 + y^2 + z^2 = 1"], ZERO_DIRECTION),
    (
        ["reflect", "--ray", ZERO_RAY, "--sphere", "x^2 + y^2 + z^2 = 1"],
        ZERO_DIRECTION,
    ),
    (
        ["reflect", "--direction", "(0, 0, 0)", "--mirror", "z = 0"],
        "the light's direction is the zero vector (0, 0, 0): it goes nowhere",
    ),
    (
        ["plane", "--ray", R, "--plane", "0x + 0y + 0z = 1"],
        "--plane: '0x + 0y + 0z = 1' has no x, y or z in it, so it is not a plane",
    ),
    (
        ["plane", "--ray", R, "--plane", "point (0, 0, 0) normal (0, 0, 0)"],
        "--plane: the plane's normal is the zero vector",
    ),
    (
        ["reflect", "--direction", "(1, 0, 0)", "--normal", "(0, 0, 0)"],
        "the mirror's normal is the zero vector (0, 0, 0): it has no direction",
    ),
    (
        ["sphere", "--ray", R, "--sphere", "x^2 + y^2 + z^2 = 0"],
        R2_NEGATIVE.format(0),
    ),
    (
        ["sphere", "--ray", R, "--sphere", "x^2 + y^2 + z^2 = -4"],
        R2_NEGATIVE.format(-4),
    ),
    (
        ["sphere", "--ray", R, "--sphere", "(x - 1)^2 + y^2 + z^2 + 1 = 0"],
        R2_NEGATIVE.format(-1),
    ),
    (
        ["sphere", "--ray", R, "--sphere", "centre (0, 0, 0) radius 0"],
        "--sphere: the sphere's radius must be positive, but it is 0",
    ),
    (
        ["box", "--ray", R, "--box", "x=0, x=0, y=0, y=4, z=0, z=-2"],
        "--box: the box has zero thickness in x: both x-faces are x = 0",
    ),
    (
        ["box", "--ray", R, "--box", "(0, 0, 0) to (5, 4, 0)"],
        "--box: the box has zero thickness in z: both z-faces are z = 0",
    ),
    (
        ["box", "--ray", R, "--box", "0 ≤ x ≤ 5, 1 ≤ y ≤ 1, 0 ≤ z ≤ 1"],
        "--box: the box has zero thickness in y: both y-faces are y = 1",
    ),
]


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize(("args", "message"), REFUSED, ids=_ids)
def test_degenerate_objects_are_refused_in_every_mode(args, message, mode):
    result = invoke([*args, "--mode", mode])
    assert_own_error(result, message)
    assert result.stderr.startswith(f"raysolve: error: {message}")


CONFLICTS = [
    (
        ["reflect", "--direction", "(1, 0, 0)", "--mirror", "z = 0", "--normal", "(0, 0, 1)"],
        "give the mirror as --mirror PLANE or as --normal VECTOR, not both",
    ),
    (
        ["reflect", "--direction", "(1, 0, 0)"],
        "give the mirror as --mirror PLANE or as --normal VECTOR",
    ),
    (
        ["reflect", "--mirror", "z = 0"],
        (
            "give --direction with --mirror or --normal "
            "(or --ray with --mirror or one of --box, --sphere, --cylinder, --triangle)"
        ),
    ),
    (
        ["reflect", "--direction", "(1, 0, 0)", "--ray", R, "--sphere", "x^2 + y^2 + z^2 = 1"],
        (
            "--direction goes with --mirror or --normal (light along a direction reflected off "
            "a mirror), not with --ray and --sphere"
        ),
    ),
    (
        ["reflect", "--ray", R],
        (
            "--ray goes with one shape: give --plane, --box, --sphere, --cylinder, --triangle, "
            "or --mirror"
        ),
    ),
    (
        [
            "reflect",
            "--ray",
            R,
            "--box",
            "(0,0,0) to (1,1,1)",
            "--triangle",
            "(0,0,0), (1,0,0), (0,1,0)",
        ],
        "--ray goes with one shape: --box and --triangle were given",
    ),
    (
        ["reflect", "--direction", "(1, 0, 0)", "--cylinder", "from (0,0,0) to (0,2,0) radius 1"],
        "off a cylinder, give --ray too (a direction has no hit point)",
    ),
    (
        ["reflect", "--ray", R, "--sphere", "x^2 + y^2 + z^2 = 1", "--mirror", "z = 0"],
        "--ray goes with one shape: --sphere and --mirror were given",
    ),
]


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize(("args", "message"), CONFLICTS, ids=_ids)
def test_conflicting_options_are_refused(args, message, mode):
    result = invoke([*args, "--mode", mode])
    assert_own_error(result)
    assert result.stderr == f"raysolve: error: {message}\n"


def _json(args: list[str]) -> dict:
    result = invoke([*args, "--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


@pytest.mark.parametrize("mode", MODES)
def test_a_grazing_mirror_ray_is_reflected_unchanged_and_flagged(mode):
    got = _json(["reflect", "--direction", "(1, 0, 0)", "--mirror", "z = 0", "--mode", mode])
    assert got["grazing"] is True
    assert got["reflected_float"] == [1.0, 0.0, 0.0]
    assert float(got["n_dot_l"]) == 0.0


@pytest.mark.parametrize("mode", ["exact", "adaptive"])
def test_a_grazing_mirror_ray_is_said_in_words(mode):
    result = invoke(
        ["reflect", "--direction", "(1, 0, 0)", "--mirror", "z = 0", "--mode", mode, "--plain"]
    )
    assert result.exit_code == 0
    assert "the light runs along the mirror's surface, so it is not turned at all" in " ".join(
        result.stdout.split()
    )
    assert "    R = -L\n" in result.stdout  # -L is v made a unit vector: R = v only for a unit v


@pytest.mark.parametrize("mode", MODES)
def test_a_line_in_a_plane_a_tangent_and_a_corner_touch(mode):
    inside = _json(["plane", "--ray", "(0, 0, 1) + t(1, 0, 0)", "--plane", "z = 1", "--mode", mode])
    assert inside["status"] == "contained"
    tangent = _json(
        ["sphere", "--ray", "(0, 0, 5) + t(1, 0, 0)", "--sphere", "x^2 + y^2 + z^2 = 25"]
        + ["--mode", mode]
    )
    assert tangent["status"] == "tangent"
    touch = _json(
        ["box", "--ray", "(9, 0, 0) + t(-1, 0·5, -0·5)", "--box", "x=0, x=5, y=0, y=4, z=0, z=-2"]
        + ["--mode", mode]
    )
    assert touch["status"] == "touch"


COINCIDENT = """\
name = "twins"
ray = "(0, 0, 5) + t(0, 0, -1)"

[[object]]
name = "a"
{shape} = "{value}"
material = "matte"

[[object]]
name = "b"
{shape} = "{value}"
material = "mirror"

[[light]]
position = "(3, 5, 5)"
"""


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize(
    ("shape", "value"), [("sphere", "x^2 + y^2 + z^2 = 1"), ("plane", "z = 0")]
)
def test_coincident_objects_in_a_scene_are_traced_without_error(tmp_path, shape, value, mode):
    path = tmp_path / "twins.toml"
    path.write_text(COINCIDENT.format(shape=shape, value=value), encoding="utf-8")
    result = invoke(["trace", str(path), "--mode", mode, "--json"])
    assert result.exit_code == 0, result.output
    assert "Traceback" not in result.output


def test_coincident_objects_are_named_as_coinciding(tmp_path):
    path = tmp_path / "twins.toml"
    path.write_text(COINCIDENT.format(shape="sphere", value="x^2 + y^2 + z^2 = 1"), "utf-8")
    result = invoke(["trace", str(path), "--plain"])
    assert (
        "b is hit at the same t = 4: the surfaces meet or coincide there, so the path takes a, "
        "listed first in the scene."
    ) in " ".join(result.stdout.split())


def test_a_grazing_mirror_ray_is_said_in_words_in_float_mode():
    result = invoke(
        ["reflect", "--direction", "(1, 0, 0)", "--mirror", "z = 0", "--mode", "float", "--plain"]
    )
    assert (
        "n.L = 0: the light runs along the mirror's surface, so it is not turned at all: "
        "R = -L, the unit vector along v." in (" ".join(result.stdout.split()))
    )


def test_float_mode_plain_output_is_ascii():
    result = invoke(
        ["reflect", "--direction", "(1, 0, 0)", "--mirror", "z = 0", "--mode", "float", "--plain"]
    )
    assert result.stdout.isascii()
    assert "    n.L = 0.0" in result.stdout


@pytest.mark.parametrize(
    ("ray", "sentence"),
    [
        ("(0, 0, 1) + t(1, 0, 0)", "the whole line lies in the plane."),
        ("(0, 0, 2) + t(1, 0, 0)", "the ray is parallel to the plane"),
    ],
)
def test_a_line_in_or_along_a_plane_is_said_in_words_in_float_mode(ray, sentence):
    result = invoke(["plane", "--ray", ray, "--plane", "z = 1", "--mode", "float", "--plain"])
    assert result.exit_code == 0
    assert sentence in " ".join(result.stdout.split())


@pytest.mark.parametrize(
    ("option", "mirror", "ray", "hit", "reflected"),
    [
        (
            "--box",
            "(0,0,0) to (1,1,1)",
            "(2, 1/2, 1/2) + t(-1, 1/4, 0)",
            ["1", "3/4", "1/2"],
            ["4*sqrt(17)/17", "sqrt(17)/17", "0"],
        ),
        (
            "--cylinder",
            "from (0,0,0) to (0,2,0) radius 1",
            "(-5, 1, 0) + t(1, 0, 0)",
            ["-1", "1", "0"],
            ["-1", "0", "0"],
        ),
        (
            "--triangle",
            "(0,0,0), (1,0,0), (0,1,0)",
            "(1/4, 1/4, 5) + t(0, 0, -1)",
            ["1/4", "1/4", "0"],
            ["0", "0", "1"],
        ),
    ],
)
def test_a_ray_is_reflected_off_any_registered_shape_from_the_cli(
    option, mirror, ray, hit, reflected
):
    result = invoke(["reflect", "--ray", ray, option, mirror, "--json"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    assert (data["status"], data["hit"]["point"], data["reflected"]) == (
        "reflected",
        hit,
        reflected,
    )


def test_square_roots_of_large_products_survive_sympys_factor_cache():
    """sympy 1.14 raised ValueError ('… is not a prime factor of …', sympy#28621) for some
    roots of large whole numbers; the exact engine meets such numbers with decimal inputs."""
    import sympy as sp

    import solver.core  # noqa: F401 - guards the cache on import

    got = (sp.sqrt(989034254522489566) / 10**9) * (sp.sqrt(989034254830458946) / 10**9)
    assert got**2 == sp.Rational(989034254522489566 * 989034254830458946, 10**36)


def test_exact_signs_are_decided_by_intervals_at_rising_precision_then_by_proof():
    """sign() tries mpmath intervals at 106, 212 and 424 bits before sympy's assumptions: a
    difference of 10⁻⁴⁰ is decided by an interval; a true zero written two ways (√2 + √3 and
    √(5 + 2√6)) leaves every interval holding 0, and the proof finds 0; π is not a form the
    intervals know, so sympy decides it."""
    import sympy as sp

    from solver.core.scalar import PRECISIONS, _filtered_sign, sign

    assert PRECISIONS == (106, 212, 424)
    close = sp.Rational(int(sp.sqrt(2).evalf(45) * 10**40), 10**40)  # √2 to 40 digits, below
    assert _filtered_sign(sp.sqrt(2) - close) == 1 and sign(sp.sqrt(2) - close) == 1
    assert sign(close - sp.sqrt(2)) == -1
    zero = sp.sqrt(2) + sp.sqrt(3) - sp.sqrt(5 + 2 * sp.sqrt(6))
    assert _filtered_sign(zero) is None and sign(zero) == 0
    assert _filtered_sign(sp.pi - 3) is None and sign(sp.pi - 3) == 1  # not an algebraic form
