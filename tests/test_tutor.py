"""The tutor (solver.tutor, raysolve tutor): each line judged at once, hints walking to the answer,
the next step found in any valid order, and a summary marked as check marks the answer."""

from __future__ import annotations

import pytest
import sympy as sp

from solver import catalogue, problems
from solver.api import Tutor
from solver.check.working import check_exercise_working, working_json
from solver.practice import practice_set
from solver.registry import SHAPES
from solver.tutor import HintCosts, TutorError

IDS = sorted(catalogue.catalogue())


def _type_all(tutor: Tutor) -> list:
    replies = []
    for step in tutor.plan:
        replies.append(tutor.answer(step.text))
        if tutor.done:
            break
    return replies


@pytest.mark.parametrize("exercise_id", IDS)
def test_the_worked_solution_typed_line_by_line_follows_and_gets_full_marks(exercise_id):
    tutor = Tutor(exercise_id)
    replies = _type_all(tutor)
    assert [r.verdict for r in replies] == ["follows"] * len(replies)
    assert tutor.done and replies[-1].done
    summary = tutor.summary()
    assert (summary.follows, summary.lines, summary.slips) == (len(replies), len(replies), ())
    assert summary.score == 1 and summary.full_marks
    assert summary.hints == {"pointing": 0, "teaching": 0, "bottom-out": 0}


@pytest.mark.parametrize("exercise_id", IDS)
def test_only_hints_walk_to_the_answer_by_bottom_out_lines(exercise_id):
    tutor = Tutor(exercise_id)
    shown = []
    for _ in range(3 * len(tutor.plan)):
        shown.append(tutor.hint())
        if tutor.done:
            break
    assert tutor.done
    levels = [h.level for h in shown]
    assert levels[:3] == ["pointing", "teaching", "bottom-out"]
    summary = tutor.summary()
    assert summary.by_hints and summary.lines == 0
    assert summary.given == levels.count("bottom-out") == summary.hints["bottom-out"]
    assert summary.hints["pointing"] == summary.hints["teaching"] == summary.given
    assert [c.verdict for c, given in tutor.working()] == ["follows"] * summary.given
    assert all(given for _, given in tutor.working())
    assert tutor.hint().level == "none"


def test_hint_costs_come_off_the_score():
    costs = HintCosts({"pointing": sp.Rational(1, 100), "bottom-out": sp.Rational(1, 10)})
    tutor = Tutor("plane-example", costs=costs)
    tutor.hint()
    tutor.hint()
    tutor.hint()  # the parametric x = 1 + t, given
    for step in tutor.plan[1:]:
        tutor.answer(step.text)
        if tutor.done:
            break
    summary = tutor.summary()
    assert summary.answer_score == 1
    assert summary.cost == sp.Rational(11, 100)
    assert summary.score == sp.Rational(89, 100)
    assert not summary.full_marks


def test_a_slip_is_marked_at_once_and_what_follows_from_it_is_followed_through():
    tutor = Tutor("plane-example")
    lines = [
        "x = 1 + t, y = 0, z = -2t",
        "(1 + t) + 2(0) - (-2t) - 3 = 0",
        "3t = 3",
        "t = 1",
        "x = 1 + 1 = 2",
        "P = (2, 0, -2)",
        "n·v = 3",
        "so it hits from behind",
    ]
    replies = [tutor.answer(line) for line in lines]
    assert [r.verdict for r in replies] == ["follows"] * 2 + ["wrong"] + ["follows"] * 5
    assert replies[2].why == (
        "3t = 3 does not have the same solutions as line 2 (t = 2/3): it gives t = 1."
    )
    assert replies[4].why.startswith("Follows from your line 4")
    summary = tutor.summary()
    assert summary.slips == (3,) and summary.done
    assert summary.answer == "(2, 0, -2), behind"
    assert summary.score == sp.Rational(1, 2)  # the side right, the point by follow-through not


def test_a_slip_in_a_sphere_coefficient_is_followed_through_to_the_roots():
    tutor = Tutor("sphere-example")
    lines = ["‖v‖² = 2", "P₀·v = -4", "‖P₀‖² = 9", "r² = 5", "2t² - 8t + 4 = 0"]
    verdicts = [tutor.answer(line).verdict for line in lines]
    assert verdicts == ["follows", "wrong", "follows", "follows", "follows"]
    assert tutor.summary().slips == (2,)


