"""An option's value read as the question reader reads the same object in a question: one reader,
not two languages. ``--plane 'through (0, 0, -4) with normal (0, 0, 1)'`` is the plane a question
names as 'the plane through (0, 0, -4) with normal (0, 0, 1)'; ``--point 'P(0, 3, 4)'`` is the
point of 'the point P(0, 3, 4)'.

The option's own parser is tried first (its message stands when neither reads the text); then
the text is read as the question 'the <noun> <text>', and taken only when that question holds
exactly one object of the option's kind, made of every piece of maths in the text, each piece as
typed (a question's cleaning reads '16 · 5' as a decimal and says so; an option has no line to
say it in, so the option's parser's refusal stands), nothing but words beside them, and nothing
the reading took that the words could have meant otherwise.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from ...errors import RaysolveError
from .clean import clean
from .kinds import candidates, notes_of
from .scan import words_as_maths

#: the role of the question reader each option fills, and the noun that names it in a question
#: (an option not here is a shape: its role and noun are its name)
_ROLES = {
    "mirror": ("plane", "plane"),
    "point": ("point", "point"),
    "normal": ("normal", "normal"),
    "direction": ("direction", "direction"),
    "ray": ("ray", "ray"),
}
_MATHS = "\x00"  # where a piece of maths stood, once read
_TOKEN = re.compile(r"\x00|,|[^\W\d_]+|\S")


def _only_words(rest: str) -> bool:
    """Whether what an option's text holds besides its maths is words, parted by spaces or by
    commas between two things (a stray quote, a control character or a comma at the end is
    refused, as the option's parser refuses it)."""
    tokens = _TOKEN.findall(rest)
    for k, tok in enumerate(tokens):
        if tok == ",":
            if k == 0 or k == len(tokens) - 1 or tokens[k - 1] == ",":
                return False
        elif tok != _MATHS and not tok.isalpha():
            return False
    return True


def read_option(field: str, text: str, parse: Callable[[str], object]) -> object:
    """``text`` given as the option ``field``, read by ``parse`` or else as a question would
    read it; the parser's error when neither reads it."""
    try:
        return parse(text)
    except RaysolveError as err:
        value = described(field, text)
        if value is None:
            raise err from None
        return value


def described(field: str, text: str) -> object | None:
    """The one object of ``field``'s kind that the question 'the <noun> <text>' holds, when
    every piece of maths in the text is part of it; None otherwise."""
    from . import gather  # the package imports this module's neighbours first

    role, noun = _ROLES.get(field, (field, field))
    if _MATHS in text:
        return None
    try:
        found = gather(words_as_maths(clean(f"the {noun} {text}")))
        given = candidates(found).get(role, [])
    except RaysolveError:
        return None
    if len(given) != 1 or not found:
        return None
    used = {id(f) for f in given[0].sources}
    typed = words_as_maths(" ".join(text.split()))
    # a piece joined to the next ('0 ≤ x ≤ 2 and 0 ≤ y ≤ 3') is both, parted by ', '
    parts = [part for f in found for part in _parts(f.source)]
    if any(id(f) not in used for f in found) or notes_of(given[0]):
        return None
    for part in parts:
        if part not in typed:
            return None
        typed = typed.replace(part, _MATHS, 1)
    return given[0].value if _only_words(typed) else None


def _parts(source: str) -> list[str]:
    """A piece's text cut at each ', ' outside brackets (where two pieces were joined)."""
    parts, depth, start = [], 0, 0
    for k, c in enumerate(source):
        depth += {"(": 1, "[": 1, ")": -1, "]": -1}.get(c, 0)
        if depth == 0 and source.startswith(", ", k):
            parts.append(source[start:k])
            start = k + 2
    return [*parts, source[start:]]
