"""The answer checker: the grammar, the digits rule, and every catalogue exercise — right answers
in several forms pass, and each applicable mistake is made on purpose and diagnosed by its code."""

from __future__ import annotations

import pytest
import sympy as sp

from solver import catalogue
from solver.api import solve_text
from solver.check import check_exercise, check_solution, parse_answer, verdict_json
from solver.check.numbers import Rules, agree, written
from solver.core.vector import Vec3
from solver.errors import ParseError
from solver.parse import tokenize

R = sp.Rational


def w(text: str):
    """A number as written, with its digits."""
    tokens = tokenize(text)[:-1]
    from solver.parse import parse_number

    return written(parse_number(text), tokens)


# ----- the digits rule ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "ok"),
    [("3.14", True), ("3.141", True), ("3.142", True), ("3.143", False), ("3.15", False)]
    + [("3.1", True), ("3", False), ("3.1416", True), ("3.14159", True), ("3.1415", True)],
)
def test_webwork_digits_rule_for_pi(text, ok):
    assert (agree(w(text), sp.pi) is not None) is ok


def test_trailing_zeros_count():
    assert agree(w("0.50"), R(1, 2)) == "exact"
    assert agree(w("0.33"), R(1, 3)) == "digits"
    assert agree(w("0.330"), R(1, 3)) is None  # three figures written: 0.333 or nothing
    assert w("0.50").figures == 2 and w("0.050").figures == 2 and w("4·85").figures == 3


def test_near_zero_is_absolute_and_relative_tolerance():
    assert agree(w("0.0004"), R(1, 10**5)) == "zero"
    assert agree(w("0.002"), R(1, 10**5)) is None
    assert agree(w("4.8"), R(34, 7), Rules(relative=0.02)) == "tolerance"
    assert agree(w("4.8"), R(34, 7), Rules(relative=0.01)) is None
    assert agree(w("5"), R(34, 7), Rules(relative=0.05)) == "tolerance"


def test_exact_forms_are_one_value():
    root = R(1, 2) * sp.sqrt(2)
    for text in ("√2/2", "1/√2", "sqrt(2)/2", "sqrt2/2", "(1/2)√2"):
        assert agree(w(text), root) == "exact", text


# ----- the grammar --------------------------------------------------------------------------------


def test_grammar_pieces():
    a = parse_answer("enters (5,4,3) leaves (2, 1, 0)")
    assert [(p.kind, p.label, p.value) for p in a.pieces] == [
        ("point", "entry", Vec3(5, 4, 3)),
        ("point", "exit", Vec3(2, 1, 0)),
    ]
    a = parse_answer("t = 2/3, (15/2, 25/2, 0), hits the back")
    assert [(p.kind, p.label, p.value) for p in a.pieces] == [
        ("number", "t", R(2, 3)),
        ("point", None, Vec3(R(15, 2), R(25, 2), 0)),
        ("word", None, "behind"),
    ]
    assert parse_answer("the ray doesn't intersect the sphere").words() == ["miss"]
    assert parse_answer("no intersection").words() == ["miss"]
    assert parse_answer("misses").words() == ["miss"]
    assert parse_answer("tangent at (0, 2, 1)").words() == ["touch"]
    assert parse_answer("P(1) = (-2, 1, 0)").pieces[0].label == "point"
    assert parse_answer("R = (1/√6, -1/√6, 2/√6)").pieces[0].label == "reflected"
    assert parse_answer("t₁ = 1, t₂ = 2").of("number")[1].value == 2


@pytest.mark.parametrize(
    "text", ["", "(1, 2", "front and behind", "banana", "__import__('os')", "(1, 2, 3) = 4"]
)
def test_grammar_refuses(text):
    with pytest.raises(ParseError):
        parse_answer(text)


def test_never_evaluates():
    with pytest.raises(ParseError):
        parse_answer("exec(1)")


# ----- every catalogue exercise: right in two or more forms ---------------------------------------

