"""A ray given in words beside a plane mirror (the tester's S4): where it starts is part of the
question, so it is read as the ray and the mirror (where it hits, and R), never as the direction
alone with the start dropped."""

import pytest
import sympy as sp

from solver.api import solve_text
from solver.core.vector import Vec3
from solver.parse.question import read_question

READ = (
    "Read as: a ray and a mirror plane: P = (0, 5, 0) + t(1, −1, 0) and the mirror y = 0; asked "
    "where the ray hits the mirror, and the direction of the reflected ray."
)


@pytest.mark.parametrize(
    "question",
    [
        "A ray starts at (0, 5, 0) with direction (1, -1, 0). Where does it hit the mirror y = 0?",
        "A light source at (0, 5, 0) points in the direction v = (1, -1, 0) at the mirror y = 0. "
        "Find where it hits the mirror and the reflected direction.",
        "A ray starts at (0, 5, 0) with direction (1, -1, 0) and is reflected by the mirror y = 0. "
        "Where does it hit and what is the reflected direction?",
        "A ray of light from (0, 5, 0) in the direction (1, -1, 0) hits the mirror y = 0. Find "
        "where it hits and the reflected direction.",
        "Light leaves a lamp at (0, 5, 0) towards the mirror y = 0 in the direction (1, -1, 0). "
        "Where does it hit and in what direction is it reflected?",
        "A laser at (0, 5, 0) is aimed in the direction (1, -1, 0) at the mirror y = 0. Where does "
        "the beam hit the mirror?",
        "A torch at (0, 5, 0) shines in the direction (1, -1, 0) onto the mirror y = 0. Where is "
        "the light reflected, and in which direction?",
        "The ray P = (0, 5, 0) + t(1, -1, 0), with direction v = (1, -1, 0), is reflected by the "
        "mirror y = 0. Where does it hit, and what is R?",
    ],
)
def test_a_worded_ray_and_a_plane_mirror_keep_the_start(question):
    from typer.testing import CliRunner

    from solver.cli.app import app

    result = CliRunner().invoke(app, ["solve", question])
    assert result.exit_code == 0, result.output
    assert result.stdout.splitlines()[0] == READ
    reading = read_question(question)
    solved = solve_text(reading.kind, **reading.inputs).result
    h = sp.sqrt(2) / 2
    assert (solved.hit.t, solved.hit.point, solved.reflected) == (5, Vec3(5, 0, 0), Vec3(h, h, 0))


def test_a_direction_alone_and_a_mirror_still_ask_only_r():
    reading = read_question(
        "Light travelling along (1, -1, 0) hits the mirror y = 0. Find the reflected direction."
    )
    assert (reading.key, reading.inputs["direction"]) == ("reflect", "(1, -1, 0)")


@pytest.mark.parametrize(
    ("question", "vector", "words"),
    [
        (
            "A spot at (0, 5, 0) is aimed in the direction (1,-1,0) at the mirror y = 0. Where "
            "does it hit?",
            "(0, 5, 0)",
            "a spot at … is aimed in the direction … at the …",
        ),
        (
            "Light from (0, 5, 0) travels along (1,-1,0) and meets the mirror y = 0, then from "
            "(1,1,1) again. Find the reflected direction.",
            "(0, 5, 0)",
            "light from … travels along … and meets the mirror …, then …",
        ),
    ],
)
def test_a_start_that_no_ray_can_be_made_with_is_refused_not_dropped(question, vector, words):
    from typer.testing import CliRunner

    from solver.cli.app import app

    result = CliRunner().invoke(app, ["solve", question])
    assert result.exit_code == 2
    assert result.stderr == (
        f"raysolve: error: found the vector {vector} in '{words}' but not what it is for: say it "
        "as the ray's start or direction, or the normal (n = …), or leave it out\n"
    )
