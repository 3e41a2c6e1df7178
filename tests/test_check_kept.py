"""The marking's work that depends only on the exercise, done once per exercise (issue 24): kept
with the solution graph (``Context.kept``), and the shortcuts that skip exact work giving the
marks the exact work gives."""

from __future__ import annotations

from decimal import Decimal

import pytest
import sympy as sp

from solver.check import marks
from solver.check.diagnose import _surely_not, _wrong_values
from solver.check.engine import check_exercise, solved
from solver.check.graph import graph_of
from solver.check.marks import Context, on_surface, point_how
from solver.check.rules import DIGITS, from_table
from solver.parse.answer.grammar import parse_answer

R = sp.Rational


def point(text: str):
    return next(p for p in parse_answer(text).pieces if p.kind == "point")


def test_kept_works_a_value_out_once_per_solution_graph() -> None:
    _, solution = solved("reflect-example")
    made = []
    ctx = Context(solution, graph=graph_of(solution))
    first = ctx.kept(("test", 1), lambda: made.append(1) or ["kept"])
    again = Context(solution, rules=from_table({"rule": "places"}, "course"), graph=ctx.graph)
    assert again.kept(("test", 1), lambda: made.append(2) or ["other"]) is first
    assert first == ["kept"] and made == [1]


def test_the_catalogue_s_wrong_values_are_kept_after_one_answer() -> None:
    _, solution = solved("reflect-example")
    check_exercise("reflect-example", "(-1/√6, 1/√6, -2/√6)")  # R negated: a named mistake
    kept, decimals = vars(graph_of(solution))["_kept"][("mistakes", "R", True)]
    negated = next(k for k in kept if k[0].code == "reflected-sign" and not k[0].variant)
    assert negated[1] == -graph_of(solution).get("R")
    assert decimals[id(negated[1])] == tuple(marks.approx(c) for c in negated[1])  # by the object
    verdict = check_exercise("reflect-example", "(-0.408, 0.408, -0.816)")
    assert [d.code for d in verdict.diagnoses] == ["reflected-sign"]


def _decimals_near(value: sp.Expr, place: Decimal) -> list[str]:
    centre = marks.approx(value).quantize(place)
    return [str(centre + k * place) for k in range(-12, 13)]


@pytest.mark.parametrize("rules", [DIGITS, from_table({"rule": "places", "at_least": 3}, "c")])
def test_a_decimal_surely_off_is_never_one_that_matches(rules) -> None:
    _, solution = solved("reflect-example")
    found, decimals_of = _wrong_values("R", graph_of(solution), True)
    surely = matched = 0
    for _, wrong, _ in found:
        decimals = decimals_of[id(wrong)]
        for place in (Decimal("0.1"), Decimal("0.01"), Decimal("0.001")):
            for x in _decimals_near(wrong.x, place):
                piece = point(f"({x}, {marks.approx(wrong.y):.4f}, {marks.approx(wrong.z):.4f})")
                off = _surely_not(piece, decimals, rules)
                how = point_how(piece, wrong, rules)
                assert not (off and how is not None), (x, wrong)
                surely += off
                matched += how is not None
    assert surely > 100 and matched > 3  # both happen: the test can fail


@pytest.mark.parametrize(("eid", "near"), [("sphere-example", (-2, 1, 0)), ("plane-example", None)])
def test_a_point_on_the_surface_in_decimals_is_judged_as_exactly(eid, near, monkeypatch) -> None:
    _, solution = solved(eid)
    ctx = Context(solution, graph=graph_of(solution))
    shape = ctx.shape
    base = near if near is not None else (R(5, 3), 0, R(-4, 3))
    texts = []
    for dx in range(-6, 7):
        for place in ("0.1", "0.01", "0.001"):
            step = Decimal(place)
            x = marks.approx(sp.sympify(base[0])).quantize(step) + dx * step / 2
            y = marks.approx(sp.sympify(base[1])).quantize(step)
            z = marks.approx(sp.sympify(base[2])).quantize(step) - dx * step
            texts.append(f"({x}, {y}, {z})")
    fast = [on_surface(point(t), shape, DIGITS, tight) for t in texts for tight in (False, True)]
    monkeypatch.setattr(marks, "_MARGIN", Decimal("1e6"))  # never decided in decimals: exactly
    exact = [on_surface(point(t), shape, DIGITS, tight) for t in texts for tight in (False, True)]
    assert fast == exact
    assert True in exact and False in exact
