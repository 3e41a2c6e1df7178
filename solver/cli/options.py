"""The options every solving command shares, and what to do with a solution once it is solved.

Heavy parts load only when their option is used: numpy for --mode float|adaptive, jinja2 for
--format, matplotlib for --plot FILE.png, the checker for --check. A plain solve imports none
of them.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from enum import StrEnum
from functools import wraps
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Protocol, get_type_hints

import typer

from ..errors import RaysolveError
from ..record import frozen
from ..words import message
from .common import JsonOpt, PlainOpt, err_console, print_json
from .streams import print_line, print_view

if TYPE_CHECKING:
    from ..core.results import Solution


class Mode(StrEnum):
    exact = "exact"
    float = "float"
    adaptive = "adaptive"


class DocFormat(StrEnum):
    md = "md"
    tex = "tex"
    html = "html"


#: the format each file ending means (generate, practice and their -o, --answers)
ENDINGS = {".md": "md", ".markdown": "md", ".tex": "tex", ".html": "html", ".htm": "html"}
_MEANS = {"md": "Markdown", "tex": "LaTeX", "html": "HTML"}


def format_for(asked: DocFormat | None, output: str | None) -> DocFormat:
    """The document's format: --format if given, else the file's ending, else HTML (stdout).

    A --format that contradicts the file's ending (``--format html -o x.tex``) is refused, and
    so is a file whose ending means no format when --format does not say which.
    """
    ending = Path(output).suffix.lower() if output else ""
    implied = ENDINGS.get(ending)
    if asked is not None:
        if implied is not None and implied != asked.value:
            raise RaysolveError(
                message(
                    "format-contradicts-file",
                    format=asked.value,
                    file=output,
                    ending=ending,
                    means=_MEANS[implied],
                )
            )
        return asked
    if output is None:
        return DocFormat.html
    if implied is None:
        endings = ", ".join(ENDINGS)
        raise RaysolveError(message("format-unknown-ending", file=output, endings=endings))
    return DocFormat(implied)


def implied_format(output: Path | str | None, asked: DocFormat | None = None) -> str | None:
    """The document format of a file: ``asked`` (refused when the file's ending means another
    one, as :func:`format_for` refuses it), else its ending's, else None (plain text)."""
    if asked is not None:
        return format_for(asked, str(output) if output is not None else None).value
    return ENDINGS.get(Path(output).suffix.lower()) if output is not None else None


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
from .working import WorkingOpt  # noqa: E402  (check --working: one option, one call)

NoDiagramsOpt = Annotated[
    bool, typer.Option("--no-diagrams", help="With --format: leave out the picture.")
]


_OPTIONS: dict[str, tuple[object, object]] = {
    "mode": (ModeOpt, Mode.exact),
    "check": (CheckOpt, None),
    "tolerance": (ToleranceOpt, None),
    "format": (FormatOpt, None),
    "output": (OutputOpt, None),
    "force": (ForceOpt, False),
    "plot": (PlotOpt, None),
    "no_diagrams": (NoDiagramsOpt, False),
    "working": (WorkingOpt, None),
    "json": (JsonOpt, False),
    "plain": (PlainOpt, False),
}


def with_output(modes: bool = True) -> Callable[[Callable], Callable]:
    """Give a solving command the shared options, handed to it as one ``out: Output``.

    The command declares only its own inputs and ``out``; typer sees the full signature.
    ``modes=False`` leaves out --mode (for a problem that is always exact).
    """
    names = [n for n in _OPTIONS if modes or n != "mode"]

    def decorate(fn: Callable) -> Callable:
        sig = inspect.signature(fn)
        hints = get_type_hints(fn, include_extras=True)  # the real Annotated[...] objects
        own = [
            p.replace(annotation=hints.get(p.name, p.annotation))
            for p in sig.parameters.values()
            if p.name != "out"
        ]
        extra = [
            inspect.Parameter(
                n, inspect.Parameter.KEYWORD_ONLY, default=_OPTIONS[n][1], annotation=_OPTIONS[n][0]
            )
            for n in names
        ]

        @wraps(fn)
        def command(*args: Any, **kwargs: Any) -> Any:
            out = Output(**{n: kwargs.pop(n) for n in names})
            return fn(*args, out=out, **kwargs)

        command.__signature__ = sig.replace(parameters=own + extra)  # type: ignore[attr-defined]
        command.__annotations__ = {
            **{p.name: p.annotation for p in own},
            **{n: _OPTIONS[n][0] for n in names},
            "return": None,
        }
        return command

    return decorate


@frozen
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
    working: str | None = None


class Note(Protocol):
    """A line said before the solution (how a pasted question was read), and its JSON fields."""

    def line(self, plain: bool) -> str: ...

    def fields(self) -> dict[str, Any]: ...

    def asks(self) -> tuple[str, ...]: ...


