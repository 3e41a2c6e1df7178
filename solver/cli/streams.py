"""The consoles raysolve prints on, and its standard streams (issue 26).

Every console is a :class:`~solver.cli.consoles.SafeConsole` (rich is imported with the first
one, so a command that prints JSON alone never loads it): it never interprets markup, writes
every control character it did not make itself visibly (through :func:`solver.errors.shown`),
and has a sane width whatever ``COLUMNS`` says. Here too: printing a JSON object
(:func:`print_json`), the state a command shares with its error handling, and what a closed
stream or Ctrl-C prints.
Nothing here needs typer (:mod:`solver.cli.quick` answers ``exercise list`` without it).
"""

from __future__ import annotations

import errno
import json
import os
import re
import sys
from typing import TYPE_CHECKING, Any

from ..errors import json_shown
from .terminal import FALLBACK_HEIGHT, FALLBACK_WIDTH, piped_width, sane_size  # noqa: F401

if TYPE_CHECKING:  # rich loads with the first console, not here: --json prints none
    from rich.console import Console


def __getattr__(name: str) -> Any:
    """``SafeConsole``, from :mod:`solver.cli.consoles`, on first use (it loads rich)."""
    if name == "SafeConsole":
        from .consoles import SafeConsole

        return SafeConsole
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def console(plain: bool = False) -> Console:
    """Standard output; ``plain``: no colour and no styles at all (NO_COLOR is honoured too)."""
    from .consoles import SafeConsole

    if plain:
        return SafeConsole(color_system=None)
    return SafeConsole()


def print_view(view: Any, plain: bool = False, crop: bool = True) -> None:
    """Print ``view`` as ``console(plain).print(view, crop=crop)`` does. When standard output
    is no terminal and no colour is forced (:func:`~solver.cli.terminal.piped_width`), rich
    would print the view's plain lines, so they are written without loading it: the view's
    ``printed(width)``, unless that says rich would change them, or stdout cannot take them."""
    width = piped_width()
    lines = None if width is None else view.printed(width)
    if lines is not None:
        text = "".join(line + "\n" for line in lines)
        if _encodable(text, sys.stdout) == text:
            sys.stdout.write(text)
            sys.stdout.flush()  # as rich flushes after each print
            return
    console(plain).print(view, crop=crop)


def print_line(text: str, plain: bool = False) -> None:
    """Print ``text`` whole, as ``console(plain).print(text, markup=False, soft_wrap=True)``
    does: without rich when that would print just the text (:func:`print_view`)."""
    if piped_width() is not None and text.isprintable() and _encodable(text, sys.stdout) == text:
        sys.stdout.write(text + "\n")
        sys.stdout.flush()
        return
    console(plain).print(text, markup=False, soft_wrap=True)


def print_wrapped(text: str) -> None:
    """Print ``text`` as ``console().print(text, markup=False)`` does; on a pipe, without
    loading rich when the text is plain ASCII (:func:`folded`: rich's own wrapping)."""
    width = piped_width()
    if width is not None and text.isascii() and text.isprintable():
        sys.stdout.write("".join(line + "\n" for line in folded(text, width)))
        sys.stdout.flush()  # as rich flushes after each print
        return
    console().print(text, markup=False)


def folded(text: str, width: int) -> list[str]:
    """One line of printable ASCII as rich lays it out at ``width`` columns (its ``Text.wrap``
    with ``divide_line``): words (with the spaces after them) fill a line; a word longer than a
    line is cut into pieces of ``width``; a line's spaces past the width are dropped."""
    breaks: list[int] = []
    column = 0
    for word in re.finditer(r"\s*\S+\s*", text):
        start, piece = word.start(), word.group()
        length = len(piece.rstrip())
        if width - column >= length:
            column += len(piece)
        elif length > width:  # folded across lines
            chunks = [piece[i : i + width] for i in range(0, len(piece), width)]
            for i, chunk in enumerate(chunks, 1):
                if start:
                    breaks.append(start)
                if i < len(chunks):
                    start += len(chunk)
                else:
                    column = len(chunk)
        elif column and start:
            breaks.append(start)
            column = len(piece)
    edges = [0, *breaks, len(text)]
    lines = []
    for a, b in zip(edges, edges[1:], strict=False):
        line = text[a:b]
        if len(line) > width:
            excess = len(line) - width
            spaces = len(line) - len(line.rstrip())
            line = line[: len(line) - min(spaces, excess)][:width]
        lines.append(line)
    return lines


def err_console() -> Console:
    from .consoles import SafeConsole

    return SafeConsole(stderr=True)


#: debug: show tracebacks; json: the running command was given --json; printed: it has printed
#: its JSON object already (so an error adds no second one).
state: dict[str, Any] = {"debug": False, "json": False, "printed": False}


def _encodable(text: str, stream: Any) -> str:
    """``text`` as ``stream`` can write it: escaped where its encoding (ASCII, on a C locale)
    has no such character."""
    encoding = getattr(stream, "encoding", None) or "utf-8"
    try:
        text.encode(encoding)
    except (UnicodeEncodeError, LookupError):
        return text.encode("ascii", "backslashreplace").decode("ascii")
    return text


def print_json(obj: Any) -> None:
    state["printed"] = True
    text = json.dumps(obj, indent=2, ensure_ascii=False)
    if _encodable(text, sys.stdout) != text:  # a terminal that cannot show √: JSON's own escapes
        text = json.dumps(obj, indent=2, ensure_ascii=True)
    elif not text.replace("\n", "").isprintable():  # C1 controls, bidi: JSON's escapes
        text = json_shown(text)
    sys.stdout.write(text + "\n")


#: errors of writing to a stream whose other end is gone (a pipe's reader, a closed descriptor)
GONE = frozenset({errno.EPIPE, errno.EBADF})


#: the exit code of a run stopped by Ctrl-C (128 + SIGINT), as a shell reports it
STOPPED = 130
STDOUT_CLOSED = (
    "standard output is closed, so nothing raysolve writes there could be seen: "
    "run it with its output going somewhere (a file, a pipe, /dev/null)"
)


STDOUT_GONE = (
    "standard output was closed before raysolve had written everything to it "
    "(the program reading it stopped?)"
)


def stopped() -> None:
    """The one line of a run stopped by Ctrl-C."""
    if sys.stderr is not None:
        try:
            sys.stderr.write("raysolve: stopped\n")
            sys.stderr.flush()
        except (OSError, ValueError):
            pass


def silence_stdout() -> None:
    """Point stdout at /dev/null once it is gone, so Python's exit has nothing to complain of."""
    try:
        fd = os.open(os.devnull, os.O_WRONLY)
        os.dup2(fd, sys.stdout.fileno())
        os.close(fd)
    except (OSError, ValueError, AttributeError):
        pass
