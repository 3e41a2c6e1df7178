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
#: what an option's text may hold besides its maths: words, parted by spaces or commas (a stray
#: quote, a control character or a comma at the end is refused as the option's parser refuses it)
_WORDS = re.compile(r"\s*(?:[^\W\d_]+(?:\s*,?\s*[^\W\d_]+)*)?\s*\Z")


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
    try:
        found = gather(words_as_maths(clean(f"the {noun} {text}")))
        given = candidates(found).get(role, [])
    except RaysolveError:
        return None
    if len(given) != 1 or not found:
        return None
    used = {id(f) for f in given[0].sources}
    typed = words_as_maths(" ".join(text.split()))
    if any(id(f) not in used or f.source not in typed for f in found) or notes_of(given[0]):
        return None
    for f in found:
        typed = typed.replace(f.source, " ", 1)
    return given[0].value if _WORDS.match(typed) else None
