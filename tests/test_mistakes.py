# ruff: noqa: E501  (a table of the exact sentences, one a line, is easier to read unwrapped)
"""One catalogue of mistakes (solver/check/mistakes.py): the same slip in a final answer and in a
line of working gets the same code, each side in its own words; a mistake one side named and the
other did not is now named by both."""

from __future__ import annotations

import pytest

from solver.check import CODES, check_exercise
from solver.check.jsonout import verdict_json
from solver.check.mistakes import CATALOGUE, EQUATIONS, T_SIGN
from solver.check.working import check_exercise_working
from solver.words import wording

# (exercise, answer, the answer's diagnosis key, its sentence,
#  a working, its first wrong line, the line's [working] key, its sentence)
SAME = [
    (  # −R
        "reflect-example",
        "(-1/√6, 1/√6, -2/√6)",
        "reflected-sign",
        "(-1/√6, 1/√6, -2/√6) is −R, the reflected direction reversed: R = 2(n·L)n − L = (1/√6, −1/√6, 2/√6). Check the sign of L (it points towards the light, L = −v/‖v‖ = (−1/√6, −1/√6, −2/√6)) and of n·L.",
        ["R = (-1/√6, 1/√6, -2/√6)"],
        1,
        "R-negated",
        "(-1/√6, 1/√6, -2/√6) is −R, the reflected direction reversed: R = 2(n·L)n − L = (1/√6, −1/√6, 2/√6).",
    ),
    (  # the sign of n·L: the working did not name it before
        "reflect-example",
        "(1/√6, 3/√6, 2/√6)",
        "reflected-sign.n-dot-l",
        "(1/√6, 3/√6, 2/√6) is −2(n·L)n − L (or its reverse): R worked out with the wrong sign of n·L. With L = −v/‖v‖ = (−1/√6, −1/√6, −2/√6) pointing towards the light, n·L = −1/√6, and R = 2(n·L)n − L = (1/√6, −1/√6, 2/√6).",
        ["R = (1/√6, 3/√6, 2/√6)"],
        1,
        "R-n-dot-l",
        "(1/√6, 3/√6, 2/√6) is −2(n·L)n − L (or its reverse): R worked out with the wrong sign of n·L. With L = (−1/√6, −1/√6, −2/√6), n·L = −1/√6, and R = 2(n·L)n − L = (1/√6, −1/√6, 2/√6).",
    ),
    (  # R reflected at the far point: the working did not name it before
        "reflect-sphere-example-1",
        "(4, 0, 0), R = (-5/(3√3), 1/(3√3), 1/(3√3))",
        "far-root.reflected",
        "(-5/(3√3), 1/(3√3), 1/(3√3)) is the reflection at (4/3, −8/3, −8/3), the second point the line meets (t = 11/3); the ray starts at (5, 1, 1) and hits (4, 0, 0) first (t = 1), so the light reflects there.",
        ["R = (-5/(3√3), 1/(3√3), 1/(3√3))"],
        1,
        "R-far-point",
        "(-5/(3√3), 1/(3√3), 1/(3√3)) is the reflection at (4/3, −8/3, −8/3), the second point the line meets (t = 11/3); the ray hits (4, 0, 0) first (t = 1), so the light reflects there: R = (1/√3, −1/√3, −1/√3).",
    ),
    (  # R from n over ‖v‖ (the notes' slip): the working named it only on the n line
        "reflect-sphere-example-2",
        "(-2, -2, 7), R = (-19/(7√14), -33/(7√14), 4/√14)",
        "wrong-divisor.v",
        "(-19/(7√14), -33/(7√14), 4/√14) is R worked out with n = (−2/√14, −2/√14, 7/√14), the normal divided by ‖v‖ = √14: the unit normal is (P − C) over the radius r = √57, not over ‖v‖, so n = (−2/√57, −2/√57, 7/√57); then R = (−27/(19√14), −65/(19√14), −10/(19√14)).",
        ["R = (-19/(7√14), -33/(7√14), 4/√14)"],
        1,
        "n-over-v",
        "n was divided by ‖v‖ = √14; divide by its own length, r = √57: n = (−2/√57, −2/√57, 7/√57).",
    ),
    (  # the normal at the far point: the answer did not name it before
        "reflect-sphere-example-1",
        "(4, 0, 0), R = (1/√3, -1/√3, -1/√3), n = (1/3, -2/3, -2/3)",
        "far-root.normal",
        "(1/3, -2/3, -2/3) is the normal at (4/3, −8/3, −8/3), the second point the line meets (t = 11/3); the ray starts at (5, 1, 1) and hits (4, 0, 0) first (t = 1), so n = (1, 0, 0).",
        ["n = (1/3, -2/3, -2/3)"],
        1,
        "n-far-point",
        "(1/3, -2/3, -2/3) is the normal at (4/3, −8/3, −8/3), the second point the line meets; the ray hits (4, 0, 0) first, so n = (1, 0, 0).",
    ),
    (  # P − C over its length squared: one code, whichever side's sentence
        "normal-example-2",
        "(0, 3, 4), (0, 3/25, 4/25)",
        "wrong-divisor.normal-squared",
        "(0, 3/25, 4/25) is the normal divided by its length squared, 25: divide by its length 5, n = (0, 3/5, 4/5).",
        ["n = (0, 3, 4)/25"],
        1,
        "n-not-unit-sphere",
        "(0, 3, 4)/25 points the right way but is not a unit vector: divide P − C by its length, r = 5: n = (0, 3/5, 4/5).",
    ),
    (  # L along v
        "reflect-sphere-example-1",
        "(4, 0, 0), R = (1/√3, -1/√3, -1/√3), L = (-1/√3, -1/√3, -1/√3)",
        "reflected-sign.light",
        "(-1/√3, -1/√3, -1/√3) points away from the light: L points towards the light, L = −v/‖v‖ = (1/√3, 1/√3, 1/√3).",
        ["L = (-1/√3, -1/√3, -1/√3)"],
        1,
        "L-sign",
        "(-1/√3, -1/√3, -1/√3) points along v, away from the light: L points towards the light, L = −v/‖v‖ = (1/√3, 1/√3, 1/√3).",
    ),
    (  # the sign of one component: the working's code now says 'sign'
        "reflect-example",
        "(1/√6, -1/√6, -2/√6)",
        "coordinate.sign",
        "In (1/√6, -1/√6, -2/√6) the z-coordinate has the wrong sign: the answer is (1/√6, −1/√6, 2/√6).",
        ["R = (1/√6, -1/√6, -2/√6)"],
        1,
        "component",
        "R = (1/√6, −1/√6, 2/√6): its z-component is 2/√6, not -2/√6.",
    ),
    (  # the root's sign: the answer said only 'not right' before
        "plane-example",
        "t = -2/3, (5/3, 0, -4/3), behind",
        "wrong-value.t-sign",
        "t = -2/3 has the wrong sign: t = 2/3.",
        ["3t = 2", "t = -2/3"],
        2,
        "t-sign",
        "t = 2/3, not -2/3: the sign is wrong.",
    ),
    (  # one root of two but for its sign: the working said 't-not-solutions' before
        "sphere-example",
        "t = -1, t = 2",
        "wrong-value.t-sign",
        "t = -1 has the wrong sign: t = 1.",
        ["t = -1, t = 2"],
        1,
        "t-sign",
        "t = 1, not -1: the sign is wrong.",
    ),
]


