"""Writes that lose nothing (issue 26): ``--force`` replaces only regular files (never
/dev/null, a FIFO, or what a link points to); an output name ending in '/' is refused; a
document and its figures are replaced as one set or not at all, and concurrent ``--force``
writers never tear a set; and a few usage errors that once were internal or endless."""

from __future__ import annotations

import errno
import json
import os
import stat
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver import fileout
from solver.cli.app import app

runner = CliRunner()
DOC = ["generate", "plane-example", "--format", "md", "-o", "doc.md"]


def _hidden(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.startswith("."))


def test_force_never_replaces_a_device(tmp_path):
    result = runner.invoke(
        app, ["generate", "plane-example", "--format", "html", "-o", "/dev/null", "--force"]
    )
    assert result.exit_code == 2
    assert result.stderr == (
        "raysolve: error: /dev/null is a device, not a regular file: raysolve replaces only "
        "regular files, even with --force\n"
    )
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


@pytest.mark.parametrize("through_a_link", [False, True])
def test_force_never_replaces_a_fifo_itself_or_behind_a_link(tmp_path, through_a_link):
    fifo = tmp_path / "pipe.html"
    os.mkfifo(fifo)
    target = fifo
    if through_a_link:
        target = tmp_path / "link.html"
        target.symlink_to(fifo)
    result = runner.invoke(app, ["generate", "plane-example", "-o", str(target), "--force"])
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: {target} is a named pipe (FIFO), not a regular file: raysolve "
        "replaces only regular files, even with --force\n"
    )
    assert stat.S_ISFIFO(os.stat(target).st_mode)
    assert _hidden(tmp_path) == []


def test_force_still_replaces_a_regular_file(tmp_path):
    out = tmp_path / "doc.html"
    out.write_text("old", "utf-8")
    result = runner.invoke(app, ["generate", "plane-example", "-o", str(out), "--force"])
    assert result.exit_code == 0, result.output
    assert out.read_text("utf-8").startswith("<!DOCTYPE html>")


@pytest.mark.parametrize(
    "args",
    [
        ["generate", "plane-example", "-o", "new.html/"],
        ["generate", "plane-example", "--output=new.html/"],
        ["render", "sample", "-o", "pic.png/"],
        ["check", "--sample", "s.csv/"],
    ],
)
def test_an_output_name_ending_in_a_slash_is_refused(tmp_path, monkeypatch, args):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, args)
    assert result.exit_code == 2
    name = next(a.partition("=")[2] or a for a in args if a.endswith("/"))
    option = next(
        (a.partition("=")[0] for a in args if a.startswith("--output=")),
        args[args.index(name) - 1] if name in args else "",
    )
    assert result.stderr == (
        f"raysolve: error: {option} {name}: the name ends with '/', so it names a folder, not a "
        f"file: give a file name such as {name.rstrip('/')}\n"
    )
    assert list(tmp_path.iterdir()) == []


