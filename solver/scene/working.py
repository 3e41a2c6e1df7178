"""The working of an exact trace, written from the tracer's records once the path is known.

Segment by segment, depth first (a split's parts in turn): the ray, a table of every object's
crossings (each classified against the segment's start), the nearest hit ahead and any tie,
the normal, then what the material did with the core's own working of it (reflection,
refraction, Fresnel's split) and, for a matte surface, each light's shadow ray. Nothing is
decided here: every fact is the tracer's.
"""

from __future__ import annotations

import sympy as sp

from ..core import Ray, sphere_normal
from ..core.crossings import Crossings, Where
from ..core.derivation import Derivation, Working
from ..core.display import ray_math
from ..core.exact import T, compare, simplest, simplest_vec
from ..core.labels import Label
from ..core.raylines import P
from ..core.shapes import Sphere
from ..core.vector import Vec3
from ..core.working import Applied, Dot, Implicit, Listing, Norm, Over, Sym, Terms, eq
from . import effects as fx
from .tracer import Segment

_SAID = {
    fx.LAMBERT: "Lambert shading",
    fx.SHADOW: "shadow rays",
    fx.TIR: "total internal reflection",
    fx.FRESNEL: "the Fresnel split",
}
N, L_ = Sym("n", vector=True), Sym("L", vector=True)
_TEX = {c: "\\" + c for c in "{}$&#_%"} | {"\\": r"\textbackslash{}", "^": r"\^{}", "~": r"\~{}"}


class Name(Sym):
    """A name from the scene file (the scene's, an object's, a light's): text, printed as it
    is in every style (``week3``, never ``week₃`` as the symbol P0 is P₀)."""

    def _sympystr(self, printer) -> str:
        return self.name

    def _latex(self, printer) -> str:
        return r"\text{" + "".join(_TEX.get(c, c) for c in self.name) + "}"

    def _mathml_presentation(self, printer):
        el = printer.dom.createElement("mtext")
        el.appendChild(printer.dom.createTextNode(self.name))
        return el


def _light_words(name: str) -> dict[str, Name]:
    """A light in a sentence: 'the light lamp', or 'light 1' (its default name, like any that
    starts with the word light, already says what it is)."""
    said = name if name.split(" ", 1)[0].lower() == "light" else f"the light {name}"
    return {"light": Name(said), "Light": Name(said[0].upper() + said[1:])}


COS = Label("cos(theta)", "cos θ", r"\cos\theta")


def verdict(found: Crossings) -> str:
    """An object against a segment: 'miss', 'ahead', 'left' (only t = 0 and behind: the
    surface the segment starts on) or 'behind'."""
    if not found.items:
        return "miss"
    if found.ahead:
        return "ahead"
    return "left" if any(c.where is Where.START for c in found.items) else "behind"


def _row(prim, found: Crossings, shadow: bool = False) -> Listing:
    """One line of the table: name, kind, its crossings (t, or s for a shadow ray), verdict."""
    var = sp.Symbol("s") if shadow else T
    ts = Listing(tuple(eq(var, c.t) for c in found.items)) if found.items else Sym("miss")
    if shadow:
        inside = [c for c in found.ahead if compare(c.t, 1) < 0]
        said = "in the way" if inside else "not between"
    else:
        said = {"ahead": "ahead", "left": "t = 0 only", "behind": "behind"}.get(verdict(found))
    items = [Name(prim.name), Sym(prim.shape.kind), ts]
    if found.items:
        items.append(Sym(said))
    return Listing(tuple(items))


def derivation(scene, ray: Ray, segments: list[Segment], colour, effects, **title) -> Derivation:
    w = Working("scene-trace", scene=Name(scene.name), ray=ray, **title)
    names = tuple(Sym(_SAID.get(e, e)) for e in effects)
    w.step("scene-effects" if effects else "scene-no-effects", effects=names)
    for seg in segments:
        _segment(w, scene, seg)
    w.step("scene-colour", eq(Sym("c"), tuple(colour)), segments=len(segments))
    return w.done()


def _copy(w: Working, solution, skip: tuple[str, ...] = ()) -> None:
    for step in solution.derivation:
        if step.key not in skip:
            w.step(step.key, *step.lines, **step.values)


