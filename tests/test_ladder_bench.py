"""The near-tie workload up adaptive's ladder (solver/numeric/rungs.py): every ray is decided by
exactly one rung, the float64 rung's rays are the adaptive kernel's certified ones, the interval
rungs' decisions are scored against the exact reference and are right, and the accuracy page's
ladder table is the rows' figures."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from solver.numeric import ties
from solver.numeric.rungs import RUNGS

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


@pytest.fixture(scope="module")
def rows() -> list[dict]:
    rng = np.random.default_rng(7)
    return [r.as_dict() for kind in ties.KINDS for r in ties.rows(kind, 60, rng, 2)]


def test_every_near_tie_ray_is_decided_by_one_rung_and_rightly(rows):
    for kind in ties.KINDS:
        got = {r["mode"]: r for r in rows if r["kind"] == kind}
        ada, total = got["adaptive"], got["ladder (every rung)"]
        cells = [got[f"rung {r}"] for r in RUNGS]
        n = ada["problems"]
        assert total["problems"] == n and sum(c["problems"] for c in cells) == n
        assert cells[0]["problems"] == n - ada["fallbacks"]  # float64's certain rays
        assert sum(c["certified"] for c in cells) == pytest.approx(1.0)
        assert all(c["wrong_decisions"] == 0 for c in cells), kind
        # the near ties are doubles: an interval holds them exactly, so the 106 bits decide
        # what float64 could not (exact ties included: an exact zero)
        assert cells[1]["problems"] == ada["fallbacks"] > 0
        assert cells[1]["seconds_per_solve"] > cells[0]["seconds_per_solve"] > 0
        assert cells[1]["max_rel_error"] < 1e-15


def test_the_accuracy_page_shows_the_ladder_rows(rows):
    from benchmarks.accuracy_page import ladder
    from solver.cli.bench import _time

    text = ladder({"rows": rows})
    lines = [line for line in text.splitlines() if line.startswith("| ")]
    assert lines[0] == "| kind | " + " | ".join(RUNGS) + " | every rung: time / ray | wrong |"
    assert [line.split(" | ")[0] for line in lines[1:]] == [f"| {k}" for k in ties.KINDS]
    for kind, line in zip(ties.KINDS, lines[1:], strict=True):
        got = {r["mode"]: r for r in rows if r["kind"] == kind}
        f64 = got["rung float64"]
        cell = f"{f64['problems']} ({f64['certified']:.1%}), {_time(f64['seconds_per_solve'])}"
        assert line.split(" | ")[1] == cell
        assert line.endswith(f" | {_time(got['ladder (every rung)']['seconds_per_solve'])} | 0 |")
    assert "0 wrong decisions in 180 rays" in text
