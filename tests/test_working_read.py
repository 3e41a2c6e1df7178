# ruff: noqa: E501  (a table of lines and their readings is easier to read unwrapped)
"""Reading a line of working: which parts are maths and which are words, the notes' symbols
(‖v‖, ±, ∴, =>, ≈, x-plane), named values, and lines that cannot be read (with how to write them)."""

from __future__ import annotations

import pytest
import sympy as sp

from solver.check.working import check_exercise_working
from solver.core.vector import Vec3
from solver.errors import ParseError
from solver.parse.values import Term
from solver.parse.working import Chain, NamedVec, Words, prepare, read_line

T = sp.Symbol("t", real=True)


def _shape(text: str) -> list:
    """Each part of a line: ('words', …) or (label, [member texts], continued)."""
    out = []
    for part in read_line(text).parts:
        if isinstance(part, Words):
            out.append(("words", " ".join(part.words)))
        else:
            assert isinstance(part, Chain)
            label = None if part.label is None else part.label.name
            arg = None if part.label is None or part.label.arg is None else part.label.arg.text
            out.append((label, arg, [m.text for m in part.members], part.continued))
    return out


@pytest.mark.parametrize(
    ("text", "shape"),
    [
        (
            "(1 + t) + 2(0) - (-2t) - 3 = 0",
            [(None, None, ["(1 + t) + 2(0) - (-2t) - 3", "0"], False)],
        ),
        (
            "x = 1 + t, y = 0, z = -2t",
            [("x", None, ["1 + t"], False), ("y", None, ["0"], False), ("z", None, ["-2t"], False)],
        ),
        ("x = 1 + t y = 0", [("x", None, ["1 + t"], False), ("y", None, ["0"], False)]),
        ("P(3) = (5, 4, 3)", [("P", "3", ["(5, 4, 3)"], False)]),
        ("P(t) = (9 - t, 0·5t, -0·5t)", [("P", "t", ["(9 - t, 0·5t, -0·5t)"], False)]),
        ("  = 3", [(None, None, ["3"], True)]),
        ("‖v‖² = 14", [(None, None, ["‖v‖²", "14"], False)]),
        ("L = -v = (1, 1, 1)", [("L", None, ["-v", "(1, 1, 1)"], False)]),
        ("∴ t = 2/3", [("t", None, ["2/3"], False)]),
        ("=> behind", [("words", "behind")]),
        (
            "since n·v = 3, it hits from behind",
            [
                ("words", "since"),
                (None, None, ["n·v", "3"], False),
                ("words", "it hits from behind"),
            ],
        ),
        (
            "enters (5, 4, 3), leaves (2, 1, 0)",
            [
                ("words", "enters"),
                (None, None, ["(5, 4, 3)"], False),
                ("words", "leaves"),
                (None, None, ["(2, 1, 0)"], False),
            ],
        ),
        ("the top y plane y = 10", [("words", "the top y plane"), ("y", None, ["10"], False)]),
        (
            "hits the right x-plane at (5, 11, -3)",
            [("words", "hits the right x_plane at"), (None, None, ["(5, 11, -3)"], False)],
        ),
        ("it is a unit vector", [("words", "it is a unit vector")]),
        ("b² - 4ac = 4", [(None, None, ["b² - 4ac", "4"], False)]),
        ("t = 1, 2", [("t", None, ["1"], False), ("t", None, ["2"], False)]),
        ("3t = 2 ⇒ t = 2/3", [(None, None, ["3t", "2"], False), ("t", None, ["2/3"], False)]),
    ],
)
def test_a_line_is_read_into_chains_and_words(text, shape):
    assert _shape(text) == shape


def test_the_notes_symbols_keep_every_column():
    prepared = prepare("∴ ‖v‖² ≈ 14, t = (6 ± 2)/4 => x-plane.")
    assert prepared.texts == (
        "; (v)² = 14, t = (6 + 2)/4 ;  x_plane ",
        "; (v)² = 14, t = (6 - 2)/4 ;  x_plane ",
    )
    assert prepared.norms == frozenset({2})
    assert prepare("||v|| = 3").texts == ("( v ) = 3",)
    latex = prepare(r"$\|\vec{P}_0\|^2 = 9$")  # the notes' \|…\| is ||…||, column for column
    assert (latex.texts, latex.norms) == ((r"$( \vec{P}_0 )^2 = 9$",), frozenset({1}))


def _vec(*xs, name=""):
    return NamedVec(tuple(Term(sp.sympify(x)) for x in xs), name)


