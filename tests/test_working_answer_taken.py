# ruff: noqa: E501  (exact messages are easier to read unwrapped)
"""The final answer a working reaches is the student's own (solver/check/working/final.py): a
point written P(t) = (…), as the notes write it, or by its coordinates on lines of their own,
is their point for every kind; a box's points given without 'enters' or 'leaves' are its entry
and exit; and a byte-order mark at the start of a working (Notepad's) is no character of line 1."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver.check.working import check_exercise_working
from solver.cli.app import app

BOM = "\ufeff"
PLANE_SLIP = "(1 + t) + 2(0) - (-2t) - 3 = 0\n3t = 2\nt = 2/3\nP(2/3) = (5/3, 0, 4/3)\nn.v = 3 > 0 so behind\n"
BOX = "P(t) = (8 - t, 7 - t, 6 - t)\n8 - t = 5\nt = 3\nP(3) = (5, 4, 3)\n6 - t = 0\nt = 6\nP(6) = (2, 1, 0)\n"
REFLECT = ["reflect", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0"]
WRITE_THE_POINT = "Write the point itself too."


def run(*args: str, input: str | bytes | None = None):
    return CliRunner().invoke(app, list(args), input=input, env={"NO_COLOR": "1"})


def answer_of(exercise: str, working: str) -> tuple[str | None, object, int]:
    """The answer text a working reaches, its score (None when none is marked), the exit code."""
    check = check_exercise_working(exercise, working)
    score = check.answer.score if check.answer is not None else None
    return check.answer_text, score, check.exit_code


# ----- 1. a point written P(t) = (…) or a coordinate a line is the student's point ------------


@pytest.mark.parametrize(
    ("exercise", "working", "answer", "score"),
    [
        # the tester's cases: the wrong point is marked, not only t
        ("plane-example", PLANE_SLIP, "(5/3, 0, 4/3), behind", "1/2"),
        (
            "plane-exercise-1",
            "5 - 2t = 0\nt = 5/2\nP(5/2) = (7.5, 12.5, 1)\nfront\n",
            "(7.5, 12.5, 1), front",
            "1/2",
        ),
        (
            "plane-exercise-2",
            "2t + t = 0\nt = 0\nP(0) = (0, 0, 0)\nn.v = (1, 1, 0).(2, 1, 4) = 3 > 0 so it hits from behind\n",
            "(0, 0, 0), behind",
            "1",
        ),
        # z = 0 is the plane z = 0 too, and the point's z on a line of its own
        (
            "plane-exercise-1",
            "5 - 2t = 0\nt = 5/2\nx = 7.5\ny = 12.5\nz = 0\nfront\n",
            "(7.5, 12.5, 0), front",
            "1",
        ),
        (
            "plane-exercise-1",
            "5 - 2t = 0\nt = 5/2\nx = 7.5\ny = 12\nz = 0\nfront\n",
            "(7.5, 12, 0), front",
            "1/2",
        ),
        (
            "plane-exercise-1",
            "5 - 2t = 0\nt = 5/2\nx = 7.5, y = 12.5, z = 1\nfront\n",
            "(7.5, 12.5, 1), front",
            "1/2",
        ),
        # the point written last is the answer: P(t), then 'hits at' with the sign put right
        (
            "plane-example",
            "3t = 2\nt = 2/3\nP(2/3) = (5/3, 0, 4/3)\nso it hits the plane at (5/3, 0, -4/3)\nbehind\n",
            "(5/3, 0, -4/3), behind",
            "1",
        ),
        (
            "plane-example",
            "3t = 2\nt = 2/3\nP = (5/3, 0, -4/3)\nP(2/3) = (5/3, 0, 4/3)\nbehind\n",
            "(5/3, 0, 4/3), behind",
            "1/2",
        ),
        # the notes' layout: x = 1 + 2/3 = 5/3 …
        (
            "plane-example",
            "3t = 2\nt = 2/3\nx = 1 + 2/3 = 5/3\ny = 0\nz = -2(2/3) = -4/3\nbehind\n",
            "(5/3, 0, -4/3), behind",
            "1",
        ),
        # a sphere's points a coordinate a line, at each t or after both
        (
            "sphere-example",
            "t^2 - 3t + 2 = 0\nt = 1\nx = -2\ny = 1\nz = 0\nt = 2\nx = -1\ny = 2\nz = 0\n",
            "(-2, 1, 0), (-1, 2, 0)",
            "1",
        ),
        (
            "sphere-example",
            "t^2 - 3t + 2 = 0\nt = 1 or t = 2\nx = -2, y = 1, z = 0\nx = -1, y = 2, z = 1\n",
            "(-2, 1, 0), (-1, 2, 1)",
            "1/2",
        ),
        (
            "sphere-example",
            "t^2 - 3t + 2 = 0\nt = 1 or t = 2\nP(1) = (-2, 1, 0)\nP(2) = (-1, 2, 3)\n",
            "(-2, 1, 0), (-1, 2, 3)",
            "1/2",
        ),
    ],
)
def test_the_point_the_student_wrote_is_marked(exercise, working, answer, score):
    text, marked, _ = answer_of(exercise, working)
    assert text == answer
    assert str(marked) == score


def test_a_wrong_p_of_t_point_is_partly_right_and_its_z_named():
    result = run("check", "plane-example", "--working", "-", "--plain", input=PLANE_SLIP)
    assert result.exit_code == 1
    out = " ".join(result.output.split())
    assert (
        "Partly right (1/2 of the marks). The answer is (5/3, 0, -4/3), t = 2/3, it hits from behind."
        in out
    )
    assert "point (5/3, 0, 4/3) (5/3, 0, -4/3) x" in out
    assert (
        "In (5/3, 0, 4/3) the z-coordinate has the wrong sign: the answer is (5/3, 0, -4/3)." in out
    )
    assert WRITE_THE_POINT not in out


def test_a_right_p_of_t_point_is_not_told_to_write_the_point():
    working = "2t + t = 0\nt = 0\nP(0) = (0, 0, 0)\nn.v = (1, 1, 0).(2, 1, 4) = 3 > 0 so it hits from behind\n"
    result = run("check", "plane-exercise-2", "--working", "-", "--plain", input=working)
    assert result.exit_code == 0
    out = " ".join(result.output.split())
    assert (
        "Every line follows, and the answer is right. Right: (0, 0, 0), t = 0, it hits from behind."
        in out
    )
    assert WRITE_THE_POINT not in out


def test_coordinates_a_line_end_the_working_with_the_point():
    working = "5 - 2t = 0\nt = 5/2\nx = 7.5\ny = 12.5\nz = 0\nfront\n"
    result = run("check", "plane-exercise-1", "--working", "-", "--json", input=working)
    assert result.exit_code == 0
    data = json.loads(result.output)["answer"]
    assert data["answer"] == "(7.5, 12.5, 0), front"
    assert data["score_exact"] == "1"


def test_a_mirrors_hit_is_the_point_the_working_gives():
    """A plain P = (…) (or its coordinates) is the first hit of a ray off a mirror, not only a
    P(t) at the student's t: a wrong one is no longer full marks for R alone."""
    for point in ("P = (5/3, 0, 4/3)", "x = 5/3\ny = 0\nz = 4/3"):
        working = f"3t = 2\nt = 2/3\n{point}\nR = (0, -2/sqrt(5), -1/sqrt(5))\n"
        result = run(*REFLECT, "--working", "-", "--json", input=working)
        assert result.exit_code == 1
        data = json.loads(result.output)["answer"]
        assert data["answer"] == "first (5/3, 0, 4/3), R = (0, -2/sqrt(5), -1/sqrt(5))"
        assert data["score_exact"] == "1/2"
        assert [(p["name"], p["correct"]) for p in data["parts"]] == [
            ("hit", False),
            ("reflected", True),
        ]


