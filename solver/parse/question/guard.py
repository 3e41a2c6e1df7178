"""What a reading must not leave out. A question that asks for more than raysolve works out (an
angle, a distance, a chord's length, the normal where a ray meets a sphere), or that bounds its
object (a cylinder between two planes, a square or a disc in a plane, half a sphere), is refused
in one line naming the words, rather than answered as the whole intersection."""

from __future__ import annotations

import re

from ...core.vector import Vec3
from ...words import wording
from .agree import factor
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
    r"|squares?(?! of (?:the |its )?radius)|rectangles?|rectangular|dis[ck]s?|circles?|annulus"
    r"|segments?|portions?|patch|slab|strip|quadrant|octant)|part of|section of)\b",
    re.IGNORECASE,
)
#: words before an equation that make it a bound ('between y = 0 and y = 2', 'for 0 ≤ y ≤ 2')
_BOUND_LEAD = frozenset({"between", "for", "from", "where", "when", "with", "above", "below"})
_BOUND_LEAD |= frozenset({"within", "inside", "outside", "before", "after", "until", "till"})
#: words that join a bound on t to its numbers ('between 0 and 1', 'in [0, 5]', 'up to 2')
_T_JOIN = frozenset({("between",), ("and",), ("in",), ("to",), ("up", "to"), ("than",)})
_T_JOIN |= {(w, "than") for w in ("less", "greater", "more", "smaller", "larger", "bigger")}
_T_JOIN |= {("at", "most"), ("at", "least"), ("from",)}
_INEQUALITY = ("≤", "≥", "<", ">")
_T = re.compile(r"(?<![\w(])t(?![\w(])")  # a t of its own, not the t of t(1, 0, 0)
#: words just before a t that make it bounded ('for t between …', 'until t = 3')
_T_LEAD = frozenset({"for", "when", "whenever", "while", "before", "after", "until", "till"})
_T_LEAD |= frozenset({"within", "between", "if", "unless", "only"})
#: words after a t that bound it ('t between 0 and 1'); 'and' and 'to' alone do not
_T_AFTER = _T_JOIN - {("and",), ("to",)}


_REFRACT = re.compile(r"\brefract(?:s|ed|ion|ing|ive)?\b|\bsnell'?s?\b", re.IGNORECASE)
#: the notes' sides of a box, u1 = 2: raysolve reads a box by its faces
_SIDES = re.compile(r"\bu ?[123₁₂₃] ?= ?[-\d.·/√]+(?:(?:, ?| and )u ?[123₁₂₃] ?= ?[-\d.·/√]+)*")


def unsolvable(text: str, shapes: str) -> str | None:
    """Why a question that could not be read asks what raysolve does not solve: refraction, or
    a box by the notes' u1, u2, u3 — or None."""
    if _REFRACT.search(text):
        return say("refraction", shapes=shapes)
    sides = _SIDES.search(text)
    if sides is not None:
        return say("sides", text=sides[0])
    return None


def guard(reading: Reading, found: list[Found], text: str) -> None:
    """Refuse a reading that would leave out part of what the question asks or gives."""
    asked = _BEYOND.search(text)
    if asked is None and not BY_KEY[reading.key].normal:
        asked = _NORMAL.search(text)
    if asked is not None:
        what = wording()["question-found"][_object(reading)]
        raise QuestionError(say("beyond", asked=_phrase(text, asked.start(), found), object=what))
    _t_bound(reading, found, text)
    bound = _bound(reading, found, text)
    if bound is not None:
        raise QuestionError(bound)
    _unused_vector(reading, found, text)


def _t_bound(reading: Reading, found: list[Found], text: str) -> None:
    """Refuse a bound on t the ray's own text does not carry ('for t between 0 and 1', 'before
    t = 1', 'for 0 ≤ t ≤ 5'), as the ray's reader refuses ', t ≥ 1' after it: solving without it
    would answer another question."""
    used = {id(f) for f in reading.sources}
    for k, f in enumerate(found):
        if id(f) in used or f.piece is None or f.what not in ("unread", "number", "unsolved"):
            continue
        if _T.search(f.source) and _bounds_t(f, found[k + 1 :]):
            end = f.piece.end
            for g in found[k + 1 :]:  # 'for t between 0 and 1', 'for t in [0, 5]'
                if g.piece is None or g.piece.lead not in _T_JOIN:
                    break
                end = g.piece.end
            words = text[_lead_start(text, f) : end]
            raise QuestionError(say("t-bound", words=words))


