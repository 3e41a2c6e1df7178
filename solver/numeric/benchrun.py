"""The runs of ``raysolve bench``: every kind, mode and workload, measured in one go (what
each kind brings, its problems, its codes and its peers, is its entry in :mod:`.kinds`)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from functools import cache

import numpy as np

from ..core.results import Solution
from ..modes import mode_info, solve_in_mode
from . import benchcompiled, study
from .kinds import study_kind
from .study import Batch, Row
from .study import best_seconds as _best

FLOAT_MODES = ("f64 stable", "f64 naive", "f32 stable")
_RAW = {"f64 stable": "stable", "f64 naive": "naive", "f32 stable": "float32"}


def codes_from_solution(sol: Solution) -> tuple[int, list[float]]:
    """A solution's decisions and numbers in the form of :func:`study._exact_one`."""
    if sol.kind not in study.KINDS:
        raise TypeError(type(sol.result).__name__)
    return study_kind(sol.kind).solution_codes(sol.result)


def _batch_of(kind: str, problem: dict) -> Batch:
    """One problem as a one-ray batch of the doubles nearest its exact inputs."""
    return Batch(kind, *study_kind(kind).from_problem(problem))


def _entities(b: Batch, i: int) -> dict:
    """Problem i of a random batch as exact core entities (the doubles, exactly)."""
    return b.study.to_problem(b, i)


def notes_problems(kind: str) -> list[dict]:
    return [sol.problem for sol in _notes_solutions() if sol.kind == kind]


@cache
def _notes_solutions() -> tuple[Solution, ...]:
    """The catalogue's problems of the study's kinds, solved once for every kind's rows."""
    from ..catalogue import catalogue

    return tuple(ex.solve() for ex in catalogue().values() if ex.kind in study.KINDS)


def hard_problems(kind: str) -> list[dict]:
    """The issue's eight hard cases, by kind (case 8 gives the reflect problem at its hit)."""
    return study_kind(kind).hard()


def _scored(kind: str, label: str, codes, ref):
    """The codes a raw float mode is scored on, and the reference's: what the kernel computes
    (the box's naive slab test returns t only, so its faces are not counted)."""
    keep = study_kind(kind).scored
    if keep is None:
        return np.asarray(codes), np.asarray(ref)
    return keep(np.asarray(codes), _RAW[label]), keep(np.asarray(ref), _RAW[label])


def _median(xs: list[float]) -> float | None:
    return float(np.median(xs)) if xs else None


def _score(
    kind: str, codes: list[int], values: list[list[float]], ref_codes: list[int], ref_values
) -> tuple[float, int]:
    codes_a, ref_a = np.array(codes), np.array(ref_codes)
    same = codes_a == ref_a
    err = study.rel_errors(
        np.array(values, dtype=float), np.array(ref_values, dtype=float), same, kind
    )
    return err, int((~same).sum())


def problem_rows(
    kind: str, workload: str, problems: list[dict], geometry: bool = True
) -> Iterator[Row]:
    """Rows for a list of exact problems (the notes', the hard cases); ``geometry``: also
    time sympy.geometry's plane intersection (about 0.5 s a problem), once each."""
    exact = [solve_in_mode(kind, p, "exact") for p in problems]
    ref = [codes_from_solution(s) for s in exact]
    ref_c, ref_v = [c for c, _ in ref], [v for _, v in ref]
    n = len(problems)
    t_exact = [_best(lambda p=p: solve_in_mode(kind, p, "exact"), 2, cold=True) for p in problems]
    yield Row(kind, "exact", workload, _median(t_exact), None, 0.0, 0, n)
    peer = study_kind(kind).geometry
    if peer and geometry:
        yield Row(
            kind,
            "sympy.geometry",
            workload,
            _median([_best(lambda p=p: peer(p), 1, cold=True) for p in problems]),
            None,
            None,
            None,
            n,
        )
    for mode, label in (("adaptive", "adaptive"), ("float", "f64 (solve)")):
        sols = [solve_in_mode(kind, p, mode) for p in problems]
        got = [codes_from_solution(s) for s in sols]
        err, wrong = _score(kind, [c for c, _ in got], [v for _, v in got], ref_c, ref_v)
        times = [_best(lambda p=p, m=mode: solve_in_mode(kind, p, m), cold=True) for p in problems]
        falls = sum(mode_info(s)["fell_back"] for s in sols) if mode == "adaptive" else None
        yield Row(kind, label, workload, _median(times), None, err, wrong, n, falls)
    for label in FLOAT_MODES:
        got = []
        times = []
        for p in problems:
            b = _batch_of(kind, p)
            codes, vals = study._codes(kind, study.float_mode(_RAW[label], b), b)
            got.append((int(codes[0]), list(vals[0])))
            times.append(_best(lambda b=b, m=_RAW[label]: study.float_mode(m, b)))
        codes, ref = _scored(kind, label, [c for c, _ in got], ref_c)
        err, wrong = _score(kind, list(codes), [v for _, v in got], list(ref), ref_v)
        yield Row(kind, label, workload, _median(times), None, err, wrong, n)


