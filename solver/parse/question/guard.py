"""What a reading must not leave out. A question that asks for more than raysolve works out (an
angle, a distance, a chord's length, the normal where a ray meets a sphere), or that bounds its
object (a cylinder between two planes, a square or a disc in a plane, half a sphere), is refused
in one line naming the words, rather than answered as the whole intersection."""

from __future__ import annotations

import re

from ...words import wording
from .found import Found
from .kinds import BY_KEY, OBJECTS, Reading
from .messages import QuestionError, say

#: what a question may ask that no problem of raysolve's works out
_BEYOND = re.compile(
    r"\b(?:the |an? |its )?(?:angles?|distances?|chords?|(?<!unit )lengths?|areas?|volumes?"
    r"|refract(?:s|ed|ion|ing)?|transmitted|intensity|brightness|shadows?)\b|\bhow (?:far|long)\b",
    re.IGNORECASE,
)
#: the normal at the point met, which the working of these problems does not give
_NORMAL = re.compile(r"\b(?:the |a |its )?(?:unit |outward |surface )?normals?\b", re.IGNORECASE)
#: words that bound an object: only a part of it is meant
_PART = re.compile(
    r"\b(?:(?:the |an? )?(?:(?:upper|lower|top|bottom|front|back|left|right|near|far|northern"
    r"|southern|positive|negative) )?(?:half|halves)(?!-line)(?: of)?|(?:the |an? )?(?:hemispheres?"
    r"|squares?|rectangles?|rectangular|dis[ck]s?|circles?|annulus|segments?|portions?|patch"
    r"|slab|strip|quadrant|octant)|part of|section of)\b",
    re.IGNORECASE,
)
#: words before an equation that make it a bound ('between y = 0 and y = 2', 'for 0 ≤ y ≤ 2')
_BOUND_LEAD = frozenset({"between", "for", "from", "where", "when", "with", "above", "below"})
_BOUND_LEAD |= frozenset({"within", "inside", "outside"})
_INEQUALITY = ("≤", "≥", "<", ">")


def guard(reading: Reading, found: list[Found], text: str) -> None:
    """Refuse a reading that would leave out part of what the question asks or gives."""
    asked = _BEYOND.search(text)
    if asked is None and not BY_KEY[reading.key].normal:
        asked = _NORMAL.search(text)
    if asked is not None:
        what = wording()["question-found"][_object(reading)]
        raise QuestionError(say("beyond", asked=_phrase(text, asked.start(), found), object=what))
    bound = _bound(reading, found, text)
    if bound is not None:
        raise QuestionError(bound)


def _bound(reading: Reading, found: list[Found], text: str) -> str | None:
    used = {id(f) for f in reading.sources}
    name = _object(reading)
    whole = next((f.source for f in reading.sources if f.what == name), "")
    for k, f in enumerate(found):
        if id(f) in used or f.piece is None or f.what == "ray" or f.what == "vector":
            continue
        maths = "=" in f.source or any(c in f.source for c in _INEQUALITY)
        lead = set(f.piece.lead[-3:])
        if maths and (any(c in f.source for c in _INEQUALITY) or lead & _BOUND_LEAD):
            start = _lead_start(text, f)
            end = f.piece.end
            for g in found[k + 1 :]:  # 'between y = 0 and y = 2': the bound's other side
                if g.piece is None or id(g) in used or g.piece.lead not in ((), ("and",)):
                    break
                end = g.piece.end
            return say("bounded", words=text[start:end], object=name, text=whole)
    part = _PART.search(text)
    if part is not None and reading.key != "box":
        words = _phrase(text, part.start(), found)
        return say("bounded", words=words, object=name, text=whole)
    return None


def _lead_start(text: str, f: Found) -> int:
    """Where the bounding word before ``f`` starts ('between', 'for' …), or ``f`` itself."""
    assert f.piece is not None
    before = text[: f.piece.start]
    best = f.piece.start
    for word in _BOUND_LEAD:
        hits = list(re.finditer(rf"\b{word}\b", before, re.IGNORECASE))
        if hits and len(before[hits[-1].end() :].split()) <= 3:
            best = min(best, hits[-1].start())
    return best


def _phrase(text: str, start: int, found: list[Found]) -> str:
    """The question's words from ``start`` to the end of its clause, each piece of maths in it
    shown as '…' (at most twelve words)."""
    end = len(text)
    for stop in ".?!;":
        at = text.find(stop + " ", start)
        if at != -1:
            end = min(end, at)
    if text.endswith((".", "?", "!")) and end == len(text):
        end -= 1
    out, at = [], start
    for f in sorted((g for g in found if g.piece is not None), key=lambda g: g.piece.start):
        assert f.piece is not None
        if start <= f.piece.start < end:
            out.append(text[at : f.piece.start] + "…")
            at = max(at, f.piece.end)
    out.append(text[at:end])
    said = "".join(out).split()
    phrase = " ".join(said[:12]) + (" …" if len(said) > 12 else "")
    return phrase[:1].lower() + phrase[1:]


def _object(reading: Reading) -> str:
    """The object of the reading's problem ('plane', 'sphere' …)."""
    for f in reading.sources:
        if f.what in OBJECTS:
            return f.what
    return next((name for name in OBJECTS if name in reading.inputs), "plane")
