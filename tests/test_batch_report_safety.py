"""What ``check --batch`` writes and says about what came from outside: no file it writes holds a
character a terminal acts on (the report CSV, the gradebook, the JSON report); a row with one
cell too many says how many, and asks for quotes only when an unquoted comma is the likely
cause; an unknown id is named as it was typed, not case-folded; a file of a header alone
says so, and a mean of nothing is no 0.00."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver import catalogue
from solver.classwork.batch import run_batch, summary
from solver.classwork.batchio import BatchError
from solver.classwork.report import escape_cell, gradebook_csv, report_csv, report_json
from solver.cli.app import app

RIGHT = '"(5/3, 0, -4/3), behind"'
FEEDBACK = (
    '"Right: (5/3, 0, −4/3), t = 2/3, it hits from behind.",'
    '"(5/3, 0, −4/3), t = 2/3, it hits from behind",,'
)
HEAD = "status,correct,score,diagnoses,feedback,expected,reading,error"
KNOWN = ", ".join(catalogue.catalogue())
EMPTY = (
    "the batch file is empty: it needs a header row with the columns student, exercise, "
    "answer (in any order), then one row per answer"
)
NO_ROWS = "the batch file has a header row and no rows under it: there is nothing to mark"
NO_MEAN = "no mean score (no answer was marked or left blank)"


def _run(tmp_path: Path, monkeypatch, *args: str, columns: int = 100):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("COLUMNS", str(columns))
    return CliRunner().invoke(app, list(args), catch_exceptions=False)


def _hostile(tmp_path: Path) -> None:
    (tmp_path / "a.csv").write_text(
        "student,exercise,answer,group\n"
        f"\x1b[31mdan,plane-example,{RIGHT},\x1b]0;pwned\x07\n"
        f"ev\u202eil,plane-example,{RIGHT},\x9b2J\n"
        f'ann,plane-example,{RIGHT},"tab\there\nnext line"\n'
        f"bob,plane-example,{RIGHT},=1+1\n"
        f"cy,plane-example,{RIGHT},\x1b=1\n"
        f"dee\u200b,plane-example,{RIGHT},\t=2\n",
        "utf-8",
    )


def _terminal_safe(text: str) -> bool:
    """Nothing but printable characters, tabs and line breaks."""
    return all(c.isprintable() or c in "\t\n" for c in text)


# ----- 1. every file the batch writes escapes what came from outside ---------------------------


def test_the_report_and_gradebook_write_controls_as_the_terminal_shows_them(tmp_path, monkeypatch):
    _hostile(tmp_path)
    result = _run(
        tmp_path, monkeypatch, "check", "--batch", "a.csv", "--report", "r.csv",
        "--gradebook", "g.csv", "--plain",
    )  # fmt: skip
    assert result.exit_code == 0
    report = (tmp_path / "r.csv").read_text("utf-8")
    assert report == (
        f"student,exercise,answer,group,{HEAD}\n"
        f"\\x1b[31mdan,plane-example,{RIGHT},\\x1b]0;pwned\\x07,right,true,1,,{FEEDBACK}\n"
        f"ev\\u202eil,plane-example,{RIGHT},\\x9b2J,right,true,1,,{FEEDBACK}\n"
        f'ann,plane-example,{RIGHT},"tab\there\nnext line",right,true,1,,{FEEDBACK}\n'
        f"bob,plane-example,{RIGHT},'=1+1,right,true,1,,{FEEDBACK}\n"
        f"cy,plane-example,{RIGHT},\\x1b=1,right,true,1,,{FEEDBACK}\n"
        f"dee\\u200b,plane-example,{RIGHT},'\t=2,right,true,1,,{FEEDBACK}\n"
    )
    assert (tmp_path / "g.csv").read_text("utf-8") == (
        "student,plane-example,total,answered,not read,missing\n"
        "\\x1b[31mdan,1,1,1,0,0\n"
        "ev\\u202eil,1,1,1,0,0\n"
        "ann,1,1,1,0,0\n"
        "bob,1,1,1,0,0\n"
        "cy,1,1,1,0,0\n"
        "dee\\u200b,1,1,1,0,0\n"
    )
    # the terminal view shows the names exactly as the files hold them
    for name in ("\\x1b[31mdan", "ev\\u202eil", "dee\\u200b"):
        assert f"\n{name} " in result.stdout
    assert _terminal_safe(result.stdout)


def test_the_json_report_holds_json_escapes_and_reads_back_the_cells(tmp_path, monkeypatch):
    _hostile(tmp_path)
    result = _run(tmp_path, monkeypatch, "check", "--batch", "a.csv", "--report", "r.json")
    assert result.exit_code == 0
    text = (tmp_path / "r.json").read_text("utf-8")
    assert _terminal_safe(text)  # no ESC, BEL, C1 CSI (U+009B), bidi override, zero-width space
    for escape in ('"\\u001b[31mdan"', '"ev\\u202eil"', '"\\u009b2J"', '"dee\\u200b"'):
        assert escape in text
    cells = [row["cells"] for row in json.loads(text)["rows"]]
    assert [c["student"] for c in cells] == [
        "\x1b[31mdan", "ev\u202eil", "ann", "bob", "cy", "dee\u200b",
    ]  # fmt: skip
    assert [c["group"] for c in cells] == [
        "\x1b]0;pwned\x07", "\x9b2J", "tab\there\nnext line", "=1+1", "\x1b=1", "\t=2",
    ]  # fmt: skip


def test_the_json_on_standard_output_is_escaped_the_same(tmp_path, monkeypatch):
    _hostile(tmp_path)
    result = _run(tmp_path, monkeypatch, "check", "--batch", "a.csv", "--json")
    assert result.exit_code == 0
    assert _terminal_safe(result.stdout)
    assert json.loads(result.stdout)["rows"][1]["cells"]["group"] == "\x9b2J"


def test_the_library_report_functions_escape_the_same():
    text = (
        f"student,exercise,answer\n\x1b[2Jx,plane-example,{RIGHT}\ny\u202e,PLANE-EXAMPLE,{RIGHT}\n"
    )
    batch = run_batch(text)
    assert report_csv(batch).splitlines()[1].startswith("\\x1b[2Jx,plane-example,")
    assert gradebook_csv(batch) == (
        "student,plane-example,total,answered,not read,missing\n"
        "\\x1b[2Jx,1,1,1,0,0\ny\\u202e,1,1,1,0,0\n"
    )
    assert _terminal_safe(report_json(batch))


@pytest.mark.parametrize(
    ("cell", "written"),
    [
        ("(1, 2, 3)", "(1, 2, 3)"),
        ("\x1b[31mred", "\\x1b[31mred"),
        ("\x1b]0;pwned\x07", "\\x1b]0;pwned\\x07"),
        ("a\u202eb", "a\\u202eb"),
        ("\x9b2J", "\\x9b2J"),
        ("\x7f", "\\x7f"),
        ("no\xa0break", "no\\xa0break"),
        ("\u2028", "\\u2028"),
        ("\x0bvt\x0cff", "\\x0bvt\\x0cff"),
        ("tab\tkept", "tab\tkept"),
        ("line\nbreak\r\nkept\rtoo", "line\nbreak\r\nkept\rtoo"),
        ("=1+1", "'=1+1"),
        ("+1", "'+1"),
        ("-1", "'-1"),
        ("@SUM(A1)", "'@SUM(A1)"),
        ("\t=1", "'\t=1"),
        ("\r=1", "'\r=1"),
        ("\x1b=1", "\\x1b=1"),  # escaped first: a backslash starts no formula
    ],
)
def test_escape_cell(cell, written):
    assert escape_cell(cell) == written


def test_a_cell_with_a_line_break_reads_back_cell_for_cell(tmp_path, monkeypatch):
    (tmp_path / "a.csv").write_text(
        f'student,exercise,answer,note\nann,plane-example,{RIGHT},"one\r\ntwo\tthree\rfour"\n',
        "utf-8",
    )
    result = _run(tmp_path, monkeypatch, "check", "--batch", "a.csv", "--report", "r.csv")
    assert result.exit_code == 0
    with open(tmp_path / "r.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert rows[0]["note"] == "one\r\ntwo\tthree\rfour"


# ----- 2. a row with more cells than the header says what is true -----------------------------


def test_a_quoted_answer_with_a_cell_too_many_is_not_told_to_quote(tmp_path, monkeypatch):
    data = (
        "\ufeffstudent,exercise,answer\r\n"
        f"cat,plane-example,{RIGHT},extra\r\n"
        "bob,plane-example,(5/3, 0, -4/3), behind\r\n"
        "cy,plane-example,t = 2/3, behind\r\n"
        f"dee,plane-example,{RIGHT}\r\n"
    ).encode()
    (tmp_path / "a.csv").write_bytes(data)
    result = _run(tmp_path, monkeypatch, "check", "--batch", "a.csv", "--report", "r.csv")
    assert result.exit_code == 2  # a bad row
    quote = (
        "this row has more cells than the header: an answer with commas in it must be in "
        'double quotes, as in ""(5/3, 0, -4/3), behind""'
    )
    assert (tmp_path / "r.csv").read_text("utf-8") == (
        f"student,exercise,answer,extra,{HEAD}\n"
        f'cat,plane-example,{RIGHT},extra,bad,,,,,,,"this row has 4 cells and the header has 3, '
        "so the row is not marked (the cells past the header's are kept in the report's "
        "'extra' column)\"\n"
        f'bob,plane-example,(5/3," 0, -4/3), behind",bad,,,,,,,"{quote}"\n'
        f'cy,plane-example,t = 2/3, behind,bad,,,,,,,"{quote}"\n'
        f"dee,plane-example,{RIGHT},,right,true,1,,{FEEDBACK}\n"
    )


# ----- 3. an unknown id is named as it was typed -----------------------------------------------


def test_an_unknown_id_on_the_command_line_is_echoed_as_typed(tmp_path, monkeypatch):
    result = _run(tmp_path, monkeypatch, "check", "plane-ex\x1b[2Jample", "(1,2,3)")
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == (
        "raysolve: error: no exercise 'plane-ex\\x1b[2Jample'; did you mean plane-example? "
        f"The catalogue has: {KNOWN}\n"
    )


def test_an_unknown_id_in_json_is_echoed_as_typed(tmp_path, monkeypatch):
    result = _run(tmp_path, monkeypatch, "check", "Nope-Nope", "(1,2,3)", "--json")
    assert result.exit_code == 2
    assert json.loads(result.stdout) == {
        "exercise": "Nope-Nope",
        "answer": "(1,2,3)",
        "error": f"no exercise 'Nope-Nope'; the catalogue has: {KNOWN}",
    }


def test_an_id_in_another_case_is_still_read(tmp_path, monkeypatch):
    result = _run(tmp_path, monkeypatch, "check", "PLANE-Example", "(5/3, 0, -4/3), behind")
    assert result.exit_code == 0
    assert result.stdout == "Right: (5/3, 0, −4/3), t = 2/3, it hits from behind.\n"


def test_an_unknown_id_in_a_batch_row_is_echoed_as_typed(tmp_path, monkeypatch):
    (tmp_path / "a.csv").write_text(
        "student,exercise,answer\n"
        "ann,Plane-EX\x1b[2Jample,(1;2;3)\n"
        "bob,plane-ex\x1b[2Jample,(1;2;3)\n"  # the same id in another case: named as typed too
        "cy,NOPE,\n"  # a blank answer to an unknown id
        f"dee,PLANE-EXAMPLE,{RIGHT}\n",
        "utf-8",
    )
    result = _run(tmp_path, monkeypatch, "check", "--batch", "a.csv", "--report", "r.csv")
    assert result.exit_code == 2
    rows = list(csv.DictReader(io.StringIO((tmp_path / "r.csv").read_text("utf-8"))))
    near = f"did you mean plane-example? The catalogue has: {KNOWN}"
    assert [r["error"] for r in rows] == [
        f"no exercise 'Plane-EX\\x1b[2Jample'; {near}",
        f"no exercise 'plane-ex\\x1b[2Jample'; {near}",
        f"no exercise 'NOPE'; the catalogue has: {KNOWN}",
        "",
    ]
    assert [r["status"] for r in rows] == ["bad", "bad", "bad", "right"]
    assert "Plane-EX\\x1b[2Jample" in result.stdout and "\x1b" not in result.stdout


def test_find_names_a_practice_id_as_typed():
    with pytest.raises(catalogue.UnknownExercise) as info:
        catalogue.find("PRACTICE-Nothing")
    assert str(info.value).startswith("'PRACTICE-Nothing' is not a practice id; ")
    assert catalogue.find(" Box-Exercise ").id == "box-exercise"


# ----- 4. an empty file, a header alone, a mean of nothing -------------------------------------


@pytest.mark.parametrize("data", [b"", b"\n", b"\r\n\r\n", b"\xef\xbb\xbf", b"  \n"])
def test_an_empty_file_says_it_is_empty(tmp_path, monkeypatch, data):
    (tmp_path / "a.csv").write_bytes(data)
    result = _run(tmp_path, monkeypatch, "check", "--batch", "a.csv", "--report", "r.csv")
    assert result.exit_code == 2
    assert result.stderr == f"raysolve: error: {EMPTY}\n"
    assert not (tmp_path / "r.csv").exists()
    with pytest.raises(BatchError) as info:
        run_batch(data)
    assert str(info.value) == EMPTY


def test_a_header_alone_has_no_rows_to_mark(tmp_path, monkeypatch):
    (tmp_path / "a.csv").write_text("student,exercise,answer,group\n\n", "utf-8")
    result = _run(
        tmp_path, monkeypatch, "check", "--batch", "a.csv", "--report", "r.csv",
        "--gradebook", "g.csv", "--plain",
    )  # fmt: skip
    assert result.exit_code == 0  # docs/checking.md: nothing bad, nothing not right
    assert result.stdout == (f"{NO_ROWS}\nReport written to r.csv\nGradebook written to g.csv\n")
    assert (tmp_path / "r.csv").read_text("utf-8") == f"student,exercise,answer,group,{HEAD}\n"
    assert (tmp_path / "g.csv").read_text("utf-8") == ("student,total,answered,not read,missing\n")


def test_a_header_alone_in_json_has_no_mean(tmp_path, monkeypatch):
    (tmp_path / "a.csv").write_text("student,exercise,answer\n", "utf-8")
    result = _run(tmp_path, monkeypatch, "check", "--batch", "a.csv", "--json")
    assert result.exit_code == 0
    out = json.loads(result.stdout)
    assert out["rows"] == []
    s = out["summary"]
    assert (s["rows"], s["checked"], s["mean_score"], s["students"]) == (0, 0, None, [])


def test_a_batch_with_nothing_marked_has_no_mean_score(tmp_path, monkeypatch):
    (tmp_path / "a.csv").write_text(
        'student,exercise,answer\nann,nope,(1;2;3)\nbob,plane-example,"(1, 2"\n', "utf-8"
    )
    result = _run(tmp_path, monkeypatch, "check", "--batch", "a.csv", "--plain", columns=200)
    assert result.exit_code == 2
    last = result.stdout.rstrip("\n").splitlines()[-1]
    assert last == f"2 rows: 0 right, 0 partly right, 0 wrong, 1 not read, 1 bad; {NO_MEAN}"
    s = summary(run_batch((tmp_path / "a.csv").read_bytes()))
    assert (s["mean_score"], s["bad"], s["not_read"]) == (None, 1, 1)
    bob = next(g for g in s["students"] if g["name"] == "bob")
    assert (bob["not_read"], bob["mean_score"]) == (1, None)


def test_a_blank_answer_still_counts_0_in_the_mean():
    s = summary(run_batch("student,exercise,answer\nann,plane-example,\n"))
    assert (s["missing"], s["mean_score"]) == (1, 0.0)


@pytest.mark.parametrize(
    "args",
    [["tutor", "Plane-Exampel"], ["export", "moodle", "Plane-Exampel"]],
)
def test_every_command_names_an_unknown_id_as_typed(tmp_path, monkeypatch, args):
    result = _run(tmp_path, monkeypatch, *args)
    assert result.exit_code == 2
    assert result.stderr.startswith("raysolve: error: no exercise 'Plane-Exampel'; did you mean")


def test_the_library_check_names_an_unknown_id_as_typed():
    from solver.check import check_exercise

    with pytest.raises(catalogue.UnknownExercise, match="no exercise 'Plane-Exampel'"):
        check_exercise("Plane-Exampel", "(1, 2, 3)")
