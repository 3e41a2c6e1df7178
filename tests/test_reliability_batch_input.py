"""A class's answers file read so that nothing is lost (issue 26): a bad quote costs its own row,
not the rest of the file; the encoding is the file's, and a row in another one is reported, not
used to garble the rest; UTF-16 without a byte-order mark and UTF-32 are known; special files
and files past the limits are refused in one line; a course file is bounded the same way."""

from __future__ import annotations

import csv
import io
import json
import os

import pytest
from typer.testing import CliRunner

from solver.classwork import batchio
from solver.classwork.batch import run_batch
from solver.classwork.batchio import OPEN_QUOTE, decode_rows
from solver.cli.app import app

runner = CliRunner()
HEAD = "student,exercise,answer\n"
RIGHT = '"(5/3, 0, -4/3), behind"'


def _right(names) -> str:
    return "".join(f"{n},plane-example,{RIGHT}\n" for n in names)


def _statuses(batch) -> list[tuple[int, str, str]]:
    return [(r.line, r.student, r.status) for r in batch.rows]


@pytest.mark.parametrize("at", [0, 3, 9])
def test_an_unclosed_quote_costs_its_own_row_only(at):
    names = [f"s{i}" for i in range(10)]
    lines = _right(names).splitlines(keepends=True)
    lines[at] = f'{names[at]},plane-example,"(5/3, 0, -4/3), behind\n'  # never closed
    batch = run_batch(HEAD + "".join(lines))
    assert len(batch.rows) == 10
    bad = [r for r in batch.rows if r.status != "right"]
    assert [(r.line, r.student, r.error) for r in bad] == [(at + 2, names[at], OPEN_QUOTE)]


def test_many_rows_after_an_unclosed_quote_are_all_marked():
    text = HEAD + 'ann,plane-example,"(5/3, 0\n' + _right(f"s{i}" for i in range(2000))
    batch = run_batch(text)
    assert len(batch.rows) == 2001
    assert sum(r.status == "right" for r in batch.rows) == 2000
    assert batch.rows[0].error == OPEN_QUOTE


def test_a_quoted_answer_over_several_lines_is_still_one_cell():
    text = HEAD + 'ann,plane-example,"(5/3, 0, -4/3),\nbehind"\n' + _right(["bob"])
    batch = run_batch(text)
    assert [(r.student, r.answer) for r in batch.rows] == [
        ("ann", "(5/3, 0, -4/3),\nbehind"),
        ("bob", "(5/3, 0, -4/3), behind"),
    ]
    assert batch.rows[0].line == 2 and batch.rows[1].line == 4  # a row is where its record starts


def test_a_stray_quote_inside_one_line_is_read_as_csv_reads_it():
    text = HEAD + 'ann,plane-example,"(5/3, 0, -4/3)" behind\n' + _right(["bob"])
    batch = run_batch(text)
    assert batch.rows[0].answer == "(5/3, 0, -4/3) behind"
    assert batch.rows[0].error != OPEN_QUOTE and batch.rows[1].status == "right"


def test_an_unclosed_quote_through_the_cli_keeps_every_row_in_the_report(tmp_path):
    answers = tmp_path / "a.csv"
    answers.write_text(HEAD + 'ann,plane-example,"(1, 2\n' + _right(["bob", "cy"]), "utf-8")
    report = tmp_path / "r.csv"
    result = runner.invoke(app, ["check", "--batch", str(answers), "--report", str(report)])
    assert result.exit_code == 2  # a bad row
    rows = list(csv.DictReader(io.StringIO(report.read_text("utf-8"))))
    assert [r["student"] for r in rows] == ["ann", "bob", "cy"]
    assert [r["status"] for r in rows] == ["bad", "right", "right"]


def test_a_utf8_file_with_one_latin1_row_keeps_utf8_and_reports_that_row():
    data = (HEAD + _right(["änn", "zoë"])).encode("utf-8") + _right(["jörg"]).encode("latin-1")
    text, name, problems = decode_rows(data)
    assert name == "UTF-8" and "änn" in text and "zoë" in text
    assert list(problems) == [4]
    batch = run_batch(data)
    assert batch.encoding == "UTF-8"
    assert _statuses(batch) == [(2, "änn", "right"), (3, "zoë", "right"), (4, "jörg", "bad")]
    assert batch.rows[2].error == (
        "this row is not UTF-8 like the rest of the file (the byte 0xf6 at byte 2; "
        "Windows-1252 or Latin-1?), so its names and answer cannot be trusted: save the file "
        "again as UTF-8"
    )


