"""Start-up: the commands that solve nothing load no sympy, and ``solver`` re-exports lazily.

Each case runs in a fresh interpreter (a subprocess), since this test session has long since
imported sympy. The timings themselves are in benchmarks/startup.py, not here.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from fresh_run import fresh_run

HEAVY = ("sympy", "numpy", "jinja2", "matplotlib")


def _run(args: list[str]) -> dict:
    got = fresh_run(args)
    return {**got, "heavy": [m for m in HEAVY if m in got["modules"]]}


@pytest.mark.parametrize(
    "args",
    [
        ["--version"],
        ["--help"],
        [],
        ["exercise", "list"],
        ["exercise", "list", "--json"],
        ["plane", "--help"],
        ["check", "--help"],
        ["practice", "--help"],
        ["trace", "--help"],
        ["bench", "--help"],
    ],
)
def test_commands_that_solve_nothing_import_no_sympy(args):
    got = _run(args)
    assert got["heavy"] == []
    assert got["code"] in (0, None) or (args == [] and got["code"] == 2)


def test_the_probe_sees_sympy_when_a_command_solves():
    """The probe can fail: a solving command does load sympy (and prints the answer)."""
    got = _run(["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "z = -1", "--json"])
    assert got["code"] in (0, None)
    assert got["heavy"] == ["sympy"]
    assert json.loads(got["out"])["t"] == "1/2"


def test_json_and_piped_output_load_no_rich_and_a_terminal_does():
    """rich is loaded with the first console: a solve printed as JSON never makes one, nor does
    the working written to a pipe (its plain lines are what rich would print); the working on a
    terminal does, and prints the same lines."""
    ray, sphere = "(-3, 0, 0) + t(1, 1, 0)", "x^2 + y^2 + z^2 = 5"
    as_json = fresh_run(["sphere", "--ray", ray, "--sphere", sphere, "--json"])
    assert as_json["code"] in (0, None)
    assert json.loads(as_json["out"])["status"] == "two"
    assert [m for m in as_json["modules"] if m.split(".")[0] == "rich"] == []
    piped = fresh_run(["sphere", "--ray", ray, "--sphere", sphere, "--plain"])
    assert piped["code"] in (0, None)
    assert [m for m in piped["modules"] if m.split(".")[0] == "rich"] == []
    assert piped["out"].endswith("point (-2, 1, 0), the nearer of the two.\n")
    terminal = fresh_run(
        ["sphere", "--ray", ray, "--sphere", sphere, "--plain"], env={"TTY_COMPATIBLE": "1"}
    )
    assert "rich.console" in terminal["modules"]
    assert terminal["out"] == piped["out"]


def test_a_solving_run_collects_nothing_before_sympy_is_frozen():
    """The collector is off from the start of a solving command (the modules it loads live
    until the end anyway): no collection runs before they are frozen."""
    code = (
        "import atexit, gc, sys\n"
        "early = []\n"
        "gc.callbacks.append(lambda phase, info: phase == 'start' and not gc.get_freeze_count()"
        " and 'solver.cli.app' in sys.modules and early.append(info['generation']))\n"
        "atexit.register(lambda: sys.stderr.write(f'early {early}\\n'))\n"
        "sys.argv = ['raysolve', 'plane', '--ray', '(1, 0, 0) + t(1, 0, -2)', '--plane', "
        "'x + 2y - z - 3 = 0', '--plain']\n"
        "from solver.cli import main\nmain()\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0
    assert "t = 2/3" in done.stdout
    assert done.stderr == "early []\n"


def test_version_and_list_print_what_they_did():
    assert _run(["--version"])["out"] == "raysolve 0.1.0\n"
    listed = json.loads(_run(["exercise", "list", "--json"])["out"])
    assert listed[0]["id"] == "plane-example"


def test_import_solver_is_cheap_and_names_load_on_first_use():
    probe = (
        "import sys, solver\n"
        "before = 'sympy' in sys.modules\n"
        "from solver import solve_text, Vec3\n"
        "sol = solve_text('plane', ray='(1, 0, 0) + t(1, 0, -2)', plane='x + 2y - z - 3 = 0')\n"
        "print(before, 'sympy' in sys.modules, sol.result.hit.t, Vec3.__name__,"
        " hasattr(sol, '_repr_html_'), set(solver.__all__) <= set(dir(solver)))\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["False", "True", "2/3", "Vec3", "True", "True"]


def test_an_unknown_name_is_an_attribute_error():
    import solver

    with pytest.raises(AttributeError, match="no attribute 'solve_everything'"):
        solver.solve_everything  # noqa: B018


_HELP_PROBE = """
import contextlib, io, json, sys
import typer.main
from solver.cli.app import app
group = typer.main.get_command(app)

