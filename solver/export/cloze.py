"""One exercise as the blanks of a Moodle "cloze" (embedded answers) question: numerical blanks
for each coordinate (and for the number that decides a side or a miss: t, n·v, the
discriminant), and a drop-down for each word.

A numerical blank accepts exactly the numbers ``check`` accepts under the same number rule
(:mod:`solver.export.accepted`: several answers where one tolerance cannot say the rule); each
mistake the checker names (the far root, −R, the point behind the start …) is a 0 % alternative
with the checker's sentence (:mod:`solver.export.mistakes`); every blank has feedback; and the
weights follow the course file, so that no guess at the drop-downs wins more than the course's
``[moodle] guess`` (a quarter by default) of a question's marks.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import Decimal
from html import escape

import sympy as sp

from ..answer_forms import Ask
from ..check.scoring import key
from ..check.settings import Settings
from ..core.results import Solution
from ..errors import RaysolveError
from ..printing import fmt
from ..problems import of
from ..words import fill, wording
from .accepted import answers, tolerance, value

__all__ = ["Alt", "Blank", "GuessError", "Line", "guess", "lines", "question_html", "tolerance"]


class GuessError(RaysolveError):
    """A question whose drop-downs a guess would win more of than the course allows."""


@dataclass(frozen=True)
class Alt:
    """One answer of a blank: a number (with its tolerance), ``*`` (any other) or a choice's
    words; the share of the blank's marks it earns (100 or 0) and its feedback."""

    answer: str
    fraction: int
    feedback: str
    tolerance: Decimal | None = None

    def code(self) -> str:
        mark = "=" if self.fraction == 100 else f"%{self.fraction}%"
        text = self.answer if self.tolerance is None else f"{self.answer}:{_plain(self.tolerance)}"
        return f"{mark}{text}#{_feedback(self.feedback)}"


@dataclass(frozen=True)
class Blank:
    """A numerical blank (``value``, its exact value ``exact``) or a drop-down (``choices``,
    right first); ``alts`` are its answers in the order Moodle tries them."""

    weight: sp.Rational
    value: Decimal | None = None
    tolerance: Decimal | None = None
    choices: tuple[str, ...] = ()
    exact: sp.Expr | None = None
    alts: tuple[Alt, ...] = ()

    def code(self, weight: int) -> str:
        """The blank in Moodle's cloze syntax, such as ``{1:NUMERICAL:=1.7:0#Right.~…}``."""
        kind = "MULTICHOICE_S" if self.choices else "NUMERICAL"
        return "{" + f"{weight}:{kind}:" + "~".join(a.code() for a in self.alts) + "}"


@dataclass(frozen=True)
class Line:
    """One line of the question: its sentence (with ``{x}``, ``{y}``, ``{z}``, ``{number}`` or
    ``{choice}``) and the blanks that fill it; ``part`` is the part of the answer it asks for."""

    part: str
    sentence: str
    blanks: tuple[Blank, ...]
    ask: Ask | None = None


def _plain(d: Decimal | None) -> str:
    return format(d, "f") if d is not None else ""


def _escape(text: str) -> str:
    """A word of a drop-down with cloze's special characters escaped."""
    for c in '\\}#~/"':
        text = text.replace(c, "\\" + c)
    return text


def _feedback(text: str) -> str:
    """A sentence as cloze feedback: HTML, with } and # escaped and no ~ (which ends it)."""
    return escape(text, quote=False).replace("}", "\\}").replace("#", "\\#").replace("~", "∼")


def _words() -> dict[str, str]:
    return wording()["moodle"]


def _say(name: str, **values: object) -> str:
    return fill(_words()[name], values, lambda v: v if isinstance(v, str) else fmt(v, "unicode"))


def number_alts(exact: sp.Expr, settings: Settings, wrong: tuple = ()) -> tuple[Alt, ...]:
    """A numerical blank's answers: every number ``check`` accepts, then each named mistake
    (a value and its sentence) as 0 %, then anything else with the exact value."""
    rules = settings.rules
    right = _say("right")
    out = [Alt(_plain(v), 100, right, t) for v, t in answers(exact, rules)]
    for mistake, sentence in wrong:  # caught as the right value is: by the rule's answers
        if sp.simplify(mistake - exact) != 0:
            out += [Alt(_plain(v), 0, sentence, t) for v, t in answers(mistake, rules)]
    out.append(Alt("*", 0, _say("wrong-number", value=exact)))
    return tuple(out)


def choice_alts(choices: tuple[str, ...], why: dict[str, str]) -> tuple[Alt, ...]:
    """A drop-down's answers, right first: a wrong choice says why (the checker's sentence
    when it names the mistake)."""
    words = _words()
    right, *others = choices
    out = [Alt(_escape(words[right]), 100, _say("right"))]
    for c in others:
        sentence = why.get(c) or _say("wrong-choice", right=words[right])
        out.append(Alt(_escape(words[c]), 0, sentence))
    return tuple(out)


