"""Moodle marks as ``check`` does: the catalogue and practice sets exported under several course
files, read back by a port of Moodle's own cloze parsing and NUMERICAL / MULTICHOICE matching
(tests/moodle_port.py), and for many student answers per blank Moodle's mark compared with the
checker's verdict. Over every exported blank they agree, save where the checker's verdict
depends on how a number is written rather than on its value (1.70 against 1.7): there Moodle
gives the value the marks of its right writing, as docs/checking.md says."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal

import pytest
import sympy as sp
from moodle_port import grade, guess, match, parse

from solver import catalogue
from solver.check import check_exercise
from solver.check.numbers import agree, approx, literal
from solver.check.settings import course_from, settings_for
from solver.export.accepted import FIGURES
from solver.export.cloze import asks, lines
from solver.export.mistakes import CHOICES, answer
from solver.export.moodle import quiz_xml
from solver.practice import KINDS, practice_set

COURSES = {
    "default": {},
    "figures-3-rounded": {"numbers": {"rule": "figures", "at_least": 3, "truncation": False}},
    "places-2": {"numbers": {"rule": "places", "at_least": 2}},
    "relative": {"numbers": {"rule": "relative", "tolerance": 0.01}},
    "absolute": {"numbers": {"rule": "absolute", "tolerance": 0.05}},
}


def _exercises():
    out = list(catalogue.catalogue().values())
    for kind in KINDS:
        for level in ("easy", "notes", "hard"):
            out += practice_set(kind, level, 5, 2)
    return out


EXERCISES = _exercises()


def check_number(text: str, exact: sp.Expr, rules) -> bool:
    """The checker's number rule on one typed decimal."""
    negative = text.startswith("-")
    digits = text.lstrip("-")
    value = sp.Rational(digits) * (-1 if negative else 1)
    return agree(literal(value, digits, "." not in digits, negative), exact, rules) is not None


def _f(d: Decimal) -> str:
    return format(d, "f")


def candidates(exact: sp.Expr, rules, others=()) -> set[str]:
    """Many answers a student might type for ``exact``: each place rounded, cut short, a unit
    out either way, with a trailing zero, the sign flipped; whole numbers; the tolerance's
    edges; the named mistakes' values."""
    e = approx(exact)
    top = e.adjusted() + 1 if e != 0 else 0
    out: set[str] = set()
    for value in (e, *(approx(o) for o in others)):
        for k in range(top + 1, top - FIGURES, -1):
            place = Decimal(1).scaleb(k)
            for how in (ROUND_HALF_UP, ROUND_DOWN):
                c = value.quantize(place, rounding=how)
                for d in (c, c + place, c - place, -c):
                    out.add(_f(d))
                    if k < 0 and len(_f(d).replace("-", "").replace(".", "").lstrip("0")) < FIGURES:
                        out.add(_f(d) + "0")
    if rules.tolerance is not None:
        tol = Decimal(repr(rules.tolerance)) * (abs(e) if rules.relative else 1)
        for f in ("0.99", "1.01", "-0.99", "-1.01"):
            out.add(_f((e + tol * Decimal(f)).quantize(Decimal("1e-12"))))
    for z in ("0.0004", "-0.0004", "0.0006", "-0.0006"):
        out.add(_f((e + Decimal(z)).quantize(Decimal("1e-12"))))
    return {s for s in out if len(s.replace("-", "").replace(".", "").lstrip("0")) <= FIGURES}


def writings(text: str) -> set[str]:
    """Every way to write the value ``text`` to some decimal place (17, 17.0, 17.00 …)."""
    v = Decimal(text)
    n = v.normalize()
    last = min(n.as_tuple().exponent, 0)
    return {_f(v.quantize(Decimal(1).scaleb(k))) for k in range(last, last - 6, -1)} | {text}


def _questions(course):
    root = ET.fromstring(quiz_xml(EXERCISES, course))
    return [q for q in root if q.get("type") == "cloze"]


@pytest.mark.parametrize("name", COURSES)
def test_moodle_marks_every_blank_as_check_does(name: str) -> None:
    course = course_from(COURSES[name])
    numbers = choices = strings = by_writing = 0
    for q, ex in zip(_questions(course), EXERCISES, strict=True):
        subs = parse(q.find("questiontext/text").text)
        settings = settings_for(ex.id, ex.kind, course)
        solved = ex.solve()
        ask_side = "side" in ex.answer or "side" in settings.weights
        body = lines(solved, settings, ask_side=ask_side)
        blanks = [b for ln in body for b in ln.blanks]
        assert len(subs) == len(blanks), ex.id
        assert guess(subs) <= course.guess + 1e-9, (ex.id, guess(subs))
        for sub, blank in zip(subs, blanks, strict=True):
            if sub.kind == "multichoice":
                choices += 1
                assert [a.fraction for a in sub.answers] == [1.0] + [0.0] * (len(sub.answers) - 1)
                continue
            numbers += 1
            mistakes = [float(a.value) for a in sub.answers if a.fraction == 0 and a.value]
            for text in candidates(blank.exact, settings.rules):
                strings += 1
                moodle = grade(sub, text) == 1.0
                mine = check_number(text, blank.exact, settings.rules)
                if moodle != mine:  # only where the writing, not the value, decides
                    ways = writings(text)
                    verdicts = {check_number(w, blank.exact, settings.rules) for w in ways}
                    assert verdicts == {True, False}, (ex.id, name, text, moodle, mine)
                    assert moodle, (ex.id, name, text)
                    by_writing += 1
            assert all(grade(sub, str(m)) == 0.0 for m in mistakes), ex.id
    assert numbers > 100 and choices > 10 and strings > 20 * numbers
    assert by_writing < strings / 10


