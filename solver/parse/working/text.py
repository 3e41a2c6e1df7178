"""A line of working as typed → text the problem parser reads, with the same columns.

Students write what the parser's grammar has no token for: ``‖v‖`` and ``|v|`` for a length,
``±`` (or ``+/-``) in the quadratic formula, ``'s`` (the ray's start), ``∴`` and ``=>`` between
steps, ``≈`` before a decimal, a full stop
at the end of a sentence, ``x-plane`` for a face. Each is rewritten in place by a character of the
same width, so every column the parser reports is still a column of the student's line; a length
becomes a bracket whose column is remembered, and ``±`` gives two texts, one per sign. The
reader's own messages (:func:`phrase`) are here too.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from ...words import wording
from ..answers import MARKDOWN, side_dashes
from ..letters import parameter_of, respelled

_ARROWS = "∴∵⇒⟹→⟶"  # therefore, because, implies: each ends the step before it (as ';')
_APPROX = "≈≃≅"  # read as '=': a decimal is judged by its digits anyway
_FACE_WORD = re.compile(r"\b([xyz])[-‐‑–](?=[a-z])")  # x-plane, y-value, z-component
#: a full stop after a word, a bracket or the notes' '$ .' (spaces before it)
_STOP = re.compile(r"(?<=[A-Za-z)\]$])\s*\.(?=\s|$|[}$])")
_PM = "±∓"
_NOT = re.compile(r"n['’]t\b")
_POSSESSIVE = re.compile(r"(?<=[A-Za-z])['’]s\b|(?<=[a-z]s)['’](?=\s|[,;:.)]|$)")  # ray's, rays'
_CROSS = re.compile(r"(?<=\) )x(?= \()")  # ") x (" between two brackets: a cross product
#: the t named in P(t = 2/3): P(2/3), the point at t = 2/3
_P_OF_T = re.compile(r"(?<=\bP\()\s*t\s*=(?!=)")
#: a point by its coordinates in brackets, (x = 5/3, y = 0, z = -4/3): read as (5/3, 0, -4/3)
_NAMED_POINT = re.compile(r"\(\s*[xX]\s*=[^,()=]+,\s*[yY]\s*=[^,()=]+,\s*[zZ]\s*=[^,()=]+\)")
_ASCII_PM = {"+/-": "±  ", "-/+": "∓  "}  # --plain prints ± as +/-
#: a LaTeX row break that starts another step (``\\begin{aligned} … \\\\ 3t &= 2``): read as ';'; a
#: row that goes on (``\\\\ &= 3``) or a matrix's row is left to the front end
_ROW = re.compile(r"\\\\(?!\s*&)")
_MATRIX = re.compile(r"\\begin\{[a-zA-Z]*matrix\*?\}.*?(?:\\end\{[a-zA-Z]*matrix\*?\}|$)")


@dataclass(frozen=True)
class Prepared:
    """``texts``: one text (two when the line has ±: the + reading, then the − reading);
    ``norms``: the columns of the brackets that stand for ‖ … ‖ or | … |."""

    texts: tuple[str, ...]
    norms: frozenset[int]

    @property
    def text(self) -> str:
        return self.texts[0]


class BarError(ValueError):
    """A ‖ or | with no partner: ``column`` is where the lone bar is."""

    def __init__(self, column: int) -> None:
        super().__init__(column)
        self.column = column


#: a set of points in braces, {(−2, 1, 0), (−1, 2, 0)}: its points, as the answer reader
#: reads them (the braces become spaces, column for column)
_POINT_SET = re.compile(r"(?<![A-Za-z}])\{(\s*[(\[][^{}]*[)\]]\s*)\}")  # not \\frac{(…)}


def prepare(line: str) -> Prepared:
    """The line with the notes' extra symbols rewritten, column for column."""
    line = _POSSESSIVE.sub(lambda m: m.group(0)[1:] + " ", line)  # the ray's → the rays
    for ascii_pm, pm in _ASCII_PM.items():
        line = line.replace(ascii_pm, pm)
    line = respelled(line, _parameter(line))  # 3λ = 2, s = 2/3: the notes' t, column for column
    line = MARKDOWN.sub(lambda m: " " * len(m[0]), line)
    if "\\\\" in line:
        kept = [m.span() for m in _MATRIX.finditer(line)]
        line = _ROW.sub(lambda m: m[0] if any(a <= m.start() < b for a, b in kept) else "; ", line)
    chars = list(line)
    text = line
    for i, c in enumerate(text):
        if c in _ARROWS:
            chars[i] = ";"
        elif c in _APPROX:
            chars[i] = "="
        elif c == "=" and text.startswith("=>", i):
            chars[i], chars[i + 1] = ";", " "
    text = "".join(chars)
    text = _FACE_WORD.sub(lambda m: m.group(1) + "_", text)
    text = text.replace("⊥", "_")  # v⊥, w⊥: the parts across a cylinder's axis (v_perp)
    text = _CROSS.sub("×", text)  # (B - A) x (C - A): --plain's cross product
    text = _NOT.sub("nt ", text)  # doesn't → doesnt (a quote is no token)
    text = _STOP.sub(_stop, text)
    text = _P_OF_T.sub(lambda m: " " * len(m[0]), text)  # P(t = 2/3) is P(2/3)
    text = side_dashes(text)  # '(…) - back', as an answer reads it
    text = _POINT_SET.sub(lambda m: " " + m[1] + " ", text)  # {A, B}: the points A and B
    text = _NAMED_POINT.sub(
        lambda m: re.sub(r"[xyzXYZ]\s*=", lambda n: " " * len(n[0]), m[0]), text
    )
    text, norms = _bars(text.replace("\\|", "||"))  # LaTeX's \|v\| is ||v||, column for column
    if not any(c in _PM for c in text):
        return Prepared((text,), norms)
    plus = text.replace("±", "+").replace("∓", "-")
    minus = text.replace("±", "-").replace("∓", "+")
    return Prepared((plus, minus), norms)


def _stop(m: re.Match[str]) -> str:
    """A full stop blanked; one with a sentence after it ends that clause, as ';' does ("n =
    (0, 1, 0). The vector L … the light source": the source is not n's)."""
    rest = m.string[m.end() :].strip(" $")
    return " " * (len(m[0]) - 1) + (";" if rest else " ")


def _parameter(line: str) -> str:
    """The letter a line of working writes the ray's parameter with, when it is not t (λ, μ, s;
    k and u are too often other names in a working)."""
    letter = parameter_of(line, loose=True)
    return letter if letter in "sλμ" else ""


def _bars(text: str) -> tuple[str, frozenset[int]]:
    """‖v‖, ||v|| and |v| become (v) (|| as '( ' and ' )'); the opening columns are returned."""
    chars = list(text)
    opens: list[int] = []
    norms: set[int] = set()
    i = 0
    while i < len(text):
        c = text[i]
        width = 2 if text.startswith("||", i) else 1
        if c not in "‖|":
            i += 1
            continue
        if not opens:  # bars do not nest: the next one closes
            opens.append(i)
            chars[i] = "("
            if width == 2:
                chars[i + 1] = " "
        else:
            start = opens.pop()
            norms.add(start)
            if width == 2:
                chars[i] = " "
                chars[i + 1] = ")"
            else:
                chars[i] = ")"
        i += width
    if opens:
        raise BarError(opens[-1])
    return "".join(chars), frozenset(norms)


def phrase(key: str, **values: Any) -> str:
    """A message of the working's reader ([working-read] in templates/steps-working.toml), its
    {names} filled with plain text."""
    return wording()["working-read"][key].format(**values)