def _line(ask: Ask, weight: sp.Rational, settings: Settings, why: dict) -> Line:
    words = _words()
    if ask.vector is not None:
        blanks = []
        for i, c in enumerate(ask.vector):
            wrong = tuple((m[i], s) for m, s in why.get("vector", ()))
            alts = number_alts(c, settings, wrong)
            blanks.append(Blank(weight / 3, value(c), alts[0].tolerance, exact=c, alts=alts))
        return Line(ask.part, words[ask.sentence], tuple(blanks), ask)
    if ask.number is not None:
        alts = number_alts(ask.number, settings)
        blank = Blank(weight, value(ask.number), alts[0].tolerance, exact=ask.number, alts=alts)
        return Line(ask.part, words[ask.sentence], (blank,), ask)
    choices = tuple(words[c] for c in ask.choices)
    alts = choice_alts(ask.choices, why.get("choices", {}))
    return Line(ask.part, words[ask.sentence], (Blank(weight, choices=choices, alts=alts),), ask)


def asks(solution: Solution, ask_side: bool = True) -> tuple[Ask, ...]:
    """What the question asks, by its kind's answer form."""
    return of(solution.kind).answer.blanks(solution, ask_side)


def lines(
    solution: Solution,
    settings: Settings,
    ask_side: bool = True,
    why: dict[int, dict] | None = None,
    limit: float | None = None,
) -> list[Line]:
    """The question's lines for one solved problem, each part weighed as the course says;
    ``why`` holds the checker's sentences for each ask's mistakes (by position); the
    drop-downs are weighed down, if need be, so that a guess wins at most ``limit``."""
    kind = solution.kind
    found = asks(solution, ask_side)

    def w(ask: Ask) -> sp.Rational:
        if ask.weight is None:
            return sp.Integer(1)
        return sp.Rational(settings.weights.get(key(ask.weight, kind), 1)) / ask.share

    weights = [w(a) for a in found]
    if limit is not None:
        weights = _within(found, weights, sp.Rational(str(limit)))
    why = why or {}
    pairs = enumerate(zip(found, weights, strict=True))
    return [_line(a, wt, settings, why.get(i, {})) for i, (a, wt) in pairs]


def _within(found: tuple[Ask, ...], weights: list, limit: sp.Rational) -> list:
    """The weights with the drop-downs' scaled down so that a guess wins at most ``limit``."""
    pairs = list(zip(found, weights, strict=True))
    picked = sum((wt / len(a.choices) for a, wt in pairs if a.choices), sp.S(0))
    drop = sum((wt for a, wt in pairs if a.choices), sp.S(0))
    numbers = sum((wt for a, wt in pairs if not a.choices), sp.S(0))
    total = drop + numbers
    if total == 0 or picked <= limit * total:
        return weights
    if numbers == 0:
        raise GuessError(
            f"a guess wins {float(picked / total):.0%} of this question's marks, more than the "
            f"course's [moodle] guess = {float(limit):g} allows, and it has no number to ask"
        )
    k = limit * numbers / (picked - limit * drop)
    return [wt * k if a.choices else wt for a, wt in zip(found, weights, strict=True)]


def guess(all_lines: list[Line]) -> sp.Rational:
    """The share of a question's marks a guess at every drop-down wins on average."""
    total = sum((b.weight for ln in all_lines for b in ln.blanks), sp.S(0))
    won = sum((b.weight / len(b.choices) for ln in all_lines for b in ln.blanks if b.choices), 0)
    return sp.Rational(won) / total if total else sp.S(0)


def integer_weights(all_lines: list[Line]) -> list[list[int]]:
    """The blanks' weights as the whole numbers cloze wants, in the same proportions."""
    weights = [sp.Rational(b.weight) for line in all_lines for b in line.blanks]
    scale = math.lcm(*[int(x.q) for x in weights]) if weights else 1
    common = math.gcd(*[int(x * scale) for x in weights]) if weights else 1
    scale = sp.Rational(scale, common or 1)
    return [[max(int(b.weight * scale), 0) for b in line.blanks] for line in all_lines]


def question_html(all_lines: list[Line]) -> str:
    """The lines as HTML paragraphs with the blanks in place."""
    out = []
    for line, weights in zip(all_lines, integer_weights(all_lines), strict=True):
        codes = [b.code(wt) for b, wt in zip(line.blanks, weights, strict=True)]
        if len(codes) == 3:
            names: tuple[str, ...] = ("x", "y", "z")
        else:
            names = ("number",) if line.blanks[0].choices == () else ("choice",)
        marker = {n: f"\x00{i}\x00" for i, n in enumerate(names)}
        text = escape(line.sentence.format(**marker))
        for i, code in enumerate(codes):
            text = text.replace(f"\x00{i}\x00", code)
        out.append(f"<p>{text}</p>")
    return "\n".join(out)
