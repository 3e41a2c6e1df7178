"""The tester's second-wave findings on the answer checker, each as a class: a normal given the
other way on a shape with a front and a back, the absolute tolerance's sentences, a denial that
the point is on the shape, answers that were refused, and the messages that named the wrong
value."""

from __future__ import annotations

import pytest

from solver.check import check_exercise, sentences
from solver.check.engine import graph_of, solved
from solver.check.why import normal_way


def _normal(v):
    return next(p for p in v.parts if p.name == "normal")


# ----- A: a normal the other way -----------------------------------------------------------


@pytest.mark.parametrize(
    ("exercise", "answer", "variant"),
    [
        ("plane-example", "(5/3, 0, -4/3), behind, n = (-1,-2,1)", "normal-reversed"),
        ("plane-example", "(5/3, 0, -4/3), behind, n = (-3, -6, 3)", "normal-reversed"),
        ("plane-exercise-1", "n = (0, 0, -1)", "normal-reversed"),
        ("practice-triangle-notes-s5-1", "(1, 4, 1), n = (16, 0, 16)", "normal-reversed-corners"),
        ("practice-triangle-notes-s5-1", "(1, 4, 1), n = (1, 0, 1)", "normal-reversed-corners"),
    ],
)
def test_a_reversed_normal_on_a_sided_shape_is_wrong(exercise, answer, variant):
    v = check_exercise(exercise, answer)
    part = _normal(v)
    assert (part.correct, part.how) == (False, "wrong")
    assert [d.variant for d in v.diagnoses if d.part == "normal"] == [variant]


def test_a_the_reversed_sentence_says_the_other_way_and_the_wrong_side():
    v = check_exercise("practice-triangle-notes-s5-1", "(1, 4, 1), n = (16, 0, 16)")
    assert sentences(v) == [
        "Partly right (1/2 of the marks). The answer is (1, 4, 1).",
        "(16, 0, 16) points the other way: the normal is n = (B − A) × (C − A) = (−16, 0, −16),"
        " the corners taken in their order; the other way is a normal too, but it gives the"
        " wrong side (the front is the side n points to).",
    ]
    v = check_exercise("plane-example", "(5/3, 0, -4/3), behind, n = (-1,-2,1)")
    assert str(v.score) == "2/3"
    assert sentences(v)[1] == (
        "(-1,-2,1) points the other way: the normal of x + 2y − z − 3 = 0 is read from its"
        " coefficients, n = (1, 2, −1); the other way is a normal too, but it gives the wrong"
        " side (the front of the plane is the side n points to)."
    )


@pytest.mark.parametrize(
    ("exercise", "answer"),
    [
        ("plane-example", "(5/3, 0, -4/3), behind, n = (2,4,-2)"),
        ("practice-triangle-notes-s5-1", "(1, 4, 1), n = (-1, 0, -1)"),
        ("reflect-example", "n = (0, -1, 0), R = (1/√6, -1/√6, 2/√6)"),  # a mirror: R either way
    ],
)
def test_a_the_same_way_is_right_and_a_mirror_either_way(exercise, answer):
    assert check_exercise(exercise, answer).status == "right"


def test_a_another_vector_says_positive_multiple_on_a_sided_shape():
    v = check_exercise("plane-example", "(5/3, 0, -4/3), behind, n = (2,4,2)")
    assert sentences(v)[1] == (
        "(2,4,2) is not a normal of the plane: its normal is (1, 2, −1), or any positive"
        " multiple of it (the other way gives the wrong side)."
    )


def test_a_normal_way_is_the_one_rule():
    plane = graph_of(solved("plane-example")[1])
    mirror = graph_of(solved("reflect-example")[1])
    assert [normal_way(plane, s) for s in (1, -1, 0)] == ["right", "reversed", "wrong"]
    assert [normal_way(mirror, s) for s in (1, -1, 0)] == ["right", "right", "wrong"]


# ----- B: an absolute tolerance: no false early t, and a distance shown beyond the limit ------


def _absolute(tmp_path):
    from solver.check.settings import load_course

    path = tmp_path / "cabs.toml"
    path.write_text('[numbers]\nrule = "absolute"\ntolerance = 0.01\n', encoding="utf-8")
    return load_course(path)


@pytest.mark.parametrize(
    ("answer", "said"),
    [
        (
            "(1.677, 0, -1.333), behind",
            "1.677 is 0.0103 from 5/3 ≈ 1.667, more than the tolerance allows (±0.0100): give more"
            " digits, or the exact value.",
        ),
        (
            "(1.68, 0, -1.33), behind",
            "1.68 is 0.013 from 5/3 ≈ 1.667, more than the tolerance allows (±0.010): give more"
            " digits, or the exact value.",
        ),
    ],
)
def test_b_a_point_just_outside_an_absolute_tolerance_is_no_early_t(tmp_path, answer, said):
    v = check_exercise("plane-example", answer, course=_absolute(tmp_path))
    codes = [(d.code, d.variant) for d in v.diagnoses]
    assert ("rounding", "early-t") not in codes
    assert said in sentences(v)


def test_b_a_point_from_an_early_t_to_its_digits_is_still_said(tmp_path):
    v = check_exercise("plane-example", "(1.6, 0, -1.2), behind", course=_absolute(tmp_path))
    assert sentences(v)[1] == (
        "(1.6, 0, -1.2) is P(0.6), worked out from t cut short to 0.6; the root is t = 2/3 ≈"
        " 0.6667. Round only at the end: the point is P(2/3)."
    )


def test_b_a_relative_tolerance_point_cut_short_is_no_early_t():
    v = check_exercise("plane-example", "(1.66, 0, -1.33), behind", 0.001)
    assert [(d.code, d.variant) for d in v.diagnoses if d.code == "rounding"] == [
        ("rounding", "tolerance")
    ]


