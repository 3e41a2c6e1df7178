"""Where the light is, said with words between the light and 'in the direction' (the tester's
S3): 'the light source is at infinity in the direction (1, 1, 0)' gives the notes' L (towards the
light), and a source that points, shines or is aimed in a direction sends its light along it."""

import pytest
import sympy as sp

from solver.api import solve_text
from solver.core.vector import Vec3
from solver.parse.question import read_question

MIRROR = "The mirror is the plane y = 0. "
ASK = " Find the reflected direction."
H = sp.sqrt(2) / 2


def reflected(question: str) -> tuple[Vec3, Vec3]:
    reading = read_question(question)
    result = solve_text(reading.kind, **reading.inputs).result
    return reading.values["direction"], result.reflected


@pytest.mark.parametrize(
    "where",
    [
        "The light source is at infinity in the direction (1, 1, 0).",
        "The light source is far away in the direction (1, 1, 0).",
        "The sun is far away in the direction (1, 1, 0).",
        "The sun is very far away in the direction (1, 1, 0).",
        "The lamp lies a long way off in the direction (1, 1, 0).",
        "The light source is in the direction (1, 1, 0).",
        "A distant light source is at infinity along the direction (1, 1, 0).",
    ],
)
def test_where_the_light_is_with_words_between_gives_L(where):
    assert reflected(MIRROR + where + ASK) == (Vec3(-1, -1, 0), Vec3(-H, H, 0))


@pytest.mark.parametrize(
    "travel",
    [
        "The light source is pointing in the direction (1, -1, 0).",
        "The lamp is aimed in the direction (1, -1, 0).",
        "The torch is shining in the direction (1, -1, 0).",
        "The light source is directed in the direction (1, -1, 0).",
        "Light travelling in the direction (1, -1, 0) hits it.",
    ],
)
def test_a_source_that_points_in_a_direction_sends_its_light_along_it(travel):
    assert reflected(MIRROR + travel + ASK) == (Vec3(1, -1, 0), Vec3(H, H, 0))