def test_another_valid_order_is_never_marked_wrong_and_the_next_step_is_not_pushed_back():
    tutor = Tutor("sphere-example")
    for line in ("P₀·v = -3", "‖P₀‖² = 9", "‖v‖² = 2", "r² = 5"):
        assert tutor.answer(line).verdict == "follows"
    nxt = tutor.plan[tutor.next_step()]
    assert nxt.text == "2t² + 2(−3)t + 9 − 5 = 0"  # on from the coefficients, not back to them
    reached = {tutor.plan[i].text for i in tutor._reached}
    assert {"‖v‖² = 2", "P₀·v = −3", "‖P₀‖² = 9", "r² = 5"} <= reached


def test_the_side_before_the_point_is_followed_and_the_session_waits_for_the_point():
    tutor = Tutor("plane-example")
    for line in ("n·v = (1, 2, -1)·(1, 0, -2) = 3", "so it hits from behind"):
        assert tutor.answer(line).verdict == "follows"
        assert not tutor.done
    assert tutor.plan[tutor.next_step()].key == "plane-parametric"
    for line in ("x = 1 + t, y = 0, z = -2t", "(1 + t) + 2(0) - (-2t) - 3 = 0"):
        assert tutor.answer(line).verdict == "follows"
        assert not tutor.done
    assert tutor.plan[tutor.next_step()].key in ("plane-collect", "plane-t")
    tutor.answer("P = (5/3, 0, -4/3)")  # the point without t: another route
    assert tutor.done and tutor.summary().full_marks


def test_the_verdicts_are_in_the_words_of_check_working_json():
    lines = ["x = 1 + t, y = 0, z = -2t", "3t = 3", "t = 1", "it hits here"]
    tutor = Tutor("plane-example")
    for line in lines:
        tutor.answer(line)
    batch = working_json(check_exercise_working("plane-example", "\n".join(lines)))["lines"]
    events = [e for e in tutor.transcript() if e["event"] == "line"]
    assert [
        {k: e[k] for k in ("line", "text", "verdict", "why", "step", "mistakes")} for e in events
    ] == batch


def _practice_ids() -> list[str]:
    kinds = ("plane", "box", "sphere", "reflect", "reflect-sphere")
    return [practice_set(kind, seed=7, count=1)[0].id for kind in kinds]


@pytest.mark.parametrize("practice_id", _practice_ids())
def test_a_practice_problem_runs_end_to_end(practice_id):
    tutor = Tutor(practice_id)
    replies = _type_all(tutor)
    assert {r.verdict for r in replies} == {"follows"} and tutor.done
    assert tutor.summary().score == 1


def _typed(kind: str) -> dict[str, str]:
    """Inputs for each registered problem kind, from the registry's own examples."""
    p = problems.of(kind)
    if p.family is problems.Family.SHAPE:
        return {"ray": SHAPES[kind].ray, kind: SHAPES[kind].example}
    if p.family is problems.Family.REFLECT_OFF:
        shape = kind.removeprefix("reflect-")
        return {"ray": SHAPES[shape].ray, shape: SHAPES[shape].example}
    if p.family is problems.Family.REFLECT:
        return {"direction": "(1/√6, 1/√6, 2/√6)", "mirror": "y = 4"}
    return {"sphere": "x^2 + y^2 + z^2 = 25", "point": "(0, 3, 4)"}


@pytest.mark.parametrize("kind", sorted(problems.KINDS))
def test_every_registered_kind_runs_a_scripted_session(kind):
    family = problems.of(kind).family
    asked = "reflect" if family in (problems.Family.REFLECT_OFF, problems.Family.REFLECT) else kind
    tutor = Tutor.for_problem(asked, **_typed(kind))
    assert tutor.solution.kind == kind
    first = tutor.hint()
    assert first.level == "pointing" and first.text
    replies = _type_all(tutor)
    assert {r.verdict for r in replies} == {"follows"}
    assert tutor.done and tutor.summary().score == 1


