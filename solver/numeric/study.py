"""What accuracy costs: the measurements behind ``raysolve bench`` (timing and errors, not tests).

For each kind (plane, box, sphere, reflect) and each mode, on three workloads (the notes'
problems, random problems, the hard cases): median time per solve, rays per second for the
vectorised paths, the largest relative error against exact, and the number of wrong decisions.
Random problems use doubles as inputs, so the reference is exact: rational arithmetic
(``fractions``) for every decision and value that is rational, mpmath at 60 digits for roots.
The workloads are in :mod:`.batch`, the reference in :mod:`.reference`, the float modes in
:mod:`.floatmodes`; this module measures them and re-exports their API.
"""

from __future__ import annotations

import math
import statistics
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np

from .batch import Batch, big_batch, random_batches
from .floatmodes import _codes as _codes  # benchrun and the tests use it through study
from .floatmodes import adaptive_mode, float_mode, reflect_sphere_adaptive
from .kinds import study_kind, study_table
from .reference import _exact_one as _exact_one  # the tests use it through study
from .reference import box_code, exact_reference, exact_values, mp_errors, mp_solve


def __getattr__(name: str) -> tuple[str, ...]:
    if name == "KINDS":  # plane, box, sphere, reflect, reflect-sphere (and any registered since)
        return tuple(study_table())
    raise AttributeError(name)


# the study's whole API, defined here or in batch, reference and floatmodes
__all__ = [  # and KINDS (:func:`__getattr__`)
    "Batch",
    "Row",
    "adaptive_mode",
    "best_seconds",
    "big_batch",
    "blocked_adaptive",
    "box_code",
    "exact_reference",
    "exact_values",
    "float_mode",
    "median_seconds",
    "mp_errors",
    "mp_solve",
    "random_batches",
    "rays_per_second",
    "reflect_sphere_adaptive",
    "rel_errors",
]


@dataclass
class Row:
    kind: str
    mode: str
    workload: str
    seconds_per_solve: float | None  # median over single problems
    rays_per_second: float | None  # vectorised, over ``rays`` rays
    max_rel_error: float | None
    wrong_decisions: int | None
    problems: int
    fallbacks: int | None = None
    certified: float | None = None  # the share of rays adaptive certified (near-tie rows)
    rungs: dict | None = None  # exact near-tie rows: how many signs each rung of sign() decided

    def as_dict(self) -> dict:
        return asdict(self)


# --- measuring ----------------------------------------------------------------------------


def rays_per_second(
    fns: dict[str, Callable[[], object]], rays: int, repeats: int = 5
) -> dict[str, float]:
    """Rays per second of each path: the best of ``repeats`` runs, the paths interleaved.

    Interleaving (a, b, c, a, b, c, …) means a burst of load from another process falls on
    every path alike, so their ratios stay honest on a busy machine.
    """
    best = dict.fromkeys(fns, math.inf)
    for _ in range(repeats):
        for name, fn in fns.items():
            start = time.perf_counter()
            fn()
            best[name] = min(best[name], time.perf_counter() - start)
    return {name: rays / t for name, t in best.items()}


def best_seconds(fn: Callable[[], object], repeats: int = 3, cold: bool = False) -> float:
    """The best of ``repeats`` timings; ``cold`` empties sympy's cache before each, so a
    problem solved before (the reference) is not timed from the cache."""
    from sympy.core.cache import clear_cache

    best = math.inf
    for _ in range(repeats):
        if cold:
            clear_cache()
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def median_seconds(fns: list[Callable[[], object]], repeats: int = 3) -> float:
    """The median over problems of each problem's best time out of ``repeats``."""
    return statistics.median(best_seconds(fn, repeats) for fn in fns)


def rel_errors(got: np.ndarray, want: np.ndarray, same: np.ndarray, kind: str = "") -> float:
    """The largest relative error over rows whose decisions agree (absolute where exact is 0).

    For reflections (a kind whose values are a unit vector's) the error is |R − R_exact| per
    component against |R_exact| = 1.
    """
    got, want = got[same], want[same]
    ok = ~np.isnan(want)
    if not ok.any():
        return 0.0
    absolute = bool(kind) and study_kind(kind).unit_values
    scale = 1.0 if absolute else np.where(want[ok] != 0, np.abs(want[ok]), 1.0)
    return float(np.nanmax(np.abs(got[ok] - want[ok]) / scale))


BLOCK = 1 << 16  # rays per call of blocked_adaptive: bounds the temporaries, not the speed


def blocked_adaptive(b: Batch) -> None:
    """The adaptive kernels over a whole batch, 2¹⁶ rays a call (most block it themselves;
    the reflection off a sphere would otherwise hold 40 MB of temporaries at 2.5·10⁵ rays)."""
    for start in range(0, len(b.D), BLOCK):
        end = start + BLOCK
        adaptive_mode(Batch(b.kind, b.O[start:end], b.D[start:end], b.obj))
