"""The plane, as in §1.1 of the notes: everything about it in one place.

Exact: substitute the ray into n·P = k, solve (n·v)t = k − n·P0 for t, and the side from the
sign of n·v (front when n·v < 0). Float: the same t with parallel decided within the rounding
of n·v. Bounded: the same with a rigorous bound on every value. The normal is n/‖n‖ everywhere
(the front is the side it points to); a plane has one part.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from typing import TYPE_CHECKING

import sympy as sp

from ...errors import GeometryError
from ...record import frozen
from ..crossings import Crossings, Event, Line, Where, crossing
from ..derivation import Working
from ..entities import Ray, real, vector
from ..exact import T, sign, simplest, times_t, unit_vec
from ..raylines import P, coordinates, parametric_lines, point_at, point_lines
from ..results import PlaneResult, Solution
from ..vector import Scalar, Vec3
from ..working import Applied, Dot, Eq, Scaled, Sym, Terms, eq

if TYPE_CHECKING:
    from ..outline import Outline

N, V = Sym("n", vector=True), Sym("v", vector=True)
XYZ = sp.symbols("x y z")
_WHERE = {
    Where.AHEAD: "plane-ahead",
    Where.START: "plane-at-start",
    Where.BEHIND: "plane-behind-start",
}


@frozen
class Plane:
    """a·x + b·y + c·z + ``constant`` = ``rhs``, kept in the form it was written.

    ``normal`` is (a, b, c). The front of the plane is the side the normal points to.
    """

    normal: Vec3
    constant: Scalar = sp.Integer(0)
    rhs: Scalar = sp.Integer(0)
    kind = "plane"
    solid = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "normal", vector(self.normal, "the plane's normal"))
        object.__setattr__(self, "constant", real(self.constant, "the plane's constant"))
        object.__setattr__(self, "rhs", real(self.rhs, "the plane's right-hand side"))
        if self.normal.is_zero():
            raise GeometryError(
                "the plane's normal is the zero vector: "
                "an equation with no x, y or z in it is not a plane"
            )

    @classmethod
    def through(cls, point: Vec3, normal: Vec3) -> Plane:
        """The plane through ``point`` with ``normal``: n·P = n·P0."""
        normal = vector(normal, "the plane's normal")
        return cls(normal, 0, normal.dot(vector(point, "the plane's point")))

    @property
    def offset(self) -> Scalar:
        """k in n·P = k."""
        return self.rhs - self.constant

    def value_at(self, point: Vec3) -> Scalar:
        """n·P − k: zero on the plane, positive in front."""
        return self.normal.dot(point) - self.offset

    def math(self) -> Eq:
        """x + 2y − z − 3 = 0, as it was written."""
        lhs = sum((a * s for a, s in zip(self.normal, XYZ, strict=True)), sp.Integer(0))
        return eq(lhs + self.constant, self.rhs)

    # --- exact -------------------------------------------------------------------------

    def crossings(self, ray: Ray) -> Crossings:
        """The one point where the line crosses the plane, from the front or from behind."""
        n_dot_v = simplest(self.normal.dot(ray.direction))
        k = simplest(self.offset - self.normal.dot(ray.origin))  # (n·v) t = k − n·P0
        if sign(n_dot_v) == 0:
            return Crossings("plane", Line.LIES_IN if sign(k) == 0 else Line.PARALLEL)
        t = simplest(k / n_dot_v)
        event = Event.FRONT if sign(n_dot_v) < 0 else Event.BACK
        return Crossings("plane", Line.MEETS, (crossing(t, point_at(ray, t), event),))

    def normal_at(self, point: Vec3 = None, part: tuple = ()) -> Vec3:
        """The unit normal n/‖n‖ (the same everywhere; it points to the front)."""
        return unit_vec(self.normal)

    def result(self, ray: Ray, found: Crossings | None = None) -> PlaneResult:
        """The result from the crossings (exact, or a float mode's with n·v in floats)."""
        if found is None:
            return PlaneResult(self.crossings(ray), simplest(self.normal.dot(ray.direction)))
        nd = sum(float(a) * float(b) for a, b in zip(self.normal, ray.direction, strict=True))
        event = found.items[0].event if found.items else None
        if (event is Event.FRONT and nd >= 0) or (event is Event.BACK and nd <= 0):
            nd = float(self.normal.dot(ray.direction))  # its sign is the crossing's (rounded once)
        return PlaneResult(found, sp.Float(nd, 17))

    # --- float64 and bounded ------------------------------------------------------------

    def extent(self) -> None:
        """A plane is unbounded: no points and radius cover it (see the sphere's)."""
        return None

    def floats(self, dtype=None) -> PlaneFloats:
        return PlaneFloats(self, dtype)

    def bounded(self) -> PlaneBounded:
        return PlaneBounded(self)

    def intervals(self):
        """The shape in mpmath intervals at the precision in force (adaptive's middle rungs)."""
        from ..intervals import PlaneIntervals

        return PlaneIntervals(self)

    def outline(self, ray: Ray, found: Crossings) -> Outline:
        """A square patch about the crossing (else the point nearest the start), wide enough to
        be seen from the start, with the normal n drawn at its middle."""
        import numpy as np

        from .. import outline as o

        p0, _ = o.ray_floats(ray)
        n = o.floats(self.normal)
        if found.items:
            centre = o.floats(found.items[0].point)
        else:  # the point of the plane nearest P0
            centre = p0 - (np.dot(n, p0) - o.number(self.offset)) / np.dot(n, n) * n
        half = max(1.5, 0.6 * float(np.linalg.norm(p0 - centre)))
        patch, corners = o.square(centre, n, half)
        return o.Outline(
            centre,
            half,
            o.reach(ray, o.crossing_ts(found), centre, 0.0, 1.4, 2.0 if found.items else 4.0),
            patches=(patch,),
            see=tuple(corners),
            faces=(o.unit(n),),
            facing=o.surface_side(ray, centre, n),
            normal=o.Arrow(centre, o.unit(n) * half * 0.7, self.normal),
        )


def substitution(ray: Ray, plane: Plane) -> Eq:
    """The plane's equation with x, y, z replaced by the ray's coordinates, unsimplified."""
    items = [
        Scaled(a, c) if a != 1 or isinstance(c, Terms) else c
        for a, c in zip(plane.normal, coordinates(ray), strict=True)
        if a != 0
    ]
    if len(items) == 1 and isinstance(items[0], Scaled) and items[0].coef == 1:
        items = [items[0].expr]
    if plane.constant != 0:
        items.append(plane.constant)
    lhs = Terms(tuple(items)) if len(items) > 1 else items[0]
    return eq(lhs, plane.rhs)


def solve_plane(ray: Ray, plane: Plane) -> Solution:
    """Where the line P0 + t·v meets the plane, whether it hits the front or the back, and
    whether the ray itself (t ≥ 0) gets there."""
    result = plane.result(ray)
    w = Working("plane", ray=ray, plane=plane)
    n, v = plane.normal, ray.direction
    w.step("plane-parametric", *parametric_lines(ray), ray=ray)
    w.step("plane-substitute", substitution(ray, plane), plane=plane)
    k = simplest(plane.offset - n.dot(ray.origin))
    w.step("plane-collect", eq(times_t(result.n_dot_v), k))  # (n·v)t = k − n·P0
    if result.hit is not None:
        c = result.hit
        w.step("plane-t", eq(T, c.t))
        w.step("plane-point", *point_lines(ray, c.t), eq(Applied(P, c.t), c.point), point=c.point)
        w.step("plane-normal", eq(Dot(N, V), Dot(n, v), result.n_dot_v), normal=n)
    conclude(w, ray, plane, result)
    return Solution("plane", {"ray": ray, "plane": plane}, result, w.done())


def conclude(w: Working, ray: Ray, plane: Plane, result: PlaneResult) -> None:
    """The side the line crosses from, and whether the ray itself gets there."""
    n, v = plane.normal, ray.direction
    found = result.crossings
    if found.line is not Line.MEETS:
        status = "contained" if found.line is Line.LIES_IN else "parallel"
        w.step(f"plane-{status}", eq(Dot(N, V), Dot(n, v), 0))
        return
    (c,) = found.items
    side = "front" if c.event is Event.FRONT else "behind"
    # the side is the line's; the ray itself reaches the plane only when t ≥ 0
    w.step(f"plane-side-{side}" if c.ahead else f"plane-line-side-{side}", n_dot_v=result.n_dot_v)
    w.step(_WHERE[c.where], t=c.t)


class PlaneFloats:
    """The plane in float64: n·P = k with n and k the doubles nearest the exact values."""

    m = 1  # at most one crossing
    near = True  # also name the decisions within the rounding (``why``)

    def __init__(self, plane: Plane, dtype=None):
        import numpy as np

        from ..floats import vec

        self.dtype = dtype or np.float64
        self.n = vec(plane.normal, self.dtype)
        self.k = self.dtype(float(plane.offset))
        self.unit = self.n / np.sqrt(self.n @ self.n)

    def hits(self, O, D, leaving=None, part=None):
        """t = (k − n·O)/(n·D) for each line; parallel where |n·D| is within the rounding of
        a zero (γ₅Σ|nᵢDᵢ|: so x + y + z = 1 and (0.1, 0.2, −0.3) is parallel, as exactly);
        a line that starts on the plane it is leaving meets it only there (t = 0)."""
        import numpy as np

        from ..floats import EVENTS, LINES, dot, gamma, hits, rows

        O, D = rows(O, self.dtype), rows(D, self.dtype)
        out = hits(len(O), 1)
        n = self.n[None]
        nd = dot(D, n)
        num = self.k - dot(O, n)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            t = num / nd
        parallel = np.abs(nd) <= gamma(5) * dot(np.abs(D), np.abs(n))
        parallel |= ~np.isfinite(t)
        lies = parallel & (np.abs(num) <= gamma(5) * (abs(self.k) + dot(np.abs(O), np.abs(n))))
        if leaving is not None:
            t = np.where(leaving, 0.0, t)
        meets = ~parallel
        out.t[:, 0] = np.where(meets, t, np.nan)
        front, back = EVENTS.index(Event.FRONT), EVENTS.index(Event.BACK)
        out.event[:, 0] = np.where(meets, np.where(nd < 0, front, back), -1)
        out.line[:] = np.where(
            meets,
            LINES.index(Line.MEETS),
            np.where(lies, LINES.index(Line.LIES_IN), LINES.index(Line.PARALLEL)),
        )
        if self.near:  # parallel within the rounding, or the start within it of the plane
            from ..floats import NEAR, near

            scale = abs(self.k) + dot(np.abs(O), np.abs(n))
            start = meets & (np.abs(num) <= NEAR * scale)
            if leaving is not None:
                start &= ~leaving
            out.why = near(near(out.why, parallel, "parallel"), start, "ahead")
        return out

    def normals(self, P, part):
        import numpy as np

        return np.broadcast_to(self.unit, np.shape(P)).copy()

    def naive(self, O, D):
        """The textbook t = (k − n·O)/(n·D), parallel only when n·D == 0 exactly."""
        import numpy as np

        from ..floats import dot, rows

        O, D = rows(O), rows(D)
        nd = dot(D, self.n[None])
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (self.k - dot(O, self.n[None])) / nd
        return (np.where(nd == 0, np.nan, t),)


class PlaneBounded:
    """The plane in bounded floats: every value with a rigorous bound on its error."""

    m = 1

    def __init__(self, plane: Plane):
        from ..bounded import bounded, bvec

        self.n = bvec(plane.normal)
        self.k = bounded(plane.offset)
        self.unit = self.n.unit()

    def hits(self, O, D, leaving=None, part=None):
        """Certain where n·v ≠ 0 and the sign of t are certain (an exact zero is certain only
        when every input and step was exact)."""
        import numpy as np

        from ..bounded import Bounded, BoundedHits, sign3
        from ..floats import EVENTS, LINES

        nd = self.n.dot(D)
        num = self.k - self.n.dot(O)
        t = num / nd
        s_nd, s_t, s_num = sign3(nd), sign3(t), sign3(num)
        n = len(nd.v)
        if leaving is not None:
            t = Bounded(np.where(leaving, 0.0, t.v), np.where(leaving, 0.0, t.e))
            s_t = np.where(leaving, 0, s_t)
        parallel = s_nd == 0
        lies = parallel & (s_num == 0)
        certain = (s_nd != 2) & np.where(parallel, s_num != 2, s_t != 2)
        why = np.where(
            s_nd == 2, "parallel", np.where(certain, "", np.where(parallel, "parallel", "ahead"))
        )
        meets = ~parallel
        front, back = EVENTS.index(Event.FRONT), EVENTS.index(Event.BACK)
        event = np.where(meets, np.where(nd.v < 0, front, back), -1).reshape(n, 1)
        line = np.where(
            meets,
            LINES.index(Line.MEETS),
            np.where(lies, LINES.index(Line.LIES_IN), LINES.index(Line.PARALLEL)),
        )
        tt = Bounded(np.where(meets, t.v, np.nan).reshape(n, 1), t.e.reshape(n, 1))
        return BoundedHits(tt, event, np.zeros((n, 1), np.int64), line, certain, why)

    def normals(self, P, part):
        return self.unit