def test_b_the_distance_is_shown_to_the_figures_that_make_it_beyond_the_limit():
    from decimal import Decimal

    from solver.check.numbers import _apart

    assert _apart(Decimal("0.010333"), Decimal("0.01")) == ("0.0103", "0.0100")
    assert _apart(Decimal("0.0100004"), Decimal("0.01")) == ("0.0100004", "0.0100000")
    assert _apart(Decimal("0.0066667"), Decimal("0.0016667")) == ("0.0067", "0.0017")


# ----- C: a denial that the point is on the shape ---------------------------------------------


@pytest.mark.parametrize(
    "said",
    [
        "which is not on the sphere",
        ", which isn't on the sphere",
        "does not lie on the sphere",
        "doesn't lie on the sphere",
        "is not a point of the sphere",
        "which is outside the sphere",
    ],
)
def test_c_a_point_denied_to_be_on_the_shape_is_no_answer(said):
    from solver.parse.answer.grammar import parse_answer

    text = f"(2.5, 2.5, 2) {said}"
    pieces = parse_answer(text).pieces
    assert [(p.kind, p.label) for p in pieces] == [("point", "outside"), ("word", None)]
    assert pieces[1].value == "miss"
    v = check_exercise("sphere-exercise-i", text)
    assert (v.status, str(v.score)) == ("wrong", "0")
    assert "The ray does meet the sphere: at (5/2, 5/2, 2)." in sentences(v)


@pytest.mark.parametrize(
    ("exercise", "text"),
    [
        ("practice-triangle-notes-s5-1", "(1, 4, 1) which is not on the triangle"),
        ("plane-example", "(5/3, 0, -4/3), which is not on the plane"),
    ],
)
def test_c_the_denial_on_a_triangle_and_a_plane(exercise, text):
    v = check_exercise(exercise, text)
    assert (v.status, str(v.score)) == ("wrong", "0")


# ----- F: answers that were refused -----------------------------------------------------------


@pytest.mark.parametrize(
    ("exercise", "text", "status", "first"),
    [
        ("normal-example-1", "outward normal (5, 0, 0)", "right", None),
        ("normal-example-1", "n = (5, 0, 0), pointing outwards", "right", None),
        ("practice-box-hard-s7-3", "just touches the corner at (4, 2, 0)", "right", None),
        ("practice-box-hard-s7-3", "touches the vertex (4, 2, 0)", "right", None),
        ("practice-triangle-notes-s5-1", "it hits the vertex (1, 4, 1)", "right", None),
        (
            "normal-example-1",
            "the outward normal is (-5, 0, 0)",
            "wrong",
            "(-5, 0, 0) points into the sphere: the normal points away from the centre,"
            " n = (5, 0, 0).",
        ),
        (
            "plane-example",
            "no intersection: t < 0",
            "wrong",
            "The ray does meet the plane: at (5/3, 0, −4/3), when t = 2/3.",
        ),
    ],
)
def test_f_answers_once_refused_are_read(exercise, text, status, first):
    v = check_exercise(exercise, text)
    assert v.status == status
    if first is not None:
        assert sentences(v)[1] == first


@pytest.mark.parametrize(
    ("text", "reasons", "words"),
    [
        ("no intersection: t < 0", ["t < 0"], ["miss"]),
        ("no intersection (t < 0)", ["(t < 0)"], ["miss"]),
        ("t < 0: no intersection", ["t < 0"], ["miss"]),
        ("no intersection since t < 0", ["since t < 0"], ["miss"]),
    ],
)
def test_f_a_reason_after_the_answer_leaves_the_answer(text, reasons, words):
    from solver.parse.answer.grammar import parse_answer

    answer = parse_answer(text)
    assert list(answer.reasons) == reasons
    assert [p.value for p in answer.pieces] == words


@pytest.mark.parametrize(
    "text",
    [
        "every point of the ray is on the plane",
        "the whole ray lies in the plane",
        "infinitely many points",
        "the ray lies entirely in the plane",
    ],
)
def test_f_a_ray_lying_in_the_plane_said_in_words(text):
    from solver.api import solve_text
    from solver.check.engine import check_solution

    contained = solve_text("plane", ray="(0, 0, 0) + t(1, 0, 0)", plane="z = 0")
    v = check_solution(contained, text)
    assert sentences(v) == ["Right: the line lies in the plane."]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            "t = 1 2/3",
            "'1 2/3' reads as a mixed number, 1 and 2/3: write it as one fraction, 5/3, or as"
            " 1 + 2/3",
        ),
        (
            "(5/3, 0, -4/3), t = 0 2/3",
            "'0 2/3' reads as a mixed number, 0 and 2/3: write it as one fraction, 2/3, or as"
            " 0 + 2/3",
        ),
    ],
)
def test_f_a_mixed_number_is_refused_by_name(text, message):
    from solver.errors import ParseError
    from solver.parse.answer.grammar import parse_answer

    with pytest.raises(ParseError) as err:
        parse_answer(text)
    assert err.value.message == message


# ----- G: a ± t names its wrong root ----------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "said"),
    [
        ("t = (6 ± 2)/2", "t = 4 (from (6 ± 2)/2) is not right: t = 1."),
        ("t = (2 ± 2)/2", "t = 0 (from (2 ± 2)/2) is not right: t = 1."),
        ("t = 2, t = 4", "t = 4 is not right: t = 1."),
    ],
)
def test_g_a_wrong_t_of_a_plus_minus_is_named_by_its_value(text, said):
    v = check_exercise("sphere-example", text)
    assert str(v.score) == "1/2"
    assert sentences(v)[1] == said
