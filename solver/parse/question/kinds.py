"""The problems a question can be, as one table (:data:`KINDS`), and the choice among them.

A kind names the roles it needs (a ray and a sphere; a direction and a mirror plane …), the
solver field each goes to, and the words that ask for it ('reflected', 'normal'). A new kind of
problem is one entry in the table; a new shape one more entry in :data:`found.SHAPES`.
"""

from __future__ import annotations

from collections.abc import Iterable, Set
from dataclasses import dataclass, field, replace

import sympy as sp

from ...core.entities import Ray
from ...core.vector import Vec3
from ...registry import SHAPES as REGISTERED
from ..objects import parse_plane, parse_ray, parse_sphere
from ..ranges import paired_faces
from ..rays import is_symmetric
from .agree import RESTATES, oriented, restated_plane, restated_ray, restated_sphere, shown
from .axes import about_axis
from .found import SHAPES, Found

REFLECT = frozenset(
    {"reflect", "reflects", "reflected", "reflection", "reflective", "reflecting", "mirror"}
    | {"bounce", "bounces", "bounced"}
)
NORMAL = frozenset({"normal"})
#: the words that ask a kind's second question: the side a plane is hit from, the point met first
SIDE = frozenset({"front", "behind", "back", "side", "sides", "face"})
FIRST = frozenset({"first", "nearest", "nearer", "closest", "closer", "earlier", "earliest"})
#: words with which 'behind' is about the ray's start, not a side of the plane
START = frozenset({"start", "starts", "started", "origin"})


@dataclass(frozen=True)
class Kind:
    """A problem: the sentence that says how it was read (``key``), the solver's kind, the
    roles it needs (``"plane:mirror"``: the role plane, handed to the solver as ``mirror``),
    and the words that ask for it (any one will do; none needed when empty). ``also``: the
    words that ask its second question (the side, the point met first); a question with none
    of them asks only where, and the line that says how it was read says so. ``normal``:
    whether its working gives a normal (a question that asks for one of a problem whose
    working has none is refused, not answered without it). ``second``: the part of the answer
    its second question asks for ('side', 'first'), marked when the question asks it."""

    key: str
    solve: str
    roles: tuple[str, ...]
    asks: frozenset[str] = frozenset()
    exact_only: bool = False
    also: frozenset[str] | None = None
    normal: bool = True
    second: str = ""

    def only_where(self, words: Set[str]) -> bool:
        """Whether a question of these words asks only where ('behind the start' is about t)."""
        asking = words - {"behind"} if words & START else words
        return self.also is not None and not asking & self.also

    @property
    def needs(self) -> tuple[tuple[str, str], ...]:
        """(role, solver field) for each role."""
        return tuple((r.split(":")[0], r.split(":")[-1]) for r in self.roles)


_TABLE: tuple[Kind, ...] = (
    Kind("normal", "normal", ("sphere", "point"), NORMAL, exact_only=True),
    Kind("reflect", "reflect", ("direction", "plane:mirror"), REFLECT),
    Kind("reflect-normal", "reflect", ("direction", "normal"), REFLECT),
    Kind("reflect-ray", "reflect", ("ray", "plane:mirror"), REFLECT),
    Kind("box", "box", ("ray", "box"), normal=False),
    Kind("sphere", "sphere", ("ray", "sphere"), also=FIRST, normal=False, second="first"),
    Kind("plane", "plane", ("ray", "plane"), also=SIDE, second="side"),
    Kind("cylinder", "cylinder", ("ray", "cylinder"), also=FIRST, normal=False, second="first"),
    Kind("triangle", "triangle", ("ray", "triangle"), normal=False),
)
OBJECTS = tuple(s.name for s in SHAPES)


def _reflections() -> tuple[Kind, ...]:
    """A ray reflected off each shape of the registry that a question can name (its key
    'reflect-<shape>', its words in templates/), but one the table reflects a ray off already
    (the mirror plane's 'reflect-ray'): ``raysolve reflect --ray … --<shape> …``."""
    taken = {r.split(":")[0] for k in _TABLE if k.solve == "reflect" for r in k.roles}
    names = [name for name in REGISTERED if name in OBJECTS and name not in taken]
    return tuple(Kind(f"reflect-{name}", "reflect", ("ray", name), REFLECT) for name in names)


KINDS: tuple[Kind, ...] = _reflections() + _TABLE
BY_KEY = {k.key: k for k in KINDS}


@dataclass(frozen=True)
class Given:
    """One input as the solver gets it: the text for its parser, the value, where it came from."""

    text: str
    value: object
    sources: tuple[Found, ...]
    #: what reading it took that the question could have meant otherwise (see :func:`notes_of`)
    notes: tuple[tuple[str, dict[str, object]], ...] = ()


