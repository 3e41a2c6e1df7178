"""``raysolve tutor``: the student writes the working one line at a time and each line is judged
at once; ``hint``, ``why``, ``show``, ``answer``, ``quit`` and ``help`` (or ``?``) at any moment.
Piped, each verdict is printed as its line is read; at a terminal, a prompt with history and
editing. Parses, calls, renders: the session is :class:`solver.tutor.Tutor`."""

from __future__ import annotations

import contextlib
import inspect
import json as jsonlib
import sys
import typing
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Annotated, Any

import typer

from ..errors import RaysolveError
from ..registry import SHAPES
from .common import PlainOpt, console, friendly

#: the commands a session takes (solver.tutor.asking reads a line as one)
COMMANDS = ("hint", "why", "show", "answer", "quit", "help")
EPILOG = (
    "Examples: printf 'x = 1 + t, y = 0, z = -2t\\nhint\\n' | raysolve tutor plane-example ; "
    "raysolve tutor sphere-example --plain ; "
    "raysolve tutor --ray '(1, 0, 0) + t(1, 0, -2)' --plane 'x + 2y - z - 3 = 0' ; "
    "raysolve tutor 'Find where the ray P = (-3, 0, 0) + t(1, 1, 0) meets the sphere "
    "x^2 + y^2 + z^2 = 5.' --transcript session.jsonl --course course.toml"
)


def register(app: typer.Typer) -> None:
    def tutor(
        problem: Annotated[
            str | None,
            typer.Argument(
                metavar="[ID|QUESTION]",
                help="An exercise or practice id, or a question as printed, in quotes.",
            ),
        ] = None,
        ray: Annotated[str | None, typer.Option("--ray", help="The ray.")] = None,
        direction: Annotated[
            str | None, typer.Option("--direction", help="Direction the light travels, v.")
        ] = None,
        mirror: Annotated[str | None, typer.Option("--mirror", help="A mirror plane.")] = None,
        normal: Annotated[str | None, typer.Option("--normal", help="A mirror's normal.")] = None,
        point: Annotated[
            str | None, typer.Option("--point", help="A point on the sphere (with --sphere).")
        ] = None,
        reflect: Annotated[
            bool, typer.Option("--reflect", help="Reflect the ray off the one shape given.")
        ] = False,
        course: Annotated[
            Path | None,
            typer.Option("--course", metavar="FILE", help="A course file: rule and hint costs."),
        ] = None,
        transcript: Annotated[
            Path | None,
            typer.Option("--transcript", metavar="FILE", help="Write the session as JSON lines."),
        ] = None,
        force: Annotated[
            bool, typer.Option("--force", help="Overwrite the transcript file if it exists.")
        ] = False,
        plain: PlainOpt = False,
        **shapes: str | None,
    ) -> None:
        """Work a problem yourself, a line at a time: each line judged at once, hints on request.

        The next step is the first step of the solution you have not reached, in any valid
        order; the session ends when your working states the answer, with a summary."""
        given = {k: v for k, v in shapes.items() if v is not None}
        texts = {"ray": ray, "direction": direction, "mirror": mirror, "normal": normal}
        texts |= {"point": point}
        if transcript is not None:  # refused before the session, as every output file is
            from ..fileout import check_outputs

            check_outputs(transcript, force=force, ending=".jsonl")
        session = _session(problem, texts, given, reflect, course)
        raise typer.Exit(run(session, plain, transcript, force))

    hints = typing.get_type_hints(tutor, include_extras=True)  # resolved here, not in friendly's
    tutor.__annotations__ = hints
    sig = inspect.signature(tutor)
    params = [
        p.replace(annotation=hints[p.name])
        for p in sig.parameters.values()
        if p.kind is not p.VAR_KEYWORD
    ]
    for k in SHAPES.values():
        option = Annotated[str | None, typer.Option(k.option, help=f"e.g. '{k.example}'.")]
        params.append(
            inspect.Parameter(
                k.name, inspect.Parameter.KEYWORD_ONLY, default=None, annotation=option
            )
        )
        tutor.__annotations__[k.name] = option
    tutor.__signature__ = sig.replace(parameters=params)  # type: ignore[attr-defined]
    app.command(epilog=EPILOG)(friendly(seconds=0)(tutor))


def _say(key: str, **values: Any) -> str:
    from ..words import tutor_line

    return tutor_line(key, **values)


