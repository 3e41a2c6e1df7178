"""The tutor's lines follow the student's own values on every shape, not only for reflections:
a bottom-out line after a slip the student went on from is worked out from their own equation
(t, the points, b² − 4ac, the quadratic formula), a quadratic scaled differently from the notes'
is divided by its own common factor, and a line written in another form (2t^2, t = 1.0, a
scaled or collected equation) reaches the step it writes, so the next hint is the step after it.
"""

from __future__ import annotations

from solver.api import Tutor

PLANE_RAY = "x = 1 + t, y = 0, z = −2t"
PLANE_SLIP = "(1 + t) + 2(0) − (2t) − 3 = 0"  # −z taken as −2t: the student goes on from it


def _session(exercise: str, *lines: str) -> Tutor:
    tutor = Tutor(exercise)
    for line in lines:
        tutor.answer(line)
    return tutor


def _hints(tutor: Tutor, count: int) -> list[tuple[str, str]]:
    return [(h.level, h.text) for h in (tutor.hint() for _ in range(count))]


def _bottom_outs(tutor: Tutor, count: int) -> list[tuple[str, str]]:
    """The next ``count`` bottom-out lines, each with the verdict the judge gave it."""
    out = []
    while len(out) < count:
        hint = tutor.hint()
        assert hint.level != "none"
        if hint.level == "bottom-out":
            out.append((hint.text, tutor.working()[-1][0].verdict))
    return out


# ----- after a slip the student went on from ---------------------------------------------------


def test_a_plane_working_after_a_slip_gets_t_and_the_point_from_the_students_equation():
    tutor = _session("plane-example", PLANE_RAY, PLANE_SLIP, "−t − 2 = 0")
    assert [c.verdict for c, _ in tutor.working()] == ["follows", "wrong", "follows"]
    assert _hints(tutor, 3) == [
        ("pointing", "Solve your equation for t."),
        ("teaching", "Divide both sides by the number in front of t."),
        ("bottom-out", "t = −2"),
    ]
    assert _bottom_outs(tutor, 4) == [
        ("x = 1 − 2 = −1", "follows"),
        ("y = 0", "follows"),
        ("z = −2(−2) = 4", "follows"),
        ("P(−2) = (−1, 0, 4)", "follows"),
    ]


def test_a_plane_working_after_a_slip_gets_the_collected_equation_from_the_students_own():
    tutor = _session("plane-example", PLANE_RAY, PLANE_SLIP)
    tutor.answer("t - 2t + 1 - 3 = 0")  # their own slip carried on, not yet collected
    assert tutor.working()[-1][0].verdict == "follows"
    assert _bottom_outs(tutor, 2) == [("−t = 2", "follows"), ("t = −2", "follows")]


def test_a_sphere_quadratic_after_a_slip_is_solved_from_the_students_own_a_b_c():
    tutor = _session("sphere-example", "(−3 + t)² + t² + 0² = 6", "2t² − 6t + 3 = 0")
    assert [c.verdict for c, _ in tutor.working()] == ["wrong", "follows"]
    # 2, 6 and 3 have no common factor: there is nothing to divide, the discriminant is next
    assert _hints(tutor, 3) == [
        (
            "pointing",
            "Work out the discriminant b² − 4ac: its sign says how many times the line meets "
            "the sphere.",
        ),
        (
            "teaching",
            "b² − 4ac with your a = 2, b = −6, c = 3. Positive: two points; zero: it touches; "
            "negative: it misses.",
        ),
        ("bottom-out", "b² − 4ac = (−6)² − 4(2)(3) = 12"),
    ]
    assert _bottom_outs(tutor, 2) == [
        ("t = (6 ± 2√3)/4", "follows"),
        ("t = (3 − √3)/2", "follows"),
    ]


def test_the_points_are_at_the_students_own_roots():
    tutor = _session("sphere-example", "(−3 + t)² + t² + 0² = 6", "2t² − 6t + 3 = 0")
    tutor.answer("t = (3 − √3)/2, t = (3 + √3)/2")
    assert tutor.working()[-1][0].verdict == "follows"
    assert _bottom_outs(tutor, 1) == [
        (
            "P((3 − √3)/2) = (−3, 0, 0) + ((3 − √3)/2)(1, 1, 0) = ((−3 − √3)/2, (3 − √3)/2, 0)",
            "follows",
        )
    ]


# ----- a quadratic scaled differently from the notes' -------------------------------------------


def test_a_quadratic_scaled_otherwise_is_divided_by_its_own_common_factor():
    tutor = _session("sphere-example", "4t^2 - 12t + 8 = 0")
    assert _hints(tutor, 3) == [
        ("pointing", "Divide the quadratic through by 4 to make it simpler."),
        ("teaching", "Divide a, b and c by 4."),
        ("bottom-out", "t² − 3t + 2 = 0"),
    ]
    assert tutor.working()[-1][0].verdict == "follows"


def test_a_negated_quadratic_is_divided_by_its_own_negative_factor():
    tutor = _session("sphere-example", "−2t² + 6t − 4 = 0")
    assert _hints(tutor, 3)[1:] == [
        ("teaching", "Divide a, b and c by −2."),
        ("bottom-out", "t² − 3t + 2 = 0"),
    ]


