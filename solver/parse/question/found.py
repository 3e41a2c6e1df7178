"""What each piece of maths in a question is (a ray, a plane, a vector …) and what the words
around it make of it (a direction, a light source, a centre, a radius).

Each piece is handed whole to the project's parser (:func:`parse_ray`, :func:`parse_plane` …);
the first that reads it decides what it is. The shapes a ray can meet are one table,
:data:`SHAPES`: a new shape is one entry there.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from functools import lru_cache

import sympy as sp
from sympy import sstr

from ...core.exact import simplest
from ...errors import RaysolveError
from ..forms import is_product
from ..letters import writes_basis
from ..objects import parse_box, parse_number, parse_plane, parse_ray, parse_sphere, parse_vector
from ..rays import is_symmetric
from ..solids import parse_cylinder, parse_triangle
from .scan import Piece, words


@dataclass(frozen=True)
class Shape:
    """A shape a ray can meet: its name (the role and the solver's field), its parser, and the
    words a question names it by."""

    name: str
    parse: Callable[[str], object]
    nouns: frozenset[str]
    equations: int = 1  # how many equations its text has (a box: its six faces)


SHAPES: tuple[Shape, ...] = (
    Shape("box", parse_box, frozenset({"box", "cube", "cuboid", "planes", "faces"}), equations=6),
    Shape("plane", parse_plane, frozenset({"plane", "mirror"})),
    Shape("sphere", parse_sphere, frozenset({"sphere", "ball", "globe"})),
    Shape("cylinder", parse_cylinder, frozenset({"cylinder", "tube", "pipe", "rod", "drum"})),
    Shape("triangle", parse_triangle, frozenset({"triangle"}), equations=3),
)
RAY_NOUNS = frozenset({"ray", "beam", "line", "light"})
#: shapes a question may name that raysolve cannot solve a ray against (yet)
UNSOLVED = frozenset({"cone", "torus", "disc", "disk", "ellipsoid"})

#: words before a vector that say what it is; 'at' and 'point' are weak (see :func:`role_of`)
VECTOR_CUES = {
    **dict.fromkeys(("direction", "directions", "along", "travelling", "traveling"), "direction"),
    **dict.fromkeys(("travels", "moving", "moves", "heading", "parallel"), "direction"),
    **dict.fromkeys(("incoming", "incident"), "direction"),
    **dict.fromkeys(("source", "start", "starts", "starting", "origin", "from"), "origin"),
    **dict.fromkeys(("leaves", "emitted", "fired"), "origin"),
    # where a giver of light or an eye stands ('a laser at (0, 5, 0)') is where the ray starts
    **dict.fromkeys(
        ("lamp", "laser", "torch", "bulb", "lantern", "emitter", "camera", "eye"), "origin"
    ),
    **dict.fromkeys(("through", "passes", "passing", "towards", "toward", "via"), "through"),
    **dict.fromkeys(("centre", "center", "centred", "centered"), "centre"),
    **dict.fromkeys(("corner", "corners", "vertices", "opposite"), "corner"),
    **dict.fromkeys(("normal", "perpendicular"), "normal"),
    **dict.fromkeys(("point", "at", "surface"), "point"),
}
#: 'the reflection of (the vector) …': the light's direction, reflected
_REFLECTION_OF = re.compile(r"\breflection of(?: the)?(?: vector| direction)?\Z")
LABEL_ROLES = {"v": "direction", "d": "direction", "n": "normal", "c": "centre", "p0": "origin"}
#: the notes' L: a direction TOWARDS the light ('the light source lies in the direction …',
#: 'the direction to the light', 'L = …'), not the direction the light travels; where a giver of
#: light (a source, the sun, a lamp) is, or light comes from one, in a direction: 'the sun is in
#: the direction …', 'light comes from a source in the direction …'
_GIVERS = r"(?:source|lamp|sun|star|bulb|torch|lantern)s?"
_TOWARDS_LIGHT = re.compile(
    r"\b(?:(?:towards?|to|of) (?:the )?(?:light|lamp|source|sun)|(?:source|lamp|light|sun) "
    r"(?:\w+ )?(?:lies|lie|lying|is|located|situated|placed|sits)(?: \w+){0,4} (?:in )?(?:the )?"
    r"(?:direction|along)|" + _GIVERS + r" (?:(?:is|lies|lying|that is|which is)(?: \w+){0,4} )?"
    r"(?:in|along) "
    r"(?:the )?direction)\b(?: source)?(?: (?:is|lies|direction))*(?: (?:in )?(?:the )?direction)?"
    r"(?: of)?(?: the)?(?: vector)?\Z"
)
#: words that make a vector after 'light … direction' the direction the light travels (a few
#: words may stand between where the light is and 'in the direction': 'the light source is at
#: infinity in the direction …' is L; 'the lamp is pointing in the direction …' is v)
_TRAVELS = frozenset({"travelling", "traveling", "travels", "moving", "moves", "heading", "coming"})
_TRAVELS |= frozenset({"pointing", "points", "pointed", "aimed", "aiming", "shining", "shines"})
_TRAVELS |= frozenset({"directed", "facing", "faces", "going", "goes", "sent", "emitted"})
_REACH = 6  # how many words back a cue may stand
_T = re.compile(r"(?<![A-Za-z])t(?![A-Za-z])")


@dataclass(frozen=True)
class Found:
    """A piece read: ``what`` it is ('ray', a shape's name, 'vector', 'number' or 'unread'),
    its ``role`` (for a vector or number), the text handed to the parser and the value read."""

    what: str
    text: str
    value: object = None
    role: str = ""
    piece: Piece | None = None
    error: RaysolveError | None = None
    named: str = ""  # the object the words before it name ('sphere' …), if any

    @property
    def source(self) -> str:
        """The maths as it stands in the question (after cleaning)."""
        return self.piece.text if self.piece is not None else self.text


#: the plural nouns of a box's faces: 'the planes x = 0 and x = 5' are planes, unless together
#: they are the six faces of a box
PLANES = frozenset({"planes", "faces"})


def _object_of(word: str) -> str:
    if word in RAY_NOUNS:
        return "ray"
    for s in SHAPES:
        if word in s.nouns:
            return s.name
    return word if word in UNSOLVED else ""


def among_planes(piece: Piece, word: str = "") -> bool:
    """Whether 'the planes' or 'the faces' name the piece (``word``: the list's naming word, when
    the piece continues one), but not as a bound ('between the planes y = 0 and y = 2')."""
    word = naming_word(piece.lead) or word
    return word in PLANES and "between" not in piece.lead[-3:]


def naming_word(lead: Iterable[str]) -> str:
    """The last word before a piece that names an object ('sphere', 'planes', 'ray'), or ''."""
    return next((w for w in reversed(tuple(lead)) if _object_of(w)), "")


def named_object(lead: Iterable[str]) -> str:
    """The object the last naming word before a piece names: 'ray', a shape's name, or ''."""
    return _object_of(naming_word(lead))


def role_of(piece: Piece) -> str:
    """A vector's role from the words just before it: 'a light source at (5, 1, 1)' is where
    the ray starts, 'the direction v = …' is its direction, 'centred at' a centre, 'at' a point.
    The label (v, n, C, P₀) decides when the words say no more than 'at' or 'point'."""
    lead = piece.lead[-_REACH:]
    near = piece.lead[-10:]
    towards = _TOWARDS_LIGHT.search(" ".join(near))
    said = towards is not None and towards.group(0).startswith(("toward", "to ", "of "))
    if piece.label == "L" or said or (towards and not _TRAVELS & set(near)):
        return "light"
    by_label = LABEL_ROLES.get(piece.label.lower().replace("₀", "0"), "")
    if by_label == "normal":  # 'the reflected direction R for n = (0, 1, 0)': n is a normal
        return by_label
    if _REFLECTION_OF.search(" ".join(lead[-4:])):  # 'the reflection of the vector (1, −1, 0)'
        return "direction"
    for k in range(len(lead) - 1, -1, -1):
        role = VECTOR_CUES.get(lead[k])
        if role == "point":  # 'source at', 'centred at', 'starts at the point'
            for j in range(max(0, k - 3), k):
                word = lead[j]
                if word == "origin" and lead[j - 1 : j] == ("the",):  # 'centred at the origin'
                    continue
                if VECTOR_CUES.get(word) in ("origin", "centre", "through"):
                    return VECTOR_CUES[word]
            return by_label or role
        if role == "direction" and "normal" in lead[max(0, k - 4) : k]:
            return "normal"  # 'whose normal points in the direction (0, 0, −1)': the plane's
        if role is not None:
            return role
    return by_label


def _attempt(what: str, parse: Callable[[str], object], piece: Piece, text: str) -> Found:
    try:
        value = parse(text)
    except RaysolveError as err:
        return Found("unread", text, piece=piece, error=err, role=what)
    return Found(what, text, value, piece=piece)


@lru_cache(maxsize=256)
def classify(piece: Piece, listed: str = "") -> Found:
    """Read one piece with the first parser that takes it; the named shape is tried first.
    ``listed``: the naming word of the list the piece continues ('the planes x = 0 and x = 5':
    'planes' names x = 5 too), used when no word of its own names it."""
    text = piece.text
    word = naming_word(piece.lead) or listed
    named = _object_of(word)
    if text.count("=") == 1 and among_planes(piece, word):  # one of 'the planes …', not a box
        named = "plane"
    if named in UNSOLVED and "=" in text:
        return Found("unsolved", text, role=named, piece=piece, named=named)
    tries: list[tuple[str, Callable[[str], object]]] = []
    if is_product(text):  # [0, 1] × [0, 1] × [0, 1]
        tries.append(("box", parse_box))
    if _T.search(text) or is_symmetric(text):
        tries.append(("ray", parse_ray))
    elif (text[0] in "([" or writes_basis(text)) and "=" not in text:
        tries.append(("vector", parse_vector))
    if "=" in text or any(c in text for c in "≤≥<>"):
        several = text.count("=") > 1 or any(c in text for c in "≤≥<>")
        shapes = sorted(SHAPES, key=lambda s: (s.name != named, (s.equations > 1) != several))
        if named in {s.name for s in SHAPES}:  # the words name it: read it as that, or say why not
            shapes = [s for s in shapes if s.name == named]
        tries += [(s.name, s.parse) for s in shapes]
    elif named == "triangle" and text.count("(") == 3:  # 'the triangle (0,0,0), (1,0,0), …'
        tries.append(("triangle", parse_triangle))
    elif not tries:  # no '=': 'the plane x + 2y' lacks it, '5' after 'radius' is a number
        tries += [(s.name, s.parse) for s in SHAPES if s.name == named]
        tries.append(("number", parse_number))
    found: list[Found] = []
    for what, parse in tries:
        found.append(_attempt(what, parse, piece, text))
        if found[-1].what != "unread":
            break
    good = found[-1]
    if good.what == "unread":  # the named shape's complaint is the one worth showing
        good = next((f for f in found if f.role == named), found[0])
    role = role_of(piece) if good.what == "vector" else ""
    if good.what == "number" and ("radius" in piece.lead[-3:] or piece.label.lower() == "r"):
        role = "radius"
        if {"squared", "square"} & set(piece.lead[-4:]):  # 'radius squared 5': r = √5
            root = simplest(sp.sqrt(good.value))
            return Found("number", sstr(root), root, "radius", piece, good.error, named)
    if good.what == "number" and "diameter" in piece.lead[-3:]:  # 'of diameter 4': r = 4/2
        half = good.value / 2  # type: ignore[operator]
        return Found("number", sstr(half), half, "radius", piece, good.error, named)
    return Found(good.what, good.text, good.value, role or good.role, piece, good.error, named)


def corners(first: Piece, second: Piece) -> Found:
    """Two corners of a box, '(0, 0, 0) and (5, 4, 3)', read as one box."""
    joined = Piece(f"{first.text} to {second.text}", first.start, second.end, "", first.lead)
    found = _attempt("box", parse_box, joined, joined.text)
    return Found(found.what, found.text, found.value, "", joined, found.error, "box")


def gap_words(text: str, first: Piece, second: Piece) -> tuple[str, ...]:
    """The words between two pieces: () when only commas or spaces part them."""
    return words(text[first.end : second.start])


#: the words before a cylinder's second vector that make it the axis (not the far end)
_AXIS_WORDS = frozenset({"axis", "along", "direction", "parallel"})


def worded(found: list[Found]) -> list[Found]:
    """Shapes given in words and separate pieces, read as one: 'the triangle with corners
    A = (0,0,0), B = (1,0,0) and C = (0,1,0)'; 'the cylinder from (0,0,0) to (0,2,0) with
    radius 1', or 'through (0,0,0) with axis (0,1,0) and radius 2'."""
    out: list[Found] = []
    k = 0
    while k < len(found):
        f = _second_point(found[k], out[-1] if out else None)
        if f.what == "vector" and f.named == "triangle" and _vectors(found, k, 3):
            text = ", ".join(g.text for g in found[k : k + 3])
            out.append(_attempt("triangle", parse_triangle, f.piece, text))
            k += 3
            continue
        if f.what == "vector" and f.named == "cylinder" and _vectors(found, k, 2):
            second = found[k + 1]
            radius = next((g for g in found[k + 2 :] if g.role == "radius"), None)
            if radius is not None:
                axis = second.piece is not None and bool(_AXIS_WORDS & set(second.piece.lead))
                first, then = ("through", "axis") if axis else ("from", "to")
                text = f"{first} {f.text} {then} {second.text} radius {radius.text}"
                out.append(_attempt("cylinder", parse_cylinder, f.piece, text))
                k += 2
                continue
        out.append(f)
        k += 1
    return out


def _second_point(f: Found, before: Found | None) -> Found:
    """'through A(1, 0, 0) and B(3, 1, 2)', 'from (1, 0, 0) to (3, 1, 2)': the second point,
    which no word of its own names, is a point the ray goes through."""
    lead = f.piece.lead if f.piece is not None else ()
    after_point = before is not None and before.what == "vector"
    if f.what != "vector" or f.role or not after_point or before.role not in ("origin", "through"):
        return f
    if lead[:1] in (("and",), ("to",)) and len(lead) <= 2 and all(len(w) == 1 for w in lead[1:]):
        return replace(f, role="through")
    return f


def _vectors(found: list[Found], k: int, n: int) -> bool:
    """Whether found[k : k + n] are n vectors."""
    run = found[k : k + n]
    return len(run) == n and all(g.what == "vector" for g in run)


_OWNER = r"(?:ray|beam|line|light|sphere|cylinder|plane|mirror)"
_THE = r"(?:which |that )?is (?:its|the|the " + _OWNER + r" s) "
#: role words AFTER a vector or number, which name it: '(0, 1, −1) is its direction',
#: '(0, 0, 5) is where the ray starts', '(1, 1, 1) is the start', '5 is its radius'
_AFTER = (
    (re.compile(_THE + r"(?:direction|direction vector)\b"), "direction"),
    (
        re.compile(
            r"(?:which |that )?is where (?:the (?:ray|beam|line|light) |it )?"
            r"(?:starts|begins|leaves|sets out|is fired)\b|"
            + _THE
            + r"(?:start|starting point|start point|initial point|beginning)\b"
            r"|(?:which |that )?is (?:its|the (?:ray|beam|line) s) origin\b"
        ),
        "origin",
    ),
    (re.compile(_THE + r"(?:centre|center)\b"), "centre"),
    (re.compile(_THE + r"(?:unit )?normal\b"), "normal"),
    (re.compile(_THE + r"radius\b"), "radius"),
)
_WEAK = ("", "point")


class RoleClash(RaysolveError):
    """The words before a vector and the words after it give it two roles."""

    def __init__(self, found: Found, before: str, after: str) -> None:
        super().__init__(found.source)
        self.found, self.before, self.after = found, before, after


def bound_after(found: list[Found], text: str) -> list[Found]:
    """Each vector (or radius) that role words after it name — '(0, 1, −1) is its direction' —
    given that role; the words are then no longer read as the lead of the next piece (in
    '(0, 0, 5) is where the ray starts and (0, 1, −1) …', 'starts' names the first vector)."""
    out: list[Found] = []
    strip = 0
    for k, f in enumerate(found):
        piece = f.piece
        if piece is None:
            out.append(f)
            continue
        if strip and f.what in ("vector", "number"):
            f = classify(replace(piece, lead=piece.lead[strip:]))
        strip = 0
        end = found[k + 1].piece.start if k + 1 < len(found) and found[k + 1].piece else None
        trail = " ".join(words(text[piece.end : end]))
        for pattern, role in _AFTER:
            m = pattern.match(trail)
            if m is None or f.what not in ("vector", "number"):
                continue
            if (role == "radius") != (f.what == "number"):
                continue
            if f.role not in _WEAK and f.role != role:
                raise RoleClash(f, f.role, role)
            f, strip = replace(f, role=role), len(m.group(0).split())
            break
        out.append(f)
    return out