def _bounds_t(f: Found, after: list[Found]) -> bool:
    """Whether a piece with t in it, and the words around it, bound t: a relation ('t ≥ 1'),
    a bounding word just before ('for t …', 'before t = 1', 'where t is negative') or a joining
    word after ('t between 0 and 1', 't in [0, 5]', 't up to 2'); not 'Give t to 2 d.p.',
    'Is t positive?', 'The answer is at t = 1' or 'Substitute into y = 5 − t'."""
    assert f.piece is not None
    lead = f.piece.lead
    if (
        any(c in f.source for c in _INEQUALITY)
        or _T_LEAD & set(lead[-2:])
        or lead[-1:] == ("where",)
    ):
        return True
    nxt = after[0].piece if after else None
    return nxt is not None and nxt.lead in _T_AFTER


#: the roles of a point the light starts at or passes through
_WHERE = ("origin", "through", "point")


def _unused_vector(reading: Reading, found: list[Found], text: str) -> None:
    """Refuse a vector the reading leaves out that restates none of its own ('its front is on
    the side (−1, −2, 1) points to'): solving without it could answer another question."""
    used = {id(f) for f in reading.sources}
    own = [v for value in reading.values.values() for v in _vectors(value)]
    rayless = not any(f.what == "ray" or f.role in _WHERE for f in reading.sources)
    for f in found:
        if id(f) in used or f.what != "vector" or not isinstance(f.value, Vec3):
            continue
        dropped = rayless and f.role in _WHERE  # where the light starts, left out
        if f.role and not dropped:
            continue
        if not dropped and (f.value.is_zero() or any(_along(f.value, v) for v in own)):
            continue
        start = max(text.rfind(stop, 0, f.piece.start) for stop in (". ", "? ", "! ", ": "))
        words = _phrase(text, start + 2 if start >= 0 else 0, found)
        raise QuestionError(say("unused", vector=f.source, words=words))


def _along(a: Vec3, b: Vec3) -> bool:
    """a is a positive multiple of b (a normal of the other sign is another question)."""
    k = None if b.is_zero() else factor(a, b)
    return k is not None and bool(k > 0)


def _vectors(value: object) -> list[Vec3]:
    """The vectors an input holds: itself, or its fields that are vectors (a ray's start and
    direction, a plane's normal, a sphere's centre …)."""
    if isinstance(value, Vec3):
        return [value]
    fields = vars(value) if hasattr(value, "__dict__") else {}
    if not fields and hasattr(value, "__slots__"):
        fields = {k: getattr(value, k, None) for k in value.__slots__}
    return [v for v in fields.values() if isinstance(v, Vec3)]


def _bound(reading: Reading, found: list[Found], text: str) -> str | None:
    used = {id(f) for f in reading.sources}
    name = _object(reading)
    whole = next((f.source for f in reading.sources if f.what == name), "")
    for k, f in enumerate(found):
        if id(f) in used or f.piece is None or f.what == "ray" or f.what == "vector":
            continue
        if _T.search(f.source) and not any(c in f.source for c in _INEQUALITY):
            continue  # 'Where? (Take x = 1 + t.)': about the ray (its bounds are _t_bound's)
        maths = "=" in f.source or any(c in f.source for c in _INEQUALITY)
        lead = set(f.piece.lead[-3:])
        if maths and (any(c in f.source for c in _INEQUALITY) or lead & _BOUND_LEAD):
            start = _lead_start(text, f)
            end = f.piece.end
            for g in found[k + 1 :]:  # 'between y = 0 and y = 2': the bound's other side
                if g.piece is None or id(g) in used or g.piece.lead not in ((), ("and",)):
                    break
                end = g.piece.end
            return say("bounded", words=text[start:end], object=name, text=_shown(whole))
    part = _PART.search(text)
    if part is not None and reading.key != "box":
        words = _phrase(text, part.start(), found)
        return say("bounded", words=words, object=name, text=_shown(whole))
    return None


def part_word(text: str) -> int | None:
    """Where a word that names a part of a shape ('hemisphere', 'half of') starts, or None."""
    part = _PART.search(text)
    return None if part is None else part.start()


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


def _shown(source: str) -> str:
    """' (x² + y² + z² = 4)' after the object's name, or nothing when it came from words."""
    return f" ({source})" if source else ""
