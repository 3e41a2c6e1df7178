"""One judge (issue #21): the same number gets one verdict from ``raysolve check`` and from
``--working``. For every catalogue exercise and a practice problem of every practice kind and
level, the right answer as ``check`` prints it is bent mechanically into wrong variants (every
number rounded to 1, 2 or 3 places, each alone to 2, cut short, off in its last digit; a
coordinate's sign flipped; t negated; the side swapped; the points swapped; a point dropped).
Each variant is marked by ``check`` and, as the last line of the exercise's own right working
(the tutor's bottom-out lines, minus the last), by ``--working``: the working's answer gets
check's score and codes, and its last line is ✗ exactly when check marks a part it gives wrong
(a part it leaves out makes the score below full, not the line wrong: a working may stop
short)."""

from __future__ import annotations

from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal
from functools import cache

import pytest
import sympy as sp
from tutor_support import hinted_lines, problem_ids

from solver.api import Tutor
from solver.check import check_exercise, expected_text, parse_answer
from solver.check.working import check_exercise_working, check_working
from solver.check.working.api import marked_wrong
from solver.tutor.judge import TutorError

SIDES = {"it hits from behind": "it hits the front", "it hits the front": "it hits from behind"}


@cache
def _right(exercise: str) -> tuple[tuple[str, ...], str]:
    """The exercise's own right working (the tutor's bottom-out lines) and its right answer as
    ``check`` prints it."""
    lines, _ = hinted_lines(exercise)
    shown = expected_text(check_exercise(exercise, "no intersection"))
    return tuple(lines), shown


def _decimal(value: sp.Expr, places: int, how: str) -> str:
    exact = Decimal(repr(float(value)))
    return str(exact.quantize(Decimal(1).scaleb(-places), rounding=how)).replace("-", "−")


def _numbers(answer) -> list:
    """Every coordinate and t of the answer, in the order written: (piece, index, Written)."""
    return [
        (p, i, w)
        for p in answer.pieces
        if p.kind in ("point", "number")
        for i, w in enumerate(p.comps)
    ]


def _rewrite(answer, texts: dict) -> str:
    """The answer's text with each piece in ``texts`` (piece → its new text) put in its place."""
    out, text = [], answer.text
    at = 0
    for p in sorted(texts, key=lambda p: p.column):
        out.append(text[at : p.column])
        out.append(texts[p])
        at = p.column + len(p.text)
    out.append(text[at:])
    return "".join(out)


def _written(piece, comps: list[str]) -> str:
    if piece.kind == "point":
        return "(" + ", ".join(comps) + ")"
    return comps[0]


def _with_numbers(answer, change) -> str | None:
    """The answer with each number ``w`` written as ``change(w)`` (None: as it is)."""
    texts = {}
    for p in (p for p in answer.pieces if p.kind in ("point", "number")):
        comps = [change(w) for w in p.comps]
        if any(c is not None for c in comps):
            texts[p] = _written(p, [c or w.text for c, w in zip(comps, p.comps, strict=True)])
    return _rewrite(answer, texts) if texts else None


def _inexact(w) -> bool:
    return not isinstance(w.value, (int, sp.Integer))


def _negated(text: str) -> str:
    text = text.replace("-", "−")
    return text[1:] if text.startswith("−") else "−" + text


def variants(shown: str) -> list[str]:
    """The wrong answers made from the right one, mechanically."""
    answer = parse_answer(shown)
    out: list[str | None] = []
    for places in (1, 2, 3):
        out.append(
            _with_numbers(
                answer,
                lambda w, k=places: _decimal(w.value, k, ROUND_HALF_UP) if _inexact(w) else None,
            )
        )
    out.append(
        _with_numbers(answer, lambda w: _decimal(w.value, 2, ROUND_DOWN) if _inexact(w) else None)
    )
    for _, _, alone in (n for n in _numbers(answer) if _inexact(n[2])):  # one number rounded
        out.append(
            _with_numbers(
                answer, lambda w, a=alone: _decimal(w.value, 2, ROUND_HALF_UP) if w is a else None
            )
        )
    first = next((w for _, _, w in _numbers(answer) if _inexact(w)), None)

    def last_digit(w):
        if not _inexact(w):
            return None
        text = _decimal(w.value, 3, ROUND_HALF_UP)
        if w is not first:
            return text
        digit = (int(text[-1]) + 1) % 10
        return text[:-1] + str(digit)

    out.append(_with_numbers(answer, last_digit) if first is not None else None)
    points = [p for p in answer.pieces if p.kind == "point"]
    coords = [(p, i, w) for p in points[:1] for i, w in enumerate(p.comps) if w.value != 0]
    if coords:
        flip = coords[0][2]
        out.append(_with_numbers(answer, lambda w: _negated(w.text) if w is flip else None))
    ts = [p for p in answer.pieces if p.kind == "number" and p.label == "t" and p.value != 0]
    if ts:
        out.append(_rewrite(answer, {ts[0]: _negated(ts[0].text)}))
    for side, other in SIDES.items():
        if side in shown:
            out.append(shown.replace(side, other))
    if len(points) == 2:
        a, b = points
        out.append(_rewrite(answer, {a: b.text, b: a.text}))
        end = b.column + len(b.text)
        cut = a.column + len(a.text)
        out.append(shown[:cut] + shown[end:])
    return [v for v in dict.fromkeys(out) if v is not None and v != shown]


