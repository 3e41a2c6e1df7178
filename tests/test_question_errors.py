"""A question raysolve cannot read: one line naming what it found and what is missing, exit 2;
and every option of the matching command works on a pasted question."""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from solver.cli.app import app
from solver.parse.question import MAX_LENGTH

runner = CliRunner()
SPHERE_Q = "Find where the ray P = (−3, 0, 0) + t·(1, 1, 0) meets the sphere x² + y² + z² = 5."
SPHERE_ARGS = ["sphere", "--ray", "(-3, 0, 0) + t(1, 1, 0)", "--sphere", "x^2 + y^2 + z^2 = 5"]
READ_AS = (
    "Read as: a ray and a sphere: P = (−3, 0, 0) + t(1, 1, 0) and x² + y² + z² = 5; asked where "
    "the ray meets the sphere (the working says which point it meets first, too)."
)
NOTHING = (
    "found no ray, plane, box or sphere in the question: write the ray as "
    "P = (1, 0, 0) + t(1, 0, −2) and each object after its name, as in 'the plane x + 2y − z = 3'"
)

UNREADABLE = [
    (
        "",
        "the question is empty: paste its text in quotes, or give - to read it from standard input",
    ),
    (
        " \n\u200b ",
        "the question is empty: paste its text in quotes, or give - to read it from standard input",
    ),
    ("What is the meaning of life?", NOTHING),
    ("Exercise 1.3 (ii)", NOTHING),
    (
        "Find where the ray P = (1, 2, 3) + t(1, 0, 0) meets",
        "found a ray (P = (1, 2, 3) + t(1, 0, 0)) but no plane, box or sphere",
    ),
    (
        "Find where the ray (1, 2, 3) + t(1, 0, 0) meets the wall.",
        "found a ray ((1, 2, 3) + t(1, 0, 0)) but no plane, box or sphere",
    ),
    ("Find the plane x + y = 3.", "found a plane (x + y = 3) but no ray"),
    (
        "Find where the ray P = (1, 2, 3) + t(1, 0, 0) meets the sphere x² + y² = 5.",
        "found a ray (P = (1, 2, 3) + t(1, 0, 0)) but cannot read the sphere 'x² + y² = 5': "
        "z² is missing: a sphere has x², y² and z², all with the same coefficient",
    ),
    (
        "Find where the ray P = (1, 2, 3) + t(1, 0, 0) meets the plane x + 2y.",
        "found a ray (P = (1, 2, 3) + t(1, 0, 0)) but cannot read the plane 'x + 2y': "
        "'x + 2y' has no '=' sign, so it is not an equation",
    ),
    (
        "Does the ray P = (1, 1, 1) + t(1, 0, 0) meet the box x = 0, x = 5, y = 0, y = 4, z = 0?",
        "found a ray (P = (1, 1, 1) + t(1, 0, 0)) but cannot read the box "
        "'x = 0, x = 5, y = 0, y = 4, z = 0': the box has only one z-face (z = 0): it needs two",
    ),
    (
        "Find where the ray P = (1, 2, 3) + t(0, 0, 0) meets the plane z = 0",
        "found a plane (z = 0) but cannot read the ray '(1, 2, 3) + t(0, 0, 0)': the ray's "
        "direction is the zero vector (0, 0, 0): it goes nowhere",
    ),
    (
        "Find where the ray P = (1, 2, 3) + t(1, 0, 0) meets the plane z = 0 and the sphere "
        "x² + y² + z² = 4.",
        "found a ray and more than one object for it, a sphere (x² + y² + z² = 4) and a plane "
        "(z = 0): ask about one at a time",
    ),
    (
        "Where do the ray P = (1, 2, 3) + t(1, 0, 0) and the ray Q = (0, 0, 0) + t(0, 0, 1) meet "
        "the plane z = 0?",
        "found more than one ray, a ray (P = (1, 2, 3) + t(1, 0, 0)) and a ray "
        "(Q = (0, 0, 0) + t(0, 0, 1)): a question can have only one",
    ),
    (
        "A sphere of radius 5, centred at (0, 0, 0), is x² + y² + z² = 36. Find the normal "
        "vector to the surface at (6, 0, 0).",
        "the sphere is given twice and the two disagree: x² + y² + z² = 36 is not the sphere of "
        "radius 5 centred at (0, 0, 0)",
    ),
    (
        "A sphere x² + y² + z² = 25. Find the normal.",
        "found a sphere (x² + y² + z² = 25) but no point",
    ),
    (
        "A light source at (5, 1, 1) shines on the mirror sphere x² + y² + z² = 16. Find the "
        "reflected direction.",
        "found a starting point (5, 1, 1) and a sphere (x² + y² + z² = 16) but no direction for "
        "the ray",
    ),
    (
        "Light travels in the direction (1, 1, 0). Where does it hit the plane x = 4?",
        "found a direction (1, 1, 0) and a plane (x = 4) but no starting point for the ray",
    ),
    (
        "The mirror y = 4. Find the reflected ray.",
        "found a plane (y = 4) but no ray or direction for the light",
    ),
    (
        "Find where the ray P = (1, 2, 3) + t(1, 0, 0) meets the cone x² + y² = z².",
        "found a cone (x² + y² = z²), but raysolve solves a ray against a plane, a box, a "
        "sphere, a cylinder or a triangle only",
    ),
    (
        "Find the normal to the sphere x² + y² + z² = 25 at (1, 1, 1).",
        "the point (1, 1, 1) is not on the sphere: |P − C|² − r² = −22, so it lies inside it",
    ),
]


