"""What every command shares: its output options, printing a solution, and one-line errors.

Every error a user can cause ends the same way: ``raysolve: error: …`` as one line on stderr
(control characters from the input shown escaped), exit code 2, and with ``--json`` also
``{"error": {"message": …, "where": …}}`` on stdout. :func:`friendly` does it for a command's
own errors; :func:`one_line_errors` for typer's usage errors, before a command runs.
"""

from __future__ import annotations

import errno
import os
import re
import sys
from collections.abc import Callable, Sequence
from contextlib import suppress
from functools import wraps
from typing import Annotated, Any

import typer

from ..errors import BudgetError, ParseError, RaysolveError, shown
from ..limits import MemoryLimitError, budget, default_command_seconds, default_megabytes
from .helptext import load_help_renderer, wants_help
from .streams import (
    GONE,
    STDOUT_CLOSED,
    STDOUT_GONE,
    STOPPED,
    _encodable,
    console,
    err_console,
    print_json,
    sane_size,
    silence_stdout,
    state,
    stopped,
)

JsonOpt = Annotated[
    bool, typer.Option("--json", help="Print one JSON object instead of the working.")
]
PlainOpt = Annotated[
    bool, typer.Option("--plain", help="ASCII only and no colour (also when NO_COLOR is set).")
]


def fail(message: str, detail: str = "", where: dict | None = None) -> typer.Exit:
    """Print ``raysolve: error: message`` (and an optional caret display) to stderr, and with
    --json the error object on stdout; return the exit (code 2) to raise."""
    message = shown(message)
    if state["json"] and not state["printed"]:
        with suppress(OSError, ValueError, AttributeError):  # stdout gone: stderr still says it
            print_json({"error": {"message": message, "where": where}})
    out = err_console()
    out.print(_encodable(f"raysolve: error: {message}", out.file), markup=False, soft_wrap=True)
    if detail:
        out.print(_encodable(detail, out.file), markup=False, soft_wrap=True)
    return typer.Exit(2)


def _chain(err: BaseException | None) -> list[BaseException]:
    """The error and the ones it wraps (an InputError wraps the parser's ParseError)."""
    out = []
    while err is not None and len(out) < 10:
        out.append(err)
        err = getattr(err, "error", None)
    return out


def _caret(err: BaseException) -> str:
    parse = next((e for e in _chain(err) if isinstance(e, ParseError)), None)
    return parse.caret() if parse is not None else ""


def where(err: BaseException) -> dict | None:
    """Where the error is, for --json: the input (``--ray``) and column, or the file and line."""
    found: dict[str, Any] = {}
    for e in _chain(err):
        if getattr(e, "field", None):
            found.setdefault("input", f"--{e.field}")
        if isinstance(e, ParseError) and e.column is not None and e.text:
            found.setdefault("column", e.column + 1)
        if getattr(e, "source", None) and hasattr(e, "line"):
            found.setdefault("file", e.source)
            if e.line:
                found.setdefault("line", e.line)
        if isinstance(e, OSError) and e.filename:
            found.setdefault("file", os.fsdecode(e.filename))
    return found or None


def _plain_error(err: BaseException) -> str | None:
    """The one-line message for an error that is not a bug but not raysolve's own either."""
    if isinstance(err, MemoryError):
        return str(MemoryLimitError(default_megabytes(), "command"))
    if isinstance(err, RecursionError):
        return "this input is nested too deeply for raysolve to read"
    if isinstance(err, UnicodeEncodeError) and not _surrogates(err.object):
        return (
            f"this terminal's encoding ({err.encoding}) cannot show "
            f"{err.object[err.start : err.start + 1]!r}: use --plain for plain ASCII, write a "
            "file with -o, or set PYTHONIOENCODING=utf-8"
        )
    if isinstance(err, UnicodeError):
        return (
            "some text here is not valid Unicode (an undecodable byte?), so it cannot be "
            f"read or written: {err.reason if hasattr(err, 'reason') else err}"
        )
    if isinstance(err, OSError) and err.errno in GONE and not err.filename:
        silence_stdout()
        return STDOUT_GONE
    if isinstance(err, OSError):
        name = f"{os.fsdecode(err.filename)}: " if err.filename else ""
        return f"cannot use {name}{err.strerror or err}"
    return None


def _surrogates(text: Any) -> bool:
    return isinstance(text, str) and any("\ud800" <= c <= "\udfff" for c in text)


