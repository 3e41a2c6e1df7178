"""raysolve solve "QUESTION": every question of the catalogue, pasted as it stands, is read and
solved to the same solution as its exercise, and the command prints what the matching command
prints (plus one line saying how the question was read)."""

import json

import pytest
from typer.testing import CliRunner

from solver.api import solve_text
from solver.catalogue import catalogue
from solver.cli.app import app
from solver.parse import parse_plane
from solver.parse.question import QuestionError, read_question
from solver.render.reading import reading_line

runner = CliRunner()
EXERCISES = list(catalogue().values())
IDS = [e.id for e in EXERCISES]
#: the command that solves each kind of exercise, and the option each input goes to
COMMAND = {"reflect-sphere": "reflect"}


def command_args(exercise) -> list[str]:
    args = [COMMAND.get(exercise.kind, exercise.kind)]
    for name, text in exercise.input.items():
        args += [f"--{name}", text]
    return args


def test_the_catalogue_has_sixteen_questions():
    assert len([e for e in EXERCISES if e.question]) == 16


@pytest.mark.parametrize("exercise", EXERCISES, ids=IDS)
def test_each_catalogue_question_is_solved_as_its_exercise(exercise):
    reading = read_question(exercise.question)
    assert reading.key == exercise.kind
    solution = solve_text(reading.kind, **reading.inputs)
    expected = exercise.solve()
    assert solution.kind == expected.kind
    assert solution.problem == expected.problem
    assert solution.result == expected.result


@pytest.mark.parametrize("exercise", EXERCISES, ids=IDS)
def test_the_json_is_the_matching_commands_json_with_the_reading_added(exercise):
    pasted = runner.invoke(app, ["solve", exercise.question, "--json"])
    typed = runner.invoke(app, [*command_args(exercise), "--json"])
    assert (pasted.exit_code, typed.exit_code) == (0, 0)
    got, want = json.loads(pasted.stdout), json.loads(typed.stdout)
    question = got.pop("question")
    assert got == want
    assert question["read_as"] == reading_line(read_question(exercise.question))
    assert question["command"].startswith(f"raysolve {command_args(exercise)[0]} --")


@pytest.mark.parametrize("exercise", EXERCISES, ids=IDS)
def test_the_working_is_the_matching_commands_working_after_one_line(exercise):
    pasted = runner.invoke(app, ["solve", exercise.question, "--plain"])
    typed = runner.invoke(app, [*command_args(exercise), "--plain"])
    assert (pasted.exit_code, typed.exit_code) == (0, 0)
    first, blank, rest = pasted.stdout.split("\n", 2)
    assert first.startswith("Read as: ") and first.isascii()
    assert blank == ""
    assert rest == typed.stdout


READ_AS = {
    "plane-example": "Read as: a ray and a plane: P = (1, 0, 0) + t(1, 0, −2) and"
    " x + 2y − z − 3 = 0; asked where the ray meets the plane, and whether it hits the front or"
    " the back.",
    "box-example-1": "Read as: a ray and a box: P = (9, 0, 0) + t(−1, 1/2, −1/2) and 0 ≤ x ≤ 5,"
    " 0 ≤ y ≤ 4, −2 ≤ z ≤ 0; asked whether the ray meets the box, and where it enters and leaves.",
    "sphere-exercise-i": "Read as: a ray and a sphere: P = (0, 0, −3) + t(1, 1, 2) and"
    " x² + y² + z² = 33/2; asked where the ray meets the sphere (the working says which point it"
    " meets first, too).",
    "reflect-example": "Read as: light off a mirror plane: light travelling along"
    " v = (1/√6, 1/√6, 2/√6) and the mirror y = 4; asked the direction of the reflected ray.",
    "normal-example-2": "Read as: a sphere and a point on it: x² + y² + z² = 25 and the point"
    " (0, 3, 4); asked the normal and the unit normal there.",
    "reflect-sphere-example-1": "Read as: a ray and a mirror sphere: P = (5, 1, 1) +"
    " t(−1, −1, −1) and x² + y² + z² = 16; asked where the ray first hits the sphere, and the"
    " direction of the reflected ray.",
}


@pytest.mark.parametrize("exercise_id", sorted(READ_AS))
def test_the_line_says_how_the_question_was_read(exercise_id):
    result = runner.invoke(app, ["solve", catalogue()[exercise_id].question])
    assert result.exit_code == 0
    assert result.stdout.split("\n")[0] == READ_AS[exercise_id]


