"""``trace --mode adaptive``: one ray's path in floats that carry a rigorous error bound, with
every decision of the exact tracer certified from the bounds or handed back to it.

Every number is a :class:`~solver.numeric.bounded.Bounded` double with |exact − value| ≤ bound,
"exact" meaning what :class:`~solver.scene.trace.Tracer` computes from the scene as typed
(scene numbers come in through :func:`~solver.numeric.bounded.to_float`, so 0.1 is 1/10). A
decision (hit or miss, which object is nearest ahead, inside a triangle or between a cylinder's
caps, entering or leaving glass, total internal reflection or not, each light behind, lit or
in shadow) is taken only when the bounds make it certain; an exact zero is certain only when
its bound is 0 (the inputs and every step were exact). The first decision that is not certain
raises :class:`Uncertain`, and the caller traces the ray exactly instead.

The surface a segment starts on is excluded as the exact tracer excludes it, without a
tolerance: the start is on it, so one of its crossings is exactly t = 0 and only the other is
looked at (a sphere's is t = −2(f·d)/(d·d), a cylinder side's −b/a); a plane or a triangle just
left is not met again.
"""

# ruff: noqa: E741 - O and D (origins, directions), as in solver.numeric.kernels
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from ..core import Ray
from ..numeric import adaptive as ad
from ..numeric.bounded import Bounded, BVec, to_float
from . import effects as fx
from .model import Scene

Cand = tuple[Bounded, int, object]  # (t, object index, part: box face, cylinder part)


class Uncertain(Exception):  # noqa: N818 - a decision, not a failure
    """A decision the bounds cannot make; ``decision`` says which, in words."""

    def __init__(self, decision: str):
        super().__init__(decision)
        self.decision = decision


def _b(value) -> Bounded:
    v, e = to_float(value if isinstance(value, sp.Basic) else sp.Integer(value))
    return Bounded(np.array([v]), np.array([e]))


def _bv(vec) -> BVec:
    return BVec(*(_b(c) for c in vec))


def _zero(x: Bounded) -> bool:
    """Exactly zero: the value and its bound are both 0."""
    return bool(x.v[0] == 0 and x.e[0] == 0)


def sign_of(x: Bounded, decision: str) -> int:
    """The exact value's sign, or :class:`Uncertain` when the bound does not decide it."""
    if _zero(x):
        return 0
    s = int(x.certain_sign()[0])
    if s == 0:
        raise Uncertain(decision)
    return s


def _maybe_sign(x: Bounded) -> int:
    """The sign where certain (an exact zero is 0 too), else 2."""
    if _zero(x):
        return 0
    s = int(x.certain_sign()[0])
    return s if s else 2


def _floats(v: BVec) -> np.ndarray:
    return np.array([c.v[0] for c in v])


def _bound(v: BVec) -> float:
    return float(max(c.abs_bound()[0] for c in v))


# --- each shape: its crossings certainly ahead (t > 0), the surface just left excluded -------


