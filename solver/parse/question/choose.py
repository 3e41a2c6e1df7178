"""From what a question holds to what it asks: the first kind in :data:`kinds.KINDS` whose
roles are all filled — or one line naming what was found and what is missing."""

from __future__ import annotations

from collections.abc import Set

from ...words import wording
from .found import Found, among_planes
from .guard import guard, part_word, unsolvable
from .kinds import KINDS, OBJECTS, Given, Kind, Reading, candidates, notes_of
from .messages import QuestionError, describe, error_text, joined, missing_words, say
from .parts import restricted_shape

_ORDER = ("ray", "plane", "box", "sphere", "direction", "point", "normal")
_USEFUL = ("ray", *OBJECTS)


def choose(found: list[Found], text_words: Set[str], text: str = "") -> Reading:
    """The reading of a question whose pieces are ``found`` and whose words are ``text_words``
    (``text``: the cleaned question they were found in)."""
    _none_glued(found, text)
    _none_unread(found)
    offers = candidates(found)
    ready = [k for k in KINDS if all(offers[role] for role, _ in k.needs)]
    asked = _fullest([k for k in ready if k.asks & text_words], offers)
    plain = [k for k in ready if not k.asks]
    rays = [k for k in asked if any(role == "ray" for role, _ in k.needs)]
    if len({_object(k) for k in rays}) > 1:  # 'reflect the ray off the box … the mirror y = 0'
        asked = [_one_object(rays, offers)]
    kind = asked[0] if asked else _one_object(plain, offers) if plain else None
    if kind is None:
        why = unsolvable(text, _solvable()) or restricted_shape(found, text, part_word(text))
        raise QuestionError(why or _why_not(found, offers, text_words))
    reading = _reading(kind, offers, kind.only_where(text_words))
    guard(reading, found, text)
    return reading


def _none_glued(found: list[Found], text: str) -> None:
    """Refuse a question whose maths was cut in two where nothing parts it ('x+2y-z-3=0' read as
    'x+2' and 'z-3=0'), one side not read: the other would stand for the whole, and another
    problem would be solved than the one asked."""
    pieces = sorted((f for f in found if f.piece is not None), key=lambda f: f.piece.start)
    for a, b in zip(pieces, pieces[1:], strict=False):
        gap = text[a.piece.end : b.piece.start]
        if "unread" in (a.what, b.what) and not any(c.isspace() or c in ",;" for c in gap):
            unread = a if a.what == "unread" else b
            what = unread.role or "maths"
            values = {"what": what, "text": unread.source, "error": error_text(unread.error)}
            raise QuestionError(say("unread", found=joined(_found_list(found)), **values))


def _fullest(kinds: list[Kind], offers: dict[str, list[Given]]) -> list[Kind]:
    """``kinds`` with those that take the whole ray first: a question that gives where the light
    starts ('a ray starts at (0, 5, 0) with direction (1, −1, 0)') asks where it meets the
    mirror too, which a kind taking its direction alone would leave out."""
    if not offers["ray"]:
        return kinds
    whole = [k for k in kinds if any(role == "ray" for role, _ in k.needs)]
    return whole + [k for k in kinds if k not in whole]


def _none_unread(found: list[Found]) -> None:
    """Refuse equations named by 'the planes' or 'the faces' that are not one box ('the planes
    z = 1, z = 2 and z = 3'): the one plane read beside them would stand for them all."""
    for f in found:
        if f.what == "unread" and f.piece is not None and among_planes(f.piece) and "=" in f.source:
            raise QuestionError(say("planes", text=f.source, error=error_text(f.error)))


def _object(kind: Kind) -> str:
    return next(role for role, _ in kind.needs if role in OBJECTS)


def _one_object(kinds: list[Kind], offers: dict[str, list[Given]]) -> Kind:
    """Of a ray's possible objects, the one the question names ('the sphere x² + …')."""
    if len(kinds) == 1:
        return kinds[0]
    named = [k for k in kinds if any(_named(g, _object(k)) for g in offers[_object(k)])]
    if len(named) == 1:
        return named[0]
    first, second = (offers[_object(k)][0].sources[0] for k in (named or kinds)[:2])
    raise QuestionError(say("objects", first=describe(first), second=describe(second)))


