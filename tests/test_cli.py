"""The command line: real output, exact JSON fields, exit codes, one-line errors."""

import json

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

runner = CliRunner()

PLANE = ["plane", "--ray", "x = 1 + t, y = 0, z = -2t", "--plane", "x + 2y - z - 3 = 0"]
PLANE_VIEW = """\
Where does the ray P = (1, 0, 0) + t(1, 0, −2) meet the plane
x + 2y − z − 3 = 0?

The parametric equations of the ray are
    x = 1 + t
    y = 0
    z = −2t

Substitute them into the equation of the plane x + 2y − z − 3 = 0:
    (1 + t) + 2(0) − (−2t) − 3 = 0

Collect the terms in t:
    3t = 2

so
    t = 2/3   ≈ 0.6667

Hence the point of intersection is
    x = 1 + 2/3 = 5/3   ≈ 1.667
    y = 0
    z = −2(2/3) = −4/3   ≈ −1.333
    P(2/3) = (5/3, 0, −4/3)   ≈ (1.667, 0, −1.333)

Now, a normal to the plane is n = (1, 2, −1). Since
    n·v = (1, 2, −1)·(1, 0, −2) = 3

this is positive, so the ray hits the plane from behind.

t > 0, so the point is ahead of the ray's start: the ray itself reaches it.
"""


def run(*args: str):
    return runner.invoke(app, list(args))


def text(output: str) -> str:
    """The output without the spaces rich leaves where it wraps a line."""
    return "\n".join(line.rstrip() for line in output.splitlines()) + "\n"


def test_plane_working_is_printed_the_way_the_notes_set_it_out():
    result = run(*PLANE)
    assert result.exit_code == 0
    assert text(result.output) == PLANE_VIEW


def test_plain_is_ascii_only():
    result = run(*PLANE, "--plain")
    assert result.exit_code == 0
    assert result.output.isascii()
    assert "    (1 + t) + 2(0) - (-2*t) - 3 = 0\n" in result.output
    assert "n.v = (1, 2, -1).(1, 0, -2) = 3" in result.output


def test_plain_has_no_colour_even_when_colour_is_forced(monkeypatch):
    monkeypatch.setenv("FORCE_COLOR", "1")
    assert "\x1b[" not in run(*PLANE, "--plain").output
    assert "\x1b[" in run(*PLANE).output


def test_no_color_is_honoured(monkeypatch):
    monkeypatch.setenv("FORCE_COLOR", "1")
    monkeypatch.setenv("NO_COLOR", "1")
    assert "\x1b[3" not in run(*PLANE).output


def json_of(*args: str) -> dict:
    result = run(*args, "--json")
    assert result.exit_code == 0, result.output
    return json.loads(result.output)


def test_plane_json_fields():
    out = json_of(*PLANE)
    out.pop("steps")
    assert out == {
        "kind": "plane",
        "status": "hit",
        "t": "2/3",
        "t_float": 2 / 3,
        "point": ["5/3", "0", "-4/3"],
        "point_float": [5 / 3, 0.0, -4 / 3],
        "side": "behind",
        "ahead": True,
        "n_dot_v": "3",
        "n_dot_v_float": 3.0,
        # the model: every crossing of the line, and what the ray itself does
        "line": "meets",
        "ray": "hits",
        "start": None,
        "crossings": [
            {
                "t": "2/3",
                "t_float": 2 / 3,
                "point": ["5/3", "0", "-4/3"],
                "point_float": [5 / 3, 0.0, -4 / 3],
                "where": "ahead",
                "event": "back",
                "part": [],
            }
        ],
        "first_hit": {
            "t": "2/3",
            "t_float": 2 / 3,
            "point": ["5/3", "0", "-4/3"],
            "point_float": [5 / 3, 0.0, -4 / 3],
            "ahead": True,
        },
    }


def test_plane_json_parallel_and_contained():
    out = json_of("plane", "--ray", "(0,0,1)+t(1,0,0)", "--plane", "z = 0")
    assert (out["status"], out["t"], out["point"], out["side"], out["ahead"]) == (
        "parallel",
        None,
        None,
        None,
        None,
    )
    assert (
        json_of("plane", "--ray", "(0,0,0)+t(1,0,0)", "--plane", "z = 0")["status"] == "contained"
    )


def test_box_json_touch():
    out = json_of(
        "box", "--ray", "(9, 0, 0) + t(-1, 0·5, -0·5)", "--box", "x=0, x=5, y=0, y=4, z=0, z=-2"
    )
    assert out["status"] == "touch"
    assert out["entry"] == {
        "t": "4",
        "t_float": 4.0,
        "point": ["5", "2", "-2"],
        "point_float": [5.0, 2.0, -2.0],
        "ahead": True,
        "faces": ["x = 5"],
    }
    assert out["exit"]["faces"] == ["z = -2"]


def test_box_json_miss():
    out = json_of("box", "--ray", "(2,2,2)+t(1,0,0)", "--box", "(0,0,0) to (1,1,1)")
    assert (out["status"], out["entry"], out["exit"]) == ("miss", None, None)


