"""Batch input and output: encodings, a header naming a column twice, a cell too long, time
budgets per row and per batch, answers not read counted apart, ids in any case, the gradebook,
and a view whose ids are never cut."""

from __future__ import annotations

import csv
import io
import json

import pytest
from rich.console import Console
from typer.testing import CliRunner

from solver.classwork import batch as batch_module
from solver.classwork.batch import BatchError, gradebook_csv, report_csv, run_batch, summary
from solver.classwork.batchio import MAX_CELL, decode
from solver.cli.app import app
from solver.limits import TimeLimitError
from solver.render.batch import BatchView

ROWS = 'student,exercise,answer\nbéa,plane-example,"(5/3, 0, -4/3), behind"\n'


def run(*args: str):
    return CliRunner().invoke(app, list(args))


# ----- encodings ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("data", "name"),
    [
        (ROWS.encode("utf-8"), "UTF-8"),
        (b"\xef\xbb\xbf" + ROWS.encode("utf-8"), "UTF-8"),
        (ROWS.encode("utf-16"), "UTF-16"),
        (ROWS.encode("cp1252"), "Windows-1252 (cp1252)"),
        (ROWS.encode("latin-1") + b"\x81\n", "Latin-1 (ISO-8859-1)"),  # 0x81: not cp1252
    ],
)
def test_each_encoding_is_read_and_named(data, name):
    text, used = decode(data)
    assert used == name and "béa" in text
    batch = run_batch(data)
    assert batch.encoding == name
    assert batch.rows[0].student == "béa" and batch.rows[0].status == "right"


def test_the_command_says_which_encoding_it_used(tmp_path):
    path = tmp_path / "answers.csv"
    path.write_bytes(ROWS.encode("cp1252"))
    result = run("check", "--batch", str(path), "--report", str(tmp_path / "r.csv"))
    assert result.exit_code == 0
    assert f"note: {path} is not UTF-8, so it was read as Windows-1252 (cp1252)" in result.stderr
    report = list(csv.DictReader(io.StringIO((tmp_path / "r.csv").read_text("utf-8"))))
    assert report[0]["student"] == "béa"
    result = run("check", "--batch", str(path), "--json")
    assert json.loads(result.stdout)["summary"]["encoding"] == "Windows-1252 (cp1252)"


# ----- the header and the cells ------------------------------------------------------------------


def test_a_column_named_twice_is_refused_naming_it():
    with pytest.raises(BatchError) as err:
        run_batch("student,exercise,answer,Answer\nann,plane-example,(1, 2, 3),(4, 5, 6)\n")
    assert str(err.value) == (
        "the header names a column more than once: 'answer' (columns 3 and 4); give each column "
        "its own name"
    )
    with pytest.raises(BatchError, match="'note' \\(columns 4 and 6\\)"):
        run_batch("student,exercise,answer,note,x,note\n")


def test_a_cell_too_long_is_its_rows_problem_not_the_batchs():
    long = "(" + "1" * (MAX_CELL + 10) + ")"
    text = (
        f'student,exercise,answer\nann,plane-example,"{long}"\n'
        'bob,plane-example,"(5/3, 0, -4/3), behind"\n'
    )
    batch = run_batch(text)
    assert [r.status for r in batch.rows] == ["bad", "right"]
    assert batch.rows[0].error == (
        f"a cell of this row has {MAX_CELL + 12:,} characters, more than the {MAX_CELL:,} a cell "
        "may have, so the row is not checked"
    )
    long_answer = run_batch(f"student,exercise,answer\nann,plane-example,{'1' * 2000}\n")
    assert long_answer.rows[0].status == "not read"
    assert "reads at most 1000" in long_answer.rows[0].error


def test_ids_in_any_case():
    batch = run_batch(
        'student,exercise,answer\nann,PLANE-EXAMPLE,"(5/3, 0, -4/3), behind"\n'
        'bob,Plane-Example,"(5/3, 0, -4/3), front"\n'
    )
    assert [r.status for r in batch.rows] == ["right", "partly"]
    assert [g["name"] for g in summary(batch)["exercises"]] == ["plane-example"]


# ----- not read, counted apart -------------------------------------------------------------------


def test_an_answer_not_read_is_not_marked_and_is_counted_apart():
    text = (
        "student,exercise,answer\n"
        'ann,plane-example,"(5/3, 0, -4/3), behind"\n'
        "ann,box-exercise,enters at\n"
        'bob,plane-example,"(5/3, 0, -4/3), front"\n'
    )
    batch = run_batch(text)
    assert [r.status for r in batch.rows] == ["right", "not read", "partly"]
    assert batch.rows[1].error.endswith(
        "write where the ray enters and where it leaves, as in enters (5, 4, 3) leaves (2, 1, 0) "
        "(or the two points in any order, or t = 3, t = 6); a touch is one point, a miss is no "
        "intersection"
    )
    s = summary(batch)
    assert (s["checked"], s["not_read"], s["mean_score"]) == (2, 1, 0.75)  # 1 and 0.5
    ann = next(g for g in s["students"] if g["name"] == "ann")
    assert (ann["answers"], ann["not_read"], ann["score"], ann["mean_score"]) == (1, 1, 1.0, 1.0)
    assert batch.exit_code == 1
    report = list(csv.DictReader(io.StringIO(report_csv(batch))))
    assert [r["status"] for r in report] == ["right", "not read", "partly"]
    assert report[1]["score"] == ""


# ----- budgets -----------------------------------------------------------------------------------


