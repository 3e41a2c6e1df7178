"""Text with t in it that restricts nothing (the tester's W1a): 'Give t to 2 d.p.', 'Is t
positive?', 'The answer is at t = 1', working that substitutes into the ray. The ray is solved;
a real bound on t ('for t between 0 and 1', 'until t = 3', 't in [0, 5]') is still refused."""

import pytest
from typer.testing import CliRunner

from solver.api import solve_text
from solver.cli.app import app
from solver.core.vector import Vec3
from solver.parse.question import read_question

runner = CliRunner()
T_BOUND = "raysolve cannot restrict t, and solving without it would answer another question"


@pytest.mark.parametrize(
    ("question", "t", "point"),
    [
        (
            "Where does the ray P = (1, 2, 3) + t(1, 0, -1) meet the plane z = 0? "
            "(Give t to 2 d.p.)",
            3,
            Vec3(4, 2, 0),
        ),
        (
            "Where does the ray P = (1,1,1) + t(2,0,0) hit the plane x = -3? Is t positive?",
            -2,
            Vec3(-3, 1, 1),
        ),
        (
            "Where does the ray P = (0, 5, 0) + t(1, -1, 0) meet the plane y = 0? Substitute "
            "into y = 5 − t.",
            5,
            Vec3(5, 0, 0),
        ),
        (
            "Where does the ray P = (1,1,1) + t(2,0,0) hit the plane x = -3? Say what t is.",
            -2,
            Vec3(-3, 1, 1),
        ),
        (
            "The ray P = (1, 2, 0) + t(1, 0, -2) hits the plane z = -4. Where? (Take x = 1 + t.)",
            2,
            Vec3(3, 2, -4),
        ),
        (
            "Where does the ray P = P₀ + t·v with P₀ = (1,0,0) and v = (1,0,−2) meet the plane "
            "z = -4?",
            2,
            Vec3(3, 0, -4),
        ),
    ],
)
def test_t_that_restricts_nothing_is_no_bound(question, t, point):
    reading = read_question(question)
    hit = solve_text(reading.kind, **reading.inputs).result.crossings.items[0]
    assert (hit.t, hit.point) == (t, point)


def test_a_stated_answer_in_t_is_no_bound():
    question = (
        "Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the sphere x² + y² + z² = 5. "
        "The answer is at t = 1."
    )
    reading = read_question(question)
    points = [c.point for c in solve_text(reading.kind, **reading.inputs).result.crossings.items]
    assert points == [Vec3(-2, 1, 0), Vec3(-1, 2, 0)]


@pytest.mark.parametrize(
    ("question", "words"),
    [
        (
            "Where does the ray (0,0,5)+t(0,0,-1) meet z = 0 for t between 0 and 1?",
            "for t between 0 and 1",
        ),
        ("Where does the ray (0,0,5)+t(0,0,-1) meet the plane z = 0 until t = 3?", "until t = 3"),
        (
            "Where does the ray (0,0,5)+t(0,0,-1) meet the plane z = 0 for t in [0, 5]?",
            "for t in [0, 5]",
        ),
        (
            "Where does the ray (0,0,5)+t(0,0,-1) meet the plane z = 0 where t is negative?",
            "where t",
        ),
        ("Where does the ray (0,0,5)+t(0,0,-1) meet the plane z = 0 if t = 2?", "t = 2"),
        (
            "Where does the ray (0,0,5)+t(0,0,-1) meet the plane z = 0 with 1 ≤ t ≤ 2?",
            "with 1 ≤ t ≤ 2",
        ),
    ],
)
def test_a_real_bound_on_t_is_still_refused(question, words):
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 2
    assert result.stderr == f"raysolve: error: cannot read '{words}': {T_BOUND}\n"
