"""A practice set as a problem sheet: a rich list for the terminal, plain text, or a Markdown,
LaTeX or HTML document (the worked answers go through :mod:`solver.render.documents`)."""

from __future__ import annotations

import html
import re
import textwrap
from collections.abc import Iterator, Sequence

from rich.console import Console, ConsoleOptions, RenderResult
from rich.text import Text

from ..exercise import Exercise
from ..words import ascii_text, fill, wording
from .build import question, solved
from .ids import parse_id

_MARK = "\x00"


def cli_words(key: str, **values: object) -> str:
    return fill(wording()["practice-cli"][key], {k: str(v) for k, v in values.items()}, str)


class ProblemList:
    """The problems of a set, numbered, each with its id, as a rich renderable."""

    def __init__(self, heading: str, problems: Sequence[Exercise], plain: bool = False):
        self.heading, self.problems, self.plain = heading, list(problems), plain

    def _say(self, text: str) -> str:
        return ascii_text(text) if self.plain else text

    def lines(self, width: int | None = None) -> Iterator[Text]:
        """The lines; ``width``: each question wrapped to it under its number, so that a long
        question goes on under itself, not at the margin (None: one line each, for a file)."""
        yield Text(self._say(self.heading), style="bold underline")
        for i, ex in enumerate(self.problems, 1):
            yield Text("")
            line = Text(f"{i}. ", style="bold")
            line.append(ex.id, style="cyan")
            yield line
            said = self._say(ex.question)
            wrapped = [said] if width is None else _wrapped(said, width - 3)
            yield from (Text("   " + part) for part in wrapped)
        yield Text("")
        yield Text(self._say(cli_words("check")), style="dim")

    def __rich_console__(self, console: Console, options: ConsoleOptions) -> RenderResult:
        yield from self.lines(options.max_width)

    def plain_text(self) -> str:
        """The same list as plain text (for a file): one line per question, not wrapped."""
        return "\n".join(t.plain for t in self.lines()) + "\n"


def _wrapped(text: str, width: int) -> list[str]:
    """``text`` in lines of at most ``width``, never broken inside its maths: not at the signs
    of an equation (x² + y² + z² = 20), not inside a vector's brackets (a longer piece of
    maths has a line of its own)."""
    glued = _SIGNS.sub("\xa0\\1\xa0", text)
    glued = _BRACKETS.sub(lambda m: m.group(0).replace(" ", "\xa0"), glued)
    lines = textwrap.wrap(glued, max(width, 20), break_long_words=False, break_on_hyphens=False)
    return [line.replace("\xa0", " ") for line in lines]


#: a sign between two terms, and a bracket's contents: kept on one line
_SIGNS = re.compile(r" ([=+−×·<>≤≥]|-(?= )) ")
_BRACKETS = re.compile(r"\([^()]*\)")


def _question_in(ex: Exercise, fmt: str) -> str:
    """The question with its maths printed for ``fmt`` and its words escaped for it."""
    from ..render.documents.text import TEXT, inline_math, with_maths

    _, solution, _ = solved(parse_id(ex.id))
    pieces: list[str] = []

    def show(value: object) -> str:
        pieces.append(TEXT[fmt](value) if isinstance(value, str) else inline_math(value, fmt))
        return f"{_MARK}{len(pieces) - 1}{_MARK}"

    return with_maths(question(ex.kind, solution.problem, ex.input, show), pieces, fmt)


def render_sheet(problems: Sequence[Exercise], fmt: str, title: str) -> str:
    """The problems (no answers) as a Markdown, LaTeX or HTML document."""
    from ..render.documents.text import TEXT

    items = [(ex.id, _question_in(ex, fmt)) for ex in problems]
    if fmt == "md":
        body = "\n\n".join(f"{i}. `{pid}`  \n   {q}" for i, (pid, q) in enumerate(items, 1))
        return f"# {TEXT['md'](title)}\n\n{body}\n"
    if fmt == "tex":
        body = "\n".join(f"  \\item \\texttt{{{TEXT['tex'](pid)}}}\\\\\n  {q}" for pid, q in items)
        return (
            "\\documentclass[a4paper,11pt]{article}\n\\usepackage[utf8]{inputenc}\n"
            "\\usepackage[T1]{fontenc}\n\\usepackage{amsmath,amssymb}\n"
            f"\\title{{{TEXT['tex'](title)}}}\n\\date{{}}\n\\begin{{document}}\n\\maketitle\n"
            f"\\begin{{enumerate}}\n{body}\n\\end{{enumerate}}\n\\end{{document}}\n"
        )
    body = "\n".join(f"<li><code>{html.escape(pid)}</code><br>{q}</li>" for pid, q in items)
    return (
        '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{html.escape(title)}</title>\n"
        "<style>body{font-family:system-ui,sans-serif;max-width:44rem;margin:2rem auto;"
        "padding:0 1rem;line-height:1.5}li{margin:0 0 1rem}code{font-size:.85em;color:#555}"
        "</style>\n</head>\n<body>\n"
        f"<h1>{html.escape(title)}</h1>\n<ol>\n{body}\n</ol>\n</body>\n</html>\n"
    )
