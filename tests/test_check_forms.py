"""Every common way of writing a right answer is read; an unreadable one is told how to write it;
the new mistakes are named; follow-through credit works on a two-part answer of every kind."""

from __future__ import annotations

import pytest
import sympy as sp

from solver import catalogue
from solver.api import solve_text
from solver.check import check_exercise, check_solution, parse_answer, sentences
from solver.core.vector import Vec3
from solver.errors import ParseError

R = sp.Rational

# ----- right answers in every common form ---------------------------------------------------

FORMS = [
    ("plane-example", "5/3, 0, -4/3, behind"),  # no brackets
    ("plane-example", "x = 5/3, y = 0, z = -4/3, behind"),  # the notes' own
    ("plane-example", "x = 5/3, y = 0, z = −4/3; it hits from behind"),
    ("plane-example", "(5/3, 0, -4/3), behind, since n·v = 3 > 0"),  # a reason after it
    ("plane-example", "(5/3, 0, -4/3) behind because n.v is positive"),
    ("plane-example", "n·v = 3 > 0, so (5/3, 0, -4/3), behind"),  # working before it
    ("plane-example", "(5/3, 0, -4/3) n.v = 3 > 0 so behind"),  # working after it, no comma
    ("plane-example", "P = (5/3, 0, -4/3) n·v = 3 > 0, so behind"),
    ("plane-example", "P = 5/3, 0, -4/3, from behind"),
    ("box-exercise", "t = 3, t = 6"),  # t values for a box
    ("box-exercise", "t = 6, t = 3"),
    ("box-exercise", "enters 5, 4, 3 leaves 2, 1, 0"),
    ("box-exercise", "(5, 4, 3), (2, 1, 0), as t = 3 and t = 6"),
    ("sphere-example", "t = 1 or t = 2"),
    ("sphere-example", "-2, 1, 0, -1, 2, 0"),
    ("sphere-example", "t = (3 ± 1)/2"),  # ± as raysolve writes it
    ("sphere-example", "t = 3/2 +/- 1/2"),
    ("reflect-example", "R: x = 1/√6, y = -1/√6, z = 2/√6"),
    ("PLANE-EXAMPLE", "(5/3, 0, -4/3), behind"),  # ids in any case
]


@pytest.mark.parametrize(("ex", "text"), FORMS)
def test_common_forms_of_a_right_answer_are_read(ex, text):
    v = check_exercise(ex, text)
    assert v.correct, (ex, text, v.codes)
    assert v.score == 1


def test_plus_minus_on_a_typed_problem():
    s = solve_text("sphere", ray="(0, 0, 0) + t(1, 0, 0)", sphere="(x - 3/2)^2 + y^2 + z^2 = 5/4")
    assert {h.t for h in s.result.roots} == {(3 - sp.sqrt(5)) / 2, (3 + sp.sqrt(5)) / 2}
    for text in ("t = (3 ± √5)/2", "t = (3 +- √5)/2", "t = 3/2 ∓ √5/2"):
        assert check_solution(s, text).correct, text
    v = check_solution(s, "t = (3 ± √3)/2")
    assert v.score == 0 and v.codes == ["wrong-value"]


def test_pieces_of_the_new_forms():
    a = parse_answer("x = 5/3, y = 0, z = -4/3, behind, since n·v = 3 > 0")
    assert [(p.kind, p.value) for p in a.pieces] == [
        ("point", Vec3(R(5, 3), 0, R(-4, 3))),
        ("word", "behind"),
    ]
    assert a.pieces[0].text == "x = 5/3, y = 0, z = -4/3" and a.pieces[0].column == 0
    assert a.reasons == ("since n·v = 3 > 0",)
    a = parse_answer("t = (3 ± √5)/2")
    assert [p.value for p in a.pieces] == [(3 + sp.sqrt(5)) / 2, (3 - sp.sqrt(5)) / 2]
    assert {p.text for p in a.pieces} == {"(3 ± √5)/2"}
    assert [p.kind for p in parse_answer("1, 2").pieces] == ["number", "number"]  # two t values


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("x = 5/3, y = 0", "the answer gives x = and y = but not all three coordinates"),
        ("since n·v > 0", "the answer gives only a reason: give the answer itself too"),
        ("(5/3, 0, -4/3) ±", "expected a value"),
    ],
)
def test_unreadable_answers_say_how_to_write_one(text, message):
    with pytest.raises(ParseError) as err:
        check_exercise("plane-example", text)
    assert message in str(err.value)
    assert str(err.value).endswith(
        "write the point and the side, as in (5/3, 0, -4/3), behind "
        "(or x = 5/3, y = 0, z = -4/3, behind; t = 2/3 may go with "
        "it), or no intersection"
    )


