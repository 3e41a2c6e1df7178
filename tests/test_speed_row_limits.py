"""A batch's rows share one CPU timer (:class:`solver.rowlimits.Limits`): its handler put in once
for the batch, each row still limited as ``time_limit`` limited it (its own full budget, the same
error, nested under the command's limit, nothing between the rows)."""

from __future__ import annotations

import signal
import time

import pytest

from solver import limits
from solver.classwork import batch as batch_module
from solver.classwork.batch import run_batch
from solver.limits import TimeLimitError, time_limit
from solver.rowlimits import Limits


def _spin(cpu_seconds: float) -> None:
    end = time.process_time() + cpu_seconds
    while time.process_time() < end:
        pass


def test_each_piece_gets_its_own_full_budget_and_the_same_error():
    with Limits("answer") as each:
        for _ in range(3):  # 3 × 0.15 s: more than one budget, each within its own
            each.start(0.25)
            try:
                _spin(0.15)
            finally:
                each.stop()
        each.start(0.1)
        with pytest.raises(TimeLimitError) as info:
            try:
                _spin(5)
            finally:
                each.stop()
        each.start(0.3)  # the next piece after one that ran over: its full budget again
        try:
            _spin(0.15)
        finally:
            each.stop()
    assert (info.value.seconds, info.value.what) == (0.1, "answer")
    assert str(info.value) == str(TimeLimitError(0.1, "answer"))
    assert limits._active == []
    assert signal.getsignal(signal.SIGPROF) in (signal.SIG_DFL, None)
    assert signal.getitimer(signal.ITIMER_PROF) == (0.0, 0.0)


def test_the_handler_is_put_in_once_for_many_pieces(monkeypatch):
    calls = []
    real = signal.signal
    monkeypatch.setattr(signal, "signal", lambda *a: calls.append(a) or real(*a))
    with Limits("answer") as each:
        for _ in range(50):
            each.start(5)
            each.stop()
    assert len(calls) == 2  # put in, then the one before put back
    assert calls[-1][1] in (signal.SIG_DFL, None) or callable(calls[-1][1])


def test_under_an_outer_limit_a_piece_never_extends_it_and_the_outer_names_itself():
    with (
        pytest.raises(TimeLimitError) as info,
        time_limit(0.2, "command"),
        Limits("answer") as each,
    ):
        each.start(10)
        try:
            _spin(5)
        finally:
            each.stop()
    assert info.value.what == "command"
    assert limits._active == []


def test_no_limit_for_zero_or_none_past_forever():
    with Limits("answer") as each:
        each.start(0)
        assert limits._active == []
        each.stop()
        each.start(2e9)
        assert limits._active == []
        each.stop()


def test_a_batch_row_over_its_budget_is_reported_and_the_next_has_its_own(monkeypatch):
    real = batch_module.check_exercise

    def slow(exercise, answer, tolerance=None, **kw):
        if answer.startswith("slow"):
            _spin(0.6)  # over a 0.3 s row budget: stopped
        elif answer.startswith("busy"):
            _spin(0.2)  # within it: a row after a stopped one has its own full budget
            answer = "(5/3, 0, -4/3), behind"
        return real(exercise, answer, tolerance, **kw)

    monkeypatch.setattr(batch_module, "check_exercise", slow)
    text = "student,exercise,answer\na,plane-example,slow\nb,plane-example,busy\n"
    batch = run_batch(text + "c,plane-example,slow 2\nd,plane-example,busy 2\n", row_seconds=0.3)
    assert [r.status for r in batch.rows] == ["over budget", "right", "over budget", "right"]
    assert batch.rows[0].error == (
        "this answer needed more than 0.3 s of CPU time, so raysolve stopped it; use smaller "
        "numbers or simpler expressions (or raise --row-budget SECONDS)"
    )
    assert limits._active == []
    assert signal.getitimer(signal.ITIMER_PROF) == (0.0, 0.0)
