"""The exact tracer: one ray's whole path through a scene, with the working of every step.

For each segment: every object's crossings (t or miss), the nearest with t > 0 (the surface just
left meets the segment at t = 0 exactly, so it is excluded by an exact sign, not an epsilon),
then the working of the effect its material calls for. The tracer is assembled from the effects
the scene calls for (:func:`~solver.scene.effects.effects_for`); the others have no handler.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import sympy as sp

from ..core import Ray, reflect_direction, sphere_normal
from ..core.derivation import Derivation, Working
from ..core.display import ray_math
from ..core.exact import T, compare, sign, simplest
from ..core.raylines import P, point_at
from ..core.refract import Label, fresnel_split, refract
from ..core.vector import Vec3
from ..core.working import Applied, Dot, Implicit, Listing, Norm, Over, Sym, Terms, eq
from ..errors import RaysolveError
from . import effects as fx
from .model import BLACK, Colour, Light, Primitive, Scene
from .shapes import SphereShape, unit

_SAID = {
    fx.LAMBERT: "Lambert shading",
    fx.SHADOW: "shadow rays",
    fx.TIR: "total internal reflection",
    fx.FRESNEL: "the Fresnel split",
}
N, L_ = Sym("n", vector=True), Sym("L", vector=True)
COS = Label("cos(theta)", "cos θ", r"\cos\theta")


@dataclass(frozen=True)
class Candidate:
    """One object against one segment: all its crossings, and the ones ahead (t > 0)."""

    primitive: Primitive
    crossings: tuple[sp.Expr, ...]
    ahead: tuple[sp.Expr, ...]

    @property
    def verdict(self) -> str:
        if not self.crossings:
            return "miss"
        if self.ahead:
            return "ahead"
        if any(sign(t) == 0 for t in self.crossings):
            return "left"  # only t = 0 (and behind): the surface the segment starts on
        return "behind"


@dataclass(frozen=True)
class ShadowRay:
    light: Light
    cos: sp.Expr
    blocker: Primitive | None = None
    s: sp.Expr | None = None
    cast: bool = True  # False when the surface faces away from the light (no ray needed)


@dataclass
class Segment:
    """One straight piece of the path."""

    index: int
    parent: int | None
    depth: int
    ray: Ray
    weight: Colour
    candidates: list[Candidate] = field(default_factory=list)
    hit: Primitive | None = None
    t: sp.Expr | None = None
    point: Vec3 | None = None
    normal: Vec3 | None = None
    effect: str = "leaves-scene"
    shadows: list[ShadowRay] = field(default_factory=list)
    colour: Colour = BLACK  # the light found here, before the weight
    fresnel: tuple[sp.Expr, sp.Expr] | None = None


@dataclass
class TraceResult:
    segments: list[Segment]
    colour: Colour
    effects: tuple[str, ...]
    counts: fx.Counts
    derivation: Derivation


def _vec(values) -> Vec3:
    return Vec3(*(simplest(c) for c in values))


def _mul(a: Colour, b: Colour) -> Colour:
    return tuple(simplest(x * y) for x, y in zip(a, b, strict=True))  # type: ignore[return-value]


def _scale(a: Colour, k: sp.Expr) -> Colour:
    return tuple(simplest(x * k) for x in a)  # type: ignore[return-value]


class Tracer:
    """An exact tracer for one scene, holding handlers only for the materials it has."""

    def __init__(self, scene: Scene, counts: fx.Counts | None = None):
        self.scene = scene
        self.effects = fx.effects_for(scene)
        self.counts = counts if counts is not None else fx.Counts()
        kinds = scene.material_kinds()
        handlers: dict[str, Callable[[Working, Segment, list], None]] = {}
        if "matte" in kinds:
            handlers["matte"] = self._matte_lit if fx.SHADOW in self.effects else self._matte
        if "mirror" in kinds:
            handlers["mirror"] = self._mirror
        if "glass" in kinds:
            handlers["glass"] = self._glass
        self.handlers = handlers

    # --- the path -------------------------------------------------------------------------

    def trace(self, ray: Ray, title_ray: Ray | None = None, **title: object) -> TraceResult:
        w = Working("scene-trace", scene=Sym(self.scene.name), ray=title_ray or ray, **title)
        w.step("scene-effects" if self.effects else "scene-no-effects", effects=self._names())
        segments: list[Segment] = []
        pending = [Segment(0, None, 0, ray, (sp.Integer(1),) * 3)]
        while pending:
            seg = pending.pop(0)
            seg.index = len(segments)
            segments.append(seg)
            children: list[Segment] = []
            self._segment(w, seg, children)
            for child in children:
                child.parent = seg.index
            pending[:0] = children  # depth first: a split's parts are followed in turn
        colour = self._total(segments)
        w.step("scene-colour", eq(Sym("c"), colour), segments=len(segments))
        return TraceResult(segments, colour, self.effects, self.counts, w.done())

    def _names(self) -> tuple:
        return tuple(Sym(_SAID.get(e, e)) for e in self.effects)

    def _total(self, segments: list[Segment]) -> Colour:
        total = [sp.Integer(0)] * 3
        for s in segments:
            for i in range(3):
                total[i] += s.weight[i] * s.colour[i]
        return tuple(simplest(c) for c in total)  # type: ignore[return-value]

    def _segment(self, w: Working, seg: Segment, children: list[Segment]) -> None:
        w.step("scene-segment", ray_math(seg.ray), n=seg.index + 1, depth=seg.depth)
        seg.candidates = self.candidates(seg.ray)
        w.step("scene-table", *(_row(c) for c in seg.candidates))
        best = nearest(seg.candidates)
        if best is None:
            seg.effect = "leaves-scene"
            seg.colour = self.scene.background
            w.step("scene-leaves", colour=self.scene.background)
            return
        prim, t = best
        seg.hit, seg.t = prim, t
        seg.point = point_at(seg.ray, t)
        w.step(
            "scene-nearest",
            eq(Applied(P, t), seg.point),
            object=Sym(prim.name),
            material=Sym(prim.material.kind),
            t=t,
        )
        ties = [
            c.primitive.name
            for c in seg.candidates
            if c.primitive is not prim and any(compare(u, t) == 0 for u in c.ahead)
        ]
        if ties:  # coincident or touching surfaces: say which one the path takes
            w.step("scene-tie", others=Sym(", ".join(ties)), object=Sym(prim.name), t=t)
        seg.normal = self._normal(w, prim, seg.point)
        self.handlers[prim.material.kind](w, seg, children)

    def candidates(self, ray: Ray) -> list[Candidate]:
        out = []
        for prim in self.scene.primitives:
            self.counts["intersection"] += 1
            ts = prim.shape.crossings(ray)
            out.append(Candidate(prim, ts, tuple(t for t in ts if sign(t) > 0)))
        return out

    def _normal(self, w: Working, prim: Primitive, point: Vec3) -> Vec3:
        shape = prim.shape
        if isinstance(shape, SphereShape):
            steps = sphere_normal(shape.entity, point).derivation
            for step in steps:
                if step.key != "normal-on-sphere":
                    w.step(step.key, *step.lines, **step.values)
        n = shape.normal_at(point)
        if not isinstance(shape, SphereShape):
            w.step("scene-normal", eq(N, n), object=Sym(prim.name), kind=Sym(shape.kind))
        return n

    # --- the effects ----------------------------------------------------------------------

    def _matte(self, w: Working, seg: Segment, children: list) -> None:
        seg.effect = "matte"
        seg.colour = seg.hit.material.colour
        w.step("scene-matte-unlit", colour=seg.colour, object=Sym(seg.hit.name))

    def _matte_lit(self, w: Working, seg: Segment, children: list) -> None:
        seg.effect = "matte"
        n = seg.normal
        if sign(n.dot(seg.ray.direction)) > 0:
            n = -n
            w.step("scene-normal-flip", eq(N, n))
        w.step("scene-matte-lit", object=Sym(seg.hit.name), count=len(self.scene.lights))
        light_sum = [self.scene.ambient] * 3
        for light in self.scene.lights:
            shadow = self._shadow(w, seg, n, light)
            seg.shadows.append(shadow)
            if shadow.cast and shadow.blocker is None:
                for i in range(3):
                    light_sum[i] += light.colour[i] * light.intensity * shadow.cos
        seg.colour = _mul(seg.hit.material.colour, tuple(simplest(c) for c in light_sum))
        w.step(
            "scene-matte-colour",
            eq(Sym("c"), seg.colour),
            albedo=seg.hit.material.colour,
            ambient=self.scene.ambient,
            cos=COS,
        )

    def _shadow(self, w: Working, seg: Segment, n: Vec3, light: Light) -> ShadowRay:
        to_light = _vec(light.position - seg.point)
        towards = unit(to_light)
        cos = simplest(n.dot(towards))
        lambert = (
            eq(L_, Over(to_light, Norm(to_light)), towards),
            eq(COS, Dot(N, L_), Dot(n, towards), cos),
        )
        if sign(cos) <= 0:
            w.step("scene-light-behind", *lambert, light=Sym(light.name))
            return ShadowRay(light, cos, cast=False)
        self.counts[fx.SHADOW] += 1
        ray = Ray(seg.point, to_light)
        blocker, first = None, None
        rows = []
        for c in self.candidates(ray):
            inside = tuple(s for s in c.ahead if compare(s, 1) < 0)
            rows.append(_row(c, inside, shadow=True))
            if inside:
                s = min(inside, key=lambda v: v.evalf(60))
                if first is None or compare(s, first) < 0:
                    blocker, first = c.primitive, s
        w.step(
            "scene-shadow-ray",
            eq(Sym("S", True), Terms((seg.point, Implicit((sp.Symbol("s"), to_light))))),
            *rows,
            light=Sym(light.name),
            position=light.position,
        )
        if blocker is not None:
            w.step("scene-shadowed", light=Sym(light.name), blocker=Sym(blocker.name), s=first)
            return ShadowRay(light, cos, blocker, first)
        self.counts[fx.LAMBERT] += 1
        w.step("scene-lit", *lambert, light=Sym(light.name), cos=COS)
        return ShadowRay(light, cos)

    def _bounce(self, w: Working, seg: Segment) -> bool:
        """True when another segment may start (the path has bounced fewer than max times)."""
        if seg.depth < self.scene.max_bounces:
            return True
        seg.effect = "max-bounces"
        w.step("scene-max-bounces", max_bounces=self.scene.max_bounces)
        return False

    def _child(self, seg: Segment, direction: Vec3, weight: Colour) -> Segment:
        return Segment(0, seg.index, seg.depth + 1, Ray(seg.point, direction), weight)

    def _mirror(self, w: Working, seg: Segment, children: list) -> None:
        w.step("scene-mirror", object=Sym(seg.hit.name))
        if not self._bounce(w, seg):
            return
        self.counts[fx.REFLECTION] += 1
        seg.effect = "reflection"
        sol = reflect_direction(seg.ray.direction, normal=seg.normal)
        for step in sol.derivation:
            w.step(step.key, *step.lines, **step.values)
        children.append(
            self._child(seg, sol.result.reflected, _mul(seg.weight, seg.hit.material.colour))
        )

    def _glass(self, w: Working, seg: Segment, children: list) -> None:
        mat = seg.hit.material
        w.step("scene-glass", object=Sym(seg.hit.name), ior=mat.ior)
        if not self._bounce(w, seg):
            return
        if sign(seg.normal.dot(seg.ray.direction)) == 0:
            seg.effect = "graze"
            w.step("scene-graze", object=Sym(seg.hit.name))
            children.append(self._child(seg, seg.ray.direction, seg.weight))
            return
        sol = refract(seg.ray.direction, seg.normal, mat.ior)
        for step in sol.derivation:
            w.step(step.key, *step.lines, **step.values)
        r = sol.result
        weight = _mul(seg.weight, mat.colour)
        if r.total_internal_reflection:
            self.counts[fx.TIR] += 1
            seg.effect = "total-internal-reflection"
            children.append(self._child(seg, r.reflected, weight))
            return
        self.counts[fx.REFRACTION] += 1
        seg.effect = "refraction"
        if mat.fresnel is None:
            children.append(self._child(seg, r.refracted, weight))
            return
        self.counts[fx.FRESNEL] += 1
        seg.effect = "fresnel-split"
        fresnel = fresnel_split(r, mat.fresnel)
        split = fresnel.result
        for step in fresnel.derivation:
            w.step(step.key, *step.lines, **step.values)
        seg.fresnel = (split.reflectance, split.transmittance)
        w.step("scene-split", reflected=r.reflected, refracted=r.refracted)
        children.append(self._child(seg, r.reflected, _scale(weight, split.reflectance)))
        children.append(self._child(seg, r.refracted, _scale(weight, split.transmittance)))


def nearest(candidates: list[Candidate]) -> tuple[Primitive, sp.Expr] | None:
    """The object met first ahead of the start (the first listed on an exact tie)."""
    best: tuple[Primitive, sp.Expr] | None = None
    for c in candidates:
        for t in c.ahead:
            if best is None or compare(t, best[1]) < 0:
                best = (c.primitive, t)
    return best


def _row(c: Candidate, inside: tuple = (), shadow: bool = False) -> Listing:
    """One line of the table: name, kind, its crossings (t, or s for a shadow ray), verdict."""
    var = sp.Symbol("s") if shadow else T
    ts = Listing(tuple(eq(var, t) for t in c.crossings)) if c.crossings else Sym("miss")
    if shadow:
        verdict = "in the way" if inside else "not between"
    else:
        verdict = {"ahead": "ahead", "left": "t = 0 only", "behind": "behind"}.get(c.verdict)
    items = [Sym(c.primitive.name), Sym(c.primitive.shape.kind), ts]
    if c.crossings:
        items.append(Sym(verdict))
    return Listing(tuple(items))


def trace_scene(scene: Scene, ray: Ray | None = None, counts: fx.Counts | None = None):
    """Trace ``ray`` (default: the scene's own ray) exactly through ``scene``."""
    ray = ray or scene.ray
    if ray is None:
        raise RaysolveError('the scene has no ray: add ray = "…" or trace a camera pixel')
    return Tracer(scene, counts).trace(ray)


def trace_pixel(scene: Scene, x: int, y: int, size: tuple[int, int], counts=None):
    """Trace exactly the camera's ray through the centre of pixel (x, y) of a w×h picture."""
    if scene.camera is None:
        raise RaysolveError("the scene has no [camera], so it has no pixels")
    w, h = size
    if not (0 <= x < w and 0 <= y < h):
        raise RaysolveError(f"pixel ({x}, {y}) is outside a {w}×{h} picture")
    ray = scene.camera.pixel_ray(x, y, w, h)
    return Tracer(scene, counts).trace(ray)
