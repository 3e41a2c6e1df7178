"""The limits: CPU time and memory per problem, the size of one input, the size of a picture.
Each ends the work with its own one-line message; the CLI prints it and exits 2."""

from __future__ import annotations

import time
from types import SimpleNamespace

import pytest
from typer.testing import CliRunner

from solver import parse
from solver.cli import solve as solve_cli
from solver.cli.app import app
from solver.errors import BudgetError, LimitError
from solver.limits import (
    MAX_SURDS,
    MAX_TOTAL_DIGITS,
    MemoryLimitError,
    TimeLimitError,
    check_render,
    default_megabytes,
    default_seconds,
    memory_limit,
    time_limit,
)

runner = CliRunner()


def _spin(cpu_seconds: float) -> None:
    """Use ``cpu_seconds`` of CPU time (however long that takes on a busy machine)."""
    end = time.process_time() + cpu_seconds
    while time.process_time() < end:
        pass


def test_time_limit_stops_busy_work_with_its_message():
    start = time.process_time()
    with pytest.raises(TimeLimitError) as info, time_limit(0.2):
        _spin(5)
    assert time.process_time() - start < 1.0
    # a budget running out is not bad input: no handler of bad input may catch it (issue 26)
    assert isinstance(info.value, BudgetError) and not isinstance(info.value, ValueError)
    assert str(info.value) == (
        "this problem needed more than 0.2 s of CPU time, so raysolve stopped it; "
        "use smaller numbers or simpler expressions (or raise RAYSOLVE_TIME_LIMIT)"
    )


def test_the_budget_is_cpu_time_so_waiting_does_not_count():
    """A sleeping (or descheduled, on a busy machine) process uses no CPU: the budget stays."""
    with time_limit(0.2):
        time.sleep(0.5)
        _spin(0.05)


def test_time_limit_names_an_answer():
    with (
        pytest.raises(TimeLimitError, match=r"^this answer needed more than 0.1 s of CPU time"),
        time_limit(0.1, "answer"),
    ):
        _spin(5)


def test_quick_work_is_untouched_and_the_timer_is_disarmed():
    with time_limit(0.3):
        value = sum(range(1000))
    assert value == 499500
    _spin(0.5)  # no late alarm after the block


def test_inner_limit_never_extends_the_outer_one():
    start = time.process_time()
    with pytest.raises(TimeLimitError) as info, time_limit(0.2), time_limit(10):
        _spin(5)
    assert info.value.seconds == 0.2
    assert time.process_time() - start < 1.0


def test_inner_limit_fires_first_and_the_outer_goes_on():
    with time_limit(2):
        with pytest.raises(TimeLimitError) as info, time_limit(0.1, "answer"):
            _spin(5)
        assert info.value.what == "answer"
        _spin(0.2)  # the outer limit is still armed but not yet due


def test_zero_means_no_limit():
    with time_limit(0):
        _spin(0.05)


def test_defaults_come_from_the_environment(monkeypatch):
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "3.5")
    assert default_seconds() == 3.5
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "soon")
    assert default_seconds() == 20.0
    monkeypatch.delenv("RAYSOLVE_TIME_LIMIT")
    assert default_seconds() == 20.0
    monkeypatch.setenv("RAYSOLVE_MEMORY_LIMIT", "300")
    assert default_megabytes() == 300
    monkeypatch.setenv("RAYSOLVE_MEMORY_LIMIT", "-1")
    assert default_megabytes() == 2048


def test_memory_limit_stops_a_huge_allocation_and_is_lifted_after():
    with pytest.raises(MemoryLimitError) as info, memory_limit(64):
        bytearray(512 * 2**20)
    assert str(info.value) == (
        "this problem needed more than 64 MB of memory, so raysolve stopped it "
        "(raise RAYSOLVE_MEMORY_LIMIT to allow more)"
    )
    assert len(bytearray(256 * 2**20)) == 256 * 2**20  # the limit is gone again


def test_memory_limits_nest_and_small_work_fits():
    with memory_limit(512), memory_limit(4096):
        assert len(bytearray(16 * 2**20)) == 16 * 2**20
    with pytest.raises(MemoryLimitError) as info, memory_limit(512), memory_limit(4096):
        bytearray(1024 * 2**20)  # the inner limit cannot give more than the outer 512 MB
    assert info.value.megabytes == 512


def test_cli_stops_a_slow_problem_with_one_line_and_exit_2(monkeypatch):
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "0.3")
    monkeypatch.setattr(solve_cli, "solve_text", lambda *a, **k: _spin(30))
    start = time.process_time()
    result = runner.invoke(app, ["plane", "--ray", "(0,0,0)+t(0,0,1)", "--plane", "z = 1"])
    assert time.process_time() - start < 3
    assert result.exit_code == 2
    assert result.output == (
        "raysolve: error: this problem needed more than 0.3 s of CPU time, so raysolve stopped "
        "it; use smaller numbers or simpler expressions (or raise RAYSOLVE_TIME_LIMIT)\n"
    )


