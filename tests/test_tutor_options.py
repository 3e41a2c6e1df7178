"""The options that make a problem (tutor, reflect, solver.api.problem_of): every option given
is used, or the command refuses in one line naming the options that do not go together (exit
2), never an internal error; the tutor's transcript is checked before the session; ``help`` and
``?`` list the tutor's commands."""

from __future__ import annotations

import itertools
import json

import pytest
from typer.testing import CliRunner

from solver import api
from solver.cli.app import app
from solver.errors import RaysolveError
from solver.registry import SHAPES

RAY = "(1,0,0)+t(1,0,-2)"
BALL = "x^2+y^2+z^2=25"
#: a value for every option that can make a problem
VALUES = {"ray": RAY, "direction": "(1,1,1)", "mirror": "z=4", "normal": "(0,1,0)"}
VALUES |= {"point": "(0,3,4)"} | {k: s.example for k, s in SHAPES.items()} | {"sphere": BALL}
NAMES = tuple(VALUES)
SHAPE_LIST = "--plane, --box, --sphere, --cylinder, --triangle, or --mirror"
DIRECTION = (
    "--direction goes with --mirror or --normal (light along a direction reflected off a mirror)"
)
POINT = "--point goes with --sphere (the normal to a sphere at a point of it)"
RAY_TAKES = f"--ray goes with one shape ({SHAPE_LIST})"


def run(*args: str, input: str = ""):
    return CliRunner().invoke(app, list(args), input=input)


def _option(name: str) -> str:
    return SHAPES[name].option if name in SHAPES else f"--{name}"


def _args(names) -> list[str]:
    return [a for n in names for a in (_option(n), VALUES[n])]


def refused(result, message: str) -> None:
    assert result.exit_code == 2, result.output
    assert result.output.splitlines() == [f"raysolve: error: {message}"]


# ----- 1 and 2: every combination of options ---------------------------------------------------

#: every set of options that makes a problem, with and without --reflect, and its kind
ACCEPTED = {
    **{(frozenset({"ray", k}), False): k for k in SHAPES},
    **{(frozenset({"ray", k}), True): f"reflect-{k}" for k in SHAPES},
    **{(frozenset({"ray", "mirror"}), r): "reflect-plane" for r in (False, True)},
    **{
        (frozenset({"direction", m}), r): "reflect"
        for m in ("mirror", "normal", "plane")
        for r in (False, True)
    },
    **{(frozenset({"point", "sphere"}), r): "normal" for r in (False, True)},
}


def _subsets():
    for n in range(len(NAMES) + 1):
        yield from itertools.combinations(NAMES, n)


def test_every_set_of_options_makes_one_problem_or_is_refused_in_one_line():
    made = {}
    for names in _subsets():
        for reflect in (False, True):
            try:
                made[frozenset(names), reflect] = api.kind_of(names, reflect)
            except RaysolveError as err:
                assert "\n" not in str(err) and str(err), names
    assert made == ACCEPTED


def test_every_set_of_options_the_tutor_refuses_is_one_line_and_exit_2():
    for names in _subsets():
        if not names or (frozenset(names), False) in ACCEPTED:
            continue
        result = run("tutor", *_args(names))
        assert result.exit_code == 2, (names, result.output)
        [line] = result.output.splitlines()
        assert line.startswith("raysolve: error: ") and "internal error" not in line, names


def test_every_set_of_options_reflect_refuses_is_one_line_and_exit_2():
    for names in _subsets():
        if "point" in names or (frozenset(names), True) in ACCEPTED:
            continue
        result = run("reflect", *_args(names))
        assert result.exit_code == 2, (names, result.output)
        [line] = result.stderr.splitlines()
        assert line.startswith("raysolve: error: ") and "internal error" not in line, names


