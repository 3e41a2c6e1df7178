"""The notes' own worked solutions, pasted as the notes' Markdown/LaTeX has them (cut from
../shared/notes/ray-tracing-notes.md: from the end of each example's question, as
tests/data/notes/questions.toml holds it, to the next example or heading), are read line by
line as a working: Markdown emphasis (``**towards the light**``), LaTeX's aligned rows (each row
a step, ``&= …`` rows one chain), ``\\|v\\|^2``, a fraction of a vector, the notes' ``$ .`` and
'i.e.,' lines. Each verdict is pinned; the two wrong lines are the notes' own slips (box-example-1
writes v = −0·5 for its z-component, box-example-2 v = (0.5, 1, 1) for (0.5, 1, −1), its erratum).
Not yet right, so not pinned: §1.3's prose line holding the general quadratic (unread here),
reflect-example's 'the plane y = 4 has normal vector n = (0, 1, 0)' (taken as a point P), and
box-exercise's '(1, 0, −1), when t = 7, which is outside the box' (taken as a hit)."""

import re
import tomllib
from pathlib import Path

import pytest

from solver.check.working.api import check_exercise_working

HERE = Path(__file__).parent
QUESTIONS = tomllib.loads((HERE / "data/notes/questions.toml").read_text("utf-8"))


def _notes() -> str | None:
    for up in HERE.resolve().parents[1:4]:
        notes = up / "shared/notes/ray-tracing-notes.md"
        if notes.exists():
            return notes.read_text("utf-8")
    return None


NOTES = _notes()


def solution(exercise_id: str) -> str:
    question = QUESTIONS[exercise_id]
    start = NOTES.index(question) + len(question)
    end = re.search(r"\n(\*\*(Example|Exercise)\*\*|#)", NOTES[start:])
    return NOTES[start : start + end.start()] if end else NOTES[start:]


F, N, W, U = "follows", "note", "wrong", "unread"


@pytest.mark.skipif(NOTES is None, reason="the course's notes are not beside the project")
@pytest.mark.parametrize(
    ("exercise_id", "verdicts", "score"),
    [
        ("plane-example", [F, N, F, N, F, F, F, F], 1),
        ("box-example-1", [F, F, F, F, F, F, F, W], 1),
        ("box-example-2", [W, F, F, F, F], 1),
        ("sphere-example", [U, F, F, F, F, F], 1),
        (
            "reflect-sphere-example-1",
            [N, F, N, F, N, F, N, F, F, F, F, F, F, N, F, N, F, N, F, N, F],
            1,
        ),
    ],
)
def test_the_notes_worked_solution_is_read_as_a_working(exercise_id, verdicts, score):
    report = check_exercise_working(exercise_id, solution(exercise_id))
    assert [line.verdict for line in report.lines] == verdicts
    assert report.answer.score == score