class _Shapes:
    """The scene's shapes as bounded floats, and their crossings along a bounded ray."""

    def __init__(self, scene: Scene):
        self.kinds = [p.shape.kind for p in scene.primitives]
        self.params = [self._params(p.shape) for p in scene.primitives]

    @staticmethod
    def _params(shape) -> tuple:
        e = shape.entity
        if shape.kind == "plane":
            n = _bv(e.normal)
            return (n, _b(e.offset), n.unit())
        if shape.kind == "sphere":
            r2 = _b(e.r2)
            return (_bv(e.centre), r2, r2.sqrt())
        if shape.kind == "box":
            return (_bv(e.lo), _bv(e.hi))
        if shape.kind == "triangle":
            a, b, c = _bv(e.a), _bv(e.b), _bv(e.c)
            e1, e2 = b - a, c - a
            return (a, e1, e2, e1.cross(e2).unit())
        u = _bv(e.axis)
        r2 = _b(e.r2)
        return (_bv(e.point), u, u.dot(u), r2, r2.sqrt(), e.capped)

    def crossings(self, O: BVec, D: BVec, left: tuple[int, object] | None) -> list[Cand]:
        out: list[Cand] = []
        for k, (kind, params) in enumerate(zip(self.kinds, self.params, strict=True)):
            part = left[1] if left is not None and left[0] == k else None
            leaving = left is not None and left[0] == k
            for t, p in getattr(self, f"_{kind}")(params, O, D, leaving, part):
                out.append((t, k, p))
        return out

    @staticmethod
    def _plane(params, O, D, leaving, _part):
        n, k, _ = params
        if leaving:
            return []  # a straight ray meets a plane once: at t = 0, where it left it
        nd = n.dot(D)
        if _zero(nd):
            return []  # parallel, exactly
        sign_of(nd, "whether the ray is parallel to a plane")
        t = (k - n.dot(O)) / nd
        return [(t, None)] if sign_of(t, "whether a plane is ahead") > 0 else []

    @staticmethod
    def _sphere(params, O, D, leaving, _part):
        C, r2, _ = params
        if leaving:
            # the start is on the sphere: t² a + 2bt = 0, so the roots are 0 and −2b/a
            b = (O - C).dot(D)
            if sign_of(b, "whether the ray goes back into the sphere it leaves") >= 0:
                return []
            return [(b * -2.0 / D.dot(D), None)]
        r = ad.sphere(O, D, C, r2)
        if r.status[0] == "miss":
            return []
        if r.status[0] != "two":
            raise Uncertain(f"whether the ray meets a sphere ({r.why[0]})")
        return [(t, None) for t in (r.t0, r.t1) if t.certain_sign()[0] > 0]

    @staticmethod
    def _box(params, O, D, leaving, _part):
        """The slab test on intervals; a slab the ray may run along (d ≈ 0, start strictly
        inside it) bounds no t nearer than its distance over |d|, which is far beyond the rest."""
        lo, hi = params
        nears, fars = [], []  # (t or None, lowest, highest, (axis, face's sign))
        for i, (o, d, a, b) in enumerate(zip(O, D, lo, hi, strict=True)):
            if _zero(d):
                below, above = _maybe_sign(o - a), _maybe_sign(b - o)
                if -1 in (below, above) and not leaving:
                    return []  # beside the slab, parallel to it: never inside the box
                if 2 in (below, above) or -1 in (below, above):
                    raise Uncertain("whether the ray runs in a box's face")
                continue  # inside the slab for every t
            sd = _maybe_sign(d)
            if sd == 2:
                room = min((o - a).lo()[0], (b - o).lo()[0])
                if not room > 0:
                    raise Uncertain("whether the ray meets a box (it runs almost along a face)")
                far = room / (abs(d.v[0]) + d.abs_bound()[0]) * (1 - 2.0**-40)
                nears.append((None, -np.inf, -far, (i, 0)))
                fars.append((None, far, np.inf, (i, 0)))
                continue
            ta, tb = (a - o) / d, (b - o) / d
            near, far = (ta, tb) if sd > 0 else (tb, ta)
            nears.append((near, near.lo()[0], near.hi()[0], (i, -sd)))
            fars.append((far, far.lo()[0], far.hi()[0], (i, sd)))
        if not nears:
            raise Uncertain("whether the ray meets a box")
        in_lo, in_hi = max(n[1] for n in nears), max(n[2] for n in nears)
        out_lo, out_hi = min(f[1] for f in fars), min(f[2] for f in fars)
        if in_lo > out_hi and not leaving:
            return []  # certainly enters after it leaves: a miss
        t_in = max(nears, key=lambda n: n[1])
        t_out = min(fars, key=lambda f: f[2])
        if t_in[0] is None or any(n is not t_in and not n[2] < t_in[1] for n in nears):
            raise Uncertain("which face of a box the ray enters by")
        if t_out[0] is None or any(f is not t_out and not f[1] > t_out[2] for f in fars):
            raise Uncertain("which face of a box the ray leaves by")
        if not in_hi < out_lo:
            raise Uncertain("whether the ray crosses a box or only touches it")
        faces = [(t_in[0], t_in[3]), (t_out[0], t_out[3])]
        if not leaving:
            return [(t, f) for t, f in faces if sign_of(t, "whether a box is ahead") > 0]
        # the start is on the box, so the entry or the exit is exactly t = 0
        s_in, s_out = _maybe_sign(t_in[0]), _maybe_sign(t_out[0])
        if s_out == 1 and s_in != -1:
            return [faces[1]]  # t_in = 0: it goes in, and leaves at t_out
        if s_in == -1 and s_out != 1:
            return []  # t_out = 0: it goes away from the box
        raise Uncertain("where the ray leaves the box it starts on")

    @staticmethod
    def _triangle(params, O, D, leaving, _part):
        a, e1, e2, _ = params
        if leaving:
            return []
        p = D.cross(e2)
        det = p.dot(e1)
        if _zero(det):
            return []
        sign_of(det, "whether the ray is parallel to a triangle")
        tv = O - a
        q = tv.cross(e1)
        u, v = tv.dot(p) / det, D.dot(q) / det
        signs = [_maybe_sign(x) for x in (u, v, Bounded(1.0) - u - v)]
        if -1 in signs:
            return []
        if 2 in signs:
            raise Uncertain("whether the ray meets a triangle inside or beside an edge")
        t = e2.dot(q) / det
        return [(t, None)] if sign_of(t, "whether a triangle is ahead") > 0 else []

    @staticmethod
    def _cylinder(params, O, D, leaving, part):
        A, u, uu, r2, _, capped = params
        f = O - A
        du, fu = D.dot(u), f.dot(u)
        vp, fp = D - u.scale(du / uu), f - u.scale(fu / uu)
        a, b, c = vp.dot(vp), fp.dot(vp) * 2.0, fp.dot(fp) - r2
        side: list[Bounded] = []
        if not _zero(a):
            sign_of(a, "whether the ray runs along a cylinder's axis")
            if leaving and part == "side":
                if sign_of(b, "whether the ray goes back into the cylinder it leaves") < 0:
                    side = [-b / a]  # c = 0: the roots are 0 and −b/a
            else:
                disc = b * b - a * c * 4.0
                where = sign_of(disc, "whether the ray meets a cylinder's side (a tangent?)")
                if where > 0:
                    q = (b + disc.sqrt() * (1.0 if b.v[0] >= 0 else -1.0)) * -0.5
                    side = [q / a, c / q]
                elif where == 0:
                    side = [-b / (a * 2.0)]
        out = []
        for t in side:
            if sign_of(t, "whether a cylinder is ahead") <= 0:
                continue
            if capped:
                s = fu + t * du
                between = "whether the point is between a cylinder's caps"
                if sign_of(s, between) < 0 or sign_of(uu - s, between) < 0:
                    continue
            out.append((t, "side"))
        if capped and not _zero(du):
            sign_of(du, "whether the ray is parallel to a cylinder's caps")
            for name, level in (("base", Bounded(0.0)), ("top", uu)):
                if leaving and part == name:
                    continue
                t = (level - fu) / du
                P = f + D.scale(t)
                radial = P - u.scale(P.dot(u) / uu)
                if sign_of(r2 - radial.dot(radial), "whether the point is on a cap") < 0:
                    continue
                if sign_of(t, "whether a cap is ahead") > 0:
                    out.append((t, name))
        return out

    def normal(self, k: int, part, P: BVec) -> BVec:
        """The outward unit normal of object k at P (as Shape.normal_at gives it exactly)."""
        kind, params = self.kinds[k], self.params[k]
        if kind == "plane":
            return params[2]
        if kind == "triangle":
            return params[3]
        if kind == "sphere":
            C, _, r = params
            return (P - C).scale(1 / r)
        if kind == "box":
            axis, side = part
            return BVec(*(Bounded(float(side if i == axis else 0)) for i in range(3)))
        A, u, uu, _, r, _ = params
        if part in ("base", "top"):
            n = u.unit()
            return n if part == "top" else -n
        w = P - A
        return (w - u.scale(w.dot(u) / uu)).scale(1 / r)


