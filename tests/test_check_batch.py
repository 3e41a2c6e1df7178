"""A class at once: every row accounted for, bad rows reported in place, formulas escaped."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest
from rich.console import Console

from solver.check.settings import CourseError, course_from
from solver.classwork.batch import (
    BatchError,
    escape_cell,
    report_csv,
    report_json,
    run_batch,
    summary,
)
from solver.classwork.report import gradebook_csv
from solver.render.batch import BatchView

DATA = Path(__file__).parent / "data" / "check"


@pytest.fixture(scope="module")
def batch():
    return run_batch((DATA / "class.csv").read_text(encoding="utf-8"))


def test_every_row_is_accounted_for(batch):
    source = list(csv.DictReader(io.StringIO((DATA / "class.csv").read_text(encoding="utf-8"))))
    assert len(source) == len(batch.rows) == 218
    report = list(csv.DictReader(io.StringIO(report_csv(batch))))
    assert len(report) == 218
    for src, out, row in zip(source, report, batch.rows, strict=True):
        assert out["exercise"] == escape_cell(src["exercise"])
        assert out["student"] == escape_cell(src["student"])
        assert out["answer"] == escape_cell(src["answer"])
        assert out["note"] == src["note"]  # extra columns are kept
        assert out["status"] == row.status
    s = summary(batch)
    assert s["rows"] == 218
    assert s["right"] + s["partly"] + s["wrong"] + s["not_read"] + s["bad"] + s["missing"] == 218
    assert s["bad"] == 2 and s["not_read"] == 4 and s["missing"] == 1 and s["checked"] == 211


def test_bad_rows_in_their_rows(batch):
    by_answer = {(r.exercise, r.answer): r for r in batch.rows if r.cells["note"] == "bad"}
    unknown = by_answer[("no-such-exercise", "(1, 2, 3)")]
    assert unknown.status == "bad" and unknown.error.startswith("no exercise 'no-such-exercise'")
    assert by_answer[("", "(1, 2, 3)")].error == "the row has no exercise"
    assert by_answer[("plane-example", "")].status == "missing"  # a blank answer: 0, apart
    assert by_answer[("plane-example", "(5/3, 0")].error.startswith("unbalanced brackets")
    assert batch.exit_code == 2


def test_formulas_are_escaped(batch):
    text = report_csv(batch)
    cells = [c for row in csv.reader(io.StringIO(text)) for c in row]
    assert '\'=HYPERLINK("http://x")' in cells
    assert "'@SUM(A1:A2)" in cells and "'+1" in cells and "'-1/2" in cells
    assert "'=cmd|' /C calc'!A0" in cells
    assert not any(c.startswith(("=", "+", "-", "@")) for c in cells)
    assert escape_cell("(1, 2, 3)") == "(1, 2, 3)"


def test_json_report(batch):
    data = json.loads(report_json(batch))
    assert len(data["rows"]) == 218
    assert {"rows", "checked", "right", "mistakes", "students", "exercises"} <= set(data["summary"])
    first_right = next(r for r in data["rows"] if r["status"] == "right")
    assert first_right["check"]["correct"] is True and first_right["error"] is None


def test_columns_in_any_order_and_exit_codes():
    good = run_batch('Answer,Student,EXERCISE\n"(5/3, 0, -4/3), behind",ann,plane-example\n')
    assert [r.status for r in good.rows] == ["right"] and good.exit_code == 0
    wrong = run_batch('student,exercise,answer\nbo,plane-example,"(5/3, 0, -4/3), front"\n')
    assert wrong.rows[0].status == "partly" and wrong.exit_code == 1
    with pytest.raises(BatchError, match="no answer column"):
        run_batch("student,exercise\nann,plane-example\n")


def test_class_summary_counts_mistakes():
    text = "student,exercise,answer\n" + "\n".join(
        [
            'a,box-exercise,"enters (2, 1, 0), leaves (5, 4, 3)"',
            'b,box-exercise,"enters (2, 1, 0), leaves (5, 4, 3)"',
            'c,box-exercise,"(5, 4, 3), (2, 1, 0)"',
            'a,plane-example,"(5/3, 0, -4/3), front"',
        ]
    )
    s = summary(run_batch(text))
    assert s["mistakes"] == [
        {"code": "entry-exit-swapped", "count": 2, "share": 0.5},
        {"code": "wrong-side", "count": 1, "share": 0.25},
    ]
    assert s["students"][0] == {
        "name": "a",
        "answers": 2,
        "not_read": 0,
        "right": 0,
        "score": 0.5,
        "mean_score": 0.25,
        "missing": 0,
        "top_mistake": "entry-exit-swapped, wrong-side",  # a tie: both shown
        "top_mistakes": ["entry-exit-swapped", "wrong-side"],
    }


RIGHT = '"(5/3, 0, -4/3), behind"'


def test_a_blank_answer_is_missing_and_counts_0_in_every_mean():
    """The issue's case: one right of five, four left blank, is a mean of 0.2, not 1."""
    blanks = "".join(f"ann,{ex},\n" for ex in ("box-exercise", "sphere-example", "reflect-example"))
    text = f"student,exercise,answer\nann,plane-example,{RIGHT}\n{blanks}ann,normal-example-1,  \n"
    batch = run_batch(text)
    assert [r.status for r in batch.rows] == ["right"] + ["missing"] * 4
    s = summary(batch)
    assert (s["missing"], s["checked"], s["mean_score"]) == (4, 1, 0.2)
    ann = s["students"][0]
    assert (ann["answers"], ann["missing"], ann["score"], ann["mean_score"]) == (1, 4, 1.0, 0.2)
    book = list(csv.reader(io.StringIO(gradebook_csv(batch))))
    assert book[1] == ["ann", "1", "0", "0", "0", "0", "1", "1", "0", "4"]
    unknown = run_batch("student,exercise,answer\nann,no-such,\n")
    assert unknown.rows[0].status == "bad"  # a blank answer to no exercise is still bad


