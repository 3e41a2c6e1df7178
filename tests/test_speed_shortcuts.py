"""The batch's third round of shortcuts (issue 24), each checked against the long way: the
answer reader's plain-text lane, t through a point in whole numbers, the number rule's caches
kept by object, the decimals of a vector kept by object, the point P(t') of a t rounded too
early tested in decimals first, and the feedback's sentences filled once but for the texts
they quote. Exact sympy equality and exact strings throughout."""

from __future__ import annotations

import random
from decimal import Decimal

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.check import diagnose, feedback, numbers, values
from solver.check.engine import check_exercise, solved
from solver.check.graph import graph_of
from solver.check.marks import point_how
from solver.check.rules import DIGITS, from_table
from solver.core import exact as ex
from solver.core.entities import Ray
from solver.core.raylines import t_through
from solver.core.vector import Vec3
from solver.parse import answers
from solver.parse.answer.grammar import parse_answer

PLACES = from_table({"rule": "places", "at_least": 3}, "course")
RELATIVE = from_table({"rule": "relative", "tolerance": 0.01}, "course")

_WORDS = ["behind", "front", "on", "at", "origin", "plane", "face", "x", "t", "in", "the"]
_TEXTS = st.lists(
    st.one_of(
        st.sampled_from(list("0123456789 ,()=+-/.;!?$*_[]{}<>≈·")),
        st.sampled_from(_WORDS),
    ),
    max_size=14,
).map("".join)


@settings(max_examples=600, deadline=None)
@given(_TEXTS)
def test_text_the_plain_lane_takes_is_what_the_rewrites_leave_as_it_is(text) -> None:
    if answers._plain_already(text):
        assert _long_plain(text) == (text, ())


def _long_plain(text: str):
    keep = answers._plain_already
    answers._plain_already = lambda _: False
    try:
        return answers.plain_answer(text)
    finally:
        answers._plain_already = keep


@pytest.mark.parametrize(
    "text",
    [
        "(5/3, 0, -4/3), behind",
        "x = 7.5, y = 12.5, z = 0, front",
        "t = -0.5, t = 2.25",
        "(-2, 1, 0), (-1, 2, 0)",
        "enters (5, 4, 3) leaves (2, 1, 0)",
    ],
)
def test_the_common_answers_take_the_plain_lane(text) -> None:
    assert answers._plain_already(text)
    assert _long_plain(text) == (text, ())


@pytest.mark.parametrize(
    "text",
    ["(5/3, 0, -4/3) on z = 0", "the origin", "(1, 2, 3).", "(1, 2, 3) (the hit)", "**(1,2,3)**"],
)
def test_text_a_rewrite_changes_goes_the_long_way(text) -> None:
    assert not answers._plain_already(text)


def test_t_through_a_point_in_whole_numbers_is_sympy_s() -> None:
    rng = random.Random(24)

    def r() -> sp.Rational:
        return sp.Rational(rng.randint(-20, 20), rng.choice([1, 2, 3, 4, 5, 7, 10]))

    on_line = 0
    for _ in range(1500):
        direction = Vec3(r(), r(), r())
        if direction.is_zero():
            continue
        ray = Ray(Vec3(r(), r(), r()), direction)
        point = ray.at(r()) if rng.random() < 0.5 else Vec3(r(), r(), r())
        fast, slow = t_through(ray, point), _t_through_in_sympy(ray, point)
        assert fast == slow and type(fast) is type(slow)
        on_line += fast is not None
    assert on_line > 500  # both cases happen
    surd = Ray(Vec3(0, 0, 0), Vec3(sp.sqrt(2), 1, 0))  # not rational: sympy's own way
    assert (
        t_through(surd, Vec3(sp.sqrt(2), 1, 0))
        == _t_through_in_sympy(surd, Vec3(sp.sqrt(2), 1, 0))
        == 1
    )


def _t_through_in_sympy(ray, point):
    """The long way: t = (Q − P0)·v / v·v, checked by putting it back."""
    t = ex.simplest((point - ray.origin).dot(ray.direction) / ray.direction.norm2())
    return t if ex.same(ex.simplest_vec(ray.origin + ray.direction * t), point) else None


def _numbers(rng: random.Random) -> list:
    """Numbers as written (each written twice: two objects, one value) near the exercise's."""
    out = []
    for value in (sp.Rational(5, 3), sp.sqrt(6) / 6, sp.Rational(-4, 3), sp.Integer(0)):
        centre = numbers.approx(value)
        for _ in range(12):
            place = Decimal(1).scaleb(-rng.randint(0, 5))
            d = (centre + rng.randint(-3, 3) * place).quantize(place)
            for _twice in (1, 2):
                out.append((_written(str(d)), value))
    return out


def _written(text: str):
    return parse_answer(text).pieces[0].comps[0]


@pytest.mark.parametrize("rules", [DIGITS, PLACES, RELATIVE])
def test_the_rule_s_caches_by_object_give_the_long_way_s_answer(rules) -> None:
    rng = random.Random(7)
    for w, value in _numbers(rng):
        for exact in (value, sp.sympify(str(value))):  # the same value, another object
            assert numbers.agree(w, exact, rules) == numbers._agree(w, exact, rules)
            assert numbers.near_miss(w, exact, rules) == numbers._why_near(w, exact, rules)
            again = from_table({"rule": rules.kind, **_table(rules)}, "course")  # equal rules
            assert numbers.agree(w, exact, again) == numbers._agree(w, exact, rules)


def _table(rules) -> dict:
    if rules.by_digits:
        return {"at_least": rules.at_least}
    return {"tolerance": rules.tolerance}


