"""What a question gives twice must agree: a start or a direction restated beside the full
ray, a sphere's radius or centre beside its equation, a plane's normal beside its equation (the
normal then orients the plane: the notes' front is the side it points to). A disagreement is
refused, never settled by choosing one — unless it is a misprint of the notes that the
catalogue records (``exercises/*.toml``), which is read with a note."""

from __future__ import annotations

import tomllib
from collections.abc import Iterable
from functools import cache

import sympy as sp

from ...core.entities import Ray
from ...core.shapes.plane import Plane
from ...core.shapes.sphere import Sphere
from ...core.vector import Vec3
from ...resources import exercises_dir
from ..objects import parse_plane, parse_ray, parse_sphere, parse_vector
from .found import Found
from .messages import QuestionError, say

Note = tuple[str, dict[str, object]]
_X, _Y, _Z = sp.symbols("x y z")


def factor(a: Vec3, b: Vec3) -> sp.Expr | None:
    """k with a = k·b (b not zero), or None when a is not a multiple of b."""
    i = next(i for i in range(3) if b[i] != 0)
    k = sp.simplify(a[i] / b[i])
    if any(sp.simplify(a[j] - k * b[j]) != 0 for j in range(3)) or k == 0:
        return None
    return k


def shown(f: Found) -> str:
    """A piece as the question wrote it, with its label: 'v = (1, 1, 1)'."""
    label = f.piece.label if f.piece is not None else ""
    return f"{label} = {f.source}" if label else f.source


def restated_ray(ray: Ray, text: str, again: Iterable[Found]) -> tuple[Note, ...]:
    """A start or direction restated beside the ray ``text`` must be its own (a direction may
    be a positive multiple of it); the notes' recorded misprints are read with a note."""
    notes: list[Note] = []
    for f in again:
        v = f.value
        assert isinstance(v, Vec3)
        if f.role == "origin" and v != ray.origin:
            raise QuestionError(say("ray-twice", part="start", ray=text, given=shown(f)))
        if f.role == "direction":
            k = factor(v, ray.direction)
            if k is not None and k > 0:
                continue
            if (ray, v) in _misprints():
                notes.append(("misprint", {"printed": shown(f), "direction": ray.direction}))
                continue
            raise QuestionError(say("ray-twice", part="direction", ray=text, given=shown(f)))
    return tuple(notes)


@cache
def _misprints() -> frozenset[tuple[Ray, Vec3]]:
    """(ray, direction the notes print for it) for each erratum of a ray's direction."""
    out = set()
    for path in sorted(exercises_dir().glob("*.toml")):
        data = tomllib.loads(path.read_text("utf-8"))
        for erratum in data.get("errata", []):
            if erratum.get("field") == "direction" and "ray" in data.get("input", {}):
                printed = parse_vector(erratum["printed"].split("=")[-1])
                out.add((parse_ray(data["input"]["ray"]), printed))
    return frozenset(out)


def restated_sphere(sphere: Sphere, text: str, radius: Found | None, centre: Found | None) -> None:
    """A sphere's equation beside its radius or its centre in words: they must be one sphere."""
    if radius is not None and centre is not None:
        worded = parse_sphere(f"centre {centre.text} radius {radius.text}")
        if worded != sphere:
            values = {"sphere": text, "radius": radius.text, "centre": centre.source}
            raise QuestionError(say("disagree", **values))
    elif radius is not None:
        if sp.simplify(sphere.r2 - radius.value**2) != 0:  # type: ignore[operator]
            raise QuestionError(say("disagree-radius", sphere=text, radius=radius.text))
    elif centre is not None and centre.value != sphere.centre:
        raise QuestionError(say("disagree-centre", sphere=text, centre=centre.source))


#: the words before an equation that restate the one before it: '(i.e. z = −4)', 'that is …'
RESTATES = frozenset({("i", "e"), ("ie",), ("that", "is"), ("or", "equivalently")})
RESTATES |= {("equivalently",), ("i", "e", "the", "plane"), ("that", "is", "the", "plane")}


def restated_plane(first: Plane, text: str, again: Plane, again_text: str) -> Note:
    """The plane written again ('z + 4 = 0 (i.e. z = −4)'): one plane, said in a note; two
    different planes are refused, never settled by choosing one."""
    k = factor(again.normal, first.normal)
    d1, d2 = first.rhs - first.constant, again.rhs - again.constant
    if k is None or sp.simplify(d2 - k * d1) != 0:
        raise QuestionError(say("disagree-plane", plane=text, again=again_text))
    return ("restated-plane", {"plane": text, "again": again_text})


def oriented(plane: Plane, text: str, normal: Found) -> tuple[str, Plane, tuple[Note, ...]]:
    """The plane ``text`` written so that its normal is the one the question gives: z = 0 with
    normal (0, 0, −1) is −z = 0. A normal that is not normal to the plane is refused."""
    n = normal.value
    assert isinstance(n, Vec3)
    k = factor(n, plane.normal)
    if k is None:
        raise QuestionError(
            say("not-normal", normal=shown(normal), plane=text, normals=_bracket(plane.normal))
        )
    if k == 1:
        return text, plane, ()
    lhs = sp.expand(k * (plane.normal.dot(Vec3(_X, _Y, _Z)) + plane.constant))
    written = f"{sp.sstr(lhs)} = {sp.sstr(sp.expand(k * plane.rhs))}"
    value = parse_plane(written)
    return written, value, (("oriented", {"normal": n, "plane": text, "oriented": value}),)


def _bracket(v: Vec3) -> str:
    return "(" + ", ".join(sp.sstr(c) for c in v) + ")"