def friendly(fn: Callable | None = None, *, seconds: float | None = None) -> Callable:
    """Turn raysolve's own errors into one clear line on stderr and exit code 2.

    The command runs under :func:`~solver.limits.budget`: ``seconds`` of CPU time (default the
    limit in force, 20 s or ``RAYSOLVE_TIME_LIMIT``) and the memory limit, so no typed problem
    can hang it. A command that works through many problems (a batch, a picture) passes
    ``seconds=0``: it limits each one, and the whole command has the command limit (600 s or
    ``RAYSOLVE_COMMAND_LIMIT``). Use as ``@friendly`` or ``@friendly(seconds=0)``.
    """
    if fn is None:
        return lambda f: friendly(f, seconds=seconds)

    @wraps(fn)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        state["json"] = bool(kwargs.get("json") or kwargs.get("as_json"))
        state["printed"] = False
        whole = seconds == 0
        try:
            with budget(
                default_command_seconds() if whole else seconds,
                what="command" if whole else "problem",
            ):
                return fn(*args, **kwargs)
        except (typer.Exit, typer.Abort, KeyboardInterrupt):
            raise
        except Exception as err:
            done = failure(err)
            if done is None:
                raise
            raise done from None

    return wrapper


def failure(err: Exception) -> typer.Exit | None:
    """What a command's error ends in: its one line on stderr (:func:`fail`) and the exit to
    raise; None for a bug under --debug, which the caller raises, traceback and all."""
    if isinstance(err, (RaysolveError, BudgetError)):
        return fail(str(err), _caret(err), where(err))
    if isinstance(err, _click_exception()):  # typer.BadParameter raised by a command itself
        said = cut_long(" ".join(err.format_message().split()))
        return fail(said, "", _usage_where(err))
    message = None if state["debug"] else _plain_error(err)  # a bug, unless a plain error
    if message is not None:
        return fail(message, "", where(err))
    if state["debug"]:
        return None
    return fail(f"internal error ({type(err).__name__}: {err}); run with --debug for the details")


# ----- before a command runs: the command line itself ----------------------------------------


def _click_exception() -> type:
    try:  # newer typer carries its own copy of click
        from typer._click.exceptions import ClickException
    except ImportError:  # pragma: no cover - older typer with click beside it
        from click.exceptions import ClickException
    return ClickException


def debug_first(args: Sequence[str]) -> list[str]:
    """``--debug`` is taken anywhere on the line (``trace deep.toml --debug``): moved to the
    front, where the top-level option is. An argument after ``--`` is left alone."""
    args = list(args)
    end = args.index("--") if "--" in args else len(args)
    found = [a for a in args[:end] if a == "--debug"]
    if not found:
        return args
    return ["--debug", *(a for a in args[:end] if a != "--debug"), *args[end:]]


def _undecodable(args: Sequence[str]) -> str | None:
    """A message for the first argument holding bytes that are not UTF-8 (Python carries them
    as lone surrogates, which cannot be printed or written)."""
    for n, arg in enumerate(args):
        bad = next((i for i, c in enumerate(arg) if "\ud800" <= c <= "\udfff"), None)
        if bad is not None:
            from ..words import message  # its words, in templates/steps-messages.toml

            option = args[n - 1] if n and args[n - 1].startswith("--") else ""
            given = message(f"argument-{'for' if option else 'n'}", option=option, n=n + 1)
            code = ord(arg[bad])
            what = message("argument-surrogate")
            if 0xDC80 <= code <= 0xDCFF:  # a byte Python could not decode, carried as U+DC80–DCFF
                what = message("argument-byte", byte=f"{code - 0xDC00:02x}")
            return message(
                "argument-not-utf8", text=shown(arg)[:60], given=given, what=what, at=bad + 1
            )
    return None


#: the options that name a file raysolve writes
OUTPUT_OPTIONS = frozenset(
    {"-o", "--output", "--report", "--gradebook", "--plot", "--answers", "--sample"}
)


def _folder_output(args: Sequence[str]) -> str | None:
    """A message for an output file given with a trailing '/' (``-o new.html/``): that names a
    folder, and the path typer makes of it would silently drop the '/'."""
    end = args.index("--") if "--" in args else len(args)
    for n, arg in enumerate(args[:end]):
        option, _, value = arg.partition("=")
        if option in OUTPUT_OPTIONS and not value and n + 1 < end:
            value = args[n + 1]
        if option in OUTPUT_OPTIONS and value.endswith(("/", os.sep)) and value.strip("/"):
            return (
                f"{option} {shown(value)[:200]}: the name ends with '/', so it names a folder, "
                f"not a file: give a file name such as {shown(value.rstrip('/'))[:200]}"
            )
    return None


#: quoted values in a usage message longer than this are cut (a 130 KB --mode on one line)
LONGEST_QUOTED = 80
_QUOTED = re.compile(rf"'([^']{{{LONGEST_QUOTED + 1},}})'")
_WORD = re.compile(rf"[^\s']{{{4 * LONGEST_QUOTED + 1},}}")  # an unquoted option or command


def cut_long(message: str) -> str:
    """``message`` with each quoted value longer than :data:`LONGEST_QUOTED` characters (and
    each unquoted word four times that) cut to its start and end, saying how long it was."""

    def cut(m: re.Match) -> str:
        value = m[1]
        return f"'{value[:40]}…{value[-20:]}' ({len(value):,} characters)"

    def cut_word(m: re.Match) -> str:
        return f"{m[0][:40]}…{m[0][-20:]} ({len(m[0]):,} characters)"

    return _WORD.sub(cut_word, _QUOTED.sub(cut, message))


