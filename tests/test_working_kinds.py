"""Every registered problem kind, through the registry (not a list of names), with every shared
option its command takes: --json, --plain, --mode, --check, --working, --format, --plot. None
ends in an internal error; each exits 0 or 1 (checked) or 0 (solved), and --json prints one
JSON object whatever happens. And each kind's own example, as typed in, printed and copied
back into --working, is a right working: every line follows or is a note, the answer right."""

from __future__ import annotations

import json

import pytest
import typer
from typer.testing import CliRunner

from solver import problems, registry
from solver.cli.app import app
from solver.problems import Family
from tests.test_working_roundtrip import working_lines

SPHERE = "x^2 + y^2 + z^2 = 9"


def _commands() -> dict[str, list[str]]:
    """A command line for each problem kind, built from the registry's examples."""
    out: dict[str, list[str]] = {}
    for name, k in registry.SHAPES.items():
        shape = [k.option, k.example, "--ray", k.ray]
        out[name] = [name, *shape]
        out[problems.KINDS[f"reflect-{name}"].name] = ["reflect", *shape]
    for name, p in problems.KINDS.items():
        if p.family is Family.REFLECT:
            out[name] = ["reflect", "--direction", "(1, -1, 0)", "--mirror", "y = 0"]
        elif p.family is Family.NORMAL:
            out[name] = ["normal", "--sphere", SPHERE, "--point", "(1, 2, 2)"]
    return out


COMMANDS = _commands()
CLICK = typer.main.get_command(app)


def _takes(command: str) -> set[str]:
    return {o for p in CLICK.commands[command].params for o in p.opts}


def test_every_problem_kind_has_a_command_line():
    assert set(COMMANDS) == set(problems.KINDS)


WORKINGS = ("t = 1\n", "P = (1, 2, 3)\nso it misses\n", "n = (0, 1, 0)\nR = (1, 1, 0)\n")
ANSWERS = ("(1, 2, 3)", "t = 0.5", "no intersection", "first (1, 0, 0)", "R = (1, 1, 0)")


def _variants(command: str, tmp) -> list[tuple[list[str], str | None]]:
    takes = _takes(command)
    out: list[tuple[list[str], str | None]] = [([], None), (["--plain"], None)]
    out += [(["--json"], None)]
    if "--mode" in takes:
        out += [(["--mode", m, "--json"], None) for m in ("exact", "float", "adaptive")]
        out += [(["--mode", "float"], None)]
    out += [(["--check", a], None) for a in ANSWERS]
    out += [(["--check", ANSWERS[0], "--json"], None)]
    out += [(["--working", "-"], w) for w in WORKINGS]
    out += [(["--working", "-", "--json"], WORKINGS[0])]
    out += [(["--working", "-", "--plain", "--check", ANSWERS[0]], WORKINGS[1])]
    for fmt in ("md", "tex", "html"):
        out += [(["--format", fmt, "-o", str(tmp / f"out.{fmt}"), "--force"], None)]
    out += [(["--plot", str(tmp / "out.svg")], None)]
    return out


@pytest.mark.parametrize("kind", sorted(COMMANDS))
def test_no_internal_error_with_any_shared_option(kind, tmp_path):
    base = COMMANDS[kind]
    runner = CliRunner()
    for extra, stdin in _variants(base[0], tmp_path):
        result = runner.invoke(app, [*base, *extra], input=stdin)
        said = f"{kind} {extra}: exit {result.exit_code}\n{result.output}"
        assert "internal error" not in result.output, said
        assert result.exception is None or isinstance(result.exception, SystemExit), said
        checked = "--check" in extra or "--working" in extra
        assert result.exit_code in ((0, 1) if checked else (0,)), said
        if "--json" in extra:
            json.loads(result.output)  # one JSON object, whatever the verdict


@pytest.mark.parametrize("kind", sorted(COMMANDS))
def test_the_working_checks_every_line_of_every_kind(kind):
    """The first line of each working is judged (follows or wrong, never unread for t = 1)."""
    base = COMMANDS[kind]
    result = CliRunner().invoke(app, [*base, "--working", "-", "--json"], input="t = 1\n")
    data = json.loads(result.output)
    assert data["kind"] == kind
    assert [line["verdict"] for line in data["lines"]] in (["follows"], ["wrong"], ["note"])


@pytest.mark.parametrize("style", [(), ("--plain",)], ids=["unicode", "plain"])
@pytest.mark.parametrize("kind", sorted(COMMANDS))
def test_the_printed_working_of_every_kind_is_a_right_working(kind, style):
    """The working the command prints (question included, at full width, without colour),
    fed back to the same command with --working: nothing in it is wrong or unread."""
    env = {"NO_COLOR": "1", "COLUMNS": "400"}
    base = [*COMMANDS[kind], *style]
    printed = CliRunner().invoke(app, base, env=env)
    assert printed.exit_code == 0, printed.output
    text = working_lines(printed.output)
    result = CliRunner().invoke(app, [*base, "--working", "-", "--json"], input=text, env=env)
    data = json.loads(result.output)
    assert data["kind"] == kind
    bad = [(x["line"], x["text"], x["verdict"]) for x in data["lines"]]
    bad = [b for b in bad if b[2] not in ("follows", "note")]
    assert bad == []
    assert sum(x["verdict"] == "follows" for x in data["lines"]) >= 3  # its maths is judged
    assert data["answer"]["correct"] is True, data["answer"]
    assert result.exit_code == 0