def one_line_error(result, message: str) -> None:
    assert result.exit_code == 2
    assert result.stderr == f"raysolve: error: {message}\n"
    assert "Traceback" not in result.output


@pytest.mark.parametrize(("question", "message"), UNREADABLE, ids=[q[:40] for q, _ in UNREADABLE])
def test_an_unreadable_question_gets_one_line_and_exit_code_2(question, message):
    one_line_error(runner.invoke(app, ["solve", question]), message)


def test_an_unreadable_question_from_standard_input():
    result = runner.invoke(app, ["solve", "-"], input="Find the plane x + y = 3.\n")
    one_line_error(result, "found a plane (x + y = 3) but no ray")


def test_a_question_too_long_is_refused():
    result = runner.invoke(app, ["solve", "-"], input="x" * (MAX_LENGTH + 500))
    one_line_error(
        result,
        f"the question is {MAX_LENGTH + 1} characters long; raysolve reads at most {MAX_LENGTH}",
    )


def test_the_normal_question_takes_no_mode():
    q = "What is the unit normal to the sphere x² + y² + z² = 25 at the point (0, 3, 4)?"
    result = runner.invoke(app, ["solve", q, "--mode", "float"])
    one_line_error(
        result, "--mode: the normal to a sphere is always exact, so this question takes no --mode"
    )
    assert runner.invoke(app, ["solve", q, "--mode", "exact"]).exit_code == 0


# ----- every option of the matching command ------------------------------------------------


def test_standard_input_is_read_as_the_question():
    piped = runner.invoke(app, ["solve", "-"], input=SPHERE_Q + "\n")
    given = runner.invoke(app, ["solve", SPHERE_Q])
    assert piped.exit_code == 0
    assert piped.stdout == given.stdout
    assert piped.stdout.startswith(READ_AS + "\n\n")


@pytest.mark.parametrize("mode", ["float", "adaptive"])
def test_mode_solves_as_the_command_does(mode):
    pasted = runner.invoke(app, ["solve", SPHERE_Q, "--mode", mode, "--plain"])
    typed = runner.invoke(app, [*SPHERE_ARGS, "--mode", mode, "--plain"])
    assert pasted.exit_code == typed.exit_code == 0
    assert pasted.stdout.split("\n", 2)[2] == typed.stdout
    got = json.loads(runner.invoke(app, ["solve", SPHERE_Q, "--mode", mode, "--json"]).stdout)
    want = json.loads(runner.invoke(app, [*SPHERE_ARGS, "--mode", mode, "--json"]).stdout)
    assert got.pop("question")["read_as"] == READ_AS
    assert got == want


