"""The working checker reads the problem from the solution graph: its facts are the graph's
quantities under a working's names (nothing worked out again), a box's face-plane t values come
from the box's own graph hook, and its sentences' words are the answer reader's vocabulary."""

from __future__ import annotations

import pytest
import sympy as sp

from solver import api, catalogue
from solver.check import check_solution
from solver.check.engine import solved
from solver.check.graph import graph_of
from solver.check.working import Session, check_exercise_working, check_working
from solver.check.working.subjects import ROLES
from solver.parse.answer import vocabulary


def _verdicts(check) -> list[str]:
    return [c.verdict for c in check.lines]


@pytest.mark.parametrize("exercise", sorted(catalogue.catalogue()))
def test_the_facts_are_the_graphs_quantities(exercise):
    _, solution = solved(exercise)
    facts = g = graph_of(solution)
    assert Session(solution).state.facts is g  # the working's facts are the graph itself
    for name in ("P0", "v", "L", "R", "C", "r"):
        if name in g:
            assert facts.names[name] == g.get(name)
    assert facts.equation == g.get("equation")
    assert facts.missed == (g.fate() in ("misses", "parallel", "behind"))


def test_a_box_s_face_plane_t_values_come_from_its_graph_hook():
    _, solution = solved("box-example-1")
    ray, box = solution.problem["ray"], solution.problem["box"]
    planes = {
        sp.nsimplify((face - ray.origin[i]) / ray.direction[i])
        for i in range(3)
        if ray.direction[i] != 0
        for face in (box.lo[i], box.hi[i])
    }
    g = graph_of(solution)
    assert set(g.get("t tried")) == planes
    assert list(g.get("t tried")) == sorted(planes)
    assert g.get("points tried") == tuple(ray.at(t) for t in sorted(planes))
    assert set(g.get("t")) < planes  # the crossing is one of the face planes, not all of them
    facts = graph_of(solution)
    assert facts.t_values == tuple(sorted(planes))
    assert facts.points == g.get("points tried")
    assert g.quantities["t tried"].optional  # a step some workings take, never the next hint


def test_both_roots_negative_before_any_t_line_is_about_the_roots_of_their_equation():
    solution = api.solve_text("sphere", ray="(3, 0, 0) + t(1, 0, 0)", sphere="x^2 + y^2 + z^2 = 1")
    text = "t^2 + 6t + 8 = 0\nb^2 - 4ac = 4\nboth roots are {} so it does not meet the sphere\n"
    right = check_working(solution, text.format("negative"))
    assert _verdicts(right) == ["follows"] * 3
    assert right.answer.correct
    wrong = check_working(solution, text.format("positive"))
    assert _verdicts(wrong)[2] == "wrong"
    assert wrong.lines[2].why() == "−4 is negative, not positive."


def test_the_discriminant_is_still_the_subject_of_its_own_sign():
    solution = api.solve_text("sphere", ray="(3, 0, 0) + t(1, 0, 0)", sphere="x^2 + y^2 + z^2 = 1")
    text = "t^2 + 6t + 8 = 0\nb^2 - 4ac = 4\nthe discriminant is negative\n"
    assert check_working(solution, text).lines[2].why() == "4 is positive, not negative."


def test_the_working_s_role_words_are_the_answer_reader_s():
    assert ROLES["first"] == vocabulary.LABEL_WORDS["first"]
    assert ROLES["entry"] <= vocabulary.LABEL_WORDS["entry"]
    assert ROLES["exit"] <= vocabulary.LABEL_WORDS["exit"]
    assert ROLES["touch"] <= vocabulary.MEANINGS["touch"]


@pytest.mark.parametrize("word", sorted(vocabulary.MEANINGS["behind"]))
def test_every_word_the_answer_reader_takes_for_behind_is_a_side_in_a_working(word):
    start = "3t = 2\nt = 2/3\nn·v = 3\n"
    check = check_exercise_working("plane-example", start + f"so the ray hits the {word}\n")
    assert check.lines[3].verdict == "follows"
    assert check.lines[3].findings[0].key == "follows-true"
    front = check_exercise_working("plane-example", start + "so the ray hits the front\n")
    assert front.lines[3].verdict == "wrong"


def test_a_box_working_s_points_are_where_the_line_crosses_each_face_plane():
    _, solution = solved("box-example-1")
    outside = solution.problem["ray"].at(9)  # on the plane x = 0, outside the box
    assert outside in graph_of(solution).points
    assert outside not in graph_of(solution).get("points")  # not where the ray meets the box


def test_a_coordinate_put_in_with_its_sign_wrong_is_found_from_any_shapes_surface_function():
    """The substitution slips are read off the shape's own f(P(t)) = 0, not a plane's table: a
    sphere off the origin gets the plane's sentence for the same slip."""
    solution = api.solve_text(
        "sphere", ray="(-3, 0, 0) + t(1, 1, 0)", sphere="(x - 1)^2 + y^2 + z^2 = 4"
    )
    check = check_working(solution, "(-3 - t - 1)^2 + t^2 + 0^2 = 4\n")
    assert check.lines[0].why() == (
        "With x = −3 + t, the term x² − 2x is t² − 8t + 15, not t² + 8t + 15."
    )
    assert [f.key for f in check.lines[0].findings] == ["substitute-sign"]


def test_a_crossing_behind_the_start_given_as_the_first_hit_is_behind_not_further_along():
    """Whether a crossing is ahead of the start is the crossings' fact, for a line of working as
    for an answer (both: behind-start); it was 'further along' in a working before."""
    solution = api.solve_text("sphere", ray="(0, 0, 0) + t(1, 0, 0)", sphere="x^2 + y^2 + z^2 = 1")
    check = check_working(solution, "t = -1, t = 1\nit meets the sphere first at (-1, 0, 0)\n")
    line = check.lines[1]
    assert line.verdict == "wrong"
    assert line.mistakes == ["behind-start"]
    assert line.why() == (
        "(-1, 0, 0) is at t = −1 < 0, behind the ray's start (0, 0, 0): the ray never reaches "
        "it, so it cannot meet it first."
    )
    answer = check_solution(solution, "first (-1, 0, 0)")
    assert [d.code for d in answer.diagnoses][0] == "behind-start"