@dataclass(frozen=True)
class Reading:
    """How a question was read: the sentence key, the solver's kind, and each input by field
    (``inputs`` are the texts handed to the parser, ``values`` what it read)."""

    key: str
    kind: str
    inputs: dict[str, str]
    values: dict[str, object] = field(compare=False)
    exact_only: bool = False
    text: str = ""  # the question as read (cleaned)
    #: what the reading took where the text allows two readings: (key of [question-notes],
    #: its values), said after the "Read as" line's sentence
    notes: tuple[tuple[str, dict[str, object]], ...] = field(default=(), compare=False)
    #: the question asks only where (not the side, nor the point met first): its sentence
    #: (``key``-where) says the working gives the rest too
    only_where: bool = False
    #: the parts of the answer the question asks beyond where (the side, the point met first):
    #: what an answer checked against this reading must give (``check_solution``'s ``require``)
    asks: tuple[str, ...] = ()
    #: the pieces of the question the reading is made of
    sources: tuple[Found, ...] = field(default=(), compare=False)


def _distinct(items: Iterable[Given]) -> list[Given]:
    out: list[Given] = []
    for item in items:
        if all(item.value != other.value for other in out):
            out.append(item)
    return out


def _of(found: list[Found], what: str, role: str = "") -> list[Given]:
    return _distinct(
        Given(f.text, f.value, (f,)) for f in found if f.what == what and f.role == role
    )


def _rays(found: list[Found]) -> list[Given]:
    rays = _of(found, "ray")
    if len(rays) == 1:  # a start or direction said again must be the ray's own
        again = [f for f in found if f.what == "vector" and f.role in ("origin", "direction")]
        notes = restated_ray(rays[0].value, shown(rays[0].sources[0]), again)  # type: ignore[arg-type]
        return [replace(rays[0], notes=notes)]
    if rays:
        return rays
    starts, directions = _of(found, "vector", "origin"), _of(found, "vector", "direction")
    throughs = _of(found, "vector", "through")
    if not directions:
        return _two_points(starts, throughs)
    if not starts and len(throughs) == 1:  # 'a ray through (1, 2, 3) in the direction …'
        starts = throughs
    if len(starts) != 1 or len(directions) != 1:
        return []
    text = f"{_bracketed(starts[0])} + t{_bracketed(directions[0])}"
    return [Given(text, parse_ray(text), starts[0].sources + directions[0].sources)]


def _bracketed(given: Given) -> str:
    """A vector's text as a bracket: '(2, 1, 0)' as written; '2i + j' as (2, 1, 0)."""
    if given.text.startswith(("(", "[")):
        return given.text
    return "(" + ", ".join(sp.sstr(c) for c in given.value) + ")"  # type: ignore[attr-defined]


def _two_points(starts: list[Given], throughs: list[Given]) -> list[Given]:
    """'from the origin through (1, 2, 2)', 'passes through A(1, 0, 0) and B(3, 1, 2)': the ray
    starts at the first point and its direction is the second minus the first."""
    points = sorted(starts + throughs, key=lambda g: g.sources[0].piece.start)  # type: ignore[union-attr]
    if len(starts) > 1 or len(points) != 2:
        return []
    first, second = starts or points[:1], [g for g in points if g not in starts][-1:]
    a, b = first[0], second[0] if starts else points[1]
    direction = b.value - a.value  # type: ignore[operator]
    if direction == Vec3(0, 0, 0):
        return []
    text = f"{a.text} + t(" + ", ".join(sp.sstr(c) for c in direction) + ")"
    return [Given(text, Ray(a.value, direction), a.sources + b.sources)]  # type: ignore[arg-type]


def _spheres(found: list[Found]) -> list[Given]:
    """Spheres as written, or 'the sphere of radius 2 centred at (1, 2, 0)'; a radius or a
    centre in words beside an equation must be the equation's."""
    written = _of(found, "sphere")
    radii, centres = _of(found, "number", "radius"), _of(found, "vector", "centre")
    radius = radii[0].sources[0] if len(radii) == 1 else None
    centre = centres[0].sources[0] if len(centres) == 1 else None
    for sphere in written:
        restated_sphere(sphere.value, sphere.sources[0].source, radius, centre)  # type: ignore[arg-type]
    if not written and radius is not None and centre is not None:
        text = f"centre {centre.text} radius {radius.text}"
        return [Given(text, parse_sphere(text), (centre, radius))]
    if not written and not radii and centre is not None:
        return _through_sphere(found, centre)
    return written


#: words between a sphere's centre and a point it passes through that make the point another's
_OTHER_OWNER = frozenset({"ray", "line", "light", "plane", "beam", "starts", "start", "from"})


def _through_sphere(found: list[Found], centre: Found) -> list[Given]:
    """'the sphere centred at the origin passing through (10, 0, 0)': its radius is the distance
    from the centre to that point (said in the reading line); [] without one such point."""
    assert centre.piece is not None
    points = [
        f
        for f in found
        if f.what == "vector"
        and f.role == "through"
        and f.piece is not None
        and f.piece.start > centre.piece.start
        and not _OTHER_OWNER & set(f.piece.lead)
    ]
    if len(points) != 1:
        return []
    point = points[0]
    radius = (point.value - centre.value).norm()  # type: ignore[operator]
    if radius == 0:
        return []
    text = f"centre {centre.text} radius {sp.sstr(radius)}"
    note = ("sphere-through", {"point": point.value, "centre": centre.value, "radius": radius})
    return [Given(text, parse_sphere(text), (centre, point), (note,))]


