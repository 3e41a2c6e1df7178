"""The axis-aligned box, as in §1.2 of the notes: everything about it in one place.

The line is inside the box exactly where it is between all three pairs of faces (the slab
method): for an axis along which v moves, it comes into that slab through the face it meets
first and goes out through the other; the line enters the box at the largest entry t and
leaves at the smallest exit t. Which faces a RAY can enter through depends on where it starts,
not only on the signs of v: a face met at t < 0 is behind the start.

Edges and corners, decided here once: a crossing's part is every face its point lies on (two
at an edge, three at a corner); the normal there is the sum of those faces' outward normals,
made unit (an edge is taken as rounded), in every arithmetic.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import sympy as sp

from ...errors import GeometryError
from ...record import frozen
from ..crossings import Crossings, Event, Line, Start, crossing, lying
from ..entities import Ray, vector
from ..exact import compare, rational, sign, simplest, unit_vec
from ..raylines import point_at
from ..results import BoxEvent, BoxResult, Face
from ..vector import AXES, Vec3
from ..working import Eq, Listing, Phrase, Relation, eq, sym

if TYPE_CHECKING:
    from ..outline import Outline
    from .box_floats import BoxBounded, BoxFloats


@frozen
class Box:
    """An axis-aligned box lo ≤ P ≤ hi (each axis with positive thickness)."""

    lo: Vec3
    hi: Vec3
    kind = "box"
    solid = True

    def __post_init__(self) -> None:
        lo = vector(self.lo, "the box's corner")
        hi = vector(self.hi, "the box's corner")
        ordered, swapped = [], False
        for axis, a, b in zip(AXES, lo, hi, strict=True):
            order = compare(a, b)
            if order == 0:
                raise GeometryError(
                    f"the box has zero thickness in {axis}: both {axis}-faces are {axis} = {a}"
                )
            ordered.append((a, b) if order < 0 else (b, a))
            swapped = swapped or order > 0
        if swapped:  # else the corners are lo and hi already
            lo, hi = Vec3(*(p[0] for p in ordered)), Vec3(*(p[1] for p in ordered))
        object.__setattr__(self, "lo", lo)
        object.__setattr__(self, "hi", hi)

    def contains(self, point: Vec3) -> bool:
        """True when the point is inside the box or on its surface."""
        for p, a, b in zip(point, self.lo, self.hi, strict=True):
            if compare(p, a) < 0 or compare(b, p) < 0:
                return False
        return True

    def faces(self) -> list[tuple[int, sp.Expr]]:
        """The six faces as (axis index, value): x = lo, x = hi, y = lo, …"""
        return [(i, v) for i in range(3) for v in (self.lo[i], self.hi[i])]

    def math(self) -> Listing:
        """0 ≤ x ≤ 5, 0 ≤ y ≤ 4, −2 ≤ z ≤ 0."""
        return Listing(
            tuple(
                Relation(lo, "≤", Relation(sym(a), "≤", hi))
                for a, lo, hi in zip(AXES, self.lo, self.hi, strict=True)
            )
        )

    # --- exact -------------------------------------------------------------------------

    def slabs(self, ray: Ray) -> list[Slab]:
        """Each axis's pair of faces against the line (see :class:`Slab`)."""
        out = []
        axes = zip(ray.origin, ray.direction, self.lo, self.hi, strict=True)
        for i, (p, v, lo, hi) in enumerate(axes):
            s = sign(v)
            if s == 0:
                below, above = compare(p, lo), compare(hi, p)
                out.append(Slab(i, v, None, None, None, None, below, above, None, None))
                continue
            near, far = (Face(i, lo), Face(i, hi)) if s > 0 else (Face(i, hi), Face(i, lo))
            t_near, t_far = _t_on(p, v, near.value), _t_on(p, v, far.value)
            at_near, at_far = point_at(ray, t_near), point_at(ray, t_far)
            out.append(Slab(i, v, near, far, t_near, t_far, 1, 1, at_near, at_far))
        return out

    def crossings(self, ray: Ray) -> Crossings:
        return self.interval(ray)[0]

    def interval(
        self, ray: Ray, slabs: list[Slab] | None = None
    ) -> tuple[Crossings, BoxEvent | None, BoxEvent | None]:
        """The crossings, and the line's entry and exit (over all real t) with their faces
        (``slabs``: the ray's, if the caller has them already)."""
        slabs = self.slabs(ray) if slabs is None else slabs
        flat = [s for s in slabs if s.near is None]
        if any(s.below < 0 or s.above < 0 for s in flat):  # outside a slab for every t
            return Crossings("box", Line.MISSES, (), Start.OUTSIDE, None), None, None
        moving = [s for s in slabs if s.near is not None]
        t_in, t_out = overlap(slabs)
        if compare(t_in, t_out) > 0:
            return Crossings("box", Line.MISSES, (), Start.OUTSIDE, None), None, None
        entry, exit_ = _event(moving, t_in, near=True), _event(moving, t_out, near=False)
        # a zero component with the start in a face plane: the line runs in that face
        faces_in = tuple(
            Face(s.axis, self.lo[s.axis] if s.below == 0 else self.hi[s.axis])
            for s in flat
            if s.below == 0 or s.above == 0
        )
        if faces_in:
            if compare(t_in, t_out) < 0:
                ends = tuple((e.t, e.point, _ordered(faces_in + e.faces)) for e in (entry, exit_))
            else:  # it reaches the box at one point: every face there (a corner's three)
                ends = ((t_in, entry.point, _ordered(faces_in + entry.faces + exit_.faces)),)
            found = lying("box", ends)
            return replace(found, along=(t_in, t_out)), entry, exit_
        if compare(t_in, t_out) == 0:
            faces = tuple(dict.fromkeys(entry.faces + exit_.faces))
            items = (crossing(t_in, entry.point, Event.TOUCH, faces),)
        else:
            items = (
                crossing(t_in, entry.point, Event.ENTER, entry.faces),
                crossing(t_out, exit_.point, Event.LEAVE, exit_.faces),
            )
        s_in, s_out = sign(t_in), sign(t_out)
        start = (
            Start.INSIDE
            if s_in < 0 < s_out
            else Start.ON
            if (s_in == 0 or s_out == 0)
            else Start.OUTSIDE
        )
        return Crossings("box", Line.MEETS, items, start, None), entry, exit_

    def off_crossings(self, ray: Ray) -> tuple[tuple[Eq, Vec3], ...]:
        """Where the ray's line crosses the plane of each face outside the box, each with the
        face's equation (the answer checker's "that point is outside the box")."""
        out = []
        for axis, value in self.faces():
            t = t_at(ray.origin, ray.direction, axis, value)
            point = None if t is None else point_at(ray, t)
            if point is not None and not self.contains(point):
                out.append((eq(sym(AXES[axis]), value), point))
        return tuple(out)

    def near_surface(self, point, slack, num) -> bool:
        """Whether a point may be on the surface when each coordinate may be off by its
        ``slack``: inside the box grown by the slack, and that close to one of its faces. The
        point and slack are in an arithmetic of the caller's (Decimal digits written), ``num``
        puts the box's exact corners into it."""
        lo, hi = [num(c) for c in self.lo], [num(c) for c in self.hi]
        inside = all(lo[i] - slack[i] <= point[i] <= hi[i] + slack[i] for i in range(3))
        return inside and any(
            min(abs(point[i] - lo[i]), abs(point[i] - hi[i])) <= slack[i] for i in range(3)
        )

    def faces_ahead(self, ray: Ray) -> tuple[Face, ...]:
        """For each axis v moves along, the first of its two face planes the ray crosses after
        its start (t > 0): the faces it can enter or leave through. Which they are depends on
        where the ray starts, not only on v: from inside the x-slab only the far x-face is
        ahead (box-example-2)."""
        out = []
        for s in self.slabs(ray):
            if s.near is not None and sign(s.t_near) > 0:
                out.append(s.near)
            elif s.far is not None and sign(s.t_far) > 0:
                out.append(s.far)
        return tuple(out)

    def outward(self, face: Face) -> Vec3:
        """The outward normal of one face: −e for the low face of an axis, +e for the high."""
        e = [0, 0, 0]
        e[face.axis] = -1 if compare(face.value, self.lo[face.axis]) == 0 else 1
        return Vec3(*e)

    def faces_at(self, point: Vec3) -> tuple[Face, ...]:
        """Every face the point lies on (none inside, one on a face, two on an edge …)."""
        out = []
        for i in range(3):
            for value in (self.lo[i], self.hi[i]):
                if compare(point[i], value) == 0:
                    out.append(Face(i, value))
        return tuple(out)

    def normal_at(self, point: Vec3, part: tuple = ()) -> Vec3:
        """The outward unit normal: a face's own; on an edge or a corner the sum of the normals
        of the faces that meet there, made unit (``part``: those faces, when already known)."""
        faces = part or self.faces_at(point)
        if not faces:
            raise GeometryError(f"the point {tuple(point)} is not on the box's surface")
        total = Vec3(0, 0, 0)
        for f in faces:
            total = total + self.outward(f)
        return unit_vec(total)

    def result(self, ray: Ray, found: Crossings | None = None) -> BoxResult:
        """The result: exact from the slabs, or from a float mode's crossings (the entry's faces
        are then the crossing's faces that a moving slab is entered by, the exit's those it is
        left by, as the slabs name them)."""
        if found is None:
            return BoxResult(*self.interval(ray))
        if not found.items:
            return BoxResult(found)
        slabs = self.slabs(ray)
        near = {s.near for s in slabs if s.near is not None}
        far = {s.far for s in slabs if s.far is not None}
        first, last = found.items[0], found.items[-1]
        entry = BoxEvent(first.t, first.point, tuple(f for f in first.part if f in near))
        exit_ = BoxEvent(last.t, last.point, tuple(f for f in last.part if f in far))
        return BoxResult(found, entry, exit_)

    def part_of(self, bits: int) -> tuple[Face, ...]:
        """A float form's face bits (2·axis for the low face, 2·axis + 1 the high) as faces."""
        return tuple(
            Face(i, (self.lo, self.hi)[high][i])
            for i in range(3)
            for high in (0, 1)
            if bits >> (2 * i + high) & 1
        )

    @staticmethod
    def part_phrase(faces: tuple[Face, ...]) -> Phrase:
        """'the face x = 5', 'the edge where x = 5 and z = −2 meet', 'the corner where …':
        how many faces meet at a crossing's point, in words (``[phrases]`` in templates)."""
        which = ("face", "face", "edge", "corner")[min(len(faces), 3)]
        return Phrase(f"box-{which}", {"faces": faces_math(faces)})

    def part_code(self, faces: tuple[Face, ...]) -> int:
        return sum(1 << (2 * f.axis + int(compare(f.value, self.hi[f.axis]) == 0)) for f in faces)

    # --- float64 and bounded ------------------------------------------------------------

    def extent(self) -> tuple[tuple[Vec3, ...], sp.Expr]:
        """Points and a radius whose balls' hull covers the shape: its two corners."""
        return (self.lo, self.hi), sp.Integer(0)

    def floats(self, dtype=None) -> BoxFloats:
        """The shape in float64 (or the ``dtype`` asked for: the bench's float32 study)."""
        import numpy as np

        from .box_floats import BoxFloats

        return BoxFloats(self, dtype or np.float64)

    def bounded(self) -> BoxBounded:
        from .box_floats import BoxBounded

        return BoxBounded(self)

    def intervals(self):
        """The shape in mpmath intervals at the precision in force (adaptive's middle rungs):
        its case analysis of :mod:`.cases` run in intervals."""
        from ..intervals import CaseIntervals
        from . import cases

        return CaseIntervals(self, cases.box, cases.box_normal)

    def outline(self, ray: Ray, found: Crossings) -> Outline:
        """The twelve edges; the ray drawn a little past the box's middle and its crossings."""
        import itertools

        import numpy as np

        from .. import outline as o

        lo, hi = o.floats(self.lo), o.floats(self.hi)
        corners = {k: np.where(k, hi, lo) for k in itertools.product((0, 1), repeat=3)}
        edges = []
        for a, pa in corners.items():
            for axis in range(3):
                if a[axis] == 0:
                    b = tuple(1 if i == axis else a[i] for i in range(3))
                    edges.append(np.array([pa, corners[b]]))
        centre = (lo + hi) / 2
        return o.Outline(
            centre,
            float((hi - lo).max()) / 2,
            o.reach(ray, o.crossing_ts(found), centre, 1.0, 1.25, 1.0),
            edges=tuple(edges),
            see=(lo, hi),
            facing=o.towards_start(ray, found),
        )


