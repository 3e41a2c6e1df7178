"""``raysolve check``: mark a student's answer to an exercise, or a whole class from a CSV file."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import RaysolveError
from ..fileout import refuse_existing, write_atomic
from ..limits import time_limit
from .common import JsonOpt, PlainOpt, console, fail, friendly, print_json
from .working import WorkingOpt

EPILOG = (
    "Examples: raysolve check plane-example '(5/3, 0, -4/3), behind' ; "
    "raysolve check sphere-example '(-1, 2, 0), (-2, 1, 0)' --json ; "
    "raysolve check --sample answers.csv ; "
    "raysolve check --batch answers.csv --report report.csv"
)


def register(app: typer.Typer) -> None:
    """Add the ``check`` command to ``app``."""

    @app.command(epilog=EPILOG)
    @friendly(seconds=0)  # each answer has its own time limit, not the whole batch
    def check(
        exercise_id: Annotated[
            str | None, typer.Argument(metavar="ID", help="An id from 'exercise list'.")
        ] = None,
        answer: Annotated[
            str | None,
            typer.Argument(metavar="ANSWER", help="The answer, e.g. '(5/3, 0, -4/3), behind'."),
        ] = None,
        batch: Annotated[
            Path | None,
            typer.Option("--batch", help="A CSV file with columns student,exercise,answer."),
        ] = None,
        report: Annotated[
            Path | None,
            typer.Option("--report", help="Write the batch report to this .csv or .json file."),
        ] = None,
        sample: Annotated[
            Path | None,
            typer.Option(
                "--sample",
                metavar="FILE",
                help="Write a small answers file (the columns a batch needs) to start from.",
            ),
        ] = None,
        force: Annotated[
            bool, typer.Option("--force", help="Overwrite the report file if it exists.")
        ] = False,
        tolerance: Annotated[
            float | None,
            typer.Option(
                "--tolerance",
                metavar="REL",
                help="Accept numbers within this relative tolerance (e.g. 0.01) instead of "
                "the digits rule.",
            ),
        ] = None,
        json: JsonOpt = False,
        plain: PlainOpt = False,
        working: WorkingOpt = None,
    ) -> None:
        """Check an answer: right or not, the score, and what the mistake is (exit 0, 1 or 2)."""
        from ..check import rules_for  # the checker loads only when it is used

        try:
            rules_for(tolerance)  # a bad --tolerance is bad input before anything is read
        except RaysolveError as err:
            if json:
                from ..check.jsonout import error_json

                print_json(error_json(answer or "", str(err), exercise_id))
            raise
        if working is not None and (batch is not None or sample is not None):
            raise RaysolveError("--working FILE goes with an exercise's ID (a batch has a column)")
        if sample is not None:
            if exercise_id is not None or answer is not None or batch is not None:
                raise RaysolveError("--sample FILE goes on its own")
            from ..check.batch import SAMPLE

            write_atomic(sample, SAMPLE, force=force)
            console(plain).print(f"wrote {sample}", markup=False)
            raise typer.Exit(0)
        if batch is not None:
            if exercise_id is not None or answer is not None:
                raise RaysolveError("give either ID ANSWER or --batch FILE, not both")
            raise typer.Exit(_batch(batch, report, force, tolerance, json, plain))
        if report is not None:
            raise RaysolveError("--report goes with --batch FILE")
        if working is not None and exercise_id is not None:
            from .working import run_exercise

            raise typer.Exit(run_exercise(exercise_id, working, answer, tolerance, json, plain))
        if exercise_id is None or answer is None:
            raise RaysolveError(
                "give the exercise's id and the answer, e.g. raysolve check plane-example "
                "'(5/3, 0, -4/3), behind' (or --batch FILE)"
            )
        raise typer.Exit(_single(exercise_id, answer, tolerance, json, plain))


def _single(exercise_id: str, answer: str, tolerance: float | None, as_json: bool, plain: bool):
    from ..check import check_exercise, verdict_json
    from ..check.jsonout import error_json
    from ..render.verdict import VerdictView

    try:
        with time_limit(what="answer"):
            verdict = check_exercise(exercise_id, answer, tolerance)
    except RaysolveError as err:
        if as_json:
            print_json(error_json(answer, str(err), exercise_id))
        raise
    if as_json:
        print_json(verdict_json(verdict))
    else:
        console(plain).print(VerdictView(verdict, plain))
    return 0 if verdict.correct else 1


def _batch(path: Path, report: Path | None, force: bool, tolerance, as_json: bool, plain: bool):
    from ..check.batch import report_csv, report_json, report_object, run_batch
    from ..render.verdict import BatchView

    if report is not None:
        if report.suffix.lower() not in (".csv", ".json"):
            raise RaysolveError(f"the report must be a .csv or .json file, not {report.name}")
        refuse_existing(report, force=force)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as err:
        raise fail(f"cannot read {path}: {err.strerror or err}") from None
    except UnicodeDecodeError:
        raise fail(f"{path} is not a UTF-8 text file") from None
    from ..render.progress import progress

    with progress("checking", None, "answers", quiet=as_json) as done:
        result = run_batch(text, tolerance, done)
    if report is not None:
        data = report_json(result) if report.suffix.lower() == ".json" else report_csv(result)
        write_atomic(report, data, force=force)
    if as_json:
        print_json(report_object(result))
    else:
        out = console(plain)
        out.print(BatchView(result, plain))
        if report is not None:
            out.print(f"Report written to {report}", markup=False)
    return result.exit_code
