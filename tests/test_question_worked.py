"""A question pasted with its worked solution, as the notes print them: the reader finds where
the working starts (the notes' 'Solution:' labels, the sentences that open their working, a
sentence that states a result) and reads the question before it — never silently: the reading
line says which text was taken as a worked solution and not read. Every example and exercise of
the notes pasted with its solution (tests/data/notes/worked.toml, cut from
../shared/notes/ray-tracing-notes.md) is read as the catalogue problem."""

import tomllib
from pathlib import Path

import pytest
import sympy as sp

from solver.api import solve_text
from solver.catalogue import catalogue
from solver.core.vector import Vec3
from solver.parse.question import QuestionError, read_question
from solver.render.reading import reading_line

DATA = Path(__file__).parent / "data/notes"
WORKED = tomllib.loads((DATA / "worked.toml").read_text("utf-8"))
QUESTIONS = tomllib.loads((DATA / "questions.toml").read_text("utf-8"))
CATALOGUE = catalogue()
NOT_READ = " on was taken as a worked solution and not read."


def test_every_notes_question_is_there_with_its_solution_cut_from_the_notes():
    assert set(WORKED) == set(QUESTIONS)
    assert all(WORKED[k].startswith(QUESTIONS[k]) for k in WORKED)
    assert sum(len(WORKED[k]) > len(QUESTIONS[k]) + 20 for k in WORKED) == 14
    here = Path(__file__).resolve()
    for up in here.parents[1:4]:
        notes = up / "shared/notes/ray-tracing-notes.md"
        if notes.exists():
            text = notes.read_text("utf-8")
            for block in WORKED.values():
                assert [part for part in block.split("\n\n") if part not in text] == []


@pytest.mark.parametrize("exercise_id", sorted(WORKED))
def test_the_notes_question_with_its_solution_is_the_catalogue_problem(exercise_id):
    exercise = CATALOGUE[exercise_id]
    reading = read_question(WORKED[exercise_id])
    assert reading.key == exercise.kind
    solution = solve_text(reading.kind, **reading.inputs)
    expected = exercise.solve()
    assert (solution.problem, solution.result) == (expected.problem, expected.result)


@pytest.mark.parametrize(
    ("exercise_id", "working"),
    [
        ("plane-example", "Now to calculate the point of…"),
        ("box-example-1", "To determine if it hits the…"),
        ("box-example-2", "The parametric equations for the ray…"),
        ("box-exercise", "Solution: The ray hits the right…"),
        ("sphere-example", "we determine the value of t…"),
        ("sphere-exercise-i", "Solutions: The ray intersects with the…"),
        ("sphere-exercise-ii", "Solutions: The ray does not intersect…"),
        ("reflect-example", "To find the direction of the…"),
        ("reflect-exercise", "Solution: Recall to write n as…"),
        ("normal-example-2", "n = (0, 3, 4) or…"),
        ("reflect-sphere-example-1", "The equation of the beam of…"),
    ],
)
def test_the_reading_says_where_the_working_was_taken_to_start(exercise_id, working):
    assert reading_line(read_question(WORKED[exercise_id])).endswith(
        f" The text from '{working}'{NOT_READ}"
    )


def test_a_question_without_working_says_nothing_of_it():
    for key in (
        "plane-exercise-1",
        "plane-exercise-2",
        "box-example-2",
        "reflect-sphere-example-2",
    ):
        assert NOT_READ not in reading_line(read_question(QUESTIONS[key]))


RAY = "Where does the ray P = (1, 2, 0) + t(1, 0, -2) meet the plane z = -4?"


@pytest.mark.parametrize(
    ("working", "said"),
    [
        (" The answer should be x = 3.", "The answer should be x =…"),
        (" t = 2, so P(2) = (3, 2, -4).", "t = 2, so P(2) =…"),
        (" Solving -2t = -4 yields t = 2.", "Solving -2t = -4 yields t…"),
        (" It hits the plane at (3, 2, -4) from the front.", "It hits the plane at (3,…"),
        ("\n\nSolution: 0 - 2t = -4, t = 2", "Solution: 0 - 2t = -4,…"),
        (" Answer: (3, 2, -4)", "Answer: (3, 2, -4)"),
    ],
)
def test_a_question_with_a_result_after_it_is_read_without_the_result(working, said):
    reading = read_question(RAY + working)
    assert reading.key == "plane-where"[: len(reading.key)]
    assert reading.values["ray"].origin == Vec3(1, 2, 0)
    assert reading.values["ray"].direction == Vec3(1, 0, -2)
    assert reading.inputs["plane"] == "z = -4"
    assert reading_line(reading, plain=False).endswith(f" The text from '{said}'{NOT_READ}")


def test_the_brief_examples_of_working_are_cut_where_the_working_starts():
    box = (
        "Does the ray (9, 0, 0) + t(−1, 1/2, −1/2) intersect the box x = 0, x = 5, y = 0, y = 4,"
        " z = 0, z = −2? P(1) = (8, 0·5, −0·5) which is outside the box."
    )
    reading = read_question(box)
    assert reading.values["ray"].direction == Vec3(-1, sp.Rational(1, 2), sp.Rational(-1, 2))
    assert reading.notes[-1] == ("worked", {"working": "P(1) = (8, 0·5, -0·5) which…"})
    sphere = (
        "Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the sphere x² + y² + z² = 5."
        " Also ‖v‖² = 2 and ‖P₀‖² = 9. Solving 2t² − 6t + 4 = 0 yields t = 1 and t = 2."
    )
    reading = read_question(sphere)
    assert reading.values["sphere"].r2 == 5
    assert reading.notes == (("worked", {"working": "Also ‖v‖² = 2 and ‖P₀‖²…"}),)


def test_a_decimal_point_of_the_working_alone_is_not_said():
    question = WORKED["sphere-exercise-i"]  # the working prints −0 \cdot 5 and 2 \cdot 5
    notes = read_question(question).notes
    assert notes == (
        ("decimal", {"typed": r"16 \cdot 5", "read": "16.5"}),
        ("worked", {"working": "Solutions: The ray intersects with the…"}),
    )


@pytest.mark.parametrize(
    ("question", "message"),
    [
        (  # a second plane in the question itself: refused, as without the working
            "Where does the ray P = (1, 2, 0) + t(1, 0, -2) meet the plane z = -4 and the plane"
            " x = 3? Solution: t = 2",
            "found more than one plane, a plane (z = -4) and a plane (x = 3): a question can"
            " have only one",
        ),
        (  # t asked for, not a result: refused as before
            "Where is the ray P = (1, 2, 0) + t(1, 0, -2) on the plane z = -4 when t = 3?",
            "cannot read 'when t = 3': raysolve cannot restrict t, and solving without it would"
            " answer another question",
        ),
        (  # not a whole question before the working: refused as without it
            "Where does the ray P = (1, 2, 0) + t(1, 0, -2) meet it? Solution: the answer is"
            " (3, 2, -4).",
            "found a ray (P = (1, 2, 0) + t(1, 0, -2)) but no plane, box or sphere",
        ),
    ],
)
def test_what_the_question_itself_says_is_refused_as_without_the_working(question, message):
    with pytest.raises(QuestionError) as refused:
        read_question(question)
    assert str(refused.value) == message


def test_a_normal_given_as_data_is_read_not_taken_for_working():
    reading = read_question(
        "Where does the ray P = (1, 2, 3) + t(1, 1, 1) meet the plane z = 0? The plane's normal"
        " is given as n = (0, 0, -1)."
    )
    assert reading.values["plane"].normal == Vec3(0, 0, -1)
    assert NOT_READ not in reading_line(reading)
