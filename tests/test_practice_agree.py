"""A practice key never contradicts itself: its one-line answer, its ``status`` and the checker's
verdict of the key's own answer say the same thing, for every kind, level and many seeds."""

from __future__ import annotations

import re

import pytest

from solver.check import check_exercise
from solver.practice import KINDS, LEVELS, practice_set
from solver.practice.summary import answer_text

SEEDS = range(12)
MISS_WORDS = re.compile(r"\b(misses|never (meets|reaches))\b")
MISSES = ("miss", "parallel")


def typed(answer: dict[str, str]) -> str:
    """The key's parts as a student would type them (by part name, never by kind)."""
    status = answer.get("status")
    if status in MISSES:
        return "no intersection"
    if status == "contained":
        return "the line lies in the plane"
    if "reflected" in answer:
        hit = answer.get("first")
        r = f"R = {answer['reflected']}"
        return f"hits at {hit}, {r}" if hit else r
    if status == "touch":
        return answer["entry"]
    if "entry" in answer:
        return f"enters {answer['entry']} leaves {answer['exit']}"
    if "side" in answer:
        return f"{answer['point']}, {answer['side']}"
    if "points" in answer:
        return answer["points"]
    raise AssertionError(f"no typed form for {answer}")


def _problems():
    for kind in KINDS:
        for level in LEVELS:
            for seed in SEEDS:
                yield from practice_set(kind, level, seed, 3)


@pytest.mark.parametrize("kind", KINDS)
def test_sentence_status_and_check_agree(kind: str) -> None:
    seen = 0
    for level in LEVELS:
        for seed in SEEDS:
            for ex in practice_set(kind, level, seed, 3):
                sentence = answer_text(ex.solve())
                says_miss = bool(MISS_WORDS.search(sentence))
                status = ex.answer.get("status")
                assert says_miss == (status in MISSES), (ex.id, sentence, ex.answer)
                if says_miss:  # the key keeps no entry, exit or side the ray never reaches
                    assert not {"entry", "exit", "side", "entry_t", "exit_t"} & set(ex.answer)
                verdict = check_exercise(ex.id, typed(ex.answer))
                assert verdict.status == "right", (ex.id, typed(ex.answer), verdict.expected)
                seen += 1
    assert seen == len(LEVELS) * len(SEEDS) * 3


def test_the_box_behind_the_start_is_a_miss_everywhere() -> None:
    """The issue's case: problem 4 of hard box seed 202, the box behind the ray's start."""
    from solver.practice import lookup

    ex = lookup("practice-box-hard-s202-4")
    assert answer_text(ex.solve(), "ascii") == (
        "Answer: the line is inside the box from t = -6 to t = -3, behind the ray's start, "
        "so the ray misses the box."
    )
    assert ex.answer == {"status": "miss"}
    assert check_exercise(ex.id, "no intersection").status == "right"
