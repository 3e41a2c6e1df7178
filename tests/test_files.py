"""Files are never lost: every command that writes refuses an existing file without --force,
writes atomically (a temporary file and a rename), and writes nothing when its input is bad."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hostile_support import ROOT, assert_own_error, invoke

from solver.errors import RaysolveError
from solver.fileout import write_atomic

SCENE = str(ROOT / "exercises" / "scenes" / "sample.toml")
OLD = b"a teacher's file that must survive\n"

#: (command writing FILE, a bad-input variant of it that must write nothing)
WRITERS = {
    "check --report": (
        ["check", "--batch", "class.csv", "--report", "FILE.csv"],
        ["check", "--batch", "missing.csv", "--report", "FILE.csv"],
    ),
    "generate -o": (
        ["generate", "plane-example", "--format", "md", "-o", "FILE.md"],
        ["generate", "no-such-exercise", "--format", "md", "-o", "FILE.md"],
    ),
    "practice -o": (
        ["practice", "plane", "--seed", "1", "--count", "2", "--format", "md", "-o", "FILE.md"],
        ["practice", "plane", "--seed", "1", "--count", "2", "--format", "md", "-o", "x/FILE.md"],
    ),
    "practice --answers": (
        ["practice", "plane", "--seed", "1", "--count", "2", "--answers", "FILE.md"],
        ["practice", "plane", "--seed", "1", "--count", "2", "--answers", "x/FILE.md"],
    ),
    "plane --format -o": (
        [
            "plane",
            "--ray",
            "(1,0,0)+t(1,0,-2)",
            "--plane",
            "z = 0",
            "--format",
            "md",
            "-o",
            "FILE.md",
        ],
        [
            "plane",
            "--ray",
            "(1,0,0)+t(1,0,0",
            "--plane",
            "z = 0",
            "--format",
            "md",
            "-o",
            "FILE.md",
        ],
    ),
    "sphere --plot": (
        ["sphere", "--ray", "(-3,0,0)+t(1,1,0)", "--sphere", "x^2+y^2+z^2=5", "--plot", "FILE.png"],
        [
            "sphere",
            "--ray",
            "(-3,0,0)+t(1,1,0)",
            "--sphere",
            "x^2+y^2+z^2=-5",
            "--plot",
            "FILE.png",
        ],
    ),
    "render -o": (
        ["render", SCENE, "-o", "FILE.png", "--size", "16x12"],
        ["render", "missing.toml", "-o", "FILE.png", "--size", "16x12"],
    ),
}


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "class.csv").write_text(
        'student,exercise,answer\nada,plane-example,"(5/3, 0, -4/3), behind"\n', "utf-8"
    )
    return tmp_path


def _target(args: list[str]) -> str:
    return next(a for a in args if a.startswith("FILE") or "/FILE" in a)


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.rglob(".*.tmp"))


@pytest.mark.parametrize("name", sorted(WRITERS))
def test_an_existing_file_is_never_overwritten_without_force(name, folder):
    args, _ = WRITERS[name]
    target = folder / _target(args)
    target.write_bytes(OLD)
    result = invoke(args)
    assert_own_error(result, f"{_target(args)} already exists; pass --force to overwrite it")
    assert target.read_bytes() == OLD
    assert _leftovers(folder) == []


@pytest.mark.parametrize("name", sorted(WRITERS))
def test_force_replaces_the_file_whole(name, folder):
    args, _ = WRITERS[name]
    target = folder / _target(args)
    target.write_bytes(OLD)
    result = invoke([*args, "--force"])
    assert result.exit_code in (0, 1), result.output  # check exits 1 when an answer is wrong
    data = target.read_bytes()
    assert data != OLD and len(data) > 100
    if target.suffix == ".png":
        assert data.startswith(b"\x89PNG\r\n\x1a\n")
    assert _leftovers(folder) == []


@pytest.mark.parametrize("name", sorted(WRITERS))
def test_bad_input_writes_no_file(name, folder):
    _, bad = WRITERS[name]
    before = sorted(p.name for p in folder.iterdir())
    result = invoke(bad)
    assert result.exit_code == 2, result.output
    assert "Traceback" not in result.output and "internal error" not in result.output
    assert sorted(p.name for p in folder.iterdir()) == before


def test_a_write_that_fails_part_way_leaves_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "report.csv"
    target.write_bytes(OLD)

    def broken(fd: int) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", broken)
    with pytest.raises(RaysolveError, match=r"^cannot write .*report.csv: the disk is full$"):
        write_atomic(target, "new contents", force=True)
    assert target.read_bytes() == OLD
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.csv"]


def test_a_new_file_that_fails_part_way_is_not_left_half_written(tmp_path, monkeypatch):
    monkeypatch.setattr(os, "link", lambda *a, **k: (_ for _ in ()).throw(OSError(5, "I/O error")))
    with pytest.raises(RaysolveError, match=r"^cannot write .*new.md: I/O error$"):
        write_atomic(tmp_path / "new.md", "x" * 10_000)
    assert list(tmp_path.iterdir()) == []


def test_output_to_a_folder_or_a_missing_folder_is_refused(tmp_path):
    (tmp_path / "dir.md").mkdir()
    with pytest.raises(RaysolveError, match=r"dir.md is a folder, not a file"):
        write_atomic(tmp_path / "dir.md", "x", force=True)
    with pytest.raises(RaysolveError, match=r"the folder .*nowhere does not exist"):
        write_atomic(tmp_path / "nowhere" / "a.md", "x")


def test_bench_plot_refuses_an_existing_file_before_it_runs(folder):
    target = folder / "cost.png"
    target.write_bytes(OLD)
    result = invoke(["bench", "--problems", "100", "--rays", "1", "--plot", "cost.png"])
    assert_own_error(result, "cost.png already exists; pass --force to overwrite it")
    assert target.read_bytes() == OLD


def test_bench_plot_is_written_whole_and_only_with_force(folder):
    from solver.cli.bench import plot

    rows = [
        {"workload": "random", "max_rel_error": 1e-16, "rays_per_second": 1e7}
        | {"seconds_per_solve": None, "kind": "sphere", "mode": "float"},
        {"workload": "random", "max_rel_error": 0.0, "rays_per_second": None}
        | {"seconds_per_solve": 1e-4, "kind": "sphere", "mode": "exact"},
    ]
    target = folder / "cost.png"
    target.write_bytes(OLD)
    with pytest.raises(RaysolveError, match="already exists; pass --force"):
        plot(rows, target)
    assert target.read_bytes() == OLD
    plot(rows, target, force=True)
    assert target.read_bytes().startswith(b"\x89PNG\r\n\x1a\n")
    assert _leftovers(folder) == []
