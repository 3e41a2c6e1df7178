"""``raysolve solve "QUESTION"``: a question pasted as printed, read and solved as the matching
command would solve it, with the same options (``with_output``) and the same output path.

The reader is imported when the command runs, so the other commands start no slower.
"""

from __future__ import annotations

import sys
from typing import Annotated

import typer
import typer.core

from .common import friendly
from .options import Mode, Output, finish, with_output

EXAMPLE = (
    "Example: raysolve solve 'Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the "
    "sphere x² + y² + z² = 5.'   (or: pbpaste | raysolve solve -)"
)
QuestionArg = Annotated[
    str,
    typer.Argument(
        metavar="QUESTION",
        help="The question as printed, in quotes; - reads it from standard input.",
        show_default=False,
    ),
]


class _QuestionCommand(typer.core.TyperCommand):
    """A question that starts with a list bullet ('- i Find where …') is the question, not an
    option: no option starts with '-' and a space, so such an argument goes after '--'."""

    def parse_args(self, ctx, args):  # type: ignore[no-untyped-def]
        bulleted = [a for a in args if a[:1] == "-" and a[1:2].isspace()]
        if bulleted and "--" not in args:
            args = [a for a in args if a not in bulleted] + ["--", *bulleted]
        return super().parse_args(ctx, args)


def register(app: typer.Typer) -> None:
    @app.command(epilog=EXAMPLE, cls=_QuestionCommand)
    @friendly
    @with_output()
    def solve(question: QuestionArg, out: Output) -> None:
        """Read a question as printed (pasted from the notes or a sheet) and solve it (§1.1–1.4).

        Says in one line how it read the question, then solves it as plane, box, sphere,
        reflect or normal would.
        """
        from ..api import solve_text
        from ..errors import RaysolveError
        from ..parse.question import MAX_LENGTH, read_question
        from ..parse.question.messages import say
        from ..render.reading import ReadingNote

        text = sys.stdin.read(MAX_LENGTH + 1) if question == "-" else question
        reading = read_question(text)
        if reading.exact_only and out.mode != Mode.exact:
            raise RaysolveError(say("mode"))
        solution = solve_text(reading.kind, mode=out.mode.value, **reading.inputs)
        finish(solution, out, ReadingNote(reading))
