"""The line that says how a pasted question was read, for the terminal and for ``--json``."""

from __future__ import annotations

import shlex
from functools import partial
from typing import Any

from ..parse.question import Reading
from ..printing import fmt
from ..words import fill, for_output, wording


def reading_line(reading: Reading, plain: bool = False) -> str:
    """'Read as: a ray and a sphere — the ray P = … and the sphere …; asked …'."""
    show = partial(fmt, style="ascii" if plain else "unicode")
    key = f"{reading.key}-where" if reading.only_where else reading.key
    said = [fill(wording()["question"][key], reading.values, show)]
    for key, values in reading.notes:
        template = wording()["question-notes"][key]
        for name, value in values.items():  # what was typed is said as typed
            if isinstance(value, str):
                template = template.replace(
                    f"{{{name}}}", value.replace("{", "{{").replace("}", "}}")
                )
        said.append(fill(template, values, show))
    return for_output(" ".join(said), plain)


def command_line(reading: Reading) -> str:
    """The ordinary command that solves the same problem, e.g. raysolve sphere --ray … ."""
    argv = ["raysolve", reading.kind]
    for name, text in reading.inputs.items():
        argv += [f"--{name}", text]
    return shlex.join(argv)


def reading_json(reading: Reading) -> dict[str, Any]:
    """The ``question`` field of the JSON: the question as cleaned, the line that says how it
    was read, the inputs as handed to the parser, and the command that solves the same."""
    return {
        "text": reading.text,
        "read_as": reading_line(reading),
        "inputs": dict(reading.inputs),
        "command": command_line(reading),
    }


class ReadingNote:
    """A :class:`Reading` as the note printed before a solution (see ``cli.options.finish``)."""

    def __init__(self, reading: Reading) -> None:
        self.reading = reading

    def line(self, plain: bool) -> str:
        return reading_line(self.reading, plain)

    def fields(self) -> dict[str, Any]:
        return {"question": reading_json(self.reading)}

    def asks(self) -> tuple[str, ...]:
        """The parts the question asks beyond where: an answer checked with it must give them."""
        return self.reading.asks