def nearest(cands: list[Cand]) -> Cand | None:
    """The candidate certainly nearer than every other one (an exact tie is uncertain)."""
    if not cands:
        return None
    best = min(cands, key=lambda c: c[0].v[0])
    for c in cands:
        if c is not best and not best[0].hi()[0] < c[0].lo()[0]:
            raise Uncertain("which object is hit first")
    return best


@dataclass
class _Seg:
    index: int
    parent: int | None
    depth: int
    O: BVec
    D: BVec
    weight: np.ndarray
    left: tuple[int, object] | None


def trace_certified(scene: Scene, ray: Ray):
    """The float path with every decision certified; raises :class:`Uncertain` (with
    ``segment`` set) at the first decision the bounds cannot make."""
    from .floattrace import FloatSegment, FloatTrace

    shapes = _Shapes(scene)
    prims = scene.primitives
    effects = fx.effects_for(scene)
    counts = fx.Counts()
    lights = [
        (_bv(li.position), np.array([float(c) for c in li.colour]) * float(li.intensity))
        for li in scene.lights
    ]
    ambient = float(scene.ambient)
    ior = [None if p.material.ior is None else _b(p.material.ior) for p in prims]
    pending = [_Seg(0, None, 0, _bv(ray.origin), _bv(ray.direction), np.ones(3), None)]
    done: list[FloatSegment] = []
    total = np.zeros(3)
    while pending:
        seg = pending.pop(0)
        seg.index = len(done)
        out = FloatSegment(
            seg.index, seg.parent, seg.depth, _floats(seg.O), _floats(seg.D), seg.weight
        )
        done.append(out)
        try:
            children = _segment(scene, shapes, seg, out, counts, effects, lights, ambient, ior)
        except Uncertain as err:
            err.segment = seg.index  # type: ignore[attr-defined]
            raise
        total += seg.weight * out.colour
        for c in children:
            c.parent = seg.index
        pending[:0] = children
    return FloatTrace(done, total, counts, [])


