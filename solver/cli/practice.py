"""``raysolve practice``: a fresh, reproducible practice set, with an answer key."""

from __future__ import annotations

import secrets
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from ..errors import RaysolveError, shown
from ..fileout import refuse_existing, write_atomic
from ..practice import KINDS, MAX_SEED, practice_set, student_tag
from .common import JsonOpt, PlainOpt, console, err_console, friendly, print_json
from .options import DocFormat, implied_format

MAX_COUNT = 50
EPILOG = (
    "Examples: raysolve practice sphere --count 3 --seed 42 ; "
    "raysolve practice box --level hard --seed 7 --student 'Ada Byron' --answers key.html ; "
    "raysolve practice plane --seed 1 --format md -o sheet.md --answers key.md"
)


#: the kinds of a practice set, as the registry finds them (each with a generator)
Kind = StrEnum("Kind", {k.replace("-", "_"): k for k in KINDS})


class Level(StrEnum):
    easy = "easy"
    notes = "notes"
    hard = "hard"


def _refuse_existing(paths: list[Path], force: bool) -> None:
    """Check every output before writing any, so a refused run writes nothing."""
    if len(set(paths)) < len(paths):
        raise RaysolveError("-o and --answers must name different files")
    refuse_existing(*paths, force=force)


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


def _write(text: str, path: Path, fmt: str | None, force: bool) -> None:
    if fmt is not None:
        from ..render.documents import write_document

        write_document(text, path, force)
    else:
        write_atomic(path, text, force)


def _check_student(name: str | None) -> str | None:
    if name is not None and not student_tag(name):
        raise typer.BadParameter("a student's name needs at least one letter or digit")
    return name


def register(app: typer.Typer) -> None:
    @app.command(epilog=EPILOG)
    @friendly
    def practice(
        kind: Annotated[Kind, typer.Argument(help="What the problems are about.")],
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
                callback=_check_student, help="A student's name: their own variant of the set."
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
        _refuse_existing([p for p in (output, answers) if p is not None], force)
        chosen = seed if seed is not None else secrets.randbelow(10**6)
        from ..words import wording  # loads the working's model (sympy): not at registration

        problems = practice_set(kind.value, level.value, chosen, count, student)
        what = wording()["practice-titles"][kind.value]
        names = {"what": what, "level": level.value, "seed": chosen}
        whose = "-student" if student else ""  # a student's own variant says whose it is
        if student:
            names["student"] = student
        if json:
            print_json(_set_json(kind.value, level.value, chosen, student, problems))
        else:
            _show_problems(problems, format, output, plain, force, names, count)
        if answers is not None:
            from ..practice.sheet import cli_words

            fmt = implied_format(answers)
            title = cli_words(f"answers-title{whose}", **names)
            key = _answer_key(problems, fmt, title, diagrams)
            _write(key, answers, fmt, force)
            err_console().print(
                cli_words("answers-written", path=shown(str(answers))), markup=False
            )


def _show_problems(problems, fmt, output, plain, force, names, count) -> None:
    from ..practice.sheet import ProblemList, cli_words, render_sheet

    whose = "-student" if "student" in names else ""
    heading = cli_words(f"heading{whose}", count=count, **names)
    doc_fmt = implied_format(output, fmt) if output else (fmt.value if fmt else None)
    if doc_fmt is not None:
        text = render_sheet(problems, doc_fmt, cli_words(f"sheet-title{whose}", **names))
    else:
        text = ProblemList(heading, problems, plain=plain or output is not None).plain_text()
    if output is not None:
        _write(text, output, doc_fmt, force)
        err_console().print(cli_words("sheet-written", path=shown(str(output))), markup=False)
    elif doc_fmt is not None:
        typer.echo(text, nl=False)
    else:
        console(plain).print(ProblemList(heading, problems, plain=plain))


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
