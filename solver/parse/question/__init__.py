"""A question as printed — pasted from the notes or a problem sheet — read into the inputs of one
of raysolve's problems: :func:`read_question` returns a :class:`Reading` (which problem, and the
text of each input for the project's parser), or raises :class:`QuestionError` naming what it
found and what is missing.

Nothing is evaluated: the text is cleaned of what a PDF leaves in it (:mod:`.clean`), split into
runs of maths (:mod:`.scan`), each run read by the project's own parsers (:mod:`.found`), and
the problem chosen from one table of kinds (:mod:`.kinds`, :mod:`.choose`).
"""

from __future__ import annotations

import re
from dataclasses import replace

from ...core.vector import Vec3
from ...errors import LimitError
from ...words import wording
from ..letters import parameter_of, respelled
from ..semicolons import decimal_commas
from ..tokens import unexpected
from .axes import axis_cylinders
from .choose import choose
from .clean import clean, decimals_of, interval_domain, t_interval
from .derived import asked_by_letter, centre_starts, coordinate_points, three_point_planes
from .found import (
    Found,
    RoleClash,
    bound_after,
    classify,
    corners,
    gap_words,
    naming_word,
    worded,
)
from .kinds import KINDS, Kind, Reading
from .messages import QuestionError, say
from .phrases import phrased
from .scan import Piece, scan, stray, words, words_as_maths
from .worked import worked

__all__ = ["KINDS", "MAX_LENGTH", "Kind", "QuestionError", "Reading", "clean", "read_question"]

#: the longest question read (the notes' longest worked example is about 1,500 characters)
MAX_LENGTH = 6000

_ORIGIN_PHRASES = (
    (r"\b(?:centred|centered|centre|center)(?: is)?(?: at)? the origin\b", "centre"),
    (r"\b(?:starts?|starting|from|leaves|through)(?: at)? the origin\b", "origin"),
)

#: 'the plane through the origin', 'a plane that passes through the origin': the plane's point
_PLANE_BEFORE = re.compile(r"\bplane (?:that |which )?(?:passes |passing |goes |going )?\Z", re.I)


def read_question(text: str) -> Reading:
    """What the question asks, and the text of each input for the solver."""
    if len(text) > MAX_LENGTH:
        raise LimitError(say("too-long", length=len(text), limit=MAX_LENGTH))
    cleaned = clean(text)
    if not cleaned:
        raise QuestionError(say("empty"))
    letter = parameter_of(cleaned)  # (1, 0, 0) + λ(1, 0, −2): λ is the notes' t
    spelled = respelled(cleaned, letter)
    question, working = worked(spelled)
    if working:  # pasted with its worked solution: the question is the text before it
        try:
            return _read(text, question, letter, working)
        except QuestionError:  # not a whole question without it: read as typed, as before
            pass
    return _read(text, spelled, letter, "")


def _read(typed: str, spelled: str, letter: str, working: str) -> Reading:
    """The reading of the question ``spelled`` (cleaned, its parameter written t), the notes
    that say how it could have been read otherwise, ``working`` said as not read."""
    bound = t_interval(spelled)
    if bound:  # 't ∈ [0, 5]' after the ray: read with it, the ray's reader would misname it
        raise QuestionError(say("t-bound", words=bound))
    cleaned = words_as_maths(phrased(spelled))
    reading = choose(gather(cleaned), set(words(cleaned)) | asked_by_letter(cleaned), cleaned)
    decimals = [(a, b) for a, b in decimals_of(typed) if _holds(spelled, b.replace(".", "·"))]
    notes = tuple(("decimal", {"typed": a, "read": b}) for a, b in decimals)
    notes += tuple(("comma", {"typed": a, "read": b}) for a, b in decimal_commas(spelled))
    if letter:
        notes += (("parameter", {"letter": letter}),)
    domain = interval_domain(typed)
    if domain and not working:
        notes += (("domain", {"domain": domain}),)
    notes += reading.notes
    if working:
        notes += (("worked", {"working": _opening(working)}),)
    return replace(reading, text=cleaned, notes=notes)


def _holds(text: str, number: str) -> bool:
    """Whether ``number`` stands in ``text`` as a number of its own (0·5, not the end of 10·5)."""
    return re.search(rf"(?<![\d·]){re.escape(number)}(?![\d·])", text) is not None


def _opening(working: str, most: int = 6) -> str:
    """The first words of the text taken as a worked solution, as the reading line quotes them."""
    said = working.split()
    return " ".join(said[:most]) + ("…" if len(said) > most else "")


