"""An answer that starts with '-' reads as an option to the command line: the one line says how
to give it (the options first, then --), and given so it is marked."""

import subprocess
import sys

import pytest


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "solver", *args], capture_output=True, text=True, timeout=120
    )


@pytest.mark.parametrize(
    ("exercise", "answer"),
    [("sphere-example", "-2, 1, 0, -1, 2, 0"), ("reflect-example", "-1/√6, 1, 2")],
)
def test_a_negative_answer_says_how_to_give_it(exercise, answer):
    done = run("check", exercise, answer, "--plain")
    assert done.returncode == 2
    assert done.stdout == ""
    assert done.stderr == (
        f"raysolve: error: '{answer}' starts with '-', so it reads as an option: give the options "
        f"first and -- before it (python -m solver check [OPTIONS] {exercise} -- "
        f"'{answer}'), or write its minus as −\n"
    )


def test_a_negative_answer_after_the_options_and_two_dashes_is_marked():
    done = run("check", "--plain", "sphere-example", "--", "-2, 1, 0, -1, 2, 0")
    assert (done.returncode, done.stdout) == (0, "Right: (-2, 1, 0) and (-1, 2, 0).\n")


def test_an_unknown_option_is_still_named_as_one():
    done = run("check", "plane-example", "--plian", "x")
    assert done.returncode == 2
    assert done.stderr.startswith("raysolve: error: No such option: --plian")
