"""Outputs under concurrency and interruption: of eight writers of one new file without
--force exactly one succeeds; a run killed mid-write (SIGKILL, SIGTERM, Ctrl-C) leaves no
partial output and nothing that stops the next run."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver import fileout
from solver.cli.app import app, main

BATCH = 'student,exercise,answer\nada,plane-example,"(5/3, 0, -4/3), behind"\n'


def _hidden(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


def _race(folder: Path, args: list[str], n: int = 8) -> list[tuple[int, str, str]]:
    """Run ``raysolve ARGS`` in ``n`` forked processes released at the same moment; return
    each one's (exit code, stdout, stderr)."""
    start_r, start_w = os.pipe()
    pids = []
    for i in range(n):
        pid = os.fork()
        if pid == 0:  # the child: wait for the start, run the command, leave at once
            code = 99
            try:
                os.close(start_w)
                os.read(start_r, 1)
                sys.stdout = open(folder / f"out{i}", "w", encoding="utf-8")  # noqa: SIM115
                sys.stderr = open(folder / f"err{i}", "w", encoding="utf-8")  # noqa: SIM115
                sys.argv = ["raysolve", *args]
                try:
                    main()
                    code = 0
                except SystemExit as done:
                    code = done.code if isinstance(done.code, int) else 1
                sys.stdout.flush()
                sys.stderr.flush()
            finally:
                os._exit(code)
        pids.append(pid)
    os.close(start_r)
    os.write(start_w, b"x" * n)
    os.close(start_w)
    results = []
    for i, pid in enumerate(pids):
        _, status = os.waitpid(pid, 0)
        out = (folder / f"out{i}").read_text("utf-8")
        err = (folder / f"err{i}").read_text("utf-8")
        (folder / f"out{i}").unlink()
        (folder / f"err{i}").unlink()
        results.append((os.waitstatus_to_exitcode(status), out, err))
    return results


def test_eight_writers_of_one_report_without_force_give_exactly_one_report(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "class.csv").write_text(BATCH, "utf-8")
    warm = CliRunner().invoke(app, ["check", "--batch", "class.csv"])  # the forks start warm
    assert warm.exit_code == 0, warm.output
    results = _race(tmp_path, ["check", "--batch", "class.csv", "--report", "r.csv", "--plain"])
    won = [r for r in results if r[0] == 0]
    lost = [r for r in results if r[0] != 0]
    assert len(won) == 1, results
    assert "Report written to r.csv" in won[0][1]
    assert all(r[0] == 2 for r in lost), lost
    assert all(
        r[2] == "raysolve: error: r.csv already exists; pass --force to overwrite it\n"
        for r in lost
    ), lost
    assert (tmp_path / "r.csv").read_text("utf-8").startswith("student,exercise,answer")
    assert _hidden(tmp_path) == []  # no temporary file left by any of them


def test_writers_with_force_each_leave_a_whole_file(tmp_path):
    target = tmp_path / "doc.md"
    texts = [f"writer {i}\n" * 5000 for i in range(8)]
    start_r, start_w = os.pipe()
    pids = []
    for text in texts:
        pid = os.fork()
        if pid == 0:
            code = 1
            try:
                os.close(start_w)
                os.read(start_r, 1)
                fileout.write_atomic(target, text, force=True)
                code = 0
            finally:
                os._exit(code)
        pids.append(pid)
    os.close(start_r)
    os.write(start_w, b"x" * len(texts))
    os.close(start_w)
    assert [os.waitstatus_to_exitcode(os.waitpid(p, 0)[1]) for p in pids] == [0] * 8
    assert target.read_text("utf-8") in texts  # one writer's text, whole
    assert _hidden(tmp_path) == []


# ----- interrupted runs ------------------------------------------------------------------------


