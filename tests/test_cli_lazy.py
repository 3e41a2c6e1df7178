"""The commands load lazily: a run imports only its command's module (``commands.HOMES``),
and that table is what the modules register, in the help's order (issue 24)."""

from __future__ import annotations

import importlib
import json
import subprocess
import sys

import pytest
import typer

from solver.cli import commands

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


_PROBE = """
import contextlib, io, json, sys
from solver.cli.app import app
out = io.StringIO()
with contextlib.redirect_stdout(out):
    try:
        app({args!r})
    except SystemExit as exit:
        code = exit.code
loaded = sorted(m.split(".")[2] for m in sys.modules if m.count(".") == 2
                and m.startswith("solver.cli.") and m.split(".")[2] in {modules!r})
print(json.dumps({{"code": code, "loaded": loaded, "out": out.getvalue()}}))
"""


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
    probe = _PROBE.format(args=args, modules=set((*_MODULES, "exercise", "export")))
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    got = json.loads(done.stdout)
    assert got["loaded"] == loaded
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
