"""``raysolve practice``: a fresh, reproducible practice set, with an answer key."""

from __future__ import annotations

import secrets
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from ..errors import RaysolveError, shown
from ..fileout import check_outputs, write_all
from ..practice import MAX_SEED, kinds, practice_set, student_tag
from .common import JsonOpt, PlainOpt, console, err_console, friendly, print_json
from .options import DocFormat, implied_format

MAX_COUNT = 50
EPILOG = (
    "Examples: raysolve practice sphere --count 3 --seed 42 ; "
    "raysolve practice box --level hard --seed 7 --student 'Ada Byron' --answers key.html ; "
    "raysolve practice plane --seed 1 --format md -o sheet.md --answers key.md"
)


def _choice() -> type:
    """The choice type of the click typer runs on: typer's own (it carries its click since
    0.2x), else click's, as :func:`.common._click_exception` finds its exceptions."""
    try:
        from typer._types import TyperChoice

        return TyperChoice
    except ImportError:  # an older typer, on click itself
        import click

        return click.Choice


class _Kinds(_choice()):  # type: ignore[misc]
    """The kinds of a practice set, as the registry finds them (each with a generator) when
    the command runs, so a shape registered at run time is one."""

    def __init__(self) -> None:
        super().__init__((), case_sensitive=True)

    @property
    def choices(self) -> tuple[str, ...]:
        return kinds()

    @choices.setter
    def choices(self, _: object) -> None:
        pass


#: the choice of a practice set's kind (``practice KIND``, ``export moodle --practice KIND``)
KINDS = _Kinds()


class Level(StrEnum):
    easy = "easy"
    notes = "notes"
    hard = "hard"


#: what a file named twice says to rename (fileout.check_outputs decides it, before the work
#: for -o and --answers, and again with their diagrams as they are written)
RENAME = "-o or --answers"


def _check_outputs(output: Path | None, answers: Path | None, fmt, force: bool) -> None:
    """Check every output before writing or printing any, so a refused run leaves nothing."""
    endings = [implied_format(path, asked) for path, asked in ((output, fmt), (answers, None))]
    suggested = tuple(f".{ending or 'txt'}" for ending in endings)
    check_outputs(output, answers, force=force, ending=suggested, options=RENAME)


def _files(text: str, path: Path, fmt: str | None, force: bool) -> list[tuple]:
    """What writing ``text`` to ``path`` writes: a document with its diagrams, or plain text."""
    if fmt is None:
        return [(path, text)]
    from ..render.documents import document_files

    return document_files(text, path, force)


def _answer_key(problems, fmt: str | None, title: str, diagrams: bool) -> str:
    """Every problem with its full worked solution and its one-line answer (what the ray does):
    a document, or plain text."""
    from ..practice.summary import answer, answer_text

    if fmt is not None:
        from dataclasses import replace

        from ..render.documents import exercise_item, render_document

        items = []
        for ex in problems:
            item = exercise_item(ex)
            items.append(replace(item, answer=answer(item.solution)))
        return render_document(items, fmt, diagrams=diagrams, title=title)
    from ..render.terminal import DerivationView

    parts = [title, "=" * len(title)]
    for i, ex in enumerate(problems, 1):
        solution = ex.solve()
        parts += ["", f"{i}. {ex.id}", ex.question, ""]
        parts.append(DerivationView(solution.derivation, decimals=False).plain_text())
        parts += ["", answer_text(solution)]
        parts += [""] + [f"{name} = {value}" for name, value in ex.answer.items()]
        parts += list(ex.notes)
    return "\n".join(parts) + "\n"


def check_student(name: str | None) -> str | None:
    """``--student``: a name with a letter or digit (its tag is what ids carry); the one rule
    for every command that takes one (practice, export moodle)."""
    if name is not None and not student_tag(name):
        raise typer.BadParameter("a student's name needs at least one letter or digit")
    return name


