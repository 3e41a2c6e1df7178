"""The time limit: no problem or answer may run for ever; the CLI says so in one line, exit 2."""

from __future__ import annotations

import time

import pytest
from typer.testing import CliRunner

from solver.cli import solve as solve_cli
from solver.cli.app import app
from solver.errors import LimitError
from solver.limits import TimeLimitError, default_seconds, time_limit

runner = CliRunner()


def _spin(seconds: float) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_time_limit_stops_busy_work_with_its_message():
    start = time.monotonic()
    with pytest.raises(TimeLimitError) as info, time_limit(0.2):
        _spin(5)
    assert time.monotonic() - start < 1.5
    assert isinstance(info.value, LimitError)
    assert str(info.value) == (
        "this problem took longer than 0.2 s, so raysolve stopped it; "
        "use smaller numbers or simpler expressions"
    )


def test_time_limit_names_an_answer():
    with (
        pytest.raises(TimeLimitError, match=r"^this answer took longer than 0.1 s"),
        time_limit(0.1, "answer"),
    ):
        _spin(5)


def test_quick_work_is_untouched_and_the_timer_is_disarmed():
    with time_limit(0.3):
        value = sum(range(1000))
    assert value == 499500
    _spin(0.5)  # no late alarm after the block


def test_inner_limit_never_extends_the_outer_one():
    start = time.monotonic()
    with pytest.raises(TimeLimitError) as info, time_limit(0.2), time_limit(10):
        _spin(5)
    assert info.value.seconds == 0.2
    assert time.monotonic() - start < 1.5


def test_inner_limit_fires_first_and_the_outer_goes_on():
    with time_limit(2):
        with pytest.raises(TimeLimitError) as info, time_limit(0.1, "answer"):
            _spin(5)
        assert info.value.what == "answer"
        _spin(0.2)  # the outer limit is still armed but not yet due


def test_zero_means_no_limit():
    with time_limit(0):
        _spin(0.05)


def test_default_comes_from_the_environment(monkeypatch):
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "3.5")
    assert default_seconds() == 3.5
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "soon")
    assert default_seconds() == 20.0
    monkeypatch.delenv("RAYSOLVE_TIME_LIMIT")
    assert default_seconds() == 20.0


def test_cli_stops_a_slow_problem_with_one_line_and_exit_2(monkeypatch):
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "0.3")
    monkeypatch.setattr(solve_cli, "solve_text", lambda *a, **k: _spin(30))
    start = time.monotonic()
    result = runner.invoke(app, ["plane", "--ray", "(0,0,0)+t(0,0,1)", "--plane", "z = 1"])
    assert time.monotonic() - start < 3
    assert result.exit_code == 2
    assert result.output == (
        "raysolve: error: this problem took longer than 0.3 s, so raysolve stopped it; "
        "use smaller numbers or simpler expressions\n"
    )
    assert "Traceback" not in result.output


def test_long_running_commands_are_not_cut_by_the_problem_limit(tmp_path, monkeypatch):
    """render draws pixels in float64 and bench measures: neither has one 'problem' to bound."""
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "0.001")
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["render", "sample", "-o", "s.png", "--size", "64x48"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "s.png").read_bytes().startswith(b"\x89PNG")
