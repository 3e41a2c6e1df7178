"""The solving commands: each parses its inputs, calls the engine, and hands the solution on.

No maths here. Every command takes the same output options (``with_output``, in options.py).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated

import typer

from ..errors import RaysolveError
from .common import friendly
from .options import Output, finish, in_mode, with_output

if TYPE_CHECKING:
    from ..core.results import Solution


def solve_text(kind: str, **texts: str | None) -> Solution:
    """The API's solve_text, imported when a command runs (so that --help needs no sympy)."""
    from ..api import solve_text as solve

    return solve(kind, **texts)


EXAMPLES = {
    "plane": "Example: raysolve plane --ray '(1, 0, 0) + t(1, 0, -2)' --plane 'x + 2y - z - 3 = 0'",
    "box": "Example: raysolve box --ray '(9, 0, 0) + t(-1, 0.5, -0.5)' "
    "--box 'x=0, x=5, y=0, y=4, z=0, z=-2'",
    "sphere": "Example: raysolve sphere --ray '(-3, 0, 0) + t(1, 1, 0)' "
    "--sphere 'x^2 + y^2 + z^2 = 5' --check '(-2, 1, 0), (-1, 2, 0)'",
    "reflect": "Examples: raysolve reflect --direction '(1/√6, 1/√6, 2/√6)' --mirror 'y = 4' ; "
    "raysolve reflect --ray '(5, 1, 1) + t(-1, -1, -1)' --sphere 'x^2 + y^2 + z^2 = 16'",
    "normal": "Example: raysolve normal --sphere 'x^2 + y^2 + z^2 = 25' --point '(0, 3, 4)'",
}

RayOpt = Annotated[str, typer.Option("--ray", help="The ray, e.g. '(1, 0, 0) + t(1, 0, -2)'.")]
SphereOpt = Annotated[str, typer.Option("--sphere", help="e.g. 'x^2 + y^2 + z^2 = 16'.")]
PlaneOpt = Annotated[str, typer.Option("--plane", help="e.g. 'x + 2y - z - 3 = 0', 'z = 0'.")]
BoxOpt = Annotated[
    str, typer.Option("--box", help="'x=0, x=5, y=0, y=4, z=0, z=-2' or '(0,0,0) to (1,1,1)'.")
]


def register(app: typer.Typer) -> None:
    @app.command(epilog=EXAMPLES["plane"])
    @friendly
    @with_output()
    def plane(ray: RayOpt, plane: PlaneOpt, out: Output) -> None:
        """Where a ray meets a plane, and whether it hits the front or the back (§1.1)."""
        finish(in_mode(solve_text("plane", ray=ray, plane=plane), out.mode), out)

    @app.command(epilog=EXAMPLES["box"])
    @friendly
    @with_output()
    def box(ray: RayOpt, box: BoxOpt, out: Output) -> None:
        """Which faces of an axis-aligned box a ray crosses: entry and exit (§1.2)."""
        finish(in_mode(solve_text("box", ray=ray, box=box), out.mode), out)

    @app.command(epilog=EXAMPLES["sphere"])
    @friendly
    @with_output()
    def sphere(ray: RayOpt, sphere: SphereOpt, out: Output) -> None:
        """Every point where a ray meets a sphere, and which it meets first (§1.3)."""
        finish(in_mode(solve_text("sphere", ray=ray, sphere=sphere), out.mode), out)

    @app.command(epilog=EXAMPLES["reflect"])
    @friendly
    @with_output()
    def reflect(
        out: Output,
        direction: Annotated[
            str | None, typer.Option("--direction", help="Direction the light travels, v.")
        ] = None,
        mirror: Annotated[str | None, typer.Option("--mirror", help="The mirror plane.")] = None,
        normal: Annotated[str | None, typer.Option("--normal", help="The mirror's normal.")] = None,
        ray: Annotated[
            str | None, typer.Option("--ray", help="A ray to reflect off --sphere.")
        ] = None,
        sphere: Annotated[str | None, typer.Option("--sphere", help="A mirror sphere.")] = None,
    ) -> None:
        """Reflect light off a mirror plane, or off a sphere where a ray first hits it (§1.4)."""
        finish(in_mode(_reflect(direction, mirror, normal, ray, sphere), out.mode), out)

    @app.command(epilog=EXAMPLES["normal"])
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


def _reflect(direction, mirror, normal, ray, sphere) -> Solution:
    """Check which form of reflect was asked for; conflicting options get a clear message."""
    if ray is not None or sphere is not None:
        if ray is None or sphere is None or direction or mirror or normal:
            raise RaysolveError(
                "off a sphere, give --ray and --sphere (and no --direction, --mirror or --normal)"
            )
        return solve_text("reflect", ray=ray, sphere=sphere)
    if direction is None:
        raise RaysolveError("give --direction with --mirror or --normal (or --ray with --sphere)")
    if mirror is not None and normal is not None:
        raise RaysolveError("give the mirror as --mirror PLANE or as --normal VECTOR, not both")
    if mirror is None and normal is None:
        raise RaysolveError("give the mirror as --mirror PLANE or as --normal VECTOR")
    return solve_text("reflect", direction=direction, mirror=mirror, normal=normal)
