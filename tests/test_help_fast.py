"""``--help`` without typer (solver/cli/helpmodel.py, issue 24): the stored help is typer's
current recording, and replaying it prints, byte for byte, what typer prints — for every
command, at several widths, in colour and without — and it is used only where it is current."""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
import typer.main
import typer.rich_utils

from solver.cli import commands, helpmodel
from solver.cli.app import app

ROOT = Path(__file__).resolve().parents[1]
STORED = helpmodel.MODEL.read_text(encoding="utf-8").split("\n")
HEAD = json.loads(STORED[0])
PATHS = [tuple(p.split()) for p in HEAD["paths"]]


def test_the_stored_help_is_typers_current_recording():
    """Recorded afresh (in a new interpreter, as ``python -m solver.cli.helpmodel`` does), the
    help is the stored file: a changed help text or option fails here until it is recorded."""
    code = "import sys\nfrom solver.cli import helpmodel as h\n"
    code += "sys.stdout.write(''.join(h.lines(h.record())))"
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        check=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        encoding="utf-8",
    )
    assert done.stdout.split("\n") == STORED, "run: python -m solver.cli.helpmodel"


def test_it_covers_every_command_and_ships_in_the_wheel():
    group = typer.main.get_command(app)
    assert PATHS[0] == () and ("plane",) in PATHS and ("exercise", "list") in PATHS
    assert {p[0] for p in PATHS if p} == set(group.commands)
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert "help.jsonl" in config["package-data"]["solver.cli"]
    assert {"cli/commands.py", "cli/solve.py", "registry.py"} <= set(HEAD["sources"])


def _typer(path: tuple[str, ...], colour: bool, monkeypatch) -> str:
    monkeypatch.setattr(typer.rich_utils, "FORCE_TERMINAL", True if colour else None)
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as done:
        typer.main.get_command(app).main([*path, "--help"], prog_name="raysolve")
    assert done.value.code == 0
    return out.getvalue()


def _replayed(path: tuple[str, ...], colour: bool) -> str | None:
    found = helpmodel._load(path)
    assert found is not None  # current here (the test above holds the file to the code)
    head, entry = found
    usage = helpmodel._usage("raysolve", path, entry["usage"]) if entry["usage"] else None
    if usage is None:
        return None  # typer answers: click would wrap the usage line
    terminal = {"force_terminal": True} if colour else {}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert helpmodel._replay(head, entry, usage, **terminal) == 0
    return out.getvalue()


def _compare(path: tuple[str, ...], width: int, colour: bool, monkeypatch) -> bool:
    """Whether the stored help serves ``path`` at ``width``; where it does, it is typer's."""
    monkeypatch.setenv("COLUMNS", str(width))
    monkeypatch.setenv("TERM", "xterm-256color")
    monkeypatch.delenv("COLORTERM", raising=False)
    mine = _replayed(path, colour)
    if mine is None:
        return False
    theirs = _typer(path, colour, monkeypatch)
    assert mine == theirs, f"{' '.join(path) or 'raysolve'} --help at {width} columns differs"
    assert ("\x1b[" in mine) is colour
    return True


@pytest.mark.parametrize("colour", [False, True], ids=["plain", "colour"])
@pytest.mark.parametrize("width", [80])
def test_every_commands_help_is_typers_byte_for_byte(width, colour, monkeypatch):
    served = [p for p in PATHS if _compare(p, width, colour, monkeypatch)]
    assert len(served) >= len(PATHS) - 1  # `practice`'s usage is too long for one line


@pytest.mark.slow
@pytest.mark.parametrize("colour", [False, True], ids=["plain", "colour"])
@pytest.mark.parametrize("width", [40, 50, 57, 66, 100, 132, 200, 1000])
def test_every_commands_help_is_typers_at_more_widths(width, colour, monkeypatch):
    served = [p for p in PATHS if _compare(p, width, colour, monkeypatch)]
    assert served  # at 40 and 50 columns click wraps the longer usage lines: typer answers
    assert () in served


def _run(args: list[str], argv0: str = "raysolve", **env: str) -> subprocess.CompletedProcess:
    code = (
        "import atexit, sys\n"
        "said = lambda: sys.stderr.write('typer loaded: %s\\n' % ('typer' in sys.modules))\n"
        "atexit.register(said)\n"
        f"sys.argv = [{argv0!r}, *{args!r}]\n"
        "from solver.cli import main\nmain()\n"
    )
    return subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT), "COLUMNS": "90", **env},
        timeout=120,
    )