def _usage_where(err: BaseException) -> dict | None:
    param = getattr(err, "param", None)
    opts = getattr(param, "opts", None)
    return {"input": opts[0]} if opts else None


def one_line_errors(group_cls: type) -> type:
    """A click group class like ``group_cls`` whose usage errors (``--tolerance abc``, a bad
    ``--mode``, an unknown option) are one line and exit 2, like every other error; it also
    takes ``--debug`` anywhere and refuses arguments that are not UTF-8."""
    if getattr(group_cls, "_one_line", False):
        return group_cls
    click_error = _click_exception()

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        args = debug_first(sys.argv[1:] if args is None else args)
        sane_size()  # typer's help and errors read COLUMNS too
        state["debug"] = "--debug" in args[:1]
        state["json"], state["printed"] = "--json" in args, False
        bad = _undecodable(args) or _folder_output(args)
        if wants_help(args):
            load_help_renderer()
        try:
            if bad:
                raise fail(bad)
            if sys.stdout is None:  # started with stdout closed (`>&-`): nothing could be seen
                raise fail(STDOUT_CLOSED)
            code = group_cls.main(
                self, args, prog_name, complete_var, standalone_mode=False, **extra
            )
        except click_error as err:
            help_shown = type(err).__name__ == "NoArgsIsHelpError"  # plain `raysolve`
            code = 2 if help_shown else _usage_failure(err)
        except typer.Abort:
            err_console().print("raysolve: stopped", markup=False)
            code = 1
        except typer.Exit as done:
            code = done.exit_code
        except KeyboardInterrupt:  # Ctrl-C outside the command (typer turns it into 130)
            code = STOPPED
        except SystemExit as done:  # rich's exit when a pipe's reader has gone: say so
            code = pipe_gone(done)
            if code is None:
                raise
        except OSError as err:  # writing the help (into a full disc…): one line, not a traceback
            ended = failure(err)
            if ended is None:
                raise
            code = ended.exit_code
        if code == STOPPED:
            stopped()
        code = _flushed(code)
        if not standalone_mode:
            return code
        sys.exit(code if isinstance(code, int) else 0)

    return type(group_cls.__name__, (group_cls,), {"main": main, "_one_line": True})


def pipe_gone(done: SystemExit) -> int | None:
    """The exit rich (and click) make when a pipe's reader has gone, ``SystemExit(1)`` after
    EPIPE, said in one line with exit status 2; None for any other exit."""
    context = done.__context__
    if not (isinstance(context, OSError) and context.errno == errno.EPIPE):
        return None
    silence_stdout()
    fail(STDOUT_GONE)
    return 2


def ended(err: BaseException) -> int:
    """The exit status a run answered without typer (:mod:`.quick`, :mod:`.helpmodel`) ends
    with when printing fails, said as the typer command would say it; a bug under --debug, or
    an exit of another kind, is raised again."""
    if isinstance(err, SystemExit):
        code = pipe_gone(err)
    else:
        done = failure(err) if isinstance(err, Exception) else None
        code = None if done is None else done.exit_code
    if code is None:
        raise err
    return code


def _flushed(code: Any) -> Any:
    """Flush stdout at the end; if it was closed under us (a pipe's reader gone), say so in one
    line on stderr, exit non-zero, and leave nothing for Python to complain about at exit."""
    try:
        if sys.stdout is not None:
            sys.stdout.flush()
        return code
    except (OSError, ValueError):
        silence_stdout()
        if code in (0, None):
            fail(STDOUT_GONE)
            return 2
        return code


def _usage_failure(err: Any) -> int:
    message = cut_long(" ".join(err.format_message().split()))
    ctx = getattr(err, "ctx", None)
    hint = f" ({ctx.command_path} --help shows what it takes)" if ctx is not None else ""
    negative = _negative_value(err)
    if negative is not None and ctx is not None:
        words = [a for a in sys.argv[1:] if not a.startswith("-")]
        given = shown(words[1]) if len(words) > 1 else "ID"
        from ..words import message as said

        message = said(
            "negative-answer", value=shown(negative), command=ctx.command_path, given=given
        )
        hint = ""
    fail(f"{message}{hint}", "", _usage_where(err))
    return 2


def _negative_value(err: Any) -> str | None:
    """The argument an unknown option came from when it is a negative value ('-2, 1, 0',
    '-1/√6'): no option of raysolve's starts with a digit, a point, a bracket or a root."""
    name = getattr(err, "option_name", None) or ""
    if not re.match(r"-[\d.(\[√]", name):
        return None
    return next((a for a in sys.argv[1:] if a.startswith(name)), name)


__all__ = [
    "JsonOpt",
    "PlainOpt",
    "console",
    "debug_first",
    "ended",
    "err_console",
    "fail",
    "failure",
    "friendly",
    "one_line_errors",
    "pipe_gone",
    "print_json",
    "state",
    "where",
]
