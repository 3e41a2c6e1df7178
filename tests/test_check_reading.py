# ruff: noqa: E501
"""The answer reader and the working reader read the same text the same way (one front end), and
an answer says what the notes' answer sentences say: faces of a box, reasons before or after the
verdict, ≈, trailing punctuation, separators, 'the origin', asides; messages name what was typed."""

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.check import check_exercise, sentences
from solver.cli.app import app
from solver.core.vector import Vec3
from solver.errors import ParseError
from solver.parse.answer.grammar import parse_answer
from solver.parse.answers import Face
from solver.parse.working import read_line

runner = CliRunner()
R = sp.Rational
P = Vec3(R(5, 3), 0, R(-4, 3))
S6 = Vec3(sp.sqrt(6) / 6, -sp.sqrt(6) / 6, sp.sqrt(6) / 3)

#: the same value, written every way the reader takes, and what it is
VALUES = [
    ("(5/3, 0, -4/3)", P),
    ("(5/3, 0, −4/3)", P),
    (r"$\left(\frac{5}{3}, 0, -\frac{4}{3}\right)$", P),
    (r"\left( \dfrac{5}{3}, 0, \dfrac{-4}{3} \right)", P),
    (r"\begin{pmatrix} 5/3 \\ 0 \\ -4/3 \end{pmatrix}", P),
    ("⟨5/3, 0, -4/3⟩", P),
    ("<5/3, 0, -4/3>", P),
    ("[5/3, 0, -4/3]", P),
    ("5/3 i - 4/3 k", P),
    ("-4/3k + 5/3i", P),
    (r"(1 \cdot 5, 0, -0 \cdot 5)", Vec3(R(3, 2), 0, R(-1, 2))),
    ("(1·5, 0, −0·5)", Vec3(R(3, 2), 0, R(-1, 2))),
    ("(1/√6, −1/√6, 2/√6)", S6),
    (r"\left(\frac{1}{\sqrt{6}}, \frac{-1}{\sqrt{6}}, \frac{2}{\sqrt{6}}\right)", S6),
    ("3i − j + 2k", Vec3(3, -1, 2)),
]


@pytest.mark.parametrize(("text", "value"), VALUES)
def test_the_answer_and_the_working_read_a_value_alike(text, value):
    answer = parse_answer(f"P = {text}")
    assert [p.value for p in answer.pieces if p.kind == "point"] == [value]
    line = read_line(f"P = {text}")
    (chain,) = line.chains
    assert chain.label is not None and chain.label.name == "P"
    assert [line.values(m, {}, {}) for m in chain.members] == [(value,)]


def faces(text):
    return [(p.label, p.value) for p in parse_answer(text).pieces if p.kind == "face"]


def test_faces_named_in_a_box_answer_are_read_with_their_points():
    entry, exit_ = Vec3(R(7, 2), 8, 0), Vec3(R(9, 2), 10, -2)
    assert faces("enters (3.5, 8, 0) on z = 0, leaves (4.5, 10, -2) on y = 10") == [
        ("entry", Face("z", 0, "", entry)),
        ("exit", Face("y", 10, "", exit_)),
    ]
    assert faces(
        "enters (3.5, 8, 0) through the front z-plane, leaves (4.5, 10, -2) on the top y-plane"
    ) == [
        ("entry", Face("z", None, "front", entry)),
        ("exit", Face("y", None, "top", exit_)),
    ]
    notes = (
        r"The ray firsts hits the **front z-plane**,  $z = 0$ , at  $(3 \cdot 5, 8, 0)$ , then it hits"
        r" the **top y-plane**,  $y = 10$ , at  $(4 \cdot 5, 10, -2)$ . The ray hits the **right side"
        r" x-plane** at  $(5, 11, -3)$  outside the box."
    )
    assert [f for _, f in faces(notes)] == [
        Face("z", 0, "front", entry),
        Face("y", 10, "top", exit_),
        Face("x", None, "right side", Vec3(5, 11, -3)),
    ]
    outside = [p for p in parse_answer(notes).pieces if p.label == "outside"]
    assert [p.value for p in outside if p.kind == "point"] == [Vec3(5, 11, -3)]


