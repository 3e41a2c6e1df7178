"""The notes' own workings, transcribed line by line (tests/data/working/ID.txt), checked against
every catalogue exercise: each line follows, except the lines the notes misprint, which are wrong
for the reason the catalogue's erratum gives; and the final answer is marked as `check` marks it."""

from __future__ import annotations

from pathlib import Path

import pytest

from solver import catalogue
from solver.check import check_exercise
from solver.check.jsonout import verdict_json
from solver.check.settings import Course
from solver.check.working import check_exercise_working, working_json
from solver.parse import Parser
from solver.parse.working import WorkParser

DATA = Path(__file__).parent / "data" / "working"
#: the errata count a decimal cut short as a misprint (4·85 for 34/7): the notes are read under
#: a rounding-only rule, the one rule of both the answer checker and the working checker
ROUNDING = Course(numbers={"truncation": False})

#: the lines the notes misprint, and the errata (fields of exercises/ID.toml) they show
MISPRINTS: dict[str, dict[int, tuple[str, ...]]] = {
    "box-example-2": {1: ("direction",), 2: ("facing",)},
    "reflect-sphere-example-2": {4: ("roots",), 7: ("start", "first"), 9: ("normal_divisor",)}
    | {12: ("reflected",)},
}
#: the maths an erratum's correction turns on, which the line's reason must name too
KEY_MATHS = {
    ("box-example-2", "direction"): ("−1",),
    ("box-example-2", "facing"): ("z = 0", "z = −3"),
    ("reflect-sphere-example-2", "roots"): ("34/7", "4.86"),
    ("reflect-sphere-example-2", "start"): ("(2, 10, 15)",),
    ("reflect-sphere-example-2", "first"): ("(−2, −2, 7)",),
    ("reflect-sphere-example-2", "normal_divisor"): ("‖v‖", "√57"),
    ("reflect-sphere-example-2", "reflected"): ("−65/(19√14)", "−0.380"),
}
#: lines the notes misprint that the catalogue records no erratum for (none: box-example-1's
#: "it could hit the outside of the box at x = 5 or y = 4 or z = −2" is right, as the ray starts
#: on y = 0 and z = 0, so y = 4 and z = −2 are the first faces it can cross on those axes)
UNRECORDED: dict[str, dict[int, tuple[str, ...]]] = {}


def _working(exercise_id: str) -> str:
    return (DATA / f"{exercise_id}.txt").read_text(encoding="utf-8")


def test_every_catalogue_exercise_has_a_transcribed_working():
    assert sorted(p.stem for p in DATA.glob("*.txt")) == sorted(catalogue.catalogue())


@pytest.mark.parametrize("exercise_id", sorted(catalogue.catalogue()))
def test_the_notes_working_follows_except_where_the_notes_misprint(exercise_id):
    check = check_exercise_working(exercise_id, _working(exercise_id), course=ROUNDING)
    misprints = MISPRINTS.get(exercise_id, {}) | UNRECORDED.get(exercise_id, {})
    for line in check.lines:
        if line.line in misprints:
            assert line.verdict == "wrong", (line.line, line.text)
        else:
            assert line.verdict in ("follows", "note"), (line.line, line.text, line.why())
    assert check.first_wrong == (min(misprints) if misprints else None)


@pytest.mark.parametrize(
    ("exercise_id", "line", "field"),
    [(e, n, f) for e, lines in MISPRINTS.items() for n, fields in lines.items() for f in fields],
)
def test_a_misprinted_line_is_wrong_for_the_reason_of_its_erratum(exercise_id, line, field):
    ex = catalogue.get(exercise_id)
    erratum = ex.erratum(field)
    assert erratum is not None
    why = next(
        c
        for c in check_exercise_working(exercise_id, _working(exercise_id), course=ROUNDING).lines
        if c.line == line
    ).why()
    recorded = _plain(" ".join((erratum.printed, erratum.correct, erratum.why)))
    for maths in KEY_MATHS[(exercise_id, field)]:
        assert _plain(maths) in _plain(why), (maths, why)  # the suggestion in the student's digits
        assert _plain(maths) in recorded, (maths, recorded)  # the erratum turns on it too


def _plain(text: str) -> str:
    return text.replace("−", "-").replace("·", ".")


def test_the_notes_faces_for_a_ray_starting_on_two_faces_follow():
    """box-example-1's ray starts on y = 0 and z = 0: the faces it can cross first are x = 5,
    y = 4 and z = −2, as the notes say (the faces' rule depends on the start, not only on v)."""
    line = check_exercise_working("box-example-1", _working("box-example-1")).lines[1]
    assert line.verdict == "follows"


def test_the_notes_points_from_the_cut_short_root_follow_through():
    """P(4·85) is worked out from the student's own t = 4·85: not marked again (follow-through)."""
    text = _working("reflect-sphere-example-2")
    check = check_exercise_working("reflect-sphere-example-2", text, course=ROUNDING)
    assert [c.verdict for c in check.lines[3:6]] == ["wrong", "follows", "follows"]


