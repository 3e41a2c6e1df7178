"""``--help`` without typer (issue 24): typer's help, recorded once, replayed with rich.

Typer's help is a few rich renderables (the usage, the text, a panel of options, one of
commands, the example) that typer builds from the commands' registrations and prints on a
console of its own. Building them needs typer and every command module loaded, about a third
of ``import sympy``. :func:`record` (``python -m solver.cli.helpmodel``) runs typer's help of
every command once and stores exactly what it printed — every renderable with its attributes,
and the console typer made — in ``help.jsonl`` (a line of what the help was made from, then
a line for each command, so that a run decodes one); :func:`show` prints the same renderables on the
same kind of console with rich alone, so the layout at any width, the colours and the
wrapping are rich's own, as typer's are. Only the usage line is made at run time (it names
the program as it was run), as click makes it.

The stored help is used only where it is certainly what typer would print; otherwise typer
answers as before:

- the command line is exactly ``--help``, ``COMMAND --help`` or ``GROUP COMMAND --help``;
- the source files the help was made from (every ``solver`` module loaded while recording)
  are byte for byte those of this copy (their CRC-32), and typer and rich are the versions it
  was recorded with — so an edited help text, or another typer, is never shown stale;
- none of the environment variables typer's console reads at import is set, and click would
  not wrap the usage line (a terminal under 50-odd columns for the longest commands).

``tests/test_help_fast.py`` holds it to typer's own output, for every command, at several
widths, in colour and without, and checks that the stored file is the current recording.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import sys
import zlib
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
SOLVER = HERE.parent
MODEL = HERE / "help.jsonl"

#: what typer reads from the environment for its help when it is imported (typer.core,
#: typer.rich_utils): with any of them set, typer answers
TYPER_ENV = (
    "TYPER_USE_RICH",
    "TERMINAL_WIDTH",
    "GITHUB_ACTIONS",
    "FORCE_COLOR",
    "PY_COLORS",
    "_TYPER_FORCE_DISABLE_TERMINAL",
)
#: the program name help is recorded under, replaced in the usage line at run time
PROG = "raysolve"


# ----- rich objects as JSON ---------------------------------------------------------------------


def rich_classes() -> dict[str, type]:
    """The classes typer's help is made of, by name: all the decoder will build."""
    from rich.align import Align
    from rich.box import Box
    from rich.columns import Columns
    from rich.console import Group
    from rich.padding import Padding
    from rich.panel import Panel
    from rich.table import Column, Row, Table
    from rich.text import Span, Text

    return {
        c.__name__: c for c in (Align, Box, Columns, Group, Padding, Panel, Column, Row, Table)
    } | {"Span": Span, "Text": Text}


def _state(obj: Any) -> dict[str, Any]:
    state = dict(getattr(obj, "__dict__", {}))
    for cls in type(obj).__mro__:
        for slot in getattr(cls, "__slots__", ()):
            if slot not in state and hasattr(obj, slot):
                state[slot] = getattr(obj, slot)
    return state


def encode(obj: Any, classes: dict[str, type]) -> Any:
    """``obj`` (rich renderables, their parts, plain values) as JSON values."""
    if obj is None or type(obj) in (bool, int, float, str):
        return obj
    kind = type(obj)
    if kind is list:
        return [encode(x, classes) for x in obj]
    if kind is tuple:
        return {"()": [encode(x, classes) for x in obj]}
    if kind is dict:
        return {"{}": [[encode(k, classes), encode(v, classes)] for k, v in obj.items()]}
    if classes.get(kind.__name__) is not kind:
        raise TypeError(f"typer's help holds a {kind.__module__}.{kind.__qualname__}")
    if issubclass(kind, tuple):
        return {"@": kind.__name__, "()": [encode(x, classes) for x in obj]}
    return {"@": kind.__name__, "=": {k: encode(v, classes) for k, v in _state(obj).items()}}