@pytest.mark.parametrize(
    "text",
    [
        "enters through z=0 at (3.5,8,0) and exits through y=10 at (4.5,10,-2)",
        "enters the z = 0 face at (7/2, 8, 0), leaves through the y = 10 face at (9/2, 10, -2)",
        "enters (3.5, 8, 0) on the z = 0 face, leaves (4.5, 10, -2) on the y = 10 plane",
        "enters (3.5, 8, 0) on z = 0 at t = 5, leaves (4.5, 10, -2) on y = 10 at t = 7",
        "enters on the front z-plane at (3.5, 8, 0), leaves on the top y-plane at (4.5, 10, -2)",
    ],
)
def test_a_face_goes_with_the_point_said_at_it(text):
    """A face followed by 'at (…)' goes with that point, whatever word names it ('through y = 10
    at (4.5, 10, -2)' was paired with the point before it, and marked the wrong face)."""
    entry, exit_ = Vec3(R(7, 2), 8, 0), Vec3(R(9, 2), 10, -2)
    assert [(label, f.axis, f.point) for label, f in faces(text)] == [
        ("entry", "z", entry),
        ("exit", "y", exit_),
    ]
    verdict = check_exercise("box-example-2", text)
    assert (verdict.score, verdict.codes) == (1, [])
    swapped = text.replace("z", "Z").replace("y", "z").replace("Z", "y")
    wrong = check_exercise("box-example-2", swapped)
    assert (wrong.score, wrong.codes) == (R(1, 2), ["wrong-side"])


@pytest.mark.parametrize(
    ("exercise", "answer"),
    [
        ("box-example-2", "enters (3.5, 8, 0) on z = 0, leaves (4.5, 10, -2) on y = 10"),
        ("sphere-exercise-ii", "no intersection."),
        ("sphere-exercise-ii", "The ray does **not** intersect the sphere."),
        ("plane-example", "(5/3, 0, -4/3), n·v > 0 so behind"),
        ("plane-example", "(5/3, 0, -4/3); because n·v = 3 > 0, behind"),
        ("plane-example", "P ≈ (1.667, 0, -1.333), behind"),
        ("plane-example", r"$\left(\frac{5}{3}, 0, -\frac{4}{3}\right)$, from behind!"),
        ("sphere-example", "(-2, 1, 0); (-1, 2, 0)"),
        ("sphere-example", "{(-2, 1, 0), (-1, 2, 0)}"),
        ("sphere-example", "[(-2, 1, 0), (-1, 2, 0)]"),
        ("plane-exercise-2", "the origin, behind"),
        ("plane-example", "t: 2/3, P: (5/3, 0, -4/3), side: behind"),  # a word and a colon
        ("plane-example", "Answer: (5/3, 0, -4/3); side: back"),
        ("sphere-example", "points: (-2, 1, 0), (-1, 2, 0)"),
        ("plane-exercise-2", "the origin (0, 0, 0), behind"),
        ("plane-exercise-2", "(0, 0, 0) (the start of the ray), behind"),
        ("sphere-exercise-iii", "There is just one point of intersection at  $(0, 2, 1)$ ."),
        (
            "sphere-exercise-i",
            r"The ray intersects with the sphere at  $(-0 \cdot 5, -0 \cdot 5, -4)$  and  $(2 \cdot 5, 2 \cdot 5, 2)$ .",
        ),
        (
            "reflect-exercise",
            r"$$\vec{R} = \left( \frac{1}{10}, \frac{-1}{\sqrt{2}}, \frac{7}{10} \right)$$",
        ),
        (
            "reflect-example",
            r"$$\vec{R} = \left( \frac{1}{\sqrt{6}}, \frac{-1}{\sqrt{6}}, \frac{2}{\sqrt{6}} \right)$$",
        ),
        (
            "box-example-2",
            r"The ray firsts hits the **front z-plane**,  $z = 0$ , at  $(3 \cdot 5, 8, 0)$ , then it hits the **top y-plane**,  $y = 10$ , at  $(4 \cdot 5, 10, -2)$ . The ray hits the **right side x-plane** at  $(5, 11, -3)$  outside the box.",
        ),
    ],
)
def test_right_answers_in_the_notes_and_students_words_are_right(exercise, answer):
    result = runner.invoke(app, ["check", exercise, answer, "--plain"])
    assert result.exit_code == 0, result.output
    assert result.output.startswith("Right")


def test_a_reason_before_the_verdict_keeps_the_side():
    answer = parse_answer("(5/3, 0, -4/3), n·v > 0 so behind")
    assert [p.value for p in answer.pieces if p.kind == "word"] == ["behind"]
    assert answer.reasons == ("n·v > 0",)


def test_an_aside_is_kept_as_a_reason():
    answer = parse_answer("(0, 0, 0) (the start of the ray), front")
    assert answer.reasons == ("(the start of the ray)",)
    assert [p.value for p in answer.pieces] == [Vec3(0, 0, 0), "front"]