@pytest.mark.parametrize(
    ("answer", "code"), [("(-2, 1, 0), (-1, 2, 0)", 0), ("(-2, 1, 0), (1, 2, 0)", 1)]
)
def test_check_marks_an_answer_as_the_command_does(answer, code):
    pasted = runner.invoke(app, ["solve", SPHERE_Q, "--check", answer])
    typed = runner.invoke(app, [*SPHERE_ARGS, "--check", answer])
    assert pasted.exit_code == typed.exit_code == code
    assert pasted.stdout == f"{READ_AS}\n\n{typed.stdout}"
    got = json.loads(runner.invoke(app, ["solve", SPHERE_Q, "--check", answer, "--json"]).stdout)
    want = json.loads(runner.invoke(app, [*SPHERE_ARGS, "--check", answer, "--json"]).stdout)
    assert got.pop("question") == {
        "text": SPHERE_Q.replace("−", "-"),
        "read_as": READ_AS,
        "inputs": {"ray": "(-3, 0, 0) + t·(1, 1, 0)", "sphere": "x² + y² + z² = 5"},
        "command": "raysolve sphere --ray '(-3, 0, 0) + t·(1, 1, 0)' --sphere 'x² + y² + z² = 5'",
    }
    assert got == want


@pytest.mark.parametrize("fmt", ["md", "tex", "html"])
def test_a_document_on_standard_output_is_the_commands_and_the_line_goes_to_stderr(fmt):
    pasted = runner.invoke(app, ["solve", SPHERE_Q, "--format", fmt, "--no-diagrams"])
    typed = runner.invoke(app, [*SPHERE_ARGS, "--format", fmt, "--no-diagrams"])
    assert pasted.exit_code == typed.exit_code == 0
    assert pasted.stdout == typed.stdout
    assert pasted.stderr == READ_AS + "\n"


def test_a_document_written_to_a_file(tmp_path: Path):
    (tmp_path / "a").mkdir(), (tmp_path / "b").mkdir()
    pasted, typed = tmp_path / "a" / "x.md", tmp_path / "b" / "x.md"
    result = runner.invoke(app, ["solve", SPHERE_Q, "--format", "md", "-o", str(pasted)])
    runner.invoke(app, [*SPHERE_ARGS, "--format", "md", "-o", str(typed)])
    assert result.exit_code == 0
    assert result.stdout == READ_AS + "\n"
    assert pasted.read_text(encoding="utf-8") == typed.read_text(encoding="utf-8")
    again = runner.invoke(app, ["solve", SPHERE_Q, "--format", "md", "-o", str(pasted)])
    assert again.exit_code == 2 and "already exists" in again.stderr  # never overwritten


def test_plot_does_what_the_command_does(tmp_path: Path):
    pasted = runner.invoke(app, ["solve", SPHERE_Q, "--plot", str(tmp_path / "a.png")])
    typed = runner.invoke(app, [*SPHERE_ARGS, "--plot", str(tmp_path / "b.png")])
    assert pasted.exit_code == typed.exit_code
    assert pasted.stderr == typed.stderr
    assert (tmp_path / "a.png").exists() == (tmp_path / "b.png").exists()
    if pasted.exit_code == 0:
        assert pasted.stdout.split("\n", 2)[2] == typed.stdout


def test_the_help_has_an_example():
    result = runner.invoke(app, ["solve", "--help"])
    assert result.exit_code == 0
    assert "Example: raysolve solve" in result.stdout
    assert "--check" in result.stdout and "--mode" in result.stdout


def test_the_reader_is_not_imported_by_the_other_commands():
    import subprocess
    import sys

    code = "import sys, solver.cli.app; print('solver.parse.question' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout == "False\n"
