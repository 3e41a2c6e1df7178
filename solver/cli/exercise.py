"""``raysolve exercise``: the notes' examples and exercises, solved, with their errata."""

from __future__ import annotations

from typing import Annotated

import typer

from .. import catalogue
from .common import JsonOpt, PlainOpt, console, friendly, print_json
from .quick import exercise_list

app = typer.Typer(help="The examples and exercises of the notes, solved step by step.")


def exercise_json(ex: catalogue.Exercise) -> dict:
    from ..render.jsonout import solution_json

    out = solution_json(ex.solve())
    out["id"] = ex.id
    out["section"] = ex.section
    out["question"] = ex.question
    out["input"] = ex.input
    out["printed"] = ex.printed.get("text")
    out["errata"] = [vars(e) for e in ex.errata]
    out["notes"] = list(ex.notes)
    return out


def _show(ex: catalogue.Exercise, plain: bool) -> None:
    from ..render.errata import errata_panel, question_text
    from ..render.terminal import DerivationView

    out = console(plain)
    out.print(question_text(ex, plain))
    out.print()
    out.print(DerivationView(ex.solve().derivation, plain=plain), crop=False)
    panel = errata_panel(ex, plain)
    if panel is not None:
        out.print()
        out.print(panel)


@app.command("list", epilog="Example: raysolve exercise list")
@friendly
def list_(json: JsonOpt = False, plain: PlainOpt = False) -> None:
    """List every example and exercise of the notes, with its id."""
    exercise_list(json, plain)


@app.command(epilog="Example: raysolve exercise show sphere-example")
@friendly
def show(
    exercise_id: Annotated[str, typer.Argument(metavar="ID", help="An id from 'exercise list'.")],
    json: JsonOpt = False,
    plain: PlainOpt = False,
) -> None:
    """Solve one exercise step by step, and show what the notes print and any errata."""
    ex = catalogue.get(exercise_id)
    if json:
        print_json(exercise_json(ex))
        return
    _show(ex, plain)


@app.command("all", epilog="Example: raysolve exercise all --plain > solutions.txt")
@friendly
def all_(json: JsonOpt = False, plain: PlainOpt = False) -> None:
    """Solve every exercise of the catalogue, one after another."""
    items = list(catalogue.catalogue().values())
    if json:
        print_json([exercise_json(e) for e in items])
        return
    for i, ex in enumerate(items):
        if i:
            console(plain).print("-" * 40 if plain else "─" * 40, style="dim")
        _show(ex, plain)
