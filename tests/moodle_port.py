"""A port, for the tests, of how Moodle reads and marks an embedded-answers (cloze) question:
qtype_multianswer's parsing of the question text (ANSWER_REGEX and its alternatives),
qtype_numerical's reading of a typed number (answer processor ``apply_units``) and matching (the
first answer whose nominal tolerance interval holds the value, widened by 10⁻¹⁴ as PHP's
``precision`` = 14 makes it), and a drop-down's mark (the chosen answer's fraction). Written
from Moodle's question/type/multianswer/questiontype.php and question/type/numerical/question.php.
"""

from __future__ import annotations

import html
import re
from dataclasses import dataclass

FRACTION = r"=|%(-?[0-9]+(?:[.,][0-9]*)?)%"
ANSWER = r".+?(?<!\\)(?<!&)(?<!&amp;)(?=[~#}]|$)"
FEEDBACK = r".*?(?<!\\)(?=[~}]|$)"
ALTERNATIVE = f"({FRACTION})?({ANSWER})(#({FEEDBACK}))?"
TYPES = r"(NUMERICAL|NM)|(MULTICHOICE|MC)|(MULTICHOICE_S|MCS)|(SHORTANSWER|SA|MW)"
START = r"\{([0-9]*):(" + TYPES + "):"
REGEX = re.compile(START + "(" + ALTERNATIVE + "(~" + ALTERNATIVE + ")*)\\}", re.S)
NUMBER = r"-?(([0-9]+[.,]?[0-9]*|[.,][0-9]+)([eE][-+]?[0-9]+)?)"
NUMERICAL = re.compile("^(" + NUMBER + ")(:" + NUMBER + ")?$", re.S)
PRECISION = 14


@dataclass
class Answer:
    text: str
    fraction: float
    feedback: str
    value: float | None = None
    tolerance: float = 0.0


@dataclass
class Sub:
    kind: str  # 'numerical' or 'multichoice'
    mark: int
    answers: list[Answer]


def parse(text: str) -> list[Sub]:
    """The subquestions of a cloze question text, in order (as qtype_multianswer reads it)."""
    subs = []
    while True:
        m = REGEX.search(text)
        if m is None:
            return subs
        mark = int(m.group(1) or 1)
        numerical = bool(m.group(3))
        alts = m.group(7)
        answers = []
        rest = alts
        while True:
            a = re.match("~?" + ALTERNATIVE, rest, re.S)
            if a is None or not a.group(0):
                break
            if a.group(1) == "=":
                fraction = 1.0
            elif a.group(2):
                fraction = 0.01 * float(a.group(2).replace(",", "."))
            else:
                fraction = 0.0
            feedback = html.unescape(a.group(5) or "").replace("\\}", "}").replace("\\#", "#")
            body = a.group(3)
            n = NUMERICAL.match(body) if numerical else None
            if n:
                tol = float(n.group(7)) if n.group(6) else 0.0
                answers.append(Answer(body, fraction, feedback, float(n.group(1)), tol))
            else:
                answer = html.unescape(body).replace("\\}", "}").replace("\\#", "#")
                answers.append(Answer(answer, fraction, feedback))
            rest = rest.split(a.group(0), 1)[1]
        subs.append(Sub("numerical" if numerical else "multichoice", mark, answers))
        text = text.replace(m.group(0), "", 1)


def read_number(response: str) -> float | None:
    """qtype_numerical_answer_processor::apply_units, without units: the value typed."""
    r = response.replace(" ", "")
    r = re.sub(r"(?:e|E|(?:x|\*|×)10(?:\^|\*\*))([+-]?\d+)", r"e\1", r)
    r = r.replace(",", "") if "." in r or r.count(",") > 1 else r.replace(",", ".")
    m = re.match(r"^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[-+]?\d+)?", r)
    if m is None or m.group(0) != r:  # anything after the number would be an unknown unit
        return None
    return float(m.group(0))


def _within(a: Answer, value: float) -> bool:
    if a.text == "*":
        return True
    tol = a.tolerance + 10.0**-PRECISION * max(1.0, abs(a.value))
    return a.value - tol <= value <= a.value + tol


def match(sub: Sub, response: str) -> Answer | None:
    """The answer a typed response matches (the first within its tolerance), or None."""
    if sub.kind == "numerical":
        value = read_number(response)
        if value is None:
            return None
        return next((a for a in sub.answers if _within(a, value)), None)
    return next((a for a in sub.answers if a.text == response), None)


def grade(sub: Sub, response: str) -> float:
    found = match(sub, response)
    return found.fraction if found else 0.0


def guess(subs: list[Sub]) -> float:
    """qtype_multianswer::get_random_guess_score: each drop-down's mean fraction, a numerical
    blank's 0, weighed by their marks."""
    total = sum(s.mark for s in subs)
    won = sum(
        s.mark * sum(a.fraction for a in s.answers) / len(s.answers)
        for s in subs
        if s.kind == "multichoice"
    )
    return won / total if total else 0.0
