"""Questions whose maths the reader once cut or split silently (the tester's S1 and S2): a sign
the expression parser reads is part of the equation, a sign no reader reads refuses the question
in one line (exit 2), and a list of equations after 'the planes' is a box or refused, never its
last equation alone."""

import pytest
from typer.testing import CliRunner

from solver.api import solve_text
from solver.cli.app import app
from solver.core.vector import Vec3
from solver.parse.question import QuestionError, read_question

runner = CliRunner()
RAY = "Where does the ray P = (0, 0, 10) + t(0, 0, −1) meet the plane "
WHERE_PLANE = "asked where the ray meets the plane (the working says which side it hits, too)."
WHERE_BOX = "asked whether the ray meets the box, and where it enters and leaves."
SIGNS = "use digits, x, y, z, t, + − × / ^ √ and brackets"


def read_as(question: str) -> str:
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 0, result.output
    return result.stdout.splitlines()[0]


def refusal(question: str) -> str:
    result = runner.invoke(app, ["solve", question])
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1, result.output
    return lines[0].removeprefix("raysolve: error: ")


# S1: a sign the option reader reads is part of the equation, read as the option reader reads it
@pytest.mark.parametrize(
    ("plane", "read"),
    [
        ("x + y ÷ 2 + z = 5", "x + y/2 + z = 5"),
        ("x + y \\div 2 + z = 5", "x + y/2 + z = 5"),
        ("$x + y \\div 2 + z = 5$", "x + y/2 + z = 5"),
        ("x + y ∕ 2 + z = 5", "x + y/2 + z = 5"),
        ("x ˗ z = 2", "x − z = 2"),
        ("x ➖ z = 2", "x − z = 2"),
        ("2 ÷ 4 x + z = 5", "x/2 + z = 5"),
    ],
)
def test_a_sign_the_expression_parser_reads_stays_in_the_equation(plane, read):
    assert read_as(f"{RAY}{plane}?") == (
        f"Read as: a ray and a plane: P = (0, 0, 10) + t(0, 0, −1) and {read}; {WHERE_PLANE}"
    )


def test_the_divided_plane_is_met_where_the_whole_equation_says():
    reading = read_question(f"{RAY}x + y ÷ 2 + z = 5?")
    hit = solve_text(reading.kind, **reading.inputs).result.hit
    assert (hit.t, hit.point) == (5, Vec3(0, 0, 5))


def test_the_modifier_minus_is_a_minus_and_the_plane_is_hit_from_behind():
    reading = read_question(f"{RAY}x ˗ z = 2?")
    result = solve_text(reading.kind, **reading.inputs).result
    assert (result.hit.t, result.hit.point, result.side) == (12, Vec3(0, 0, -2), "behind")


@pytest.mark.parametrize(
    ("question", "message"),
    [
        (
            "Find where the ray P = (0, 0, −3) + t(1, 1, 2) intersects the sphere "
            "x² + y² + z² = 16 • 5",
            f"cannot read 'x² + y² + z² = 16 • 5': unexpected character '•'; {SIGNS}",
        ),
        (
            "Find where the ray P = (0, 0, −3) + t(1, 1, 2) meets the sphere x² + y² + z² = 16 ✕ 5",
            f"cannot read 'x² + y² + z² = 16 ✕ 5': unexpected character '✕'; {SIGNS}",
        ),
        (f"{RAY}x + y ± z = 5?", f"cannot read 'x + y ± z = 5': unexpected character '±'; {SIGNS}"),
        (f"{RAY}x + y ∓ z = 5?", f"cannot read 'x + y ∓ z = 5': unexpected character '∓'; {SIGNS}"),
        (
            f"{RAY}$x + y \\pm z = 5$?",
            f"cannot read 'x + y ± z = 5': unexpected character '±'; {SIGNS}",
        ),
        (
            f"{RAY}x + y : 2 + z = 5?",
            f"cannot read 'x + y : 2 + z = 5': unexpected character ':'; {SIGNS}",
        ),
        (f"{RAY}x + y @ z = 5?", f"cannot read 'x + y @ z = 5': unexpected character '@'; {SIGNS}"),
        (f"{RAY}z = 2 # 5?", f"cannot read 'z = 2 # 5': unexpected character '#'; {SIGNS}"),
        (f"{RAY}z = 2%?", f"cannot read 'z = 2%': unexpected character '%'; {SIGNS}"),
        (
            f"{RAY}z = 2 ' 5?",
            "cannot read 'z = 2 ' 5': unexpected quote '; leave out quotes: type the maths itself",
        ),
        (f"{RAY}#x = 5?", f"cannot read '#x = 5': unexpected character '#'; {SIGNS}"),
        (f"{RAY}x + y & z = 5?", f"cannot read 'x + y & z = 5': unexpected character '&'; {SIGNS}"),
        (
            f"{RAY}x + y ≈ 3?",
            "cannot read 'x + y ≈ 3': '≈' (approximately) cannot stand for '='; "
            "write = and the value, as in t = 0.67; raysolve judges a decimal by its digits",
        ),
        (
            f"{RAY}z = 2½?",
            "found a ray (P = (0, 0, 10) + t(0, 0, -1)) but cannot read the plane 'z = 2½': "
            "'½' is a single fraction character (= 0.5)",
        ),
        (
            "Where does the ray (0,0,10) + t(0,0,-1) ⊕ (1,0,0) meet the plane z = 0?",
            f"cannot read '(0,0,10) + t(0,0,-1) ⊕ (1,0,0)': unexpected character '⊕'; {SIGNS}",
        ),
    ],
)
def test_a_sign_no_reader_reads_beside_the_maths_refuses_the_question(question, message):
    assert refusal(question) == message


