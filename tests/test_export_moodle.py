"""The Moodle XML export: the file parses, each question's blanks hold the engine's answer (the
checker marks the answer rebuilt from them right), tolerances follow the number rule, and the
worked solution is the general feedback."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from decimal import Decimal

import pytest
import sympy as sp
from moodle_port import parse
from typer.testing import CliRunner

from solver import catalogue
from solver.check import check_exercise
from solver.check.settings import Settings, course_from
from solver.cli.app import app
from solver.export.accepted import answers
from solver.export.cloze import lines
from solver.export.mistakes import TYPED
from solver.export.moodle import quiz_xml
from solver.practice import practice_set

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


def subs(q: ET.Element):
    return parse(q.find("questiontext/text").text)


def rebuilt(q: ET.Element, ex) -> str:
    """The answer the blanks hold (each blank's first, right, answer as Moodle reads it),
    written as a student would: each point or vector as its part is typed, then words."""
    found = iter(subs(q))
    numbers, words = [], []
    for ln in lines(ex.solve(), Settings(), ask_side="side" in ex.answer):
        got = [next(found) for _ in ln.blanks]
        if ln.ask.vector is not None:
            point = "(" + ", ".join(g.answers[0].text.split(":")[0] for g in got) + ")"
            numbers.append(TYPED.get(ln.part, "{}").format(point))
        elif ln.ask.choices:
            words.append(WORDS[got[0].answers[0].text])
    return ", ".join(numbers + words)


def test_the_catalogue_exports_and_each_answer_is_the_engines():
    xml = quiz_xml(list(catalogue.catalogue().values()))
    qs = questions(xml)
    assert [q.find("idnumber").text for q in qs] == list(catalogue.catalogue())
    for q in qs:
        ex_id = q.find("idnumber").text
        answer = rebuilt(q, catalogue.get(ex_id))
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
        assert check_exercise(ex.id, rebuilt(q, ex)).correct, ex.id


def test_numerical_answers_follow_the_rule():
    plane = subs(questions(quiz_xml([catalogue.get("plane-example")]))[0])
    # (5/3, 0, -4/3), two significant figures, cut short allowed: each accepted decimal listed
    x = [a.text for a in plane[0].answers if a.fraction == 1]
    assert x[:6] == ["1.7:0", "1.6:0", "1.67:0", "1.66:0", "1.667:0", "1.666:0"]
    assert len(x) == 2 * 11 and x[-1] == "1.66666666666:0"
    assert [a.text for a in plane[1].answers] == ["0:0.0005", "*"]  # near zero: ±0.0005
    assert [a.text for a in plane[3].answers] == ["3:0", "*"]  # n·v, a whole number: exactly
    assert [a.text for a in plane[4].answers] == ["from behind", "from the front"]
    assert [s.mark for s in plane] == [2, 2, 2, 3, 3]  # point ½ over three, n·v and side ¼ each
    course = course_from({"numbers": {"rule": "places", "at_least": 3, "truncation": False}})
    plane = subs(questions(quiz_xml([catalogue.get("plane-example")], course))[0])
    assert [a.text for a in plane[0].answers][:3] == ["1.667:0", "1.6667:0", "1.66667:0"]
    course = course_from({"numbers": {"rule": "relative", "tolerance": 0.01}})
    plane = subs(questions(quiz_xml([catalogue.get("plane-example")], course))[0])
    value, tol = (Decimal(x) for x in plane[0].answers[0].text.split(":"))
    assert abs(tol - Decimal("0.01") * Decimal(5) / 3) < Decimal("1e-15")
    assert abs(value - Decimal(5) / 3) < Decimal("1e-15")


@pytest.mark.parametrize(
    ("exact", "rule", "first"),
    [
        (sp.Rational(34, 7), {"rule": "figures", "at_least": 2}, ["4.9", "4.8", "4.86", "4.85"]),
        (sp.Rational(34, 7), {"rule": "figures", "at_least": 3, "truncation": False}, ["4.86"]),
        (1 / sp.sqrt(6), {"rule": "places", "at_least": 2}, ["0.41", "0.40", "0.408"]),
        (sp.Rational(9, 4), {"rule": "figures", "at_least": 2}, ["2.3", "2.2", "2.25"]),
        (sp.Rational(1, 2), {"rule": "figures", "at_least": 3}, ["0.5"]),
        (sp.Integer(-7), {"rule": "absolute", "tolerance": 0.25}, ["-7"]),
    ],
)
def test_accepted_answers_of_each_rule(exact, rule, first):
    from solver.check.rules import from_table

    found = [format(v, "f") for v, _ in answers(exact, from_table(rule, "course"))]
    assert found[: len(first)] == first


def test_weights_of_the_exercise_become_blank_weights():
    course = course_from({"exercises": {"plane-example": {"weights": {"point": 2, "side": 1}}}})
    plane = questions(quiz_xml([catalogue.get("plane-example")], course))[0]
    assert [s.mark for s in subs(plane)] == [4, 4, 4, 3, 3]  # the point twice the side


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
