"""What a typed line asks the tutor for: one of its commands, in any case and with the
punctuation a question or a request carries ("Hint?", "help!", "??"), or the next hint in words
("I'm stuck", "what next?": ``[tutor-asking]`` of templates/steps-tutor.toml); None for a line of
working. One reading of a request, so "Hint?" is the hint, not a note."""

from __future__ import annotations

import re

from ..words import wording

#: other ways of writing a command ("?" alone is help)
ALIASES = {"?": "help"}
#: the punctuation a request may carry, and the apostrophes its words may have
_MARKS = re.compile(r"['’?!.]")


def request(line: str) -> str | None:
    """The command ``line`` asks for, or None when it is a line of working."""
    typed = " ".join(line.lower().split())
    commands = tuple(wording()["tutor-commands"])  # hint, why, show, answer, quit, help
    if typed in commands:
        return typed
    plain = " ".join(_MARKS.sub(" ", typed).split())
    if not plain and typed:
        return ALIASES["?"] if set(typed.replace(" ", "")) <= {"?"} else None  # ?, ??
    if plain in commands:
        return plain  # Hint?, help!, HINT.
    if plain.replace(" ", "") in (p.replace(" ", "") for p in _asking()):
        return "hint"  # I don't know, stuck?
    return ALIASES.get(typed)


def _asking() -> list[str]:
    return wording()["tutor-asking"]["hint"]
