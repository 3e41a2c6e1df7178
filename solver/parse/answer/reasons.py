"""What an answer gives beside its answer: the reasons and the working it is not marked on
(``since t < 0``, ``n·v = 3 > 0 so behind``, ``no intersection: t < 0``), blanked from the text
the same length; and a mixed number (``1 2/3``), refused by name."""

from __future__ import annotations

import re
from fractions import Fraction

from ...errors import ParseError
from ..answers import segments
from .vocabulary import CONCLUSION, DOT, REASONS, WORKING


def reasons_of(text: str) -> tuple[str, list[str]]:
    """The text with its reasons blanked (same length, so columns stay true), and the reasons.

    A reason runs from a word such as 'since' or 'because' to the end of its part of the text;
    a part that is working (an inequality, a dot product such as n·v) is a reason from where the
    working starts (:func:`_working_start`) to a conclusion ('so behind') or a ':' after it.
    """
    reasons: list[str] = []
    if not (REASONS.search(text) or WORKING.search(text)):
        return text, reasons  # nothing that could start a reason: the common case, at once
    chars = list(text)
    for start, end in segments(text):
        part = text[start:end]
        found = REASONS.search(part)
        working = None if found else WORKING.search(part)
        cut = start + found.start() if found else None
        if working is not None:
            cut = start + _working_start(part, working.start())
        dot = DOT.search(part) if found is None else None
        if dot is not None and part[: dot.start()].rstrip().endswith(")"):
            cut = start + dot.start()  # '(5/3, 0, −4/3) n·v = 3 > 0 so behind': the point stays
        if cut is None:
            continue
        then = CONCLUSION.search(text, cut, end)  # 'n·v > 0 so behind': the verdict stays
        stop = then.start() if then is not None else end
        colon = text.find(":", start + working.end(), stop) if working is not None else -1
        stop = colon + 1 if colon >= 0 else stop  # 't < 0: no intersection': the answer stays
        if text[cut:stop].strip():
            reasons.append(text[cut:stop].strip(" :"))
        chars[cut:stop] = " " * (stop - cut)
    return "".join(chars), reasons


def _working_start(part: str, at: int) -> int:
    """Where the working found at ``at`` starts in its part: at the bracket it is in, after
    words ('no intersection (t < 0)'), or after the last ':' before it ('no intersection:
    t < 0'); else the part's start (the whole part is working)."""
    depth, opened = 0, -1
    for i, ch in enumerate(part[:at]):
        if ch in "([{":
            opened = i if depth == 0 else opened
            depth += 1
        elif ch in ")]}":
            depth = max(depth - 1, 0)
    if depth > 0 and part[:opened].strip() and _closes_at_end(part, opened):
        return opened
    return part.rfind(":", 0, at) + 1


def _closes_at_end(part: str, opened: int) -> bool:
    """Whether the bracket opened at ``opened`` closes the part: an aside ('(t < 0)'), not a
    factor of a formula ('R = 2(n·L)n − L')."""
    depth = 0
    for i in range(opened, len(part)):
        depth += (part[i] in "([{") - (part[i] in ")]}")
        if depth == 0:
            return not part[i + 1 :].strip()
    return False


#: a whole number, a space and a proper fraction, not inside brackets: '1 2/3'
_MIXED = re.compile(r"(?<![\w.)/^])(\d+)\s+(\d+)\s*/\s*(\d+)(?![\w.(/^])")


def mixed_number(text: str, how: str) -> None:
    """Refuse a mixed number by name (``t = 1 2/3``): a space between a whole number and a
    fraction reads as 1 and 2/3, or as 12/3 with a space typed in it; the student says which."""
    for m in _MIXED.finditer(text):
        whole, top, bottom = (int(g) for g in m.groups())
        depth = sum(text[: m.start()].count(c) for c in "([{")
        depth -= sum(text[: m.start()].count(c) for c in ")]}")
        if depth > 0 or not 0 < top < bottom:
            continue
        one = Fraction(whole * bottom + top, bottom)
        raise ParseError(
            f"'{m.group(0)}' reads as a mixed number, {whole} and {top}/{bottom}: write it as "
            f"one fraction, {one}, or as {whole} + {top}/{bottom}",
            text,
            m.start(),
            how,
        )