def test_each_drop_down_marks_as_check_does() -> None:
    """The right choice, typed as an answer with the rest right, is right to ``check``; each
    other choice that means an answer is marked wrong by it."""
    seen = 0
    for ex in EXERCISES:
        found = asks(ex.solve(), "side" in ex.answer)
        for i, ask in enumerate(found):
            for n, choice in enumerate(ask.choices):
                text = answer(found, i, choice) if choice in CHOICES else None
                if text is None:
                    continue
                verdict = check_exercise(ex.id, text)
                assert verdict.correct == (n == 0), (ex.id, text)
                seen += 1
    assert seen >= 20


def _cloze(ex_id: str, course=None):
    args = (course,) if course is not None else ()
    root = ET.fromstring(quiz_xml([catalogue.get(ex_id)], *args))
    return parse(root[1].find("questiontext/text").text)


def test_the_default_rule_refuses_what_check_refuses() -> None:
    """The issue's case: 5/3 under two figures, cut short allowed: 1.76 and 1.57 are wrong."""
    x = _cloze("plane-example")[0]
    assert [grade(x, t) for t in ("1.7", "1.6", "1.67", "1.666", "1.76", "1.57", "1.8")] == [
        1.0,
        1.0,
        1.0,
        1.0,
        0.0,
        0.0,
        0.0,
    ]
    assert match(x, "1.76").feedback == "Not right: the exact value is 5/3."


def test_named_mistakes_are_wrong_alternatives_with_checks_sentence() -> None:
    side = _cloze("plane-example")[-1]
    assert match(side, "from the front").feedback == (
        "n·v = 3 is positive, so the ray hits the plane from behind, not from the front."
    )
    r = _cloze("reflect-example")  # −R for R
    solved = catalogue.get("reflect-example").solve()
    minus = -solved.result.reflected
    said = {match(s, format(float(c), ".12g")).feedback for s, c in zip(r, minus, strict=True)}
    assert any(f.startswith("(") and "is −R" in f for f in said), said
    far = _cloze("reflect-sphere-example-1")  # the far root as the hit point
    roots = solved_roots("reflect-sphere-example-1")
    said = {
        match(s, format(float(c), ".12g")).feedback for s, c in zip(far, roots[1], strict=False)
    }
    assert any("second point the line meets" in f for f in said), said
    feedback = {a.feedback for sub in _cloze("reflect-sphere-example-1") for a in sub.answers}
    assert any("the normal divided by ‖v‖ = √3" in f for f in feedback)  # n/‖v‖
    inside = {a.feedback for sub in _cloze("sphere-exercise-i") for a in sub.answers}
    assert any("behind the ray's start" in f for f in inside)  # the line's point behind


def solved_roots(ex_id: str):
    s = catalogue.get(ex_id).solve()
    p = s.problem
    return [c.point for c in p["sphere"].crossings(p["ray"]).items]


def test_a_miss_is_not_a_coin_flip() -> None:
    """sphere-exercise-ii misses: the drop-down has four choices and the discriminant is asked."""
    subs = _cloze("sphere-exercise-ii")
    kinds = [s.kind for s in subs]
    assert kinds.count("multichoice") == 1 and len(subs[0].answers) == 4
    assert guess(subs) <= 0.25
    tight = course_from({"moodle": {"guess": 0.1}})
    assert guess(_cloze("sphere-exercise-ii", tight)) == pytest.approx(0.1)
    assert guess(_cloze("plane-example", tight)) <= 0.1 + 1e-9


def test_a_question_with_nothing_but_a_guess_is_refused() -> None:
    """A box the ray misses with no number to ask: under [moodle] guess = 0.2 a four-way
    drop-down is too much of a guess, and the export says so rather than write it."""
    from solver.export.cloze import GuessError

    miss = next(e for e in practice_set("box", "hard", 0, 5) if e.answer == {"status": "miss"})
    with pytest.raises(GuessError, match=r"a guess wins 25% .* \[moodle\] guess = 0.2"):
        quiz_xml([miss], course_from({"moodle": {"guess": 0.2}}))


@pytest.mark.parametrize(
    ("table", "message"),
    [
        ({"guess": 0}, "[moodle] guess must be a number above 0 and at most 1, not 0"),
        ({"odds": 1}, "[moodle] has no key 'odds'; the keys are guess"),
    ],
)
def test_a_bad_moodle_table_is_one_line(table, message):
    from solver.check.settings import CourseError

    with pytest.raises(CourseError) as err:
        course_from({"moodle": table}, "course.toml")
    assert str(err.value) == f"course.toml: {message}"
