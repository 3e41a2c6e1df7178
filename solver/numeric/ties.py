"""The near-tie workload of ``raysolve bench``: rays whose decisions are as close as doubles allow.

Random rays almost never come near a tie, so there adaptive certifies everything and its price
looks like a few array passes. Here every ray is built to sit on (or a hair from) the edge of a
decision, at coordinates spread over decades:

- sphere: rays grazing the sphere, their distance from the centre r·(1 + ε), |ε| from 10⁻¹⁸
  (a double cannot tell) to 10⁻⁶ (it can), so hit, tangent or miss is the question;
- plane: directions almost in the plane (n·v = δ·|n||v|, |δ| from 10⁻¹⁸ to 10⁻⁶), half of them
  from origins a hair from the plane (the sign of t), so front or back, parallel, ahead;
- box: rays through an edge or a corner of the box, moved by ε as above, so which face (or
  edge), touch or cross.

Each kind's near ties are drawn by its entry (:mod:`.kinds`). The inputs are doubles, so the
exact reference of :mod:`.reference` knows every answer.
"""

from __future__ import annotations

import statistics
from collections.abc import Iterator

import numpy as np

from ..core.scalar import RUNGS
from .batch import Batch
from .floatmodes import _codes, adaptive_mode, float_mode
from .kinds import study_kind, study_table
from .reference import exact_reference
from .rungs import rung_rows
from .study import Row, best_seconds, rel_errors

WORKLOAD = "near-tie"


def __getattr__(name: str) -> tuple[str, ...]:
    if name == "KINDS":  # the kinds with a near-tie workload: plane, box, sphere
        return tuple(name for name, k in study_table().items() if k.near_ties)
    raise AttributeError(name)


def near_tie_batches(kind: str, problems: int, rng: np.random.Generator) -> list[Batch]:
    """``problems`` near-tie problems of ``kind`` as 10 objects × problems/10 rays."""
    per = max(1, problems // 10)
    make = study_kind(kind).near_ties
    return [Batch(kind, *make(rng, per)) for _ in range(max(1, problems // per))]


def rows(kind: str, problems: int, rng: np.random.Generator, sample: int = 10) -> Iterator[Row]:
    """The near-tie rows of ``kind``: what each path decides wrongly, and what certainty costs.

    ``adaptive`` is its kernel alone over every ray, with the share it certifies;
    ``adaptive + exact`` adds, for each ray it cannot certify, the exact engine's time on such
    a ray (the median over ``sample`` of them, each solved from cold), which is what a caller
    pays to get every answer right. Its decisions are exact by construction (fallbacks take the
    exact answer), so its errors are the certified rays' errors.
    """
    batches = near_tie_batches(kind, problems, rng)
    ref = [exact_reference(b) for b in batches]
    ref_c = np.concatenate([c for c, _ in ref])
    ref_v = np.concatenate([v for _, v in ref])
    n = len(ref_c)
    # adaptive, its fallbacks given the exact answers
    codes, vals, certain_all = [], [], []
    for b, (rc, rv) in zip(batches, ref, strict=True):
        out, certain = adaptive_mode(b)
        c, v = _codes(kind, out, b)
        codes.append(np.where(certain, c, rc))
        vals.append(np.where(certain[:, None], v, rv))
        certain_all.append(certain)
    c, v, certain = np.concatenate(codes), np.concatenate(vals), np.concatenate(certain_all)
    same = c == ref_c
    err, wrong = rel_errors(v, ref_v, same, kind), int((~same).sum())
    falls = int((~certain).sum())
    t_kernel = sum(best_seconds(lambda b=b: adaptive_mode(b), 3) for b in batches)
    before = dict(RUNGS)
    t_fall = _fallback_seconds(kind, batches, certain_all, sample)
    rungs = {k: v - before.get(k, 0) for k, v in RUNGS.items() if v > before.get(k, 0)}
    share = 1 - falls / n
    yield Row(kind, "exact", WORKLOAD, t_fall, None, 0.0, 0, min(sample, n), rungs=rungs)
    yield Row(kind, "adaptive", WORKLOAD, None, n / t_kernel, err, wrong, n, falls, share)
    total = t_kernel + falls * (t_fall or 0.0)
    yield Row(kind, "adaptive + exact", WORKLOAD, total / n, n / total, err, wrong, n, falls, share)
    yield from rung_rows(kind, batches, ref, certain_all, (t_kernel, wrong, err), sample)
    for label, mode in (("f64 stable", "stable"), ("f64 naive", "naive")):
        got = [_codes(kind, float_mode(mode, b), b) for b in batches]
        c = np.concatenate([g for g, _ in got])
        v = np.concatenate([x for _, x in got])
        keep = study_kind(kind).scored  # what the kernel computes (the box's naive: t only)
        same = keep(c, mode) == keep(ref_c, mode) if keep else c == ref_c
        t = sum(best_seconds(lambda b=b, m=mode: float_mode(m, b), 3) for b in batches)
        yield Row(
            kind,
            label,
            WORKLOAD,
            None,
            n / t,
            rel_errors(v, ref_v, same, kind),
            int((~same).sum()),
            n,
        )


def _fallback_seconds(
    kind: str, batches: list[Batch], certain: list[np.ndarray], sample: int
) -> float | None:
    """The exact engine's median time, from cold, on up to ``sample`` rays adaptive left to it
    (on certified rays when it left none, so the row still says what exact costs here)."""
    from ..modes import solve_in_mode
    from .benchrun import _entities

    picked = [
        (b, int(i)) for b, ok in zip(batches, certain, strict=True) for i in np.flatnonzero(~ok)
    ]
    if not picked:
        picked = [(b, 0) for b in batches]
    step = max(1, len(picked) // sample)
    problems = [_entities(b, i) for b, i in picked[::step][:sample]]
    times = [
        best_seconds(lambda p=p: solve_in_mode(kind, p, "exact"), 1, cold=True) for p in problems
    ]
    return statistics.median(times) if times else None
