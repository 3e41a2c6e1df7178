"""``raysolve check``: mark a student's answer to an exercise, or a whole class from a CSV file."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import BudgetError, RaysolveError, shown
from ..limits import time_limit
from .common import JsonOpt, PlainOpt, console, err_console, fail, friendly, print_json
from .streams import print_view
from .working import WorkingOpt

EPILOG = (
    "Examples: raysolve check plane-example '(5/3, 0, -4/3), behind' ; "
    "raysolve check sphere-example '(-1, 2, 0), (-2, 1, 0)' --json ; "
    "raysolve check --sample answers.csv ; "
    "raysolve check --batch answers.csv --report report.csv --gradebook grades.csv "
    "--course course.toml"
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
        gradebook: Annotated[
            Path | None,
            typer.Option(
                "--gradebook",
                metavar="FILE",
                help="With --batch: write a .csv with one row per student, one column per "
                "exercise.",
            ),
        ] = None,
        course: Annotated[
            Path | None,
            typer.Option(
                "--course",
                metavar="FILE",
                help="A course file (TOML): the number rule, weights and feedback to mark by.",
            ),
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
        budget: Annotated[
            float | None,
            typer.Option(
                "--budget",
                metavar="SECONDS",
                help="With --batch: CPU seconds for the whole batch (default 600; 0: none).",
            ),
        ] = None,
        row_budget: Annotated[
            float | None,
            typer.Option(
                "--row-budget",
                metavar="SECONDS",
                help="With --batch: CPU seconds for one answer (default: the time limit).",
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
            the_course = _course(course)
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
            from ..classwork.batch import SAMPLE
            from ..fileout import write_atomic

            write_atomic(sample, SAMPLE, force=force)
            console(plain).print(f"wrote {shown(str(sample))}", markup=False)
            raise typer.Exit(0)
        if batch is not None:
            if exercise_id is not None or answer is not None:
                raise RaysolveError("give either ID ANSWER or --batch FILE, not both")
            budgets = (row_budget, budget)
            outputs = (report, gradebook)
            raise typer.Exit(
                _batch(batch, outputs, force, tolerance, the_course, budgets, json, plain)
            )
        for name, value in (
            ("--report", report),
            ("--gradebook", gradebook),
            ("--budget", budget),
            ("--row-budget", row_budget),
        ):
            if value is not None:
                raise RaysolveError(f"{name} goes with --batch FILE")
        if working is not None and exercise_id is not None:
            from .working import run_exercise

            raise typer.Exit(
                run_exercise(exercise_id, working, answer, tolerance, json, plain, the_course)
            )
        if exercise_id is None or answer is None:
            raise RaysolveError(
                "give the exercise's id and the answer, e.g. raysolve check plane-example "
                "'(5/3, 0, -4/3), behind' (or --batch FILE)"
            )
        raise typer.Exit(_single(exercise_id, answer, tolerance, the_course, json, plain))


def _course(path: Path | None):
    from ..check.settings import NO_COURSE, load_course

    return NO_COURSE if path is None else load_course(path)


def _single(exercise_id: str, answer: str, tolerance, course, as_json: bool, plain: bool):
    from ..check import check_exercise, verdict_json
    from ..check.jsonout import error_json
    from ..render.verdict import VerdictView

    try:
        with time_limit(what="answer"):
            verdict = check_exercise(exercise_id, answer, tolerance, course=course)
    except (RaysolveError, BudgetError) as err:
        if as_json:
            print_json(error_json(answer, str(err), exercise_id))
        raise
    if as_json:
        print_json(verdict_json(verdict))
    else:
        print_view(VerdictView(verdict, plain), plain)
    return 0 if verdict.correct else 1


def _batch(
    path: Path, outputs, force: bool, tolerance, course, budgets, as_json: bool, plain: bool
) -> int:
    from ..classwork.batch import BATCH_SECONDS, gradebook_csv, report_object, stream_batch
    from ..fileout import check_outputs, write_atomic  # a batch writes files; one answer none
    from ..render.batch import BatchView

    report, gradebook = outputs
    row_budget, budget = budgets
    for seconds, name in ((row_budget, "--row-budget"), (budget, "--budget")):
        if seconds is not None and not seconds >= 0:
            raise RaysolveError(f"{name} must be a number of seconds, 0 or more, not {seconds}")
    if report is not None and report.suffix.lower() not in (".csv", ".json"):
        raise RaysolveError(f"the report must be a .csv or .json file, not {report.name}")
    if gradebook is not None and gradebook.suffix.lower() != ".csv":
        raise RaysolveError(f"the gradebook must be a .csv file, not {gradebook.name}")
    check_outputs(report, gradebook, force=force, options="--report or --gradebook")
    from ..classwork.batchio import MAX_BATCH_BYTES
    from ..filein import read_regular

    try:  # a FIFO or a device is refused at once; a file past the limit before it is read
        data = read_regular(path, MAX_BATCH_BYTES, "batch file")
    except OSError as err:
        raise fail(f"cannot read {path}: {err.strerror or err}") from None
    if len(data) > MAX_BATCH_BYTES:
        raise fail(
            f"{path} is larger than {MAX_BATCH_BYTES // 2**20} MB: raysolve reads a batch file "
            "of at most that; split the class into smaller files"
        )
    from .progress import progress

    with progress("checking", None, "answers", quiet=as_json) as done:
        result, rows = stream_batch(
            data,
            tolerance,
            done,
            course=course,
            row_seconds=row_budget,
            batch_seconds=BATCH_SECONDS if budget is None else budget,
            keep=None,  # kept only for a working column, whose views read the rows
        )
        del data  # the rows are read from the text: the bytes are no longer needed
        if as_json and not result.kept:
            from .batchjson import Spool

            spool = Spool()
            rows = spool.tee(rows)
        _write_report(report, result, rows, force)
    if result.encoding != "UTF-8":
        from ..words import message

        said = message("batch-read-as", file=shown(str(path)), encoding=result.encoding)
        err_console().print(said, markup=False, soft_wrap=True)
    if gradebook is not None:
        write_atomic(gradebook, gradebook_csv(result), force=force)
    if as_json and not result.kept:
        spool.print(result)
    elif as_json:
        print_json(report_object(result))
    else:
        out = console(plain)
        out.print(BatchView(result, plain))
        for written, what in ((report, "Report"), (gradebook, "Gradebook")):
            if written is not None:
                out.print(f"{what} written to {shown(str(written))}", markup=False, soft_wrap=True)
    return result.exit_code


def _write_report(report: Path | None, batch, rows, force: bool) -> None:
    """The report written as the rows are checked and named when the last one is (a batch
    that keeps its rows, for a working column or --json, is checked first, then written)."""
    from ..classwork.report import report_csv, report_csv_lines, report_json, report_json_chunks
    from ..fileout import write_atomic

    json_report = report is not None and report.suffix.lower() == ".json"
    if report is None or batch.kept:
        for _ in rows:
            pass
    if report is None:
        return
    if batch.kept:
        write_atomic(report, report_json(batch) if json_report else report_csv(batch), force=force)
    else:
        chunks = report_json_chunks if json_report else report_csv_lines
        write_atomic(report, chunks(batch, rows), force=force)
