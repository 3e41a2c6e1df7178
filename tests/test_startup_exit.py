"""The console script leaves without the interpreter's teardown (issue 24), and loses nothing by
it: standard output and error are complete, through a pipe and into a file, the exit status is
the command's, exit handlers still run, and a thread still at work is waited for."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver import __version__
from solver.cli.app import app

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "COLUMNS": "100", "NO_COLOR": "1"}
PLANE = ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0", "--plain"]

#: (arguments, exit status): answers, a wrong answer (1), bad input (2), with --json, usage
CASES = [
    (PLANE, 0),
    (
        ["sphere", "--ray", "(-3, 0, 0) + t(1, 1, 0)", "--sphere", "x^2 + y^2 + z^2 = 5", "--json"],
        0,
    ),
    (["check", "plane-example", "(5/3, 0, -4/3), front", "--plain"], 1),
    (["check", "plane-example", "(5/3, 0", "--plain"], 2),
    (["plane", "--ray", "(1, 0", "--plane", "x = 1", "--json"], 2),
    (["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)"], 2),
    (["nosuch"], 2),
    (["generate", "--all", "--format", "md", "--no-diagrams"], 0),
]
#: the quick subset runs these three (0, 1 and 2 with --json); the full suite every case
QUICK = (0, 2, 4)


def _script(args: list[str], before: str = "") -> list[str]:
    code = f"import sys\n{before}\nsys.argv = ['raysolve', *{args!r}]\n"
    code += "from solver.cli.app import main\nmain()\n"
    return [sys.executable, "-c", code]


def _in_process(args: list[str]):
    return CliRunner().invoke(app, args, env={"COLUMNS": "100", "NO_COLOR": "1"})


@pytest.mark.parametrize(
    ("args", "code"),
    [
        pytest.param(*c, marks=() if i in QUICK else pytest.mark.slow, id=f"case{i}")
        for i, c in enumerate(CASES)
    ],
)
def test_through_a_pipe_everything_arrives_with_the_exit_status(args, code):
    done = subprocess.run(_script(args), capture_output=True, text=True, env=ENV, timeout=120)
    assert done.returncode == code
    expected = _in_process(args)
    assert expected.exit_code == code
    assert done.stdout == expected.stdout
    if code == 2:
        assert done.stderr.startswith("raysolve: error: ") and done.stderr.endswith("\n")
        assert "Traceback" not in done.stderr


@pytest.mark.slow
def test_into_files_everything_arrives(tmp_path):
    for i, (args, code) in enumerate(CASES[1::2]):
        out, err = tmp_path / f"out{i}", tmp_path / f"err{i}"
        with out.open("w") as o, err.open("w") as e:
            status = subprocess.call(_script(args), stdout=o, stderr=e, env=ENV, timeout=120)
        assert status == code, args
        assert out.read_text() == _in_process(args).stdout, args
        if code == 2:
            assert err.read_text().startswith("raysolve: error: "), args


@pytest.mark.slow
def test_a_slow_reader_of_the_pipe_still_gets_all_of_it():
    proc = subprocess.Popen(
        _script(CASES[-1][0]), stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV
    )
    time.sleep(1.0)  # the child has written, and leaves while the pipe holds its output
    chunks = []
    while block := proc.stdout.read(512):
        chunks.append(block)
    assert proc.wait(timeout=120) == 0
    text = b"".join(chunks).decode()
    assert text == _in_process(CASES[-1][0]).stdout
    assert len(text) > 10_000


def test_the_version_needs_no_typer_and_is_printed_whole():
    code = (
        "import sys, atexit\nsys.argv = ['raysolve', '--version']\n"
        "atexit.register(lambda: print('typer' in sys.modules, file=sys.stderr))\n"
        "from solver.cli.app import main\nmain()\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=ENV)
    assert (done.returncode, done.stdout, done.stderr) == (
        0,
        f"raysolve {__version__}\n",
        "False\n",
    )


def test_exit_handlers_run_and_the_teardown_is_skipped():
    """The process leaves by ``os._exit`` with the command's status, after the ``atexit``
    handlers (what the teardown would run first); with a thread still at work it leaves the
    ordinary way instead, and the thread's output is kept."""
    before = (
        "import atexit, os\n"
        "atexit.register(lambda: print('handler ran', file=sys.stderr))\n"
        "real = os._exit\n"
        "os._exit = lambda code: (print('fast exit', code, file=sys.stderr), real(code))\n"
    )
    wrong = ["check", "plane-example", "(5/3, 0, -4/3), front", "--plain"]
    done = subprocess.run(_script(wrong, before), capture_output=True, text=True, env=ENV)
    assert done.returncode == 1
    assert done.stderr == "handler ran\nfast exit 1\n"
    assert done.stdout == _in_process(wrong).stdout
    slow = before + (
        "import threading\n"
        "main_done = threading.main_thread().join\n"  # returns once the main thread has ended
        "threading.Thread(target=lambda: (main_done(), print('late'))).start()\n"
    )
    done = subprocess.run(_script(PLANE, slow), capture_output=True, text=True, env=ENV)
    assert done.returncode == 0
    assert done.stderr == "handler ran\n"  # the ordinary way: no fast exit
    assert done.stdout == _in_process(PLANE).stdout + "late\n"


def test_an_exit_that_is_not_a_number_leaves_the_ordinary_way():
    from solver.cli import app as entry

    assert entry._leave("a message") is None  # returns: sys.exit prints the message itself
    assert entry._leave(True) is None