@frozen
class Slab:
    """One axis against the line: with v moving along it, the face met first (``near``) and
    last (``far``), their t and the line's point there (``at_near``, ``at_far``: P(t), which
    the entry, the exit and the working read); with that component zero, where the start is
    against the two faces (``below`` = sign(p − lo), ``above`` = sign(hi − p))."""

    axis: int
    v: sp.Expr
    near: Face | None
    far: Face | None
    t_near: sp.Expr | None
    t_far: sp.Expr | None
    below: int = 1
    above: int = 1
    at_near: Vec3 | None = None
    at_far: Vec3 | None = None


def overlap(slabs: list[Slab]) -> tuple[sp.Expr, sp.Expr]:
    """(t_in, t_out): the largest entry t and the smallest exit t of the moving slabs."""
    moving = [s for s in slabs if s.near is not None]
    return (
        _extreme([s.t_near for s in moving], largest=True),
        _extreme([s.t_far for s in moving], largest=False),
    )


def _extreme(ts: list[sp.Expr], largest: bool) -> sp.Expr:
    best = ts[0]
    for t in ts[1:]:
        if compare(t, best) * (1 if largest else -1) > 0:
            best = t
    return best


def _event(slabs: list[Slab], t: sp.Expr, near: bool) -> BoxEvent:
    """Where the line enters (``near``) or leaves the box at t, one of the moving slabs' t:
    P(t) and the faces of those slabs it meets exactly there."""
    faces, point = [], None
    for s in slabs:
        if compare(s.t_near if near else s.t_far, t) == 0:
            faces.append(s.near if near else s.far)
            if point is None:  # the first such slab's t is t itself (see _extreme)
                point = s.at_near if near else s.at_far
    return BoxEvent(t, point, tuple(faces))


def _ordered(faces: tuple[Face, ...]) -> tuple[Face, ...]:
    """Faces once each, in the order of their axes (the float forms' bits give the same)."""
    return tuple(sorted(dict.fromkeys(faces), key=lambda f: f.axis))


def t_at(origin: Vec3, direction: Vec3, axis: int, value: sp.Expr) -> sp.Expr | None:
    """The t where the line P₀ + t·v meets the plane x_axis = value (None when v moves along
    no such plane: its component there is zero)."""
    return _t_on(origin[axis], direction[axis], value)


def _t_on(p: sp.Expr, v: sp.Expr, value: sp.Expr) -> sp.Expr | None:
    """(value − p)/v, the t where p + v·t = value (None for v = 0)."""
    if all(getattr(x, "is_Rational", False) for x in (v, p, value)):  # in whole numbers
        return rational((value.p * p.q - p.p * value.q) * v.q, value.q * p.q * v.p) if v.p else None
    return None if sign(v) == 0 else simplest((value - p) / v)


def faces_math(faces: tuple[Face, ...]) -> tuple:
    """x = 5, z = −2: faces as the working writes them."""
    return tuple(eq(sym(f.name), f.value) for f in faces)
