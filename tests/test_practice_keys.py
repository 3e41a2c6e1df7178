"""Practice keys say what the ray does: one line per problem, read from the engine's result
(t ≥ 0 or not), in every key format (plain text, Markdown, LaTeX, HTML, JSON)."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from solver.api import solve_text
from solver.cli.app import app
from solver.practice import practice_set
from solver.practice.summary import answer, answer_text
from solver.problems import of
from solver.words import wording

runner = CliRunner()
BOX = "(0, 0, 0) to (2, 2, 2)"
UNIT = "x^2 + y^2 + z^2 = 1"
CYL = "from (0, 0, 0) to (0, 2, 0) radius 1"
TRI = "(0, 0, 0), (1, 0, 0), (0, 1, 0)"

CASES = [
    (
        "plane",
        {"ray": "(1, 0, 0) + t(1, 0, -2)", "plane": "x + 2y - z - 3 = 0"},
        "Answer: the ray hits the plane from behind at (5/3, 0, −4/3), when t = 2/3.",
    ),
    (
        "plane",
        {"ray": "(0, 0, 5) + t(0, 0, -1)", "plane": "z = 3"},
        "Answer: the ray hits the front of the plane at (0, 0, 3), when t = 2.",
    ),
    (
        "plane",
        {"ray": "(0, 0, 5) + t(0, 0, -1)", "plane": "-z = -3"},
        "Answer: the ray hits the plane from behind at (0, 0, 3), when t = 2.",
    ),
    (
        "plane",
        {"ray": "(0, 0, 5) + t(0, 0, 1)", "plane": "z = 3"},
        "Answer: the line meets the plane at (0, 0, 3) when t = −2, behind the ray's start, "
        "so the ray never reaches it.",
    ),
    (
        "plane",
        {"ray": "(0, 0, 3) + t(1, 0, 1)", "plane": "z = 3"},
        "Answer: the ray starts on the plane, at (0, 0, 3) (t = 0).",
    ),
    (
        "plane",
        {"ray": "(0, 0, 0) + t(1, 0, 0)", "plane": "z = 1"},
        "Answer: the ray is parallel to the plane and never meets it.",
    ),
    (
        "plane",
        {"ray": "(0, 0, 1) + t(1, 0, 0)", "plane": "z = 1"},
        "Answer: the ray lies in the plane: every point of it is on the plane.",
    ),
    (
        "box",
        {"ray": "(1, 3, 5) + t(0.5, 1, -1)", "box": "x = 0, x = 5, y = 0, y = 10, z = 0, z = -3"},
        "Answer: the ray enters the box through z = 0 at (7/2, 8, 0) (t = 5) and leaves it "
        "through y = 10 at (9/2, 10, −2) (t = 7).",
    ),
    (
        "box",
        {"ray": "(5, 5, 5) + t(1, 1, 1)", "box": BOX},
        "Answer: the line is inside the box from t = −5 to t = −3, behind the ray's start, so "
        "the ray misses the box.",
    ),
    (
        "box",
        {"ray": "(1, 1, 1) + t(1, 0, 0)", "box": BOX},
        "Answer: the ray starts inside the box and leaves it through x = 2 at (2, 1, 1) (t = 1).",
    ),
    (
        "box",
        {"ray": "(0, 1, 1) + t(1, 0, 0)", "box": BOX},
        "Answer: the ray starts on the surface of the box, at (0, 1, 1) (t = 0), and leaves it "
        "through x = 2 at (2, 1, 1) (t = 2).",
    ),
    (
        "box",
        {"ray": "(2, 1, 1) + t(1, 0, 0)", "box": BOX},
        "Answer: the ray starts on the surface of the box, at (2, 1, 1), and leaves it at once "
        "(t = 0).",
    ),
    (
        "box",
        {"ray": "(3, 3, 3) + t(1, 0, 0)", "box": BOX},
        "Answer: the ray misses the box.",
    ),
    (
        "box",
        {"ray": "(9, 0, 0) + t(-1, 0.5, -0.5)", "box": "x = 0, x = 5, y = 0, y = 4, z = 0, z = -2"},
        "Answer: the ray only touches the box, at (5, 2, −2) (t = 4), where x = 5 and z = −2 meet.",
    ),
    (
        "box",
        {"ray": "(2, 2, 1) + t(1, -1, 0)", "box": BOX},
        "Answer: the ray starts where it touches the box, at (2, 2, 1) (t = 0), where y = 2 and "
        "x = 2 meet.",
    ),
    (
        "box",
        {"ray": "(4, 0, 1) + t(1, -1, 0)", "box": BOX},
        "Answer: the line touches the box at (2, 2, 1) when t = −2, behind the ray's start, so "
        "the ray misses the box.",
    ),
    (
        "sphere",
        {"ray": "(-3, 0, 0) + t(1, 1, 0)", "sphere": "x^2 + y^2 + z^2 = 5"},
        "Answer: the ray meets the sphere first at (−2, 1, 0) (t = 1) and again at (−1, 2, 0) "
        "(t = 2).",
    ),
    (
        "sphere",
        {"ray": "(1, 1, 0) + t(4, 4, 4)", "sphere": UNIT},
        "Answer: the line meets the sphere at t = −1/4 and t = −1/12, both behind the ray's "
        "start, so the ray misses the sphere.",
    ),
    (
        "sphere",
        {"ray": "(0, 0, -3) + t(1, 1, 2)", "sphere": "x^2 + y^2 + z^2 = 16.5"},
        "Answer: the ray starts inside the sphere and meets it only at (5/2, 5/2, 2) (t = 5/2).",
    ),
    (
        "sphere",
        {"ray": "(2, 0, 0) + t(-1, 1, 0)", "sphere": "x^2 + y^2 + z^2 = 4"},
        "Answer: the ray starts on the sphere, at (2, 0, 0), and meets it next at (0, 2, 0) "
        "(t = 2).",
    ),
    (
        "sphere",
        {"ray": "(1, 0, 0) + t(1, 0, 0)", "sphere": UNIT},
        "Answer: the ray starts on the sphere, at (1, 0, 0), and leaves it at once.",
    ),
    (
        "sphere",
        {"ray": "(-2, 1, 0) + t(1, 0, 0)", "sphere": UNIT},
        "Answer: the ray touches the sphere at (0, 1, 0) (t = 2).",
    ),
    (
        "sphere",
        {"ray": "(0, 1, 0) + t(1, 0, 0)", "sphere": UNIT},
        "Answer: the ray starts where it touches the sphere, at (0, 1, 0) (t = 0).",
    ),
    (
        "sphere",
        {"ray": "(2, 1, 0) + t(1, 0, 0)", "sphere": UNIT},
        "Answer: the line touches the sphere at (0, 1, 0) when t = −2, behind the ray's start, "
        "so the ray misses the sphere.",
    ),
    (
        "sphere",
        {"ray": "(2, 2, 0) + t(1, 0, 0)", "sphere": UNIT},
        "Answer: the ray misses the sphere (the line never meets it).",
    ),
    (
        "reflect",
        {"direction": "(1/√6, 1/√6, 2/√6)", "mirror": "y = 4"},
        "Answer: the reflected ray travels along R = (1/√6, −1/√6, 2/√6).",
    ),
    (
        "reflect",
        {"direction": "(1, 0, 0)", "mirror": "z = 0"},
        "Answer: n·L = 0, so the light runs along the mirror and goes on along R = (1, 0, 0).",
    ),
    (
        "reflect-sphere",
        {"ray": "(5, 1, 1) + t(-1, -1, -1)", "sphere": "x^2 + y^2 + z^2 = 16"},
        "Answer: the beam hits the sphere at (4, 0, 0) (t = 1) and is reflected along "
        "R = (1/√3, −1/√3, −1/√3).",
    ),
    (
        "reflect-sphere",
        {"ray": "(-2, 1, 0) + t(1, 0, 0)", "sphere": UNIT},
        "Answer: the beam grazes the sphere at (0, 1, 0) (t = 2), so it goes on along "
        "R = (1, 0, 0).",
    ),
    (
        "reflect-sphere",
        {"ray": "(2, 2, 0) + t(1, 0, 0)", "sphere": UNIT},
        "Answer: the beam never reaches the sphere, so nothing is reflected.",
    ),
    # any other shape's answer, from its crossings (solver/answer_forms.py)
    (
        "cylinder",
        {"ray": "(-5, 1, 0) + t(1, 0, 0)", "cylinder": CYL},
        "Answer: the ray meets the cylinder first at (−1, 1, 0) (t = 4).",
    ),
    (
        "cylinder",
        {"ray": "(-5, 5, 0) + t(1, 0, 0)", "cylinder": CYL},
        "Answer: the ray never meets the cylinder.",
    ),
    (
        "cylinder",
        {"ray": "(5, 1, 0) + t(1, 0, 0)", "cylinder": CYL},
        "Answer: the line meets the cylinder only behind the ray's start, so the ray misses it.",
    ),
    (
        "cylinder",
        {"ray": "(0, 1, 0) + t(1, 0, 0)", "cylinder": CYL},
        "Answer: the ray starts inside the cylinder and leaves it at (1, 1, 0) (t = 1).",
    ),
    (
        "cylinder",
        {"ray": "(-1, 1, 0) + t(1, 0, 0)", "cylinder": CYL},
        "Answer: the ray starts on the cylinder, at (−1, 1, 0), and meets it next at (1, 1, 0) "
        "(t = 2).",
    ),
    (
        "triangle",
        {"ray": "(1/4, 1/4, 0) + t(0, 0, 1)", "triangle": TRI},
        "Answer: the ray starts on the triangle, at (1/4, 1/4, 0), and meets it nowhere else.",
    ),
    (
        "triangle",
        {"ray": "(1/4, 1/4, 5) + t(1, 0, 0)", "triangle": TRI},
        "Answer: the ray never meets the triangle.",
    ),
    (  # a ray lying in a surface: its stretch, from its start
        "triangle",
        {"ray": "(1/4, 1/4, 0) + t(1, 0, 0)", "triangle": TRI},
        "Answer: the ray starts on the triangle, at (1/4, 1/4, 0), and runs along its surface "
        "until it leaves it at (3/4, 1/4, 0) (t = 1/2).",
    ),
    (
        "cylinder",
        {"ray": "(0, 0, 2) + t(0, 1, 0)", "cylinder": "x^2 + z^2 = 4"},
        "Answer: the ray starts on the cylinder, at (0, 0, 2), and runs along its surface for "
        "every t ≥ 0.",
    ),
    (
        "box",
        {"ray": "(1, 0, 0) + t(1, 0, 0)", "box": "(0,0,0) to (2,2,2)"},
        "Answer: the ray starts on the surface of the box and runs along it, leaving it through "
        "x = 2 at (2, 0, 0) (t = 1).",
    ),
    (
        "reflect-triangle",
        {"ray": "(1/4, 1/4, 5) + t(0, 0, -1)", "triangle": TRI},
        "Answer: the beam hits the triangle at (1/4, 1/4, 0) (t = 5) and is reflected along "
        "R = (0, 0, 1).",
    ),
    (
        "reflect-cylinder",
        {"ray": "(-5, 1, 1) + t(1, 0, 0)", "cylinder": CYL},
        "Answer: the beam grazes the cylinder at (0, 1, 1) (t = 5), so it goes on along "
        "R = (1, 0, 0).",
    ),
    (
        "reflect-cylinder",
        {"ray": "(-5, 1, 0) + t(-1, 0, 0)", "cylinder": CYL},
        "Answer: the beam never reaches the cylinder, so nothing is reflected.",
    ),
    (
        "normal",
        {"sphere": "x^2 + y^2 + z^2 = 25", "point": "(0, 3, 4)"},
        "Answer: the outward normal at (0, 3, 4) is n = (0, 3, 4), and the unit normal is "
        "(0, 3/5, 4/5).",
    ),
]


@pytest.mark.parametrize("kind, problem, line", CASES, ids=[c[2][8:40] for c in CASES])
def test_the_one_line_answer_says_what_the_ray_does(kind, problem, line):
    assert answer_text(solve_text(kind, **problem)) == line


def test_every_sentence_of_the_answers_is_used():
    used = {of(kind).answer.sentence(solve_text(kind, **problem))[0] for kind, problem, _ in CASES}
    assert used == set(wording()["practice-answers"])


def test_a_shape_named_in_a_sentence_is_written_in_as_its_noun():
    template, values = answer(solve_text("cylinder", ray="(-5, 1, 0) + t(1, 0, 0)", cylinder=CYL))
    assert template == "Answer: the ray meets the cylinder first at {point} (t = {t})."
    assert set(values) == {"point", "t"}


def test_the_plain_answer_is_ascii():
    solution = solve_text("plane", ray="(1, 0, 0) + t(1, 0, -2)", plane="x + 2y - z - 3 = 0")
    assert answer_text(solution, "ascii") == (
        "Answer: the ray hits the plane from behind at (5/3, 0, -4/3), when t = 2/3."
    )
    grazing = solve_text("reflect", direction="(1, 0, 0)", mirror="z = 0")
    assert answer_text(grazing, "ascii").startswith("Answer: n.L = 0, so the light")


BEHIND = "Answer: the line is inside the box from t = "


def _behind_problem():
    """A hard box problem whose box is behind the ray: its key's status is the ray's, 'miss'."""
    for seed in range(1, 40):
        for ex in practice_set("box", "hard", seed, 6):
            if answer_text(ex.solve()).startswith(BEHIND):
                return seed, ex
    raise AssertionError("no hard box set with the box behind the ray")


@pytest.mark.parametrize("suffix", ["txt", "md", "tex", "html"])
def test_every_key_format_has_the_one_line_answer(tmp_path, suffix):
    seed, ex = _behind_problem()
    key = tmp_path / f"key.{suffix}"
    args = ["practice", "box", "--level", "hard", "--seed", str(seed), "-n", "6"]
    result = runner.invoke(app, [*args, "--answers", str(key), "--no-diagrams"])
    assert result.exit_code == 0, result.output
    text = key.read_text(encoding="utf-8")
    assert text.count("Answer: ") == 6
    # in a document, 't =' and its value are one formula
    said = {
        "md": "$t = ",
        "tex": "$t = ",
        "html": '<math xmlns="http://www.w3.org/1998/Math/MathML"><mi>t</mi><mo>=</mo><m',
    }
    assert BEHIND.replace("t = ", said.get(suffix, "t = ")) in text
    if suffix == "txt":
        assert answer_text(ex.solve()) + "\n\nstatus = miss\n" in text


def test_the_json_set_has_a_summary_per_problem():
    seed, ex = _behind_problem()
    result = runner.invoke(
        app, ["practice", "box", "--level", "hard", "--seed", str(seed), "-n", "6", "--json"]
    )
    assert result.exit_code == 0, result.output
    problems = json.loads(result.output)["problems"]
    assert all(p["summary"].startswith("Answer: ") for p in problems)
    mine = next(p for p in problems if p["id"] == ex.id)
    assert mine["answer"] == {"status": "miss"}  # the ray's status, as its summary says
    assert mine["summary"] == answer_text(ex.solve(), "ascii")
    assert mine["summary"].startswith(BEHIND) and mine["summary"].isascii()