def _run_in_child(args: list[str], started: int) -> None:
    """In a forked child: run raysolve ARGS with each file's write held once its bytes are out,
    telling the parent through the pipe ``started``; never returns."""
    code = 99
    try:
        signal.signal(signal.SIGINT, signal.default_int_handler)
        real = fileout._Pending._write

        def held(self) -> None:
            real(self)
            os.write(started, b"W")
            time.sleep(60)

        fileout._Pending._write = held  # type: ignore[method-assign]
        devnull = open(os.devnull, "w", encoding="utf-8")  # noqa: SIM115
        sys.stdout = sys.stderr = devnull
        sys.argv = ["raysolve", *args]
        try:
            main()
            code = 0
        except SystemExit as done:
            code = done.code if isinstance(done.code, int) else 1
    finally:
        os._exit(code)


def _interrupt(args: list[str], sig: int) -> int:
    """Run raysolve ARGS in a child process, send ``sig`` once it is writing its first file,
    and return its exit code (negative: killed by that signal)."""
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(read_end)
        _run_in_child(args, write_end)
    os.close(write_end)
    try:
        assert os.read(read_end, 1) == b"W", "raysolve never started writing"
        os.kill(pid, sig)
    finally:
        os.close(read_end)
        status = os.waitpid(pid, 0)[1]
    return os.waitstatus_to_exitcode(status)


def _leftover_outputs(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if not p.name.startswith("."))


DOC = ["generate", "plane-example", "--format", "md", "-o", "doc.md"]
PICTURE = ["render", "sample", "-o", "pic.png", "--size", "16x12"]


def test_sigkill_while_writing_a_document_and_its_figure_leaves_nothing_in_the_way(
    tmp_path, monkeypatch
):
    monkeypatch.chdir(tmp_path)
    assert CliRunner().invoke(app, [*DOC[:-1], "warm.md"]).exit_code == 0  # imports, then fork
    for p in tmp_path.iterdir():
        p.unlink()
    assert _interrupt(DOC, signal.SIGKILL) == -signal.SIGKILL
    assert _leftover_outputs(tmp_path) == []  # no document, no figure, nothing half-written
    for name in _hidden(tmp_path):  # at most a hidden temporary file, which blocks nothing
        assert name.startswith(".raysolve-") and name.endswith(".tmp")
    rerun = CliRunner().invoke(app, DOC)
    assert rerun.exit_code == 0, rerun.output
    assert _leftover_outputs(tmp_path) == ["doc-fig1.png", "doc.md"]
    assert "![Diagram" in (tmp_path / "doc.md").read_text("utf-8")


@pytest.mark.parametrize(
    ("sig", "code"), [(signal.SIGTERM, 128 + signal.SIGTERM), (signal.SIGINT, 130)]
)
def test_sigterm_and_ctrl_c_while_writing_remove_every_temporary_file(
    tmp_path, monkeypatch, sig, code
):
    monkeypatch.chdir(tmp_path)
    assert _interrupt(PICTURE, sig) == code
    assert list(tmp_path.iterdir()) == []
    rerun = CliRunner().invoke(app, PICTURE)
    assert rerun.exit_code == 0, rerun.output
    assert (tmp_path / "pic.png").read_bytes().startswith(b"\x89PNG\r\n\x1a\n")


def _dead_pid() -> int:
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


def test_a_killed_run_s_temporary_file_is_swept_by_the_next_write_a_minute_on(tmp_path):
    dead = _dead_pid()
    old = tmp_path / f".raysolve-{dead}-0123abcd.tmp"
    fresh = tmp_path / f".raysolve-{dead}-4567cdef.tmp"
    alive = tmp_path / f".raysolve-{os.getpid()}-89abcdef.tmp"
    other = tmp_path / ".notes.tmp"
    for p in (old, fresh, alive, other):
        p.write_text("partial", "utf-8")
    an_hour_ago = time.time() - 3600
    for p in (old, alive, other):
        os.utime(p, (an_hour_ago, an_hour_ago))
    fileout.write_atomic(tmp_path / "x.txt", "x")
    assert _hidden(tmp_path) == sorted(p.name for p in (fresh, alive, other))