@pytest.mark.parametrize(
    "text", ["(1, 2, 3) +", "t ≈ 0.67 ±", r"t = \frac{2}{", "no intersection*", "(1, 2, 3)."]
)
def test_a_refusal_names_only_what_was_typed(text):
    try:
        parse_answer(text)
    except ParseError as err:
        quoted = err.message.split("'")[1::2]
        assert all(all(c in text for c in q) for q in quoted), err.message
        assert err.text == text


@pytest.mark.parametrize(
    ("exercise", "text"),
    [
        ("reflect-example", "The reflected ray is in the direction (1/√6, -1/√6, 2/√6)"),
        ("reflect-example", "R points in the direction (1/√6, -1/√6, 2/√6)"),
        ("reflect-exercise", "the reflected ray goes in the direction (1/10, -1/√2, 7/10)"),
        (
            "reflect-sphere-example-1",
            "hits at (4, 0, 0); the reflected ray is in the direction (1/√3, -1/√3, -1/√3)",
        ),
        ("sphere-exercise-i", "the ray starts in the sphere and meets it at (2.5, 2.5, 2)"),
        ("sphere-example", "in at (-2, 1, 0), out at (-1, 2, 0)"),
        ("box-exercise", "goes into the box at (5, 4, 3) and out at (2, 1, 0)"),
    ],
)
def test_in_labels_an_entry_only_when_it_says_one(exercise, text):
    """'in the direction (…)' and 'starts in the sphere and meets it at (…)' name no entry (the
    notes' own 'the reflected ray is in the direction …' scored 0: its R was taken as an entry)."""
    verdict = check_exercise(exercise, text)
    assert (verdict.score, verdict.codes) == (1, [])


@pytest.mark.parametrize(
    ("exercise", "text"),
    [
        ("sphere-exercise-ii", "no real roots"),
        ("sphere-exercise-ii", "the discriminant is negative so no intersection"),
        ("sphere-exercise-ii", "the roots are complex, so it misses"),
        ("sphere-example", "the roots are t = 1 and t = 2"),
        (
            "practice-reflect-notes-s4-1",
            "the reflected ray travels along R = (3/(5√2), −4/(5√2), 1/√2)",
        ),
        (
            "practice-reflect-sphere-notes-s9-2",
            "the beam hits the sphere at (3, 0, 0) (t = 1) and is reflected along R = (2/3, −2/3, −1/3)",
        ),
    ],
)
def test_the_words_of_a_miss_and_of_raysolves_own_key_are_read(exercise, text):
    """A miss said by its roots or its discriminant, and the answer key's own sentences
    ('travels along R = …', 'the beam hits …'), were refused as unknown words."""
    verdict = check_exercise(exercise, text)
    assert (verdict.score, verdict.codes) == (1, [])
    if exercise == "sphere-exercise-ii":
        assert check_exercise("sphere-example", text).score == 0


def test_a_face_named_as_the_plane_it_lies_in():
    """'it hits the plane y = 0 at (1, 0, −1)', the notes' words for a face, was refused ('the
    answer gives y = but not all three coordinates')."""
    text = "hits the plane z = 0 at (3.5, 8, 0), then the plane y = 10 at (4.5, 10, -2)"
    assert [(f.axis, f.at, f.point) for _, f in faces(text)] == [
        ("z", 0, Vec3(R(7, 2), 8, 0)),
        ("y", 10, Vec3(R(9, 2), 10, -2)),
    ]
    assert check_exercise("box-example-2", text).score == 1
    outside = (
        "enters (5,4,3) leaves (2,1,0); it hits the plane y = 0 at (1, 0, -1), outside the box"
    )
    assert check_exercise("box-exercise", outside).score == 1


@pytest.mark.parametrize(
    ("exercise", "text", "t"),
    [
        ("practice-cylinder-notes-s3-1", "(1 - 2√5, -3 - √5, 3 + 2√5)", "3 − √5"),
        ("practice-triangle-notes-s5-1", "(2 - √2, 3 + √2, 2 - √2)", "√2"),
    ],
)
def test_an_exact_point_of_the_ray_is_said_to_be_on_it(exercise, text, t):
    """A point given in surds that is P(t) was 'not on the ray: no t gives P₀ + t·v = …' (its 50
    figures, put through a 28-figure division, missed the line by more than 10⁻³⁰)."""
    said = " ".join(sentences(check_exercise(exercise, text)))
    assert "not on the ray" not in said and f"the ray's point at t = {t}" in said