def test_repeated_attempts_count_once_by_one_rule_in_every_view():
    text = (
        "student,exercise,answer\n"
        f'bob,plane-example,"(5/3, 0, -4/3), front"\nbob,plane-example,{RIGHT}\n'
        'bob,plane-example,"(1, 2, 3), front"\nbob,sphere-example,"(-1, 2, 0)"\n'
    )
    for rule, score in (("best", 1.5), ("last", 0.5), ("first", 1.0), ("mean", 1.0)):
        course = course_from({"batch": {"attempts": rule}})
        batch = run_batch(text, course=course)
        s = summary(batch)
        bob = s["students"][0]
        assert (bob["score"], s["attempts"], s["repeated"]) == (score, rule, 1), rule
        book = list(csv.reader(io.StringIO(gradebook_csv(batch))))
        assert float(book[1][3]) == score  # the gradebook's total is the terminal's
    with pytest.raises(CourseError, match=r"\[batch\] attempts must be one of best, last"):
        course_from({"batch": {"attempts": "sum"}})


def test_the_view_says_which_attempt_counts():
    text = f"student,exercise,answer\nbob,plane-example,{RIGHT}\nbob,plane-example,{RIGHT}\n"
    out = io.StringIO()
    Console(file=out, width=100, no_color=True, _environ={}).print(BatchView(run_batch(text)))
    assert "1 answered more than once: the best answer counts" in out.getvalue()


def test_a_carriage_return_in_a_cell_with_a_working_column(tmp_path):
    """check --batch c.csv --report r.csv with a working column and a cell holding a lone
    carriage return: the report is written (the cell quoted) and reads back cell for cell."""
    from typer.testing import CliRunner

    from solver.cli.app import app

    path, report = tmp_path / "c.csv", tmp_path / "r.csv"
    text = (
        "student,exercise,answer,working\r\n"
        f'ann,plane-example,{RIGHT},"t = 2/3\rP = (5/3, 0, -4/3)"\r\n'
        'bob,box-exercise,"x\ry",\r\n'
    )
    path.write_bytes(text.encode())
    result = CliRunner().invoke(app, ["check", "--batch", str(path), "--report", str(report)])
    assert result.exit_code == 1, result.output
    assert "internal error" not in result.output
    with open(report, newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert [r["working"] for r in rows] == ["t = 2/3\rP = (5/3, 0, -4/3)", ""]
    assert rows[1]["answer"] == "x\ry" and rows[1]["status"] == "not read"
    assert rows[0]["status"] == "right" and "first_wrong_line" in rows[0]
