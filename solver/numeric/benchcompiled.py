"""The compiled (numba) rows of ``raysolve bench``: the sphere kernel of :mod:`.compiled`.

The kernel reads the big batch in column-major order and writes into outputs it reuses (both
laid out once, before the timing), as a caller who wants its speed would.

Its paths join the interleaved rays-per-second runs of the other float paths (so their ratios
stay honest under load); its rows say "not installed" and how to install it when numba is
missing. :mod:`.compiled`, and so numba, is imported only when the bench reaches the spheres.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from . import study
from .study import Batch, Row

COMPILED = "f64 numba"
KIND = "sphere"


@dataclass
class CompiledRow(Row):
    """A bench row with a note: why the path did not run (shown in place of its figures)."""

    note: str | None = None


def _parallel_label(threads: int) -> str:
    return f"{COMPILED} ×{threads}"  # the prange loop on ``threads`` threads


def paths(kind: str, big: Batch) -> dict[str, Callable[[], object]]:
    """The compiled paths over the big batch, compiled (or loaded from the cache) beforehand;
    none when ``kind`` has no compiled kernel or numba is missing."""
    if kind != KIND:
        return {}
    from . import compiled

    if not compiled.available():
        return {}
    compiled.warm_up()
    c, r2 = big.obj["centre"], big.obj["r2"]
    # column-major rays (SIMD over rays) and outputs written in place: laid out once, here
    origins, directions = np.asfortranarray(big.O), np.asfortranarray(big.D)
    out = np.empty(len(origins)), np.empty(len(origins))
    return {
        COMPILED: lambda: compiled.sphere_hits(origins, directions, c, r2, out=out),
        _parallel_label(compiled.threads()): lambda: compiled.sphere_hits_parallel(
            origins, directions, c, r2, out=out
        ),
    }


def rows(
    kind: str, batches: list[Batch], ref_c: np.ndarray, ref_v: np.ndarray, rates: dict
) -> Iterator[Row]:
    """The compiled rows of the random workload: rays/s from ``rates``, error and wrong
    decisions against the exact reference over every batch, time for one ray."""
    if kind != KIND:
        return
    from . import compiled

    if not compiled.available():
        yield CompiledRow(
            kind,
            COMPILED,
            "random",
            None,
            None,
            None,
            None,
            0,
            note=f"not installed ({compiled.INSTALL_HINT})",
        )
        return
    for label in (COMPILED, _parallel_label(compiled.threads())):
        hits = compiled.sphere_hits if label == COMPILED else compiled.sphere_hits_parallel
        codes, vals = [], []
        for b in batches:
            cc, vv = study._codes(kind, hits(b.O, b.D, b.obj["centre"], b.obj["r2"]), b)
            codes.append(cc)
            vals.append(vv)
        c, v = np.concatenate(codes), np.concatenate(vals)
        same = c == ref_c
        one = batches[0]
        t1 = study.best_seconds(
            lambda h=hits, b=one: h(b.O[:1], b.D[:1], b.obj["centre"], b.obj["r2"]), 5
        )
        yield CompiledRow(
            kind,
            label,
            "random",
            t1,
            rates[label],
            study.rel_errors(v, ref_v, same, kind),
            int((~same).sum()),
            len(c),
        )