def _segment(w: Working, scene, seg: Segment) -> None:
    ray = Ray(seg.origin, seg.direction)
    w.step("scene-segment", ray_math(ray), n=seg.index + 1, depth=seg.depth)
    w.step("scene-table", *(_row(p, f) for p, f in seg.candidates))
    if seg.hit is None:
        w.step("scene-leaves", colour=tuple(scene.background))
        return
    prim = seg.hit
    w.step(
        "scene-nearest",
        eq(Applied(P, seg.t), seg.point),
        object=Name(prim.name),
        material=Sym(prim.material.kind),
        t=seg.t,
    )
    ties = [
        p.name
        for p, f in seg.candidates
        if p is not prim and f.next is not None and compare(f.next.t, seg.t) == 0
    ]
    if ties:  # coincident or touching surfaces: say which one the path takes
        w.step("scene-tie", others=Name(", ".join(ties)), object=Name(prim.name), t=seg.t)
    if isinstance(prim.shape, Sphere):
        _copy(w, sphere_normal(prim.shape, seg.point), skip=("normal-on-sphere",))
    elif len(seg.part) > 1 and hasattr(prim.shape, "part_phrase"):  # an edge or a corner
        phrase = prim.shape.part_phrase(seg.part)
        w.step("scene-normal-edge", eq(N, seg.normal), object=Name(prim.name), part=phrase)
    else:
        w.step("scene-normal", eq(N, seg.normal), object=Name(prim.name), kind=Sym(prim.shape.kind))
    getattr(_Effects, prim.material.kind)(w, scene, seg)


class _Effects:
    """The working of what each material did, read from the segment's record."""

    @staticmethod
    def matte(w: Working, scene, seg: Segment) -> None:
        name = Name(seg.hit.name)
        if not seg.shadows:
            w.step("scene-matte-unlit", colour=seg.hit.material.colour, object=name)
            return
        n = -seg.normal if seg.flipped else seg.normal
        if seg.flipped:
            w.step("scene-normal-flip", eq(N, n))
        w.step("scene-matte-lit", object=name, count=len(scene.lights))
        for sh in seg.shadows:
            _shadow(w, seg, n, sh)
        w.step(
            "scene-matte-colour",
            eq(Sym("c"), tuple(simplest(c) for c in seg.colour)),
            albedo=seg.hit.material.colour,
            ambient=scene.ambient,
            cos=COS,
        )

    @staticmethod
    def mirror(w: Working, scene, seg: Segment) -> None:
        if seg.effect == "max-bounces":
            w.step("scene-mirror-end", object=Name(seg.hit.name), max_bounces=scene.max_bounces)
            return
        w.step("scene-mirror", object=Name(seg.hit.name))
        _copy(w, seg.working["reflect"])

    @staticmethod
    def glass(w: Working, scene, seg: Segment) -> None:
        mat = seg.hit.material
        if seg.effect == "max-bounces":
            w.step("scene-glass-end", object=Name(seg.hit.name), max_bounces=scene.max_bounces)
            return
        w.step("scene-glass", object=Name(seg.hit.name), ior=mat.ior)
        if seg.effect == "graze":
            w.step("scene-graze", object=Name(seg.hit.name))
            return
        _copy(w, seg.working["refract"])
        fresnel = seg.working.get("fresnel")
        if fresnel is not None and seg.effect == "fresnel-split":
            _copy(w, fresnel)
            r = seg.working["refract"].result
            w.step("scene-split", reflected=r.reflected, refracted=r.refracted)


def _shadow(w: Working, seg: Segment, n: Vec3, sh) -> None:
    light = _light_words(sh.light.name)
    if sh.at_point:
        w.step("scene-light-at-point", **light)
        return
    to_light = simplest_vec(sh.light.position - seg.point)
    towards = simplest_vec(to_light / to_light.norm())
    lambert = (
        eq(L_, Over(to_light, Norm(to_light)), towards),
        eq(COS, Dot(N, L_), Dot(n, towards), sh.cos),
    )
    if not sh.cast:
        w.step("scene-light-behind", *lambert, **light)
        return
    w.step(
        "scene-shadow-ray",
        eq(Sym("S", True), Terms((seg.point, Implicit((sp.Symbol("s"), to_light))))),
        *(_row(p, f, shadow=True) for p, f in sh.rows),
        light=light["light"],
        position=sh.light.position,
    )
    if sh.blocker is not None:
        w.step("scene-shadowed", light=light["light"], blocker=Name(sh.blocker.name), s=sh.s)
    else:
        w.step("scene-lit", *lambert, light=light["light"], cos=COS)
