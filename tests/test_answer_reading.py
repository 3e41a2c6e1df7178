"""What the answer reader reads an answer as, where it read some wrong: a negated claim
(``does not miss``: it meets), a claim that it meets with no point (``the ray does intersect the
sphere``), a label word after its point (``(-1, 2, 0) first, then …``), the notes' chain
label = formula = value (``R = 2(n·L)n − L = (…)``), and the entry and exit t (``t_in = 3``).
Each is marked as the same claim written the plain way is: exact scores, codes, sentences and
exit codes."""

from __future__ import annotations

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.check import check_exercise
from solver.check.feedback import sentences
from solver.cli.app import app
from solver.errors import ParseError
from solver.parse.answer import parse_answer
from solver.parse.answer.vocabulary import claims

R = sp.Rational

MISSING_II = [
    "Not right. The answer is (0, 0, −1) and (2/3, 2/3, −1/3).",
    "The ray does not meet it: the answer is no intersection.",
    "Read as the ray itself (t ≥ 0), only the points ahead of its start count: the answer is "
    "then no intersection.",
]
RIGHT_II = [
    "Right: no intersection.",
    "This answer reads the problem as the ray itself (t ≥ 0): only the points ahead of its start "
    "count.",
]
FIRST_WRONG = [
    "Partly right (2/3 of the marks). The answer is (−2, 1, 0) and (−1, 2, 0), first (−2, 1, 0).",
    "The ray starts at (−3, 0, 0), so it meets (−2, 1, 0) first (t = 1); (−1, 2, 0) is the second "
    "point the line meets (t = 2).",
]
FIRST_RIGHT = ["Right: (−2, 1, 0) and (−1, 2, 0), first (−2, 1, 0)."]
BOX_RIGHT = "Right: enters at (5, 4, 3), leaves at (2, 1, 0)."
BOX_SWAPPED = [
    "Not right. The answer is enters at (5, 4, 3), leaves at (2, 1, 0).",
    "Entry and exit are swapped: the ray enters the box at (5, 4, 3) and leaves it at (2, 1, 0) "
    "(it enters at the smaller t).",
]
T_AS_POINTS = (
    "The question asks where the ray meets it: each t given is read as the point P(t) of the "
    "ray there. Write the point itself too."
)
R_RIGHT = ["Right: R = (1/√6, −1/√6, 2/√6)."]


def marked(exercise: str, answer: str):
    v = check_exercise(exercise, answer)
    return v.score, v.codes, sentences(v)


# ----- 1. negation, read in one place --------------------------------------------------------


@pytest.mark.parametrize(
    ("words", "said"),
    [
        ("does not miss", ["meet"]),
        ("doesnt miss", ["meet"]),
        ("never misses", ["meet"]),
        ("cannot miss", ["meet"]),
        ("misses", ["miss"]),
        ("no intersection", ["miss"]),
        ("does not meet", ["miss"]),
        ("does not intersect the sphere", ["miss"]),
        ("hits nothing", ["miss"]),
        ("none", ["miss"]),
        ("intersects", ["meet"]),
        ("does not hit the front", ["meet", "behind"]),
        ("not from behind", ["front"]),
        ("not parallel", ["meet"]),
        ("does not cross", ["miss"]),
        ("does not touch", ["miss"]),
        ("does not just touch", ["cross"]),
        ("not tangent", [None]),
        ("not contained", [None]),
    ],
)
def test_each_claim_of_a_run_of_words_with_its_negation(words, said):
    assert claims(words.split()) == said


@pytest.mark.parametrize(
    "answer",
    [
        "it does not miss the sphere",
        "it doesn't miss",
        "never misses",
        "The ray does intersect the sphere",
        "it meets the sphere",
    ],
)
def test_a_claim_that_it_meets_a_sphere_the_ray_misses_is_wrong(answer):
    assert marked("sphere-exercise-ii", answer) == (0, ["missing-part"], MISSING_II)


@pytest.mark.parametrize(
    "answer", ["no intersection", "does not meet the sphere", "the ray hits nothing", "misses"]
)
def test_a_miss_said_any_way_is_right_for_a_ray_that_misses(answer):
    assert marked("sphere-exercise-ii", answer) == (1, [], RIGHT_II)


