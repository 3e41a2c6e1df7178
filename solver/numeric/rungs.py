"""Adaptive's ladder on the near-tie workload: how often each rung decides and what it costs.

Every ray first meets float64's error bounds (the adaptive kernel over the whole batch); each
ray they cannot decide climbs :func:`solver.ladder.crossings` (mpmath intervals at 106, 212 and
424 bits) and, where no interval decides, the exact engine. One row a rung (mode
``rung <name>``): ``problems`` the rays that rung decided, ``certified`` their share of the
workload, ``seconds_per_solve`` what one ray decided there cost (float64: the kernel's time a
ray; an interval rung: the median of the ladder's time on its rays, the rungs below it tried
included; exact: the median exact solve from cold over up to ``sample`` of its rays, plus the
median time the ladder spent failing on them), ``wrong_decisions`` and ``max_rel_error`` against
the exact reference. A last row, ``ladder (every rung)``, is the whole workload's time a ray.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Iterator

import numpy as np

from ..core.intervals import PRECISIONS
from .batch import Batch
from .kinds import study_kind
from .study import Row, best_seconds, rel_errors

RUNGS = ("float64", *(f"interval-{p}" for p in PRECISIONS), "exact")
WORKLOAD = "near-tie"


def rung_rows(
    kind: str,
    batches: list[Batch],
    ref: list[tuple[np.ndarray, np.ndarray]],
    certain: list[np.ndarray],
    kernel: tuple[float, int, float],
    sample: int,
) -> Iterator[Row]:
    """The rows of :mod:`this module <.rungs>` for one kind's near-tie batches, given the
    exact reference (codes, values) of each batch, float64's certain masks and the adaptive
    kernel's (time over all of them, wrong decisions, largest error) on its certain rays."""
    from ..ladder import crossings
    from ..modes import shape_part, solve_in_mode, start_of
    from .benchrun import _entities

    entry = study_kind(kind)
    n = sum(len(c) for c in certain)
    decided = {r: 0 for r in RUNGS}
    seconds: dict[str, list[float]] = {r: [] for r in RUNGS}
    wrong = {r: 0 for r in RUNGS}
    got_v: dict[str, list] = {r: [] for r in RUNGS}
    want_v: dict[str, list] = {r: [] for r in RUNGS}
    decided["float64"] = int(sum(int(c.sum()) for c in certain))
    kernel_seconds, wrong["float64"], kernel_err = kernel
    seconds["float64"] = [kernel_seconds / max(n, 1)]
    left: list[tuple[dict, float]] = []
    for b, (rc, rv), ok in zip(batches, ref, certain, strict=True):
        for i in np.flatnonzero(~ok):
            problem = _entities(b, int(i))
            shape, ray = problem[kind], problem["ray"]
            start = time.perf_counter()
            found = crossings(shape, ray, shape_part, start_of)
            took = time.perf_counter() - start
            if found is None:
                left.append((problem, took))
                continue
            rung = f"interval-{found[2]}"
            decided[rung] += 1
            seconds[rung].append(took)
            code, values = entry.solution_codes(shape.result(ray, found[0]))
            wrong[rung] += int(code != rc[i])
            if code == rc[i]:
                got_v[rung].append(values)
                want_v[rung].append(rv[i])
    decided["exact"] = len(left)
    if left:
        step = max(1, len(left) // sample)
        picked = left[::step][:sample]
        exact = [
            best_seconds(lambda p=p: solve_in_mode(kind, p, "exact"), 1, cold=True)
            for p, _ in picked
        ]
        seconds["exact"] = [statistics.median(exact) + statistics.median(t for _, t in left)]
    total = 0.0
    for rung in RUNGS:
        cost = statistics.median(seconds[rung]) if seconds[rung] else None
        err = None
        if rung.startswith("interval-") and got_v[rung]:
            g = np.array(got_v[rung], dtype=float)
            w = np.array(want_v[rung], dtype=float)
            err = rel_errors(g, w, np.ones(len(g), bool), kind)
        elif rung == "float64":
            err = kernel_err
        elif rung == "exact":
            err = 0.0
        spent = (cost or 0.0) * (n if rung == "float64" else decided[rung])
        if rung.startswith("interval-"):
            spent = sum(seconds[rung])
        total += spent
        share = decided[rung] / max(n, 1)
        yield Row(
            kind, f"rung {rung}", WORKLOAD, cost, None, err, wrong[rung], decided[rung], None, share
        )
    yield Row(kind, "ladder (every rung)", WORKLOAD, total / max(n, 1), None, None, None, n)
