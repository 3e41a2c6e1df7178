"""``raysolve generate``: worked solutions of catalogue exercises as Markdown, LaTeX or HTML."""

from __future__ import annotations

import sys
from typing import Annotated

import typer

from .. import catalogue
from ..errors import RaysolveError, shown
from ..fileout import check_outputs
from .common import err_console, fail, friendly
from .options import DocFormat, format_for
from .working import WorkingOpt, with_working

EXAMPLE = (
    "Examples: raysolve generate plane-example sphere-example --format html -o worked.html ; "
    "raysolve generate --all --format tex -o solutions.tex"
)


FormatOpt = Annotated[
    DocFormat | None,
    typer.Option(
        "--format",
        "-f",
        help="md (LaTeX maths), tex (pdflatex) or html (MathML); "
        "default: -o FILE's ending (.md, .tex, .html), html on stdout.",
    ),
]
OutputOpt = Annotated[
    str | None,
    typer.Option("--output", "-o", metavar="FILE", help="Write to FILE instead of stdout."),
]
ForceOpt = Annotated[bool, typer.Option("--force", help="Overwrite FILE if it exists.")]
NoDiagramsOpt = Annotated[
    bool, typer.Option("--no-diagrams", help="Leave out the 3-D pictures (HTML and Markdown).")
]


def register(app: typer.Typer) -> None:
    @app.command(epilog=EXAMPLE)
    @friendly(seconds=0)  # catalogue ids, nothing typed to hang on; --all takes its time
    def generate(
        ids: Annotated[
            list[str] | None,
            typer.Argument(metavar="[ID ...]", help="Exercise ids from 'raysolve exercise list'."),
        ] = None,
        all_: Annotated[bool, typer.Option("--all", help="Every exercise of the notes.")] = False,
        format: FormatOpt = None,
        output: OutputOpt = None,
        force: ForceOpt = False,
        no_diagrams: NoDiagramsOpt = False,
        title: Annotated[str | None, typer.Option("--title", help="The document's title.")] = None,
        working: WorkingOpt = None,
    ) -> None:
        """Write worked solutions of exercises, with their errata and diagrams, as a document."""
        from ..render.documents import (  # jinja2 loads only when a document is asked for
            diagrams_available,
            exercise_item,
            render_document,
            write_document,
        )
        from .progress import progress

        format = _format(format, output, force)  # and -o FILE checked, before the work
        ids = list(ids or [])
        if all_ and ids:
            raise fail("give exercise ids or --all, not both")
        if not all_ and not ids:
            raise fail("give one or more exercise ids, or --all for every one")
        exercises = (
            list(catalogue.catalogue().values()) if all_ else [catalogue.get(i) for i in ids]
        )
        diagrams = not no_diagrams and format is not DocFormat.tex
        if diagrams and not diagrams_available(format.value):
            err_console().print(
                "raysolve: note: matplotlib is not installed, so the document has no diagrams "
                "(pip install 'raysolve[plot]')",
                markup=False,
            )
            diagrams = False
        with progress("writing", len(exercises), "solutions") as done:
            items = [exercise_item(e) for e in exercises]
            if working is not None:  # one exercise's solution with a student's working checked
                items = with_working(items, working, format.value)
            text = render_document(items, format.value, diagrams=diagrams, title=title, done=done)
        if output is None:
            sys.stdout.write(text)
            return
        path = write_document(text, output, force)
        err_console().print(f"wrote {shown(str(path))}", markup=False, soft_wrap=True)


def _format(asked: DocFormat | None, output: str | None, force: bool) -> DocFormat:
    """The document's format, decided once (:func:`format_for`: --format, else -o FILE's
    ending; HTML on stdout), and -o FILE checked before the work, a folder's suggested name
    taking that format's ending."""
    try:
        decided = format_for(asked, output)
    except RaysolveError:  # -o FILE names no format: the file's own refusal first, if any
        if output is not None:  # a folder: a name in it with the format had it no -o FILE
            check_outputs(output, force=force, ending=f".{format_for(asked, None).value}")
        raise
    if output is not None:
        check_outputs(output, force=force, ending=f".{decided.value}")
    return decided