def test_a_claim_that_it_meets_with_no_point_asks_for_the_points():
    assert marked("sphere-example", "the ray does intersect the sphere") == (
        0,
        ["missing-root"],
        [
            "Not right. The answer is (−2, 1, 0) and (−1, 2, 0).",
            "The line meets the sphere at two points: (−2, 1, 0) (t = 1) is missing.",
            "The line meets the sphere at two points: (−1, 2, 0) (t = 2) is missing.",
        ],
    )


def test_it_meets_beside_a_point_is_only_the_point():
    plain, said = parse_answer("(-2, 1, 0)"), parse_answer("it meets the sphere at (-2, 1, 0)")
    assert [(p.kind, p.value, p.label) for p in said.pieces] == [
        (p.kind, p.value, p.label) for p in plain.pieces
    ]


@pytest.mark.parametrize(
    ("exercise", "answer", "score", "codes", "said"),
    [
        (
            "plane-example",
            "(5/3, 0, -4/3), it does not hit the front",
            1,
            [],
            ["Right: (5/3, 0, −4/3), t = 2/3, it hits from behind."],
        ),
        (
            "plane-example",
            "(5/3, 0, -4/3), not from behind",
            R(1, 2),
            ["wrong-side"],
            [
                "Partly right (1/2 of the marks). The answer is (5/3, 0, −4/3), t = 2/3, it hits "
                "from behind.",
                "n·v = 3 is positive, so the ray hits the plane from behind, not from the front.",
            ],
        ),
        (
            "plane-example",
            "(5/3, 0, -4/3), not parallel, behind",
            1,
            [],
            ["Right: (5/3, 0, −4/3), t = 2/3, it hits from behind."],
        ),
        (
            "box-example-1",
            "it doesn't miss the box",
            0,
            ["missing-part"],
            [
                "Not right. The answer is (5, 2, −2).",
                "The answer gives no point: the answer is (5, 2, −2).",
            ],
        ),
        (
            "box-exercise",
            "the ray does not miss the box",
            0,
            ["missing-root"],
            [
                "Not right. The answer is enters at (5, 4, 3), leaves at (2, 1, 0).",
                "The answer does not say where the ray enters the box: at (5, 4, 3), when t = 3.",
                "The answer does not say where the ray leaves the box: at (2, 1, 0), when t = 6.",
            ],
        ),
        (
            "sphere-example",
            "it does not touch the sphere",
            0,
            ["miss-claimed"],
            [
                "Not right. The answer is (−2, 1, 0) and (−1, 2, 0).",
                "The ray does meet the sphere: at (−2, 1, 0) and (−1, 2, 0).",
            ],
        ),
        (
            "sphere-exercise-iii",
            "it does not just touch the sphere",
            0,
            ["missing-part", "cross-claimed"],
            [
                "Not right. The answer is (0, 2, 1).",
                "The answer gives no point: the answer is (0, 2, 1).",
                "The ray only touches the sphere, at (0, 2, 1) (t = 3 is a double root): it does "
                "not go through it, so there is no second point.",
            ],
        ),
    ],
)
def test_negations_of_every_kind(exercise, answer, score, codes, said):
    assert marked(exercise, answer) == (score, codes, said)


def test_not_tangent_alone_says_nothing_to_mark_and_is_refused():
    with pytest.raises(ParseError) as err:
        parse_answer("not tangent")
    assert err.value.message == (
        "'not tangent' says only what the ray does not do: say how it meets it (where), or that "
        "it does not (no intersection)"
    )
    assert err.value.column == 0


def test_not_tangent_beside_the_points_is_only_the_points():
    assert marked("sphere-example", "not tangent, (-2, 1, 0), (-1, 2, 0)") == (
        1,
        [],
        ["Right: (−2, 1, 0) and (−1, 2, 0)."],
    )


# ----- 2. a label word after its point ---------------------------------------------------------