def test_a_surd_s_decimals_kept_by_object_are_its_own() -> None:
    for value in (sp.sqrt(6) / 6, sp.sqrt(2), 1 / sp.sqrt(3)):
        for same in (value, sp.sympify(str(value))):
            assert numbers.approx(same) == Decimal(str(sp.N(value, 50)))


def _parallel_long(piece, target, rules) -> int:
    """marks.parallel as it was, its decimals worked out at each call."""
    gs = [numbers.approx(c) for c in piece.value]
    ts = [numbers.approx(c) for c in target]
    norm_g, norm_t = sum(c * c for c in gs).sqrt(), sum(c * c for c in ts).sqrt()
    if norm_g == 0 or norm_t == 0:
        return 0
    u = [numbers.slack(w, rules) + Decimal("1e-30") for w in piece.comps]
    for s in (1, -1):
        k = s * norm_g / norm_t
        if all(abs(a - k * b) <= e for a, b, e in zip(gs, ts, u, strict=True)):
            return s
    return 0


@pytest.mark.parametrize("rules", [DIGITS, PLACES, RELATIVE])
def test_a_vector_s_decimals_kept_by_object_judge_as_before(rules) -> None:
    rng = random.Random(3)
    target = Vec3(sp.sqrt(6) / 6, -sp.sqrt(6) / 6, sp.sqrt(6) / 3)
    seen = set()
    for _ in range(150):
        k = rng.choice([1, -1, 2, -0.5])
        comps = [float(numbers.approx(c)) * k + rng.choice([0, 0, 0.001, -0.01]) for c in target]
        piece = parse_answer("({:.3f}, {:.3f}, {:.3f})".format(*comps)).pieces[0]
        found = values.parallel(piece, target, rules)
        assert found == _parallel_long(piece, target, rules)
        seen.add(found)
    assert seen == {-1, 0, 1}


def _early_long(piece, ray, ts, rules):
    """diagnose.early_t without its test in decimals first."""
    for t in ts:
        for shown, point, _ in diagnose._points_from_short_t(ray, t):
            if point_how(piece, point, rules) is not None:
                return sp.Rational(shown), t
    return None


@pytest.mark.parametrize("rules", [DIGITS, PLACES])
def test_a_point_from_t_rounded_early_is_found_as_without_the_decimals_first(rules) -> None:
    found = 0
    for exercise in ("plane-example", "sphere-exercise-i", "box-exercise"):
        _, solution = solved(exercise)
        ray, ts = solution.problem["ray"], [c.t for c in graph_of(solution).crossings.items]
        for t in ts:
            for _, point, _ in diagnose._points_from_short_t(ray, t):
                for place in (Decimal("0.1"), Decimal("0.01"), Decimal("0.001")):
                    for nudge in (0, place, -place):
                        xs = [(numbers.approx(c) + nudge).quantize(place) for c in point]
                        piece = parse_answer("({}, {}, {})".format(*xs)).pieces[0]
                        fast = diagnose.early_t(piece, ray, ts, rules)
                        assert fast == _early_long(piece, ray, ts, rules)
                        found += fast is not None
    assert found > 3


_ANSWERS = {
    "plane-example": ["(1.67, 0, -1.33), behind", "(1, 0, -1.3333), back", "(5/3, 0, 4/3)"],
    "sphere-example": ["(-2.01, 1, 0), (-1, 2, 0)", "t = 1, t = 3", "(-1, 2, 0)"],
    "reflect-example": ["(0.4, -0.4, 0.8)", "(-1/√6, 1/√6, -2/√6)", "(0.41, -0.408, 0.816)"],
    "box-exercise": ["(5, 4.1, 3), (2, 1, 0)", "enters (2, 1, 0) leaves (5, 4, 3)"],
    "normal-example-2": ["(0, 3, 4), (0, 0.61, 0.8)", "(0, -3, -4)"],
}


@pytest.mark.parametrize("style", ["unicode", "ascii"])
def test_the_sentences_filled_once_are_the_sentences_filled_each_time(style) -> None:
    for exercise, texts in _ANSWERS.items():
        for text in texts:
            verdict = check_exercise(exercise, text)
            for d in verdict.diagnoses:
                fast = feedback.say("diagnosis", d.key, d.values, style)
                assert fast == feedback._say("diagnosis", d.key, d.values, style)
            items = verdict.expected
            assert feedback._expected(items, style) == feedback._expected_text(
                tuple((n, tuple(v) if isinstance(v, list) else v) for n, v in items), style
            )


def test_t_values_in_exact_order_are_in_sympy_s_30_digit_order() -> None:
    from solver.check.marks import in_order
    from solver.core.exact import order_key

    rng = random.Random(11)
    close = "0.1000000000000000000000000000001"  # equal to 30 digits: the order given kept
    for _ in range(300):
        texts = [str(rng.choice([rng.randint(-9, 9), rng.random() * 10 - 5])) for _ in range(3)]
        texts += [close, close[:-1] + "2"] if rng.random() < 0.2 else []
        rng.shuffle(texts)
        pieces = [parse_answer(f"t = {t}").pieces[0] for t in texts]
        assert in_order(pieces) == sorted(pieces, key=lambda p: order_key(p.value))


def test_how_far_apart_two_points_are_in_decimals_as_the_sum_was() -> None:
    rng = random.Random(5)
    for _ in range(200):
        p = Vec3(*(sp.Rational(rng.randint(-999, 999), rng.choice([1, 3, 7, 1000])) for _ in "xyz"))
        q = Vec3(sp.sqrt(6) / 6, sp.Rational(-1, 3), sp.Integer(rng.randint(-3, 3)))
        long = sum(
            (abs(numbers.approx(a) - numbers.approx(b)) for a, b in zip(p, q, strict=True)),
            Decimal(0),
        )
        assert values.apart(p, q) == long
