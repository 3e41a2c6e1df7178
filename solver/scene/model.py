"""A scene as exact values: primitives (a shape and a material), point lights, a ray, a camera."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from ..core import Ray
from ..core.exact import simplest
from ..core.exact import unit_vec as unit
from ..core.vector import Vec3

Colour = tuple[sp.Expr, sp.Expr, sp.Expr]
WHITE: Colour = (sp.Integer(1), sp.Integer(1), sp.Integer(1))
BLACK: Colour = (sp.Integer(0), sp.Integer(0), sp.Integer(0))
MATERIAL_KINDS = ("matte", "mirror", "glass")
FRESNEL_METHODS = ("schlick", "fresnel")


@dataclass(frozen=True)
class Material:
    """``matte`` ends a path (lit by the lights, if any); ``mirror`` reflects; ``glass`` refracts
    with index ``ior`` and, with ``fresnel`` ('schlick' or 'fresnel'), also splits off a
    reflected part. ``colour`` is a matte surface's albedo, a mirror's or glass's tint."""

    kind: str
    name: str = ""
    colour: Colour = WHITE
    ior: sp.Expr | None = None
    fresnel: str | None = None


@dataclass(frozen=True)
class Primitive:
    """A named shape with its material; ``line`` is where the file defines it."""

    name: str
    shape: Any  # a shape of solver.core.shapes
    material: Material
    line: int = 0


@dataclass(frozen=True)
class Light:
    """A point light: ``colour`` × ``intensity``, the same at any distance (no fall-off)."""

    name: str
    position: Vec3
    colour: Colour = WHITE
    intensity: sp.Expr = sp.Integer(1)
    line: int = 0


@dataclass(frozen=True)
class Camera:
    """A pinhole at ``eye`` looking at ``look_at``; the image plane one unit ahead is ``width``
    wide, so each pixel's ray is exact: eye + t(f + sx·r + sy·u) with rational sx, sy."""

    eye: Vec3
    look_at: Vec3
    up: Vec3
    width: sp.Expr

    def basis(self) -> tuple[Vec3, Vec3, Vec3]:
        """Unit forward f, right r = f × up and true up u = r × f."""
        f = unit(self.look_at - self.eye)
        r = unit(f.cross(self.up))
        u = Vec3(*(simplest(c) for c in r.cross(f)))
        return f, r, u

    def offsets(self, x: int, y: int, w: int, h: int) -> tuple[sp.Expr, sp.Expr]:
        """(sx, sy) of the centre of pixel (x, y), x to the right and y down from the top left."""
        half = sp.Rational(1, 2)
        height = self.width * sp.Rational(h, w)
        sx = self.width * (sp.Rational(2 * x + 1, 2 * w) - half)
        sy = height * (half - sp.Rational(2 * y + 1, 2 * h))
        return sx, sy

    def pixel_ray(self, x: int, y: int, w: int, h: int) -> Ray:
        f, r, u = self.basis()
        sx, sy = self.offsets(x, y, w, h)
        d = Vec3(*(simplest(a + sx * b + sy * c) for a, b, c in zip(f, r, u, strict=True)))
        return Ray(self.eye, d)


@dataclass(frozen=True)
class Scene:
    """Everything a trace or a picture needs, exact; ``source`` is the file it came from."""

    primitives: tuple[Primitive, ...]
    lights: tuple[Light, ...] = ()
    ray: Ray | None = None
    camera: Camera | None = None
    max_bounces: int = 4
    background: Colour = BLACK
    ambient: sp.Expr = sp.Rational(1, 10)
    size: tuple[int, int] = (320, 240)
    name: str = "scene"
    source: str = ""
    materials: dict[str, Material] = field(default_factory=dict, compare=False)

    def material_kinds(self) -> set[str]:
        return {p.material.kind for p in self.primitives}