@pytest.mark.parametrize(
    "answer",
    [
        "first (-1, 2, 0), then (-2, 1, 0)",
        "(-1, 2, 0) first, then (-2, 1, 0)",
        "(-2,1,0) is hit second and (-1,2,0) first",
        "(-1, 2, 0) is met first and (-2, 1, 0) second",
        "(-1, 2, 0) is hit first, (-2, 1, 0)",
        "(-1, 2, 0) first (-2, 1, 0) second",
        "(-1, 2, 0) nearest, (-2, 1, 0)",
    ],
)
def test_a_wrong_first_point_is_wrong_whichever_side_first_stands(answer):
    assert marked("sphere-example", answer) == (R(2, 3), ["far-root"], FIRST_WRONG)


@pytest.mark.parametrize(
    "answer",
    [
        "first (-2, 1, 0), then (-1, 2, 0)",
        "(-2, 1, 0) first, then (-1, 2, 0)",
        "(-1, 2, 0) is hit second and (-2, 1, 0) first",
        "(-2, 1, 0) is nearest, (-1, 2, 0)",
        "the ray hits (-2, 1, 0) first and then (-1, 2, 0)",
    ],
)
def test_a_right_first_point_is_right_whichever_side_first_stands(answer):
    assert marked("sphere-example", answer) == (1, [], FIRST_RIGHT)


@pytest.mark.parametrize(
    ("answer", "labels"),
    [
        ("(-1, 2, 0) first, then (-2, 1, 0)", ["first", None]),
        ("(-2,1,0) is hit second and (-1,2,0) first", [None, "first"]),
        ("(5, 4, 3) entry, (2, 1, 0) exit", ["entry", "exit"]),
        ("(5, 4, 3) is where it enters and (2, 1, 0) where it leaves", ["entry", "exit"]),
        ("enters at (5, 4, 3) and leaves at (2, 1, 0)", ["entry", "exit"]),
        ("(5/3, 0, -4/3) in front", [None]),
    ],
)
def test_the_label_each_point_gets(answer, labels):
    assert [p.label for p in parse_answer(answer).of("point")] == labels


def test_box_labels_after_the_points_are_judged_as_before_them():
    assert marked("box-exercise", "(5, 4, 3) entry, (2, 1, 0) exit") == (1, [], [BOX_RIGHT])
    swapped = "(2, 1, 0) is where it enters and (5, 4, 3) where it leaves"
    assert marked("box-exercise", swapped) == (0, ["entry-exit-swapped"], BOX_SWAPPED)


# ----- 3. label = formula = value --------------------------------------------------------------


@pytest.mark.parametrize(
    "answer",
    [
        "R = 2(n·L)n − L = (1/√6, -1/√6, 2/√6)",
        "R = -L + 2(n·L)n = (1/√6, -1/√6, 2/√6)",
        "R = 2(n.L)n - L = (1/√6, -1/√6, 2/√6)",
    ],
)
def test_the_notes_formula_for_r_before_its_value_is_working(answer):
    assert marked("reflect-example", answer) == (1, [], R_RIGHT)
    read = parse_answer(answer)
    assert read.reasons == (answer[: answer.rindex("=")].strip(),)
    assert [(p.kind, p.label) for p in read.pieces] == [("point", "reflected")]


def test_a_formula_before_a_wrong_value_is_not_marked_the_value_is():
    score, codes, said = marked("reflect-example", "R = 2(n·L)n − L = (-1/√6, 1/√6, -2/√6)")
    assert (score, codes) == (0, ["reflected-sign"])
    assert said[0] == "Not right. The answer is R = (1/√6, −1/√6, 2/√6)."


def test_the_unit_normal_after_its_formula():
    assert marked("normal-example-2", "n = (P - C)/r = (0, 3/5, 4/5)") == (
        1,
        [],
        ["Right: n = (0, 3, 4), unit normal (0, 3/5, 4/5)."],
    )


def test_the_quadratic_formula_before_the_roots():
    read = parse_answer("t = (-b ± √Δ)/2a = (3 ± 1)/2")
    assert read.reasons == ("t = (-b ± √Δ)/2a",)
    assert [(p.label, p.value) for p in read.pieces] == [("t", 2), ("t", 1)]
    assert marked("sphere-example", "t = (-b ± √Δ)/2a = (3 ± 1)/2") == (
        1,
        [],
        ["Right: (−2, 1, 0) and (−1, 2, 0).", T_AS_POINTS],
    )


