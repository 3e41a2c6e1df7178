"""One number rule: a decimal in a line of working is the answer reader's ``Written`` and is judged
by the answer checker's own functions, so under every course rule it gets the verdict it gets as
an answer; and the polynomials in t the working compares are the core's."""

from __future__ import annotations

import pytest
import sympy as sp

from solver.check import check_exercise, sentences
from solver.check.settings import Course
from solver.check.working import check_exercise_working
from solver.core.exact import T, coefficients, degree, equivalent, proportional, real_roots, same
from solver.core.vector import Vec3
from solver.parse.answer import parse_answer
from solver.parse.working import places_of, read_line, written_at

ABSOLUTE = Course(numbers={"rule": "absolute", "tolerance": 0.05})
PLACES = Course(numbers={"rule": "places", "at_least": 2})
ROUNDED_PLACES = Course(numbers={"rule": "places", "at_least": 2, "truncation": False})
START = "x = 1 + t, y = 0, z = -2t\n(1 + t) + 2(0) - (-2t) - 3 = 0\n3t = 2\nt = 2/3\n"
RIGHT = "Right: this is true of the problem."
WITHIN = "({}, 0, -4/3) is within the tolerance of the exact value (5/3, 0, −4/3), so it counts."
OFF = (
    "1.6 is 0.067 from 5/3 ≈ 1.667, more than the tolerance allows (±0.050): give more digits, "
    "or the exact value."
)
CUT_ALLOWED = (
    "(1.66, 0, -4/3) is (5/3, 0, −4/3) ≈ (1.667, 0, −1.333) cut short at its last digit, which "
    "the rule in force allows, so it counts; the exact value is (5/3, 0, −4/3)."
)
FEW = (
    "{} has too few decimal places: the rule asks for at least 2. It is right to the digits "
    "written, so give {}, or the exact value {}."
)
CUT_LINE = (
    "1.66 is 5/3 ≈ 1.667 cut short rather than rounded, and the rule in force asks for rounding: "
    "rounded at the same digit it is 1.67."
)
CUT_ANSWER = (
    "(1.66, 0, -4/3) is (5/3, 0, −4/3) ≈ (1.667, 0, −1.333) cut short rather than rounded, and "
    "the rule in force asks for rounding: rounded at the same digit it is (1.67, 0, -4/3)."
)


@pytest.mark.parametrize(
    ("course", "x", "line_why", "answer_says"),
    [
        (ABSOLUTE, "1.66", RIGHT, WITHIN.format("1.66")),
        (ABSOLUTE, "1.7", RIGHT, WITHIN.format("1.7")),
        (ABSOLUTE, "1.6", OFF, OFF),  # the same sentence, word for word
        (ABSOLUTE, "33/20", RIGHT, WITHIN.format("33/20")),  # an exact form within the rule
        (PLACES, "1.66", RIGHT, CUT_ALLOWED),
        (
            PLACES,
            "1.7",
            FEW.format("1.7", "1.67", "5/3 ≈ 1.667"),
            # the answer's sentence names the one number too short, as the line does, and keeps
            # the numbers that count as written (-4/3 is exact)
            FEW.format("1.7", "(1.67, 0, -4/3)", "(5/3, 0, −4/3) ≈ (1.667, 0, −1.333)"),
        ),
        (ROUNDED_PLACES, "1.66", CUT_LINE, CUT_ANSWER),
    ],
)
def test_a_working_decimal_and_the_same_answer_get_one_verdict_under_a_course_rule(
    course, x, line_why, answer_says
):
    line = check_exercise_working("plane-example", START + f"x = {x}\n", course=course).lines[4]
    answer = check_exercise("plane-example", f"({x}, 0, -4/3), behind", course=course)
    assert line.why() == line_why
    assert answer_says in sentences(answer)
    assert (line.verdict == "follows") is answer.correct
    assert line.verdict == ("follows" if line_why == RIGHT else "wrong")


@pytest.mark.parametrize("point", ["(1.66, 0, -1.33)", "(1.667, -0.50, 2)", "(-0.380, 4.86, 0.5)"])
def test_a_working_reads_each_decimal_as_the_answer_reader_does(point):
    line = read_line(f"P = {point}")
    span = line.chains[0].members[0]
    (value,) = line.values(span, {}, {})
    assert isinstance(value, Vec3)
    read = [written_at(c, p) for c, p in zip(value, places_of(line, span), strict=True)]
    comps = parse_answer(point).pieces[0].comps
    decimals = [(w.figures, w.place, w.decimal) for w in comps if w.literal == "decimal"]
    assert [(w.figures, w.place, w.decimal) for w in read if w.literal == "decimal"] == decimals
    assert [w.value for w in read] == [w.value for w in comps]


def test_an_expression_with_decimals_is_known_to_its_least_precise_decimal():
    line = read_line("z = -2(0.67) + 0.001")
    span = line.chains[0].members[0]
    assert places_of(line, span) == (2,)
    w = written_at(sp.Rational(-1339, 1000), 2)
    assert (w.text, w.places, w.figures) == ("-1.34", 2, 3)
    assert written_at(sp.Rational(1, 3), None).literal is None  # an exact form


def test_equations_in_t_compare_by_their_solutions_in_the_core():
    assert proportional(3 * T - 2, 6 * T - 4)
    assert not proportional(3 * T - 2, 3 * T + 2)
    assert real_roots(T**2 - 3 * T + 2) == (1, 2)
    assert real_roots(T**2 + 1) == ()
    assert equivalent((T - 1) * (T - 2), 2 * T**2 - 6 * T + 4)
    assert not equivalent(T - 1, T - 2)
    assert degree(T**2 + T) == 2 and degree(sp.Integer(0)) is None
    assert coefficients(2 * T**2 - 3) == (2, 0, -3)
    assert same(Vec3(1, sp.sqrt(2) / 2, 0), Vec3(1, 1 / sp.sqrt(2), 0))
    assert not same(T + 1, T + 2)


@pytest.mark.parametrize(
    ("working", "line", "why"),
    [
        (
            "3t = 2\nt = 0.67\n",
            2,
            "The solution of line 1, 2/3 ≈ 0.6667, rounded to 0.67 as the rule allows; keep 2/3 "
            "in what follows.",
        ),
        (
            "t = 0.667\n",
            1,
            "Right to the digits written: t = 2/3 ≈ 0.6667, rounded to 0.667 as the rule allows; "
            "keep 2/3 in what follows.",
        ),
        (
            "3t = 2\nt = 0.66\n",
            2,
            "The solution of line 1, 2/3 ≈ 0.6667, cut short to 0.66 as the rule allows; keep 2/3 "
            "in what follows.",
        ),
        (
            "t = 0.666\n",
            1,
            "Right to the digits written: t = 2/3 ≈ 0.6667, cut short to 0.666 as the rule allows; "
            "keep 2/3 in what follows.",
        ),
        ("3t = 2\nt = 2/3\n", 2, ""),  # exact: nothing to say beside it
    ],
)
def test_a_t_rounded_as_the_rule_allows_follows_and_says_so(working, line, why):
    """A rounded t is not 'the same solutions' as the equation before it: it follows, and the
    line says what it rounds and that the exact value is to be kept."""
    checked = check_exercise_working("plane-example", working)
    found = checked.lines[line - 1]
    assert found.verdict == "follows"
    assert (found.why() if found.noted else "") == why