def random_rows(
    kind: str,
    problems: int,
    rays: int,
    rng: np.random.Generator,
    tick: Callable[[], None],
    sample: int = 10,
    geometry: bool = True,
    repeats: int = 3,
) -> Iterator[Row]:
    """Rows for the random workload, and rays per second over ``rays`` rays. The engines that
    take milliseconds a problem (exact, sympy.geometry, one-problem adaptive and float) are
    timed on ``sample`` of the problems, sympy.geometry (about 0.5 s each) on a third of them,
    each the best of ``repeats`` runs from cold."""
    batches = study.random_batches(kind, problems, rng)
    ref = [study.exact_reference(b) for b in batches]
    tick()
    ref_c = np.concatenate([c for c, _ in ref])
    ref_v = np.concatenate([v for _, v in ref])
    n = len(ref_c)
    big = study.big_batch(kind, rays, rng)
    sample = [_entities(b, 0) for b in batches[:sample]]
    t_exact = [_best(lambda p=p: solve_in_mode(kind, p, "exact"), 1, cold=True) for p in sample]
    yield Row(kind, "exact", "random", _median(t_exact), None, 0.0, 0, len(sample))
    peer = study_kind(kind).geometry
    if peer and geometry:
        few = sample[: max(1, len(sample) // 3)]
        t_geo = [_best(lambda p=p: peer(p), 1, cold=True) for p in few]
        yield Row(kind, "sympy.geometry", "random", _median(t_geo), None, None, None, len(few))
    tick()
    # adaptive: vectorised floats with bounds; uncertain rays take the exact reference
    codes, vals, falls = [], [], 0
    for b, (rc, rv) in zip(batches, ref, strict=True):
        out, certain = study.adaptive_mode(b)
        c, v = study._codes(kind, out, b)
        c = np.where(certain, c, rc)
        v = np.where(certain[:, None], v, rv)
        falls += int((~certain).sum())
        codes.append(c)
        vals.append(v)
    c, v = np.concatenate(codes), np.concatenate(vals)
    same = c == ref_c
    per = [
        _best(lambda p=p: solve_in_mode(kind, p, "adaptive"), repeats, cold=True) for p in sample
    ]
    rates = study.rays_per_second(
        {
            "adaptive": lambda: study.blocked_adaptive(big),
            **{label: lambda m=_RAW[label]: study.float_mode(m, big) for label in FLOAT_MODES},
            **benchcompiled.paths(kind, big),  # numba's sphere kernel, when installed
        },
        rays,
    )
    yield Row(
        kind,
        "adaptive",
        "random",
        _median(per),
        rates["adaptive"],
        study.rel_errors(v, ref_v, same, kind),
        int((~same).sum()),
        n,
        falls,
    )
    tick()
    per_float = [
        _best(lambda p=p: solve_in_mode(kind, p, "float"), repeats, cold=True) for p in sample
    ]
    for label in FLOAT_MODES:
        codes, vals = [], []
        for b in batches:
            cc, vv = study._codes(kind, study.float_mode(_RAW[label], b), b)
            codes.append(cc)
            vals.append(vv)
        c, v = np.concatenate(codes), np.concatenate(vals)
        c, ref = _scored(kind, label, c, ref_c)
        same = c == ref
        one = _batch_of_first(batches[0])
        t1 = _best(lambda m=_RAW[label], one=one: study.float_mode(m, one), 5)
        yield Row(
            kind,
            label,
            "random",
            t1,
            rates[label],
            study.rel_errors(v, ref_v, same, kind),
            int((~same).sum()),
            n,
        )
        tick()
    yield from benchcompiled.rows(kind, batches, ref_c, ref_v, rates)
    yield Row(kind, "f64 (solve)", "random", _median(per_float), None, None, None, len(sample))
    few = min(10, len(batches[0].O))
    mp_err, mp_wrong = study.mp_errors(kind, batches[0], few)
    mp_times = [
        _best(lambda o=o, d=d: study.mp_solve(kind, o, d, batches[0].obj))
        for o, d in zip(batches[0].O[:few], batches[0].D[:few], strict=True)
    ]
    yield Row(kind, "mpmath 50d", "random", _median(mp_times), None, mp_err, mp_wrong, few)


def _batch_of_first(b: Batch) -> Batch:
    return Batch(b.kind, b.O[:1], b.D[:1], b.obj)