def test_cli_stops_a_greedy_problem_with_one_line_and_exit_2(monkeypatch):
    monkeypatch.setenv("RAYSOLVE_MEMORY_LIMIT", "64")
    monkeypatch.setattr(solve_cli, "solve_text", lambda *a, **k: bytearray(2**30))
    result = runner.invoke(app, ["plane", "--ray", "(0,0,0)+t(0,0,1)", "--plane", "z = 1"])
    assert result.exit_code == 2
    assert result.output == (
        "raysolve: error: this problem needed more than 64 MB of memory, so raysolve stopped it "
        "(raise RAYSOLVE_MEMORY_LIMIT to allow more)\n"
    )


def test_long_running_commands_are_not_cut_by_the_problem_limit(tmp_path, monkeypatch):
    """render draws pixels in float64 and bench measures: neither has one 'problem' to bound."""
    monkeypatch.setenv("RAYSOLVE_TIME_LIMIT", "0.001")
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["render", "sample", "-o", "s.png", "--size", "64x48"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "s.png").read_bytes().startswith(b"\x89PNG")


# ----- the size of one input, before sympy ----------------------------------------------------

_PRIMES = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            " + ".join(f"√{p}" for p in _PRIMES[:7]),
            "this input has more than 6 different square roots (the 7th is at column 33); "
            "exact working with so many takes too long (raise RAYSOLVE_SURD_LIMIT to allow more)",
        ),
        (
            "sqrt(2) + sqrt 3 + √(5) + √ 7 + SQRT(11) + √(1/13) + √(2/7)",
            "this input has more than 6 different square roots (the 7th is at column 54); "
            "exact working with so many takes too long (raise RAYSOLVE_SURD_LIMIT to allow more)",
        ),
        (
            "+".join(["√2"] * (MAX_SURDS + 1)),
            f"this input has more than {MAX_SURDS} square roots (the 17th is at column 49); "
            "exact working is kept to fewer",
        ),
        (
            " + ".join(["1234567890123456789012345678901234567890"] * 5),
            f"the numbers in this input have more than {MAX_TOTAL_DIGITS} digits in all (the limit "
            "is passed at column 173); use fewer or shorter numbers",
        ),
    ],
)
def test_an_input_too_big_for_exact_working_is_refused_at_once(text, message):
    start = time.process_time()
    with pytest.raises(LimitError) as info:
        parse.parse_number(text)
    assert str(info.value) == message
    assert time.process_time() - start < 0.2


def test_the_same_surd_written_again_does_not_count_as_another():
    value = parse.parse_number(" + ".join(["1/√6"] * 9) + " + √2 + √3 + √5 + √7 + √11")
    expected = parse.parse_number("3/2 · √6") + parse.parse_number("√2 + √3 + √5 + √7 + √11")
    assert value == expected


def test_the_surd_limit_can_be_raised(monkeypatch):
    text = " + ".join(f"√{p}" for p in _PRIMES[:8])
    with pytest.raises(LimitError):
        parse.parse_number(text)
    monkeypatch.setenv("RAYSOLVE_SURD_LIMIT", "8")
    assert parse.parse_number(text) == sum(parse.parse_number(f"√{p}") for p in _PRIMES[:8])


def test_the_issue_s_slow_reflection_is_refused_in_one_line_at_once():
    ray = "(√2+√3+√5+√7, √11+√13+√17, √19+√23+√29) + t(-√31-√37-√41, -√43-√47-√53, -√59-√61-√67)"
    sphere = "(x - √71)^2 + (y + √79)^2 + (z - √89)^2 = 1000000"
    start = time.process_time()
    result = runner.invoke(
        app,
        ["reflect", "--ray", ray, "--sphere", sphere, "--mode", "float"],
        catch_exceptions=False,
    )
    assert time.process_time() - start < 1.0
    assert result.exit_code == 2
    assert result.output == (
        "raysolve: error: --ray: this input has more than 6 different square roots (the 7th is "
        "at column 23); exact working with so many takes too long (raise RAYSOLVE_SURD_LIMIT to "
        "allow more)\n"
    )


# ----- pictures ---------------------------------------------------------------------------------


def _scene(objects: int, bounces: int) -> SimpleNamespace:
    return SimpleNamespace(primitives=[None] * objects, max_bounces=bounces)


def test_a_picture_within_the_bounds_is_allowed():
    check_render(_scene(5, 4), (320, 240))
    check_render(_scene(4, 4), (2048, 1536))


@pytest.mark.parametrize(
    ("objects", "bounces", "size", "message"),
    [
        (
            1,
            0,
            (4096, 4096),
            "a 4096x4096 picture has 16,777,216 pixels; raysolve draws at most 4,194,304 "
            "(2048x2048): choose a smaller --size",
        ),
        (
            100,
            64,
            (320, 240),
            "drawing 320x240 pixels with 100 objects and max_bounces = 64 is 499,200,000 ray "
            "tests, more than the 100,000,000 allowed: choose a smaller --size or fewer bounces "
            "(or raise RAYSOLVE_RENDER_LIMIT)",
        ),
    ],
)
def test_a_picture_too_big_is_refused_with_its_own_message(objects, bounces, size, message):
    with pytest.raises(LimitError) as info:
        check_render(_scene(objects, bounces), size)
    assert str(info.value) == message


def test_the_render_limit_can_be_raised(monkeypatch):
    monkeypatch.setenv("RAYSOLVE_RENDER_LIMIT", "1e9")
    check_render(_scene(100, 64), (320, 240))
