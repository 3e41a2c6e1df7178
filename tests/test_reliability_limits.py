"""Limit variables and budgets (issue 26): ``inf``, ``none``, ``0`` or ``1e30`` in a limit
variable means no limit, as docs/limits.md says, never an internal error; a budget that runs
out is named where it ran out (a batch row "over budget"), whatever was running."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver import api
from solver.cli.app import app
from solver.errors import BudgetError, RaysolveError
from solver.limits import (
    COMMAND_ENV_VAR,
    ENV_VAR,
    MEMORY_ENV_VAR,
    RENDER_ENV_VAR,
    SURD_ENV_VAR,
    TimeLimitError,
    default_command_seconds,
    default_megabytes,
    default_seconds,
    memory_limit,
    time_limit,
)

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[1]
VARIABLES = [ENV_VAR, COMMAND_ENV_VAR, MEMORY_ENV_VAR, RENDER_ENV_VAR, SURD_ENV_VAR]
NO_LIMIT = ["inf", "INF", "Infinity", "none", "None", "off", "unlimited", "0", "0.0", "1e400"]
PLANE = ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0"]
BATCH = 'student,exercise,answer\nada,plane-example,"(5/3, 0, -4/3), behind"\n'


@pytest.mark.parametrize("value", NO_LIMIT)
def test_a_word_or_infinity_for_no_limit_turns_the_limit_off(monkeypatch, value):
    for name in (ENV_VAR, COMMAND_ENV_VAR, MEMORY_ENV_VAR):
        monkeypatch.setenv(name, value)
    assert (default_seconds(), default_command_seconds(), default_megabytes()) == (0, 0, 0)


@pytest.mark.parametrize("value", ["-3", "abc", "nan", "", "  ", "1s"])
def test_a_value_that_is_no_limit_and_no_number_is_ignored(monkeypatch, value):
    monkeypatch.setenv(ENV_VAR, value)
    monkeypatch.setenv(MEMORY_ENV_VAR, value)
    assert (default_seconds(), default_megabytes()) == (20.0, 2048)


@pytest.mark.parametrize("amount", [float("inf"), 1e30, 1e9, float("nan"), -1.0, 0.0])
def test_limits_too_big_to_reach_are_no_limit_and_never_overflow(amount):
    with time_limit(amount), memory_limit(amount):
        assert sum(range(1000)) == 499500


def test_a_huge_limit_that_can_be_reached_still_acts():
    with pytest.raises(TimeLimitError), time_limit(0.05):
        while True:
            pass


@pytest.mark.parametrize("value", ["inf", "none", "0", "1e30", "1e300"])
def test_every_limit_variable_set_to_no_limit_solves_as_usual(monkeypatch, value):
    for name in VARIABLES:
        monkeypatch.setenv(name, value)
    result = runner.invoke(app, [*PLANE, "--plain"])
    assert result.exit_code == 0, result.output
    assert "t = 2/3" in result.stdout


@pytest.mark.parametrize("value", ["inf", "1e30"])
def test_a_batch_and_a_picture_under_no_limit_run(tmp_path, monkeypatch, value):
    for name in VARIABLES:
        monkeypatch.setenv(name, value)
    csv = tmp_path / "class.csv"
    csv.write_text(BATCH, "utf-8")
    args = ["check", "--batch", str(csv), "--budget", value, "--row-budget", value, "--json"]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["rows"][0]["status"] == "right"
    picture = tmp_path / "p.png"
    drawn = runner.invoke(app, ["render", "sample", "-o", str(picture), "--size", "8x6"])
    assert drawn.exit_code == 0, drawn.output
    assert picture.read_bytes().startswith(b"\x89PNG")


def test_a_budget_running_out_is_not_bad_input():
    assert issubclass(TimeLimitError, BudgetError)
    assert not issubclass(TimeLimitError, (RaysolveError, ValueError))


def test_a_budget_running_out_while_an_input_is_read_is_not_called_unreadable(monkeypatch):
    def slow(text):
        raise TimeLimitError(0.01, "answer")

    monkeypatch.setitem(api._PARSERS, "ray", slow)
    with pytest.raises(TimeLimitError):  # not InputError("--ray: …")
        api.solve_text("plane", ray="(1, 0, 0) + t(1, 0, -2)", plane="z = 0")


def test_rows_out_of_their_budget_are_over_budget_wherever_it_ran_out(tmp_path):
    rows = ["student,exercise,answer"]
    answers = {
        "plane-example": "(5/3, 0, -4/3), behind",
        "sphere-example": "(-1, 2, 0), (-2, 1, 0)",
        "box-example-2": "(3.5, 8, 0), (5, 11, -3)",
        "reflect-example": "(1/√6, -1/√6, 2/√6)",
    }
    for i in range(12):
        for exercise, answer in answers.items():
            rows.append(f's{i},{exercise},"{answer}"')
    csv = tmp_path / "class.csv"
    csv.write_text("\n".join(rows) + "\n", "utf-8")
    # a fresh process: nothing solved yet, so the budget runs out while exercises are read
    args = ["check", "--batch", str(csv), "--row-budget", "0.0005", "--json"]
    done = subprocess.run(
        [sys.executable, "-m", "solver", *args], cwd=ROOT, capture_output=True, timeout=300
    )
    report = json.loads(done.stdout)
    by_status: dict[str, int] = {}
    for row in report["rows"]:
        by_status[row["status"]] = by_status.get(row["status"], 0) + 1
        if "CPU time" in (row.get("error") or ""):
            assert row["status"] == "over budget", row
            assert row["error"].startswith("this answer needed more than 0.0005 s of CPU time")
    assert by_status.get("not read", 0) == 0, by_status
    assert by_status.get("over budget", 0) > 0