def test_the_hint_is_for_the_kind_of_question():
    with pytest.raises(ParseError, match="write where the ray enters and where it leaves"):
        check_exercise("box-exercise", "enters at")
    with pytest.raises(ParseError, match="write where the ray hits and then R"):
        check_exercise("reflect-sphere-example-1", "(4, 0, 0), R =")


# ----- mistakes named ----------------------------------------------------------------------------


def _via_v():
    """R off reflect-sphere-example-2 with the notes' slip n = (P − C)/‖v‖."""
    s = catalogue.get("reflect-sphere-example-2").solve()
    v, hit = s.problem["ray"].direction, s.result.hit.point
    n = Vec3(*hit) / sp.sqrt(v.norm2())
    light = -v / sp.sqrt(v.norm2())
    r = n * (2 * n.dot(light)) - light
    return "(" + ", ".join(sp.sstr(sp.radsimp(c)) for c in r) + ")", n


def test_wrong_divisor_the_notes_own_slip():
    text, n = _via_v()
    v = check_exercise("reflect-sphere-example-2", f"(-2, -2, 7), {text}")
    assert (v.codes, v.diagnoses[0].variant, v.score) == (["wrong-divisor"], "v", R(1, 2))
    assert sentences(v)[1].endswith(
        "the unit normal is (P − C) over the radius r = √57, not over ‖v‖, so n = "
        "(−2/√57, −2/√57, 7/√57); then R = (−27/(19√14), −65/(19√14), −10/(19√14))."
    )
    labelled = "(-2, -2, 7), n = (" + ", ".join(sp.sstr(c) for c in n) + ")"
    v = check_exercise("reflect-sphere-example-2", labelled)
    assert [d.key for d in v.diagnoses] == ["missing-part.reflected", "wrong-divisor.normal-v"]


def test_only_the_root_behind_the_start():
    v = check_exercise("sphere-exercise-i", "(-0.5, -0.5, -4)")
    assert v.codes == ["behind-only"]
    assert sentences(v)[1] == (
        "(−1/2, −1/2, −4) is at t = −1/2 < 0, behind the ray's start (0, 0, −3): the line meets "
        "the sphere there, but the ray never reaches it. The ray itself meets the sphere at "
        "(5/2, 5/2, 2) (t = 5/2)."
    )
    s = solve_text("box", ray="(1, 1, 1) + t(1, 0, 0)", box="(0, 0, 0) to (2, 2, 2)")  # inside
    v = check_solution(s, "enters (0, 1, 1)")
    assert v.codes == ["behind-only"] and "leaves" not in sentences(v)[1]


def test_touch_claimed_for_a_crossing_and_the_reverse():
    v = check_exercise("sphere-example", "it just touches at (-1, 2, 0)")
    assert (v.codes, v.score) == (["touch-claimed"], R(1, 3))
    assert sentences(v)[1] == (
        "The ray does not just touch the sphere: it goes through it, meeting it at two points, "
        "(−2, 1, 0) and (−1, 2, 0) (the quadratic in t has two roots)."
    )
    v = check_exercise("box-exercise", "just touches the edge at (5, 4, 3)")
    assert v.codes == ["touch-claimed"]
    v = check_exercise("sphere-exercise-iii", "it crosses at (0, 2, 1)")
    assert (v.codes, v.score) == (["cross-claimed"], R(1, 2))
    v = check_exercise("box-example-1", "enters (5, 2, -2) leaves (4, 2.5, -2.5)")
    assert v.codes == ["cross-claimed"]


def test_a_point_on_the_object_but_not_on_the_ray():
    v = check_exercise("sphere-example", "(-2, 1, 0), (0, -1, 2)")  # on x² + y² + z² = 5
    assert v.codes == ["not-on-ray", "coordinate"]
    assert sentences(v)[1] == (
        "(0, -1, 2) is on the sphere, but not on the ray: no t gives P₀ + t·v = (0, -1, 2) "
        "(the ray starts at (−3, 0, 0))."
    )
    v = check_exercise("plane-example", "(3, 0, 0), behind")  # on x + 2y − z = 3
    assert v.codes == ["not-on-ray", "coordinate"]
    v = check_exercise("plane-example", "(3, 1, 0), behind")  # on neither
    assert v.codes == ["not-on-object", "coordinate"]


# ----- follow-through: a later part right from the answer's own wrong earlier value --------------

