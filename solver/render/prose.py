"""Sentences wrapped to a width without ever breaking inside a piece of maths.

rich wraps text at any space, so piped output (80 columns) split vectors and equations across
lines (``x² + y²`` / ``+ z² = 57``). Here a sentence breaks only at a space that is prose:

* never inside a value the working put into the sentence (:func:`keep` marks it);
* never beside an operator (``=``, ``+``, ``−``, ``·``, ``<``, ``≤``, ``≈`` …), so literal maths
  in a template (``n·v = 0``, ``t > 0``) stays whole;
* never inside brackets that hold maths (``(1/√6, −1/√6, 2/√6)``); brackets of words
  (``(it is met first)``) break as prose does.

Only a piece of maths wider than the whole line is broken: after a comma, else at a space, else
(for a line narrower than any word) anywhere, so nothing is ever cut off.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:  # rich loads with the first Prose, not with this module (wrap needs none)
    from rich.console import Console, ConsoleOptions, RenderResult
    from rich.text import Text

#: stands for a space inside a piece of maths until the sentence is laid out
GLUE = "\x1f"
_SPACES = (" ", GLUE)
#: tokens that bind the words on either side of them
_OPERATORS = frozenset(
    ["=", "+", "-", "−", "·", "×", "<", ">", "≤", "≥", "≈", "±", "≠", "→", "∈", "~"]
    + ["<=", ">=", "!=", "->", "+/-"]
)
#: a word that makes a bracket prose rather than maths (two letters or more, not a function);
#: maths names single letters (x, t, n·v, P₀, ‖v‖)
_WORD = re.compile(r"[^\W\d_₀-₉⁰-⁹²³¹]{2,}")
_FUNCTIONS = frozenset({"sqrt", "cos", "sin", "tan", "exp", "log"})


def keep(maths: str) -> str:
    """``maths`` marked so that it is never broken across lines."""
    return maths.replace(" ", GLUE)


def line_starts(text: str, width: int) -> list[int]:
    """The offsets in ``text`` where each line after the first begins, for lines of at most
    ``width`` characters (a break's space ends the line before it)."""
    width = max(width, 1)
    starts: list[int] = []
    units = _units(text)
    line = units[0][0] if units else 0
    for start, end in units:
        if end - line <= width:
            continue
        # on a line of its own; or, when it is wider than a line, wherever it breaks better
        if start > line and (
            end - start <= width or _cut(text, start, width)[0] < _cut(text, line, width)[0]
        ):
            starts.append(start)
            line = start
        while end - line > width:  # wider than a line: it breaks inside
            line = _cut(text, line, width)[1]
            starts.append(line)
    return starts


def wrap(text: str, width: int) -> list[str]:
    """``text`` as lines of at most ``width`` characters, broken only where prose may break."""
    out: list[str] = []
    for paragraph in text.split("\n"):
        edges = [0, *line_starts(paragraph, width), len(paragraph)]
        lines = zip(edges, edges[1:], strict=False)
        out += [paragraph[a:b].rstrip().replace(GLUE, " ") for a, b in lines]
    return out


def _units(text: str) -> list[tuple[int, int]]:
    """The spans of ``text`` that must stay on one line: words, with every space that must not
    break (beside an operator, inside brackets of maths) joined into them."""
    units: list[tuple[int, int]] = []
    pos, previous, depth = 0, "", 0
    for word in text.split(" "):
        span = (pos, pos + len(word))
        pos += len(word) + 1
        if units and (depth > 0 or not word or _is_operator(word) or _is_operator(previous)):
            units[-1] = (units[-1][0], span[1])
        else:
            units.append(span)
        previous = word
        depth = _open_maths(text[units[-1][0] : units[-1][1]])
    return [(a, b) for a, b in units if text[a:b].strip(" " + GLUE)]


def _is_operator(word: str) -> bool:
    return word in _OPERATORS


def _open_maths(unit: str) -> int:
    """How many brackets holding maths are open at the end of ``unit`` (0 for prose brackets)."""
    opened: list[int] = []
    for i, c in enumerate(unit):
        if c in "([":
            opened.append(i)
        elif c in ")]" and opened:
            opened.pop()
    if not opened:
        return 0
    words = [w for w in _WORD.findall(unit[opened[0] + 1 :]) if w.lower() not in _FUNCTIONS]
    return 0 if words else len(opened)


def _cut(text: str, line: int, width: int) -> tuple[int, int]:
    """Where to break a piece of maths too wide for a line that begins at ``line``, and how good
    a place it is (0 best): before the last operator outside brackets that fits past half the
    line (as a chain breaks before '='), else after the last comma that fits, else at the last
    space, else at the width."""
    limit = min(line + width + 1, len(text))  # a break at p ends the line with the space at p - 1
    operators, commas, spaces = [], [], []
    depth = 0
    for p in range(line + 1, limit + 1):
        c = text[p - 1]
        depth += (c in "([") - (c in ")]")
        if c not in _SPACES or p == line + 1:
            continue
        spaces.append(p)
        if text[p - 2] == ",":
            commas.append(p)
        after = re.split(f"[ {GLUE}]", text[p:], maxsplit=1)[0]
        if depth <= 0 and after in _OPERATORS and p - line > width // 2:
            operators.append(p)
    for rank, places in enumerate((operators, commas, spaces)):
        if places:
            return rank, places[-1]
    return 3, line + width


def rich_text() -> Any:
    """rich's Text class, imported on first use."""
    from rich.text import Text

    return Text


class Prose:
    """A sentence (a str, or a styled rich Text) as a renderable, wrapped by :func:`line_starts`
    at the width it is given; ``indent`` goes before every line."""

    def __init__(self, text: str | Text, style: str = "", indent: str = ""):
        self.text = text if not isinstance(text, str) else rich_text()(text, style=style)
        self.indent = indent

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        width = options.max_width - len(self.indent)
        for paragraph in self.text.split("\n", allow_blank=True):
            for line in paragraph.divide(line_starts(paragraph.plain, width)):
                line.rstrip()
                line.plain = line.plain.replace(GLUE, " ")
                if self.indent:
                    line = rich_text()(self.indent) + line
                line.no_wrap, line.overflow = True, "ignore"
                yield line
