"""The ``raysolve`` typer app: one group, each command group in its own module.

Start-up matters (issues 14 and 24): the command modules import no sympy at import time, a
command's module is imported only when that command runs or the help lists it (:data:`HOMES`),
and its typer function becomes a click command only when it is run or its help is shown
(:class:`_LazyCommands`), so ``raysolve plane …`` neither loads nor builds the others. The console
script itself is :func:`solver.cli.app.main`, which loads this module only when it needs typer.
"""

from __future__ import annotations

import inspect
from collections.abc import Iterator, MutableMapping
from typing import Annotated, Any

import typer
import typer.core
import typer.main
from typer.core import TyperGroup

from .. import __version__
from ..record import frozen
from ..registry import SHAPES
from .common import one_line_errors, state

#: the top-level commands in the order of the help's list (typer's: the commands, then the
#: groups), each with the module of this package that registers it: a run imports only its
#: command's module, the help's list all of them (``tests/test_cli_lazy.py`` holds this table
#: to what the modules register)
HOMES: dict[str, str] = {
    **{name: "solve" for name in SHAPES},
    "reflect": "solve",
    "normal": "solve",
    "solve": "question",
    "check": "check",
    "generate": "generate",
    "practice": "practice",
    "trace": "trace",
    "render": "trace",
    "bench": "bench",
    "tutor": "tutor",
    "exercise": "exercise",
    "export": "export",
}

_registries: dict[str, typer.Typer] = {}


def _load(module: str) -> Any:
    """The command module named ``module`` (plain imports: nothing here imports by name)."""
    if module == "solve":
        from . import solve as found
    elif module == "question":
        from . import question as found
    elif module == "check":
        from . import check as found
    elif module == "generate":
        from . import generate as found
    elif module == "practice":
        from . import practice as found
    elif module == "trace":
        from . import trace as found
    elif module == "bench":
        from . import bench as found
    elif module == "tutor":
        from . import tutor as found
    elif module == "exercise":
        from . import exercise as found
    elif module == "export":
        from . import export as found
    else:
        raise KeyError(module)
    return found


def registered(module: str) -> typer.Typer:
    """The typer app holding what ``module`` registers (imported on first use)."""
    if module not in _registries:
        found = _load(module)
        made = typer.Typer()
        if module == "exercise":
            made.add_typer(found.app, name="exercise")
        else:
            found.register(made)
        _registries[module] = made
    return _registries[module]


def _name(info: Any) -> str:
    if isinstance(info, typer.models.TyperInfo):
        return info.name
    return info.name or typer.main.get_command_name(info.callback.__name__)


def _info(name: str) -> Any:
    """The typer registration of the top-level command ``name`` (KeyError if there is none)."""
    made = registered(HOMES[name])
    for info in [*made.registered_commands, *made.registered_groups]:
        if _name(info) == name:
            return info
    raise KeyError(name)


@frozen
class _Summary:
    """What the top-level help lists of a command, read from its typer registration.

    These are the attributes typer's commands panel reads (name, help, short help, hidden,
    deprecated, panel), with the values typer would give the converted command.
    """

    name: str
    help: str | None
    short_help: str | None
    hidden: bool
    deprecated: bool | str
    rich_help_panel: str | None