FOLLOW = [
    # (exercise, answer, part that follows through, variant, score)
    ("plane-example", "t = 1, (2, 0, -2), behind", "point", "point-t", R(2, 3)),
    ("box-exercise", "t = 3, (5, 4, 3), t = 7, (1, 0, -1)", "exit", "point-t", R(2, 3)),
    ("sphere-example", "t = 1, (-2, 1, 0), t = 3, (0, 3, 0)", "point 2", "point-t", R(2, 3)),
    (
        "reflect-sphere-example-1",  # the far point, and R reflected there
        "(4/3, -8/3, -8/3), R = (-5/(3√3), 1/(3√3), 1/(3√3))",
        "reflected",
        "reflected-hit",
        R(1, 2),
    ),
    ("reflect-exercise", "n = (2, 0, -1), R = (-3/2, -1/√2, 3/2)", "reflected", "reflected-normal",
     R(1, 2)),
    ("reflect-exercise", "L = (1/2, -1/√2, 1/2), R = (-1/10, 1/√2, -7/10)", "reflected",
     "reflected-light", R(1, 2)),
    ("normal-example-2", "(0, 3, 5), (0, 3/√34, 5/√34)", "unit_normal", "unit-normal", 0),
]  # fmt: skip


@pytest.mark.parametrize(("ex", "text", "part", "variant", "score"), FOLLOW)
def test_follow_through_on_every_kind(ex, text, part, variant, score):
    v = check_exercise(ex, text)
    marked = {p.name: p for p in v.parts}
    assert marked[part].how == "follow-through" and marked[part].credit
    assert not v.correct
    assert "follow-through" in v.codes
    ft = next(d for d in v.diagnoses if d.code == "follow-through")
    assert (ft.part, ft.variant) == (part, variant)
    assert v.score == score
    assert v.follow_through


def test_follow_through_sentence_and_without_it():
    v = check_exercise("plane-example", "t = 1, (2, 0, -2), behind")
    assert sentences(v)[1] == (
        "(2, 0, -2) is not the point, but it is P(1), right for the answer's own t = 1, so it is "
        "marked right (follow-through). The mistake is in t: t = 2/3."
    )
    plain = check_exercise("plane-example", "(2, 0, -2), behind")  # no t: nothing to follow
    assert plain.score == R(1, 2) and "follow-through" not in plain.codes
    v = check_exercise("reflect-sphere-example-1", "(4/3, -8/3, -8/3), (1/√3, -1/√3, -1/√3)")
    assert v.codes == ["far-root"]  # R right: no follow-through needed


# ----- one scoring rule --------------------------------------------------------------------------


def test_scores_follow_one_rule_across_kinds():
    # t only is read as the point P(t) for every kind (was 1/2 for a plane, full for the rest)
    assert check_exercise("plane-example", "t = 2/3, behind").score == 1
    assert check_exercise("plane-example", "t = 2/3").score == R(1, 2)  # the side is missing
    assert check_exercise("sphere-example", "t = 1, t = 2").score == 1
    assert check_exercise("plane-example", "(5/3, 0, -4/3)").score == R(1, 2)
    assert check_exercise("plane-example", "t = 2/3, (5/3, 0, -4/3), behind").score == 1
    assert check_exercise("plane-example", "t = 3/2, (5/3, 0, -4/3), behind").score == R(2, 3)
    assert check_exercise("box-exercise", "t = 3").score == R(1, 2)
    assert check_exercise("sphere-example", "(-2, 1, 0), (-1, 2, 0), (0, 3, 0)").score == R(2, 3)
    assert check_exercise("reflect-exercise", "L = (1, 0, 0), R = (1/10, -1/√2, 7/10)").score == (
        R(1, 2)
    )
    right_extra = check_exercise(
        "reflect-exercise", "n = (2/√5, 0, -1/√5), R = (1/10, -1/√2, 7/10)"
    )
    assert right_extra.correct and [str(p.weight) for p in right_extra.parts] == ["1", "0"]


# ----- reading part by part gives what reading the whole text gives ------------------------------

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_NUMBERS = st.sampled_from(["0", "1", "-2", "5/3", "-4/3", "0.5", "−0·5", "1.667", "2e-3", "√2/2"])
_PARTS = st.one_of(
    _NUMBERS,
    st.tuples(_NUMBERS, _NUMBERS, _NUMBERS).map(lambda c: "(" + ", ".join(c) + ")"),
    st.sampled_from(["behind", "front", "t = 2/3", "enters (5, 4, 3)", "no intersection",
                     "x = 1", "y = 2", "z = 3", "first (1, 2, 3)", "R = (1, 0, 0)", " ", ""]),
)  # fmt: skip


@settings(max_examples=300, deadline=None)
@given(st.lists(_PARTS, min_size=1, max_size=6), st.sampled_from([", ", ",", "; ", " ,  "]))
def test_reading_by_parts_is_reading_the_whole(parts, comma):
    from solver.parse.answer import byparts, grammar, reader

    text = comma.join(parts)
    try:
        whole = reader.read_pieces(text, grammar.hint())
    except ParseError:
        whole = None
    try:
        by_part = byparts.pieces_by_part(text, grammar.hint())
    except ParseError:
        by_part = None
    assert by_part == whole, text
