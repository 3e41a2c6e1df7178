"""``raysolve solve "QUESTION"``: a question pasted as printed, read and solved as the matching
command would solve it, with the same options (``with_output``) and the same output path.

The reader is imported when the command runs, so the other commands start no slower.
"""

from __future__ import annotations

from typing import Annotated

import typer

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


def register(app: typer.Typer) -> None:
    @app.command(epilog=EXAMPLE)
    @friendly
    @with_output()
    def solve(question: QuestionArg, out: Output) -> None:
        """Read a question as printed (pasted from the notes or a sheet) and solve it (§1.1–1.4).

        Says in one line how it read the question, then solves it as plane, box, sphere,
        reflect or normal would.
        """
        from ..api import solve_text
        from ..errors import RaysolveError
        from ..filein import read_stdin
        from ..parse.question import MAX_LENGTH, read_question
        from ..parse.question.messages import say
        from ..render.reading import ReadingNote

        text = read_stdin(MAX_LENGTH, "question") if question == "-" else question
        reading = read_question(text)
        if reading.exact_only and out.mode != Mode.exact:
            raise RaysolveError(say("mode"))
        solution = solve_text(reading.kind, mode=out.mode.value, **reading.inputs)
        finish(solution, out, ReadingNote(reading))
