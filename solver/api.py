"""Solve a problem given as the text a student types: one entry point for the CLI and library.

A problem is a ray and a shape (any kind of :mod:`solver.registry`), a reflection (a ray off a
shape, or light along a direction off a mirror plane or a given normal), or the normal to a
sphere at a point. ``mode`` chooses the arithmetic: 'exact' (sympy), 'float' (float64) or
'adaptive' (float64 with rigorous bounds, exact only where a decision is too close); the
problem is solved once, in that arithmetic.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from typing import Any

from . import core, parse, problems, record, registry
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
    from .parse.question.option import read_option

    parser = _PARSERS.get(field) or registry.kind(field).read  # a shape added at run time too
    try:
        return read_option(field, text, parser)
    except RaysolveError as err:
        raise InputError(field, err) from err


@record.frozen
class _Form:
    """A problem typed as options: the option that leads it, the options that go with it (all
    of them, or one), another name for one of those (a plane is a mirror), and the kind it
    makes (None: the one shape taken, or the reflection off it)."""

    lead: str
    takes: tuple[str, ...]
    every: bool = False
    alias: tuple[str, str] | None = None  # (an option, the option it stands for)
    kind: str | None = None
    shapes_alone: str | None = None  # the message when only shapes come with the lead


def _forms() -> tuple[_Form, ...]:
    """The forms, tried in this order: the first whose lead option is given is the one asked
    for (made at each call: a shape registered at run time is one a ray goes with)."""
    return (
        _Form("point", ("sphere",), every=True, kind="normal"),
        _Form(
            "direction",
            ("mirror", "normal"),
            alias=("plane", "mirror"),
            kind="reflect",
            shapes_alone="options-off",
        ),
        _Form("ray", (*registry.SHAPES, "mirror")),
    )


_MIRROR = "plane"  # what a ray's --mirror is
_REFLECTIONS = (problems.Family.REFLECT, problems.Family.REFLECT_OFF)


def _option(name: str, labels: Mapping[str, str]) -> str:
    shape = registry.SHAPES.get(name)
    return labels.get(name) or (shape.option if shape else f"--{name}")


def _say(key: str, names: Iterable[str] = (), labels: Mapping[str, str] = {}, **values: str):
    """A sentence about the options (templates/steps-messages.toml): ``given`` lists
    ``names``, ``shapes`` the shapes' options beside --mirror."""
    from .words import _join, message

    listed = _join([_option(n, labels) for n in names])
    shapes = ", ".join(k.option for k in registry.SHAPES.values() if k.name != _MIRROR)
    return message(key, given=listed, shapes=shapes, **values)


def _refuse(key: str, names: Iterable[str] = (), labels: Mapping[str, str] = {}, **values: str):
    """The one-line error of options that do not make a problem."""
    return RaysolveError(_say(key, names, labels, **values))


def _order(given: set[str]) -> list[str]:
    """The options given, in the order the messages name them (the shapes as registered)."""
    known = ("ray", "direction", "mirror", "normal", "point", *registry.SHAPES)
    return [n for n in known if n in given] + sorted(given - set(known))


def kind_of(names: Iterable[str], reflect: bool = False, labels: Mapping[str, str] = {}) -> str:
    """The kind of problem the options ``names`` ask for (ray, sphere, direction …): a shape's
    name, 'reflect-<shape>' (a ray with ``reflect``, or with a mirror), 'reflect' (light along
    a direction off a mirror) or 'normal'. Every option given must be used: options that do not
    go together, or a problem with a part missing, are refused in one line that names them
    (``labels``: an option shown by another name, as --light for the direction)."""
    given = _order(set(names))
    form = next((f for f in _forms() if f.lead in given), None)
    if form is None:
        raise _no_lead(given, reflect)
    takes = [t for t in form.takes if t in given]
    if not takes and form.alias and form.alias[0] in given:
        takes = [form.alias[0]]
    others = [n for n in given if n != form.lead and n not in takes]
    key, lead = f"options-{form.lead}", _option(form.lead, labels)
    if others and form.shapes_alone and not takes and set(others) <= set(registry.SHAPES):
        raise _refuse(form.shapes_alone, labels=labels, shape=others[0])
    if others:
        takes = _say(f"{key}-takes")
        raise _refuse("options-not-with", others, labels, lead=lead, takes=takes)
    if len(takes) < (len(form.takes) if form.every else 1):
        raise _refuse(f"{key}-missing", labels=labels, lead=lead)
    if len(takes) > 1 and not form.every:
        raise _refuse(f"{key}-two", takes, labels, lead=lead)
    if form.kind is not None:
        return form.kind
    shape = takes[0] if takes[0] in registry.SHAPES else _MIRROR
    return f"reflect-{shape}" if reflect or shape != takes[0] else shape


def _no_lead(given: list[str], reflect: bool) -> RaysolveError:
    """Neither a ray, nor a direction, nor a point: what is missing."""
    shapes = [n for n in given if n in registry.SHAPES]
    if given and shapes == given:
        return _refuse("options-ray-needed" if len(shapes) == 1 else "options-ray-one", shapes)
    return _refuse("options-direction-needed" if given or reflect else "options-none")


def problem_of(kind: str, **texts: str | None) -> tuple[str, dict[str, Any]]:
    """(the Solution's kind, the problem as entities) from typed-in text, checked for sense.

    ``kind`` is a shape's name, 'reflect' (off a mirror, or a ray off whichever one shape is
    given), 'reflect-<shape>' or 'normal'. Every text given is used, or the problem is refused
    in one line (:func:`kind_of`) before any text is read."""
    family = problems.of(kind).family
    found = kind_of([k for k, v in texts.items() if v is not None], family in _REFLECTIONS)
    if found != kind and not (
        family is problems.Family.REFLECT and problems.of(found).family in _REFLECTIONS
    ):
        raise _refuse("options-kind", found=found, kind=kind)
    given = {k: read(k, v) for k, v in texts.items() if v is not None}
    family = problems.of(found).family
    if family is problems.Family.REFLECT_OFF and "mirror" in given:  # a mirror plane is a plane
        given[_MIRROR] = given.pop("mirror")
    if family is not problems.Family.REFLECT:
        return found, given
    mirror = given.get("mirror", given.get(_MIRROR))
    direction, normal = core.reflect.checked(given["direction"], given.get("normal"), mirror)
    return found, {"direction": direction, "mirror": mirror, "normal": normal}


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