def _cases() -> list[tuple[str, str]]:
    return [(ex, v) for ex in problem_ids() for v in variants(_right(ex)[1])]


CASES = _cases()


def test_the_harness_compares_enough_variants():
    assert len(CASES) == 213


@pytest.mark.parametrize(("exercise", "variant"), CASES)
def test_check_and_the_working_give_one_verdict(exercise, variant):
    lines, _ = _right(exercise)
    check = check_exercise(exercise, variant)
    working = check_exercise_working(exercise, "\n".join([*lines[:-1], variant]))
    assert working.answer is not None, working.answer_error
    last = working.lines[-1]
    assert (working.answer.score, working.answer.codes) == (check.score, check.codes)
    assert (last.verdict == "wrong") == marked_wrong(check), (last.verdict, last.why())


@pytest.mark.parametrize(
    "line", ["n = (0, 3, 4), unit normal (0, 3/5, 4/5)", "unit normal (0, 0.6, 0.8)"]
)
def test_a_vector_called_the_unit_normal_is_n_not_a_point(line):
    """'unit normal (…)' names n: the line judge read the vector as P and marked it wrong."""
    check = check_exercise_working("normal-example-2", f"n = P − C = (0, 3, 4)\n{line}")
    assert [c.verdict for c in check.lines] == ["follows", "follows"]
    assert check.answer.score == 1


@pytest.mark.parametrize("point", ["P = (1 + 0.667, 0, -1.33)", "(1 + 0.6, 0, −4/3)"])
def test_a_brackets_sum_of_decimals_is_the_number_it_is_worth_in_a_line_as_in_check(point):
    """1 + 0.667 and 1 + 0.6 are not 5/3 (check: a point from a rounded t, a wrong x); a line
    of working took each to the places of its decimal and let it follow."""
    text = f"(1 + t) + 2(0) − (−2t) − 3 = 0\n3t = 2\nt = 2/3\n{point}\nso it hits from behind"
    check = check_exercise_working("plane-example", text)
    assert [c.verdict for c in check.lines] == ["follows"] * 3 + ["wrong", "follows"]
    assert check.lines[3].mistakes == ["coordinate"]
    assert check_exercise("plane-example", f"{point}, behind").score == sp.Rational(1, 2)


def test_a_hint_request_is_the_hint_in_the_library_as_in_the_cli():
    """Tutor.answer("Hint?") judged "Hint?" as a line of working, while ``raysolve tutor``
    reads it as the hint command: now both give the next hint, and a line of working after it
    is judged as before."""
    from typer.testing import CliRunner

    from solver.cli.app import app

    library = Tutor("plane-example")
    asked = library.answer("Hint?")
    assert asked == Tutor("plane-example").hint()
    assert asked.level == "pointing"
    assert library.answer("I'm stuck").level == "teaching"
    assert library.answer("x = 1 + t").verdict == "follows"
    with pytest.raises(TutorError) as err:
        library.answer("why?")
    assert str(err.value).startswith('"why" asks the tutor for something')
    result = CliRunner().invoke(app, ["tutor", "plane-example", "--plain"], input="Hint?\nquit\n")
    assert result.exit_code == 1
    assert asked.text in " ".join(result.output.split())


@pytest.mark.parametrize(
    ("text", "verdict"),
    [("9 = 1", "follows"), ("0 = -8", "follows"), ("8 = 1", "wrong"), ("1 = 0", "wrong")],
)
def test_a_parallel_rays_equation_of_numbers_is_right_only_with_its_own_numbers(text, verdict):
    """(3, −1, 0) + t(0, 1, 0) runs along the axis of a radius-1 cylinder: x² + z² = 1 reads
    9 = 1 (8 = 0). Any false equation of numbers used to follow, 8 = 1 and 1 = 0 too."""
    from solver import api

    solution = api.solve_text(
        "cylinder", ray="(3,-1,0)+t(0,1,0)", cylinder="from (0, 0, 0) to (0, 2, 0) radius 1"
    )
    line = check_working(solution, text).lines[0]
    assert line.verdict == verdict
    if verdict == "wrong":
        assert line.why() == (
            f"{text} is not the equation this ray gives: with its own numbers the t terms "
            "cancel and it reads 8 = 0, which no t satisfies."
        )


def test_a_slab_crossing_off_the_box_is_no_point_of_the_answer():
    """practice-box-notes-s7-1 touches the box at (1, −8, 0) (t_in = t_out = 2); a working may
    state P(14) = (1, −20, 6), where the line leaves the z slab off the box. A last line
    '(1, −8, 0)' was marked as the built 'enters (1, −20, 6), leaves (1, −8, 0)'."""
    text = "P(t) = (1, −6 − t, −1 + t/2)\nt_in = 2\nt_out = 2\nP(14) = (1, −20, 6)\n"
    check = check_exercise_working("practice-box-notes-s7-1", text + "(1, −8, 0)")
    assert (check.answer_text, check.answer.score, check.exit_code) == ("(1, −8, 0)", 1, 0)
    wrong = check_exercise_working("practice-box-notes-s7-1", text + "(−1, −8, 0)")
    assert wrong.answer.codes == check_exercise("practice-box-notes-s7-1", "(−1, −8, 0)").codes
