"""The bench's terminal table: one table per kind, readable at 80 columns, and --plain ASCII."""

from __future__ import annotations

import io

from rich.console import Console
from typer.testing import CliRunner

from solver.cli import bench
from solver.cli.app import app
from solver.numeric import study

MODES = (
    "exact",
    "adaptive",
    "adaptive + exact",
    "f64 (solve)",
    "f64 stable",
    "f64 naive",
    "f32 stable",
    "mpmath 50d",
    "sympy.geometry",
    "f64 numba",
    "f64 numba ×2",
)


def _rows() -> list[dict]:
    """Every kind, workload and mode, with the widest figures a full run gives."""
    rows = []
    for kind in study.KINDS:
        for workload in ("notes", "hard", "random", "near-tie"):
            for mode in MODES:
                rows.append(
                    {
                        "kind": kind,
                        "workload": workload,
                        "mode": mode,
                        "seconds_per_solve": 0.000123456,
                        "rays_per_second": 123456789.0,
                        "max_rel_error": 1.5e-16,
                        "wrong_decisions": 20000,
                        "fallbacks": 20000,
                        "certified": 1.0,
                        "problems": 20000,
                    }
                )
    rows.append(
        dict(rows[-1], mode="f64 numba", note="not installed (pip install 'raysolve[fast]')")
    )
    return rows


def _shown(rows: list[dict], plain: bool) -> list[str]:
    out = io.StringIO()
    Console(file=out, width=80, color_system=None, _environ={}).print(
        bench.table(rows, "raysolve bench — 2 cores", plain)
    )
    return out.getvalue().splitlines()


def test_every_row_fits_80_columns_with_its_names_whole():
    lines = _shown(_rows(), plain=False)
    assert max(len(line.rstrip()) for line in lines) <= 80
    assert not any("…" in line for line in lines)  # nothing cut short
    modes = {line[2:].split("  ")[0] for line in lines if line.startswith("  ") and line[2] != " "}
    assert modes == set(MODES)
    assert [line.strip() for line in lines if line.strip() in study.KINDS] == list(study.KINDS)
    row = next(line for line in lines if line.startswith("  adaptive + exact"))
    assert row.split()[-8:] == [
        "123",
        "µs",
        "1.23e+08",
        "1.5e-16",
        "20000",
        "20000",
        "100.0%",
        "20000",
    ]
    assert any("f64 numba: not installed (pip install 'raysolve[fast]')" in ln for ln in lines)


def test_plain_is_ascii():
    lines = _shown(_rows(), plain=True)
    assert all(line.isascii() for line in lines)
    assert lines[0] == "raysolve bench - 2 cores"
    row = next(line for line in lines if line.startswith("  f64 numba x2"))
    assert row.split()[-7:-5] == ["us", "1.23e+08"]


def test_the_command_takes_plain(monkeypatch):
    rows = _rows()[:12]
    monkeypatch.setattr(bench, "run", lambda plan, seed, progress=None: rows)
    monkeypatch.setenv("COLUMNS", "80")
    got = CliRunner().invoke(app, ["bench", "--quick", "--plain"])
    assert got.exit_code == 0, got.output
    assert got.stdout.isascii()
    assert "  adaptive + exact" in got.stdout and "plane" in got.stdout.splitlines()[2]
    assert max(len(line) for line in got.stdout.splitlines()) <= 80