RIGHT = {
    "plane-example": ["(5/3, 0, -4/3), behind", "t = 2/3, (1.667, 0, −1.333), from behind"],
    "plane-exercise-1": ["(15/2, 25/2, 0), front", "(7.5, 12.50, 0) hits the front"],
    "plane-exercise-2": ["(0, 0, 0), behind", "P = (0.0, 0, 0), t = 0, back"],
    "box-example-1": ["touches at (5, 2, -2)", "enters (5, 2, -2) leaves (5, 2, -2)"],
    "box-example-2": ["(7/2, 8, 0), (9/2, 10, -2)", "enters (3·5, 8, 0) leaves (4.5, 10, −2)"],
    "box-exercise": ["enters (5, 4, 3) leaves (2, 1, 0)", "(5, 4, 3), (2, 1, 0)"],
    "sphere-example": ["(-2, 1, 0), (-1, 2, 0)", "(-1, 2, 0) and (-2, 1, 0)", "t = 1, t = 2"],
    "sphere-exercise-i": ["(-0·5, -0·5, -4) and (2·5, 2·5, 2)", "(5/2, 5/2, 2)"],
    "sphere-exercise-ii": ["no intersection", "(2/3, 2/3, -1/3), (0, 0, -1)"],
    "sphere-exercise-iii": ["(0, 2, 1)", "tangent at (0, 2, 1)", "(0, 2, 1), (0, 2, 1)"],
    "reflect-example": ["(1/√6, -1/√6, 2/√6)", "R = (sqrt(6)/6, -sqrt(6)/6, sqrt(6)/3)"]
    + ["(0.408, -0.408, 0.816)"],
    "reflect-exercise": ["(1/10, -1/√2, 7/10)", "(0.1, -√2/2, 0.70)", "(0.10, -0.707, 0.70)"],
    "normal-example-1": ["(5, 0, 0)", "(1, 0, 0)", "(5, 0, 0), (1, 0, 0)"],
    "normal-example-2": ["(0, 3, 4)", "(0, 3, 4), (0, 0·6, 0·8)", "(0, 3/5, 4/5)"],
    "reflect-sphere-example-1": [
        "(4, 0, 0), (1/√3, -1/√3, -1/√3)",
        "(4, 0, 0), (0.577, -0.577, -0.577)",
    ],
    "reflect-sphere-example-2": [
        "(-2, -2, 7), (-27/(19√14), -65/(19√14), -10/(19√14))",
        "(-2, -2, 7), (-0.380, -0.914, -0.141)",
        "hits at (-2, -2, 7), R = (-0.3798, -0.9143, -0.1407)",
    ],
}


def test_every_exercise_has_right_forms():
    assert set(RIGHT) == set(catalogue.catalogue())


@pytest.mark.parametrize(("ex", "text"), [(e, t) for e, ts in RIGHT.items() for t in ts])
def test_right_forms_pass(ex, text):
    v = check_exercise(ex, text)
    assert v.correct, (ex, text, v.codes)
    assert v.score == 1 and v.codes == []


# ----- every applicable mistake, made on purpose --------------------------------------------------

RS1, RS2 = "reflect-sphere-example-1", "reflect-sphere-example-2"


def _via_v(exercise_id: str) -> tuple:
    """R worked out with the notes' slip: n = (P − C)/‖v‖ instead of (P − C)/r."""
    s = catalogue.get(exercise_id).solve()
    hit, centre, v = s.result.hit.point, s.problem["sphere"].centre, s.problem["ray"].direction
    n = [(a - c) / sp.sqrt(v.norm2()) for a, c in zip(hit, centre, strict=True)]
    light = [-c / sp.sqrt(v.norm2()) for c in v]
    k = 2 * sum(a * b for a, b in zip(n, light, strict=True))
    return tuple(sp.radsimp(k * a - b) for a, b in zip(n, light, strict=True))


