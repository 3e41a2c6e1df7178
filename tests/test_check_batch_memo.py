"""The batch's memo of checks: an answer met again is marked once, whether it repeats soon or
after many new answers, and its row is the same as a fresh check's."""

from __future__ import annotations

import solver.classwork.batch as batch
from solver.classwork.batch import report_csv, run_batch


def _csv(answers: list[str]) -> str:
    rows = [f's{i},plane-example,"{a}"' for i, a in enumerate(answers)]
    return "student,exercise,answer\n" + "\n".join(rows) + "\n"


def _counted(monkeypatch) -> list[str]:
    checked: list[str] = []
    real = batch._check

    def counting(exercise, answer, *args):
        checked.append(answer)
        return real(exercise, answer, *args)

    monkeypatch.setattr(batch, "_check", counting)
    return checked


def test_an_answer_met_again_soon_is_checked_once(monkeypatch) -> None:
    checked = _counted(monkeypatch)
    answers = ["(5/3, 0, -4/3), behind", "(9, 9, 9), back", "(5/3, 0, -4/3), behind"] * 3
    b = run_batch(_csv(answers))
    assert checked == ["(5/3, 0, -4/3), behind", "(9, 9, 9), back"]
    assert [r.status for r in b.rows] == ["right", "partly", "right"] * 3
    assert b.rows[0].verdict is b.rows[2].verdict


def test_an_answer_met_again_after_many_new_ones_is_checked_twice_then_kept(monkeypatch) -> None:
    monkeypatch.setattr(batch, "ONCE_SIZE", 2)
    checked = _counted(monkeypatch)
    new = [f"(1.{i}, 0, -1.3), back" for i in range(1, 5)]  # four new answers in between
    again = "(5/3, 0, -4/3), behind"
    answers = [again, *new, again, *new[:1], *[f"(2.{i}, 0, 0)" for i in range(1, 5)], again]
    b = run_batch(_csv(answers))
    assert checked.count(again) == 2  # let go once, then kept with the answers that repeat
    assert checked.count(new[0]) == 2
    fresh = run_batch(_csv(answers))
    monkeypatch.setattr(batch, "ONCE_SIZE", 256)
    assert report_csv(b) == report_csv(fresh) == report_csv(run_batch(_csv(answers)))