def test_sphere_json_roots_and_first_hit():
    out = json_of(
        "sphere", "--ray", "(0, 0, -3) + t(1, 1, 2)", "--sphere", "x^2 + y^2 + z^2 = 16.5"
    )
    assert out["status"] == "two"
    assert [(r["t"], r["point"], r["ahead"]) for r in out["roots"]] == [
        ("-1/2", ["-1/2", "-1/2", "-4"], False),
        ("5/2", ["5/2", "5/2", "2"], True),
    ]
    assert out["first_hit"]["point"] == ["5/2", "5/2", "2"]


def test_sphere_json_tangent_and_miss():
    out = json_of("sphere", "--ray", "(-3, 2, 1) + t(1, 0, 0)", "--sphere", "x² + y² + z² = 5")
    assert (out["status"], len(out["roots"]), out["first_hit"]["t"]) == ("tangent", 1, "3")
    out = json_of("sphere", "--ray", "(0, 5, 0) + t(1, 0, 0)", "--sphere", "x^2 + y^2 + z^2 = 1")
    assert (out["status"], out["roots"], out["first_hit"]) == ("miss", [], None)


def test_reflect_json_mirror_and_sphere():
    out = json_of("reflect", "--direction", "(1/√6, 1/√6, 2/√6)", "--mirror", "y = 4")
    assert out["kind"] == "reflect"
    assert out["normal"] == ["0", "1", "0"]
    assert out["reflected"] == ["sqrt(6)/6", "-sqrt(6)/6", "sqrt(6)/3"]
    assert "hit" not in out
    out = json_of(
        "reflect", "--ray", "(5, 1, 1) + t(-1, -1, -1)", "--sphere", "x^2 + y^2 + z^2 = 16"
    )
    assert out["hit"]["point"] == ["4", "0", "0"]
    assert out["reflected"] == ["sqrt(3)/3", "-sqrt(3)/3", "-sqrt(3)/3"]


def test_normal_json():
    out = json_of("normal", "--sphere", "x^2 + y^2 + z^2 = 25", "--point", "(0, 3, 4)")
    out.pop("steps")
    assert out["kind"] == "normal"
    assert (out["normal"], out["unit_normal"]) == (["0", "3", "4"], ["0", "3/5", "4/5"])


def test_exercise_show_json_has_id_printed_and_errata():
    out = json_of("exercise", "show", "box-example-2")
    assert out["id"] == "box-example-2" and out["kind"] == "box"
    assert out["printed"].startswith("The ray first hits the front z-plane")
    assert [e["field"] for e in out["errata"]] == ["direction", "facing"]


def test_exercise_list_and_all():
    result = run("exercise", "list")
    assert result.exit_code == 0
    assert result.output.splitlines()[1].split()[0] == "plane-example"
    assert len(json_of("exercise", "all")) == 16


def test_exercise_show_prints_the_errata_box():
    result = run("exercise", "show", "reflect-sphere-example-2")
    assert result.exit_code == 0
    assert "Errata (6)" in result.output
    assert "R = (−27/(19√14), −65/(19√14), −10/(19√14))" in result.output


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["sphere", "--ray", "(1,0,0)+t(1,0,-2", "--sphere", "x^2+y^2+z^2=1"],
            "raysolve: error: --ray: unbalanced brackets: '(' is never closed at column 10; "
            "add the closing ')'",
        ),
        (
            ["sphere", "--ray", "(1,0,0)+t(0,0,0)", "--sphere", "x^2+y^2+z^2=1"],
            "raysolve: error: --ray: the ray's direction is the zero vector (0, 0, 0): "
            "it goes nowhere",
        ),
        (
            ["reflect", "--direction", "(1,0,0)", "--mirror", "y=0", "--normal", "(0,1,0)"],
            "raysolve: error: give the mirror as --mirror PLANE or as --normal VECTOR, not both",
        ),
        (
            ["normal", "--sphere", "x^2+y^2+z^2=25", "--point", "(1,1,1)"],
            "raysolve: error: the point (1, 1, 1) is not on the sphere: |P − C|² − r² = −22, "
            "so it lies inside it",
        ),
        (["exercise", "show", "nope"], "raysolve: error: no exercise 'nope'; the catalogue has: "),
    ],
)
def test_bad_input_gets_one_clear_line_and_exit_2(args, message):
    result = run(*args)
    assert result.exit_code == 2
    assert result.output.splitlines()[0].startswith(message)
    assert "Traceback" not in result.output


def test_caret_points_at_the_spot():
    lines = run(
        "sphere", "--ray", "(1,0,0)+t(1,0,-2", "--sphere", "x^2+y^2+z^2=1"
    ).output.splitlines()
    assert lines[1:] == ["  (1,0,0)+t(1,0,-2", "           ^"]


def test_version():
    result = run("--version")
    assert (result.exit_code, result.output) == (0, "raysolve 0.1.0\n")


def _commands(typer_app, prefix=()):
    import typer.main

    group = typer.main.get_command(typer_app)
    stack = [(prefix, group)]
    while stack:
        path, cmd = stack.pop()
        subs = getattr(cmd, "commands", None)
        if subs:
            stack += [((*path, name), sub) for name, sub in subs.items()]
        else:
            yield path


def test_every_command_has_help_with_an_example():
    for path in _commands(app):
        result = run(*path, "--help")
        assert result.exit_code == 0, path
        assert "Example" in result.output, f"{' '.join(path)} --help has no example"