def _say(note: Note | None, out: Output, stderr: bool = False, gap: bool = True) -> None:
    """The note's one line (never wrapped) and a blank line: on stdout, or on stderr when
    stdout is a document."""
    if note is None:
        return
    if stderr:
        err_console().print(note.line(out.plain), markup=False, soft_wrap=True)
        return
    print_line(note.line(out.plain), out.plain)
    if gap:
        print_line("", out.plain)


def _refuse(out: Output) -> None:
    """Every option combination and every output file checked before anything is written."""
    if out.output is not None and out.format is None:
        raise RaysolveError("--output needs --format md, tex or html")
    if out.tolerance is not None and out.check is None and out.working is None:
        raise RaysolveError("--tolerance goes with --check ANSWER")
    if out.working is not None and (out.format is not None or out.plot is not None):
        raise RaysolveError("--working prints a checked working; leave out --format and --plot")
    if out.no_diagrams and out.format is None:
        raise RaysolveError("--no-diagrams goes with --format md, tex or html")
    if out.check is not None and out.format is not None:
        raise RaysolveError("--check prints a verdict; leave out --format (or check separately)")
    if out.json and out.format is not None:
        raise RaysolveError("--json prints the solution as JSON; leave out --format (or --json)")
    if out.plot is not None and not str(out.plot).lower().endswith(".svg"):
        need_matplotlib("--plot")  # a PNG is drawn with matplotlib; an SVG needs nothing
    if out.plot is not None or out.output is not None:  # fileout (and its secrets) only then
        from ..fileout import check_outputs

        svg = out.plot is not None and str(out.plot).lower().endswith(".svg")
        endings = (".svg" if svg else ".png", f".{out.format or 'md'}")
        check_outputs(out.plot, out.output, force=out.force, ending=endings, options=_RENAME)


#: what a file named by both --plot and --output says to rename
_RENAME = "--plot or --output"


def need_matplotlib(option: str) -> None:
    """Refuse ``option`` in one line, saying how to install the extra, when matplotlib is not
    installed (a plain ``pip install .`` has none): not an internal error later."""
    try:
        import matplotlib  # noqa: F401  (only when a picture is asked for)
    except ImportError:
        raise RaysolveError(message("needs-matplotlib", option=option)) from None


def finish(solution: Solution, out: Output, note: Note | None = None) -> None:
    """Print, check, draw or write the solved problem as the options ask (``note``: a line
    said first, or fields added to the JSON)."""
    _refuse(out)
    if out.working is not None:  # the working checked line by line (and --check as its answer)
        from .working import run_solution

        raise typer.Exit(
            run_solution(solution, out.working, out.check, out.tolerance, out.json, out.plain)
        )
    verdict = _verdict(solution, out, note) if out.check is not None else None  # may refuse it
    if out.plot is not None:
        from ..render.documents import save_plot

        save_plot(solution, out.plot, out.force)
    if verdict is not None:
        _show_verdict(verdict, out, note)
        return
    if out.format is not None:
        from ..render.documents import emit_solution

        text = emit_solution(
            solution, out.format.value, out.output, out.force, diagrams=not out.no_diagrams
        )
        _say(note, out, stderr=text is not None, gap=False)
        if text is not None:
            typer.echo(text, nl=False)
        return
    if out.json:
        from ..render.jsonout import solution_json

        data = solution_json(solution)
        if out.mode != Mode.exact:
            from ..modes import mode_info

            data["mode"] = mode_info(solution)
        print_json({**data, **(note.fields() if note else {})})
        return
    from ..render.terminal import DerivationView

    _say(note, out)
    print_view(DerivationView(solution.derivation, plain=out.plain), out.plain, crop=False)


def _verdict(solution: Solution, out: Output, note: Note | None = None):
    """--check ANSWER marked (with what the question asks, when a pasted question was read:
    its side, its point met first); an unreadable answer is bad input (one JSON object with
    --json)."""
    from ..check import check_solution

    require = note.asks() if note is not None else ()
    try:
        return check_solution(solution, out.check, out.tolerance, require=require)
    except RaysolveError as err:
        if out.json:  # bad input is still one JSON object, as with 'raysolve check --json'
            from ..check.jsonout import error_json

            print_json(error_json(out.check, str(err)))
        raise


def _show_verdict(verdict, out: Output, note: Note | None = None) -> None:
    """The verdict, and exit code 0 when right, 1 when wrong."""
    from ..check.jsonout import verdict_json
    from ..render.verdict import VerdictView

    if out.json:
        print_json({**verdict_json(verdict), **(note.fields() if note else {})})
    else:
        _say(note, out)
        print_view(VerdictView(verdict, plain=out.plain), out.plain)
    if not verdict.correct:
        raise typer.Exit(1)
