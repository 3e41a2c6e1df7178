"""Over many seeds: every practice problem is solvable at its level, and its key is the engine's."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from solver.answers import equal, expected, read
from solver.api import solve_text
from solver.practice import KINDS, LEVELS, lookup, parse_id, problem
from solver.practice import key as keys
from solver.practice.build import accept, solved
from solver.practice.forms import all_fit


@settings(max_examples=200, deadline=None)
@given(
    kind=st.sampled_from(KINDS),
    level=st.sampled_from(LEVELS),
    seed=st.integers(0, 10**9),
    index=st.integers(1, 40),
    student=st.none() | st.sampled_from(["Ada", "Bob Ó Briain", "pupil 7"]),
)
def test_every_problem_is_solvable_at_its_level(kind, level, seed, index, student):
    ex = problem(kind, level, seed, index, student)
    solution = solve_text(kind, **ex.input)  # the typed-in text solves on its own
    assert ex.answer, ex.id
    for name, text in ex.answer.items():
        assert equal(read(name, text), keys.parts(solution)[name]), (ex.id, name, text)
    parts = {name: expected(solution, name) for name in ex.answer if name != "status"}
    assert all_fit(parts, level, True if kind.startswith("reflect") or level != "easy" else None)
    draft, _, key = solved(parse_id(ex.id))
    assert accept(draft, solution, level) == key == ex.answer
    assert lookup(ex.id) == ex
