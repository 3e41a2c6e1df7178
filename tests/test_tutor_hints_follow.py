"""The tutor's hints follow the session: the next step is worked out from the student's own
accepted values (the normal of the other sign, right for a reflection), the first hint after a
line marked wrong is about that line, a hint says "from your own earlier lines" only when there
are such lines, and the opening lines name `help`."""

from __future__ import annotations

from typer.testing import CliRunner

from solver.api import Tutor
from solver.cli.app import app
from solver.registry import SHAPES


def _session(exercise: str, *lines: str, **options) -> Tutor:
    tutor = Tutor(exercise, **options)
    for line in lines:
        tutor.answer(line)
    return tutor


def _hints(tutor: Tutor, count: int) -> list[tuple[str, str]]:
    return [(h.level, h.text) for h in (tutor.hint() for _ in range(count))]


def _last(tutor: Tutor) -> tuple[str, str, bool]:
    check, given = tutor.working()[-1]
    return check.text, check.verdict, given


L6 = "L = (−1/√6, −1/√6, −2/√6)"


# ----- 1. the next step from the student's own accepted values ---------------------------------


def test_n_dot_l_and_r_are_worked_out_with_the_normal_of_the_other_sign():
    tutor = _session("reflect-example", "n = (0, −1, 0)", L6)
    assert [v for v in (c.verdict for c, _ in tutor.working())] == ["follows", "follows"]
    assert _hints(tutor, 3) == [
        ("pointing", "Work out n·L."),
        (
            "teaching",
            "n·L = n_x·L_x + n_y·L_y + n_z·L_z with your n = (0, −1, 0) and "
            "L = (−1/√6, −1/√6, −2/√6).",
        ),
        ("bottom-out", "n·L = (0, −1, 0)·(−1/√6, −1/√6, −2/√6) = 1/√6"),
    ]
    assert _last(tutor) == ("n·L = (0, −1, 0)·(−1/√6, −1/√6, −2/√6) = 1/√6", "follows", True)
    assert _hints(tutor, 3)[2] == (
        "bottom-out",
        "R = 2(n·L)n − L = (2/√6)(0, −1, 0) − (−1/√6, −1/√6, −2/√6) = (0, −2/√6, 0) − "
        "(−1/√6, −1/√6, −2/√6) = (1/√6, −1/√6, 2/√6)",
    )
    assert _last(tutor)[1:] == ("follows", True)
    assert tutor.done and tutor.summary().slips == ()


def test_r_after_the_students_own_n_and_n_dot_l_uses_their_n_dot_l():
    tutor = _session("reflect-exercise", "n = (−2/√5, 0, 1/√5)", "n·L = 1/(2√5)")
    assert [c.verdict for c, _ in tutor.working()] == ["follows", "follows"]
    hints = _hints(tutor, 3)
    assert hints[1] == (
        "teaching",
        "R = 2(n·L)n − L with your n = (−2/√5, 0, 1/√5) and L = (−1/2, 1/√2, −1/2): scale n "
        "by 2(n·L), then take L away.",
    )
    assert hints[2] == (
        "bottom-out",
        "R = 2(n·L)n − L = (1/√5)(−2/√5, 0, 1/√5) − (−1/2, 1/√2, −1/2) = (−2/5, 0, 1/5) − "
        "(−1/2, 1/√2, −1/2) = (1/10, −1/√2, 7/10)",
    )
    assert _last(tutor)[1:] == ("follows", True)


def test_the_unit_normal_is_made_from_the_students_own_raw_normal():
    tutor = _session("reflect-exercise", "n = (−2, 0, 1)")
    assert _hints(tutor, 3)[2] == ("bottom-out", "n = (−2, 0, 1)/‖n‖ = (−2/√5, 0, 1/√5)")
    assert _last(tutor)[1:] == ("follows", True)
    assert _hints(tutor, 6)[5] == (
        "bottom-out",
        "n·L = (−2/√5, 0, 1/√5)·(−1/2, 1/√2, −1/2) = 1/(2√5)",
    )
    assert _last(tutor)[1:] == ("follows", True)


def test_with_the_notes_own_values_the_bottom_out_line_is_the_notes():
    tutor = _session("reflect-example", "n = (0, 1, 0)", L6)
    assert _hints(tutor, 3)[2] == ("bottom-out", "n·L = (0, 1, 0)·(−1/√6, −1/√6, −2/√6) = −1/√6")


