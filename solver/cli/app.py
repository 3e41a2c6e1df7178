"""The ``raysolve`` command: one typer app, each command group in its own module."""

from __future__ import annotations

from typing import Annotated

import typer
from typer.core import TyperGroup

from .. import __version__
from . import bench, check, exercise, export, generate, practice, question, solve, trace
from .common import one_line_errors, state

app = typer.Typer(
    name="raysolve",
    help="Solve the ray-tracing problems of the notes exactly, showing every step.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=True,  # raysolve --install-completion (bash, zsh, fish, PowerShell)
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"raysolve {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: Annotated[
        bool | None,
        typer.Option("--version", callback=_version, is_eager=True, help="Print the version."),
    ] = None,
    debug: Annotated[
        bool, typer.Option("--debug", help="Show tracebacks of internal errors.")
    ] = False,
) -> None:
    """raysolve: rays against planes, boxes and spheres, and reflection — exactly, step by step."""
    state["debug"] = debug


solve.register(app)
question.register(app)
app.add_typer(exercise.app, name="exercise")
check.register(app)
generate.register(app)
practice.register(app)
trace.register(app)
bench.register(app)
export.register(app)


#: usage errors in one line, --debug anywhere (a mixin over whatever group class app uses)
app.info.cls = one_line_errors(app.info.cls or TyperGroup)


def _terminate(signum: int, frame: object) -> None:
    """SIGTERM and SIGHUP end the run as Ctrl-C does: by an exception, so every ``finally``
    runs and no temporary file is left behind."""
    raise SystemExit(128 + signum)


def main() -> None:
    """The console script ``raysolve``."""
    import signal

    for name in ("SIGTERM", "SIGHUP"):
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), _terminate)
    app()