def register(app: typer.Typer) -> None:
    @app.command(epilog=EPILOG)
    @friendly
    def practice(
        kind: Annotated[str, typer.Argument(click_type=KINDS, help="What the problems are about.")],
        count: Annotated[
            int, typer.Option("--count", "-n", min=1, max=MAX_COUNT, help="How many problems.")
        ] = 5,
        seed: Annotated[
            int | None,
            typer.Option(
                min=0, max=MAX_SEED - 1, help="The set's seed: the same seed, the same set."
            ),
        ] = None,
        level: Annotated[
            Level, typer.Option(help="easy: whole numbers; notes: as the notes; hard: edge cases.")
        ] = Level.notes,
        student: Annotated[
            str | None,
            typer.Option(
                callback=check_student, help="A student's name: their own variant of the set."
            ),
        ] = None,
        format: Annotated[
            DocFormat | None, typer.Option("--format", help="Write the problems as a document.")
        ] = None,
        output: Annotated[
            Path | None, typer.Option("--output", "-o", help="Write the problems to this file.")
        ] = None,
        answers: Annotated[
            Path | None,
            typer.Option(
                help="Write the answer key with worked solutions: .md, .tex or .html by the "
                "file's name, plain text for any other name."
            ),
        ] = None,
        force: Annotated[bool, typer.Option(help="Overwrite existing files.")] = False,
        diagrams: Annotated[
            bool, typer.Option("--diagrams/--no-diagrams", help="Diagrams in the answer key.")
        ] = True,
        json: JsonOpt = False,
        plain: PlainOpt = False,
    ) -> None:
        """New practice problems in the notes' style, each with an id, and an answer key."""
        if json and (format or output):
            raise RaysolveError("--json prints the set; leave out --format and -o")
        _check_outputs(output, answers, format, force)
        chosen = seed if seed is not None else secrets.randbelow(10**6)
        from ..practice.sheet import cli_words
        from ..words import wording  # loads the working's model (sympy): not at registration

        problems = practice_set(kind, level.value, chosen, count, student)
        what = wording()["practice-titles"][kind]
        names = {"what": what, "level": level.value, "seed": chosen}
        whose = "-student" if student else ""  # a student's own variant says whose it is
        if student:
            names["student"] = student
        # Everything is made, and every file checked, before anything is written or printed.
        files, said = [], []
        sheet = None if json else _sheet(problems, format, output, plain, names, count)
        if output is not None and sheet is not None:
            files += _files(sheet[1], output, sheet[0], force)
            said.append(cli_words("sheet-written", path=shown(str(output))))
        if answers is not None:
            fmt = implied_format(answers)
            title = cli_words(f"answers-title{whose}", **names)
            files += _files(_answer_key(problems, fmt, title, diagrams), answers, fmt, force)
            said.append(cli_words("answers-written", path=shown(str(answers))))
        _write_all(files, force)
        if json:
            print_json(_set_json(kind, level.value, chosen, student, problems))
        elif output is None and sheet is not None:
            if sheet[0] is not None:
                typer.echo(sheet[1], nl=False)
            else:
                console(plain).print(sheet[1])
        for line in said:
            err_console().print(line, markup=False)


def _sheet(problems, fmt, output, plain, names, count) -> tuple:
    """The problems as they are shown: (document format, its text), or (None, the plain text
    to write or the renderable to print)."""
    from ..practice.sheet import ProblemList, cli_words, render_sheet

    whose = "-student" if "student" in names else ""
    heading = cli_words(f"heading{whose}", count=count, **names)
    doc_fmt = implied_format(output, fmt) if output else (fmt.value if fmt else None)
    if doc_fmt is not None:
        return doc_fmt, render_sheet(problems, doc_fmt, cli_words(f"sheet-title{whose}", **names))
    if output is not None:
        return None, ProblemList(heading, problems, plain=True).plain_text()
    return None, ProblemList(heading, problems, plain=plain)


def _write_all(files: list[tuple], force: bool) -> None:
    """The sheet, the key and their diagrams, written as one: all of them or none (a diagram
    named as the sheet is refused as one file named twice)."""
    if files:
        write_all(files, force, options=RENAME)


def _set_json(kind: str, level: str, seed: int, student: str | None, problems) -> dict:
    """The set as JSON; ``answer`` holds the key's parts (the ``status`` is the ray's),
    ``summary`` the one-line answer saying what the ray does, as --plain writes it."""
    from ..practice.summary import answer_text

    return {
        "kind": kind,
        "level": level,
        "seed": seed,
        "student": student_tag(student) or None,
        "problems": [
            {
                "id": ex.id,
                "section": ex.section,
                "title": ex.title,
                "question": ex.question,
                "input": ex.input,
                "answer": ex.answer,
                "summary": answer_text(ex.solve(), "ascii"),
                "notes": list(ex.notes),
            }
            for ex in problems
        ],
    }
