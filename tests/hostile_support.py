"""Shared by the hostile-input tests: a tripwire that notices anything executed, and CLI helpers.

The tripwire is an audit hook (``sys.addaudithook``) plus a patch of sympy's string parser: while
it is armed, any shell command, process, or pickle load, any ``eval``/``exec``/
``compile`` of source text holding a piece of an injected payload, and any string at all reaching
``sympify``/``parse_expr`` is recorded, and the test fails.
"""

from __future__ import annotations

import importlib
import pkgutil
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import sympy.parsing.sympy_parser as sympy_parser
from typer.testing import CliRunner

import solver
from solver.cli.app import app

ROOT = Path(__file__).resolve().parent.parent
runner = CliRunner()

_EVENTS_BANNED = (
    "os.system",
    "os.exec",
    "os.posix_spawn",
    "os.spawn",
    "os.fork",
    "subprocess.Popen",
    "pickle.find_class",
    "ctypes.dlopen",
)
#: pieces of the injected payloads: source text holding one of them must never be compiled
MARKERS = ("PWNED", "__import__", "__class__", "Symbol('x')", "lambda: 0", "__globals__")
_armed: list[list[tuple[str, str]]] = []


def _hook(event: str, args: tuple) -> None:
    if not _armed:
        return
    record = _armed[-1]
    if event in _EVENTS_BANNED:
        record.append((event, repr(args)[:200]))
    elif event == "compile" and args:
        source = args[0]
        if isinstance(source, bytes | bytearray):
            source = bytes(source).decode("utf-8", "replace")
        if isinstance(source, str) and any(m in source for m in MARKERS):
            record.append((event, source[:200]))


sys.addaudithook(_hook)


def import_everything() -> None:
    """Import every module of solver/ (so lazy imports run before the tripwire is armed)."""
    for info in pkgutil.walk_packages(solver.__path__, "solver."):
        if not info.name.endswith("__main__"):
            importlib.import_module(info.name)


@contextmanager
def tripwire(strict: bool = True) -> Iterator[list[tuple[str, str]]]:
    """Record (event, detail) for anything executed or sympified from text while armed.

    ``strict``: any string at all reaching sympy's parser is recorded (and refused); otherwise
    only one holding a piece of a payload (sp.nsimplify parses the digits mpmath makes of a
    number, which solver/practice relies on: not user text, but a parse all the same).
    """
    import_everything()
    record: list[tuple[str, str]] = []
    original = sympy_parser.parse_expr

    def guarded(text, *args, **kwargs):
        if strict or any(m in str(text) for m in MARKERS):
            record.append(("sympy.parse_expr", repr(text)[:200]))
            raise AssertionError(f"user text reached sympy's parser: {text!r}")
        return original(text, *args, **kwargs)

    sympy_parser.parse_expr = guarded
    _armed.append(record)
    try:
        yield record
    finally:
        _armed.remove(record)
        sympy_parser.parse_expr = original


def invoke(args: list[str]):
    """Run raysolve with ``args`` (no --debug) and return click's Result."""
    return runner.invoke(app, args, catch_exceptions=True)


def assert_own_error(result, fragment: str = "") -> None:
    """Exit 2 with ``raysolve: error: …`` on stderr, no traceback, not an internal error."""
    stderr = result.stderr
    assert result.exit_code == 2, (result.exit_code, result.output, result.exception)
    assert stderr.startswith("raysolve: error: "), stderr
    assert "internal error" not in stderr, stderr
    assert "Traceback" not in result.output, result.output
    assert fragment in stderr, (fragment, stderr)
