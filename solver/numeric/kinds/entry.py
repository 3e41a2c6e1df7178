"""What the accuracy study knows of one workload kind, as one frozen entry (:class:`StudyKind`).

Each kind's module (:mod:`.plane`, :mod:`.box`, :mod:`.sphere`, :mod:`.reflect`) fills one
entry; :mod:`solver.numeric.kinds` collects them in one table, and the study, the bench and the
near-tie workload look a kind up there instead of testing its name.
"""

# ruff: noqa: E741 - O and D are origins and directions
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from ...core.bounded import BVec

Arrays = tuple[np.ndarray, ...]
Decided = tuple[int, list]  # a decision code and its values (exact, mpf or float; NaN: none)


class Workload(Protocol):
    """N rays against one object (:class:`solver.numeric.batch.Batch` is one)."""

    kind: str
    O: np.ndarray
    D: np.ndarray
    obj: dict

    @property
    def shape(self) -> Any: ...


@dataclass(frozen=True)
class StudyKind:
    """One workload kind of the study, described once.

    - ``exact_shape(obj)``: the object as an exact shape of exactly these doubles (None when
      the kind has no shape, as a reflection off a given normal);
    - ``random(rng, per, spread)``: one random object and ``per`` rays (origins, targets, the
      object), ``spread`` giving coordinates over decades; ``big_obj()`` the object of the
      rays-per-second batch (None: keep the first random one's);
    - ``floats(b, mode)``: the raw answers of 'stable', 'naive' or 'float32';
      ``bounded(b)``: the adaptive answers and the mask of rays they are certain about;
    - ``codes(vals, b)``: the decision codes of raw answers, and their values, as ``exact``
      makes them; ``exact(o, d, obj)``: the exact reference of one ray; ``peer(o, d, obj)``:
      the same in mpmath at the working precision (a peer, not the reference);
    - ``unit_values``: the values are a unit vector's components, so errors are absolute;
    - ``from_problem(problem)`` and ``to_problem(b, i)``: an exact problem as the doubles
      nearest it (O, D, object), and ray i of a batch as an exact problem;
      ``solution_codes(result)``: an exact or mode solution's result in the form of ``exact``;
    - ``hard()``: the hard cases; ``geometry(problem)``: the same problem in sympy.geometry,
      when the bench times it; ``near_ties(rng, n)``: n rays on the edge of a decision
      (O, D, object), when the kind has a near-tie workload.
    """

    name: str
    exact_shape: Callable[[dict], Any]
    random: Callable[[np.random.Generator, int, Callable], tuple[np.ndarray, np.ndarray, dict]]
    big_obj: Callable[[], dict] | None
    floats: Callable[[Workload, str], Arrays]
    bounded: Callable[[Workload], tuple[Arrays, np.ndarray]]
    codes: Callable[[Arrays, Workload], tuple[np.ndarray, np.ndarray]]
    exact: Callable[[Any, Any, dict], Decided]
    peer: Callable[[Any, Any, dict], Decided]
    unit_values: bool
    from_problem: Callable[[dict], tuple[np.ndarray, np.ndarray, dict]]
    to_problem: Callable[[Workload, int], dict]
    solution_codes: Callable[[Any], tuple[int, list[float]]]
    hard: Callable[[], list[dict]]
    geometry: Callable[[dict], object] | None = None
    near_ties: Callable[[np.random.Generator, int], tuple] | None = None
    scored: Callable[[np.ndarray, str], np.ndarray] | None = None
    """``scored(codes, mode)``: the part of the decision codes a raw mode computes, to score
    it on (None: all of them); the box's naive kernel returns t only, not faces."""


def float_inputs(b: Workload, mode: str):
    """The shape's float form and the rays in the precision of ``mode`` ('float32' or not)."""
    form = b.shape.floats(np.float32) if mode == "float32" else b.shape.floats()
    form.near = False  # the bare kernel: no pass naming the decisions within the rounding
    if mode == "float32":
        return form, b.O.astype(np.float32), b.D.astype(np.float32)
    return form, b.O, b.D


def first_ahead(t0: np.ndarray, t1: np.ndarray) -> np.ndarray:
    """The first of two roots that is ≥ 0 (NaN where neither is)."""
    return np.where(t0 >= 0, t0, np.where(t1 >= 0, t1, np.nan))


def bv(x: np.ndarray) -> BVec:
    """Doubles as exact bounded vectors (bound 0)."""
    return BVec.of_arrays(x, np.zeros_like(x))