class _LazyCommands(MutableMapping[str, Any]):
    """The top-level commands by name, each converted from typer to click on first lookup.

    Converting all fourteen (reading every signature and its annotations) took about a tenth
    of ``import sympy`` on every run; a run needs one. Iterating gives the names in the order
    they were registered without converting anything.
    """

    def __init__(self, markup_mode: Any) -> None:
        self._made: dict[str, Any] = {}
        self._markup = markup_mode
        self._todo: dict[str, Any] = dict.fromkeys(HOMES)  # a name's registration, once read

    def _registration(self, name: str) -> Any:
        if self._todo[name] is None:  # KeyError for an unknown command, as a dict would
            self._todo[name] = _info(name)
        return self._todo[name]

    def __getitem__(self, name: str) -> Any:
        if name not in self._made:
            self._made[name] = self._convert(self._registration(name))
        return self._made[name]

    def summary(self, name: str) -> Any:
        """The command if it is already made, else its :class:`_Summary` (nothing converted)."""
        if name in self._made:
            return self._made[name]
        info = self._registration(name)
        if isinstance(info, typer.models.TyperInfo):
            solved = typer.main.solve_typer_info_defaults(info)
            return _Summary(
                name,
                solved.help,
                solved.short_help,
                solved.hidden,
                solved.deprecated,
                solved.rich_help_panel,
            )
        use_help = info.help
        use_help = inspect.getdoc(info.callback) if use_help is None else inspect.cleandoc(use_help)
        return _Summary(
            name, use_help, info.short_help, info.hidden, info.deprecated, info.rich_help_panel
        )

    def _convert(self, info: Any) -> Any:
        short = app.pretty_exceptions_short
        if isinstance(info, typer.models.TyperInfo):
            return _rewrapped(
                typer.main.get_group_from_info(
                    info,
                    pretty_exceptions_short=short,
                    suggest_commands=app.suggest_commands,
                    rich_markup_mode=self._markup,
                )
            )
        return _rewrapped(
            typer.main.get_command_from_info(
                info, pretty_exceptions_short=short, rich_markup_mode=self._markup
            )
        )

    def __setitem__(self, name: str, command: Any) -> None:
        self._todo.setdefault(name, command)
        self._made[name] = command

    def __delitem__(self, name: str) -> None:
        del self._todo[name]
        self._made.pop(name, None)

    def __contains__(self, name: object) -> bool:
        return name in self._todo  # the mixin's would convert the command to find out

    def __iter__(self) -> Iterator[str]:
        return iter(self._todo)

    def __len__(self) -> int:
        return len(self._todo)


def _rewrapped(command: Any) -> Any:
    """``command`` (and a group's commands) with each paragraph of its help one line, as the
    help's first paragraph is: typer keeps the later paragraphs' line breaks, and the docstring's
    were printed where the source broke its lines ('in any\n valid\n order')."""
    if command.help:
        paragraphs = command.help.split("\n\n")
        command.help = "\n\n".join(
            p if p.startswith("\b") else " ".join(p.split("\n")) for p in paragraphs
        )
    for sub in getattr(command, "commands", {}).values():
        _rewrapped(sub)
    return command


class _LazyGroup(TyperGroup):
    """The top-level group, whose commands are a :class:`_LazyCommands`."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.commands = _LazyCommands(kwargs.get("rich_markup_mode"))

    _listing = False

    def list_commands(self, ctx: Any) -> list[str]:
        return list(self.commands)  # names only: TyperGroup's would convert every command

    def get_command(self, ctx: Any, cmd_name: str) -> Any:
        if self._listing and cmd_name in self.commands:
            return self.commands.summary(cmd_name)
        return super().get_command(ctx, cmd_name)

    def format_help(self, ctx: Any, formatter: Any) -> None:
        """The help, whose command list reads each command's one-line help from its
        registration instead of converting all of them to click (a tenth of ``import sympy``);
        click's own formatter (``TYPER_USE_RICH=0``) asks the commands for more, so it gets
        them converted."""
        self._listing = typer.core.HAS_RICH
        try:
            super().format_help(ctx, formatter)
        finally:
            self._listing = False


app = typer.Typer(
    name="raysolve",
    help="Solve the ray-tracing problems of the notes exactly, showing every step.",
    no_args_is_help=True,
    pretty_exceptions_enable=False,
    add_completion=True,  # raysolve --install-completion (bash, zsh, fish, PowerShell)
    cls=_LazyGroup,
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


#: usage errors in one line, --debug anywhere (a mixin over whatever group class app uses)
app.info.cls = one_line_errors(app.info.cls or TyperGroup)