@pytest.mark.parametrize(
    "question",
    [
        f"{RAY}z = 2. Where is it met?",
        f"{RAY}'z = 2'?",
        f'{RAY}"z = 2"?',
        f"{RAY}z = 2 (the floor)?",
        f"{RAY}z = 2: where?",
        "Where does the ray (0,0,10)+t(1,1,-1), t ∈ ℝ⁺, meet the plane z = 2?",
    ],
)
def test_prose_punctuation_beside_the_maths_is_still_prose(question):
    assert "and z = 2;" in read_as(question)


def test_the_option_reader_reads_the_same_signs():
    ok = runner.invoke(app, ["plane", "--ray", "(0,0,10)+t(0,0,-1)", "--plane", "x ˗ z = 2"])
    assert ok.exit_code == 0, ok.output
    refused = runner.invoke(app, ["plane", "--ray", "(0,0,10)+t(0,0,-1)", "--plane", "x ± z = 2"])
    assert refused.exit_code == 2


def test_the_stray_sign_is_found_by_the_reader_not_by_the_solver():
    with pytest.raises(QuestionError, match="unexpected character '•'"):
        read_question("Where does the ray (0,0,5)+t(0,0,-1) meet the plane x • y = 1?")


# S2: a list of equations after 'the planes' is one box, or refused; never its last equation
@pytest.mark.parametrize(
    ("question", "box"),
    [
        (
            "Determine if the ray (1, 1, 5) + t(0, 0, -1) hits the box bounded by the planes x = 0 "
            "and x = 2, y = 0 and y = 2, z = 0 and z = 2.",
            "0 ≤ x ≤ 2, 0 ≤ y ≤ 2, 0 ≤ z ≤ 2",
        ),
        (
            "Does the ray (1, 1, 5) + t(0, 0, -1) hit the box bounded by the planes x = 0 and "
            "x = 2, y = 0 and y = 3, and z = 0 and z = 4?",
            "0 ≤ x ≤ 2, 0 ≤ y ≤ 3, 0 ≤ z ≤ 4",
        ),
        (
            "Does the ray (1, 1, 5) + t(0, 0, -1) hit the box x = 0 and x = 5, y = 0 and y = 4, "
            "z = -2 and z = 0?",
            "0 ≤ x ≤ 5, 0 ≤ y ≤ 4, −2 ≤ z ≤ 0",
        ),
        (
            "Does the ray (1, 1, 5) + t(0, 0, -1) hit the cube with faces x = 0 and x = 1, y = 0 "
            "and y = 1, z = 0 and z = 1?",
            "0 ≤ x ≤ 1, 0 ≤ y ≤ 1, 0 ≤ z ≤ 1",
        ),
    ],
)
def test_faces_listed_with_and_are_one_box(question, box):
    assert read_as(question) == (
        f"Read as: a ray and a box: P = (1, 1, 5) + t(0, 0, −1) and {box}; {WHERE_BOX}"
    )


def test_the_listed_box_is_entered_and_left_where_its_six_faces_say():
    question = (
        "Determine if the ray (1, 1, 5) + t(0, 0, -1) hits the box bounded by the planes x = 0 "
        "and x = 2, y = 0 and y = 2, z = 0 and z = 2."
    )
    reading = read_question(question)
    result = solve_text(reading.kind, **reading.inputs).result
    assert (result.entry.t, result.entry.point) == (3, Vec3(1, 1, 2))
    assert (result.exit.t, result.exit.point) == (5, Vec3(1, 1, 0))


@pytest.mark.parametrize(
    ("question", "first", "second"),
    [
        (
            "Where does the ray x = 1 + t, y = 0, z = −2t meet the planes x = 0 and x = 5?",
            "x = 0",
            "x = 5",
        ),
        (
            "Where does the ray (0,0,10)+t(0,0,-1) meet the planes z = 1 and z = 2?",
            "z = 1",
            "z = 2",
        ),
        ("Where does the ray (0,0,10)+t(0,0,-1) meet the planes z = 1 or z = 2?", "z = 1", "z = 2"),
        (
            "Where does the ray (0,0,10)+t(0,0,-1) meet the planes x + y + z = 1 and x - y = 2?",
            "x + y + z = 1",
            "x - y = 2",
        ),
        ("Where does the ray (0,0,10)+t(0,0,-1) meet the faces z = 1 and z = 2?", "z = 1", "z = 2"),
    ],
)
def test_several_planes_are_refused_one_at_a_time(question, first, second):
    assert refusal(question) == (
        f"found more than one plane, a plane ({first}) and a plane ({second}): a question can "
        "have only one"
    )


def test_planes_that_are_not_a_box_are_refused_not_cut_to_the_last():
    question = "Where does the ray (0,0,10)+t(0,0,-1) meet the planes z = 1, z = 2 and z = 3?"
    assert refusal(question) == (
        "cannot read the planes 'z = 1, z = 2' as the faces of a box (the box has no x-faces: it "
        "needs x = a and x = b): ask about one plane at a time"
    )