MISTAKES = [
    # (exercise, answer, codes, score)
    ("plane-example", "(5/3, 0, -4/3), front", ["wrong-side"], R(1, 2)),
    ("plane-example", "(5/3, 1, -4/3), behind", ["not-on-object", "coordinate"], R(1, 2)),
    ("plane-example", "(5/3, 0, -4/3)", ["missing-part"], R(1, 2)),
    ("plane-example", "no intersection", ["miss-claimed"], 0),
    ("plane-example", "(5/3, 0, -4/3), (1, 0, 0), behind", ["extra-root"], R(2, 3)),
    ("plane-example", "(1.6, 0, -1.4), behind", ["coordinate", "rounding"], R(1, 2)),
    ("plane-example", "(1.6, 0, -1.3), behind", [], 1),
    ("plane-example", "(1.7, 0, -1.2), behind", ["coordinate", "rounding"], R(1, 2)),
    ("plane-exercise-1", "(15/2, 25/2, 0), behind", ["wrong-side"], R(1, 2)),
    ("plane-exercise-1", "(15/2, 25/2, 1), front", ["not-on-object", "coordinate"], R(1, 2)),
    ("plane-exercise-1", "(7.500, 12.5, 0), front", [], 1),
    ("plane-exercise-1", "(7.49, 12.5, 0), front", ["not-on-ray", "coordinate"], R(1, 2)),
    ("plane-exercise-2", "(0, 0, 0), front", ["wrong-side"], R(1, 2)),
    ("plane-exercise-2", "(1, -1, 0), behind", ["not-on-ray", "coordinate"], R(1, 2)),
    ("box-exercise", "enters (2, 1, 0) leaves (5, 4, 3)", ["entry-exit-swapped"], 0),
    # an unlabelled list claims no order: its points are marked by value
    ("box-exercise", "(2, 1, 0), (5, 4, 3)", [], 1),
    ("box-exercise", "entry (2, 1, 0), exit (5, 4, 3)", ["entry-exit-swapped"], 0),
    ("box-exercise", "(5, 4, 3)", ["missing-root"], R(1, 2)),
    ("box-exercise", "(5, 4, 3), (2, 1, 0), (1, 0, -1)", ["extra-root"], R(2, 3)),
    ("box-exercise", "(5, 4, 3), (1, 0, -1)", ["not-on-object"], R(1, 2)),
    ("box-exercise", "misses", ["miss-claimed"], 0),
    ("box-exercise", "(5, 4, 3), (2, 1, 1)", ["not-on-object", "coordinate"], R(1, 2)),
    ("box-example-1", "misses", ["miss-claimed"], 0),
    ("box-example-1", "(5, 2, 2)", ["not-on-object", "coordinate"], 0),
    ("box-example-2", "(3.5, 8, 0), (5, 11, -3)", ["not-on-object"], R(1, 2)),
    ("box-example-2", "(9/2, 10, -2), (7/2, 8, 0)", [], 1),
    ("box-example-2", "(9/2, 10, -2) enters, (7/2, 8, 0) leaves", ["entry-exit-swapped"], 0),
    ("sphere-example", "(-1, 2, 0)", ["missing-root"], R(1, 2)),
    ("sphere-example", "(-2, 1, 0), (-1, 2, 0), (0, 3, 0)", ["extra-root"], R(2, 3)),
    ("sphere-example", "no intersection", ["miss-claimed"], 0),
    ("sphere-example", "(-2, 1, 0), (-1, 2, 1)", ["not-on-object", "coordinate"], R(1, 2)),
    ("sphere-example", "(-2, 1, 0), (-1, 2, 0); first (-1, 2, 0)", ["far-root"], R(2, 3)),
    # a point given as the first hit is one of the points too (marked once as a point)
    ("sphere-exercise-i", "first (-1/2, -1/2, -4)", ["behind-start", "behind-only"], R(1, 3)),
    ("sphere-exercise-i", "(-1/2, -1/2, -4)", ["behind-only"], R(1, 2)),
    ("sphere-exercise-i", "no intersection", ["miss-claimed"], 0),
    ("sphere-exercise-ii", "first (0, 0, -1)", ["behind-start", "missing-root"], R(1, 3)),
    ("sphere-exercise-ii", "(0, 0, -1)", ["missing-root"], R(1, 2)),
    # (1, 1, 0) is nearer (2/3, 2/3, -1/3) than (0, 0, -1): it is told about that one
    ("sphere-exercise-ii", "(1, 1, 0)", ["missing-root", "not-on-object", "coordinate"], 0),
    ("sphere-exercise-iii", "(0, 2, 1), (1, 2, 1)", ["cross-claimed"], R(1, 2)),
    ("sphere-exercise-iii", "no intersection", ["miss-claimed"], 0),
    ("sphere-exercise-iii", "(0, 2, -1)", ["not-on-ray", "coordinate"], 0),
    ("reflect-example", "(-1/√6, 1/√6, -2/√6)", ["reflected-sign"], 0),
    ("reflect-example", "(1/√6, 1/√6, 2/√6)", ["incoming-not-reflected"], 0),
    ("reflect-example", "(-1/√6, -1/√6, -2/√6)", ["incoming-not-reflected"], 0),
    ("reflect-example", "(1, -1, 2)", ["not-unit"], 0),
    ("reflect-example", "(1/√6, 1/√6, -2/√6)", ["coordinate"], 0),
    ("reflect-example", "(0.4, -0.4, 0.8)", ["rounding"], 0),
    ("reflect-exercise", "(-1/10, 1/√2, -7/10)", ["reflected-sign"], 0),
    ("reflect-exercise", "(1/2, -1/√2, 1/2)", ["incoming-not-reflected"], 0),
    ("reflect-exercise", "(1/5, -sqrt(2), 7/5)", ["not-unit"], 0),
    ("reflect-exercise", "(-3/2, -1/√2, 3/2)", ["normal-not-unit"], 0),
    ("reflect-exercise", "(0.1, -0.7072, 0.7)", ["coordinate", "rounding"], 0),
    ("reflect-exercise", "n = (2, 0, -1), R = (1/10, -1/√2, 7/10)", ["not-unit"], R(1, 2)),
    (RS1, "(4/3, -8/3, -8/3), (1/√3, -1/√3, -1/√3)", ["far-root"], R(1, 2)),
    (RS1, "(4, 0, 0), (-1/√3, 1/√3, 1/√3)", ["reflected-sign"], R(1, 2)),
    (RS1, "(4, 0, 0), (-1, -1, -1)", ["incoming-not-reflected"], R(1, 2)),
    (RS1, "(4, 0, 0), (1, -1, -1)", ["not-unit"], R(1, 2)),
    (RS1, "(5, 1, 1), (1/√3, -1/√3, -1/√3)", ["not-on-object", "coordinate"], R(1, 2)),
    (RS1, "(4, 0, 0), (31/√3, -1/√3, -1/√3)", ["normal-not-unit"], R(1, 2)),
    (RS2, "(-2, -2, 7), (-0.379, -0.379, -0.141)", ["coordinate"], R(1, 2)),
    (RS1, "(1/√3, -1/√3, -1/√3)", ["missing-part"], R(1, 2)),  # the hit is asked too
    (RS2, "(-2, -2, 7), " + sp.sstr(_via_v(RS2)), ["wrong-divisor"], R(1, 2)),
    ("plane-example", "t = 1, (2, 0, -2), behind", ["follow-through", "wrong-value"], R(2, 3)),
    ("sphere-example", "tangent at (-1, 2, 0)", ["touch-claimed"], R(1, 3)),
    (RS2, "(-2·85, -4.55, 5.3), (-0.380, -0.914, -0.141)", ["rounding", "far-root"], R(1, 2)),
    (RS2, "(2, 10, 15), (-0.380, -0.914, -0.141)", ["not-on-object", "coordinate"], R(1, 2)),
    ("normal-example-1", "(-5, 0, 0)", ["inward-normal"], 0),
    ("normal-example-1", "(5, 0, 1)", ["coordinate"], 0),
    ("normal-example-2", "(0, 3, 4), (0, 3, 4)", ["not-unit"], R(1, 2)),
    ("normal-example-2", "(0, -3, -4)", ["inward-normal"], 0),
    ("normal-example-2", "(0, 4, 3)", ["coordinate"], 0),
]  # fmt: skip