@pytest.mark.parametrize(
    ("names", "message"),
    [
        (["point"], f"{POINT}: give --sphere too"),
        (["point", "ray", "plane"], f"{POINT}, not with --ray and --plane"),
        (["ray", "direction", "plane"], f"{DIRECTION}, not with --ray"),
        (["sphere", "point", "ray"], f"{POINT}, not with --ray"),
        (["direction", "mirror", "sphere"], f"{DIRECTION}, not with --sphere"),
        (["normal", "ray", "plane"], f"{RAY_TAKES}, not with --normal"),
        (
            ["mirror", "ray", "sphere"],
            "--ray goes with one shape: --sphere and --mirror were given",
        ),
        (["ray", "plane", "sphere"], "--ray goes with one shape: --plane and --sphere were given"),
        (["ray"], f"--ray goes with one shape: give {SHAPE_LIST}"),
        (["sphere"], "--sphere goes with --ray: give --ray too"),
        (["plane", "box"], "give --ray with one shape: --plane and --box were given"),
        (
            ["direction", "mirror", "normal"],
            "give the mirror as --mirror PLANE or as --normal VECTOR, not both",
        ),
        (["direction"], "give the mirror as --mirror PLANE or as --normal VECTOR"),
        (["direction", "mirror", "plane"], f"{DIRECTION}, not with --plane"),
        (
            ["direction", "cylinder"],
            "off a cylinder, give --ray too (a direction has no hit point)",
        ),
        (
            ["mirror"],
            "give --direction with --mirror or --normal "
            "(or --ray with --mirror or one of --box, --sphere, --cylinder, --triangle)",
        ),
    ],
)
def test_the_tutor_names_the_options_that_do_not_go_together(names, message):
    refused(run("tutor", *_args(names)), message)


def test_a_reflect_flag_without_a_ray_and_a_point_without_a_sphere_from_a_pipe():
    refused(
        run("tutor", "--sphere", BALL, "--point", "(0,3,4)", "--reflect"),
        "--reflect goes with --ray and one shape (--sphere, --plane …)",
    )
    refused(
        run("tutor", "--ray", RAY, "--plane", "z=4", "--sphere", BALL, "--reflect"),
        "--ray goes with one shape: --plane and --sphere were given",
    )


def test_the_crash_of_point_without_sphere_is_one_line_from_a_subprocess():
    import subprocess
    import sys

    done = subprocess.run(
        [sys.executable, "-m", "solver", "tutor", "--point", "(0,3,4)"],
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 2
    assert done.stdout == ""
    assert done.stderr == f"raysolve: error: {POINT}: give --sphere too\n"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["--direction", "(1,0,0)", "--mirror", "z=0", "--sphere", "x^2+y^2+z^2=1"],
            f"{DIRECTION}, not with --sphere",
        ),
        (
            ["--light", "(-1,0,0)", "--ray", RAY, "--sphere", BALL],
            "--light goes with --mirror or --normal (light along a direction reflected off a "
            "mirror), not with --ray and --sphere",
        ),
        (
            ["--ray", RAY, "--mirror", "z=0", "--plane", "z=4"],
            "--ray goes with one shape: --plane and --mirror were given",
        ),
        (
            ["--ray", RAY, "--normal", "(0,0,1)", "--plane", "z=4"],
            f"{RAY_TAKES}, not with --normal",
        ),
        (["--plane", "z=4"], "--plane goes with --ray: give --ray too"),
    ],
)
def test_reflect_names_the_options_that_do_not_go_together(args, message):
    result = run("reflect", *args)
    assert result.exit_code == 2
    assert result.stderr == f"raysolve: error: {message}\n"


def test_every_option_given_is_used_by_the_problem_made():
    kind, problem = api.problem_of("reflect", ray=RAY, mirror="z=-4")
    assert kind == "reflect-plane" and set(problem) == {"ray", "plane"}
    assert problem["plane"] == api.read("mirror", "z=-4")
    kind, problem = api.problem_of("reflect", direction="(1,1,1)", plane="z=4")
    assert kind == "reflect" and problem["mirror"] == api.read("plane", "z=4")
    kind, problem = api.problem_of("normal", sphere=BALL, point="(0,3,4)")
    assert kind == "normal" and set(problem) == {"sphere", "point"}


def test_the_library_refuses_a_problem_its_options_do_not_make():
    with pytest.raises(RaysolveError) as err:
        api.problem_of("sphere", ray=RAY, plane="z=4")
    assert str(err.value) == "these options make a plane problem, not a sphere problem"
    with pytest.raises(RaysolveError) as err:
        api.solve_text("normal", point="(0,3,4)")
    assert str(err.value) == f"{POINT}: give --sphere too"
    with pytest.raises(RaysolveError) as err:
        api.solve_text("plane", ray=RAY, plane="z=4", direction="(1,1,1)")
    assert str(err.value) == f"{DIRECTION}, not with --ray"