def _named(given: Given, name: str) -> bool:
    return any(f.named == name for f in given.sources)


def _reading(kind: Kind, offers: dict[str, list[Given]], only_where: bool) -> Reading:
    inputs, values = {}, {}
    notes: list[tuple[str, dict[str, object]]] = []
    sources: tuple[Found, ...] = ()
    for role, name in kind.needs:
        given = offers[role]
        if len(given) > 1:
            what = "ray" if role == "ray-direction" else role
            first, second = (describe(g.sources[0]) for g in given[:2])
            raise QuestionError(say("two", what=what, first=first, second=second))
        inputs[name], values[name] = given[0].text, given[0].value
        notes += notes_of(given[0])
        sources += given[0].sources
    return Reading(
        kind.key,
        kind.solve,
        inputs,
        values,
        kind.exact_only,
        notes=tuple(notes),
        only_where=only_where,
        asks=(kind.second,) if kind.second and not only_where else (),
        sources=sources,
    )


def _why_not(found: list[Found], offers: dict[str, list[Given]], text_words: Set[str]) -> str:
    """'found a ray (…) but no plane, box or sphere', or why a piece could not be read."""
    lacking = {k: [r for r, _ in k.needs if not offers[r]] for k in KINDS}
    for k in KINDS:
        if k.asks and not k.asks & text_words:
            lacking[k].append("asks")
    fewest = min(len(v) for v in lacking.values())
    best = [k for k in KINDS if len(lacking[k]) == fewest]
    best = [k for k in best if k.asks & text_words] or [k for k in best if not k.asks] or best
    roles = {"ray" if r == "ray-direction" else r for k in best for r in lacking[k]}
    missing = [r for r in _ORDER if r in roles]
    shown = _found_list(found)
    unsolved = next((f for f in found if f.what == "unsolved"), None)
    if unsolved is not None:
        return say("unsolved", what=unsolved.role, text=unsolved.source, shapes=_solvable())
    unread = next((f for f in found if f.what == "unread" and f.role in missing), None)
    if unread is None and {"point", "direction", "normal"} & set(missing):  # '(0,6, 0,8, 0)'
        unread = next((f for f in found if f.what == "unread" and f.role == "vector"), None)
    if unread is not None:
        values = {"what": unread.role, "text": unread.source, "error": error_text(unread.error)}
        if not shown:
            return say("unread-alone", **values)
        return say("unread", found=joined(shown), **values)
    if not shown:
        return say("nothing")
    if not missing:  # everything is there but the words that say what to find
        asks = list(dict.fromkeys(wording()["question-asks"][k.key] for k in best))
        return say("unasked", found=joined(shown), asks=joined(asks, "or"))
    if missing == ["ray"]:
        missing = [_ray_gap(found)]
    return say("missing", found=joined(shown), missing=missing_words(missing))


def _solvable() -> str:
    """'a plane, a box or a sphere': the shapes of the table, in the notes' order."""
    names = [n for n in _ORDER if n in OBJECTS] + [n for n in OBJECTS if n not in _ORDER]
    return joined([wording()["question-found"].get(n, f"a {n}") for n in names], "or")


def _ray_gap(found: list[Found]) -> str:
    roles = {f.role for f in found if f.what == "vector"}
    if roles & {"origin", "through"} and "direction" not in roles:
        return "ray-direction"
    if "direction" in roles and not roles & {"origin", "through"}:
        return "ray-start"
    return "ray"


def _found_list(found: list[Found]) -> list[str]:
    out: list[str] = []
    for f in found:
        useful = f.what in _USEFUL or (f.what == "vector" and f.role) or f.role == "radius"
        if useful and f.what != "unread" and describe(f) not in out:
            out.append(describe(f))
    return out
