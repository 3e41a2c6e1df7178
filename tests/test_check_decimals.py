"""Number rules and decimal feedback that is always true: too few figures, cut short, wrong in
the last digit, rounded too early, outside the tolerance, and wrong outright are told apart."""

from __future__ import annotations

import pytest
import sympy as sp

from solver.check import check_exercise, sentences, verdict_json
from solver.check.numbers import agree, near_miss, written
from solver.check.rules import Rules, RulesError, from_table, relative_option
from solver.parse import parse_number, tokenize

R = sp.Rational


def w(text: str):
    return written(parse_number(text), tokenize(text)[:-1])


def rule(**table) -> Rules:
    return from_table(table, "course")


# ----- the rules themselves -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "exact", "rules", "how"),
    [
        ("1.67", R(5, 3), rule(), "digits"),
        ("1.66", R(5, 3), rule(), "truncated"),
        ("1.66", R(5, 3), rule(truncation=False), None),
        ("1.7", R(5, 3), rule(at_least=3), None),
        ("1.667", R(5, 3), rule(at_least=3), "digits"),
        ("1.67", R(5, 3), rule(rule="places", at_least=2), "digits"),
        ("1.7", R(5, 3), rule(rule="places", at_least=2), None),
        ("12.35", R(247, 20), rule(rule="places", at_least=2), "exact"),
        ("0.41", 1 / sp.sqrt(6), rule(rule="places", at_least=2), "digits"),
        ("0.4", 1 / sp.sqrt(6), rule(rule="places", at_least=1), "digits"),
        ("1.7", R(5, 3), rule(rule="relative", tolerance=0.05), "tolerance"),
        ("2", R(5, 3), rule(rule="relative", tolerance=0.05), None),
        ("2", R(5, 3), rule(rule="absolute", tolerance=0.5), "tolerance"),
        ("5/3", R(5, 3), rule(rule="absolute", tolerance=0.001), "exact"),
        ("0.5", R(1, 2), rule(at_least=5), "exact"),  # exactly the value: always right
    ],
)
def test_each_rule_judges_a_decimal(text, exact, rules, how):
    assert agree(w(text), exact, rules) == how


def test_bad_rule_tables_are_refused_in_one_line():
    for table, message in [
        ({"rul": "figures"}, "has no key 'rul'"),
        ({"rule": "digits"}, "rule must be one of figures, places"),
        ({"at_least": 2.5}, "at_least must be a whole number"),
        ({"truncation": "no"}, "truncation must be true or false"),
        ({"rule": "relative"}, "needs a tolerance"),
        ({"rule": "relative", "tolerance": 1.5}, "between 0 and 1"),
        ({"rule": "absolute", "tolerance": 0}, "must be positive"),
        ({"tolerance": 0.01}, 'tolerance goes with rule = "relative" or "absolute"'),
    ]:
        with pytest.raises(RulesError, match=message):
            from_table(table, "course")
    with pytest.raises(RulesError, match="between 0 and 1"):
        relative_option(2.0)


# ----- near misses, told apart --------------------------------------------------------------------


def test_too_few_figures_is_not_called_anything_else():
    assert near_miss(w("0.4"), 1 / sp.sqrt(6)) == {
        "why": "few", "figures": 1, "places": 1, "at_least": 2, "suggest": "0.41"
    }  # fmt: skip
    assert near_miss(w("0.4"), 1 / sp.sqrt(6), rule(rule="places", at_least=3))["why"] == (
        "few-places"
    )
    assert near_miss(w("0.408"), 1 / sp.sqrt(6), rule(rule="places", at_least=4))["suggest"] == (
        "0.4082"
    )


def test_a_sign_slip_is_never_a_rounding_slip():
    assert near_miss(w("-0.1"), R(1, 10)) is None
    assert near_miss(w("-1.67"), R(5, 3)) is None
    assert near_miss(w("1.9"), R(-2)) is None


def test_a_value_that_could_be_written_exactly_has_nothing_to_round():
    assert near_miss(w("-1.9"), sp.Integer(-2)) is None  # -2.0 was there to be written
    assert near_miss(w("7.49"), R(15, 2)) is None
    assert near_miss(w("0.69"), R(7, 10)) is None


def test_last_digit_truncated_fewer_and_tolerance():
    assert near_miss(w("1.668"), R(5, 3)) == {"why": "last-digit", "suggest": "1.667"}
    assert near_miss(w("1.66"), R(5, 3), rule(truncation=False)) == {
        "why": "truncated", "suggest": "1.67"
    }  # fmt: skip
    assert near_miss(w("4.850"), R(34, 7)) == {"why": "fewer", "figures": 3, "written": 4}
    assert near_miss(w("1.66"), R(5, 3), relative_option(0.001)) == {
        "why": "tolerance", "off": "0.0067", "allowed": "0.0017"
    }  # fmt: skip
    assert near_miss(w("1.2"), R(5, 3), relative_option(0.001)) is None  # far off: wrong
    assert near_miss(w("1.6"), R(5, 3)) is None  # right (cut short): not a miss at all
    assert near_miss(w("1"), R(2, 3)) is None  # a whole number for 2/3: another size