@pytest.mark.parametrize(("ex", "text", "codes", "score"), MISTAKES)
def test_mistakes_are_diagnosed(ex, text, codes, score):
    v = check_exercise(ex, text)
    assert not v.correct or codes == []
    assert v.codes == codes, (ex, text, v.codes)
    assert v.score == score


def test_every_code_is_produced_somewhere():
    from solver.check import CODES

    made = {c for *_, codes, _ in [(m[0], m[1], m[2], m[3]) for m in MISTAKES] for c in codes}
    made |= {"wrong-value", "hit-claimed"}  # t given wrong (below); a miss (typed problems)
    assert set(CODES) - made == set()
    v = check_exercise("plane-example", "t = 3/2, (5/3, 0, -4/3), behind")
    assert (v.codes, v.score) == (["wrong-value"], R(2, 3))  # a wrong t weighs as a part


# ----- feedback and JSON --------------------------------------------------------------------------


def test_far_root_sentence_in_the_notes_terms():
    v = check_exercise("reflect-sphere-example-1", "(4/3, -8/3, -8/3), (1/√3, -1/√3, -1/√3)")
    assert verdict_json(v)["feedback"] == [
        "Partly right (1/2 of the marks). The answer is hits at (4, 0, 0), "
        "R = (1/√3, −1/√3, −1/√3).",
        "The ray starts at (5, 1, 1), so it meets (4, 0, 0) first (t = 1); (4/3, −8/3, −8/3) "
        "is the second point the line meets (t = 11/3).",
    ]


