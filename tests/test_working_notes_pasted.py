"""The notes' own worked solutions, pasted as the notes' Markdown/LaTeX has them (for every
catalogue example and exercise, the solution part of tests/data/notes/worked.toml, which
tests/test_question_worked.py holds to ../shared/notes/ray-tracing-notes.md), are read
line by line as a working: Markdown emphasis (``**towards the light**``), LaTeX's aligned
rows (each row a step, ``&= …`` rows one chain), ``\\|v\\|^2``, a fraction of a vector, the
notes' ``$ .`` and 'i.e.,' lines, a sentence with several inline maths pieces (a full stop
ends a clause: "n = (0, 1, 0) … . The vector L … the light source" gives n no role), and
"the z-value of the direction v = −0·5" (v's z-component, which is −0·5). Each verdict is
pinned; every wrong line is one of the notes' errata (``raysolve exercise show ID``):
box-example-2 v = (0.5, 1, 1) for (0.5, 1, −1) and 'z = −3' for z = 0 (both on its first
line); reflect-sphere-example-2 P(4·85) worked out from the cut-short root (line 23), the
start and the hit swapped (line 25), n = (−2, −2, 7)/‖v‖ (line 37) and R = (−0·379, −0·379,
−0·141) (line 45), so its final R is not right. Its t = 4·85 (line 21) is 34/7 cut short,
which the default rule allows (noted, and kept exact after)."""

import tomllib
from pathlib import Path

import pytest

from solver.check.working.api import check_exercise_working

HERE = Path(__file__).parent
QUESTIONS = tomllib.loads((HERE / "data/notes/questions.toml").read_text("utf-8"))
WORKED = tomllib.loads((HERE / "data/notes/worked.toml").read_text("utf-8"))


def worked_solution(exercise_id: str) -> str:
    """The notes' solution as worked.toml holds it: its text after the question."""
    text, question = WORKED[exercise_id], QUESTIONS[exercise_id]
    return text[text.index(question) + len(question) :]


F, N, W = "follows", "note", "wrong"
REFLECT_SPHERE = [N, F, N, F, N, F, N, F, F, F, F, F, F, N, F, N, F, N, F, N, F]
#: every catalogue example and exercise: the verdict of each line of its solution, its score
EVERY = {
    "plane-example": ([F, N, F, N, F, F, F, F], 1),
    "box-example-1": ([F, F, F, F, F, F, F, F], 1),
    "box-example-2": ([W, F, F, F, F], 1),  # v = (0.5, 1, 1), 'z = −3': errata
    "box-exercise": ([F], 1),  # (1, 0, −1) at t = 7 'is outside the box': no hit claimed
    "sphere-example": ([F, F, F, F, F, F], 1),
    "sphere-exercise-i": ([N, F], 1),
    "sphere-exercise-ii": ([N, F], 1),
    "sphere-exercise-iii": ([N, F], 1),
    "reflect-example": ([F, F, N, F, N, F, N, F, F], 1),  # 'has normal vector n = (0, 1, 0)'
    "reflect-exercise": ([N, F], 1),
    "normal-example-1": ([F, F], 1),
    "normal-example-2": ([F, F, N], 1),
    "reflect-sphere-example-1": (REFLECT_SPHERE, 1),
    # lines 23, 25, 37 and 45 are the notes' errata (P(4·85), the start and the hit swapped,
    # n over ‖v‖, R's y-component): the final R is the misprinted one
    "reflect-sphere-example-2": (
        [N, F, N, F, N, F, N, F, F, W, W, F, F, N, F, N, W, N, F, N, W],
        0,
    ),
}
#: the exercises the notes print no solution for
UNSOLVED = {"plane-exercise-1", "plane-exercise-2"}


def test_every_catalogue_exercise_is_listed():
    assert set(WORKED) == set(EVERY) | UNSOLVED
    assert all(not worked_solution(k).strip() for k in UNSOLVED)


@pytest.mark.parametrize("exercise_id", sorted(EVERY))
def test_every_worked_solution_is_judged_truly(exercise_id):
    verdicts, score = EVERY[exercise_id]
    report = check_exercise_working(exercise_id, worked_solution(exercise_id))
    assert [line.verdict for line in report.lines] == verdicts
    assert report.answer.score == score


WHY = [
    (
        "reflect-example",
        3,
        "This is the equation of the plane, y = 4.",
    ),
    ("box-exercise", 3, "Right: this is true of the problem."),
    ("sphere-example", 5, "Right: this is true of the problem."),
    ("box-example-1", 15, "Right: this is true of the problem."),
    (
        "reflect-sphere-example-2",
        25,
        "The ray starts at P₀ = (2, 10, 15); (-2, -2, 7) is where it meets the sphere. "
        "(2, 10, 15) is the ray's start, not a point on the sphere: the ray meets (−2, −2, 7) "
        "first.",
    ),
]


@pytest.mark.parametrize(("exercise_id", "number", "why"), WHY)
def test_the_sentence_of_a_line_once_misjudged(exercise_id, number, why):
    report = check_exercise_working(exercise_id, worked_solution(exercise_id))
    line = next(line for line in report.lines if line.line == number)
    assert line.why() == why
