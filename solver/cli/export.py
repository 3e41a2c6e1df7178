"""``raysolve export moodle``: the catalogue or a practice set as a Moodle XML quiz."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from ..errors import RaysolveError, shown
from ..fileout import check_outputs, write_atomic
from ..words import message
from .common import console, friendly
from .practice import KINDS, Level, check_student  # a practice set's options, said once

EPILOG = (
    "Examples: raysolve export moodle --all -o notes.xml ; "
    "raysolve export moodle plane-example sphere-example -o two.xml --course course.toml ; "
    "raysolve export moodle --practice sphere --seed 42 --count 5 -o week3.xml"
)

app = typer.Typer(help="Export exercises to where teachers mark (a Moodle XML quiz).")


class Solution(StrEnum):
    html = "html"
    text = "text"


@app.command(epilog=EPILOG)
@friendly
def moodle(
    ids: Annotated[
        list[str] | None,
        typer.Argument(metavar="[ID]...", help="Exercise or practice ids ('exercise list')."),
    ] = None,
    all_: Annotated[bool, typer.Option("--all", help="Every exercise of the catalogue.")] = False,
    practice: Annotated[
        str | None,
        typer.Option("--practice", click_type=KINDS, help="A practice set of this kind."),
    ] = None,
    level: Annotated[
        Level, typer.Option("--level", help="The practice set's level.")
    ] = Level.notes,
    seed: Annotated[int, typer.Option("--seed", help="The practice set's seed.")] = 0,
    count: Annotated[int, typer.Option("--count", help="Problems in the practice set.")] = 5,
    student: Annotated[
        str | None,
        typer.Option("--student", callback=check_student, help="A student's own practice variant."),
    ] = None,
    output: Annotated[
        Path | None, typer.Option("-o", "--output", help="The .xml file (default: stdout).")
    ] = None,
    force: Annotated[
        bool, typer.Option("--force", help="Overwrite the file if it exists.")
    ] = False,
    course: Annotated[
        Path | None,
        typer.Option(
            "--course", metavar="FILE", help="A course file: its number rule and weights."
        ),
    ] = None,
    solution: Annotated[
        Solution,
        typer.Option("--solution", help="The worked solution as html (MathML) or plain text."),
    ] = Solution.html,
    category: Annotated[
        str, typer.Option("--category", help="The question bank category to import into.")
    ] = "raysolve",
) -> None:
    """Write exercises as a Moodle XML quiz: a numerical blank per number, with the tolerance
    of the number rule, and the worked solution as each question's general feedback."""
    from .. import catalogue
    from ..check.settings import NO_COURSE, load_course
    from ..export.moodle import quiz_xml

    if student is not None and practice is None:
        raise RaysolveError(message("export-student-alone"))
    if any(part.strip() in ("", ".", "..") for part in category.split("/")):
        raise RaysolveError(message("export-category", category=repr(shown(category))))
    if output is not None:
        check_outputs(output, force=force, ending=".xml")
    chosen = [catalogue.find(i) for i in ids or []]
    if all_:
        chosen += list(catalogue.catalogue().values())
    if practice is not None:
        if not 1 <= count <= 50:
            raise RaysolveError(f"--count must be from 1 to 50, not {count}")
        from ..practice import practice_set

        chosen += practice_set(practice, level.value, seed, count, student)
    if not chosen:
        raise RaysolveError("say what to export: exercise ids, --all, or --practice KIND")
    if output is not None and output.suffix.lower() != ".xml":
        raise RaysolveError(f"a Moodle quiz is an .xml file, not {output.name}")
    the_course = NO_COURSE if course is None else load_course(course)
    text = quiz_xml(chosen, the_course, category=category, solution=solution.value)
    if output is None:
        typer.echo(text, nl=False)
        return
    write_atomic(output, text, force=force)
    console().print(
        f"wrote {shown(str(output))} ({len(chosen)} questions)", markup=False, soft_wrap=True
    )


def register(app_: typer.Typer) -> None:
    """Add the ``export`` command group to the raysolve app."""
    app_.add_typer(app, name="export")