def test_a_box_s_faces_listed_before_any_t_are_no_point():
    text, marked, code = answer_of("box-exercise", "x = 0\nx = 5\ny = 0\ny = 10\nz = 0\nz = 3\n")
    assert (text, marked, code) == (None, None, 1)


# ----- 2. a box's points without 'enters' and 'leaves' are its entry and exit ---------------


@pytest.mark.parametrize(
    ("working", "answer", "score"),
    [
        (BOX, "enters (5, 4, 3), leaves (2, 1, 0)", "1"),
        # the exit worked out first: the entry is at the smaller t
        (
            "P(t) = (8 - t, 7 - t, 6 - t)\n6 - t = 0\nt = 6\nP(6) = (2, 1, 0)\n8 - t = 5\nt = 3\nP(3) = (5, 4, 3)\n",
            "enters (5, 4, 3), leaves (2, 1, 0)",
            "1",
        ),
        (
            "8 - t = 5\nt = 3\nP = (5, 4, 3)\n6 - t = 0\nt = 6\nP = (2, 1, 1)\n",
            "enters (5, 4, 3), leaves (2, 1, 1)",
            "1/2",
        ),
        # coordinates a line, x = 5 a face too
        (
            "8 - t = 5\nt = 3\nx = 5\ny = 4\nz = 3\n6 - t = 0\nt = 6\nz = 0\nx = 2\ny = 1\n",
            "enters (5, 4, 3), leaves (2, 1, 0)",
            "1",
        ),
        # the entry said, the exit a point after it
        (
            "8 - t = 5\nt = 3\nit enters at (5, 4, 3)\n6 - t = 0\nt = 6\nP(6) = (2, 1, 0)\n",
            "enters (5, 4, 3), leaves (2, 1, 0)",
            "1",
        ),
        # one point only: the entry, and the exit missing
        ("8 - t = 5\nt = 3\nP(3) = (5, 4, 3)\n", "P(3) = (5, 4, 3)", "1/2"),
    ],
)
def test_a_box_s_last_points_are_its_entry_and_exit(working, answer, score):
    text, marked, _ = answer_of("box-exercise", working)
    assert text == answer
    assert str(marked) == score


