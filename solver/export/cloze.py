"""One exercise as the blanks of a Moodle "cloze" (embedded answers) question: a numerical blank
for each coordinate, with the tolerance of the number rule, and a drop-down for each word.

Moodle checks a distance, not digits: a blank accepts any number within ``tolerance`` of the
value. The tolerance is the widest gap the rule allows at its fewest digits (a unit of the last
figure the rule asks for when truncation counts, half a unit when only rounding does; the
tolerance itself for the tolerance rules), so every answer the rule accepts Moodle accepts too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from decimal import Decimal

import sympy as sp

from ..answer_forms import Ask
from ..check.numbers import ZERO_LEVEL, ZERO_TOL, approx
from ..check.rules import Rules
from ..check.scoring import key
from ..check.settings import Settings
from ..core.results import Solution
from ..problems import of
from ..words import wording

#: significant digits of the value a numerical blank is given (far beyond any tolerance)
DIGITS = 12


@dataclass(frozen=True)
class Blank:
    """A numerical blank (``value``, ``tolerance``) or a drop-down (``choices``, right first)."""

    weight: sp.Rational
    value: Decimal | None = None
    tolerance: Decimal | None = None
    choices: tuple[str, ...] = ()
    exact: sp.Expr | None = None

    def code(self, weight: int) -> str:
        """The blank in Moodle's cloze syntax, such as ``{1:NUMERICAL:=1.66666666667:0.05}``."""
        if self.choices:
            right, *others = (_escape(c) for c in self.choices)
            return "{" + f"{weight}:MULTICHOICE_S:=" + "~".join([right, *others]) + "}"
        return "{" + f"{weight}:NUMERICAL:={_plain(self.value)}:{_plain(self.tolerance)}" + "}"


@dataclass(frozen=True)
class Line:
    """One line of the question: its sentence (with ``{x}``, ``{y}``, ``{z}`` or ``{choice}``)
    and the blanks that fill it; ``part`` is the part of the answer it asks for."""

    part: str
    sentence: str
    blanks: tuple[Blank, ...]


#: the tolerance of a value a student can type exactly (2, 0.5, -1.25) under a digits rule
EXACT_TOL = Decimal("1e-9")


def _short(exact: sp.Expr) -> bool:
    """Whether ``exact`` is a decimal of at most six places (2, 0.5, −1.25): typed exactly."""
    if not exact.is_Rational:
        return False
    q = int(exact.q)
    for p in (2, 5):
        while q % p == 0:
            q //= p
    return q == 1 and approx(exact) == approx(exact).quantize(Decimal("1e-6"))


def tolerance(exact: sp.Expr, rules: Rules) -> Decimal:
    """How far from ``exact`` a number typed in may be, under ``rules`` (a value the student
    can type exactly, such as 2 or 0.5, must be typed exactly under the digits rules)."""
    e = approx(exact)
    if rules.relative is not None:
        return ZERO_TOL if abs(e) < ZERO_LEVEL else Decimal(repr(rules.relative)) * abs(e)
    if rules.absolute is not None:
        return Decimal(repr(rules.absolute))
    if _short(exact):
        return EXACT_TOL
    if rules.digits == "figures":
        if abs(e) < ZERO_LEVEL:
            return ZERO_TOL
        unit = Decimal(1).scaleb(e.adjusted() - max(rules.at_least, 1) + 1)
    else:
        unit = Decimal(1).scaleb(-rules.at_least)
    return unit if rules.truncation else unit / 2


def value(exact: sp.Expr) -> Decimal:
    """``exact`` to :data:`DIGITS` significant digits."""
    e = approx(exact)
    if e == 0:
        return Decimal(0)
    return e.quantize(Decimal(1).scaleb(e.adjusted() - DIGITS + 1)).normalize()


def _plain(d: Decimal | None) -> str:
    return format(d, "f") if d is not None else ""


def _escape(text: str) -> str:
    """A word of a drop-down with cloze's special characters escaped."""
    for c in '\\}#~/"':
        text = text.replace(c, "\\" + c)
    return text


def _words() -> dict[str, str]:
    return wording()["moodle"]


def _line(ask: Ask, weight: sp.Rational, rules: Rules) -> Line:
    words = _words()
    if ask.vector is not None:
        vec = ask.vector
        blanks = tuple(Blank(weight / 3, value(c), tolerance(c, rules), exact=c) for c in vec)
        return Line(ask.part, words[ask.sentence], blanks)
    choices = tuple(words[c] for c in ask.choices)
    return Line(ask.part, words[ask.sentence], (Blank(weight, choices=choices),))


def lines(solution: Solution, settings: Settings, ask_side: bool = True) -> list[Line]:
    """The question's lines for one solved problem (the blanks its kind's answer form asks
    for), each part weighed as the exercise says."""
    kind, rules = solution.kind, settings.rules

    def w(ask: Ask) -> sp.Rational:
        if ask.weight is None:
            return sp.Integer(1)
        return sp.Rational(settings.weights.get(key(ask.weight, kind), 1)) / ask.share

    return [_line(ask, w(ask), rules) for ask in of(kind).answer.blanks(solution, ask_side)]


def integer_weights(all_lines: list[Line]) -> list[list[int]]:
    """The blanks' weights as the whole numbers cloze wants, in the same proportions."""
    weights = [b.weight for line in all_lines for b in line.blanks]
    scale = math.lcm(*[int(sp.Rational(x).q) for x in weights]) if weights else 1
    out = []
    for line in all_lines:
        out.append([max(int(b.weight * scale), 0) for b in line.blanks])
    return out


def question_html(all_lines: list[Line]) -> str:
    """The lines as HTML paragraphs with the blanks in place."""
    from html import escape

    out = []
    for line, weights in zip(all_lines, integer_weights(all_lines), strict=True):
        codes = [b.code(wt) for b, wt in zip(line.blanks, weights, strict=True)]
        names = ("x", "y", "z") if len(codes) == 3 else ("choice",)
        marker = {n: f"\x00{i}\x00" for i, n in enumerate(names)}
        text = escape(line.sentence.format(**marker))
        for i, code in enumerate(codes):
            text = text.replace(f"\x00{i}\x00", code)
        out.append(f"<p>{text}</p>")
    return "\n".join(out)
