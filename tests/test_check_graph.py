"""The answer checker marks each claim against the solution graph the working checker and the
tutor read: one graph per solution, and every expected value of a verdict is the graph's."""

from __future__ import annotations

import pytest

from solver import catalogue
from solver.check.engine import check_exercise, solved
from solver.check.graph import graph_of
from solver.check.rules import DIGITS
from solver.check.working import Session

#: a verdict's expected part → the graph quantity it is (an index for t and the points)
QUANTITY = {
    "point": ("points", 0),
    "t": ("t", 0),
    "side": ("side", None),
    "entry": ("entry", None),
    "exit": ("exit", None),
    "reflected": ("R", None),
    "hit": ("P", None),
    "normal": ("P − C", None),
    "unit_normal": ("n", None),
}


@pytest.mark.parametrize("eid", sorted(catalogue.catalogue()))
def test_every_expected_value_is_the_graphs(eid: str) -> None:
    _, solution = solved(eid)
    g = graph_of(solution)
    verdict = check_exercise(eid, "no intersection")
    for name, value in verdict.expected:
        if name == "points":
            assert tuple(value) == g.get("points")
        elif name == "status":
            assert g.fate() in ("misses", "parallel", "lies-in", "behind")
        else:
            key, at = QUANTITY[name]
            assert value == (g.get(key) if at is None else g.get(key)[at])


def test_one_graph_per_solution_for_answers_workings_and_the_tutor() -> None:
    _, solution = solved("reflect-sphere-example-2")
    g = graph_of(solution)
    assert graph_of(solution) is g
    assert Session(solution, DIGITS).graph is g


def test_follow_through_is_the_graphs_redo() -> None:
    # the point from the student's own t = 1 on plane-example's ray, as Graph.value works it out
    _, solution = solved("plane-example")
    own = graph_of(solution).value("points", {"t": (1,)})
    verdict = check_exercise(
        "plane-example", f"({own[0][0]}, {own[0][1]}, {own[0][2]}), t = 1, behind"
    )
    assert [(d.code, d.variant) for d in verdict.diagnoses] == [
        ("follow-through", "point-t"),
        ("wrong-value", "t"),
    ]
    assert [(p.name, p.how) for p in verdict.parts] == [
        ("point", "follow-through"),
        ("t", "wrong"),
        ("side", "exact"),
    ]
    assert str(verdict.marks) == "2/3"  # the wrong t, not asked, counts against (scoring rule 3)
