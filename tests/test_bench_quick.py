"""``raysolve bench --quick`` (the run CI uses) and the comparison with a saved run.

The timings are the bench's output, not asserted here: these tests check what it measures and
decides (near-tie rows, certified shares, 0 wrong decisions for adaptive) and that a saved run
compares with a new one, its flags set where they should be.
"""

from __future__ import annotations

import copy
import json

import pytest
from typer.testing import CliRunner

from solver.cli.app import app
from solver.cli.bench import QUICK
from solver.errors import RaysolveError
from solver.numeric.benchjson import compare, read_baseline, summary

runner = CliRunner()


@pytest.fixture(scope="module")
def quick() -> dict:
    got = runner.invoke(app, ["bench", "--quick", "--json"])
    assert got.exit_code == 0, got.output
    return json.loads(got.stdout)


def test_quick_runs_the_quick_plan_on_every_workload(quick):
    assert quick["plan"]["problems"] == QUICK.problems == quick["problems"]
    assert quick["plan"]["rays"] == QUICK.rays and quick["plan"]["ties"] == QUICK.ties
    assert len(quick["machine"]["load"]) == 2
    workloads = {(r["kind"], r["workload"]) for r in quick["rows"]}
    for kind in ("plane", "box", "sphere"):
        assert (kind, "near-tie") in workloads
    assert ("reflect", "near-tie") not in workloads
    for r in quick["rows"]:
        if r["mode"].startswith("adaptive"):
            assert r["wrong_decisions"] == 0, r
    near = [r for r in quick["rows"] if r["mode"] == "adaptive" and r["workload"] == "near-tie"]
    assert len(near) == 3 and all(0 < r["certified"] < 1 for r in near)
    assert all(r["problems"] == QUICK.ties for r in near)


def test_a_run_compared_with_itself_flags_nothing(quick):
    entries = compare(quick, quick)
    assert len(entries) == len(quick["rows"])
    assert all(e["flags"] == [] for e in entries)
    ratios = [e["ratio"] for e in entries if e["ratio"] is not None]
    assert ratios and all(r == 1.0 for r in ratios)
    assert summary(entries)["speed_ratio_geomean"] == pytest.approx(1.0)


def test_compare_flags_speed_accuracy_and_missing_rows(quick):
    later = copy.deepcopy(quick)
    rows = later["rows"]
    fast = next(r for r in rows if r["rays_per_second"])
    fast["rays_per_second"] *= 0.5
    solve = next(r for r in rows if r["seconds_per_solve"] and not r["rays_per_second"])
    solve["seconds_per_solve"] /= 2  # twice as fast
    wrong = next(r for r in rows if r["mode"] == "f64 stable" and r["workload"] == "random")
    wrong["wrong_decisions"] += 3
    err = next(r for r in rows if r["max_rel_error"] and r["mode"] == "f64 naive")
    err["max_rel_error"] *= 100
    gone = rows.pop()
    rows.append(dict(gone, mode="f64 brand new"))
    by = {e["key"]: e for e in compare(quick, later)}

    def key(r):
        return (r["kind"], r["workload"], r["mode"])

    assert by[key(fast)]["flags"] == ["slower"] and by[key(fast)]["ratio"] == pytest.approx(0.5)
    assert by[key(solve)]["flags"] == ["faster"] and by[key(solve)]["ratio"] == pytest.approx(2)
    assert "accuracy" in by[key(wrong)]["flags"]
    assert "accuracy" in by[key(err)]["flags"]
    assert by[key(gone)]["flags"] == ["gone"]
    assert by[(gone["kind"], gone["workload"], "f64 brand new")]["flags"] == ["new"]
    counts = summary(list(by.values()))["flags"]
    assert counts["slower"] == 1 and counts["gone"] == 1 and counts["accuracy"] >= 2


def test_compare_on_the_command_line(quick, tmp_path, monkeypatch):
    monkeypatch.setenv("COLUMNS", "300")  # the title holds the whole path
    saved = tmp_path / "base.json"
    saved.write_text(json.dumps(quick), encoding="utf-8")
    got = runner.invoke(app, ["bench", "--quick", "--compare", str(saved)])
    assert got.exit_code == 0, got.output
    assert f"against {saved}" in got.output and "geometric mean" in got.output


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (None, "does not exist"),
        ("{not json", "is not a bench JSON file"),
        ('{"machine": {}}', "has no 'rows'"),
    ],
)
def test_a_bad_baseline_is_one_clear_error_before_the_run(tmp_path, content, message):
    path = tmp_path / "base.json"
    if content is not None:
        path.write_text(content, encoding="utf-8")
    with pytest.raises(RaysolveError, match=message):
        read_baseline(path)
    got = runner.invoke(app, ["bench", "--quick", "--compare", str(path)])
    assert got.exit_code == 2
    assert got.output.count("\n") == 1 and message in got.output


def test_the_committed_baseline_reads():
    from pathlib import Path

    base = read_baseline(Path(__file__).parents[1] / "benchmarks" / "baseline.json")
    assert base["plan"]["problems"] >= 1000 and base["rows"]


def test_the_accuracy_page_is_written_from_the_bench_json(quick, tmp_path):
    """benchmarks/accuracy_page.py on the --quick run's JSON: the page's sections, the plan and
    machine as the JSON has them, the near-tie rungs and every row; docs/accuracy.md has the
    same sections (it is that script's output on the default plan)."""
    import re
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    saved = tmp_path / "run.json"
    saved.write_text(json.dumps(quick))
    page = tmp_path / "accuracy.md"
    done = subprocess.run(
        [
            sys.executable,
            str(root / "benchmarks" / "accuracy_page.py"),
            str(saved),
            "-o",
            str(page),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    text = page.read_text()
    heads = re.findall(r"^#+ .*$", text, flags=re.M)
    assert heads == ["# What accuracy costs", "## The run", "## Every row", "## Elsewhere"]
    plan = quick["plan"]
    assert f"the plan {plan['problems']} random problems and {plan['ties']} near-tie" in text
    assert f"{plan['rays']} rays for each rays-per-second figure" in text
    assert f"seed {quick['seed']}" in text and quick["machine"]["cpu"] in text
    rungs = [
        line for line in text.splitlines() if re.match(r"\| (plane|box|sphere) \| \d+ of", line)
    ]
    assert [r.split(" | ")[0] for r in rungs] == ["| plane", "| box", "| sphere"]
    table = [line for line in text.splitlines() if line.count(" | ") == 9]
    assert len(table) == len(quick["rows"]) + 1  # the header and every row
    shipped = (root / "docs" / "accuracy.md").read_text()
    assert re.findall(r"^#+ .*$", shipped, flags=re.M) == heads
    assert "written by `benchmarks/accuracy_page.py`" in shipped


def test_the_near_tie_exact_rows_count_the_signs_each_rung_decided(quick):
    """The exact engine's sign() on the near-tie problems it was timed on: how many signs were
    rational (or p + q√m), decided by an interval at 106, 212 or 424 bits, or needed a proof."""
    rungs = {"rational", "surd", "interval-106", "interval-212", "interval-424", "proof"}
    exact = [r for r in quick["rows"] if r["mode"] == "exact" and r["workload"] == "near-tie"]
    assert [r["kind"] for r in exact] == ["plane", "box", "sphere"]
    for r in exact:
        assert r["rungs"] and set(r["rungs"]) <= rungs
        assert all(isinstance(v, int) and v > 0 for v in r["rungs"].values())
