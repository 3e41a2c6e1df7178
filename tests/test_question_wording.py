"""Questions worded in other ways than the catalogue's: each is read into the problem and the
inputs a student would type, and solved to the same result as the matching command."""

import pytest

from solver.api import read, solve_text
from solver.parse.question import read_question

R_PLANE = {"ray": "(1, 0, 0) + t(1, 0, -2)", "plane": "x + 2y - z - 3 = 0"}

CASES = [
    # §1.1 a ray and a plane
    (
        "Example A ray Ω is defined by the parametric equations\nx = 1 + t\ny = 0\nz = −2t\n"
        "Note that we can also represent as P⃗ = (1, 0, 0) + t · (1, 0, −2) where t ∈ ℝ.\n"
        "Let the plane Π be x + 2y − z − 3 = 0.",
        "plane",
        R_PLANE,
    ),
    (
        "A ray starts at (1, 0, 0) and travels in the direction (1, 0, -2). Where does it cross "
        "the plane x + 2y - z - 3 = 0?",
        "plane",
        R_PLANE,
    ),
    (
        "Where does the line r = (0, 0, 0) + t(2, 1, 4) meet the plane x + y = 0?",
        "plane",
        {"ray": "(0, 0, 0) + t(2, 1, 4)", "plane": "x + y = 0"},
    ),
    (
        "X = 1 + t, Y = 0, Z = −2t is a ray. Where does it meet the plane X + 2Y − Z − 3 = 0?",
        "plane",
        R_PLANE,
    ),
    (
        "The ray (1, 0, 0) + t(1, 0, −2), t ≥ 0, meets the plane through (0, 0, 1) with normal "
        "(0, 0, 1). Where, and from which side?",
        "plane",
        {"ray": "(1, 0, 0) + t(1, 0, -2)", "plane": "point (0, 0, 1) normal (0, 0, 1)"},
    ),
    (
        "Does the ray (5, 5, 5) + t(1, 3, -2) hit the front of the plane z = 0?",
        "plane",
        {"ray": "(5, 5, 5) + t(1, 3, -2)", "plane": "z = 0"},
    ),
    (
        "The ray P(t) = (1 + t, 0, −2t) and the plane Π: x + 2y − z − 3 = 0. Find the point of "
        "intersection.",
        "plane",
        R_PLANE,
    ),
    (
        "A ray leaves the origin in the direction (1, 1, 1). Where does it hit the plane "
        "x + y + z = 3?",
        "plane",
        {"ray": "(0, 0, 0) + t(1, 1, 1)", "plane": "x + y + z = 3"},
    ),
    (
        "Find where x = 2 + 3t, y = -t and z = 4 meets the plane 2x - z = -2.",
        "plane",
        {"ray": "(2 + 3t, -t, 4)", "plane": "2x - z = -2"},
    ),
    (
        "Where does the ray P = (1, 0, 0) + t(1, 0, −2) (t ≥ 0) meet the plane x + 2y − z − 3 = 0?",
        "plane",
        R_PLANE,
    ),
    (
        "A ray with origin (1, 1, 1) and direction (0, 1, 0) meets the plane y = 5. Where?",
        "plane",
        {"ray": "(1, 1, 1) + t(0, 1, 0)", "plane": "y = 5"},
    ),
    (
        "x = 1 + t; y = 0; z = −2t. Where does this ray meet the plane z = 4?",
        "plane",
        {"ray": "(1, 0, 0) + t(1, 0, -2)", "plane": "z = 4"},
    ),
    (
        "Where does the ray [1, 2, 3] + t[0, 0, 1] meet the plane z = 0?",
        "plane",
        {"ray": "(1, 2, 3) + t(0, 0, 1)", "plane": "z = 0"},
    ),
    # §1.2 a ray and a box
    (
        "To determine if the ray P⃗ = (9, 0, 0) + t · (−1, 0 · 5, −0 · 5) intersects with the box "
        "defined by the planes x = 0 , x = 5 , y = 0 , y = 4 , z = 0 , z = −2 we note that the "
        "direction of the ray v⃗ = (−1, 0 · 5, −0 · 5) is changing in all three directions "
        "starting from the point (9, 0, 0), so it could hit the outside of the box at x = 5 or "
        "y = 4 or z = −2.",
        "box",
        {"ray": "(9, 0, 0) + t(-1, 0.5, -0.5)", "box": "x=0, x=5, y=0, y=4, z=0, z=-2"},
    ),
    (
        "Does the ray P = (8, 7, 6) + t(−1, −1, −1) meet the box x = 0, x = 5, y = 0, y = 10, "
        "z = 0 and z = 3?",
        "box",
        {"ray": "(8, 7, 6) + t(-1, -1, -1)", "box": "x=0, x=5, y=0, y=10, z=0, z=3"},
    ),
    (
        "Where does the ray P = (1, 0, 0) + t(0, 1, 0) enter the box with corners (0, 0, 0) and "
        "(2, 2, 2)?",
        "box",
        {"ray": "(1, 0, 0) + t(0, 1, 0)", "box": "(0, 0, 0) to (2, 2, 2)"},
    ),
    (
        "Does the ray (1, 3, 5) + t(0.5, 1, -1) pass through the box 0 ≤ x ≤ 5, 0 ≤ y ≤ 10, "
        "−3 ≤ z ≤ 0?",
        "box",
        {"ray": "(1, 3, 5) + t(0.5, 1, -1)", "box": "x=0, x=5, y=0, y=10, z=-3, z=0"},
    ),
    (
        "A ray P = (2, 2, 5) + t(0, 0, −1) and the cube from (0, 0, 0) to (4, 4, 4): where does "
        "the ray leave the cube?",
        "box",
        {"ray": "(2, 2, 5) + t(0, 0, -1)", "box": "(0, 0, 0) to (4, 4, 4)"},
    ),
    (
        "Determine if the ray P = (9, 0, 0) + t·(−1, 0·5, −0·5) intersects with the box defined "
        "by the planes z = −2, z = 0, y = 4, y = 0, x = 5, x = 0.",
        "box",
        {"ray": "(9, 0, 0) + t(-1, 0.5, -0.5)", "box": "x=0, x=5, y=0, y=4, z=0, z=-2"},
    ),
    # §1.3 a ray and a sphere
    (
        "To find where the ray P⃗ = (−3, 0, 0) + t · (1, 1, 0) sphere\nx² + y² + z² = 5",
        "sphere",
        {"ray": "(-3, 0, 0) + t(1, 1, 0)", "sphere": "x^2 + y^2 + z^2 = 5"},
    ),
    (
        "A ray starts at (1, 2, 3) and travels in the direction (0, 0, −1). Where does it meet "
        "the sphere of radius 2 centred at (1, 2, 0)?",
        "sphere",
        {"ray": "(1, 2, 3) + t(0, 0, -1)", "sphere": "centre (1, 2, 0) radius 2"},
    ),
    (
        "Does the ray P = (1, 1, 1) + t(1, 0, 0) hit the sphere with centre (4, 1, 1) and "
        "radius 1?",
        "sphere",
        {"ray": "(1, 1, 1) + t(1, 0, 0)", "sphere": "(x - 4)^2 + (y - 1)^2 + (z - 1)^2 = 1"},
    ),
    (
        "A sphere of radius 4 is centred at the origin. Where does the ray P = (5, 0, 0) + "
        "t(−1, 0, 0) meet it?",
        "sphere",
        {"ray": "(5, 0, 0) + t(-1, 0, 0)", "sphere": "x^2 + y^2 + z^2 = 16"},
    ),
    (
        "Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the sphere "
        "(x − 1)² + (y + 2)² + z² = 9.",
        "sphere",
        {"ray": "(-3, 0, 0) + t(1, 1, 0)", "sphere": "(x - 1)^2 + (y + 2)^2 + z^2 = 9"},
    ),
    (
        "Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the sphere "
        "x² + y² + z² − 2x + 4y = 4.",
        "sphere",
        {"ray": "(-3, 0, 0) + t(1, 1, 0)", "sphere": "(x - 1)^2 + (y + 2)^2 + z^2 = 9"},
    ),
    (
        "Find where the ray (0, 0, -3) + t(1, 1, 2) intersects the sphere x^2 + y^2 + z^2 = 16.5",
        "sphere",
        {"ray": "(0, 0, -3) + t(1, 1, 2)", "sphere": "x^2 + y^2 + z^2 = 33/2"},
    ),
    (
        "Where does the beam P = (1, 1, 0) + t.(4, 4, 4) meet the ball x² + y² + z² = 1?",
        "sphere",
        {"ray": "(1, 1, 0) + t(4, 4, 4)", "sphere": "x^2 + y^2 + z^2 = 1"},
    ),
    (
        "Find the points where the line through (0, 0, −3) with direction (1, 1, 2) meets the "
        "sphere x² + y² + z² = 16·5.",
        "sphere",
        {"ray": "(0, 0, -3) + t(1, 1, 2)", "sphere": "x^2 + y^2 + z^2 = 16.5"},
    ),
    (
        "The sphere has centre C = (1, 2, 3) and radius r = 3. The ray P = (1, 2, 10) + "
        "t(0, 0, −1). Find the intersection points.",
        "sphere",
        {"ray": "(1, 2, 10) + t(0, 0, -1)", "sphere": "centre (1, 2, 3) radius 3"},
    ),
    (
        "Does the ray from (0, 0, 0) in direction (1, 1, 1) hit the sphere centred at (5, 5, 5) "
        "of radius 2?",
        "sphere",
        {"ray": "(0, 0, 0) + t(1, 1, 1)", "sphere": "centre (5, 5, 5) radius 2"},
    ),
    (
        "Find where the ray P = (−3, 0, 0) + t(1, 1, 0) meets the sphere centred at (0, 0, 0) "
        "with radius √5.",
        "sphere",
        {"ray": "(-3, 0, 0) + t(1, 1, 0)", "sphere": "x^2 + y^2 + z^2 = 5"},
    ),
    # §1.4 reflection off a mirror plane
    (
        "Example The surface of a mirror is defined by the plane y = 4 and the light is coming "
        "from the direction\nv⃗ = ( 1/√6 , 1/√6 , 2/√6 )\nTo find the direction of the reflected "
        "ray first notice",
        "reflect",
        {"direction": "(1/√6, 1/√6, 2/√6)", "mirror": "y = 4"},
    ),
    (
        "Light travelling along d = (0, 0, −1) strikes the mirror z = 0. Find the reflected "
        "direction.",
        "reflect",
        {"direction": "(0, 0, -1)", "mirror": "z = 0"},
    ),
    (
        "Light travelling in the direction v = (1, −1, 0) hits a mirror with normal "
        "n = (0, 1, 0). Find the direction of the reflected light.",
        "reflect-normal",
        {"direction": "(1, -1, 0)", "normal": "(0, 1, 0)"},
    ),
    (
        "Reflect the direction (1, 1, 1) in the mirror plane x = 0.",
        "reflect",
        {"direction": "(1, 1, 1)", "mirror": "x = 0"},
    ),
    (
        "A ray P = (0, 5, 0) + t(1, −1, 0) hits the mirror y = 0. Find the direction of the "
        "reflected ray.",
        "reflect-ray",
        {"ray": "(0, 5, 0) + t(1, -1, 0)", "mirror": "y = 0"},
    ),
    # §1.4 reflection off a mirror sphere
    (
        "Example A sphere with a reflective surface is defined by the equation\n"
        "x² + y² + z² = 16\nA light source at (5, 1, 1) with a very narrow beam is turned on "
        "and points in the direction v⃗ = (−1, −1, −1). Find where the centre of the beam of "
        "light will hit the sphere and the direction of the reflected light.",
        "reflect-sphere",
        {"ray": "(5, 1, 1) + t(-1, -1, -1)", "sphere": "x^2 + y^2 + z^2 = 16"},
    ),
    (
        "A ray P = (5, 1, 1) + t(−1, −1, −1) bounces off the mirror sphere x² + y² + z² = 16. "
        "Where does it hit, and in which direction does it leave?",
        "reflect-sphere",
        {"ray": "(5, 1, 1) + t(-1, -1, -1)", "sphere": "x^2 + y^2 + z^2 = 16"},
    ),
    (
        "A light source at (2, 10, 15) points in the direction (−1, −3, −2) at the reflective "
        "sphere x² + y² + z² = 57. Find the reflected ray.",
        "reflect-sphere",
        {"ray": "(2, 10, 15) + t(-1, -3, -2)", "sphere": "x^2 + y^2 + z^2 = 57"},
    ),
    # §1.4 the normal to a sphere
    (
        "Example A sphere of radius 5, centred at (0, 0, 0) is defined by x² + y² + z² = 25. "
        "The normal vector to the surface at the point (5, 0, 0) is given as",
        "normal",
        {"sphere": "x^2 + y^2 + z^2 = 25", "point": "(5, 0, 0)"},
    ),
    (
        "What is the unit normal to the sphere x² + y² + z² = 25 at the point (0, 3, 4)?",
        "normal",
        {"sphere": "x^2 + y^2 + z^2 = 25", "point": "(0, 3, 4)"},
    ),
    (
        "Find the normal to the sphere of radius 3 centred at (1, 2, 0) at the point (1, 2, 3).",
        "normal",
        {"sphere": "(x - 1)^2 + (y - 2)^2 + z^2 = 9", "point": "(1, 2, 3)"},
    ),
    (
        "Sphere: x² + y² + z² = 9. Point: (0, 0, 3). Find the normal.",
        "normal",
        {"sphere": "x^2 + y^2 + z^2 = 9", "point": "(0, 0, 3)"},
    ),
    # cylinders and triangles, in words as well as equations
    (
        "Find where the ray P = (-5, 1, 0) + t(1, 0, 0) meets the cylinder from (0, 0, 0) to "
        "(0, 2, 0) with radius 1.",
        "cylinder",
        {"ray": "(-5, 1, 0) + t(1, 0, 0)", "cylinder": "from (0, 0, 0) to (0, 2, 0) radius 1"},
    ),
    (
        "A ray starts at (-5, 1, 0) with direction (1, 0, 0). Where does it meet the cylinder "
        "through (0, 0, 0) with axis (0, 1, 0) and radius 2?",
        "cylinder",
        {"ray": "(-5, 1, 0) + t(1, 0, 0)", "cylinder": "through (0, 0, 0) axis (0, 1, 0) radius 2"},
    ),
    (
        "Does the ray (0, 0, 5) + t(0, 0, -1) hit the cylinder x^2 + y^2 = 1?",
        "cylinder",
        {"ray": "(0, 0, 5) + t(0, 0, -1)", "cylinder": "x^2 + y^2 = 1"},
    ),
    (
        "Find where the ray P = (1/4, 1/4, 5) + t(0, 0, -1) meets the triangle with corners "
        "(0,0,0), (1,0,0), (0,1,0).",
        "triangle",
        {"ray": "(1/4, 1/4, 5) + t(0, 0, -1)", "triangle": "(0, 0, 0), (1, 0, 0), (0, 1, 0)"},
    ),
    (
        "Where does the ray (0, 0, 5) + t(0, 0, -1) meet the triangle with vertices "
        "A = (0, 0, 0), B = (1, 0, 0) and C = (0, 1, 0)?",
        "triangle",
        {"ray": "(0, 0, 5) + t(0, 0, -1)", "triangle": "(0, 0, 0), (1, 0, 0), (0, 1, 0)"},
    ),
]

SOLVER = {"reflect-sphere": "reflect", "reflect-normal": "reflect", "reflect-ray": "reflect"}


@pytest.mark.parametrize(("question", "key", "inputs"), CASES, ids=[c[0][:40] for c in CASES])
def test_each_wording_is_read_as_the_typed_problem(question, key, inputs):
    reading = read_question(question)
    assert reading.key == key
    assert set(reading.inputs) == set(inputs)
    for field, text in inputs.items():
        assert reading.values[field] == read(field, text), field
        assert read(field, reading.inputs[field]) == reading.values[field]  # the text is its value
    kind = SOLVER.get(key, key)
    assert solve_text(kind, **reading.inputs).result == solve_text(kind, **inputs).result


def test_there_are_forty_wordings_of_my_own():
    assert len(CASES) >= 40