def test_names_dot_products_and_lengths_read_to_exact_values():
    env = {
        "n": _vec(0, 1, 0, name="n"),
        "L": _vec(*(-1 / sp.sqrt(6), -1 / sp.sqrt(6), -2 / sp.sqrt(6)), name="L"),
    }
    line = read_line("R = 2(n·L)n - L")
    (chain,) = line.chains
    assert line.values(chain.members[0], env, {}) == (
        Vec3(1 / sp.sqrt(6), -1 / sp.sqrt(6), 2 / sp.sqrt(6)),
    )
    assert line.formula(chain.members[0]) == 2 * sp.Symbol("L") * sp.Symbol("n") ** 2 - sp.Symbol(
        "L"
    )
    stated = {sp.Symbol("n") * sp.Symbol("L"): sp.Integer(5)}  # the student's own n·L is used
    assert line.values(chain.members[0], env, stated) == (
        Vec3(1 / sp.sqrt(6), 10 + 1 / sp.sqrt(6), 2 / sp.sqrt(6)),
    )
    norm = read_line("‖v‖² = ‖(1, 3, 2)‖")
    (chain,) = norm.chains
    assert norm.values(chain.members[0], {"v": _vec(-1, -3, -2, name="v")}, {}) == (sp.Integer(14),)
    assert norm.values(chain.members[1], {}, {}) == (sp.sqrt(14),)


def test_plus_minus_gives_both_values():
    line = read_line("t = (6 ± √(36 - 32))/4")
    assert line.has_pm
    assert line.values(line.chains[0].members[0], {}, {}) == (sp.Integer(2), sp.Integer(1))


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("t = 2//3", "expected a value after '/' but found '/' at column 7"),
        ("‖v = 3", "a ‖ or | with no partner at column 1"),
        ("t = 2/3 +", "the input ends too early: expected a value after '+' at column 10"),
        ("sin(t) = 0", "'sin' is a function raysolve does not have at column 1"),
        (
            "(1 + t) - 3",
            "'(1 + t) - 3' has t in it but no '=' at column 1; write an equation, such as 3t - 2 = 0",
        ),
        ("x + 2y - z", "'x + 2y - z' has x, y or z in it but no '=' at column 1"),
        ("= 3", "a line that starts with '=' goes on from a line that names a value"),
        ("t = ", "'=' with nothing on one side"),
    ],
)
def test_a_line_that_cannot_be_read_says_why_and_the_rest_is_still_checked(text, message):
    check = check_exercise_working("plane-example", f"{text}\n3t - 2 = 0\nt = 2/3")
    unread, *rest = check.lines
    assert unread.verdict == "unread"
    assert message in unread.why()
    assert [c.verdict for c in rest] == ["follows", "follows"]


def test_a_line_of_words_is_a_note_and_claims_in_words_are_judged():
    check = check_exercise_working(
        "plane-example", "First we find t.\nn·v = 3\nso the ray hits the plane from behind"
    )
    assert [c.verdict for c in check.lines] == ["note", "follows", "follows"]
    assert check.lines[0].why() == "A note: words only."


def test_a_relation_after_a_value_is_checked():
    check = check_exercise_working("plane-example", "n·v = 3 > 0\nn·v = 3 < 0")
    assert [c.verdict for c in check.lines] == ["follows", "wrong"]
    assert check.lines[1].why() == "3 < 0 is not true."


def test_a_line_with_too_many_characters_is_unread_not_an_error():
    check = check_exercise_working("plane-example", "t = " + "1 + " * 300 + "1\n3t = 2")
    assert check.lines[0].verdict == "unread"
    assert check.lines[1].verdict == "follows"


def test_parse_never_evaluates_text():
    """Python in a working is just an unknown name, never run."""
    check = check_exercise_working("plane-example", "__import__('os').system('echo hi') = 0")
    assert check.lines[0].verdict == "unread"
    with pytest.raises(ParseError):
        read_line("'os'")  # a quote is no token: refused before any reading


_PIECES = ["t", "x", "n", "v", "L", "R", "P", "P0", "r", "a", "‖v‖", "(1, 2, 3)", "(t, 0, 1)", "2"]
_PIECES += ["-3", "1/2", "0.5", "√2", "±", "=", "=", "+", "-", "·", "/", "^2", "²", "(", ")", ","]
_PIECES += ["so", "behind", "enters", "first", "no", "intersection", "which", "outside", "P(1)"]
_PIECES += ["n·v", "2(n·L)n", "x = 5", "t = 3", ">", "0", "just", "hits", "starts", "v_z", "4ac"]


@pytest.mark.parametrize("exercise", ["plane-example", "box-exercise", "reflect-sphere-example-2"])
def test_any_jumble_of_the_notes_symbols_gets_a_verdict_never_an_error(exercise):
    import random

    rng = random.Random(exercise)
    lines = [" ".join(rng.choice(_PIECES) for _ in range(rng.randint(1, 9))) for _ in range(120)]
    check = check_exercise_working(exercise, "\n".join(lines))
    assert len(check.lines) == 120
    assert {c.verdict for c in check.lines} <= {"follows", "wrong", "unread", "note"}
    assert not any("cannot be worked out" in c.why() for c in check.lines)