def test_rounded_too_early_like_the_notes():
    v = check_exercise("reflect-sphere-example-2", "(-2·85, -4.55, 5.3), (-0.380, -0.914, -0.141)")
    details = verdict_json(v)["details"]
    assert details[0] == {
        "code": "rounding",
        "part": "hit",
        "variant": "early-t",
        "text": "(-2·85, -4.55, 5.3) is P(4.85), worked out from t cut short to 4.85; the root "
        "is t = 34/7 ≈ 4.857. Round only at the end: the point is P(34/7).",
    }


def test_json_of_a_check():
    v = check_exercise("plane-example", "(5/3, 0, -4/3), front")
    out = verdict_json(v)
    assert out == {
        "exercise": "plane-example",
        "kind": "plane",
        "answer": "(5/3, 0, -4/3), front",
        "correct": False,
        "score": 0.5,
        "score_exact": "1/2",
        "parts": [
            {
                "name": "point",
                "given": "(5/3, 0, -4/3)",
                "expected": ["5/3", "0", "-4/3"],
                "correct": True,
                "how": "exact",
                "weight": "1/2",
                "asked": True,
                "credit": True,
            },
            {
                "name": "side",
                "given": "front",
                "expected": "behind",
                "correct": False,
                "how": "wrong",
                "weight": "1/2",
                "asked": True,
                "credit": False,
            },
        ],
        "diagnoses": ["wrong-side"],
        "details": [
            {
                "code": "wrong-side",
                "part": "side",
                "variant": "behind",
                "text": "n·v = 3 is positive, so the ray hits the plane from behind, "
                "not from the front.",
            }
        ],
        "feedback": [
            "Partly right (1/2 of the marks). The answer is (5/3, 0, −4/3), t = 2/3, "
            "it hits from behind.",
            "n·v = 3 is positive, so the ray hits the plane from behind, not from the front.",
        ],
        "expected": {"point": ["5/3", "0", "-4/3"], "t": "2/3", "side": "behind"},
        "expected_text": "(5/3, 0, −4/3), t = 2/3, it hits from behind",
        "reading": None,
        "readings": {},
        "tolerance": {"mode": "digits", "relative": None},
        "rule": {
            "rule": "figures",
            "at_least": 2,
            "truncation": True,
            "tolerance": None,
            "source": "default",
        },
        "rule_text": "Rule for numbers (the default): an exact form, or a decimal rounded or cut "
        "short at its last digit with at least 2 significant figures.",
        "follow_through": False,
        "teacher_feedback": [],
    }


def test_both_readings_and_which_was_used():
    line = check_exercise("sphere-exercise-ii", "(0, 0, -1), (2/3, 2/3, -1/3)")
    ray = check_exercise("sphere-exercise-ii", "no intersection")
    assert (line.reading, ray.reading) == ("line", "ray")
    assert verdict_json(ray)["readings"] == {
        "line": {"points": [["0", "0", "-1"], ["2/3", "2/3", "-1/3"]]},
        "ray": {"status": "miss"},
    }
    assert verdict_json(line)["feedback"][-1].startswith(
        "This answer reads the problem as the line"
    )
    assert verdict_json(ray)["feedback"][-1].startswith("This answer reads the problem as the ray")
    i_ray = check_exercise("sphere-exercise-i", "(2.5, 2.5, 2)")
    assert i_ray.correct and i_ray.reading == "ray"


