"""A class at once: every row accounted for, bad rows reported in place, formulas escaped."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest

from solver.check.batch import BatchError, escape_cell, report_csv, report_json, run_batch, summary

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
    assert s["right"] + s["partly"] + s["wrong"] + s["not_read"] + s["bad"] == 218
    assert s["bad"] == 2 and s["not_read"] == 5 and s["checked"] == 211


def test_bad_rows_in_their_rows(batch):
    by_answer = {(r.exercise, r.answer): r for r in batch.rows if r.cells["note"] == "bad"}
    unknown = by_answer[("no-such-exercise", "(1, 2, 3)")]
    assert unknown.status == "bad" and unknown.error.startswith("no exercise 'no-such-exercise'")
    assert by_answer[("", "(1, 2, 3)")].error == "the row has no exercise"
    assert by_answer[("plane-example", "")].status == "not read"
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
            'a,box-exercise,"(2, 1, 0), (5, 4, 3)"',
            'b,box-exercise,"(2, 1, 0), (5, 4, 3)"',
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
        "top_mistake": "entry-exit-swapped",
    }
