# ruff: noqa: E501  (exact sentences are easier to read unwrapped)
"""``raysolve check --batch`` with a ``working`` column: the first wrong line of each student's
working, and the step each exercise's class most often gets wrong; rows without one unchanged."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from typer.testing import CliRunner

from solver.classwork.batch import report_csv, report_object, run_batch
from solver.cli.app import app

CLASS = Path(__file__).parent / "data" / "working" / "batch" / "class.csv"


def _batch():
    return run_batch(CLASS.read_text(encoding="utf-8"))


def test_each_working_gives_its_first_wrong_line_and_step():
    report = report_object(_batch())
    assert [r["working"] for r in report["rows"]] == [
        {"first_wrong": None, "step": None, "why": ""},
        {
            "first_wrong": 1,
            "step": "substitute",
            "why": "With z = −2t, the term −z is 2t, not −2t.",
        },
        {
            "first_wrong": 5,
            "step": "side",
            "why": "n·v = 3 is positive, so the ray hits the plane from behind, not from the front.",
        },
        None,  # dan wrote no working
        {
            "first_wrong": 2,
            "step": "expand",
            "why": "(−3 + t)² was expanded as 9 + t²; it is 9 − 6t + t².",
        },
    ]


def test_each_exercise_says_which_step_the_class_gets_wrong_most():
    exercises = report_object(_batch())["working"]["exercises"]
    assert [
        (e["exercise"], e["workings"], e["with_a_wrong_line"], e["top_step"]) for e in exercises
    ] == [
        ("plane-example", 3, 2, "substitute"),
        ("sphere-example", 1, 1, "expand"),
    ]
    assert exercises[1]["top_step_name"] == "multiplying out the squares"


def test_the_csv_report_gains_three_columns():
    rows = list(csv.reader(io.StringIO(report_csv(_batch()))))
    assert rows[0][-3:] == ["first_wrong_line", "wrong_step", "working_why"]
    assert [r[-3:-1] for r in rows[1:]] == [
        ["", ""],
        ["1", "substitute"],
        ["5", "side"],
        ["", ""],
        ["2", "expand"],
    ]


def test_a_batch_without_a_working_column_is_unchanged():
    text = 'student,exercise,answer\nann,plane-example,"(5/3, 0, -4/3), behind"\n'
    batch = run_batch(text)
    assert "working" not in report_object(batch)
    assert list(csv.reader(io.StringIO(report_csv(batch))))[0][-1] == "error"


def test_the_terminal_shows_the_workings_tables():
    result = CliRunner().invoke(app, ["check", "--batch", str(CLASS), "--plain"])
    assert result.exit_code == 1
    assert "Workings: the first line that goes wrong" in result.output
    assert "The step the class most often gets wrong" in result.output
    assert "4 workings checked: 1 with every line following." in result.output


def test_the_json_of_a_batch_has_the_working_summary():
    result = CliRunner().invoke(app, ["check", "--batch", str(CLASS), "--json"])
    data = json.loads(result.output)
    assert data["working"]["exercises"][0]["steps"] == {"substitute": 1, "side": 1}


def test_a_blank_answer_cell_is_marked_on_the_answer_its_working_reaches():
    text = (
        "student,exercise,answer,working\n"
        'ann,sphere-example,,"2t^2 - 6t + 4 = 0\nt = 1 or t = 2\n(-2, 1, 0) and (-1, 2, 0)"\n'
        'bob,sphere-exercise-i,,"6t^2 - 12t - 7.5 = 0\nb^2 - 4ac = 144 - 180 = -36\nso the ray misses the sphere"\n'
        'cat,plane-example,,"3t = 2"\n'  # a working that reaches no answer: still missing
        'dan,plane-example,"(5/3, 0, -4/3), front","3t = 2\nt = 2/3"\n'  # the cell's answer wins
    )
    rows = report_object(run_batch(text))["rows"]
    assert [(r["status"], r["check"]["score"] if r["check"] else None) for r in rows] == [
        ("right", 1),
        ("wrong", 0),
        ("missing", None),
        ("partly", 0.5),
    ]
    assert rows[1]["check"]["diagnoses"] == ["miss-claimed"]


def test_a_row_is_named_by_the_line_its_record_starts_on():
    """A working over three lines in a quoted cell: its row is line 2, where the record starts
    (as a spreadsheet or an editor shows it), and the next row line 5."""
    text = (
        "student,exercise,answer,working\n"
        'ada,plane-example,,"3t = 2\nt = 2/3\nP = (5/3, 0, -4/3), behind"\n'
        'bob,plane-example,"(5/3, 0, -4/3), behind",\n'
    )
    assert [(r.line, r.student) for r in run_batch(text).rows] == [(2, "ada"), (5, "bob")]
