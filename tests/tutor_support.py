"""What the tests of the tutor's own lines share: the problems they run over (the catalogue and
one practice problem of every kind and level, seed 7) and the lines the tutor's bottom-out hints
give, asked for until the session ends."""

from __future__ import annotations

from solver import catalogue
from solver.api import Tutor
from solver.practice import practice_set
from solver.practice.ids import LEVELS, kinds

#: more hints than any problem's plan has lines (a session that never ends fails, not hangs)
MOST_HINTS = 600


def problem_ids() -> list[str]:
    practice = [
        p.id for k in kinds() for lv in LEVELS for p in practice_set(k, lv, seed=7, count=1)
    ]
    return [*catalogue.catalogue(), *practice]


def hinted_lines(exercise: str) -> tuple[list[str], Tutor]:
    """The lines the tutor's bottom-out hints give, asking for hints until the session ends."""
    tutor = Tutor(exercise)
    lines = []
    for _ in range(MOST_HINTS):
        if tutor.done:
            break
        hint = tutor.hint()
        if hint.line:
            lines.append(hint.line)
    return lines, tutor
