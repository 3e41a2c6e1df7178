"""Solve a problem given as the text a student types: one entry point for the CLI and library."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from . import core, parse
from . import notebook as _notebook  # noqa: F401  (Jupyter reprs of a Solution)
from .errors import RaysolveError


class InputError(RaysolveError):
    """A problem with one named input (``--ray``, ``--plane`` …): says which, and what is wrong."""

    def __init__(self, field: str, error: RaysolveError):
        self.field = field
        self.error = error
        super().__init__(f"--{field}: {error}")


_PARSERS: dict[str, Callable[[str], Any]] = {
    "ray": parse.parse_ray,
    "plane": parse.parse_plane,
    "mirror": parse.parse_plane,
    "box": parse.parse_box,
    "sphere": parse.parse_sphere,
    "direction": parse.parse_vector,
    "normal": parse.parse_vector,
    "point": parse.parse_vector,
}


def read(field: str, text: str) -> Any:
    """Parse one input by its field name; errors name the field."""
    try:
        return _PARSERS[field](text)
    except RaysolveError as err:
        raise InputError(field, err) from err


def solve_text(kind: str, **texts: str | None) -> core.Solution:
    """Solve ``kind`` ('plane', 'box', 'sphere', 'reflect', 'normal') from typed-in text."""
    given = {k: read(k, v) for k, v in texts.items() if v is not None}
    if kind == "plane":
        return core.solve_plane(given["ray"], given["plane"])
    if kind == "box":
        return core.solve_box(given["ray"], given["box"])
    if kind == "sphere":
        return core.solve_sphere(given["ray"], given["sphere"])
    if kind == "normal":
        return core.sphere_normal(given["sphere"], given["point"])
    if kind in ("reflect", "reflect-sphere"):
        if "ray" in given and "sphere" in given:
            return core.reflect_off_sphere(given["ray"], given["sphere"])
        if "direction" not in given:
            raise RaysolveError(
                "reflect needs --direction with --mirror or --normal, or --ray with --sphere"
            )
        return core.reflect_direction(
            given["direction"], normal=given.get("normal"), mirror=given.get("mirror")
        )
    raise RaysolveError(f"unknown kind of problem {kind!r}")
