"""The exact reference of the accuracy study, and mpmath as a peer.

Every decision and value that is rational is worked out in rational arithmetic (``fractions``)
from the doubles given; roots in mpmath at 60 digits. :func:`mp_solve` is the same problem in
mpmath throughout (a peer to compare, not the reference). Each kind's reference and peer are
its entry's (:mod:`.kinds`).
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np

from .batch import Batch
from .kinds import study_kind
from .kinds.box import box_code
from .kinds.exactnum import mp

__all__ = ["box_code", "exact_reference", "exact_values", "mp_errors", "mp_solve"]


def exact_reference(b: Batch) -> tuple[np.ndarray, np.ndarray]:
    """(decision codes (N,), values (N, k) as 60-digit mpf rounded to float) for a batch."""
    codes, values = [], []
    for o, d in zip(b.O, b.D, strict=True):
        c, v = _exact_one(b.kind, o, d, b.obj)
        codes.append(c)
        values.append(v)
    return np.array(codes), np.array(values, dtype=np.float64)


def _exact_one(kind: str, o, d, obj) -> tuple[int, list[float]]:
    code, values = exact_values(kind, o, d, obj)
    return code, [float(v) for v in values]


def exact_values(kind: str, o, d, obj) -> tuple[int, list]:
    """The decision code and the values, exact (Fraction) or 60-digit mpf; NaN where none."""
    return study_kind(kind).exact(o, d, obj)


def mp_solve(kind: str, o, d, obj, dps: int = 50) -> tuple[int, list]:
    """The same problem in mpmath at ``dps`` digits throughout (a peer, not the reference)."""
    with mpmath.workdps(dps):
        return study_kind(kind).peer(o, d, obj)


def mp_errors(kind: str, b: Batch, count: int) -> tuple[float, int]:
    """mpmath at 50 digits on the first ``count`` problems of a batch against the reference:
    (largest relative error, computed at 60 digits; wrong decisions). Absolute where the
    values are a unit vector's components (the reflections) or the exact value is 0."""
    absolute = study_kind(kind).unit_values
    worst, wrong = 0.0, 0
    for o, d in zip(b.O[:count], b.D[:count], strict=True):
        want_code, want = exact_values(kind, o, d, b.obj)
        code, got = mp_solve(kind, o, d, b.obj)
        if code != want_code:
            wrong += 1
            continue
        for g, w in zip(got, want, strict=True):
            if isinstance(w, float) and math.isnan(w):
                continue
            w = mp(w) if isinstance(w, Fraction) else w
            err = abs(g - w) if absolute or w == 0 else abs(g - w) / abs(w)
            worst = max(worst, float(err))
    return worst, wrong