@pytest.mark.parametrize("mode", ["float", "adaptive"])
@pytest.mark.parametrize(
    "exercise", [e for e in EXERCISES if e.kind != "normal"], ids=lambda e: e.id
)
def test_every_mode_solves_as_the_matching_command(exercise, mode):
    pasted = runner.invoke(app, ["solve", exercise.question, "--mode", mode, "--json"])
    typed = runner.invoke(app, [*command_args(exercise), "--mode", mode, "--json"])
    assert (pasted.exit_code, typed.exit_code) == (0, 0)
    got = json.loads(pasted.stdout)
    got.pop("question")
    assert got == json.loads(typed.stdout)


@pytest.mark.parametrize(
    ("question", "plane"),
    [
        ("Find where the ray (1,0,0)+t(1,0,-2) meets the plane x+2y-z-3=0", "x+2y-z-3=0"),
        ("ray (1,0,0)+t(1,0,-2), plane x-y-z=3: where do they meet", "x-y-z=3"),
        ("Where does (0,0,1)+t(1,1,1) meet 2y-x=3?", "2y-x=3"),
        ("Where does (0,0,1)+t(1,1,1) meet the plane z-y-x+1=0?", "z-y-x+1=0"),
    ],
)
def test_a_minus_between_two_axes_is_maths_not_a_hyphen(question, plane):
    """'y-z' in an unspaced equation is y minus z (it was read as the 'y-' of 'the y-plane',
    which cut x+2y-z-3=0 in two and solved the plane z − 3 = 0 instead)."""
    reading = read_question(question)
    assert reading.values["plane"] == parse_plane(plane)


@pytest.mark.parametrize(
    "question",
    [
        "The ray (0,0,5)+t(0,0,-1) meets the z-plane z = 0: where?",
        "Where does the ray (1,1,5)+t(0,0,-1) cross the xy-plane z = 0?",
        "The ray (0,3,5)+t(0,0,-1) runs parallel to the y-axis? It meets z = 0 where?",
    ],
)
def test_a_hyphen_to_a_word_is_still_prose(question):
    assert read_question(question).values["plane"] == parse_plane("z = 0")


def test_maths_cut_where_nothing_parts_it_is_refused_not_half_read():
    """A run of maths cut in two with no space between the halves, one half unreadable: the
    question is refused, naming the half not read, never solved with the other half alone."""
    with pytest.raises(QuestionError) as info:
        read_question("Find where the ray (1,0,0)+t(1,0,-2) meets the plane x+2y-z-3=0w+1=2")
    assert "cannot read" in str(info.value)


@pytest.mark.parametrize(
    ("question", "plane"),
    [
        ("The ray P = (3, 4, 5) + t(4,1,-4) hits the plane -y - 2x =2. Find the point.", "-y-2x=2"),
        ("Where does the ray (-2, 3, 1) + t(5, 4, 3) meet the plane -x= -6?", "-x=-6"),
        ("Let the plane be -z- 0.5x=8 and the ray (-3, -5, 0)+t(5,5,-4). Where?", "-z-0.5x=8"),
        ("Find the intersection of (1, 2, -2)+ t(1, -3, 5) with −y + 1/2z = −8", "-y+z/2=-8"),
    ],
)
def test_a_minus_before_the_first_axis_is_kept(question, plane):
    """'the plane -y - 2x = 2' was read from its y on, so the plane solved was y - 2x = 2."""
    assert read_question(question).values["plane"] == parse_plane(plane)


@pytest.mark.parametrize(
    ("question", "asks"),
    [
        ("Find where the ray P = (1,2,3) + t(1,0,0) meets the plane 2x = 4.", "where"),
        ("Where does P = (1,2,3) + t(1,0,0) hit the plane 2x = 4, and from which side?", "both"),
        ("Does the ray P = (1,2,3) + t(1,0,0) hit the plane 2x = 4 from the front?", "both"),
        ("Where does the ray P = (0,0,0) + t(1,0,0) meet the sphere x^2+y^2+z^2=4?", "where"),
        ("Which point of x^2+y^2+z^2=4 does P = (-5,0,0) + t(1,0,0) meet first?", "both"),
        (
            "Where does P = (1,2,3) + t(1,0,0) meet the plane 2x = 4? Which face does it hit?",
            "both",
        ),
        ("Where does P = (1,2,3) + t(1,0,0) meet 2x = 4, even if behind the start?", "where"),
        ("Where does P = (-5,0,0) + t(1,0,0) meet x^2+y^2+z^2=4, and which is earlier?", "both"),
        (
            "Where does the ray P = (0,0,0) + t(1,0,0) hit the box x=1, x=2, y=-1, y=1, z=-1, z=1?",
            "both",
        ),
    ],
)
def test_the_line_says_only_what_the_question_asks(question, asks):
    from solver.parse.question import read_question
    from solver.render.reading import reading_line

    line = reading_line(read_question(question))
    assert ("(the working says" in line) is (asks == "where")
