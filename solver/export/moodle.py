"""Exercises as a Moodle XML quiz (Question bank → Import → Moodle XML format).

Each exercise is one "cloze" (embedded answers) question: the exercise's question, then a blank
per number of the answer (Moodle's numerical answers, accepting exactly what ``check`` accepts
under the number rule in force, each mistake the checker names a 0 % alternative with its
sentence) and a drop-down per word; the worked solution, written by the project's document
renderer, is the question's general feedback, shown to a student after the attempt.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from html import escape
from typing import Any

from ..check.feedback import rule_sentence
from ..check.settings import NO_COURSE, Course, settings_for
from ..errors import xml_safe
from .cloze import GuessError, asks, lines, question_html
from .mistakes import why

FORMATS = ("html", "text")


def solution_html(exercise: Any, fmt: str = "html") -> str:
    """The worked solution of an exercise as HTML: the document renderer's (MathML), or the
    terminal's plain text in a <pre> block for a Moodle that filters MathML out."""
    solution = exercise.solve()
    if fmt == "html":
        from ..render.documents import fragment

        return fragment(solution, "html")
    import io

    from rich.console import Console

    from ..render.terminal import DerivationView

    out = io.StringIO()
    Console(file=out, width=100, color_system=None, _environ={}).print(
        DerivationView(solution.derivation, plain=False)
    )
    return f"<pre>{escape(out.getvalue().rstrip())}</pre>"


def _text(parent: ET.Element, tag: str, text: str, fmt: str | None = "html") -> ET.Element:
    node = ET.SubElement(parent, tag, {"format": fmt} if fmt else {})
    ET.SubElement(node, "text").text = text
    return node


def question(exercise: Any, course: Course = NO_COURSE, solution: str = "html") -> ET.Element:
    """One exercise as a <question type="cloze">."""
    settings = settings_for(exercise.id, exercise.kind, course)
    solved = exercise.solve()
    side_weight = settings.weights.get("side")
    ask_side = ("side" in exercise.answer or side_weight is not None) and side_weight != 0
    named = why(exercise.id, asks(solved, ask_side), course)
    try:
        body = lines(solved, settings, ask_side=ask_side, why=named, limit=course.guess)
    except GuessError as err:
        raise GuessError(f"{exercise.id}: {err}") from None
    text = f"<p>{escape(exercise.question)}</p>\n" + question_html(body)
    if any(b.choices == () for line in body for b in line.blanks):  # a number is typed
        how = rule_sentence(settings.rules, section="moodle")
        text += f"\n<p><small>{escape(how)}</small></p>"
    q = ET.Element("question", {"type": "cloze"})
    name = ET.SubElement(q, "name")
    ET.SubElement(name, "text").text = f"{exercise.id}: {exercise.title}"
    _text(q, "questiontext", text)
    _text(q, "generalfeedback", solution_html(exercise, solution))
    ET.SubElement(q, "penalty").text = "0.3333333"
    ET.SubElement(q, "hidden").text = "0"
    idnumber = ET.SubElement(q, "idnumber")
    idnumber.text = exercise.id
    return q


def quiz_xml(
    exercises: list[Any],
    course: Course = NO_COURSE,
    *,
    category: str = "raysolve",
    solution: str = "html",
) -> str:
    """The exercises as one Moodle XML file, under the question-bank category ``category``."""
    if solution not in FORMATS:
        raise ValueError(f"solution format must be one of {FORMATS}")
    quiz = ET.Element("quiz")
    head = ET.SubElement(quiz, "question", {"type": "category"})
    cat = ET.SubElement(head, "category")
    ET.SubElement(cat, "text").text = f"$course$/top/{category}"
    for ex in exercises:
        quiz.append(question(ex, course, solution))
    ET.indent(quiz)
    text = ET.tostring(quiz, "unicode")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + xml_safe(text) + "\n"  # XML 1.0 only
