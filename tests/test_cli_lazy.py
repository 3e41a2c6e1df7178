"""The commands load lazily (issue 24): a run imports only its command's module
(``commands.HOMES``), that table is what the modules register, in the help's order, and
``exercise list`` is answered without typer, printing what the typer command prints."""

from __future__ import annotations

import importlib
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import typer
from fresh_run import fresh_run
from typer.testing import CliRunner

from solver.cli import commands
from solver.cli.app import app

_MODULES = ("solve", "question", "check", "generate", "practice", "trace", "bench", "tutor")


def test_the_table_is_what_the_modules_register_in_the_helps_order():
    """Registering every module into one app, as the app did before it was lazy, gives the
    names of ``HOMES`` in its order, each from the module it names."""
    whole = typer.Typer()
    home: dict[str, str] = {}
    for module in (*_MODULES, "exercise", "export"):
        found = importlib.import_module(f"solver.cli.{module}")
        before = len(whole.registered_commands) + len(whole.registered_groups)
        if module == "exercise":
            whole.add_typer(found.app, name="exercise")
        else:
            found.register(whole)
        infos = [*whole.registered_commands, *whole.registered_groups]
        home.update({commands._name(i): module for i in infos[before:]})
    order = [commands._name(i) for i in [*whole.registered_commands, *whole.registered_groups]]
    assert order == list(commands.HOMES)
    assert home == commands.HOMES


@pytest.mark.parametrize(
    ("args", "loaded"),
    [
        (["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "z = -1", "--json"], ["solve"]),
        (["check", "plane-example", "(1, 0, -1), front", "--json"], ["check"]),
        (["exercise", "list", "--json"], ["exercise"]),
        (["plane", "--help"], ["solve"]),
        (["--help"], sorted((*_MODULES, "exercise", "export"))),
    ],
)
def test_a_run_loads_only_its_commands_module(args, loaded):
    got = fresh_run(args)
    ours = {*_MODULES, "exercise", "export"}
    found = sorted(
        m.split(".")[2] for m in got["modules"] if m.count(".") == 2 and m.startswith("solver.cli.")
    )
    assert [m for m in found if m in ours] == loaded
    assert got["code"] in (0, 1, None)
    if "--json" in args and args[0] == "plane":
        assert json.loads(got["out"])["t"] == "1/2"


def test_an_unknown_command_is_still_one_line_with_a_suggestion(capsys):
    from solver.cli.app import app

    with pytest.raises(SystemExit) as done:
        app(["plne"])
    assert done.value.code == 2
    assert capsys.readouterr().err.startswith(
        "raysolve: error: No such command 'plne'. Did you mean 'plane'?"
    )


# ----- `exercise list` without typer (solver/cli/quick.py) -------------------------------------

ROOT = Path(__file__).resolve().parents[1]


def _console_script(args: list[str], stdout: Any = subprocess.PIPE, **env: str):
    """``raysolve ARGS`` run whole (the console script, as a user runs it), reporting on stderr
    whether typer was loaded."""
    code = (
        "import atexit, sys\n"
        "said = lambda: sys.stderr.write('typer loaded: %s\\n' % ('typer' in sys.modules))\n"
        "atexit.register(said)\n"
        f"sys.argv = ['raysolve', *{args!r}]\n"
        "from solver.cli import main\nmain()\n"
    )
    return subprocess.run(
        [sys.executable, "-c", code],
        stdout=stdout,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT), "COLUMNS": "90", **env},
        timeout=120,
    )


@pytest.mark.parametrize(
    "args",
    [
        ["exercise", "list"],
        ["exercise", "list", "--plain"],
        ["exercise", "list", "--json"],
        ["exercise", "list", "--plain", "--json"],
    ],
)
def test_exercise_list_needs_no_typer_and_prints_what_the_typer_command_prints(args):
    done = _console_script(args)
    typer_said = CliRunner().invoke(app, args, env={"COLUMNS": "90"})
    assert done.returncode == typer_said.exit_code == 0
    assert done.stdout == typer_said.stdout
    assert done.stderr == "typer loaded: False\n"
    assert "plane-example" in done.stdout


def test_exercise_list_with_another_word_is_typers():
    done = _console_script(["--debug", "exercise", "list"])
    assert done.returncode == 0
    assert done.stdout == _console_script(["exercise", "list"]).stdout
    assert done.stderr == "typer loaded: True\n"


@pytest.mark.parametrize("args", [["exercise", "list"], ["exercise", "list", "--json"]])
def test_exercise_list_into_a_full_disc_is_the_commands_one_line(args):
    """Standard output that cannot be written (``/dev/full``): the line and exit status the
    typer command gives (its error handling, loaded on this path only)."""
    if not Path("/dev/full").exists():
        pytest.skip("no /dev/full here")
    with open("/dev/full", "w") as full:
        done = _console_script(args, stdout=full)
    assert done.returncode == 2
    assert done.stderr == (
        "raysolve: error: cannot use No space left on device\ntyper loaded: True\n"
    )


def test_a_solving_command_collects_with_a_larger_young_generation():
    """After sympy is loaded and frozen the collector is on again, its young generation
    ``GC_YOUNG`` objects: a plane solve runs without the two dozen collections of the default."""
    from solver.cli.app import GC_YOUNG

    code = (
        "import atexit, gc, sys\n"
        "seen = []\n"
        "def saw(phase, info):\n"
        "    if phase == 'start' and gc.get_freeze_count():  # after sympy is frozen\n"
        "        seen.append(1)\n"
        "gc.callbacks.append(saw)\n"
        "atexit.register(lambda: sys.stderr.write(f'{gc.isenabled()} {gc.get_threshold()[0]} "
        "{len(seen)}\\n'))\n"
        "sys.argv = ['raysolve', 'plane', '--ray', '(1, 0, 0) + t(1, 0, -2)', '--plane', "
        "'x + 2y - z - 3 = 0', '--plain']\n"
        "from solver.cli import main\nmain()\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code],
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        timeout=120,
    )
    assert done.returncode == 0
    assert "t = 2/3" in done.stdout
    enabled, young, collections = done.stderr.split()
    assert (enabled, int(young)) == ("True", GC_YOUNG)
    assert int(collections) <= 3