def test_a_decimal_cut_short_has_the_answer_checkers_verdict_in_a_working():
    """Under the default rule (rounded or cut short, two figures) 4·85 for 34/7 and −0·379 for
    −27/(19√14) pass, in a working as in an answer; the notes' R is still wrong in y, and
    P(4·85) worked out from the 4·85 is wrong where it is worked out (the notes' erratum)."""
    text = _working("reflect-sphere-example-2")
    check = check_exercise_working("reflect-sphere-example-2", text)
    assert [c.line for c in check.lines if c.verdict == "wrong"] == [5, 7, 9, 12]
    assert check.lines[3].why() == (
        "The solution of line 3, 34/7 ≈ 4.857, cut short to 4·85 as the rule allows; keep 34/7 "
        "in what follows."
    )
    assert check.lines[4].why() == (
        "(2, 10, 15) + 4·85(-1, -3, -2) is worked out from a value rounded on line 4; it should "
        "be (−20/7, −32/7, 37/7). Keep exact values (or more digits) until the end, and round "
        "once."
    )
    assert check.lines[11].why() == (
        "R = (−27/(19√14), −65/(19√14), −10/(19√14)): its y-component is −65/(19√14), not -0·379."
    )
    cut = check_exercise("reflect-sphere-example-2", "(-2, -2, 7), (-0.379, -0.914, -0.141)")
    assert cut.correct  # the same −0·379 is right as an answer


@pytest.mark.parametrize("exercise_id", sorted(catalogue.catalogue()))
def test_the_final_answer_is_marked_exactly_as_check_marks_it(exercise_id):
    check = check_exercise_working(exercise_id, _working(exercise_id))
    assert check.answer is not None, check.answer_error
    direct = check_exercise(exercise_id, check.answer_text)
    assert check.answer == direct
    right = exercise_id not in ("reflect-sphere-example-2",)
    assert check.answer.correct is right
    assert check.exit_code == (0 if right and not check.first_wrong else 1)


def test_the_answer_the_working_reaches_is_the_students_own_text():
    answers = {
        e: check_exercise_working(e, _working(e)).answer_text
        for e in ("plane-example", "sphere-example", "box-exercise", "reflect-sphere-example-2")
    }
    assert answers == {
        "plane-example": "(5/3, 0, -4/3), behind",
        "sphere-example": "(-2, 1, 0), (-1, 2, 0), first (-2, 1, 0)",
        "box-exercise": "enters (5, 4, 3), leaves (2, 1, 0)",
        "reflect-sphere-example-2": "first (2, 10, 15), R = (-0·379, -0·379, -0·141)",
    }


def test_the_json_has_the_documented_fields():
    data = working_json(check_exercise_working("plane-example", _working("plane-example")))
    assert list(data) == ["exercise", "kind", "lines", "first_wrong", "answer"]
    assert data["lines"][0] == {
        "line": 1,
        "text": "x = 1 + t, y = 0, z = -2t",
        "verdict": "follows",
        "why": "Right: this is true of the problem.",
        "step": "parametric",
        "mistakes": [],
    }
    assert data["lines"][5]["verdict"] == "note"
    assert data["first_wrong"] is None
    assert data["answer"]["correct"] is True
    assert data["answer"]["answer"] == "(5/3, 0, -4/3), behind"


@pytest.mark.parametrize(
    ("exercise", "line", "answer", "codes"),
    [
        ("reflect-example", "R = (-1/√6, 1/√6, -2/√6)", "(-1/√6, 1/√6, -2/√6)", ["reflected-sign"]),
        ("plane-example", "P = (5/3, 0, 4/3)", "(5/3, 0, 4/3), behind", ["coordinate.sign"]),
    ],
)
def test_a_wrong_line_s_json_names_its_slip_by_the_answer_checker_s_code(
    exercise, line, answer, codes
):
    """The same slip, in a working line and in an answer: one code (``code.variant``, as
    docs/diagnoses.md lists them) in both JSON objects."""
    lines = working_json(check_exercise_working(exercise, line + "\n"))["lines"]
    assert [(x["verdict"], x["mistakes"]) for x in lines] == [("wrong", codes)]
    details = verdict_json(check_exercise(exercise, answer))["details"]
    named = {d["code"] + (f".{d['variant']}" if d["variant"] else "") for d in details}
    assert set(codes) <= named


def test_line_numbers_count_blank_lines():
    text = "\n(1 + t) + 2(0) - (-2t) - 3 = 0\n\n\n3t = -2\n"
    check = check_exercise_working("plane-example", text)
    assert [(c.line, c.verdict) for c in check.lines] == [(2, "follows"), (5, "wrong")]
    assert check.first_wrong == 5


def test_the_parser_hooks_the_working_reader_extends_still_exist():
    """WorkParser extends the project parser at _atom, _name and _mul: a refactor of
    solver/parse that renames them must say so here, not silently change how workings read."""
    for hook in ("_atom", "_name", "_mul", "expression"):
        assert hook in vars(WorkParser) or hook == "expression"
        assert callable(getattr(Parser, hook))
