"""How a server runs raysolve (issue 26): with stdin or stdout closed, a pipe whose reader has
gone, Ctrl-C at any moment, special files (a FIFO, a device) and oversized inputs where files
are read. Each is one clear line on stderr and a non-zero exit, never a traceback or a hang."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver.cli.app import app
from solver.cli.streams import STDOUT_CLOSED, STDOUT_GONE
from solver.limits import MAX_WORKING_BYTES

ROOT = Path(__file__).resolve().parents[1]
PLANE = ["plane", "--ray", "(1, 0, 0) + t(1, 0, -2)", "--plane", "x + 2y - z - 3 = 0"]
runner = CliRunner()


def _default_sigint() -> None:
    """Ctrl-C as a terminal sends it: a suite run from a background job (where the shell starts
    its children with SIGINT ignored, and Python and raysolve keep it so) tests the same."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def raysolve(args: list[str], close: tuple[int, ...] = (), **kwargs) -> subprocess.CompletedProcess:
    """``python -m solver ARGS`` in a child whose descriptors ``close`` are closed."""

    def closed() -> None:
        for fd in close:
            os.close(fd)

    return subprocess.run(
        [sys.executable, "-m", "solver", *args],
        cwd=ROOT,
        preexec_fn=closed,
        capture_output=not {1, 2} & set(close),
        timeout=120,
        **kwargs,
    )


@pytest.mark.parametrize(
    ("args", "what"),
    [(["solve", "-"], "question"), (["check", "plane-example", "--working", "-"], "working")],
)
def test_a_closed_stdin_is_one_line(args, what):
    done = raysolve(args, close=(0,))
    assert done.returncode == 2
    assert done.stderr.decode() == (
        f"raysolve: error: standard input is closed, so there is no {what} to read from '-': "
        "pipe it in, or give a file\n"
    )


def test_a_closed_stdout_is_one_line_on_stderr_and_a_non_zero_exit(tmp_path):
    err = tmp_path / "err"
    with err.open("wb") as f:
        done = subprocess.run(
            [sys.executable, "-m", "solver", *PLANE],
            cwd=ROOT,
            preexec_fn=lambda: os.close(1),
            stderr=f,
            timeout=120,
        )
    assert done.returncode == 2
    assert err.read_text() == f"raysolve: error: {STDOUT_CLOSED}\n"


@pytest.mark.parametrize("extra", [[], ["--json"]])
def test_a_pipe_whose_reader_has_gone_is_one_line_and_a_non_zero_exit(extra):
    read_end, write_end = os.pipe()
    os.close(read_end)  # nobody will ever read what raysolve writes
    try:
        done = subprocess.run(
            [sys.executable, "-m", "solver", *PLANE, *extra],
            cwd=ROOT,
            stdout=write_end,
            stderr=subprocess.PIPE,
            timeout=120,
        )
    finally:
        os.close(write_end)
    assert done.returncode == 2
    assert done.stderr.decode() == f"raysolve: error: {STDOUT_GONE}\n"


@pytest.mark.parametrize("delay", [0.02, 0.1])
def test_ctrl_c_while_raysolve_is_still_importing_is_one_line_and_130(delay):
    """The child says when it has started Python (so the signal cannot land before Python's
    own handler exists), then runs the module as ``python -m solver`` does. On a loaded
    machine the signal can still land before a line of raysolve has run (in the import
    machinery finding and loading the package: a traceback with no frame of raysolve's),
    which is Python's, not raysolve's: that run is tried again, up to five times. (A later
    moment is not left to a timer: a whole plane solve can end in 0.3 s, so the next test
    sends the signal as a given module starts to load.)"""
    for _ in range(5):
        code, err = _interrupted(delay)
        if code == -signal.SIGINT and "/solver/" not in err:
            continue  # it landed before raysolve's first line
        assert code == 130, err
        assert err.splitlines()[-1] == "raysolve: stopped"
        assert "Traceback" not in err
        return
    pytest.fail("the signal landed before raysolve's code in five runs out of five")


