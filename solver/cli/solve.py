"""The solving commands: one per kind of shape in the registry, then reflect and normal.

Each parses its inputs, calls the engine in the mode asked for, and hands the solution on. No
maths here. Every command takes the same output options (``with_output``, in options.py).
"""

from __future__ import annotations

import inspect
from typing import TYPE_CHECKING, Annotated

import typer

from ..errors import RaysolveError
from ..registry import SHAPES, Kind
from .common import friendly
from .options import Output, finish, with_output

if TYPE_CHECKING:
    from ..core.results import Solution


def solve_text(kind: str, **texts: str | None) -> Solution:
    """The API's solve_text, imported when a command runs (so that --help needs no sympy)."""
    from ..api import solve_text as solve

    return solve(kind, **texts)


RayOpt = Annotated[str, typer.Option("--ray", help="The ray, e.g. '(1, 0, 0) + t(1, 0, -2)'.")]
SphereOpt = Annotated[str, typer.Option("--sphere", help="e.g. 'x^2 + y^2 + z^2 = 16'.")]
REFLECT_EXAMPLE = (
    "Examples: raysolve reflect --direction '(1/√6, 1/√6, 2/√6)' --mirror 'y = 4' ; "
    "raysolve reflect --ray '(5, 1, 1) + t(-1, -1, -1)' --sphere 'x^2 + y^2 + z^2 = 16' ; "
    "raysolve reflect --ray '(1, 0, 0) + t(1, 0, -2)' --mirror 'x + 2y - z - 3 = 0'"
)
NORMAL_EXAMPLE = "Example: raysolve normal --sphere 'x^2 + y^2 + z^2 = 25' --point '(0, 3, 4)'"


def _example(k: Kind) -> str:
    return f"Example: raysolve {k.name} --ray '{k.ray}' {k.option} '{k.example}'"


def _shape_command(app: typer.Typer, k: Kind) -> None:
    """``raysolve <shape> --ray RAY --<shape> SHAPE``, built from the shape's registry line."""

    def command(ray: RayOpt, shape: str, out: Output) -> None:
        finish(solve_text(k.name, mode=out.mode.value, ray=ray, **{k.name: shape}), out)

    option = Annotated[str, typer.Option(k.option, help=f"e.g. '{k.example}'.")]
    sig = inspect.signature(command)
    params = [
        p.replace(annotation=option) if p.name == "shape" else p for p in sig.parameters.values()
    ]
    command.__signature__ = sig.replace(parameters=params)  # type: ignore[attr-defined]
    command.__annotations__ = {**command.__annotations__, "shape": option}
    command.__doc__ = f"{k.summary}{f' ({k.section})' if k.section else ''}."
    command.__name__ = k.name
    app.command(name=k.name, epilog=_example(k))(friendly(with_output()(command)))


def register(app: typer.Typer) -> None:
    for k in SHAPES.values():
        _shape_command(app, k)

    _reflect_command(app)

    @app.command(epilog=NORMAL_EXAMPLE)
    @friendly
    @with_output(modes=False)
    def normal(
        sphere: SphereOpt,
        point: Annotated[str, typer.Option("--point", help="A point on the sphere.")],
        out: Output,
    ) -> None:
        """The normal and unit normal to a sphere at a point of it (§1.4, the remark).

        Always exact: the normal is (P − C)/r, with no decision for floats to get wrong.
        """
        finish(solve_text("normal", sphere=sphere, point=point), out)


def _reflect_command(app: typer.Typer) -> None:
    """``raysolve reflect``: a direction off a mirror plane, or a ray off any registered shape
    (an option per shape of the registry when it is built, as the shape commands are: every
    registered shape is a mirror, a plane also as --mirror)."""

    def reflect(
        out: Output,
        direction: Annotated[
            str | None, typer.Option("--direction", help="Direction the light travels, v.")
        ] = None,
        mirror: Annotated[str | None, typer.Option("--mirror", help="The mirror plane.")] = None,
        normal: Annotated[str | None, typer.Option("--normal", help="The mirror's normal.")] = None,
        ray: Annotated[
            str | None, typer.Option("--ray", help="A ray to reflect off the one mirror given.")
        ] = None,
        light: Annotated[
            str | None,
            typer.Option("--light", help="The notes' L, towards the light (it travels along -L)."),
        ] = None,
        **shapes: str | None,
    ) -> None:
        """Reflect light off a mirror (§1.4): a direction, or a ray where it first hits.

        A direction off a mirror plane (--direction with --mirror or --normal), or a ray off a
        mirror plane or any other shape (--ray with --mirror, --sphere, --box, …)."""
        if light is not None:
            if direction is not None:
                raise RaysolveError("give the light as --direction v or as --light L, not both")
            direction = _travelling(light)
        labels = {"direction": "--light"} if light is not None else {}
        finish(_reflect(direction, mirror, normal, ray, shapes, out.mode.value, labels), out)

    sig = inspect.signature(reflect)
    params = [p for p in sig.parameters.values() if p.kind is not p.VAR_KEYWORD]
    for k in SHAPES.values():
        option = Annotated[
            str | None, typer.Option(k.option, help=f"A mirror {k.name}, e.g. '{k.example}'.")
        ]
        params.append(
            inspect.Parameter(
                k.name, inspect.Parameter.KEYWORD_ONLY, default=None, annotation=option
            )
        )
        reflect.__annotations__[k.name] = option
    reflect.__signature__ = sig.replace(parameters=params)  # type: ignore[attr-defined]
    app.command(epilog=REFLECT_EXAMPLE)(friendly(with_output()(reflect)))


def _travelling(light: str) -> str:
    """--light L (towards the light) as the direction the light travels, v = −L."""
    from ..api import InputError
    from ..parse.light import travelling

    try:
        return travelling(light)
    except RaysolveError as err:
        raise InputError("light", err) from err


def _reflect(direction, mirror, normal, ray, shapes: dict, mode: str, labels: dict) -> Solution:
    """The form of reflect asked for (solver.api.kind_of): every option given is used, or the
    options that do not go together are named in one line."""
    from ..api import kind_of

    texts = {"direction": direction, "mirror": mirror, "normal": normal, "ray": ray, **shapes}
    texts = {name: text for name, text in texts.items() if text is not None}
    kind = kind_of(texts, reflect=True, labels=labels)
    return solve_text(kind, mode=mode, **texts)