def gather(text: str) -> list[Found]:
    """Every piece of maths in the cleaned question, read; pieces that belong together (the six
    faces of a box split by 'and', a box's two corners) joined first."""
    pieces = scan(text)
    odd = stray(text, pieces)
    if odd is not None:
        message, hint = unexpected(odd[0])
        raise QuestionError(say("stray", text=odd[1], error=f"{message}; {hint}"))
    found: list[Found] = []
    k = 0
    listed = ""  # the naming word of the list of equations being read ('the planes …')
    while k < len(pieces):
        listed = _listed(text, found[-1] if found else None, pieces[k], listed)
        current, last = classify(pieces[k], listed), k
        while k + 1 < len(pieces):
            joined = _join(text, current, pieces[k + 1])
            if joined is None:
                break
            current, k = joined, k + 1
        if k == last and current.what not in ("ray", "box"):
            current, k = _run(text, pieces, k, current)
        found.append(current)
        k += 1
    try:
        found = bound_after(found, text)
    except RoleClash as clash:
        names = wording()["question-found"]
        roles = {"before": names[clash.before], "after": names[clash.after]}
        raise QuestionError(say("two-roles", text=clash.found.source, **roles)) from None
    for pattern, role in _ORIGIN_PHRASES:
        for m in re.finditer(pattern, text, re.IGNORECASE):
            piece = Piece("the origin", m.start(), m.end())
            if _PLANE_BEFORE.search(text, 0, m.start()):  # 'the plane through the origin'
                found.append(
                    Found("vector", "(0, 0, 0)", Vec3(0, 0, 0), "point", piece, None, "plane")
                )
                continue
            found.append(Found("vector", "(0, 0, 0)", Vec3(0, 0, 0), role, piece))
    found = coordinate_points(centre_starts(text, three_point_planes(text, found)))
    return worded(axis_cylinders(text, found))


_LIST = ((), ("and",), ("or",))


def _listed(text: str, before: Found | None, piece: Piece, listed: str) -> str:
    """The naming word an equation shares with the equations before it in a list joined by
    commas, 'and' or 'or' ('the planes z = 1 and z = 2': both are named by 'planes'), or ''."""
    if before is None or before.piece is None or "=" not in piece.text or naming_word(piece.lead):
        return ""
    if "=" not in before.source or gap_words(text, before.piece, piece) not in _LIST:
        return ""
    if "between" in before.piece.lead[-3:]:  # 'between y = 0 and y = 2': a bound, not a list
        return ""
    return naming_word(before.piece.lead) or listed


def _run(text: str, pieces: list[Piece], k: int, current: Found) -> tuple[Found, int]:
    """The longest run of equations from pieces[k] parted only by commas and 'and' that reads
    as one box or ray ('the planes x = 0 and x = 2, y = 0 and y = 2, z = 0 and z = 2'), and
    the index of its last piece; ``current`` (pieces[k] alone) when none does."""
    m = k
    while m + 1 < len(pieces) and _related(pieces[m + 1].text) and not pieces[m + 1].label:
        gap = gap_words(text, pieces[m], pieces[m + 1])
        if not _related(pieces[m].text) or gap not in _LIST[:2]:
            break
        m += 1
    for end in range(m, k, -1):
        joined = pieces[k]
        for nxt in pieces[k + 1 : end + 1]:
            joined = joined.joined(nxt)
        found = classify(joined)
        if found.what in ("ray", "box"):
            return found, end
    return current, k


def _related(text: str) -> bool:
    """Whether a piece is an equation or a range ('x = 0', '0 ≤ x ≤ 2', 'x ∈ [0, 2]'): one of a
    box's faces or of a ray's equations, which may be joined to the next."""
    return any(c in text for c in "=≤≥<>∈")


def _join(text: str, current: Found, nxt: Piece) -> Found | None:
    """``current`` and the next piece as one, when together they read as a ray or a box."""
    piece = current.piece
    assert piece is not None
    gap = gap_words(text, piece, nxt)
    if nxt.label or gap not in ((), ("and",), ("to",)):
        return None
    if _related(piece.text) and _related(nxt.text) and gap != ("to",):
        joined = classify(piece.joined(nxt))
        return joined if joined.what in ("ray", "box") else None
    vectors = current.what == "vector" and classify(nxt).what == "vector"
    if vectors and (current.named == "box" or current.role == "corner"):
        box = corners(piece, nxt)
        return box if box.what == "box" else None
    return None