def test_a_quadratic_with_no_common_factor_goes_on_to_the_discriminant():
    tutor = _session("sphere-example", "t^2 - 3t + 2 = 0")
    assert _hints(tutor, 1) == [
        (
            "pointing",
            "Work out the discriminant b² − 4ac: its sign says how many times the line meets "
            "the sphere.",
        )
    ]


def test_the_discriminant_of_a_quadratic_the_notes_do_not_divide_is_from_the_students_own():
    tutor = _session("reflect-sphere-example-1", "6t^2 - 28t + 22 = 0")
    assert _hints(tutor, 3)[2] == ("bottom-out", "b² − 4ac = (−28)² − 4(6)(22) = 256")
    assert tutor.working()[-1][0].verdict == "follows"


# ----- a line in another form reaches the step it writes ----------------------------------------


def test_the_collected_quadratic_written_with_a_caret_reaches_its_step():
    tutor = _session("sphere-example", "2t^2 - 6t + 4 = 0")
    assert _hints(tutor, 1) == [
        ("pointing", "Divide the quadratic through by 2 to make it simpler.")
    ]


def test_roots_written_as_decimals_reach_their_steps():
    tutor = _session("sphere-example", "t = 1.0", "t = 2.0")
    assert _hints(tutor, 1) == [("pointing", "Put each t into P(t) = P₀ + t·v to get the points.")]


def test_a_collected_linear_equation_in_another_order_reaches_the_collected_step():
    tutor = _session("plane-example", PLANE_RAY, "3t - 2 = 0")
    assert _hints(tutor, 1) == [("pointing", "Solve your equation for t.")]
    tutor = _session("plane-example", PLANE_RAY, "6t = 4")
    assert _hints(tutor, 3)[2] == ("bottom-out", "t = 2/3")


def test_with_the_notes_values_the_lines_are_the_notes():
    tutor = _session("sphere-example", "(−3 + t)² + t² + 0² = 5")
    assert [text for text, _ in _bottom_outs(tutor, 3)] == [
        "‖v‖²t² + 2(P₀·v)t + ‖P₀‖² − r² = 0",
        "‖v‖² = 2",
        "P₀·v = −3",
    ]


# ----- a box's faces each have their own equation ----------------------------------------------


def test_a_box_face_point_is_not_worked_from_another_faces_equation():
    tutor = _session("box-exercise", "P(t) = (8 − t, 7 − t, 6 − t)", "8 − t = 5", "t = 2")
    tutor.answer("P(2) = (6, 5, 4)")
    hints = _hints(tutor, 3)
    assert hints[0] == (
        "pointing",
        "Find where the line crosses the plane x = 0: set that coordinate of P(t) equal to it.",
    )
    assert hints[2] == ("bottom-out", "P(8) = (0, −1, −2)")


# ----- every step has words of its own: no hint gives the notes' result away -------------------


def test_the_cylinder_discriminant_hints_do_not_say_what_it_comes_to():
    from solver.registry import SHAPES

    tutor = Tutor.for_problem(
        "cylinder", ray="(5, 0, 1) + t(-1, 0, 0)", cylinder=SHAPES["cylinder"].example
    )
    tutor.answer("t^2 - 10t + 25 = 0")
    assert _hints(tutor, 3) == [
        (
            "pointing",
            "Work out the discriminant b² − 4ac: its sign says how many times the line crosses "
            "the side.",
        ),
        (
            "teaching",
            "b² − 4ac with your a = 1, b = −10, c = 25. Positive: it crosses the side twice; "
            "zero: it touches; negative: it misses the side.",
        ),
        ("bottom-out", "b² − 4ac = 0"),
    ]


def test_the_triangle_hints_are_its_own():
    from solver.registry import SHAPES

    tutor = Tutor.for_problem(
        "triangle", ray="(0, 0, 5) + t(1, 1, -4)", triangle=SHAPES["triangle"].example
    )
    tutor.answer("n = (0, 0, 1)")
    assert _hints(tutor, 2) == [
        ("pointing", "Find where the line meets the triangle's plane, as for any plane."),
        (
            "teaching",
            "t = n·(A − P₀)/(n·v) with your n = (0, 0, 1), P₀ = (0, 0, 5) and v = (1, 1, −4); "
            "then P(t).",
        ),
    ]


# ----- the student's own values take another branch ---------------------------------------------


def test_a_quadratic_of_the_students_with_no_real_root_is_said_to_miss():
    tutor = _session("sphere-example", "(−3 + t)² + t² + 0² = 4", "2t² − 6t + 5 = 0")
    assert _bottom_outs(tutor, 1) == [("b² − 4ac = (−6)² − 4(2)(5) = −4", "follows")]
    assert _hints(tutor, 3) == [
        ("pointing", "Your b² − 4ac is negative: say what that means for the ray."),
        (
            "teaching",
            "A negative b² − 4ac means your quadratic has no real t: the line never meets the "
            "sphere, so the ray does not either.",
        ),
        ("bottom-out", "so the ray misses the sphere"),
    ]
    assert tutor.working()[-1][0].verdict == "follows"
    assert tutor.hint().level == "none"