@pytest.mark.parametrize(
    ("answer", "message"),
    [
        # a formula with a value in it is not set aside: nothing is worked out
        ("R = 2(1/√6)(0, 1, 0) − L = (1/√6, -1/√6, 2/√6)", "unexpected word 'L'"),
        ("t = 6/2 = 3", "unexpected '=' in an answer"),
        # the formula alone is working, not an answer
        ("R = 2(n·L)n − L", "the answer gives only a reason: give the answer itself too"),
    ],
)
def test_what_is_not_a_formula_in_names_stays_as_it_was(answer, message):
    with pytest.raises(ParseError) as err:
        parse_answer(answer)
    assert err.value.message == message


def test_two_values_with_or_are_no_chain():
    read = parse_answer("t = 1 or t = 2")
    assert (read.reasons, [(p.label, p.value) for p in read.pieces]) == ((), [("t", 1), ("t", 2)])


# ----- 4. t_in and t_out -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("answer", "labels"),
    [
        ("t_in = 3, t_out = 6", ["entry", "exit"]),
        ("t_entry = 3, t_exit = 6", ["entry", "exit"]),
        ("t_enter = 3, t_leave = 6", ["entry", "exit"]),
        ("enters at t = 3, leaves at t = 6", ["entry", "exit"]),
        ("t = 3 entry, t = 6 exit", ["entry", "exit"]),
        ("t = 3, t = 6", ["t", "t"]),
    ],
)
def test_the_entry_and_exit_t(answer, labels):
    assert [p.label for p in parse_answer(answer).of("number")] == labels


@pytest.mark.parametrize(
    "answer", ["t_in = 3, t_out = 6", "t_entry = 3, t_exit = 6", "t_out = 6, t_in = 3"]
)
def test_t_in_and_t_out_are_marked_as_the_entry_and_exit(answer):
    assert marked("box-exercise", answer) == (1, [], [BOX_RIGHT, T_AS_POINTS])


@pytest.mark.parametrize(
    "answer",
    ["t_in = 6, t_out = 3", "enters at t = 6, leaves at t = 3", "t = 6 entry, t = 3 exit"],
)
def test_entry_and_exit_t_swapped(answer):
    assert marked("box-exercise", answer) == (
        0,
        ["entry-exit-swapped"],
        [*BOX_SWAPPED, T_AS_POINTS],
    )


# ----- the command line: the verdicts and exit codes -------------------------------------------


@pytest.mark.parametrize(
    ("exercise", "answer", "first_line", "code"),
    [
        (
            "sphere-exercise-ii",
            "it does not miss the sphere",
            "Not right. The answer is (0, 0, -1) and (2/3, 2/3, -1/3).",
            1,
        ),
        ("sphere-exercise-ii", "does not meet", "Right: no intersection.", 0),
        (
            "sphere-example",
            "(-1, 2, 0) first, then (-2, 1, 0)",
            "Partly right (2/3 of the marks). The answer is (-2, 1, 0) and (-1, 2, 0), first",
            1,
        ),
        (
            "reflect-example",
            "R = 2(n·L)n − L = (1/√6, -1/√6, 2/√6)",
            "Right: R = (1/sqrt(6), -1/sqrt(6), 2/sqrt(6)).",
            0,
        ),
        (
            "box-exercise",
            "t_in = 3, t_out = 6",
            "Right: enters at (5, 4, 3), leaves at (2, 1, 0).",
            0,
        ),
    ],
)
def test_the_check_command(exercise, answer, first_line, code):
    result = CliRunner().invoke(app, ["check", exercise, answer, "--plain"])
    assert (result.exit_code, result.output.splitlines()[0]) == (code, first_line)


def test_the_check_command_refuses_not_tangent_alone():
    result = CliRunner().invoke(app, ["check", "sphere-exercise-iii", "not tangent", "--plain"])
    assert result.exit_code == 2
    assert result.output.splitlines()[0] == (
        "raysolve: error: 'not tangent' says only what the ray does not do: say how it meets it "
        "(where), or that it does not (no intersection) at column 1; write every point where it "
        "meets the sphere, as in (-2, 1, 0), (-1, 2, 0) (or the t values: t = 1, t = 2, or "
        "t = (3 ± √5)/2); first (…) names the point met first; a miss is no intersection"
    )