def test_a_document_set_whose_document_cannot_be_replaced_keeps_the_old_set(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert runner.invoke(app, DOC).exit_code == 0
    (tmp_path / "doc.md").write_text("old document", "utf-8")
    (tmp_path / "doc-fig1.png").write_bytes(b"old figure")
    real = fileout._Pending._link

    def refuse_the_document(self, force):
        if self.target.name == "doc.md":
            raise PermissionError(errno.EACCES, "Permission denied", str(self.target))
        real(self, force)

    monkeypatch.setattr(fileout._Pending, "_link", refuse_the_document)
    result = runner.invoke(app, [*DOC, "--force"])
    assert result.exit_code == 2
    assert result.stderr.endswith("raysolve: error: cannot write doc.md: permission denied\n")
    assert (tmp_path / "doc.md").read_text("utf-8") == "old document"
    assert (tmp_path / "doc-fig1.png").read_bytes() == b"old figure"  # not deleted, not new
    assert _hidden(tmp_path) == []


def test_a_document_set_is_replaced_whole_with_force(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "doc.md").write_text("old document", "utf-8")
    (tmp_path / "doc-fig1.png").write_bytes(b"old figure")
    result = runner.invoke(app, [*DOC, "--force"])
    assert result.exit_code == 0, result.output
    assert "![Diagram" in (tmp_path / "doc.md").read_text("utf-8")
    assert (tmp_path / "doc-fig1.png").read_bytes().startswith(b"\x89PNG")
    assert _hidden(tmp_path) == []


def _race(args_of: list[list[str]]) -> list[int]:
    """Run each command line in a forked process, all released at once; their exit codes."""
    start_r, start_w = os.pipe()
    pids = []
    for args in args_of:
        pid = os.fork()
        if pid == 0:
            code = 99
            try:
                os.close(start_w)
                os.read(start_r, 1)
                code = CliRunner().invoke(app, args).exit_code
            finally:
                os._exit(code)
        pids.append(pid)
    os.close(start_r)
    os.write(start_w, b"x" * len(args_of))
    os.close(start_w)
    return [os.waitstatus_to_exitcode(os.waitpid(p, 0)[1]) for p in pids]


def test_eight_concurrent_force_writers_never_tear_a_document_set(tmp_path, monkeypatch):
    """Two exercises with different figures written to one name by eight runs at once: the
    document and its figure always come from the same run (the gap between naming the two is
    widened, so that without the lock the sets tear in nearly every round)."""
    exercises = ["plane-example", "sphere-example"]
    figures = {}
    for ex in exercises:  # each exercise's own figure (and the imports, before the forks)
        folder = tmp_path / ex
        folder.mkdir()
        monkeypatch.chdir(folder)
        assert runner.invoke(app, ["generate", ex, "--format", "md", "-o", "d.md"]).exit_code == 0
        figures[(folder / "d.md").read_text("utf-8").split("\n", 3)[0]] = (
            folder / "d-fig1.png"
        ).read_bytes()
    assert len(set(figures.values())) == 2
    race = tmp_path / "race"
    race.mkdir()
    monkeypatch.chdir(race)
    real = fileout._Pending._link

    def slow(self, force):  # the window between naming the figure and the document, widened
        real(self, force)
        if self.target.suffix == ".png":
            time.sleep(0.05)

    monkeypatch.setattr(fileout._Pending, "_link", slow)
    runs = [
        ["generate", exercises[i % 2], "--format", "md", "-o", "d.md", "--force"] for i in range(8)
    ]
    for _ in range(3):
        assert _race(runs) == [0] * 8
        heading = (race / "d.md").read_text("utf-8").split("\n", 3)[0]
        assert (race / "d-fig1.png").read_bytes() == figures[heading]
        assert _hidden(race) == []


def test_bench_compare_with_a_file_of_the_wrong_shape_fails_before_the_run(tmp_path):
    for data in ({"rows": [1, 2]}, {"rows": [{"kind": "plane"}]}, {"rows": [], "machine": 5}):
        baseline = tmp_path / "b.json"
        baseline.write_text(json.dumps(data), "utf-8")
        start = time.process_time()
        result = runner.invoke(app, ["bench", "--quick", "--compare", str(baseline)])
        assert time.process_time() - start < 3.0  # refused before any measuring
        assert result.exit_code == 2
        assert result.stderr.startswith(
            f"raysolve: error: --compare: {baseline} is not a saved raysolve bench --json: its "
            "rows have the wrong shape ("
        )


@pytest.mark.parametrize("length", [81, 1000, 130_000])
def test_a_usage_error_cuts_a_long_value(length):
    value = "x" * length
    args = ["plane", "--ray", "a", "--plane", "b", "--mode", value]
    result = runner.invoke(app, args)
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: Invalid value for '--mode': '{'x' * 40}…{'x' * 20}' ({length:,} "
        "characters) is not one of 'exact', 'float', 'adaptive'. (raysolve plane --help shows "
        "what it takes)\n"
    )


def test_a_usage_error_keeps_a_short_value_whole():
    result = runner.invoke(app, ["plane", "--ray", "a", "--plane", "b", "--mode", "x" * 80])
    assert f"'{'x' * 80}' is not one of" in result.stderr


def test_a_usage_error_cuts_a_long_unknown_option():
    result = runner.invoke(app, ["plane", "--ray", "a", "--plane", "b", "--" + "y" * 5000])
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: No such option: --{'y' * 38}…{'y' * 20} (5,002 characters) "
        "(raysolve plane --help shows what it takes)\n"
    )
