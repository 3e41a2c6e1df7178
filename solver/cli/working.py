"""``--working FILE``: check a student's working line by line (``raysolve check ID --working``,
and every solving command for a problem typed in). Parses, calls, renders; exit 0, 1 or 2."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated

import typer

from ..errors import RaysolveError
from ..limits import time_limit
from .common import console, print_json

if TYPE_CHECKING:  # the CLI's modules load no sympy until a command runs (tests/test_startup.py)
    from ..core.results import Solution

WorkingOpt = Annotated[
    str | None,
    typer.Option(
        "--working",
        metavar="FILE",
        help="Check a student's working, one step a line (FILE, or - for standard input).",
    ),
]


def run_exercise(
    exercise_id: str,
    source: str,
    answer: str | None,
    tolerance: float | None,
    as_json: bool,
    plain: bool,
    course=None,
) -> int:
    """``raysolve check ID [ANSWER] --working FILE`` (``--course``: the course's number rule)."""
    from ..check.settings import NO_COURSE
    from ..check.working import check_exercise_working, read_working

    def run():
        text = read_working(source)
        return check_exercise_working(exercise_id, text, answer, tolerance, course or NO_COURSE)

    return _show(run, exercise_id, as_json, plain)


def run_solution(
    solution: Solution,
    source: str,
    answer: str | None,
    tolerance: float | None,
    as_json: bool,
    plain: bool,
) -> int:
    """``raysolve plane … --working FILE`` (``--check ANSWER`` is the answer to mark, if given)."""
    from ..check.working import check_working, read_working

    def run():
        return check_working(solution, read_working(source), answer=answer, tolerance=tolerance)

    return _show(run, None, as_json, plain)


def _show(run, exercise_id: str | None, as_json: bool, plain: bool) -> int:
    from ..check.working import working_json
    from ..render.working import WorkingView

    try:
        with time_limit(what="working"):
            result = run()
    except RaysolveError as err:
        if as_json:
            print_json({"exercise": exercise_id, "error": str(err)})
        raise
    if as_json:
        print_json(working_json(result))
    else:
        console(plain).print(WorkingView(result, plain))
    return result.exit_code


def with_working(items: list, source: str, fmt: str) -> list:
    """``generate ID --format html --working FILE``: the one item with the working checked."""
    import dataclasses

    from ..check.working import check_exercise_working, read_working

    if len(items) != 1 or fmt != "html":
        raise RaysolveError("--working goes with one exercise id and --format html")
    item = items[0]
    with time_limit(what="working"):
        check = check_exercise_working(item.id, read_working(source))
    return [dataclasses.replace(item, working=check)]