_ON_PLANE = ("point", "origin", "through", "")


def _restated(planes: list[Given]) -> list[Given]:
    """Two planes, the second restating the first ('z + 4 = 0 (i.e. z = −4)'), as one."""
    if len(planes) != 2:
        return planes
    first, again = planes
    piece = again.sources[0].piece
    if piece is None or not any(piece.lead[-len(w) :] == w for w in RESTATES):
        return planes
    note = restated_plane(first.value, first.text, again.value, again.text)  # type: ignore[arg-type]
    return [Given(first.text, first.value, first.sources + again.sources, (note,))]


def _planes(found: list[Found]) -> list[Given]:
    """Planes as written, or 'the plane through (0, 0, 0) with normal (0, 0, 1)'."""
    written = _restated(_of(found, "plane"))
    named = [  # 'the plane with normal (0, 0, 1) through (0, 0, 2)': the phrase names both
        f.named or (found[k - 1].named if k and found[k - 1].what == "vector" else "")
        for k, f in enumerate(found)
    ]
    points = _distinct(
        Given(f.text, f.value, (f,))
        for f, owner in zip(found, named, strict=True)
        if f.what == "vector" and owner == "plane" and f.role in _ON_PLANE
    )
    normals = _of(found, "vector", "normal")
    if len(written) == 1 and len(normals) == 1:  # 'the plane z = 0 with normal (0, 0, −1)'
        plane = written[0]
        text, value, notes = oriented(plane.value, plane.text, normals[0].sources[0])  # type: ignore[arg-type]
        return [Given(text, value, plane.sources + normals[0].sources, notes)]
    if written or len(points) != 1 or len(normals) != 1:
        return written
    text = f"point {points[0].text} normal {normals[0].text}"
    return [Given(text, parse_plane(text), points[0].sources + normals[0].sources)]


def _direction(ray: Given) -> Given:
    """A ray's direction as an input of its own (the text in sympy's spelling, which the
    parser reads: sqrt(6)/6)."""
    v = ray.value.direction  # type: ignore[attr-defined]
    return Given("(" + ", ".join(sp.sstr(c) for c in v) + ")", v, ray.sources)


def candidates(found: list[Found]) -> dict[str, list[Given]]:
    """Every role a kind may need, and what in the question could fill it."""
    out = {name: _of(found, name) for name in OBJECTS}
    out["sphere"] = _spheres(found)
    out["plane"] = _planes(found)
    out["ray"] = _rays(found)
    out["ray-direction"] = [_direction(g) for g in out["ray"]]
    for role in ("direction", "point", "normal"):
        out[role] = _of(found, "vector", role)
    out["direction"] = _distinct([*out["direction"], *map(_travels, _of(found, "vector", "light"))])
    return out


def _travels(light: Given) -> Given:
    """The direction the light travels, v = −L, from the notes' L (towards the light)."""
    v = -light.value  # type: ignore[operator]
    return Given("(" + ", ".join(sp.sstr(c) for c in v) + ")", v, light.sources)


def notes_of(given: Given) -> tuple[tuple[str, dict[str, object]], ...]:
    """What a reading of ``given`` took that the words could have meant otherwise."""
    return given.notes + _notes_of(given)


def _notes_of(given: Given) -> tuple[tuple[str, dict[str, object]], ...]:
    light = next((f for f in given.sources if f.role == "light"), None)
    if light is not None:
        return (("light", {"light": light.value, "direction": given.value}),)
    symmetric = next((f for f in given.sources if f.what == "ray" and is_symmetric(f.text)), None)
    if symmetric is not None:  # a line: which way along it the ray goes is a reading
        ray = given.value
        return (("symmetric", {"start": ray.origin, "direction": ray.direction}),)  # type: ignore[attr-defined]
    paired = next((f for f in given.sources if f.what == "box" and paired_faces(f.text)), None)
    if paired is not None:  # 'x = 0, 2; y = 0, 2; z = 0, 2': each axis's two faces
        return (("paired-faces", {"typed": paired.text, "faces": paired_faces(paired.text)}),)
    about = next((f for f in given.sources if about_axis(f)), None)
    if about is not None:  # 'whose axis is the y-axis': no ends given, so infinite
        return (("axis-cylinder", {"axis": about_axis(about)}),)
    vectors = [f for f in given.sources if f.what == "vector"]
    if len(vectors) == 2 and all(f.role in ("origin", "through") for f in vectors):
        a, b = vectors
        return (
            ("two-points", {"start": a.value, "through": b.value, "direction": b.value - a.value}),
        )  # type: ignore[operator]
    return ()