def test_every_sentence_the_checker_can_say_is_in_the_templates():
    import re
    from pathlib import Path

    from solver.check.mistakes import CATALOGUE, EQUATIONS, FORMULAS, T_SIGN
    from solver.words import wording

    source = Path(__file__).parent.parent / "solver" / "check" / "working"
    keys = set()
    for path in source.glob("*.py"):
        text = path.read_text(encoding="utf-8")
        keys |= set(re.findall(r'(?:wrong|right)\(\s*"([a-zA-Z-]+)"', text))
        keys |= set(re.findall(r'say\(\s*"([a-zA-Z-]+)"', text))
    keys = {k for k in keys if not k.endswith("-")}
    keys |= {m.working for m in (*CATALOGUE, *EQUATIONS, T_SIGN)}  # the catalogue's sentences
    keys |= {key for key, _ in FORMULAS.values()} | {"R-v-for-L", "R-formula"}  # R as a formula
    missing = sorted(k for k in keys if k not in wording()["working"])
    assert len(keys) > 60
    assert missing == []


def test_common_ways_of_writing_a_step_follow():
    """x = 8 − t = 5 (a face and its equation at once), t = 1, 2, ⇒ between steps, n·v > 0."""
    box = check_exercise_working(
        "box-exercise",
        "P(t) = (8 - t, 7 - t, 6 - t)\nx = 8 - t = 5 so t = 3\nz = 6 - t = 0 ⇒ t = 6",
    )
    assert [c.verdict for c in box.lines] == ["follows"] * 3
    sphere = check_exercise_working(
        "sphere-example", "2t² - 6t + 4 = 0 ⇒ t² - 3t + 2 = 0\nt = 1, 2"
    )
    assert [c.verdict for c in sphere.lines] == ["follows", "follows"]
    plane = check_exercise_working("plane-example", "n·v > 0, so behind\nn·v < 0")
    assert [c.verdict for c in plane.lines] == ["follows", "wrong"]
    slip = check_exercise_working("box-exercise", "P(t) = (8 - t, 7 - t, 6 - t)\nx = 8 - t = 6")
    assert (
        slip.lines[1].why() == "The x-faces of the box are x = 0 and x = 5; 6 is not one of them."
    )


def test_a_point_by_its_coordinates_in_brackets_is_the_point():
    """``P = (x = 5/3, y = 0, z = -4/3)`` could not be read ("'=' with nothing on one side"); the
    answer reader reads the same bracket, so the working reads it too, column for column."""
    assert prepare("P = (x = 5/3, y = 0, z = -4/3)").texts == ("P = (    5/3,     0,     -4/3)",)
    assert prepare("(t = 2/3)").texts == ("(t = 2/3)",)  # t alone: not a point, left as it is
    start = "x = 1 + t, y = 0, z = -2t\n(1 + t) + 0 + 2t - 3 = 0\n3t = 2\nt = 2/3\n"
    right = check_exercise_working(
        "plane-example", start + "P = (x = 5/3, y = 0, z = -4/3), behind\n"
    )
    assert [line.verdict for line in right.lines] == ["follows"] * 5
    assert right.answer.correct
    wrong = check_exercise_working("plane-example", start + "P = (x = 5/3, y = 1, z = -4/3)\n")
    assert (wrong.lines[4].verdict, wrong.lines[4].why()) == (
        "wrong",
        "P = (5/3, 0, −4/3): its y-coordinate is 0, not 1.",
    )


START_PLANE = "x = 1 + t, y = 0, z = -2t\n(1 + t) + 0 + 2t - 3 = 0\n3t = 2\nt = 2/3\n"


@pytest.mark.parametrize("line", ["P(1) = (5/3, 0, -4/3), behind", "P(t = 1) = (5/3, 0, -4/3)"])
def test_the_crossing_under_another_t_is_said_so_as_the_answer_checker_says_it(line):
    """It was "(5/3, 0, -4/3) is on the line (at t = 2/3) but is not where it meets the plane:
    that is at (5/3, 0, -4/3)", a sentence that contradicts itself; P(t = 1) could not be read."""
    checked = check_exercise_working("plane-example", START_PLANE + line + "\n")
    assert (checked.lines[4].verdict, checked.lines[4].why()) == (
        "wrong",
        "(5/3, 0, -4/3) is the ray's point at t = 2/3, not t = 1.",
    )


def test_p_of_t_named_reads_as_p_of_t():
    assert prepare("P(t = 2/3) = (5/3, 0, -4/3)").texts == ("P(    2/3) = (5/3, 0, -4/3)",)
    checked = check_exercise_working(
        "plane-example", START_PLANE + "P(t = 2/3) = (5/3, 0, -4/3) - back\n"
    )
    assert [line.verdict for line in checked.lines] == ["follows"] * 5
    assert checked.answer.correct


def test_the_notes_latex_lengths_are_judged():
    """§1.3's own line, pasted: its ‖v‖² and ‖P₀‖² follow, and a wrong one is marked (they were
    'a vector cannot be raised to a power')."""
    from solver.check.working.api import check_exercise_working

    notes = r"Also  $\|\vec{v}\|^2 = 2$  and  $\|\vec{P}_0\|^2 = 9$ ."
    report = check_exercise_working("sphere-example", notes)
    assert [line.verdict for line in report.lines] == ["follows"]
    wrong = check_exercise_working("sphere-example", r"$\|\vec{v}\|^2 = 3$")
    assert [line.verdict for line in wrong.lines] == ["wrong"]
