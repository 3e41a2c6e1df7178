"""The batch's shortcuts of the sixth round give what the long way gives, answer by answer: each
answer of ``bench_check``'s ``distinct_csv``, its ``POOL`` and answers varied from them
(``batch_outputs.varied_csv``: digits bumped, cut, extended, signs flipped, spacing changed) is
marked with the shortcuts and then with each one's long way in its place, under the default
rule and a tolerance, and the two must agree in everything a user sees: the status, the exact
score and its float, the codes, every sentence (unicode and ascii), the expected answer's text,
the verdict's JSON, and a refusal's message.

The shortcuts: ``numbers.agree`` kept by its objects written out (the long way:
``numbers._agree`` itself, every time); a plane's surface test without the second derivatives'
zero terms (``marks._on_plane``; the long way: ``marks._on_quadric`` with a zero Hessian); a
sentence's chunks kept by its values' objects (``feedback.say``; the long way: ``_say``, which
fills the template every time); the best reading found by Python's fractions
(``engine._best``; the long way: sympy's ``max`` and ``==``)."""

from __future__ import annotations

import csv
import io
import json
import random
import sys
from decimal import Decimal
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))

from batch_outputs import varied_csv  # noqa: E402
from bench_check import POOL, distinct_csv  # noqa: E402

from solver.check import engine, feedback, marks  # noqa: E402
from solver.check import numbers as nums  # noqa: E402
from solver.check.engine import check_exercise  # noqa: E402
from solver.check.feedback import expected_text, sentences  # noqa: E402
from solver.check.jsonout import verdict_json  # noqa: E402
from solver.errors import RaysolveError  # noqa: E402


def _answers() -> list[tuple[str, str]]:
    rows = list(csv.reader(io.StringIO(distinct_csv(1350, random.Random(7)))))[1:]
    rows += list(csv.reader(io.StringIO(varied_csv(1200, random.Random(11)))))[1:]
    found = [(ex, a.strip()) for _, ex, a in rows]
    found += [(ex, a) for ex, answers in POOL.items() for a in answers]
    return list(dict.fromkeys(found))


ANSWERS = _answers()


def _seen(exercise: str, answer: str, tolerance: float | None) -> str:
    """Everything a user sees of one answer's check, as one string."""
    try:
        v = check_exercise(exercise, answer, tolerance)
    except RaysolveError as err:
        return json.dumps(["refused", str(err)], ensure_ascii=False)
    out = [v.status, str(v.score), repr(v.share), v.codes, expected_text(v)]
    out += [expected_text(v, "ascii"), sentences(v), sentences(v, "ascii")]
    out.append(verdict_json(v))
    return json.dumps(out, ensure_ascii=False, default=str)


def _slow_say(section, key, values, style="unicode"):
    return feedback._say(section, key, values, style)


def _slow_agree(w, exact, rules=nums.DIGITS):
    return nums._agree(w, exact, rules)


_ZERO_HESS = ((Decimal(0),) * 3,) * 3


def _slow_plane(piece, shape, f0, g0, at, u):
    return marks._on_quadric(piece, shape, (f0, g0, _ZERO_HESS), at, u)


def _slow_best(scores):
    best = max(scores)
    return scores.index(best), len(scores) > 1 and all(s == best for s in scores)


def _long_way(monkeypatch) -> None:
    """Each shortcut's long way in its place, in every module that took it by name."""
    swaps = [(nums.agree, _slow_agree), (feedback.say, _slow_say)]
    for module in [m for name, m in sys.modules.items() if name.startswith("solver.")]:
        for fast, slow in swaps:
            for attr, value in list(vars(module).items()):
                if value is fast:
                    monkeypatch.setattr(module, attr, slow)
    monkeypatch.setattr(marks, "_on_plane", _slow_plane)
    monkeypatch.setattr(engine, "_best", _slow_best)


@pytest.mark.parametrize("tolerance", [None, 0.01])
def test_the_shortcuts_give_what_the_long_way_gives(monkeypatch, tolerance):
    fast = [_seen(ex, a, tolerance) for ex, a in ANSWERS]
    with monkeypatch.context() as m:
        _long_way(m)
        assert feedback.say is _slow_say and marks._on_plane is _slow_plane
        slow = [_seen(ex, a, tolerance) for ex, a in ANSWERS]
    assert len(ANSWERS) == 2077
    differ = [(ANSWERS[i], f, s) for i, (f, s) in enumerate(zip(fast, slow, strict=True)) if f != s]
    assert differ == []
    statuses = {json.loads(s)[0] for s in fast}
    assert statuses == {"right", "partly", "wrong", "refused"}


def test_a_plane_point_near_its_bound_is_judged_alike_both_ways():
    """Points on, just off and far off a plane, to few and many digits: the plane's shortcut
    and the general test agree (the exact test near the bound included)."""
    from solver.parse.answer.grammar import parse_answer

    shape = engine.solved("plane-example")[1].problem["plane"]

    rules = nums.DIGITS
    d = marks._derivatives(shape)
    texts = ["(5/3, 0, -4/3)", "(1.67, 0, -1.33)", "(1.6667, 0, -1.3333)", "(1.7, 0, -1.3)"]
    texts += ["(2, 0, -1)", "(1.66, 0, -1.34)", "(0, 0, 0)", "(100.5, 7, -3.25)", "(1, 0, -2)"]
    for text in texts:
        piece = parse_answer(text).pieces[0]
        at = [nums.value_of(w) for w in piece.comps]
        for tight in (False, True):
            u = [nums.slack(w, rules, tight) for w in piece.comps]
            fast = marks._on_plane(piece, shape, d[0], d[1], at, u)
            assert fast == marks._on_quadric(piece, shape, (d[0], d[1], _ZERO_HESS), at, u)
            assert fast == marks._on_quadric(piece, shape, d, at, u)
