"""A worked solution after a complete question that the cut did not see — a label without a
colon ('Solution.', 'Soln -', '**Solution**'), or a sentence that states where the ray meets the
plane as a value of t ('the ray … meets the plane z = −4 at t = 2') — is cut and said, never
read silently; 'Give your answer.' and 'Answer the following.' are not labels."""

import pytest

from solver.core.entities import Ray
from solver.core.vector import Vec3
from solver.parse.question import read_question
from solver.render.reading import reading_line

QUESTION = "Where does the ray P = (0, 0, 10) + t(0, 0, −7) meet the plane z = −4?"
SOLUTION = "the ray P = (0, 0, 10) + t(0, 0, −7) meets the plane z = −4 at t = 2."


@pytest.mark.parametrize(
    ("label", "opening"),
    [
        ("", "the ray P = (0, 0,…"),
        ("Solution:", "Solution: the ray P = (0,…"),
        ("Solution.", "Solution. the ray P = (0,…"),
        ("Solution -", "Solution - the ray P =…"),
        ("Solution —", "Solution … the ray P =…"),
        ("Soln:", "Soln: the ray P = (0,…"),
        ("Ans:", "Ans: the ray P = (0,…"),
        ("**Solution**", "Solution the ray P = (0,…"),
        ("Worked solution", "Worked solution the ray P =…"),
        ("Give your answer.", "the ray P = (0, 0,…"),
        ("Answer the following.", "the ray P = (0, 0,…"),
    ],
)
def test_a_solution_after_the_question_is_cut_and_said(label, opening):
    reading = read_question(f"{QUESTION} {label} {SOLUTION}")
    assert reading.key == "plane"
    assert reading.values["ray"] == Ray(Vec3(0, 0, 10), Vec3(0, 0, -7))
    assert reading.inputs["plane"] == "z = -4"
    assert reading.notes[-1] == ("worked", {"working": opening})
    assert reading_line(reading).endswith(
        f" The text from '{opening}' on was taken as a worked solution and not read."
    )


def test_a_result_without_its_ray_is_cut_too():
    reading = read_question(f"{QUESTION} The ray meets the plane z = −4 at t = 2.")
    assert reading.notes == (("worked", {"working": "The ray meets the plane z…"}),)


def test_a_question_that_asks_to_show_the_value_of_t_is_read_whole():
    reading = read_question(
        "Show that the ray P = (0, 0, 10) + t(0, 0, −7) meets the plane z = −4 at t = 2."
    )
    assert reading.values["ray"] == Ray(Vec3(0, 0, 10), Vec3(0, 0, -7))
    assert all(key != "worked" for key, _ in reading.notes)
