"""The Moodle XML export: the file parses, each question's blanks hold the engine's answer (the
checker marks the answer rebuilt from them right), tolerances follow the number rule, and the
worked solution is the general feedback."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from decimal import Decimal

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver import catalogue
from solver.check import check_exercise
from solver.check.settings import course_from
from solver.cli.app import app
from solver.export.cloze import tolerance
from solver.export.moodle import quiz_xml
from solver.practice import practice_set

BLANK = re.compile(r"\{(\d+):(NUMERICAL|MULTICHOICE_S):=([^}]*)\}")
#: what a drop-down's right word means as an answer the checker reads
WORDS = {
    "from behind": "behind",
    "from the front": "front",
    "it does not meet it": "no intersection",
    "the whole line lies in the plane": "contained",
}


def questions(xml: str) -> list[ET.Element]:
    root = ET.fromstring(xml)
    assert root.tag == "quiz"
    assert root[0].get("type") == "category"
    return [q for q in root if q.get("type") == "cloze"]


def blanks(q: ET.Element) -> list[tuple[int, str, str]]:
    text = q.find("questiontext/text").text
    return [(int(w), kind, body) for w, kind, body in BLANK.findall(text)]


def rebuilt(q: ET.Element) -> str:
    """The answer the blanks hold, written as a student would: points, then words."""
    numbers, words = [], []
    for _, kind, body in blanks(q):
        if kind == "NUMERICAL":
            numbers.append(body.split(":")[0])
        else:
            words.append(WORDS[body.split("~")[0]])
    points = [f"({', '.join(numbers[i : i + 3])})" for i in range(0, len(numbers), 3)]
    return ", ".join(points + words)


def test_the_catalogue_exports_and_each_answer_is_the_engines():
    xml = quiz_xml(list(catalogue.catalogue().values()))
    qs = questions(xml)
    assert [q.find("idnumber").text for q in qs] == list(catalogue.catalogue())
    for q in qs:
        ex_id = q.find("idnumber").text
        answer = rebuilt(q)
        verdict = check_exercise(ex_id, answer)
        assert verdict.correct, (ex_id, answer, verdict.codes)
        assert verdict.reading in (None, "ray")  # the blanks ask for the ray's own points


def test_a_practice_set_exports_and_each_answer_is_the_engines():
    exercises = practice_set("sphere", "notes", 42, 5) + practice_set("box", "hard", 7, 4)
    for kind in ("plane", "reflect", "reflect-sphere"):
        exercises += practice_set(kind, "hard", 3, 3)
    qs = questions(quiz_xml(exercises))
    assert len(qs) == 18
    for q, ex in zip(qs, exercises, strict=True):
        assert q.find("idnumber").text == ex.id
        assert check_exercise(ex.id, rebuilt(q)).correct, ex.id


def test_numerical_values_and_tolerances_follow_the_rule():
    plane = questions(quiz_xml([catalogue.get("plane-example")]))[0]
    got = blanks(plane)
    # (5/3, 0, -4/3): two significant figures, truncation allowed: a unit of the 2nd figure
    assert [b[2] for b in got[:3]] == ["1.66666666667:0.1", "0:0.000000001", "-1.33333333333:0.1"]
    assert got[3] == (3, "MULTICHOICE_S", "from behind~from the front")
    assert [b[0] for b in got] == [1, 1, 1, 3]  # point ½ over three blanks, side ½
    course = course_from({"numbers": {"rule": "places", "at_least": 3, "truncation": False}})
    plane = questions(quiz_xml([catalogue.get("plane-example")], course))[0]
    assert blanks(plane)[0][2] == "1.66666666667:0.0005"
    course = course_from({"numbers": {"rule": "relative", "tolerance": 0.01}})
    plane = questions(quiz_xml([catalogue.get("plane-example")], course))[0]
    tol = Decimal(blanks(plane)[0][2].split(":")[1])
    assert abs(tol - Decimal("0.01") * Decimal(5) / 3) < Decimal("1e-12")


@pytest.mark.parametrize(
    ("exact", "rule", "tol"),
    [
        (sp.Rational(34, 7), {"rule": "figures", "at_least": 2}, "0.1"),
        (sp.Rational(34, 7), {"rule": "figures", "at_least": 3, "truncation": False}, "0.005"),
        (1 / sp.sqrt(6), {"rule": "figures", "at_least": 3}, "0.001"),
        (1 / sp.sqrt(6), {"rule": "places", "at_least": 2}, "0.01"),
        (sp.Rational(1, 2), {"rule": "figures", "at_least": 3}, "1E-9"),
        (sp.Integer(-7), {"rule": "absolute", "tolerance": 0.25}, "0.25"),
    ],
)
def test_tolerance_of_each_rule(exact, rule, tol):
    from solver.check.rules import from_table

    assert tolerance(exact, from_table(rule, "course")) == Decimal(tol)


def test_weights_of_the_exercise_become_blank_weights():
    course = course_from({"exercises": {"plane-example": {"weights": {"point": 2, "side": 1}}}})
    plane = questions(quiz_xml([catalogue.get("plane-example")], course))[0]
    assert [b[0] for b in blanks(plane)] == [2, 2, 2, 3]  # the point twice the side


def test_general_feedback_is_the_worked_solution():
    q = questions(quiz_xml([catalogue.get("sphere-example")]))[0]
    html = q.find("generalfeedback/text").text
    assert q.find("generalfeedback").get("format") == "html"
    assert html.startswith('<div class="raysolve">') and "<math" in html
    text = questions(quiz_xml([catalogue.get("sphere-example")], solution="text"))[0]
    pre = text.find("generalfeedback/text").text
    assert pre.startswith("<pre>") and "2t² − 6t + 4 = 0" in pre


def test_cli_writes_the_file_and_refuses_to_overwrite(tmp_path):
    out = tmp_path / "quiz.xml"
    args = ["export", "moodle", "plane-example", "SPHERE-EXAMPLE", "-o", str(out)]
    result = CliRunner().invoke(app, args)
    assert (result.exit_code, result.output) == (0, f"wrote {out} (2 questions)\n")
    assert [q.find("idnumber").text for q in questions(out.read_text("utf-8"))] == [
        "plane-example",
        "sphere-example",
    ]
    again = CliRunner().invoke(app, args)
    assert again.exit_code == 2 and "already exists" in again.output
    practice = CliRunner().invoke(app, ["export", "moodle", "--practice", "plane", "--count", "2"])
    assert practice.exit_code == 0 and len(questions(practice.output)) == 2
    assert CliRunner().invoke(app, ["export", "moodle"]).exit_code == 2
    bad = CliRunner().invoke(app, ["export", "moodle", "--all", "-o", str(tmp_path / "q.txt")])
    assert bad.exit_code == 2 and "is an .xml file" in bad.output