def _segment(scene, shapes, seg, out, counts, effects, lights, ambient, ior) -> list[_Seg]:
    prims = scene.primitives
    counts["intersection"] += len(prims)
    best = nearest(shapes.crossings(seg.O, seg.D, seg.left))
    if best is None:
        out.colour = np.array([float(c) for c in scene.background])
        return []
    t, k, part = best
    prim = prims[k]
    P = seg.O + seg.D.scale(t)
    N = shapes.normal(k, part, P)
    out.hit, out.t, out.point, out.point_bound = prim.name, float(t.v[0]), _floats(P), _bound(P)
    kind = prim.material.kind
    colour = np.array([float(c) for c in prim.material.colour])
    here = (k, part)

    def child(direction: BVec, weight: np.ndarray) -> _Seg:
        return _Seg(0, seg.index, seg.depth + 1, P, direction, weight, here)

    if kind == "matte":
        out.effect = "matte"
        if fx.SHADOW not in effects:
            out.colour = colour
            return []
        nf = -N if sign_of(N.dot(seg.D), "which side of a surface the ray meets") > 0 else N
        light_sum = np.full(3, ambient)
        lit = []
        for pos, col in lights:
            Lv = pos - P
            cos = nf.dot(Lv.unit())
            if sign_of(cos, "whether a light is in front of the surface") <= 0:
                lit.append(False)
                continue
            counts[fx.SHADOW] += 1
            counts["intersection"] += len(prims)
            ss = [s for s, _, _ in shapes.crossings(P, Lv, here)]
            if any(_maybe_sign(s - 1.0) == -1 for s in ss):
                lit.append(False)  # certainly something between the point and the light
                continue
            if any(_maybe_sign(s - 1.0) != 1 for s in ss):
                raise Uncertain("lit or in shadow")
            counts[fx.LAMBERT] += 1
            lit.append(True)
            light_sum += col * float(cos.v[0])
        out.lit = tuple(lit)
        out.colour = colour * light_sum
        return []
    if seg.depth >= scene.max_bounces:
        out.effect = "max-bounces"
        return []
    weight = seg.weight * colour
    if kind == "mirror":
        r = ad.reflect(seg.D, N)
        if not r.certain[0]:
            raise Uncertain("the reflection (the ray grazes the mirror)")
        counts[fx.REFLECTION] += 1
        out.effect = "reflection"
        return [child(r.reflected, weight)]
    return _glass(prims[k].material, ior[k], seg, N, out, counts, child, weight)


def _glass(mat, ior, seg, N, out, counts, child, weight) -> list[_Seg]:
    d = seg.D.unit()
    nd = N.dot(d)
    side = sign_of(nd, "whether the ray enters or leaves the glass")
    if side == 0:
        out.effect = "graze"
        return [child(seg.D, seg.weight)]
    one = Bounded(np.ones(1))
    n1, n2, n = (one, ior, N) if side < 0 else (ior, one, -N)
    eta = n1 / n2
    cos_i = -n.dot(d)
    k = one - eta * eta * (one - cos_i * cos_i)
    reflected = d - n.scale(n.dot(d) * 2.0)
    if sign_of(k, "total internal reflection or not") < 0:
        counts[fx.TIR] += 1
        out.effect = "total-internal-reflection"
        return [child(reflected, weight)]
    counts[fx.REFRACTION] += 1
    cos_t = k.sqrt()
    refracted = d.scale(eta) + n.scale(eta * cos_i - cos_t)
    if mat.fresnel is None:
        out.effect = "refraction"
        return [child(refracted, weight)]
    counts[fx.FRESNEL] += 1
    out.effect = "fresnel-split"
    a, b, ci, ct = n1.v[0], n2.v[0], cos_i.v[0], cos_t.v[0]
    if mat.fresnel == "schlick":
        r0 = ((a - b) / (a + b)) ** 2
        cos = ci if sign_of(n1 - n2, "which side has the lower index") <= 0 else ct
        refl = r0 + (1 - r0) * (1 - cos) ** 5
    else:
        rs = ((a * ci - b * ct) / (a * ci + b * ct)) ** 2
        rp = ((a * ct - b * ci) / (a * ct + b * ci)) ** 2
        refl = (rs + rp) / 2
    return [child(reflected, weight * refl), child(refracted, weight * (1 - refl))]