def test_a_row_over_its_budget_is_reported_and_the_rest_goes_on(monkeypatch):
    real = batch_module.check_exercise

    def slow(exercise, answer, tolerance=None, **kw):
        if answer == "slow":
            raise TimeLimitError(0.5, "answer")
        return real(exercise, answer, tolerance, **kw)

    monkeypatch.setattr(batch_module, "check_exercise", slow)
    text = (
        'student,exercise,answer\na,plane-example,slow\nb,plane-example,"(5/3, 0, -4/3), behind"\n'
    )
    batch = run_batch(text + "c,plane-example,slow\n")
    assert [r.status for r in batch.rows] == ["over budget", "right", "over budget"]
    assert batch.rows[0].error == (
        "this answer needed more than 0.5 s of CPU time, so raysolve stopped it; use smaller "
        "numbers or simpler expressions (or raise --row-budget SECONDS)"
    )
    s = summary(batch)
    assert (s["over_budget"], s["checked"], s["mean_score"]) == (2, 1, 1.0)


def test_the_batch_budget_stops_the_rows_left(monkeypatch):
    spent = {"rows": 0}
    real = batch_module._check

    def counted(*args, **kw):
        spent["rows"] += 1
        return real(*args, **kw)

    monkeypatch.setattr(batch_module, "_check", counted)  # each row marked costs 5 s of CPU
    monkeypatch.setattr(batch_module, "cpu_seconds", lambda: 5.0 * spent["rows"])
    text = (
        "student,exercise,answer\n"
        'a,plane-example,"(5/3, 0, -4/3), behind"\n'
        'b,sphere-example,"(-1, 2, 0)"\n'
        'c,plane-example,"(5/3, 0, -4/3), behind"\n'  # already marked: its mark is known
    )
    batch = run_batch(text, batch_seconds=2)
    assert [r.status for r in batch.rows] == ["right", "over budget", "right"]
    assert batch.rows[1].error == (
        "the batch's time budget (2 s) ran out before this row; raise it with --budget SECONDS"
    )


def test_budget_options(tmp_path):
    path = tmp_path / "a.csv"
    path.write_text(ROWS, encoding="utf-8")
    assert run("check", "--batch", str(path), "--budget", "100", "--row-budget", "5").exit_code == 0
    bad = run("check", "--batch", str(path), "--budget", "-1")
    assert bad.exit_code == 2 and "--budget must be a number of seconds" in bad.output
    alone = run("check", "plane-example", "(1, 2, 3)", "--budget", "5")
    assert alone.exit_code == 2 and "--budget goes with --batch FILE" in alone.output


# ----- the gradebook -----------------------------------------------------------------------------

CLASS = (
    "student,exercise,answer\n"
    'ann,plane-example,"(5/3, 0, -4/3), front"\n'
    'ann,plane-example,"(5/3, 0, -4/3), behind"\n'  # a second try: the best counts
    'ann,sphere-example,"(-1, 2, 0)"\n'
    "bob,sphere-example,(1\n"
    'bob,box-exercise,"t = 3, t = 6"\n'
    'cy,no-such,"(1, 2, 3)"\n'
    'cy,reflect-exercise,"n = (2, 0, -1), R = (1/10, -1/√2, 7/10)"\n'
)


def test_gradebook_one_row_per_student_one_column_per_exercise(tmp_path):
    book = list(csv.reader(io.StringIO(gradebook_csv(run_batch(CLASS)))))
    assert book == [
        [
            "student",
            "plane-example",
            "sphere-example",
            "box-exercise",
            "reflect-exercise",
            "total",
            "answered",
            "not read",
            "missing",
        ],
        ["ann", "1", "0.5", "", "", "1.5", "2", "0", "0"],
        ["bob", "", "", "1", "", "1", "1", "1", "0"],
        ["cy", "", "", "", "0.5", "0.5", "1", "0", "0"],
    ]
    path, out = tmp_path / "a.csv", tmp_path / "grades.csv"
    path.write_text(CLASS, encoding="utf-8")
    result = run("check", "--batch", str(path), "--gradebook", str(out))
    assert result.exit_code == 2  # a bad row
    assert f"Gradebook written to {out}" in result.output
    assert out.read_text("utf-8") == gradebook_csv(run_batch(CLASS))
    again = run("check", "--batch", str(path), "--gradebook", str(out))
    assert again.exit_code == 2 and "already exists" in again.output
    wrong = run("check", "--batch", str(path), "--gradebook", str(tmp_path / "g.json"))
    assert wrong.exit_code == 2 and "the gradebook must be a .csv file" in wrong.output


# ----- the view ----------------------------------------------------------------------------------


def _lines(batch, width: int) -> list[str]:
    out = io.StringIO()
    Console(file=out, width=width, no_color=True, _environ={}).print(BatchView(batch))
    return [line.rstrip() for line in out.getvalue().splitlines()]


def test_ids_are_never_cut_and_totals_have_two_places():
    text = (
        "student,exercise,answer\n"
        + "\n".join(
            "a-student-with-a-long-name,reflect-sphere-example-2,"
            f'"(-2, -2, 7), (-0.38, -0.9{i}, 0)"'
            for i in range(3)
        )
        + '\na-student-with-a-long-name,reflect-example,"(1/√6, 1/√6, 2/√6)"\n'
    )
    lines = _lines(run_batch(text), 80)
    assert max(len(line) for line in lines) <= 80
    joined = "\n".join(lines)
    assert "…" not in joined
    assert "reflect-sphere-example-2" in joined and "a-student-with-a-long-name" in joined
    assert "incoming-not-reflected" in joined
    student = next(line for line in lines if line.startswith("a-student-with-a-long-name"))
    # three tries at one exercise count their best (0.5), as the gradebook counts them: 0.5 + 0
    # over two exercises, two places
    assert student.split()[3:5] == ["0.50", "0.25"]