def test_a_value_on_a_line_marked_wrong_is_not_the_students_to_work_from():
    tutor = _session("reflect-example", "n = (0, −1, 0)", "L = (1/√6, 1/√6, 2/√6)")
    assert tutor.working()[1][0].verdict == "wrong"
    hints = _hints(tutor, 3)
    assert hints[1] == (
        "teaching",
        "L points back towards the light: L = −v/‖v‖ with v = (1/√6, 1/√6, 2/√6).",
    )
    assert hints[2] == ("bottom-out", "L = −v = (−1/√6, −1/√6, −2/√6)")
    assert _hints(tutor, 3)[1:] == [
        (
            "teaching",
            "n·L = n_x·L_x + n_y·L_y + n_z·L_z with your n = (0, −1, 0) and "
            "L = (−1/√6, −1/√6, −2/√6).",
        ),
        ("bottom-out", "n·L = (0, −1, 0)·(−1/√6, −1/√6, −2/√6) = 1/√6"),
    ]


def test_plain_output_of_the_testers_session():
    result = CliRunner().invoke(
        app,
        ["tutor", "reflect-example", "--plain"],
        input="n = (0, -1, 0)\nL = (-1/√6, -1/√6, -2/√6)\nhint\nhint\nhint\n",
    )
    lines = result.output.splitlines()
    assert lines[4:7] == [
        "Hint (what to do): Work out n.L.",
        "Hint (how): n.L = n_x.L_x + n_y.L_y + n_z.L_z with your n = (0, -1, 0) and "
        "L = (-1/sqrt6, -1/sqrt6, -2/sqrt6).",
        "Hint (the line itself): n.L = (0, -1, 0).(-1/sqrt6, -1/sqrt6, -2/sqrt6) = 1/sqrt6",
    ]


# ----- 2. "from your own earlier lines" only when there are such lines -------------------------


def test_the_box_faces_come_from_the_question():
    tutor = Tutor("box-exercise")
    assert _hints(tutor, 3) == [
        ("pointing", "Write down the six planes that bound the box."),
        (
            "teaching",
            "The question gives the box's faces: for each of x, y and z, the two planes the box "
            "lies between. Write each plane on a line of its own.",
        ),
        ("bottom-out", "x = 0"),
    ]


def _cylinder(*lines: str) -> Tutor:
    tutor = Tutor.for_problem(
        "cylinder", ray="(5, 0, 1) + t(-1, 0, 0)", cylinder=SHAPES["cylinder"].example
    )
    for line in lines:
        tutor.answer(line)
    return tutor


def test_a_generic_teaching_hint_with_no_lines_says_the_question_gives_it():
    tutor = _cylinder("the axis is along y")  # words only: no line to work from
    assert tutor.working()[0][0].verdict == "note"
    assert tutor.plan[tutor.next_step()].key == "cylinder-axis"
    assert _hints(tutor, 2)[1] == (
        "teaching",
        "Write A = …, from what the question gives (the notes' step: The axis passes through A "
        "with direction u; work with w = P0 − A)",
    )


def test_a_generic_teaching_hint_after_lines_names_them_with_the_question():
    tutor = _cylinder("v = (−1, 0, 0)")
    assert tutor.working()[0][0].verdict == "follows"
    assert _hints(tutor, 2)[1] == (
        "teaching",
        "Write A = …, working it out from the question and your own earlier lines (the notes' "
        "step: The axis passes through A with direction u; work with w = P0 − A)",
    )


# ----- 3. after a line marked wrong, the first hint is about that line -------------------------

PLANE = ["(1 + t) + 2(0) − (−2t) − 3 = 0", "3t = 2", "t = 2/3", "P = (5/3, 0, −4/3)"]


def test_a_wrong_n_dot_v_is_redone_before_the_side():
    tutor = _session("plane-example", *PLANE, "n·v = −3")
    assert tutor.working()[-1][0].verdict == "wrong"
    assert _hints(tutor, 3) == [
        (
            "pointing",
            "Line 5 (n·v = −3) is marked wrong: do that step again. Find n·v, the normal's dot "
            "product with the ray's direction: its sign tells the side.",
        ),
        (
            "teaching",
            "The plane's normal is its coefficients, n = (1, 2, −1); n·v = n_x·v_x + n_y·v_y + "
            "n_z·v_z with v = (1, 0, −2). Positive: it hits from behind; negative: the front.",
        ),
        ("bottom-out", "n·v = (1, 2, −1)·(1, 0, −2) = 3"),
    ]
    assert _last(tutor) == ("n·v = (1, 2, −1)·(1, 0, −2) = 3", "follows", True)
    assert _hints(tutor, 1) == [
        ("pointing", "State what the question asks: which side the ray hits, from the sign of n·v.")
    ]