def test_a_file_all_in_windows_1252_is_still_read_as_that():
    data = (HEAD + _right(["änn", "jörg"])).encode("cp1252")
    batch = run_batch(data)
    assert batch.encoding == "Windows-1252 (cp1252)"
    assert [r.student for r in batch.rows] == ["änn", "jörg"]


@pytest.mark.parametrize(
    ("codec", "name"),
    [
        ("utf-16-le", "UTF-16 (little-endian, no byte-order mark)"),
        ("utf-16-be", "UTF-16 (big-endian, no byte-order mark)"),
        ("utf-16", "UTF-16"),
        ("utf-32", "UTF-32"),
        ("utf-32-le", "UTF-32 (little-endian, no byte-order mark)"),
        ("utf-32-be", "UTF-32 (big-endian, no byte-order mark)"),
    ],
)
def test_utf16_without_a_bom_and_utf32_are_known_and_named(tmp_path, codec, name):
    data = (HEAD + _right(["änn", "bob"])).encode(codec)
    batch = run_batch(data)
    assert batch.encoding == name
    assert _statuses(batch) == [(2, "änn", "right"), (3, "bob", "right")]
    answers = tmp_path / "a.csv"
    answers.write_bytes(data)
    result = runner.invoke(app, ["check", "--batch", str(answers), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["summary"]["encoding"] == name
    assert f"so it was read as {name}" in result.stderr


def test_a_fifo_as_a_batch_is_refused_at_once(tmp_path):
    fifo = tmp_path / "a.csv"
    os.mkfifo(fifo)
    result = runner.invoke(app, ["check", "--batch", str(fifo)])
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: {fifo} is a named pipe (FIFO), not a file: raysolve reads a batch "
        "file only from a regular file\n"
    )


def test_a_batch_file_past_its_size_is_refused_before_it_is_read(tmp_path, monkeypatch):
    monkeypatch.setattr(batchio, "MAX_BATCH_BYTES", 1000)
    answers = tmp_path / "a.csv"
    answers.write_text(HEAD + _right(f"s{i}" for i in range(100)), "utf-8")
    result = runner.invoke(app, ["check", "--batch", str(answers)])
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: {answers} is larger than 0 MB: raysolve reads a batch file of at most "
        "that; split the class into smaller files\n"
    )


def test_a_batch_past_its_rows_is_refused_naming_the_line(monkeypatch):
    monkeypatch.setattr(batchio, "MAX_ROWS", 5)
    with pytest.raises(batchio.BatchError) as err:
        run_batch(HEAD + _right(f"s{i}" for i in range(6)))
    assert str(err.value) == (
        "the batch file has more than 5 rows (the limit is passed at line 7); split the class "
        "into smaller files"
    )


def test_a_course_file_that_is_a_fifo_or_has_a_huge_number_is_one_line(tmp_path):
    fifo = tmp_path / "course.toml"
    os.mkfifo(fifo)
    big = tmp_path / "big.toml"
    big.write_text("[numbers]\ndigits = " + "9" * 5000 + "\n", "utf-8")
    deep = tmp_path / "deep.toml"
    deep.write_text("x = " + "[" * 50 + "]" * 50 + "\n", "utf-8")
    said = {}
    for path in (fifo, big, deep):
        result = runner.invoke(
            app, ["check", "plane-example", "(5/3, 0, -4/3)", "--course", str(path)]
        )
        assert result.exit_code == 2, result.output
        said[path.name] = result.stderr
    assert said == {
        "course.toml": f"raysolve: error: cannot read the course file {fifo}: it is a named pipe "
        "(FIFO), not a regular file\n",
        "big.toml": f"raysolve: error: {big} has a number of more than 4300 digits\n",
        "deep.toml": f"raysolve: error: {deep}:1: arrays or tables are nested more than 10 deep "
        "here; a scene needs 3 at most\n",
    }