# ----- the cases the issue saw, with the sentences a student reads -------------------------------


def test_too_few_figures_is_not_not_a_unit_vector():
    v = check_exercise("reflect-example", "(0.4, -0.4, 0.8)")
    assert (v.codes, v.diagnoses[0].variant) == (["rounding"], "few")
    assert sentences(v)[1] == (
        "(0.4, -0.4, 0.8) has too few significant figures: the rule asks for at least 2. It is "
        "right to the digits written, so give (0.41, -0.41, 0.82), or the exact value "
        "(1/√6, −1/√6, 2/√6) ≈ (0.4082, −0.4082, 0.8165)."
    )
    for ex, answer in [
        ("reflect-sphere-example-1", "(4, 0, 0), (0.6, -0.6, -0.6)"),
        ("reflect-sphere-example-2", "(-2, -2, 7), (-0.4, -0.9, -0.1)"),
    ]:
        v = check_exercise(ex, answer)
        assert (v.codes, v.diagnoses[0].variant, v.score) == (["rounding"], "few", R(1, 2))


def test_a_sign_error_is_said_to_be_one():
    v = check_exercise("reflect-exercise", "(-0.1, -0.707, 0.7)")
    assert (v.codes, v.diagnoses[0].variant) == (["coordinate"], "sign")
    assert sentences(v)[1] == (
        "In (-0.1, -0.707, 0.7) the x-coordinate has the wrong sign: the answer is "
        "(1/10, −1/√2, 7/10)."
    )
    v = check_exercise("sphere-example", "(-1.9, 1, 0), (-1, 2, 0)")
    assert v.codes == ["coordinate"]
    assert not any("in its last digit" in line for line in sentences(v))


def test_tolerance_rule_says_how_far_off_not_figures():
    v = check_exercise("plane-example", "(1.66, 0, -1.33), behind", 0.001)
    text = sentences(v)
    assert "significant figures" not in " ".join(text)
    assert text[2] == (
        "1.66 is 0.0067 from 5/3 ≈ 1.667, more than the tolerance allows (±0.0017): give more "
        "digits, or the exact value."
    )
    assert text[-1] == (
        "Rule for numbers (--tolerance): any number within 0.1% of the exact value (a relative "
        "tolerance of 0.001)."
    )


def test_truncation_can_be_turned_off():
    from solver.check.settings import course_from

    assert check_exercise("plane-example", "(1.6, 0, -1.3), behind").correct
    strict = course_from({"numbers": {"truncation": False}})
    v = check_exercise("plane-example", "(1.6, 0, -1.3), behind", course=strict)
    assert (v.correct, v.codes, v.diagnoses[0].variant) == (False, ["rounding"], "truncated")
    assert sentences(v)[1] == (
        "(1.6, 0, -1.3) is (5/3, 0, −4/3) ≈ (1.667, 0, −1.333) cut short rather than rounded, "
        "and the rule in force asks for rounding: rounded at the same digit it is (1.7, 0, -1.3)."
    )
    assert sentences(v)[-1] == (
        "Rule for numbers (the course's): an exact form, or a decimal rounded at its last digit "
        "with at least 2 significant figures."
    )


def test_wrong_in_the_last_digit():
    v = check_exercise("plane-example", "(1.668, 0, -1.333), behind")
    assert v.codes == ["coordinate", "rounding"]
    assert sentences(v)[2] == (
        "1.668 is wrong in its last digit: 5/3 ≈ 1.667 is 1.667 to the same digit. Round once, "
        "at the end, from the exact value (or from one with more digits)."
    )


def test_rounded_too_early_is_said_only_when_reproduced():
    # P(4·85), the notes' own slip: the point from t rounded too early
    v = check_exercise("reflect-sphere-example-2", "(-2·85, -4.55, 5.3), (-0.380, -0.914, -0.141)")
    assert v.diagnoses[0].variant == "early-t"
    # R from the unit normal rounded to two places, n ≈ (0.89, 0, -0.45) off the mirror 2x − z = −2
    n = [R(89, 100), 0, R(-45, 100)]
    light = [R(-1, 2), 1 / sp.sqrt(2), R(-1, 2)]
    k = 2 * sum(a * b for a, b in zip(n, light, strict=True))
    early = [sp.N(k * a - b, 12) for a, b in zip(n, light, strict=True)]
    text = "(" + ", ".join(f"{float(c):.4f}" for c in early) + ")"
    v = check_exercise("reflect-exercise", text)
    assert (v.codes, v.diagnoses[0].variant) == (["rounding"], "early-n"), text
    assert "rounded too early, to n = (0.89, 0.00, -0.45)" in sentences(v)[1]


def test_the_rule_in_force_is_in_the_json():
    v = check_exercise("sphere-example", "(-2.1, 1, 0), (-1, 2, 0)", tolerance=0.06)
    out = verdict_json(v)
    assert out["rule"] == {
        "rule": "relative",
        "at_least": None,
        "truncation": None,
        "tolerance": 0.06,
        "source": "option",
    }
    assert out["rule_text"].startswith("Rule for numbers (--tolerance): any number within 6%")
