"""A teacher's controls: a course file (TOML) read by ``check`` and ``check --batch``, and an
exercise's own ``[check]`` table: the number rule, part weights, and their own sentences."""

from __future__ import annotations

import json

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.check import check_exercise, sentences, verdict_json
from solver.check.settings import (
    CourseError,
    course_from,
    exercise_tables,
    load_course,
    settings_for,
)
from solver.classwork.batch import run_batch
from solver.cli.app import app

R = sp.Rational

COURSE = """
[numbers]
rule = "figures"
at_least = 3
truncation = false

[feedback]
wrong-side = "Revise §1.1: the sign of n·v says which side."
right = "Well done."

[exercises.plane-example]
weights = { point = 2, side = 1 }

[exercises.sphere-example]
numbers = { rule = "places", at_least = 1 }
"""


@pytest.fixture
def course_file(tmp_path):
    path = tmp_path / "course.toml"
    path.write_text(COURSE, encoding="utf-8")
    return path


def test_the_course_changes_the_rule_and_says_so(course_file):
    course = load_course(course_file)
    default = check_exercise("plane-example", "(1.7, 0, -1.3), behind")
    assert default.correct
    v = check_exercise("plane-example", "(1.7, 0, -1.3), behind", course=course)
    assert not v.correct and v.diagnoses[0].variant == "few"
    assert sentences(v)[-1] == (
        "Rule for numbers (the course's): an exact form, or a decimal rounded at its last digit "
        "with at least 3 significant figures."
    )
    assert verdict_json(v)["rule"] == {
        "rule": "figures",
        "at_least": 3,
        "truncation": False,
        "tolerance": None,
        "source": "course",
    }
    # the course's [exercises.sphere-example] numbers: one decimal place is enough there
    s = check_exercise("sphere-example", "(-2.0, 1, 0), (-1, 2.0, 0)", course=course)
    assert s.correct and s.rules.kind == "places" and s.rules.at_least == 1


def test_weights_and_the_teachers_sentences(course_file):
    course = load_course(course_file)
    v = check_exercise("plane-example", "(5/3, 0, -4/3), front", course=course)
    assert v.score == R(2, 3)  # the point weighs twice the side
    assert [str(p.weight) for p in v.parts] == ["2/3", "1/3"]
    assert sentences(v)[-1] == "Revise §1.1: the sign of n·v says which side."
    assert verdict_json(v)["teacher_feedback"] == ["Revise §1.1: the sign of n·v says which side."]
    right = check_exercise("plane-example", "(5/3, 0, -4/3), behind", course=course)
    assert sentences(right) == [
        "Right: (5/3, 0, −4/3), t = 2/3, it hits from behind.",
        "Rule for numbers (the course's): an exact form, or a decimal rounded at its last digit "
        "with at least 3 significant figures.",
        "Well done.",
    ]


def test_a_weight_can_ask_for_a_part_and_a_zero_leaves_one_out():
    asks_t = course_from({"exercises": {"plane-example": {"weights": {"t": 1}}}})
    v = check_exercise("plane-example", "(5/3, 0, -4/3), behind", course=asks_t)
    assert (v.score, v.codes) == (R(2, 3), ["missing-part"])
    assert sentences(v)[1] == "The question also asks for t: t = 2/3."
    no_side = course_from({"exercises": {"plane-example": {"weights": {"side": 0}}}})
    v = check_exercise("plane-example", "(5/3, 0, -4/3), front", course=no_side)
    assert v.score == R(1, 2)  # the side is still marked when given wrong, as an extra part


def test_a_weight_for_t_is_shared_by_every_t_as_points_share_theirs():
    """weights = {entry = 1, exit = 1, t = 1} weighs t as one part: its two t values 1/6 each (each
    t weighed 1, so t counted twice: 'enters (5, 4, 3), leaves (2, 1, 0)' was 1/2, not 2/3)."""
    course = course_from(
        {"exercises": {"box-exercise": {"weights": {"entry": 1, "exit": 1, "t": 1}}}}
    )
    v = check_exercise("box-exercise", "enters (5, 4, 3), leaves (2, 1, 0)", course=course)
    assert (v.score, [(p.name, p.weight) for p in v.parts]) == (
        R(2, 3),
        [("entry", R(1, 3)), ("exit", R(1, 3)), ("t 1", R(1, 6)), ("t 2", R(1, 6))],
    )
    both = "enters (5, 4, 3) at t = 3, leaves (2, 1, 0) at t = 6"
    assert check_exercise("box-exercise", both, course=course).score == 1
    default = check_exercise("box-exercise", both)
    assert [(p.name, p.weight) for p in default.parts][2:] == [("t 1", 0), ("t 2", 0)]


