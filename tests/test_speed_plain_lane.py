"""The reading lane for plain answers (points in brackets and at most one side, in plain ASCII:
:func:`solver.parse.answer.byparts.plain_pieces`) held to the whole grammar: for a generated set
of answers, those it takes and those it must leave to the grammar, the same Answer (or the same
error), and a batch of them the same report and the same verdicts."""

from __future__ import annotations

import random

import pytest

from solver.classwork.batch import report_csv, report_json, run_batch
from solver.errors import ParseError
from solver.parse.answer import byparts, grammar
from solver.parse.answer.grammar import hint, parse_answer

KINDS = ("plane", "sphere", "box", "reflect", "normal", "reflect-sphere")

#: answers the lane must leave to the grammar (each a step it skips would change)
REFUSED = [
    "(5/3, 0, -4/3), behind, front",  # both sides: refused by the grammar
    "(5/3, 0, -4/3), behind since n.v > 0",  # a reason
    "(5/3, 0, -4/3) n.v = 3 so behind",  # working
    "(5, 11, -3) outside the box",
    "t = 2/3, behind",
    "x = 5/3, y = 0, z = -4/3, behind",
    "5/3, 0, -4/3, behind",  # a bare point: numbers
    "(1, 2, 3)\t, behind",  # a tab
    "(1, 2, 3); (4, 5, 6)",
    "(1, 2, 3) +- 1",
    "no intersection",
    "misses",
    "enters (5, 4, 3) leaves (2, 1, 0)",
    "first (1, 2, 3), (4, 5, 6)",
    "R = (1, 2, 3)",
    "(1, 2, 3), (4, 5, 6), touches",
    "(1 2 3)",
    "(16,5, 0, 0)",
    "(1, 2, 3) on the side",
    "(1/sqrt(6), -1/sqrt(6), 2/sqrt(6))",  # a name in a bracket: the grammar's rewrites
    "(2, 1, 0) on z = 0",
    "the origin, behind",
    "(0.5.5, 1, 1)",
    "(1, 2)",
    "(a, b, c)",
    "",
    "  ",
]
#: answers of the lane's shapes at its edges: a side alone, the side first, a repeated side
TAKEN = ["behind", "front (1, 2, 3)", "(1, 2, 3), behind, behind", "(1,2,3)behind", "(-0, 0, 0)"]


def _number(rng: random.Random) -> str:
    whole = rng.choice(["0", "1", "2", "5", "12", "-1", "-0", "-4", "7"])
    form = rng.random()
    if form < 0.3:
        return whole
    if form < 0.5:
        return f"{whole}/{rng.choice(['3', '2', '6', '10', '19'])}"
    digits = "".join(rng.choice("0123456789") for _ in range(rng.randint(1, 9)))
    return f"{whole}.{digits}"


def _gap(rng: random.Random) -> str:
    return rng.choice(["", " ", " ", "  ", "   "])


def _point(rng: random.Random) -> str:
    inner = ",".join(_gap(rng) + _number(rng) + _gap(rng) for _ in range(3))
    return f"({inner})"


def generated(n: int, seed: int = 24) -> list[str]:
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        points = [_point(rng) for _ in range(rng.choice([1, 1, 2, 2, 3]))]
        text = rng.choice([",", ", ", " ,", "  , "]).join(points)
        if rng.random() < 0.5:
            side = rng.choice(["behind", "front", "back", "the front", "from behind", "Behind"])
            text += rng.choice([",", ", ", " ", ""]) + side
        if rng.random() < 0.1:
            text = _gap(rng) + text + _gap(rng)
        out.append(text)
    return out


def _full(text: str, how: str):
    """The whole grammar's reading (the lane off), or its error's message and column."""
    real = grammar.plain_pieces
    grammar.plain_pieces = lambda text, how: None
    try:
        return _read(text, how)
    finally:
        grammar.plain_pieces = real


def _read(text: str, how: str):
    try:
        return parse_answer(text, how)
    except ParseError as err:
        return ("error", err.message, err.column, str(err))


@pytest.mark.parametrize("kind", KINDS)
def test_the_lane_reads_as_the_grammar_does(kind):
    how = hint(kind)
    texts = generated(400, seed=len(kind)) + TAKEN + REFUSED
    taken = 0
    for text in texts:
        taken += byparts.plain_pieces(text, how) is not None
        assert _read(text, how) == _full(text, how), text
    assert taken >= 300  # the lane is used: the generated answers are its shapes


def test_the_lane_leaves_what_it_must_to_the_grammar():
    how = hint("plane")
    for text in REFUSED:
        assert byparts.plain_pieces(text, how) is None, text
    for text in TAKEN:
        assert byparts.plain_pieces(text, how) is not None, text


def test_a_batch_through_the_lane_reports_what_the_grammar_gives(monkeypatch):
    rng = random.Random(5)
    exercises = ["plane-example", "sphere-example", "box-exercise", "reflect-example"]
    lines = ["student,exercise,answer"]
    for i, text in enumerate(generated(300, seed=9) + REFUSED):
        lines.append(f's{i},{rng.choice(exercises)},"{text}"')
    lines.append('z,plane-example,"(5/3, 0, -4/3), behind"')
    csv_text = "\n".join(lines) + "\n"
    lane = run_batch(csv_text)
    monkeypatch.setattr(grammar, "plain_pieces", lambda text, how: None)
    full = run_batch(csv_text)
    assert report_csv(lane) == report_csv(full)
    assert report_json(lane) == report_json(full)
    assert [r.verdict for r in lane.rows] == [r.verdict for r in full.rows]
    assert [repr(r.verdict) for r in lane.rows] == [repr(r.verdict) for r in full.rows]