def test_the_tester_s_box_working_reaches_its_answer():
    result = run("check", "box-exercise", "--working", "-", "--plain", input=BOX)
    assert result.exit_code == 0
    out = " ".join(result.output.split())
    assert (
        "Every line follows, and the answer is right. Right: enters at (5, 4, 3), leaves at (2, 1, 0)."
        in out
    )
    assert "does not reach a final answer" not in out


def test_a_touch_given_as_one_point_is_right():
    working = "P(t) = (9 - t, t/2, -t/2)\n9 - t = 5\nt = 4\nP(4) = (5, 2, -2)\n"
    assert answer_of("box-example-1", working) == ("P(4) = (5, 2, -2)", 1, 0)


# ----- 3. a byte-order mark at the start of the working ---------------------------------------

SHORT = "(1 + t) + 2(0) - (-2t) - 3 = 0\n3t = 2\nt = 2/3\n"


def _first_line(output: str) -> str:
    return output.splitlines()[0].rstrip()


def test_a_bom_on_standard_input_is_not_part_of_line_1():
    result = run(
        "check", "plane-example", "--working", "-", "--plain", input=(BOM + SHORT).encode()
    )
    assert result.exit_code == 1  # the side is missing: partly right
    assert _first_line(result.output) == "1 ok (1 + t) + 2(0) - (-2t) - 3 = 0"
    assert "U+FEFF" not in result.output


def test_a_bom_in_a_file_is_not_part_of_line_1(tmp_path: Path):
    path = tmp_path / "notepad.txt"
    path.write_bytes((BOM + SHORT + "n.v = 3 > 0 so behind\n").encode("utf-8"))
    result = run("check", "plane-example", "--working", str(path), "--plain")
    assert result.exit_code == 0
    assert _first_line(result.output) == "1 ok (1 + t) + 2(0) - (-2t) - 3 = 0"


@pytest.mark.parametrize("stdin", [True, False])
def test_a_bom_before_a_tutor_transcript_still_reads_it_as_a_transcript(tmp_path: Path, stdin):
    rows = [{"event": "line", "text": line} for line in SHORT.splitlines()]
    data = (BOM + "\n".join(json.dumps(r) for r in rows) + "\n").encode("utf-8")
    path = tmp_path / "session.jsonl"
    path.write_bytes(data)
    source = "-" if stdin else str(path)
    result = run("check", "plane-example", "--working", source, "--json", input=data)
    assert result.exit_code == 1
    lines = json.loads(result.output)["lines"]
    assert [(x["text"], x["verdict"]) for x in lines] == [
        ("(1 + t) + 2(0) - (-2t) - 3 = 0", "follows"),
        ("3t = 2", "follows"),
        ("t = 2/3", "follows"),
    ]


def test_only_a_leading_bom_is_taken_away():
    """A BOM anywhere else is still an invisible character the line says it has."""
    result = run(
        "check", "plane-example", "--working", "-", "--plain", input=SHORT + "\ufeffbehind\n"
    )
    assert "U+FEFF" in result.output