@pytest.mark.parametrize(
    ("kind", "fields", "answer", "said"),
    [
        (
            "cylinder",
            {"ray": "(-5,5,0)+t(1,0,0)", "cylinder": "from (0,0,0) to (0,2,0) radius 1"},
            "it misses the cylinder",
            "Right: no intersection.",
        ),
        (
            "triangle",
            {"ray": "(2,2,5)+t(0,0,-1)", "triangle": "(0,0,0), (1,0,0), (0,1,0)"},
            "the ray does not meet the triangle",
            "Right: no intersection.",
        ),
        (
            "cylinder",
            {"ray": "(-5,1,0)+t(1,0,0)", "cylinder": "from (0,0,0) to (0,2,0) radius 1"},
            "it meets the cylinder at (-1, 1, 0) and (1, 1, 0)",
            "Right: (−1, 1, 0) and (1, 1, 0).",
        ),
    ],
)
def test_every_shapes_noun_is_a_word_of_an_answer(kind, fields, answer, said):
    from solver.api import solve_text
    from solver.check import check_solution, sentences

    assert sentences(check_solution(solve_text(kind, **fields), answer))[0] == said


# ----- words that are no answer: said as words, with the word meant ------------------------------

PLANE_HOW = (
    "write the point and the side, as in (5/3, 0, -4/3), behind (or x = 5/3, y = 0, z = -4/3, "
    "behind; t = 2/3 may go with it), or no intersection"
)


@pytest.mark.parametrize(
    ("answer", "message", "hint"),
    [
        # a letter among words is a word, not a look-alike of a digit
        ("I dont know", "unknown word 'I' in an answer", PLANE_HOW),
        ("I think it misses", "unknown word 'I' in an answer", PLANE_HOW),
        ("no idea", "unknown word 'idea' in an answer", PLANE_HOW),
        # a misspelt word of the answer's: the word meant
        (
            "(5/3, 0, -4/3), bheind",
            "unknown word 'bheind' in an answer",
            "did you mean 'behind'? " + PLANE_HOW,
        ),
        (
            "no intersectoin",
            "unknown word 'intersectoin' in an answer",
            "did you mean 'intersection'? " + PLANE_HOW,
        ),
        # a look-alike among numbers is still one
        ("(5/3, O, -4/3), behind", "'O' is the letter O, not the number 0", "type the digit 0"),
        ("(l, 0, 0)", "'l' is the letter l, not the number 1", "type the digit 1"),
        # an e with no power after it, where the e touches its number
        (
            "(2.5e, 0, 0)",
            "'2.5e' has no digits after the e",
            "write a power of ten as in 2.5e-3, or leave out the e",
        ),
    ],
)
def test_words_no_answer_is_made_of(answer, message, hint):
    with pytest.raises(ParseError) as err:
        check_exercise("plane-example", answer)
    assert (err.value.message, err.value.hint) == (message, hint)


@pytest.mark.parametrize(
    "answer", ["(5/3, 0, -4/3) - back", "(5/3, 0, -4/3) – from behind", "(5/3, 0, -4/3) —behind"]
)
def test_a_dash_between_the_point_and_its_side_is_a_separator(answer):
    """It was "unexpected word 'back'": the dash was read as a minus."""
    v = check_exercise("plane-example", answer)
    assert (v.score, v.codes) == (1, [])


def test_a_dash_before_other_words_is_still_a_minus():
    v = check_exercise("reflect-example", "R = 2(n·L)(n) - L = (1/√6, -1/√6, 2/√6)")
    assert (v.score, v.codes) == (1, [])


@pytest.mark.parametrize(
    ("answer", "score", "codes"),
    [
        ("P(t = 2/3) = (5/3, 0, -4/3), behind", 1, []),
        ("P(t=2/3) = (5/3, 0, -4/3) behind", 1, []),
        # the t it names is marked as P(7) = … is: it was dropped, and the answer was Right
        ("P(t = 7) = (5/3, 0, -4/3), behind", R(2, 3), ["wrong-value"]),
        ("P(7) = (5/3, 0, -4/3), behind", R(2, 3), ["wrong-value"]),
    ],
)
def test_the_t_named_in_p_of_t_is_the_point_s_t(answer, score, codes):
    v = check_exercise("plane-example", answer)
    assert (v.score, v.codes) == (score, codes)