def decode(data: Any, classes: dict[str, type]) -> Any:
    """The objects :func:`encode` was given, rebuilt attribute by attribute."""
    if isinstance(data, list):
        return [decode(x, classes) for x in data]
    if not isinstance(data, dict):
        return data
    if "{}" in data:
        return {decode(k, classes): decode(v, classes) for k, v in data["{}"]}
    if "@" not in data:
        return tuple(decode(x, classes) for x in data["()"])
    cls = classes[data["@"]]
    if "()" in data:
        return cls(*(decode(x, classes) for x in data["()"]))
    obj = object.__new__(cls)
    for name, value in data["="].items():
        object.__setattr__(obj, name, decode(value, classes))
    return obj


# ----- what this copy is -------------------------------------------------------------------------


def _crc(rel: str) -> int | None:
    try:
        return zlib.crc32((SOLVER / rel).read_bytes())
    except OSError:
        return None


def versions() -> dict[str, str] | None:
    """The installed typer's and rich's versions, read from their metadata folders' names
    (importing neither); None if either cannot be told."""
    from importlib.util import find_spec

    found = {}
    for name in ("typer", "rich"):
        spec = find_spec(name)
        if spec is None or not spec.origin:
            return None
        home = Path(spec.origin).parent.parent
        try:
            infos = [e for e in os.listdir(home) if e.startswith(f"{name}-")]
        except OSError:
            return None
        infos = [e[len(name) + 1 : -len(".dist-info")] for e in infos if e.endswith(".dist-info")]
        if len(infos) != 1:
            return None
        found[name] = infos[0]
    return found


# ----- recording (needs typer) ------------------------------------------------------------------


def _paths(group: Any) -> list[tuple[str, ...]]:
    out: list[tuple[str, ...]] = [()]
    for name in group.commands:
        command = group.commands[name]
        out.append((name,))
        out += [(name, sub) for sub in getattr(command, "commands", {})]
    return out


def record() -> dict[str, Any]:
    """Typer's help of every command, as :func:`show` replays it (run in a fresh process,
    so that the modules loaded are the help's own sources)."""
    import typer.main
    import typer.rich_utils as ru

    from .commands import app
    from .helptext import load_help_renderer

    if any(os.environ.get(k) for k in TYPER_ENV):
        raise SystemExit(f"unset {', '.join(TYPER_ENV)} to record typer's own help")
    os.environ["COLUMNS"] = "200"  # click's usage line at its widest (78): wrapped only if long
    load_help_renderer()
    made: dict[str, Any] = {}
    prints: list[tuple[tuple, dict]] = []

    class Recorder:
        def __init__(self, **kwargs: Any) -> None:
            made.update(kwargs)

        def print(self, *args: Any, **kwargs: Any) -> None:
            prints.append((args, kwargs))

    class Theme:
        def __init__(self, styles: dict[str, str]) -> None:
            made["styles"] = styles

    real = ru.Console, ru.Theme
    ru.Console, ru.Theme = Recorder, Theme  # type: ignore[misc,assignment]
    classes = rich_classes()
    helps: dict[str, Any] = {}
    try:
        group = typer.main.get_command(app)
        for path in _paths(group):
            prints.clear()
            echoed = io.StringIO()  # what click writes itself: the help it got back, ""
            with contextlib.redirect_stdout(echoed):
                group.main([*path, "--help"], prog_name=PROG, standalone_mode=False)
            usage = prints[0][0][0].renderable.plain
            command = " ".join((PROG, *path))
            pieces = usage.removeprefix(f"Usage: {command} ")
            whole = f"Usage: {command} {pieces}" == usage and "\n" not in usage
            prints[0][0][0].renderable = None  # made at run time
            helps[" ".join(path)] = {
                "usage": pieces if whole else None,
                "prints": [[encode(a, classes), encode(k, classes)] for a, k in prints],
                "echo": echoed.getvalue(),
            }
    finally:
        ru.Console, ru.Theme = real
    light = made.pop("highlighter")
    console = {k: made[k] for k in ("color_system", "force_terminal", "width", "stderr")}
    sources = sorted(
        {"cli/helpmodel.py"}  # this file, also when it runs as __main__
        | {
            Path(m.__file__).resolve().relative_to(SOLVER).as_posix()
            for name, m in list(sys.modules.items())
            if name.split(".")[0] == "solver" and getattr(m, "__file__", None)
        }
    )
    return {
        "versions": versions(),
        "sources": {rel: _crc(rel) for rel in sources},
        "console": console,
        "styles": made["styles"],
        "highlights": list(light.highlights),
        "help": helps,
    }


