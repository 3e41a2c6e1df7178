"""``raysolve check``: exit codes 0/1/2, the real output, --json, --tolerance, batch reports."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import typer
from typer.testing import CliRunner

from solver.cli import check

DATA = Path(__file__).parent / "data" / "check"


@pytest.fixture(scope="module")
def app():
    app = typer.Typer()
    check.register(app)

    @app.command()
    def other() -> None:  # a second command, so 'check' is a subcommand as in raysolve
        """Another command."""

    return app


def run(app, *args):
    return CliRunner().invoke(app, list(args))


def test_right_answer_exits_0(app):
    result = run(app, "check", "plane-example", "(5/3, 0, -4/3), behind")
    assert result.exit_code == 0
    assert result.output == "Right: (5/3, 0, −4/3), t = 2/3, it hits from behind.\n"


def test_wrong_answer_exits_1_and_names_the_mistake(app):
    result = run(app, "check", "plane-example", "(5/3, 0, -4/3), front", "--plain")
    assert result.exit_code == 1
    assert [line.rstrip() for line in result.output.splitlines()] == [
        "Partly right (1/2 of the marks). The answer is (5/3, 0, -4/3), t = 2/3, it hits",
        "from behind.",
        "  part     given             expected",
        "  point    (5/3, 0, -4/3)    (5/3, 0, -4/3)    ok",
        "  side     front             behind            x",
        "  n.v = 3 is positive, so the ray hits the plane from behind, not from the",
        "  front.",
    ]


def test_json_output(app):
    result = run(app, "check", "sphere-example", "(-1, 2, 0)", "--json")
    assert result.exit_code == 1
    out = json.loads(result.output)
    assert (out["correct"], out["score"], out["diagnoses"]) == (False, 0.5, ["missing-root"])
    assert (
        out["feedback"][1]
        == "The line meets the sphere at two points: (−2, 1, 0) (t = 1) is missing."
    )
    assert out["expected"] == {"points": [["-2", "1", "0"], ["-1", "2", "0"]]}


def test_bad_input_exits_2(app):
    result = run(app, "check", "nope", "(1, 2, 3)")
    assert result.exit_code == 2 and "no exercise 'nope'" in result.output
    result = run(app, "check", "plane-example", "(5/3, 0")
    assert result.exit_code == 2 and "unbalanced brackets" in result.output
    result = run(app, "check", "plane-example", "(5/3, 0", "--json")
    assert result.exit_code == 2
    assert json.loads(result.stdout)["error"].startswith("unbalanced brackets")
    assert run(app, "check", "plane-example").exit_code == 2
    assert run(app, "check", "plane-example", "(1, 2, 3)", "--tolerance", "2").exit_code == 2


def test_tolerance(app):
    assert run(app, "check", "sphere-example", "(-2.1, 1, 0), (-1, 2, 0)").exit_code == 1
    args = ("check", "sphere-example", "(-2.1, 1, 0), (-1, 2, 0)", "--tolerance", "0.06")
    assert run(app, *args).exit_code == 0


def test_batch_report_csv_and_json(app, tmp_path):
    report = tmp_path / "report.csv"
    result = run(app, "check", "--batch", str(DATA / "class.csv"), "--report", str(report))
    assert result.exit_code == 2  # two bad rows
    assert "By student" in result.output and "Mistakes in the class" in result.output
    assert "218 rows:" in result.output
    assert len(report.read_text(encoding="utf-8").splitlines()) == 219
    again = run(app, "check", "--batch", str(DATA / "class.csv"), "--report", str(report))
    assert again.exit_code == 2 and "already exists" in again.output
    forced = ("check", "--batch", str(DATA / "class.csv"), "--report", str(report), "--force")
    assert run(app, *forced).exit_code == 2
    as_json = tmp_path / "report.json"
    result = run(app, "check", "--batch", str(DATA / "class.csv"), "--report", str(as_json))
    assert len(json.loads(as_json.read_text(encoding="utf-8"))["rows"]) == 218


def test_batch_json_and_exit_codes(app, tmp_path):
    good = tmp_path / "good.csv"
    good.write_text('student,exercise,answer\nann,sphere-example,"(-1, 2, 0), (-2, 1, 0)"\n')
    result = run(app, "check", "--batch", str(good), "--json")
    assert result.exit_code == 0
    assert json.loads(result.output)["summary"]["right"] == 1
    good.write_text('student,exercise,answer\nann,sphere-example,"(-1, 2, 0)"\n')
    assert run(app, "check", "--batch", str(good)).exit_code == 1
    assert run(app, "check", "--batch", str(tmp_path / "missing.csv")).exit_code == 2
    bad_report = ("check", "--batch", str(good), "--report", str(tmp_path / "r.txt"))
    assert run(app, *bad_report).exit_code == 2