@pytest.mark.parametrize(
    ("exercise", "answer", "key", "said", "lines", "line", "working_key", "working_said"), SAME
)
def test_the_same_slip_gets_the_same_code_in_an_answer_and_in_a_working(
    exercise, answer, key, said, lines, line, working_key, working_said
):
    verdict = check_exercise(exercise, answer)
    assert [d.key for d in verdict.diagnoses] == [key]
    assert [d["text"] for d in verdict_json(verdict)["details"]] == [said]
    check = check_exercise_working(exercise, "\n".join(lines))
    assert check.first_wrong == line
    wrong = check.lines[line - 1]
    slips = [f for f in wrong.findings if not f.ok]
    assert [(f.key, f.mistake) for f in slips] == [(working_key, key)]
    assert wrong.why() == working_said


def test_every_mistake_has_its_code_and_both_sentences():
    diagnosis, working = wording()["diagnosis"], wording()["working"]
    for mistake in (*CATALOGUE, T_SIGN):
        assert mistake.code in CODES, mistake
        assert mistake.key in diagnosis, mistake
        assert mistake.working in working, mistake
    assert len({(m.of, m.key) for m in CATALOGUE}) == len(CATALOGUE)  # each defined once
    for mistake in EQUATIONS:  # only a working shows them: their code is their sentence's key
        assert (mistake.key, mistake.working in working) == (mistake.working, True)


@pytest.mark.parametrize(
    ("lines", "why"),
    [
        (
            ["(1 + t) + 2(0) - (-2t) - 3 = 0", "3t = -2"],
            "−2 was moved to the other side without changing its sign.",
        ),
        (
            ["(1 + t) + 2(0) - (-2t) - 3 = 0", "t = -4/3"],
            "−3 was moved to the other side without changing its sign.",
        ),
    ],
)
def test_a_term_moved_without_its_sign_is_one_mistake_in_an_equation_and_in_t(lines, why):
    check = check_exercise_working("plane-example", "\n".join(lines))
    slips = [f for f in check.lines[1].findings if not f.ok]
    assert [(f.key, f.mistake) for f in slips] == [("moved-sign", "moved-sign")]
    assert check.lines[1].why() == why


def test_one_walk_of_the_catalogue_counts_a_multiple_only_where_the_mistake_allows_it():
    """first(): the same walk for answers and workings, each with its own number rule. An
    'exact' mistake is met only by its value (−R, not −2R), a 'positive' one by any positive
    multiple (2v for R = v), a 'longer' one only by a multiple that is not a unit vector (2R)."""
    from solver import catalogue
    from solver.check.graph import graph_of
    from solver.check.mistakes import first, known_of, wrong_values
    from solver.check.working.expect import multiple_of
    from solver.core.exact import is_unit, same

    known = known_of(graph_of(catalogue.get("reflect-example").solve()))
    R, v = known.R, known.v

    def walked(given):
        return first(
            wrong_values("R", known),
            lambda w: same(given, w),
            lambda w: multiple_of(given, w, "positive"),
            lambda: is_unit(given),
        )

    def key(given):
        found = walked(given)
        return found[0].key if found is not None else None

    assert [key(g) for g in (-R, -2 * R, 2 * v, 2 * R, R)] == [
        "reflected-sign",
        None,
        "incoming-not-reflected.v",
        "not-unit",
        None,
    ]
    values = walked(2 * v)[1]  # type: ignore[index]
    assert (values["incoming"], values["reflected"], values["light"]) == (v, R, known.L)