# ----- replaying (rich only) --------------------------------------------------------------------


def _wanted(args: list[str]) -> tuple[str, ...] | None:
    if not args or args[-1] != "--help" or len(args) > 3:
        return None
    path = tuple(args[:-1])
    return path if all(a[:1] not in ("-", "") for a in path) else None


def _program() -> str | None:
    """The program's name as click tells it (``raysolve``, ``python -m solver``); None where
    click's rules are not these (Windows)."""
    if os.name == "nt":
        return None
    main = sys.modules["__main__"]
    path = sys.argv[0]
    package = getattr(main, "__package__", None)
    if package in (None, ""):
        return os.path.basename(path)
    name = os.path.splitext(os.path.basename(path))[0]
    module = package if name == "__main__" else f"{package}.{name}"
    return f"python -m {module.lstrip('.')}"


def _usage(program: str, path: tuple[str, ...], pieces: str) -> str | None:
    """Click's usage line, or None where click would wrap it."""
    import shutil

    width = max(min(shutil.get_terminal_size().columns, 80) - 2, 50)
    prefix = "Usage: " + " ".join((program, *path)) + " "
    if width < len(prefix) + 20 or len(prefix) + len(pieces) > width:
        return None
    return prefix + pieces


def lines(model: dict[str, Any]) -> list[str]:
    """The model as the lines of ``help.jsonl``: what it was made from, then each command's."""
    head = {k: v for k, v in model.items() if k != "help"} | {"paths": list(model["help"])}
    out = [head, *model["help"].values()]
    return [json.dumps(x, ensure_ascii=False, separators=(",", ":")) + "\n" for x in out]


def _load(path: tuple[str, ...]) -> tuple[dict[str, Any], dict[str, Any]] | None:
    """What the help was made from, and the help of ``path``, if it is current here."""
    try:
        with open(MODEL, encoding="utf-8") as f:
            text = f.read().split("\n")
        head = json.loads(text[0])
        n = head["paths"].index(" ".join(path))
    except (OSError, ValueError, KeyError):
        return None
    if any(_crc(rel) != crc for rel, crc in head["sources"].items()):
        return None
    if head["versions"] != versions():
        return None
    return head, json.loads(text[n + 1])


def show(args: list[str]) -> int | None:
    """Print the help ``args`` ask for as typer would and return its exit status, or None
    where typer must answer (see the module's docstring)."""
    path = _wanted(args)
    if path is None or sys.stdout is None or any(os.environ.get(k) for k in TYPER_ENV):
        return None
    if any(k.startswith("_") and k.endswith("_COMPLETE") for k in os.environ):
        return None
    found = _load(path)
    program = _program()
    if found is None or found[1]["usage"] is None or program is None:
        return None
    model, entry = found
    from .terminal import sane_size

    sane_size()  # as typer's path does first
    usage = _usage(program, path, entry["usage"])
    if usage is None:
        return None
    return _replay(model, entry, usage)


def _replay(model: dict[str, Any], entry: dict[str, Any], usage: str, **console: Any) -> int:
    """Print ``entry`` as typer printed it (``console``: the tests' terminal, else typer's)."""
    from rich.console import Console
    from rich.highlighter import RegexHighlighter
    from rich.theme import Theme

    light = RegexHighlighter()
    light.highlights = model["highlights"]
    out = Console(theme=Theme(model["styles"]), highlighter=light, **(model["console"] | console))
    classes = rich_classes()
    try:
        for n, (args, kwargs) in enumerate(entry["prints"]):
            args, kwargs = decode(args, classes), decode(kwargs, classes)
            if n == 0:
                args[0].renderable = light(usage)
            out.print(*args, **kwargs)
        sys.stdout.write(entry["echo"])  # click's echo of the (empty) help text
        sys.stdout.flush()
    except (Exception, SystemExit) as err:  # as typer's help ends (typer loaded only now)
        from .common import ended

        return ended(err)
    return 0


if __name__ == "__main__":
    MODEL.write_text("".join(lines(record())), encoding="utf-8")