@pytest.mark.parametrize("args", [["--help"], ["check", "--help"], ["export", "moodle", "--help"]])
def test_the_console_script_answers_help_without_typer(args):
    fast = _run(args)
    slow = _run(args, TERMINAL_WIDTH="90")  # a variable typer reads: typer answers
    assert fast.returncode == slow.returncode == 0
    assert fast.stdout == slow.stdout
    assert fast.stdout.split("\n")[1].startswith(f" Usage: raysolve {' '.join(args[:-1])}")
    assert fast.stderr == "typer loaded: False\n"
    assert slow.stderr == "typer loaded: True\n"


def test_python_dash_m_is_named_as_click_names_it():
    code = "import runpy, sys\nsys.argv[1:] = ['--help']\n"
    code += "runpy.run_module('solver', run_name='__main__', alter_sys=True)"
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT), "COLUMNS": "90"},
        timeout=120,
    )
    assert done.returncode == 0
    assert done.stdout.split("\n")[1].startswith(" Usage: python -m solver [OPTIONS] COMMAND")


def test_a_stale_recording_is_not_used(tmp_path, monkeypatch):
    """A source file changed since the recording (or another typer): typer answers."""
    lines = list(STORED)
    head = dict(HEAD)
    head["sources"] = {**head["sources"], "cli/solve.py": 0}
    lines[0] = json.dumps(head)
    stale = tmp_path / "help.jsonl"
    stale.write_text("\n".join(lines), encoding="utf-8")
    monkeypatch.setattr(helpmodel, "MODEL", stale)
    assert helpmodel._load(("plane",)) is None
    head = dict(HEAD, versions={**HEAD["versions"], "typer": "0.0.1"})
    lines[0] = json.dumps(head)
    stale.write_text("\n".join(lines), encoding="utf-8")
    assert helpmodel._load(("plane",)) is None
    monkeypatch.setattr(helpmodel, "MODEL", tmp_path / "missing.jsonl")
    assert helpmodel.show(["--help"]) is None


@pytest.mark.parametrize(
    "args",
    [
        ["--debug", "--help"],
        ["plane", "--ray", "--help"],
        ["nosuch", "--help"],
        ["--help", "plane"],
        [],
    ],
)
def test_other_command_lines_are_typers(args):
    assert helpmodel.show(args) is None


@pytest.mark.parametrize("name", helpmodel.TYPER_ENV)
def test_with_a_variable_typer_reads_typer_answers(name, monkeypatch):
    monkeypatch.setenv(name, "1")
    assert helpmodel.show(["--help"]) is None


def test_help_into_a_full_disc_is_one_line_either_way():
    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full here")
    for env in ({}, {"TERMINAL_WIDTH": "90"}):
        with open("/dev/full", "w") as full:
            code = "import sys\nsys.argv = ['raysolve', '--help']\n"
            code += "from solver.cli import main\nmain()\n"
            done = subprocess.run(
                [sys.executable, "-c", code],
                stdout=full,
                stderr=subprocess.PIPE,
                text=True,
                env={**os.environ, "PYTHONPATH": str(ROOT), **env},
                timeout=120,
            )
        assert done.returncode == 2
        assert done.stderr == "raysolve: error: cannot use No space left on device\n"


def test_without_rich_help_typer_lists_every_command():
    """``TYPER_USE_RICH=0``: click's own help, whose list asks each command for its short help
    (the lazy list once crashed on it)."""
    done = _run(["--help"], TYPER_USE_RICH="0")
    assert done.returncode == 0
    assert done.stdout.startswith("Usage: raysolve [OPTIONS] COMMAND [ARGS]...\n")
    listed = done.stdout.split("Commands:\n")[1].split("\n")
    assert [line.split()[0] for line in listed if line.strip()] == list(commands.HOMES)


def test_no_help_breaks_a_line_where_its_docstring_did():
    """Each paragraph of a command's help is wrapped at the terminal's width alone: typer kept
    the docstring's own line breaks after the first paragraph ('in any\\n valid\\n order')."""
    from typer.testing import CliRunner

    lines = CliRunner().invoke(app, ["tutor", "--help"], env={"COLUMNS": "80"}).output.split("\n")
    assert (
        " valid order; the session ends when your working states the answer, with a      " in lines
    )
    group = typer.main.get_command(app)
    for name in commands.HOMES:
        command = group.get_command(None, name)
        for one in [command, *getattr(command, "commands", {}).values()]:
            paragraphs = (one.help or "").split("\n\n")
            assert [p for p in paragraphs if "\n" in p] == [], (name, one.name)
