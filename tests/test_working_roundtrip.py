"""The one reader reads what raysolve itself prints: every exercise's working, copied from
``raysolve exercise show`` line for line (its maths lines, in the terminal's characters and in
``--plain`` ASCII), is a right working to the working checker — every line follows (or is a
note), none is unread, and the answer it ends with is right. A student who copies the tool's
steps is never told a step of them is wrong or unreadable."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from solver import catalogue, practice
from solver.check.working import check_exercise_working
from solver.cli.app import app

IDS = sorted(catalogue.catalogue())


def printed_working(exercise: str, *style: str) -> str:
    """The printed working, every line of it (its sentences unwrapped, its maths lines without
    the decimals beside them), after the question and before the errata panel."""
    env = {"NO_COLOR": "1", "COLUMNS": "400"}
    out = CliRunner().invoke(app, ["exercise", "show", exercise, *style], env=env)
    assert out.exit_code == 0, out.output
    return working_lines(out.output.split("\n\n", 2)[2])  # after the title and the question


def working_lines(body: str) -> str:
    """Printed output as a student copies it: each line stripped, without the decimals beside
    its maths, up to the errata panel (its top edge: what the notes print, not the working)."""
    lines = []
    for line in body.splitlines():
        if line.lstrip().startswith(("╭", "+-")):
            break
        for mark in ("   ≈", "   ~"):
            line = line.split(mark)[0]
        lines.append(line.strip())
    return "\n".join(lines)


@pytest.mark.parametrize("style", [(), ("--plain",)], ids=["unicode", "plain"])
@pytest.mark.parametrize("exercise", IDS)
def test_the_printed_working_is_a_right_working(exercise, style):
    text = printed_working(exercise, *style)
    checked = check_exercise_working(exercise, text)
    bad = [
        (c.line, c.text, c.verdict, c.why())
        for c in checked.lines
        if c.verdict not in ("follows", "note")
    ]
    assert bad == []
    assert checked.answer is not None, checked.answer_error
    assert checked.answer.correct, (checked.answer_text, checked.answer.status)


#: generated problems of every kind practice makes (a cylinder's working with its w⊥,
#: (P − A)·u and caps, a triangle's with n = (B − A) × (C − A) and AB = 64 ≥ 0 among them)
PRACTICE = [
    practice.problem(kind, level, 7, index).id
    for kind in practice.KINDS
    for level in ("easy", "notes", "hard")
    for index in (1, 2, 3)
]


@pytest.mark.parametrize("style", [(), ("--plain",)], ids=["unicode", "plain"])
@pytest.mark.parametrize("problem", PRACTICE)
def test_a_practice_problems_printed_working_is_a_right_working(problem, style):
    test_the_printed_working_is_a_right_working(problem, style)