def _session(problem, texts: dict, shapes: dict, reflect: bool, course_path) -> Any:
    """The session asked for: by id, by question, or by the solving commands' options."""
    from ..api import Tutor
    from ..tutor import HintCosts
    from ..tutor.course import load

    options: dict[str, Any] = {}
    if course_path is not None:
        options["course"], options["costs"] = load(course_path)
    else:
        options["costs"] = HintCosts()
    typed = {k: v for k, v in texts.items() if v is not None}
    if problem is not None:
        if typed or shapes or reflect:
            raise RaysolveError(_say("too-many"))
        words = problem.split()
        if len(words) == 1 and not set(problem) & set("=()"):
            return Tutor.for_exercise(problem, **options)
        return Tutor.for_question(problem, **options)
    if not typed and not shapes:
        raise RaysolveError(_say("no-problem"))
    if reflect and "ray" not in typed:
        raise RaysolveError(_say("reflect-needs"))
    from ..api import kind_of

    kind = kind_of([*typed, *shapes], reflect=reflect)  # every option used, or refused
    return Tutor.for_problem(kind, **typed, **shapes, **options)


def _lines(prompt: Callable[[], str]) -> Iterator[str]:
    """The student's lines: standard input as it comes when piped; a prompt at a terminal
    (prompt_toolkit when it is installed, else input() with the stdlib's readline)."""
    if not sys.stdin.isatty():
        for raw in sys.stdin:
            yield raw.rstrip("\n")
        return
    ask = _asker()
    while True:
        try:
            yield ask(prompt())
        except EOFError:
            return


def _asker() -> Callable[[str], str]:
    """prompt_toolkit's prompt (history, editing) when it is installed and the output is a
    terminal too; else input(), with the stdlib's readline for history and editing."""
    if sys.stdout.isatty():
        try:
            from prompt_toolkit import PromptSession
        except ImportError:
            pass
        else:
            return PromptSession().prompt
    with contextlib.suppress(ImportError):
        import readline  # noqa: F401  (input() gains history and editing)
    return input


def run(session: Any, plain: bool, transcript: Path | None, force: bool = True) -> int:
    """The session's loop; exit 0 when the working states the answer, 1 otherwise."""
    from ..render import tutor as view
    from ..tutor.asking import request

    out = console(plain)
    say = out.print
    from ..words import ascii_text

    fix = ascii_text if plain else str

    say(ascii_text(session.question) if plain else session.question, markup=False, soft_wrap=True)
    say(_say("intro") if not plain else ascii_text(_say("intro")), markup=False, soft_wrap=True)
    revealed = False
    try:
        prompt = "prompt-plain" if plain else "prompt"
        for raw in _lines(lambda: _say(prompt, number=session.number)):
            if not raw.strip():
                continue
            command = request(raw)  # a command, "Hint?", "I'm stuck": None for working
            if command == "quit":
                break
            if command == "help":
                for row in _commands(fix):
                    say(row, markup=False, soft_wrap=True)
            elif command == "hint":
                say(view.hint(session.hint(), plain), soft_wrap=True)
            elif command == "why":
                say(fix(session.why()), markup=False, soft_wrap=True)
            elif command == "show":
                for row in view.working(session.working(), plain):
                    say(row, soft_wrap=True)
            elif command == "answer":
                student = [c.text for c, _ in session.working()]
                for row in view.reveal(student, session.reveal(), plain):
                    say(row, soft_wrap=True)
                revealed = True
                break
            else:
                say(view.verdict(session.answer(raw), plain), soft_wrap=True)
            if session.done:
                break
    except KeyboardInterrupt:
        pass
    finally:
        if transcript is not None:
            _write(transcript, session.transcript(), force)
    say("")
    summary = session.summary()
    if not revealed:  # a session left with an answer stated that is not yet right says so
        ended = "done" if session.done else "quit-not-right" if summary.answer else "quit"
        say(_say(ended), markup=False)
    for row in view.summary(summary, plain):
        say(row, soft_wrap=True)
    return 0 if session.done else 1


def _commands(fix: Callable[[str], str]) -> list[str]:
    """What ``help`` (or ``?``) prints: the commands the tutor takes, a line each."""
    from ..words import wording

    words = wording()["tutor-commands"]
    width = max(len(c) for c in COMMANDS)
    return [fix(_say("help"))] + [fix(f"  {c:<{width}}  {words[c]}") for c in COMMANDS]


def _write(path: Path, events: list[dict], force: bool) -> None:
    from ..fileout import write_atomic

    text = "".join(jsonlib.dumps(e, ensure_ascii=False) + "\n" for e in events)
    write_atomic(path, text, force=force)


__all__ = ["COMMANDS", "EPILOG", "register", "run"]
