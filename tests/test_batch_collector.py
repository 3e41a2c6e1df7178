"""The batch loop's collector setting: the young generation raised while the rows are checked
(issue 24), and the thresholds as they were once the rows are done or abandoned."""

from __future__ import annotations

import gc

from solver.classwork.batch import GC_YOUNG, SAMPLE, run_batch, stream_batch


def test_young_threshold_raised_while_rows_are_checked_and_restored_after() -> None:
    before = gc.get_threshold()
    gc.set_threshold(700, *before[1:])
    try:
        _, rows = stream_batch(SAMPLE)
        first = next(rows)
        assert first.student == "ann"
        assert gc.get_threshold() == (GC_YOUNG, *before[1:])
        rest = list(rows)
        assert len(rest) == 8
        assert gc.get_threshold() == (700, *before[1:])
    finally:
        gc.set_threshold(*before)


def test_thresholds_restored_when_the_rows_are_abandoned() -> None:
    before = gc.get_threshold()
    gc.set_threshold(700, 7, 9)
    try:
        _, rows = stream_batch(SAMPLE)
        next(rows)
        assert gc.get_threshold() == (GC_YOUNG, 7, 9)
        rows.close()
        assert gc.get_threshold() == (700, 7, 9)
    finally:
        gc.set_threshold(*before)


def test_a_higher_young_threshold_is_kept_and_the_marks_are_the_same() -> None:
    before = gc.get_threshold()
    gc.set_threshold(700, 10, 10)
    try:
        usual = [(r.status, r.feedback) for r in run_batch(SAMPLE).rows]
        gc.set_threshold(50_000, 10, 10)
        batch = run_batch(SAMPLE)
        assert [(r.status, r.feedback) for r in batch.rows] == usual
        assert [r.status for r in batch.rows][:3] == ["right", "wrong", "partly"]
        assert gc.get_threshold() == (50_000, 10, 10)
    finally:
        gc.set_threshold(*before)


def test_what_was_loaded_is_frozen_while_the_rows_are_checked_and_given_back_after() -> None:
    if gc.get_freeze_count():  # another test froze the heap: start from an unfrozen one
        gc.unfreeze()
    _, rows = stream_batch(SAMPLE)
    next(rows)
    frozen = gc.get_freeze_count()
    assert frozen > 10_000  # sympy's modules and the solved exercise, out of the collector's way
    list(rows)
    assert gc.get_freeze_count() == 0


def test_a_heap_frozen_before_the_batch_stays_frozen() -> None:
    gc.freeze()
    try:
        held = gc.get_freeze_count()
        batch = run_batch(SAMPLE)
        assert [r.status for r in batch.rows][:3] == ["right", "wrong", "partly"]
        assert gc.get_freeze_count() >= held
    finally:
        gc.unfreeze()
