"""The hostile corpus: hundreds of bad inputs, each refused with its own exact message.

tests/data/hostile/inputs.toml holds each case (kind, text, message); tools/hostile_corpus.py
built it from tests/data/hostile/cases.py and every message in it was read. Each case goes to the
function a user's text goes to (the parser behind each option, the answer checker, the scene
loader, the batch reader) and must raise raysolve's own error with exactly that message, quickly.
A sample goes through the command line too (one line, a caret, exit 2). Bad CSV files (wrong
encoding, NULs, missing columns, a million rows) are made here, in tmp_path.
"""

from __future__ import annotations

import csv
import io
import time
import tomllib
from collections import Counter
from pathlib import Path

import pytest
from hostile_cases import run_case
from hostile_support import ROOT, assert_own_error, invoke

from solver.errors import RaysolveError

CORPUS = ROOT / "tests" / "data" / "hostile" / "inputs.toml"
CASES = tomllib.loads(CORPUS.read_text(encoding="utf-8"))["case"]
SECONDS = 2.0  # the most any one bad input may take to be refused


def _id(case: dict) -> str:
    text = case["text"].encode("unicode_escape").decode("ascii")
    return f"{case['kind']}:{text[:40]}"


def test_the_corpus_is_large_and_covers_every_input():
    kinds = Counter(c["kind"] for c in CASES)
    assert len(CASES) >= 300
    assert set(kinds) == {
        "number",
        "vector",
        "ray",
        "plane",
        "box",
        "sphere",
        "expression",
        "answer",
        "scene",
        "csv",
    }
    assert min(kinds.values()) >= 10
    assert len({(c["kind"], c["text"]) for c in CASES}) == len(CASES)  # no case twice


@pytest.mark.parametrize("case", CASES, ids=_id)
def test_each_bad_input_gives_its_message(case):
    start = time.perf_counter()
    with pytest.raises(RaysolveError) as info:
        run_case(case["kind"], case["text"])
    assert time.perf_counter() - start < SECONDS
    assert str(info.value) == case["message"]


