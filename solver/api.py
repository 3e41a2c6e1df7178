"""Solve a problem given as the text a student types: one entry point for the CLI and library.

A problem is a ray and a shape (any kind of :mod:`solver.registry`), a reflection (a ray off a
shape, or light along a direction off a mirror plane or a given normal), or the normal to a
sphere at a point. ``mode`` chooses the arithmetic: 'exact' (sympy), 'float' (float64) or
'adaptive' (float64 with rigorous bounds, exact only where a decision is too close); the
problem is solved once, in that arithmetic.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from . import core, parse, problems, registry
from .errors import RaysolveError
from .problems import solve_exact


class InputError(RaysolveError):
    """A problem with one named input (``--ray``, ``--plane`` …): says which, and what is wrong."""

    def __init__(self, field: str, error: RaysolveError):
        self.field = field
        self.error = error
        super().__init__(f"--{field}: {error}")


_PARSERS: dict[str, Callable[[str], Any]] = {
    "ray": parse.parse_ray,
    "mirror": parse.parse_plane,
    "direction": parse.parse_vector,
    "normal": parse.parse_vector,
    "point": parse.parse_vector,
    **{name: k.read for name, k in registry.SHAPES.items()},
}


def read(field: str, text: str) -> Any:
    """Parse one input by its field name; errors name the field."""
    parser = _PARSERS.get(field) or registry.kind(field).read  # a shape added at run time too
    try:
        return parser(text)
    except RaysolveError as err:
        raise InputError(field, err) from err


def problem_of(kind: str, **texts: str | None) -> tuple[str, dict[str, Any]]:
    """(the Solution's kind, the problem as entities) from typed-in text, checked for sense.

    ``kind`` is a shape's name, 'reflect' (off a mirror, or a ray off whichever one shape is
    given) or 'normal'."""
    given = {k: read(k, v) for k, v in texts.items() if v is not None}
    family = problems.of(kind).family
    if family is problems.Family.SHAPE:
        return kind, {"ray": given["ray"], kind: given[kind]}
    if family is problems.Family.NORMAL:
        return kind, {"sphere": given["sphere"], "point": given["point"]}
    shapes = [k for k in registry.SHAPES if k in given]
    if "ray" in given and "mirror" in given and not shapes:  # a mirror plane is a plane
        shapes, given = ["plane"], {**given, "plane": given.pop("mirror")}
    if "ray" in given and len(shapes) == 1:
        return f"reflect-{shapes[0]}", {"ray": given["ray"], shapes[0]: given[shapes[0]]}
    if "direction" not in given:
        raise RaysolveError(
            "reflect needs --direction with --mirror or --normal, or --ray with one shape "
            "(--mirror, --sphere, --box …)"
        )
    direction, normal = core.reflect.checked(
        given["direction"], given.get("normal"), given.get("mirror")
    )
    return "reflect", {"direction": direction, "mirror": given.get("mirror"), "normal": normal}


def solve(kind: str, problem: dict[str, Any], mode: str = "exact") -> core.Solution:
    """Solve a problem of ``kind`` (entities, as in ``Solution.problem``) in ``mode``."""
    if mode == "exact":
        return solve_exact(kind, problem)
    from .modes import solve_in_mode

    return solve_in_mode(kind, problem, mode)


def solve_text(kind: str, mode: str = "exact", **texts: str | None) -> core.Solution:
    """Solve ``kind`` (a shape's name, 'reflect' or 'normal') from typed-in text, in ``mode``."""
    return solve(*problem_of(kind, **texts), mode=mode)


def __getattr__(name: str) -> Any:
    """``Tutor`` (a tutoring session, :class:`solver.tutor.Tutor`), found through the package
    (``solver.Tutor``, imported on first use): the tutor imports the checker, which imports this
    module, so this module names it rather than importing it."""
    if name == "Tutor":
        import sys

        return getattr(sys.modules[__package__], name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