@pytest.mark.parametrize(
    "module", ["solver.cli", "solver.cli.app", "sympy", "solver.cli.lean", "solver.cli.commands"]
)
def test_ctrl_c_as_a_module_starts_to_load_is_one_line_and_130(module):
    """The signal sent by the child to itself the moment the import system looks for
    ``module`` (a finder first on ``sys.meta_path``): the same moment on any machine, fast or
    loaded, from the command line's first import to the commands' own."""
    hook = (
        "import os, runpy, signal, sys\n"
        "class Hook:\n"
        "    def find_spec(self, name, path=None, target=None):\n"
        f"        if name == {module!r}:\n"
        "            os.kill(os.getpid(), signal.SIGINT)\n"
        "sys.meta_path.insert(0, Hook())\n"
        f"sys.argv = ['raysolve', *{PLANE!r}]; runpy.run_module('solver', run_name='__main__')\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", hook],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
        preexec_fn=_default_sigint,
    )
    assert (done.returncode, done.stdout, done.stderr) == (130, "", "raysolve: stopped\n")


def _interrupted(delay: float) -> tuple[int, str]:
    """The exit status and standard error of ``python -m solver`` sent SIGINT after ``delay``."""
    read_end, write_end = os.pipe()
    code = (
        f"import os, runpy, sys; os.write({write_end}, b'R'); "
        f"sys.argv = ['raysolve', *{PLANE!r}]; runpy.run_module('solver', run_name='__main__')"
    )
    child = subprocess.Popen(
        [sys.executable, "-c", code],
        cwd=ROOT,
        pass_fds=(write_end,),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        preexec_fn=_default_sigint,
    )
    os.close(write_end)
    assert os.read(read_end, 1) == b"R"
    os.close(read_end)
    time.sleep(delay)
    child.send_signal(signal.SIGINT)
    _, err = child.communicate(timeout=120)
    return child.returncode, err.decode()


@pytest.fixture
def fifo(tmp_path):
    path = tmp_path / "pipe"
    os.mkfifo(path)
    return path


def test_a_fifo_or_a_device_as_a_scene_is_refused_at_once(fifo):
    for path, kind in ((fifo, "a named pipe (FIFO)"), (Path("/dev/zero"), "a device")):
        result = runner.invoke(app, ["trace", str(path)])
        assert result.exit_code == 2
        assert result.stderr == (
            f"raysolve: error: {path}: cannot read the scene file: it is {kind}, "
            "not a regular file\n"
        )


def test_a_fifo_as_a_working_is_refused_at_once(fifo):
    result = runner.invoke(app, ["check", "plane-example", "--working", str(fifo)])
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: {fifo} is a named pipe (FIFO), not a file: raysolve reads a working "
        "only from a regular file\n"
    )


@pytest.mark.parametrize("size", [MAX_WORKING_BYTES + 1, 20_000_000])
def test_a_working_over_its_size_limit_is_refused_fast(tmp_path, size):
    working = tmp_path / "w.txt"
    working.write_bytes(b"t = 2/3" + b"x" * (size - 7))
    start = time.process_time()
    result = runner.invoke(app, ["check", "plane-example", "--working", str(working)])
    assert time.process_time() - start < 2.0
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: the working is more than {MAX_WORKING_BYTES:,} bytes long; raysolve "
        f"reads at most {MAX_WORKING_BYTES:,} (a working is one step a line)\n"
    )
    assert len(result.stdout) == 0  # nothing of it echoed


def test_a_working_at_its_size_limit_is_read(tmp_path):
    working = tmp_path / "w.txt"
    line = "P = (5/3, 0, -4/3)".ljust(599) + "\n"  # 150 long lines, within the 200 a working has
    working.write_text("t = 2/3\n" + line * 150, "utf-8")
    assert working.stat().st_size <= MAX_WORKING_BYTES
    result = runner.invoke(app, ["check", "plane-example", "--working", str(working), "--json"])
    assert result.exit_code in (0, 1), result.output


@pytest.mark.parametrize("digits", [4301, 5000, 100_000])
def test_an_integer_beyond_python_s_4300_digits_in_a_scene_is_one_line(tmp_path, digits):
    scene = tmp_path / "big.toml"
    scene.write_text(
        'name = "x"\nray = "(0, 1, 0) + t(1, 1, 0)"\n\n[[object]]\nplane = "y = 0"\n'
        f"size = {'9' * digits}\n",
        "utf-8",
    )
    result = runner.invoke(app, ["trace", str(scene)])
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: big.toml:6: a number here has {digits} digits; raysolve allows at "
        "most 40\n"
    )
