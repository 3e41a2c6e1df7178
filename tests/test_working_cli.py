# ruff: noqa: E501  (exact messages are easier to read unwrapped)
"""``--working FILE``: ``raysolve check ID --working`` and every solving command for a typed-in
problem; the terminal view, --plain, --json, standard input, and exit codes 0, 1 and 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver.cli.app import app

NOTES = Path(__file__).parent / "data" / "working"
SLIP = "(1 + t) + 2(0) - (2t) - 3 = 0\n-t - 2 = 0\nt = -2\nso P = (-1, 0, 4), behind\n"
PLANE = ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0"]


def run(*args: str, input: str | None = None):
    return CliRunner().invoke(app, list(args), input=input)


def _lines(output: str) -> list[str]:
    return [line.rstrip() for line in output.splitlines()]


@pytest.fixture
def slip(tmp_path: Path) -> Path:
    path = tmp_path / "working.txt"
    path.write_text(SLIP, encoding="utf-8")
    return path


def test_the_notes_working_exits_0():
    result = run("check", "plane-example", "--working", str(NOTES / "plane-example.txt"))
    assert result.exit_code == 0
    lines = _lines(result.output)
    assert lines[0] == " 1 ✓ x = 1 + t, y = 0, z = -2t"
    assert lines[5] == " 6 · Hence the point of intersection is"
    assert "Every line follows, and the answer is right." in lines
    assert lines[-1] == "Right: (5/3, 0, −4/3), t = 2/3, it hits from behind."


def test_a_slip_exits_1_and_plain_shows_each_line_and_why(slip):
    result = run("check", "plane-example", "--working", str(slip), "--plain")
    assert result.exit_code == 1
    assert _lines(result.output)[:8] == [
        "1 x  (1 + t) + 2(0) - (2t) - 3 = 0",
        "     With z = -2*t, the term -z is 2*t, not -2*t.",
        "2 ok -t - 2 = 0",
        "3 ok t = -2",
        "4 ok so P = (-1, 0, 4), behind",
        "     Follows from your line 3 (judged on your own values from there).",
        "",
        "Line 1 is the first that goes wrong.",
    ]
    assert result.output.isascii()


def test_json_has_lines_first_wrong_and_the_answer_as_check_json(slip):
    result = run("check", "plane-example", "--working", str(slip), "--json")
    assert result.exit_code == 1
    data = json.loads(result.output)
    assert data["first_wrong"] == 1
    assert [(x["line"], x["verdict"], x["step"]) for x in data["lines"]] == [
        (1, "wrong", "substitute"),
        (2, "follows", "collect"),
        (3, "follows", "solve"),
        (4, "follows", "point"),
    ]
    assert data["lines"][0]["why"] == "With z = −2t, the term −z is 2t, not −2t."
    direct = json.loads(run("check", "plane-example", "so P = (-1, 0, 4), behind", "--json").output)
    assert data["answer"] == direct


def test_an_answer_given_is_marked_instead_of_the_workings_own(slip):
    result = run("check", "plane-example", "(5/3, 0, -4/3), behind", "--working", str(slip))
    assert result.exit_code == 1  # the working still has a wrong line
    assert _lines(result.output)[-1] == "Right: (5/3, 0, −4/3), t = 2/3, it hits from behind."


def test_standard_input_with_a_dash():
    text = (NOTES / "sphere-example.txt").read_text(encoding="utf-8")
    result = run("check", "sphere-example", "--working", "-", "--json", input=text)
    assert result.exit_code == 0
    data = json.loads(result.output)
    assert data["first_wrong"] is None
    assert data["answer"]["correct"] is True


def test_a_typed_in_problem_takes_a_working_too(slip):
    right = run(*PLANE, "--working", "-", input="3t - 2 = 0\nt = 2/3\nP = (5/3, 0, -4/3), behind\n")
    assert right.exit_code == 0
    assert "Every line follows, and the answer is right." in _lines(right.output)
    wrong = run(*PLANE, "--working", str(slip), "--json")
    assert wrong.exit_code == 1
    assert json.loads(wrong.output)["first_wrong"] == 1
    marked = run(*PLANE, "--working", str(slip), "--check", "(5/3, 0, -4/3), behind", "--json")
    assert json.loads(marked.output)["answer"]["correct"] is True


def test_every_solving_command_has_the_option():
    for command in ("plane", "box", "sphere", "reflect", "normal"):
        assert "--working" in run(command, "--help").output


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["--working", "/nonexistent/w.txt"],
            "cannot read the working /nonexistent/w.txt: there is no such file",
        ),
        (["--working", "-"], "the working is empty: write one step a line"),
    ],
)
def test_input_that_cannot_be_checked_exits_2_with_one_line(args, message):
    result = run("check", "plane-example", *args, input="\n\n")
    assert result.exit_code == 2
    assert result.output == f"raysolve: error: {message}\n"


def test_json_errors_are_one_object(tmp_path):
    result = run("check", "no-such-exercise", "--working", "-", "--json", input="t = 1\n")
    assert result.exit_code == 2
    text = "\n".join(x for x in result.output.splitlines() if not x.startswith("raysolve: error"))
    data = json.loads(text)
    assert data["exercise"] == "no-such-exercise"
    assert data["error"].startswith("no exercise 'no-such-exercise'")


def test_a_file_that_is_not_text_exits_2(tmp_path):
    path = tmp_path / "w.bin"
    path.write_bytes(b"\xff\xfe\x00t = 1")
    result = run("check", "plane-example", "--working", str(path))
    assert result.exit_code == 2
    assert result.output == f"raysolve: error: the working {path} is not a UTF-8 text file\n"


def test_working_refuses_format_and_plot(slip):
    result = run(*PLANE, "--working", str(slip), "--format", "md")
    assert result.exit_code == 2
    assert "--working prints a checked working; leave out --format and --plot" in result.output


def test_working_is_for_one_exercise_not_a_batch(slip):
    result = run("check", "--batch", str(slip), "--working", str(slip))
    assert result.exit_code == 2
    assert "--working FILE goes with an exercise's ID (a batch has a column)" in result.output
