"""Objects a question gives by what they are made from, read from the phrase and the vectors
the project's parser reads in it: 'the plane through A, B and C' (its normal (B − A) × (C − A);
three points on one line are refused), and 'a ray starts at the centre of the sphere …' (the
sphere's own centre is where the ray starts)."""

from __future__ import annotations

import re

from ...core.shapes.triangle import corner_normal
from ...core.vector import Vec3
from ...errors import RaysolveError
from ..objects import parse_plane, parse_vector
from .found import Found
from .messages import QuestionError, say
from .scan import Piece

_VECTOR = r"(\([^()]*\))"
_THROUGH = re.compile(
    r"\bplane (?:through|containing|passing through|that passes through)(?: the points)? "
    + _VECTOR
    + r" ?,? ?"
    + _VECTOR
    + r" ?,? (?:and )?"
    + _VECTOR
)
_FROM_CENTRE = re.compile(
    r"\b(?:starts?|starting|leaves|leaving|from|emitted from)(?: at)? the (?:centre|center) of"
    r" the (?:sphere|ball|globe)\b"
)
#: 'Find R', 'What is n at …': the notes' letters for what is asked
_ASKS_R = re.compile(r"\b(?i:find|calculate|compute|determine|work out|give|what is) (?:the )?R\b")
_ASKS_N = re.compile(r"\b(?i:find|calculate|compute|determine|work out|give|what is) (?:the )?n\b")


def three_point_planes(text: str, found: list[Found]) -> list[Found]:
    """``found`` with each plane named by three of its points read as that plane, the pieces
    of the three points taken out."""
    for m in _THROUGH.finditer(text):
        try:
            a, b, c = (parse_vector(m[k]) for k in (1, 2, 3))
        except RaysolveError:
            continue
        normal = corner_normal(a, b, c)
        if normal.is_zero():
            raise QuestionError(say("collinear", a=m[1], b=m[2], c=m[3]))
        start, end = m.start(1), m.end(3)
        n = "(" + ", ".join(str(x) for x in normal) + ")"
        plane_text = f"point {m[1]} normal {n}"
        piece = Piece(m[0][m.start(1) - m.start() :], start, end, lead=("plane", "through"))
        kept = [f for f in found if f.piece is None or not start <= f.piece.start < end]
        kept.append(Found("plane", plane_text, parse_plane(plane_text), piece=piece, named="plane"))
        found = sorted(kept, key=lambda f: f.piece.start if f.piece is not None else len(text))
    return found


def centre_starts(text: str, found: list[Found]) -> list[Found]:
    """``found`` with the start of a ray that starts at the centre of the sphere given after
    it: that sphere's centre, as a vector whose role is the ray's start."""
    for m in _FROM_CENTRE.finditer(text):
        spheres = [f for f in found if f.what == "sphere" and f.piece is not None]
        after = [f for f in spheres if f.piece.start >= m.end()]  # type: ignore[union-attr]
        if len(spheres) != 1 or not after:
            continue
        centre: Vec3 = after[0].value.centre  # type: ignore[attr-defined]
        shown = "(" + ", ".join(str(x) for x in centre) + ")"
        piece = Piece(shown, m.start(), m.end())
        found = [*found, Found("vector", shown, centre, "origin", piece)]
    return found


#: 'at the point where x = 0, y = 3, z = 4': the point's three coordinates as equations
_COORDINATE = re.compile(r"\s*(?:and\s+)?([xyz])\s*=\s*([^,=]+?)\s*(?:,|\band\b|$)")
_POINT_WHERE = (("point", "where"), ("point", "at", "which"), ("point", "with"))


def coordinate_points(found: list[Found]) -> list[Found]:
    """``found`` with 'the point where x = 0, y = 3, z = 4' read as the point (0, 3, 4): each
    axis once, each value a number; left as it was otherwise."""
    out: list[Found] = []
    k = 0
    while k < len(found):
        f, nxt = found[k], found[k + 1] if k + 1 < len(found) else None
        point = _coordinates(f.piece) if f.piece is not None else None
        if (
            point is None
            and f.piece is not None
            and nxt is not None
            and nxt.piece is not None
            and nxt.piece.lead == ("and",)
        ):
            point = _coordinates(f.piece.joined(nxt.piece))  # 'where x = 0, y = 3 and z = 4'
            k += point is not None
        out.append(f if point is None else point)
        k += 1
    return out


def _coordinates(piece: Piece) -> Found | None:
    if not any(piece.lead[-len(w) :] == w for w in _POINT_WHERE):
        return None
    text, at, values = piece.text, 0, {}
    while at < len(text):
        m = _COORDINATE.match(text, at)
        if m is None or m[1] in values or m.end() == at:
            return None
        values[m[1]] = m[2]
        at = m.end()
    if sorted(values) != ["x", "y", "z"]:
        return None
    shown = "(" + ", ".join(values[a] for a in "xyz") + ")"
    try:
        value = parse_vector(shown)
    except RaysolveError:
        return None
    return Found("vector", shown, value, "point", piece)


def asked_by_letter(text: str) -> set[str]:
    """The words a question asks in the notes' letters: 'Find R' the reflected ray, 'What is n
    at …' the normal."""
    return ({"reflected"} if _ASKS_R.search(text) else set()) | (
        {"normal"} if _ASKS_N.search(text) else set()
    )
