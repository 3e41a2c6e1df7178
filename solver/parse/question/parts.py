"""A shape cut down by a bound written beside it — 'the upper hemisphere x² + y² + z² = 100,
z ≥ 0', 'the cylinder x² + y² = 4, 0 ≤ z ≤ 3' — is a part of the shape, which raysolve does not
solve: refused naming the whole shape it would solve, never read as a box of those bounds."""

from __future__ import annotations

import re
from dataclasses import replace

from .found import Found, classify
from .kinds import OBJECTS
from .messages import say

_INEQUALITY = "≤≥<>"
#: the words before 'hemisphere' that belong to it ('the upper hemisphere')
_BEFORE_PART = re.compile(
    r"(?:\b(?:the|an?) )?(?:\b(?:upper|lower|top|bottom|northern|southern|front|back) )?\Z",
    re.IGNORECASE,
)


def restricted_shape(found: list[Found], text: str, part_at: int | None) -> str | None:
    """Why a piece that could not be read is a shape with a bound after it, or None.
    ``part_at``: where a word such as 'hemisphere' or 'half of' starts in ``text``, if one does."""
    for f in found:
        if f.what != "unread" or f.piece is None or "," not in f.source:
            continue
        head, _, rest = f.source.partition(",")
        if not any(c in rest for c in _INEQUALITY) or "=" not in head:
            continue
        shape = classify(replace(f.piece, text=head.strip()))
        if shape.what not in OBJECTS:
            continue
        words = rest.strip() if part_at is None else _part_words(text, part_at, f)
        return say("bounded", words=words, object=shape.what, text=f" ({shape.source})")
    return None


def _part_words(text: str, start: int, f: Found) -> str:
    """'the upper hemisphere …': the words that name the part, its maths shown as '…'."""
    assert f.piece is not None
    bound = f.source.partition(",")[2].strip()
    if start > f.piece.start:
        return bound
    m = _BEFORE_PART.search(text, 0, start)
    begin = start if m is None else m.start()
    return f"{text[begin : f.piece.start]}…, {bound}"