def test_decimal_feedback_shows_the_exact_value():
    v = check_exercise("reflect-example", "(0.408, -0.408, 0.816)")
    assert verdict_json(v)["feedback"][1] == (
        "(0.408, -0.408, 0.816) is (1/√6, −1/√6, 2/√6) ≈ (0.4082, −0.4082, 0.8165) rounded at "
        "its last digit, so it counts; the exact value is (1/√6, −1/√6, 2/√6)."
    )
    assert verdict_json(v)["parts"][0]["how"] == "digits"


def test_tolerance_option():
    assert not check_exercise("sphere-example", "(-2.1, 1, 0), (-1, 2, 0)").correct
    v = check_exercise("sphere-example", "(-2.1, 1, 0), (-1, 2, 0)", tolerance=0.06)
    assert v.correct and verdict_json(v)["tolerance"] == {"mode": "relative", "relative": 0.06}
    assert verdict_json(v)["rule"]["source"] == "option"


# ----- --check on a problem typed in --------------------------------------------------------------


def test_check_solution_for_a_typed_problem():
    s = solve_text("sphere", ray="(-3, 0, 0) + t(1, 1, 0)", sphere="x^2 + y^2 + z^2 = 5")
    assert check_solution(s, "(−2, 1, 0), (-1, 2, 0)").correct
    s = solve_text("plane", ray="(1, 0, 0) + t(1, 0, -2)", plane="x + 2y - z - 3 = 0")
    assert check_solution(s, "(5/3, 0, -4/3)").correct  # the side is not asked
    assert check_solution(s, "(5/3, 0, -4/3), front").codes == ["wrong-side"]


def test_behind_start_for_a_plane_and_a_mirror_sphere():
    s = solve_text("plane", ray="(0, 0, 1) + t(0, 0, 1)", plane="z = 0")  # t = -1
    assert check_solution(s, "(0, 0, 0)").reading == "line"
    assert check_solution(s, "no intersection").reading == "ray"
    s = solve_text("reflect", ray="(0, 0, 0) + t(1, 0, 0)", sphere="x^2 + y^2 + z^2 = 4")
    v = check_solution(s, "(-2, 0, 0), (1, 0, 0)")
    assert v.codes[0] == "behind-start"
    assert check_solution(s, "(2, 0, 0), (-1, 0, 0)").correct


def test_parallel_plane_and_missed_box():
    s = solve_text("plane", ray="(0, 0, 1) + t(1, 0, 0)", plane="z = 0")
    assert check_solution(s, "parallel").correct
    assert check_solution(s, "(1, 0, 1)").codes == ["hit-claimed", "not-on-object"]
    s = solve_text("box", ray="(9, 9, 9) + t(1, 0, 0)", box="(0, 0, 0) to (1, 1, 1)")
    assert check_solution(s, "misses").correct
    assert check_solution(s, "(1, 1, 1)").codes == ["hit-claimed"]


def test_a_wrong_point_is_told_about_the_expected_point_nearest_it():
    """(1.83, 0.83, 0) is near ((1 + √7)/2, (−1 + √7)/2, 0) ≈ (1.823, 0.823, 0), the second
    root, not the first in t: its feedback is about that point and its last digit."""
    solution = solve_text("sphere", ray="(1, 0, 0) + t(1, 1, 0)", sphere="x^2 + y^2 + z^2 = 4")
    v = check_solution(solution, "(1.83, 0.83, 0)")
    s7 = sp.sqrt(7)
    given = {p.name: (p.given, p.expected) for p in v.parts}
    assert given["point 2"] == ("(1.83, 0.83, 0)", Vec3((1 + s7) / 2, (-1 + s7) / 2, 0))
    assert given["point 1"][0] is None
    assert v.codes == ["missing-root", "coordinate", "rounding"]
