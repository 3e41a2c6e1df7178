"""The options every solving command shares, and what to do with a solution once it is solved.

Heavy parts load only when their option is used: numpy for --mode float|adaptive, jinja2 for
--format, matplotlib for --plot, the checker for --check. A plain solve imports none of them.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum
from typing import Annotated

import typer

from ..core.results import Solution
from ..errors import RaysolveError
from .common import console, print_json


class Mode(StrEnum):
    exact = "exact"
    float = "float"
    adaptive = "adaptive"


class DocFormat(StrEnum):
    md = "md"
    tex = "tex"
    html = "html"


ModeOpt = Annotated[
    Mode,
    typer.Option(
        "--mode",
        help="exact (sympy), float (float64, stable formulas) or adaptive "
        "(floats with a rigorous bound, exact where a decision is too close).",
    ),
]
CheckOpt = Annotated[
    str | None,
    typer.Option("--check", metavar="ANSWER", help="Check a student's answer to this problem."),
]
ToleranceOpt = Annotated[
    float | None,
    typer.Option(
        "--tolerance", metavar="REL", help="With --check: a relative tolerance for decimals."
    ),
]
FormatOpt = Annotated[
    DocFormat | None,
    typer.Option("--format", help="Write the worked solution as md, tex or html."),
]
OutputOpt = Annotated[
    str | None, typer.Option("--output", "-o", metavar="FILE", help="With --format: the file.")
]
ForceOpt = Annotated[bool, typer.Option("--force", help="Overwrite an existing output file.")]
PlotOpt = Annotated[
    str | None, typer.Option("--plot", metavar="FILE", help="Draw the problem to FILE.png|.svg.")
]
NoDiagramsOpt = Annotated[
    bool, typer.Option("--no-diagrams", help="With --format: leave out the picture.")
]


@dataclass(frozen=True)
class Output:
    """What the user asked for beyond the solution itself."""

    json: bool = False
    plain: bool = False
    mode: Mode = Mode.exact
    check: str | None = None
    tolerance: float | None = None
    format: DocFormat | None = None
    output: str | None = None
    force: bool = False
    plot: str | None = None
    no_diagrams: bool = False


def in_mode(solution: Solution, mode: Mode) -> Solution:
    """The same problem solved in ``mode`` (the exact solution is already at hand)."""
    if mode == Mode.exact:
        return solution
    from ..numeric.modes import solve_in_mode

    return solve_in_mode(solution.kind, solution.problem, mode.value)


def finish(solution: Solution, out: Output) -> None:
    """Print, check, draw or write the solved problem as the options ask."""
    if out.output is not None and out.format is None:
        raise RaysolveError("--output needs --format md, tex or html")
    if out.plot is not None:
        from ..render.documents import save_plot

        save_plot(solution, out.plot, out.force)
    if out.check is not None:
        _check(solution, out)
        return
    if out.format is not None:
        from ..render.documents import emit_solution

        text = emit_solution(
            solution, out.format.value, out.output, out.force, diagrams=not out.no_diagrams
        )
        if text is not None:
            typer.echo(text, nl=False)
        return
    if out.json:
        from ..render.jsonout import solution_json

        data = solution_json(solution)
        if out.mode != Mode.exact:
            from ..numeric.modes import mode_info

            data["mode"] = mode_info(solution)
        print_json(data)
        return
    from ..render.terminal import DerivationView

    console(out.plain).print(DerivationView(solution.derivation, plain=out.plain))


def _check(solution: Solution, out: Output) -> None:
    """--check ANSWER: the verdict, and exit code 0 when right, 1 when wrong."""
    from ..check import check_solution
    from ..check.verdict import verdict_json
    from ..render.verdict import VerdictView

    verdict = check_solution(solution, out.check, out.tolerance)
    if out.json:
        print_json(verdict_json(verdict))
    else:
        console(out.plain).print(VerdictView(verdict, plain=out.plain))
    if not verdict.correct:
        raise typer.Exit(1)