def test_a_wrong_t_is_redone_from_the_students_own_equation():
    tutor = _session("plane-example", "x = 1 + t, y = 0, z = −2t", "3t = 2", "t = 1")
    tutor.why()  # a command between the line and the hint changes nothing
    assert _hints(tutor, 3) == [
        (
            "pointing",
            "Line 3 (t = 1) is marked wrong: do that step again. Solve your equation for t.",
        ),
        ("teaching", "Divide both sides by the number in front of t."),
        ("bottom-out", "t = 2/3"),
    ]
    assert _last(tutor)[1:] == ("follows", True)
    assert _hints(tutor, 1)[0] == (
        "pointing",
        "Put your t back into the ray's equations to get the point.",
    )


def test_a_wrong_equation_is_redone_at_the_step_its_slip_is_in():
    tutor = _session("plane-example", "x = 1 + t, y = 0, z = −2t", "3t = 3")
    assert _hints(tutor, 3) == [
        (
            "pointing",
            "Line 2 (3t = 3) is marked wrong: do that step again. Substitute the ray's x, y, z "
            "into the plane's equation x + 2y − z − 3 = 0.",
        ),
        (
            "teaching",
            "Replace x, y and z in x + 2y − z − 3 = 0 by the ray's expressions in t (with "
            "P₀ = (1, 0, 0), v = (1, 0, −2)), bracketed.",
        ),
        ("bottom-out", "(1 + t) + 2(0) − (−2t) − 3 = 0"),
    ]


def test_a_wrong_n_dot_l_is_redone_with_the_students_own_n():
    tutor = _session("reflect-example", "n = (0, −1, 0)", L6, "n·L = −1/√6")
    assert tutor.working()[-1][0].verdict == "wrong"
    hints = _hints(tutor, 3)
    assert hints[0] == (
        "pointing",
        "Line 3 (n·L = −1/√6) is marked wrong: do that step again. Work out n·L.",
    )
    assert hints[2] == ("bottom-out", "n·L = (0, −1, 0)·(−1/√6, −1/√6, −2/√6) = 1/√6")
    assert _hints(tutor, 1)[0] == ("pointing", "Use the reflection formula R = 2(n·L)n − L.")


def test_a_wrong_line_after_hints_at_its_step_starts_again_at_the_pointing_hint():
    tutor = _session("reflect-example", "n = (0, 1, 0)")
    assert [h for h, _ in _hints(tutor, 2)] == ["pointing", "teaching"]
    tutor.answer("L = (1/√6, 1/√6, 2/√6)")
    assert _hints(tutor, 1)[0][1].startswith("Line 2 (L = (1/√6, 1/√6, 2/√6)) is marked wrong")


def test_after_a_wrong_line_the_student_went_on_from_the_hint_is_the_next_step():
    tutor = _session("plane-example", "x = 1 + t, y = 0, z = −2t", "3t = 3", "t = 1")
    assert [c.verdict for c, _ in tutor.working()] == ["follows", "wrong", "follows"]
    assert _hints(tutor, 1) == [
        ("pointing", "Put your t back into the ray's equations to get the point.")
    ]


def test_the_transcript_records_the_hint_about_the_wrong_line():
    tutor = _session("plane-example", *PLANE, "n·v = −3")
    tutor.hint()
    hint = [e for e in tutor.transcript() if e["event"] == "hint"][0]
    assert hint["level"] == "pointing" and hint["step"] == "plane-normal"
    assert hint["text"].startswith("Line 5 (n·v = −3) is marked wrong: do that step again.")


def test_plain_output_of_the_plane_session():
    text = "(1 + t) + 2(0) - (-2t) - 3 = 0\n3t = 2\nt = 2/3\nP = (5/3, 0, -4/3)\nn·v = -3\nhint\n"
    result = CliRunner().invoke(app, ["tutor", "plane-example", "--plain"], input=text)
    lines = result.output.splitlines()
    assert lines[6:8] == [
        "5 wrong: n.v = 1(1) + 2(0) - 1(-2) = 3, not -3.",
        "Hint (what to do): Line 5 (n.v = -3) is marked wrong: do that step again. Find n.v, "
        "the normal's dot product with the ray's direction: its sign tells the side.",
    ]


# ----- 4. the opening lines name help ---------------------------------------------------------


def test_the_opening_lines_name_help():
    result = CliRunner().invoke(app, ["tutor", "plane-example", "--plain"], input="quit\n")
    assert result.output.splitlines()[1] == (
        "Write your working one step a line. Commands: hint (what to do next), why (the last "
        "verdict), show (your working so far), answer (see the solution), quit, help (the list "
        "of commands)."
    )
    assert result.exit_code == 1
