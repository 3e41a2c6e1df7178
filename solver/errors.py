"""Every error raysolve raises on purpose: one family, so the CLI can print one line and exit 2."""

from __future__ import annotations

import json
import re


def _escape(c: str) -> str:
    if c in "\n\r\t":
        return {"\n": "\\n", "\r": "\\r", "\t": "\\t"}[c]
    if "\udc80" <= c <= "\udcff":  # an undecodable byte, as Python carries it (surrogateescape)
        return f"\\x{ord(c) - 0xDC00:02x}"
    if ord(c) < 0x100:
        return f"\\x{ord(c):02x}"
    return f"\\u{ord(c):04x}" if ord(c) <= 0xFFFF else f"\\U{ord(c):08x}"


def json_shown(text: str) -> str:
    """JSON text with every character Python does not print (C1 controls, bidi overrides,
    invisible characters; json.dumps already escapes C0 controls) written as JSON's own
    ``\\u202e`` escape, line breaks kept: it reads back the same and never drives a terminal
    (only strings can hold one; outside them JSON has spaces and line breaks alone)."""
    if all(line.isprintable() for line in text.split("\n")):
        return text
    return "".join(c if c.isprintable() or c == "\n" else json.dumps(c)[1:-1] for c in text)


def shown(text: str, keep: str = "") -> str:
    """``text`` safe to print on one terminal line: every character that is not printable
    (escape sequences, line breaks, bidi overrides, zero-width and invisible characters,
    undecodable bytes) written as ``\\x1b``, ``\\n``, ``\\u202e``, ``\\xff``…

    The one escaping function for every string that came from outside (files, arguments,
    environment) on its way to a terminal; ``keep`` names characters left alone (the console
    keeps its own line breaks, ``keep="\\n"``)."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() or c in keep else _escape(c) for c in text)


#: what XML 1.0 does not allow (C0 controls but tab and line breaks, lone surrogates, U+FFFE/F),
#: with the C1 controls and bidi overrides that it allows but a reader's terminal may act on
_NOT_XML = re.compile(
    "[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\u061c\u200e\u200f\u202a-\u202e\u2066-\u2069"
    "\ud800-\udfff\ufffe\uffff]"
)


def xml_safe(text: str) -> str:
    """An XML or HTML document with every character XML 1.0 does not allow (and every C1 or
    bidi control) written visibly as :func:`shown` writes it (``\\x1b``), so the document
    parses and shows what was there."""
    return _NOT_XML.sub(lambda m: _escape(m.group()), text)


class RaysolveError(ValueError):
    """Base of raysolve's own errors; ``str(err)`` is the one-line message a student sees."""


class GeometryError(RaysolveError):
    """An entity that cannot exist: zero direction, zero normal, r² ≤ 0, a flat box…"""


class ParseError(RaysolveError):
    """Text that does not parse. Knows the text and the 0-based column of the problem."""

    def __init__(self, message: str, text: str = "", column: int | None = None, hint: str = ""):
        self.message = message
        self.text = text
        self.column = column
        self.hint = hint
        super().__init__(self.one_line())

    def one_line(self) -> str:
        where = f" at column {self.column + 1}" if self.column is not None and self.text else ""
        hint = f"; {self.hint}" if self.hint else ""
        return f"{self.message}{where}{hint}"

    def caret(self) -> str:
        """Two lines: the text, and a caret under the offending column ('' when unknown).
        Control characters in the text are shown escaped, and the caret moved to match."""
        if self.column is None or not self.text:
            return ""
        before = shown(self.text[: self.column])
        return f"  {shown(self.text)}\n  {' ' * len(before)}^"


class LimitError(RaysolveError):
    """Input that would make the engine work too hard (huge numbers, deep nesting)."""


class NegativeRoot(LimitError):
    """√ of a negative number: not a real number. ``value`` is the number under the root (a
    working's b² − 4ac worked out negative, to be judged as the student's own Δ)."""

    def __init__(self, message: str, value: object = None) -> None:
        super().__init__(message)
        self.value = value


class BudgetError(Exception):
    """The work ran out of its budget (CPU time, memory) while it ran.

    Not the input's fault, and deliberately not a :class:`RaysolveError` (nor a ``ValueError``):
    no handler of bad input (a parser trying another reading, ``--ray: …``) can catch it and
    call the input unreadable. It reaches the budget's owner, which names it where it ran out
    (a batch row "over budget", the command's one line)."""