def test_the_problems_the_options_make_are_the_ones_asked_for():
    result = run("tutor", "--ray", RAY, "--mirror", "z=-4", "--plain", input="quit\n")
    assert result.exit_code == 1
    assert result.output.splitlines()[0] == (
        "Where does the ray P = (1, 0, 0) + t(1, 0, -2) hit the mirror z = -4, and how is it "
        "reflected?"
    )
    result = run("tutor", "--direction", "(1,1,1)", "--plane", "z=4", "--plain", input="quit\n")
    assert (
        result.output.splitlines()[0]
        == "Reflect light travelling along (1, 1, 1) off the mirror z = 4"
    )


# ----- 3: the transcript, checked before the session ------------------------------------------


def test_a_transcript_that_is_a_folder_is_refused_before_the_question(tmp_path):
    refused(
        run("tutor", "plane-example", "--transcript", f"{tmp_path}/", input="quit\n"),
        f"{tmp_path} is a folder, not a file: give a file name such as {tmp_path / 'out.jsonl'}",
    )


def test_a_transcript_file_that_exists_needs_force(tmp_path):
    path = tmp_path / "ada.jsonl"
    path.write_text("Ada's own file\n", encoding="utf-8")
    refused(
        run("tutor", "plane-example", "--transcript", str(path), input="quit\n"),
        f"{path} already exists; pass --force to overwrite it",
    )
    assert path.read_text(encoding="utf-8") == "Ada's own file\n"
    result = run("tutor", "plane-example", "--transcript", str(path), "--force", input="hint\n")
    assert result.exit_code == 1
    events = [json.loads(line) for line in path.read_text("utf-8").splitlines()]
    assert [e["event"] for e in events] == ["hint", "summary"]


def test_a_transcript_in_a_missing_or_read_only_folder_or_on_a_device_is_refused(
    tmp_path, monkeypatch
):
    missing = tmp_path / "no" / "s.jsonl"
    refused(
        run("tutor", "plane-example", "--transcript", str(missing)),
        f"cannot write {missing}: the folder {missing.parent} does not exist",
    )
    refused(
        run("tutor", "plane-example", "--transcript", "/dev/null", "--force"),
        "/dev/null is a device, not a regular file: raysolve replaces only regular files, even "
        "with --force",
    )
    import solver.fileout as fileout

    monkeypatch.setattr(fileout.os, "access", lambda path, mode: False)
    refused(
        run("tutor", "plane-example", "--transcript", str(tmp_path / "s.jsonl")),
        f"cannot write {tmp_path / 's.jsonl'}: the folder {tmp_path} cannot be written to",
    )


# ----- 4: help and ? ---------------------------------------------------------------------------

HELP = [
    "Commands, each on a line of its own (any other line is a line of your working):",
    "  hint    the next hint for the next step: what to do, then how, then the line itself (or"
    " say so: I don't know, I'm stuck)",
    "  why     why your last line got its verdict",
    "  show    your working so far, each line with its verdict",
    "  answer  end the session, with the solution beside your working",
    "  quit    end the session",
    "  help    this list (? too)",
]


@pytest.mark.parametrize("typed", ["help", "?", " Help ", "HELP"])
def test_help_lists_the_commands_and_is_not_a_line_of_working(typed, tmp_path):
    path = tmp_path / "s.jsonl"
    result = run(
        "tutor", "plane-example", "--plain", "--transcript", str(path), input=f"{typed}\nquit\n"
    )
    assert result.exit_code == 1
    out = result.output.splitlines()
    assert out[2:9] == HELP
    assert "Lines that follow: 0 of 0." in out
    assert not any("note" in line for line in out[2:9])
    events = [json.loads(line) for line in path.read_text("utf-8").splitlines()]
    assert [e["event"] for e in events] == ["summary"]


def test_help_names_every_command_the_tutor_takes():
    from solver.cli.tutor import COMMANDS

    listed = [line.split()[0] for line in HELP[1:]]
    assert listed == list(COMMANDS)


@pytest.mark.parametrize(
    "typed", ["I don't know", "idk", "No idea.", "I'm stuck", "stuck?", "What next?"]
)
def test_asking_for_help_in_words_is_a_hint(typed):
    """Such a line was a line of working ("A note: words only."), which no student means."""
    asked = run("tutor", "plane-example", "--plain", input=f"{typed}\n")
    hinted = run("tutor", "plane-example", "--plain", input="hint\n")
    assert (asked.exit_code, asked.output) == (hinted.exit_code, hinted.output)
    assert "Hints: 1 pointing, 0 teaching, 0 bottom-out." in asked.output
