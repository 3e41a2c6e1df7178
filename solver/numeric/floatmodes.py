"""The float modes of the accuracy study over a whole batch: 'stable', 'naive', 'float32' and
'adaptive', all computed by the shapes' own forms (:mod:`solver.core.shapes`) through each
kind's entry (:mod:`.kinds`), and the decision codes of their answers (to compare with
:func:`.reference.exact_reference`).
"""

from __future__ import annotations

import numpy as np

from .batch import Batch
from .kinds import study_kind
from .kinds.reflect import sphere_bounded


def _codes(kind: str, vals: tuple[np.ndarray, ...], b: Batch) -> tuple[np.ndarray, np.ndarray]:
    """Decision codes (as :func:`.reference.exact_values` makes them) and values."""
    return study_kind(kind).codes(vals, b)


def float_mode(mode: str, b: Batch) -> tuple[np.ndarray, ...]:
    """The raw answers of a float mode ('stable', 'naive', 'float32') for a batch; 'float32'
    is the stable formulas in single precision, its answers returned as doubles."""
    if mode != "float32":
        return b.study.floats(b, mode)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        out = b.study.floats(b, mode)
    return tuple(x if np.asarray(x).dtype.kind == "i" else np.asarray(x, np.float64) for x in out)


def reflect_sphere_adaptive(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """Sure roots, then the reflection there."""
    return sphere_bounded(b)


def adaptive_mode(b: Batch) -> tuple[tuple[np.ndarray, ...], np.ndarray]:
    """The adaptive answers (floats) and the mask of rays it is certain about: the shapes'
    bounded forms on the batch's doubles (exact inputs); the caller hands the uncertain rays
    to the exact engine."""
    return b.study.bounded(b)