#: how each kind of input reaches the command line: the option a student types it into
_CLI = {
    "ray": (["plane", "--ray", "{}", "--plane", "z = 0"], "--ray: "),
    "plane": (["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "{}"], "--plane: "),
    "box": (["box", "--ray", "(9, 0, 0) + t(-1, 0, 0)", "--box", "{}"], "--box: "),
    "sphere": (["sphere", "--ray", "(-3, 0, 0) + t(1, 1, 0)", "--sphere", "{}"], "--sphere: "),
    "vector": (["reflect", "--direction", "{}", "--mirror", "z = 0"], "--direction: "),
    "answer": (["check", "plane-example", "{}"], ""),
}
CLI_CASES = [c for c in CASES if c["kind"] in _CLI and "\x00" not in c["text"]][::6]


@pytest.mark.parametrize("case", CLI_CASES, ids=_id)
def test_the_command_line_prints_one_line_and_a_caret(case):
    template, prefix = _CLI[case["kind"]]
    result = invoke([case["text"] if a == "{}" else a for a in template])
    assert_own_error(result)
    lines = result.stderr.splitlines()
    assert lines[0] == f"raysolve: error: {prefix}{case['message']}"
    if " at column " in case["message"] and case["text"].strip():
        assert len(lines) == 3 and lines[2].strip() == "^"  # the text, and a caret under it
    else:
        assert len(lines) <= 3
    assert result.stdout == ""


def test_each_limit_has_its_own_message():
    fragments = {
        "has 41 digits; raysolve allows at most 40": "1" * 41,
        "the exponent in 1e41 is too large": "1e41",
        "is too large: raysolve allows powers up to 4": "9^9^9^9",
        "brackets are nested more than 30 deep": "(" * 31 + "1" + ")" * 31,
        "characters long; raysolve reads at most 1000": "1+" * 600 + "1",
        "a surd inside a surd": "sqrt(sqrt(2))",
        "has more than 200 digits": "(" + "9" * 40 + ")^4 * " + "(" + "9" * 40 + ")^4",
        "has degree 6 in the variables: raysolve allows at most degree 4": "x^2 * y^2 * z^2",
    }
    seen = set()
    for fragment, text in fragments.items():
        kind = "expression"
        with pytest.raises(RaysolveError) as info:
            run_case(kind, text)
        assert fragment in str(info.value), (text, str(info.value))
        seen.add(str(info.value))
    assert len(seen) == len(fragments)


def test_the_readme_section_on_mistakes_is_the_real_output(monkeypatch):
    """The 20 commonest mistakes in docs/errors.md are what the commands print today."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "hostile_readme", ROOT / "tools/hostile_readme.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    monkeypatch.setenv("COLUMNS", "100")
    assert len(module.MISTAKES) == 20
    doc = module.section(module.PAGE.read_text(encoding="utf-8"))
    assert module.render() == doc, "run python tools/hostile_readme.py and read the diff"


# ----- bad batch files ----------------------------------------------------------------------------


def _write(path: Path, data: bytes) -> Path:
    path.write_bytes(data)
    return path


def test_batch_in_the_wrong_encoding_is_refused(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rows = 'student,exercise,answer\nbéa,plane-example,"(5/3, 0, -4/3), behind"\n'
    for name, data in [
        ("latin1.csv", rows.encode("latin-1")),
        ("utf16.csv", rows.encode("utf-16")),
        ("binary.csv", bytes(range(256)) * 4),
    ]:
        _write(tmp_path / name, data)
        result = invoke(["check", "--batch", name, "--report", "report.csv"])
        assert_own_error(result, f"{name} is not a UTF-8 text file")
    assert not (tmp_path / "report.csv").exists()


def test_batch_that_is_missing_or_a_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert_own_error(invoke(["check", "--batch", "nothere.csv"]), "cannot read nothere.csv")
    (tmp_path / "folder.csv").mkdir()
    assert_own_error(invoke(["check", "--batch", "folder.csv"]), "cannot read folder.csv")


def test_batch_with_missing_columns(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _write(tmp_path / "a.csv", b"student,answer\nada,(1, 2, 3)\n")
    result = invoke(["check", "--batch", "a.csv"])
    assert_own_error(result, "it has no exercise column")


def test_batch_with_embedded_nuls_marks_those_rows(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text = (
        "student,exercise,answer\n"
        'ada,plane-example,"(5/3, 0,\x00 -4/3), behind"\n'
        'bob,plane-\x00example,"(5/3, 0, -4/3), behind"\n'
        'cy,plane-example,"(5/3, 0, -4/3), behind"\n'
    )
    _write(tmp_path / "nul.csv", text.encode("utf-8"))
    result = invoke(["check", "--batch", "nul.csv", "--report", "report.csv"])
    assert result.exit_code == 2  # a bad row (no such exercise)
    report = list(csv.DictReader(io.StringIO((tmp_path / "report.csv").read_text("utf-8"))))
    assert [r["status"] for r in report] == ["unreadable", "bad", "right"]
    assert report[0]["error"] == (
        "a NUL character (a zero byte) at column 9; the text is not plain text: retype it"
    )
    assert report[1]["error"].startswith("no exercise 'plane-\\x00example'")


def _rows(n: int) -> str:
    """n rows: right, unreadable, unknown exercise and empty cells mixed in."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["student", "exercise", "answer"])
    kinds = [
        ("plane-example", "(5/3, 0, -4/3), behind"),
        ("plane-example", "(1, 2"),
        ("no-such-exercise", "(1, 2, 3)"),
        ("sphere-example", "(-2, 1, 0), (-1, 2, 0)"),
        ("", ""),
        ("plane-example", "__import__('os')"),
        ("box-example-1", '=HYPERLINK("http://x")'),
    ]
    for i in range(n):
        writer.writerow([f"s{i}", *kinds[i % len(kinds)]])
    return out.getvalue()


def test_a_batch_of_10000_rows_reports_every_row_it_read(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    _write(tmp_path / "class.csv", _rows(10_000).encode("utf-8"))
    result = invoke(["check", "--batch", "class.csv", "--report", "report.csv"])
    assert result.exit_code == 2, result.output  # bad rows were mixed in
    report = list(csv.DictReader(io.StringIO((tmp_path / "report.csv").read_text("utf-8"))))
    assert len(report) == 10_000
    assert [r["student"] for r in report] == [f"s{i}" for i in range(10_000)]
    counts = Counter(r["status"] for r in report)
    # 10,000 = 7 × 1428 + 4: kinds 0-3 come 1429 times, kinds 4-6 1428 times
    assert counts["right"] == 1429 + 1429  # kinds 0 and 3
    assert counts["bad"] == 1429 + 1428  # no such exercise (2), and no exercise at all (4)
    assert sum(counts.values()) == 10_000
    assert "10000 rows" in result.stdout
    assert "the first 200 of 7143 students" in " ".join(result.stdout.split())


def test_report_cells_a_spreadsheet_would_run_are_escaped(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text = (
        "student,exercise,answer\n"
        "=cmd|'/C calc'!A0,plane-example,\"(5/3, 0, -4/3), behind\"\n"
        '+1,plane-example,"=1+1"\n'
        '-2,plane-example,"@SUM(A1)"\n'
        '@x,=no-such,"-1"\n'
    )
    _write(tmp_path / "a.csv", text.encode("utf-8"))
    invoke(["check", "--batch", "a.csv", "--report", "report.csv"])
    rows = list(csv.reader(io.StringIO((tmp_path / "report.csv").read_text("utf-8"))))
    cells = [c for row in rows for c in row]
    assert not [c for c in cells if c[:1] in ("=", "+", "-", "@")]
    assert rows[1][0] == "'=cmd|'/C calc'!A0"
    assert rows[2][:3] == ["'+1", "plane-example", "'=1+1"]
    assert rows[3][:3] == ["'-2", "plane-example", "'@SUM(A1)"]
    assert rows[4][:3] == ["'@x", "'=no-such", "'-1"]


@pytest.mark.slow
def test_a_million_row_batch_is_read_and_reported_in_full(tmp_path, monkeypatch):
    """The slowest test here (about 30 s): a 10⁶-row file, every row in the report."""
    monkeypatch.chdir(tmp_path)
    _write(tmp_path / "big.csv", _rows(1_000_000).encode("utf-8"))
    result = invoke(["check", "--batch", "big.csv", "--report", "report.csv", "--plain"])
    assert result.exit_code == 2, result.output[-2000:]
    assert "the first 200 of 714286 students" in " ".join(result.stdout.split())
    with (tmp_path / "report.csv").open(encoding="utf-8", newline="") as f:
        count = sum(1 for _ in csv.reader(f)) - 1
    assert count == 1_000_000