def shown():
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        group.main(["--help"], standalone_mode=False)
    return out.getvalue()

lazy = shown()
made = sorted(group.commands._made)
markdown_loaded = "markdown_it" in sys.modules
for name in group.commands:
    group.commands[name]  # convert every command, as typer's own group would
print(json.dumps({"lazy": lazy, "made": made, "markdown": markdown_loaded, "full": shown()}))
"""


def test_help_lists_every_command_without_converting_any():
    """``raysolve --help`` reads each command's one-line help from its registration: nothing
    is converted to click, markdown-it is not loaded, and the text is what the converted
    commands give."""
    done = subprocess.run(
        [sys.executable, "-c", _HELP_PROBE], capture_output=True, text=True, check=True
    )
    got = json.loads(done.stdout)
    assert got["made"] == []
    assert got["markdown"] is False
    assert got["lazy"] == got["full"]
    assert "│ exercise  The examples and exercises of the notes" in got["lazy"]
    assert "│ reflect   Reflect light off a mirror (§1.4)" in got["lazy"]


def test_the_help_renderer_still_makes_real_markdown():
    """After the renderer is loaded with its stand-in, ``rich.markdown`` is the real module
    and a Markdown help text (were one ever asked for) is a real ``Markdown``."""
    probe = (
        "from solver.cli.helptext import load_help_renderer\n"
        "load_help_renderer()\n"
        "import sys, typer.rich_utils as ru\n"
        "before = 'rich.markdown' in sys.modules\n"
        "import rich.markdown\n"
        "made = ru._make_rich_text(text='**x**', style='', markup_mode='markdown')\n"
        "print(before, type(made) is rich.markdown.Markdown, hasattr(rich.markdown, 'Heading'))\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["False", "True", "True"]


def test_help_loads_no_traceback_renderer_and_a_traceback_is_still_real():
    """``--help`` does not load rich's tracebacks (nor pygments, which they bring); typer's
    ``get_traceback``, were it ever called, still makes a real ``rich.traceback.Traceback``."""
    probe = (
        "import contextlib, io, sys\n"
        "from solver.cli.app import app\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    try:\n"
        "        app(['--help'])\n"
        "    except SystemExit:\n"
        "        pass\n"
        "print('rich.traceback' in sys.modules, 'pygments' in sys.modules)\n"
        "import typer.rich_utils as ru, rich.traceback\n"
        "try:\n"
        "    1 / 0\n"
        "except ZeroDivisionError as err:\n"
        "    made = ru.get_traceback(err, ru.DeveloperExceptionConfig(), [])\n"
        "print(type(made) is rich.traceback.Traceback, hasattr(rich.traceback, 'install'))\n"
    )
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    assert done.stdout.split() == ["False", "False", "True", "True"]


def test_a_solving_command_leaves_sympys_tensors_out():
    """sympy's first Add imports its tensors, and they its polyhedral groups (30 ms): the
    command line puts a stand-in there (solver.cli.lean), and solves the same."""
    code = (
        "import atexit, sys\n"
        "atexit.register(lambda: sys.stderr.write("
        "f\"loaded {'sympy.combinatorics' in sys.modules}\\n\"))\n"
        "sys.argv = ['raysolve', 'sphere', '--ray', '(-3, 0, 0) + t(1, 1, 0)', '--sphere', "
        "'x^2 + y^2 + z^2 = 5', '--plain']\n"
        "from solver.cli import main\nmain()\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0
    assert done.stderr == "loaded False\n"
    assert done.stdout.endswith("point (-2, 1, 0), the nearer of the two.\n")


def test_the_tensor_stand_in_answers_only_what_add_asks():
    code = (
        "import sys\nfrom solver.cli.lean import leave_out_tensors\nleave_out_tensors()\n"
        "import sympy\nx = sympy.Symbol('x')\n"
        "print(x + 1 + x, 'sympy.combinatorics' in sys.modules)\n"
        "import sympy.tensor.tensor as t\n"
        "try:\n    t.TensorIndexType\nexcept AttributeError as err:\n    print(err)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.stdout == (
        "2*x + 1 False\nsympy.tensor.tensor.TensorIndexType: raysolve's command line leaves "
        "sympy's tensors out (solver.cli.lean)\n"
    )


def test_a_loaded_tensor_module_is_left_as_it_is():
    import sympy.tensor.tensor as real

    from solver.cli.lean import leave_out_tensors

    leave_out_tensors()
    assert sys.modules["sympy.tensor.tensor"] is real