def test_layers_exercise_data_then_course_exercise_then_option(monkeypatch):
    from solver.check import settings as settings_module

    tables = {"plane-example": {"numbers": {"rule": "places", "at_least": 3}}}
    monkeypatch.setattr(settings_module, "exercise_tables", lambda: tables)
    settings_module.settings_for.cache_clear()
    try:
        s = settings_for("plane-example", "plane")
        assert (s.rules.kind, s.rules.at_least, s.rules.source) == ("places", 3, "exercise")
        course = course_from(
            {
                "numbers": {"at_least": 4},
                "exercises": {"plane-example": {"numbers": {"at_least": 1}}},
            }
        )
        s = settings_for("plane-example", "plane", course)
        assert (s.rules.kind, s.rules.at_least, s.rules.source) == ("places", 1, "course")
        v = check_exercise("plane-example", "(1.7, 0, -1.3), behind", 0.05, course=course)
        assert v.correct and v.rules.source == "option"
    finally:
        settings_module.settings_for.cache_clear()


def test_the_catalogues_own_check_tables_are_valid():
    tables = exercise_tables()
    assert "reflect-sphere-example-2" in tables
    from tests.test_check_forms import _via_v

    text, _ = _via_v()
    v = check_exercise("reflect-sphere-example-2", f"(-2, -2, 7), {text}")
    assert sentences(v)[-1].startswith("The notes make this same slip in this example")


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[numbers]\nrule = 'sig'", "[numbers] rule must be one of figures, places"),
        ("[numbrs]\nrule = 'figures'", "has no key 'numbrs'; the keys are numbers, feedback"),
        ("[exercises.plane-exampel]\nweights = {point = 1}", "there is no exercise"),
        ("[exercises.plane-example]\nweights = {hit = 1}", "a plane question has no part 'hit'"),
        ("[exercises.plane-example]\nweights = {side = -1}", "must be a number ≥ 0"),
        ("[feedback]\nwrong-sid = 'x'", "'wrong-sid' is not a diagnosis code"),
        ("[numbers\n", "is not a valid TOML file"),
    ],
)
def test_a_bad_course_file_is_one_clear_line(tmp_path, text, message):
    path = tmp_path / "c.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(CourseError) as err:
        load_course(path)
    assert message in str(err.value) and "\n" not in str(err.value)
    result = CliRunner().invoke(app, ["check", "plane-example", "(1, 2, 3)", "--course", str(path)])
    assert result.exit_code == 2 and message in result.output


def test_check_and_batch_read_the_course(course_file, tmp_path):
    args = ["check", "plane-example", "(1.7, 0, -1.3), behind", "--course", str(course_file)]
    result = CliRunner().invoke(app, [*args, "--json"])
    assert result.exit_code == 1
    assert json.loads(result.output)["rule"]["source"] == "course"
    answers = tmp_path / "a.csv"
    answers.write_text('student,exercise,answer\nann,plane-example,"(1.7, 0, -1.3), behind"\n')
    batch = run_batch(answers.read_bytes(), course=load_course(course_file))
    assert batch.rows[0].status == "partly" and "the course's" in batch.rows[0].feedback
    result = CliRunner().invoke(
        app, ["check", "--batch", str(answers), "--course", str(course_file), "--json"]
    )
    assert json.loads(result.output)["rows"][0]["check"]["rule"]["at_least"] == 3


def test_every_code_key_and_status_is_documented_for_teachers():
    from pathlib import Path

    from solver import problems
    from solver.check import CODES
    from solver.check.rules import KEYS
    from solver.check.settings import COURSE_KEYS, EXERCISE_KEYS

    docs = Path(__file__).parent.parent / "docs"
    page = "\n".join(
        (docs / name).read_text(encoding="utf-8")
        for name in ("checking.md", "number-rules.md", "diagnoses.md")
    )
    for code in CODES:
        assert f"| `{code}` |" in page, code
    for key in (*KEYS, *COURSE_KEYS, *EXERCISE_KEYS):
        assert key in page, key
    for kind in problems.KINDS:  # every kind's parts a teacher may weigh
        for part in problems.of(kind).answer.weighable:
            assert f"`{part}`" in page, part
    for status in ("right", "partly", "wrong", "not read", "over budget", "bad"):
        assert f"`{status}`" in page, status
    for option in ("--course", "--gradebook", "--budget", "--row-budget", "export moodle"):
        assert option in page, option
