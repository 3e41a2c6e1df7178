# ruff: noqa: E501
"""Questions worded as textbooks and problem sheets word them — LaTeX, i j k, λ and other
parameter letters, two points, the symmetric form, the notes' L, list bullets, boxes as products,
angle brackets and column vectors — each read and solved as the same problem typed in options."""

import pytest

from solver.api import solve_text
from solver.parse.question import read_question

R1 = "(1, 0, 0) + t(1, 0, -2)"
PLANE = "x + 2y - z - 3 = 0"

#: (the question, the problem's kind, its inputs as typed in options)
CASES = [
    # LaTeX
    (
        r"Find where the ray $\vec{P} = (1, 0, 0) + t\,(1, 0, -2)$ meets the plane $x + 2y - z - 3 = 0$.",
        "plane",
        {"ray": R1, "plane": PLANE},
    ),
    (
        r"Where does $\mathbf{r}(t) = (1, 0, 0) + t \cdot (1, 0, -2)$ hit the plane $x + 2y - z = 3$?",
        "plane",
        {"ray": R1, "plane": "x + 2y - z = 3"},
    ),
    (
        r"$$\vec{P} = \left(1, 0, 0\right) + t\left(1, 0, -2\right)$$ meets the plane $z = -4$. Where?",
        "plane",
        {"ray": R1, "plane": "z = -4"},
    ),
    (
        r"Find where the ray $\vec{P} = (0, 0, 0) + t \cdot \left(\frac{1}{2}, \frac{1}{2}, \frac{1}{\sqrt{2}}\right)$ meets the sphere $x^2 + y^2 + z^2 = 4$.",
        "sphere",
        {"ray": "(0, 0, 0) + t(1/2, 1/2, 1/√2)", "sphere": "x^2 + y^2 + z^2 = 4"},
    ),
    (
        r"Find where the ray $P = (-3, 0, 0) + t(1, 1, 0)$ meets the sphere $x^{2} + y^{2} + z^{2} = 5$.",
        "sphere",
        {"ray": "(-3, 0, 0) + t(1, 1, 0)", "sphere": "x^2 + y^2 + z^2 = 5"},
    ),
    (
        r"Where does the ray $\vec{P}=(2,2,2)+t\cdot(-1,-1,-1)$ meet the sphere $(x-1)^2+y^2+z^2=1$?",
        "sphere",
        {"ray": "(2,2,2)+t(-1,-1,-1)", "sphere": "(x-1)^2+y^2+z^2=1"},
    ),
    (
        r"The ray $\vec{P} = (9, 0, 0) + t \cdot (-1, 0 \cdot 5, -0 \cdot 5)$ and the box $x = 0$, $x = 5$, $y = 0$, $y = 4$, $z = 0$, $z = -2$: does it meet the box?",
        "box",
        {"ray": "(9, 0, 0) + t(-1, 0.5, -0.5)", "box": "x = 0, x = 5, y = 0, y = 4, z = 0, z = -2"},
    ),
    (
        r"A mirror is the plane $y = 4$ and the light is coming from the direction $\vec{v} = \left( \tfrac{1}{\sqrt{6}}, \tfrac{1}{\sqrt{6}}, \tfrac{2}{\sqrt{6}} \right)$. Find the reflected ray.",
        "reflect",
        {"direction": "(1/√6, 1/√6, 2/√6)", "mirror": "y = 4"},
    ),
    (
        r"Light travelling in the direction $\vec{v} = \begin{pmatrix} 1 \\ -1 \\ 0 \end{pmatrix}$ hits the mirror $x = 0$. Find the direction of the reflected ray.",
        "reflect",
        {"direction": "(1, -1, 0)", "mirror": "x = 0"},
    ),
    (
        r"A ray starts at $\begin{pmatrix}0\\0\\0\end{pmatrix}$ in the direction $\begin{pmatrix}1\\2\\2\end{pmatrix}$. Where does it meet the sphere $x^2+y^2+z^2=9$?",
        "sphere",
        {"ray": "(0,0,0) + t(1,2,2)", "sphere": "x^2+y^2+z^2=9"},
    ),
    (
        r"Find the normal to the sphere $x^2 + y^2 + z^2 = 25$ at the point $\left(0, 3, 4\right)$.",
        "normal",
        {"sphere": "x^2 + y^2 + z^2 = 25", "point": "(0, 3, 4)"},
    ),
    (
        r"Where does the ray $\vec{P} = (5, 5, 5) + t \cdot (1, 3, -2)$, $t \in \mathbb{R}$, hit the plane $z = 0$?",
        "plane",
        {"ray": "(5, 5, 5) + t(1, 3, -2)", "plane": "z = 0"},
    ),
    (
        r"Where does the ray $\vec{P} = (5, 5, 5) + t \cdot (1, 3, -2)$, $t \geq 0$, hit the plane $z = 0$?",
        "plane",
        {"ray": "(5, 5, 5) + t(1, 3, -2)", "plane": "z = 0"},
    ),
    (
        r"Find where the ray $\vec P = (0,0,-3) + t\,(1,1,2)$ intersects the sphere $x^2+y^2+z^2 = 16 \cdot 5$.",
        "sphere",
        {"ray": "(0,0,-3)+t(1,1,2)", "sphere": "x^2+y^2+z^2 = 16.5"},
    ),
    (
        r"The plane $\Pi: 2x - z = -2$ is a mirror; light comes in along $\vec{v} = \left(\frac12, \frac{-1}{\sqrt2}, \frac12\right)$. Find the reflected direction.",
        "reflect",
        {"direction": "(1/2, -1/√2, 1/2)", "mirror": "2x - z = -2"},
    ),
    # i j k
    (
        "Find where the ray r = i + 2j + 3k + t(2i − j + k) meets the plane z = 0.",
        "plane",
        {"ray": "(1, 2, 3) + t(2, -1, 1)", "plane": "z = 0"},
    ),
    (
        "Where does the line r = (i + j) + t(2i − k) meet the plane x = 5?",
        "plane",
        {"ray": "(1, 1, 0) + t(2, 0, -1)", "plane": "x = 5"},
    ),
    (
        "A mirror is the plane y = 0. Light travels in the direction 3i - 4j. Find the reflected direction.",
        "reflect",
        {"direction": "(3, -4, 0)", "mirror": "y = 0"},
    ),
    (
        "Find where the ray r = 5k + t(i + j − k) meets the sphere x^2 + y^2 + z^2 = 9.",
        "sphere",
        {"ray": "(0, 0, 5) + t(1, 1, -1)", "sphere": "x^2 + y^2 + z^2 = 9"},
    ),
    (
        "A ray starts at 2i + j and travels in the direction −i + 3k. Where does it meet the plane z = 6?",
        "plane",
        {"ray": "(2, 1, 0) + t(-1, 0, 3)", "plane": "z = 6"},
    ),
    (
        "Find where the ray r = -3i + t(i + j) meets the sphere x^2 + y^2 + z^2 = 5.",
        "sphere",
        {"ray": "(-3, 0, 0) + t(1, 1, 0)", "sphere": "x^2 + y^2 + z^2 = 5"},
    ),
    (
        r"Find where the ray $\vec{r} = \hat{i} + t(\hat{i} - 2\hat{k})$ meets the plane $x + 2y - z - 3 = 0$.",
        "plane",
        {"ray": R1, "plane": PLANE},
    ),
    (
        "Where does the ray r = k + j + i + t(i + j + k) meet the plane x + y + z = 12?",
        "plane",
        {"ray": "(1, 1, 1) + t(1, 1, 1)", "plane": "x + y + z = 12"},
    ),
    (
        "A ray with origin (0, 0, 5) and direction -k hits the sphere x^2 + y^2 + z^2 = 4. Where?",
        "sphere",
        {"ray": "(0, 0, 5) + t(0, 0, -1)", "sphere": "x^2 + y^2 + z^2 = 4"},
    ),
    # other parameter letters
    (
        "Find where the ray r = (1, 0, 0) + λ(1, 0, −2) meets the plane x + 2y − z = 3.",
        "plane",
        {"ray": R1, "plane": "x + 2y - z = 3"},
    ),
    (
        "Find where the line x = 1 + s, y = 0, z = −2s meets the plane x + 2y - z - 3 = 0",
        "plane",
        {"ray": R1, "plane": PLANE},
    ),
    (
        "The ray P = (0, 0, -3) + μ(1, 1, 2) meets the sphere x^2 + y^2 + z^2 = 16·5 where?",
        "sphere",
        {"ray": "(0, 0, -3) + t(1, 1, 2)", "sphere": "x^2 + y^2 + z^2 = 33/2"},
    ),
    (
        "Find where the ray (1, 3, 5) + k(0.5, 1, -1) meets the box x = 0, x = 5, y = 0, y = 10, z = 0, z = -3.",
        "box",
        {"ray": "(1, 3, 5) + t(0.5, 1, -1)", "box": "x = 0, x = 5, y = 0, y = 10, z = 0, z = -3"},
    ),
    (
        r"Where does $\vec{r} = (1, 0, 0) + \lambda (1, 0, -2)$ meet the plane $z = 2$?",
        "plane",
        {"ray": R1, "plane": "z = 2"},
    ),
    (
        r"Find where $\vec{r} = (0, 0, 0) + \mu\,(2, 1, 4)$ meets the plane $x + y = 0$.",
        "plane",
        {"ray": "(0, 0, 0) + t(2, 1, 4)", "plane": "x + y = 0"},
    ),
    (
        "Where does the ray x = 2 - u, y = 10 - 3u, z = 15 - 2u meet the sphere x² + y² + z² = 57?",
        "sphere",
        {"ray": "(2, 10, 15) + t(-1, -3, -2)", "sphere": "x^2 + y^2 + z^2 = 57"},
    ),
    (
        "The line r = (5, 1, 1) + s(−1, −1, −1) and the sphere x^2 + y^2 + z^2 = 16: where do they meet?",
        "sphere",
        {"ray": "(5, 1, 1) + t(-1, -1, -1)", "sphere": "x^2 + y^2 + z^2 = 16"},
    ),
    (
        "Where does r = i + λ(j + k) meet the plane z = 3?",
        "plane",
        {"ray": "(1, 0, 0) + t(0, 1, 1)", "plane": "z = 3"},
    ),
    # two points, from a point towards a point
    (
        "Where does the ray from the origin through (1, 2, 2) meet the sphere x^2 + y^2 + z^2 = 9?",
        "sphere",
        {"ray": "(0, 0, 0) + t(1, 2, 2)", "sphere": "x^2 + y^2 + z^2 = 9"},
    ),
    (
        "A ray passes through A(1, 0, 0) and B(3, 1, 2). Where does it meet the plane z = 4?",
        "plane",
        {"ray": "(1, 0, 0) + t(2, 1, 2)", "plane": "z = 4"},
    ),
    (
        "A ray goes from (1, 0, 0) to (3, 1, 2). Where does it meet the plane z = 4?",
        "plane",
        {"ray": "(1, 0, 0) + t(2, 1, 2)", "plane": "z = 4"},
    ),
    (
        "A ray starts at (1, 0, 0) and travels towards the point (3, 1, 2). Where does it meet the plane z = 4?",
        "plane",
        {"ray": "(1, 0, 0) + t(2, 1, 2)", "plane": "z = 4"},
    ),
    (
        "A ray from P(1, 1, 1) towards Q(2, 3, 4): where does it meet the sphere x^2+y^2+z^2 = 100?",
        "sphere",
        {"ray": "(1, 1, 1) + t(1, 2, 3)", "sphere": "x^2+y^2+z^2 = 100"},
    ),
    (
        "A ray is fired from the origin towards (2, 2, 1). Where does it hit the plane x = 4?",
        "plane",
        {"ray": "(0, 0, 0) + t(2, 2, 1)", "plane": "x = 4"},
    ),
    (
        "A ray leaves (9, 0, 0) and passes through (8, 0.5, -0.5). Does it meet the box x = 0, x = 5, y = 0, y = 4, z = 0, z = -2?",
        "box",
        {"ray": "(9, 0, 0) + t(-1, 0.5, -0.5)", "box": "x = 0, x = 5, y = 0, y = 4, z = 0, z = -2"},
    ),
    (
        r"The ray from $(0, 0, -5)$ through $(0, 0, 0)$ meets the sphere $x^2 + y^2 + z^2 = 1$ where?",
        "sphere",
        {"ray": "(0, 0, -5) + t(0, 0, 5)", "sphere": "x^2 + y^2 + z^2 = 1"},
    ),
    # the symmetric form
    (
        "Where does the line (x − 1)/2 = (y + 1)/3 = z/(−1) meet the plane z = -2?",
        "plane",
        {"ray": "(1, -1, 0) + t(2, 3, -1)", "plane": "z = -2"},
    ),
    (
        "Find where the line x/3 = (2 - y)/4 = (z + 1)/2 meets the plane x + y + z = 10.",
        "plane",
        {"ray": "(0, 2, -1) + t(3, -4, 2)", "plane": "x + y + z = 10"},
    ),
    (
        r"Where does the line $\frac{x-1}{2} = \frac{y+1}{3} = \frac{z}{-1}$ meet the plane $x = 5$?",
        "plane",
        {"ray": "(1, -1, 0) + t(2, 3, -1)", "plane": "x = 5"},
    ),
    (
        "The line (x + 3)/1 = y/1 = z/1 meets the sphere x^2 + y^2 + z^2 = 5 where?",
        "sphere",
        {"ray": "(-3, 0, 0) + t(1, 1, 1)", "sphere": "x^2 + y^2 + z^2 = 5"},
    ),
    (
        "Where does the line (x - 9)/(-2) = y/1 = z/(-1) meet the box x = 0, x = 5, y = 0, y = 4, z = 0, z = -2?",
        "box",
        {"ray": "(9, 0, 0) + t(-2, 1, -1)", "box": "x = 0, x = 5, y = 0, y = 4, z = 0, z = -2"},
    ),
    (
        "A ray lies along (x - 1)/1 = (y - 3)/2 = (z - 5)/(-2). Find where it meets the plane z = 0.",
        "plane",
        {"ray": "(1, 3, 5) + t(1, 2, -2)", "plane": "z = 0"},
    ),
    # the notes' L and the light's own direction
    (
        "A mirror is the plane y = 0. The light source lies in the direction (0, 3/5, 4/5). Find the direction of the reflected light.",
        "reflect",
        {"direction": "(0, -3/5, -4/5)", "mirror": "y = 0"},
    ),
    (
        "A mirror is the plane y = 0. L = (0, 3/5, 4/5). Find the direction of the reflected light.",
        "reflect",
        {"direction": "(0, -3/5, -4/5)", "mirror": "y = 0"},
    ),
    (
        r"The mirror is $z = 1$ and $\vec{L} = \left(\frac{1}{\sqrt{2}}, 0, \frac{1}{\sqrt{2}}\right)$. Find $\vec{R}$, the reflected direction.",
        "reflect",
        {"direction": "(-1/√2, 0, -1/√2)", "mirror": "z = 1"},
    ),
    (
        "The unit vector towards the light is (0, 0, 1) and the mirror is the plane x + y + z = 1. Find the reflected ray.",
        "reflect",
        {"direction": "(0, 0, -1)", "mirror": "x + y + z = 1"},
    ),
    (
        "Light travelling in the direction (0, 3/5, 4/5) hits the mirror y = 0. Find the reflected direction.",
        "reflect",
        {"direction": "(0, 3/5, 4/5)", "mirror": "y = 0"},
    ),
    (
        "A beam moving along (1, -1, 0) strikes the mirror x = 2. Find the direction of the reflected ray.",
        "reflect",
        {"direction": "(1, -1, 0)", "mirror": "x = 2"},
    ),
    # list bullets and item numerals
    (
        "- i Find where the ray P = (0, 0, -3) + t(1, 1, 2) intersects the sphere x^2 + y^2 + z^2 = 16·5",
        "sphere",
        {"ray": "(0, 0, -3) + t(1, 1, 2)", "sphere": "x^2 + y^2 + z^2 = 33/2"},
    ),
    (
        "(ii) Find where the ray P = (1, 1, 0) + t(4, 4, 4) intersects the sphere x^2 + y^2 + z^2 = 1.",
        "sphere",
        {"ray": "(1, 1, 0) + t(4, 4, 4)", "sphere": "x^2 + y^2 + z^2 = 1"},
    ),
    (
        "3. Where does the ray P = (5, 5, 5) + t(1, 3, -2) hit the plane z = 0?",
        "plane",
        {"ray": "(5, 5, 5) + t(1, 3, -2)", "plane": "z = 0"},
    ),
    (
        "b) Where does the ray P = (0, 0, 0) + t(2, 1, 4) hit the plane x + y = 0?",
        "plane",
        {"ray": "(0, 0, 0) + t(2, 1, 4)", "plane": "x + y = 0"},
    ),
    (
        "* Find where the ray P = (-3, 2, 1) + t(1, 0, 0) intersects the sphere x^2 + y^2 + z^2 = 5.",
        "sphere",
        {"ray": "(-3, 2, 1) + t(1, 0, 0)", "sphere": "x^2 + y^2 + z^2 = 5"},
    ),
    (
        "- (iii) Find where the ray P = (-3, 2, 1) + t(1, 0, 0) intersects the sphere x^2 + y^2 + z^2 = 5.",
        "sphere",
        {"ray": "(-3, 2, 1) + t(1, 0, 0)", "sphere": "x^2 + y^2 + z^2 = 5"},
    ),
    (
        "**Exercise 2** Where does the ray P = (5, 5, 5) + t(1, 3, -2) hit the plane z = 0?",
        "plane",
        {"ray": "(5, 5, 5) + t(1, 3, -2)", "plane": "z = 0"},
    ),
    # boxes as products, asides, brackets
    (
        "Does the ray (0, 0, 0) + t(1, 2, 3) meet the box [0, 1] × [0, 1] × [0, 1]?",
        "box",
        {"ray": "(0, 0, 0) + t(1, 2, 3)", "box": "0 <= x <= 1, 0 <= y <= 1, 0 <= z <= 1"},
    ),
    (
        r"Does the ray $(9, 0, 0) + t(-1, 0.5, -0.5)$ meet the box $[0, 5] \times [0, 4] \times [-2, 0]$?",
        "box",
        {"ray": "(9, 0, 0) + t(-1, 0.5, -0.5)", "box": "x = 0, x = 5, y = 0, y = 4, z = 0, z = -2"},
    ),
    (
        "Where does the ray (-1, 0.5, 0.5) + t(1, 0, 0) enter and leave the cube [0, 1]³?",
        "box",
        {"ray": "(-1, 0.5, 0.5) + t(1, 0, 0)", "box": "(0, 0, 0) to (1, 1, 1)"},
    ),
    (
        "Find where the ray (0, 0, -10) + t(0, 0, 1) meets the sphere x^2 + y^2 + z^2 = 25 (radius 5).",
        "sphere",
        {"ray": "(0, 0, -10) + t(0, 0, 1)", "sphere": "x^2 + y^2 + z^2 = 25"},
    ),
    (
        "Find where the ray ⟨1, 0, 0⟩ + t⟨1, 0, −2⟩ meets the plane x + 2y − z − 3 = 0.",
        "plane",
        {"ray": R1, "plane": PLANE},
    ),
    (
        "Find where the ray <1, 0, 0> + t<1, 0, -2> meets the plane x + 2y - z - 3 = 0.",
        "plane",
        {"ray": R1, "plane": PLANE},
    ),
    (
        "Find where the ray [1, 0, 0] + t[1, 0, -2] meets the plane x + 2y - z - 3 = 0.",
        "plane",
        {"ray": R1, "plane": PLANE},
    ),
]


@pytest.mark.parametrize(
    ("question", "kind", "inputs"), CASES, ids=[str(k) for k in range(len(CASES))]
)
def test_a_wording_is_read_as_the_problem_typed_in_options(question, kind, inputs):
    reading = read_question(question)
    assert reading.key == kind
    got = solve_text(reading.kind, **reading.inputs)
    want = solve_text(reading.kind, **inputs)
    assert (got.problem, got.result) == (want.problem, want.result)


def test_there_are_at_least_sixty_wordings():
    assert len(CASES) >= 60