def test_a_kind_the_judge_has_no_facts_for_is_refused_in_one_line(monkeypatch):
    import solver.check.working.api as api

    def no_facts(solution):
        raise KeyError(solution.kind)

    monkeypatch.setattr(api, "graph_of", no_facts)
    with pytest.raises(TutorError) as err:
        Tutor("plane-example")
    assert str(err.value) == (
        "the tutor cannot judge the lines of a plane problem yet: the working checker does not "
        "know this kind"
    )


def test_a_question_as_printed_starts_a_session():
    text = "Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the sphere x² + y² + z² = 5."
    tutor = Tutor.for_question(text)
    assert tutor.question == text
    assert tutor.solution.kind == "sphere"
    assert tutor.answer("(−3 + t)² + t² = 5").verdict == "follows"


def test_the_teaching_hint_uses_the_students_own_values():
    tutor = Tutor("reflect-example")
    tutor.answer("n = (0, 2, 0)")  # a normal, not the unit one
    tutor.answer("L = (-1/√6, -1/√6, -2/√6)")
    assert tutor.hint().level == "pointing"
    teaching = tutor.hint()
    assert (teaching.level, teaching.step) == ("teaching", "reflect-dot")
    assert teaching.text == (
        "n·L = n_x·L_x + n_y·L_y + n_z·L_z with your n = (0, 2, 0) and L = (−1/√6, −1/√6, −2/√6)."
    )


def test_why_explains_the_last_line():
    tutor = Tutor("plane-example")
    assert tutor.why() == "Nothing to explain yet: write a line of working first."
    tutor.answer("3t = 3")
    assert tutor.why() == (
        "Line 1: 3t = 3 is not where the ray meets the plane: that is −2 + 3t = 0."
    )


@pytest.mark.parametrize("exercise_id", IDS)
def test_the_notes_transcribed_working_gets_the_verdicts_of_check_working(exercise_id):
    """Each line of the notes' own working (tests/data/working/), typed one at a time, gets the
    verdict `check --working` gives it in the whole working; where the notes slip, the slip is
    marked at once; a working that does not slip follows line by line to full marks."""
    from pathlib import Path

    text = (Path(__file__).parent / "data" / "working" / f"{exercise_id}.txt").read_text("utf-8")
    whole = check_exercise_working(exercise_id, text).lines
    tutor = Tutor(exercise_id)
    replies = []
    for line in (ln for ln in text.splitlines() if ln.strip()):
        if tutor.done:
            break
        replies.append(tutor.answer(line))
    assert [(r.verdict, r.why) for r in replies] == [
        (c.verdict, c.why()) for c in whole[: len(replies)]
    ]
    slips = [c.line for c in whole if c.verdict == "wrong"]
    if slips:
        assert tutor.summary().slips[0] == slips[0]
    else:
        assert {r.verdict for r in replies} <= {"follows", "note"}
        assert tutor.done and tutor.summary().full_marks


@pytest.mark.parametrize("kind", sorted(problems.KINDS))
def test_every_step_of_every_kinds_working_has_a_pointing_hint(kind):
    """The hints are the solution's own steps' (by the engine's step keys), for every kind,
    whether or not the present checker judges its lines."""
    from solver.api import solve_text
    from solver.tutor.plan import hint_words

    family = problems.of(kind).family
    asked = "reflect" if family in (problems.Family.REFLECT_OFF, problems.Family.REFLECT) else kind
    solution = solve_text(asked, **_typed(kind))
    names = {"P0", "v", "n", "C", "r", "L", "a", "b", "c", "P"}
    for step in solution.derivation:
        if step.lines:
            values = {**dict.fromkeys(names, sp.Integer(1)), **step.values}
            assert hint_words("tutor-pointing", step.key, values, "unicode"), step.key


@pytest.mark.parametrize("kind", sorted(problems.KINDS))
def test_only_hints_walk_every_kind_to_its_answer(kind):
    family = problems.of(kind).family
    asked = "reflect" if family in (problems.Family.REFLECT_OFF, problems.Family.REFLECT) else kind
    tutor = Tutor.for_problem(asked, **_typed(kind))
    for _ in range(3 * len(tutor.plan)):
        tutor.hint()
        if tutor.done:
            break
    summary = tutor.summary()
    assert tutor.done and summary.by_hints and summary.score == 1
    assert summary.hints["bottom-out"] == summary.given > 0
