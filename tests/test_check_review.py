"""Defects found in review of the answer checker, each pinned by its real output: codes, scores,
sentences and exit codes."""

from __future__ import annotations

import csv
import io
import json
import re
from pathlib import Path

import pytest
import sympy as sp
from typer.testing import CliRunner

from solver.api import solve_text
from solver.check import check_exercise, check_solution, sentences, verdict_json
from solver.check.numbers import near_miss
from solver.classwork import batch as batch_module
from solver.classwork.batch import SAMPLE, report_csv, run_batch
from solver.cli.app import app
from solver.parse.answer.grammar import parse_answer
from solver.render.batch import BatchView
from solver.render.verdict import VerdictView

R = sp.Rational
README = (Path(__file__).parent.parent / "docs/checking.md").read_text(encoding="utf-8")


def run(*args: str):
    return CliRunner().invoke(app, list(args))


def plain(renderable) -> list[str]:
    from rich.console import Console

    out = io.StringIO()
    Console(file=out, width=100, no_color=True, _environ={}).print(renderable)
    return [line.rstrip() for line in out.getvalue().splitlines()]


# ----- a touch named without its point (was KeyError 'missing-root.point', exit 2) ----------------


def test_box_touch_without_its_point():
    v = check_exercise("box-example-1", "tangent")
    assert (v.correct, v.score, v.codes) == (False, 0, ["missing-part"])
    assert sentences(v)[1] == (
        "The ray does just touch it, as the answer says, but the answer must also say where: "
        "at (5, 2, −2)."
    )
    assert run("check", "box-example-1", "the ray touches the box").exit_code == 1
    v = check_exercise("sphere-exercise-iii", "tangent")
    assert v.diagnoses[0].key == "missing-part.touch"


# ----- a batch never stops on one row ------------------------------------------------------------


def test_an_internal_error_stays_in_its_row(monkeypatch):
    real = batch_module.check_exercise

    def flaky(exercise, answer, tolerance=None, **kw):
        if answer == "boom":
            raise KeyError("missing-root.point")
        return real(exercise, answer, tolerance, **kw)

    monkeypatch.setattr(batch_module, "check_exercise", flaky)
    b = run_batch(
        'student,exercise,answer\na,plane-example,boom\nb,plane-example,"(5/3, 0, -4/3), behind"\n'
    )
    assert [r.status for r in b.rows] == ["bad", "right"]
    assert b.rows[0].error == ("internal error (KeyError: 'missing-root.point'); please report it")
    assert b.exit_code == 2
    assert len(list(csv.DictReader(io.StringIO(report_csv(b))))) == 2


def test_markup_in_a_name_is_text():
    b = run_batch(
        'student,exercise,answer\n[/red],plane-example,"(5/3, 0, -4/3), behind"\nz,[/b],1\n'
    )
    lines = plain(BatchView(b, plain=True))
    assert "[/red]   1        1      1.00   1.00" in lines
    assert any(
        line.startswith("3     z        [/b]      bad     no exercise '[/b]'") for line in lines
    )


# ----- a lone hit point off a mirror sphere is the hit, not R -------------------------------------


def test_mirror_sphere_hit_point_alone():
    v = check_exercise("reflect-sphere-example-1", "(4, 0, 0)")
    assert [(p.name, p.correct, p.how) for p in v.parts] == [
        ("hit", True, "exact"),
        ("reflected", False, "missing"),
    ]
    assert (v.score, v.codes) == (R(1, 2), ["missing-part"])
    v = check_exercise("reflect-sphere-example-1", "(4/3, -8/3, -8/3)")
    assert (v.score, v.codes) == (0, ["far-root", "missing-part"])
    v = check_exercise("reflect-sphere-example-1", "(1/√3, -1/√3, -1/√3)")  # R alone
    assert [(p.name, p.correct, p.how) for p in v.parts] == [
        ("hit", False, "missing"),
        ("reflected", True, "exact"),
    ]
    assert (v.score, v.codes) == (R(1, 2), ["missing-part"])
    assert sentences(v)[-1] == "The question also asks where the ray hits the mirror: at (4, 0, 0)."


# ----- rounding sentences that were not true ------------------------------------------------------


def _w(text):
    return parse_answer(text).pieces[0].comps[0]


def test_whole_numbers_and_zero_in_the_rounding_diagnosis():
    assert near_miss(_w("12"), R(123, 10)) == {"why": "whole"}  # was 'fewer than two figures'
    assert near_miss(_w("120"), sp.Integer(123)) == {"why": "whole"}  # was 'to 1 figure'
    assert _w("120").place == 10 and _w("120").figures == 2
    # a whole number is exact, however few its figures: never 'right to the digits written'
    assert near_miss(_w("5"), R(34, 7)) == {"why": "whole"}
    assert near_miss(_w("0"), -1 / sp.sqrt(3)) is None
    v = check_exercise("reflect-sphere-example-1", "(4, 0, 0), (1, 0, 0)")
    assert v.codes == ["coordinate"]  # no '0 has fewer than two significant figures'
    s = solve_text("plane", ray="(0, 0, 0) + t(2, 0, 0)", plane="x = 12.3")
    v = check_solution(s, "(12, 0, 0)")
    assert v.codes == ["coordinate", "rounding"]  # nearly right: not said to be off the plane
    assert sentences(v)[-1] == (
        "12 is 123/10 ≈ 12.3 rounded, but a whole number is read as exact: write the decimal "
        "to the digits you mean, or the exact value 123/10."
    )


# ----- the sign of n·L -------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("ex", "text"),
    [
        ("reflect-example", "(1/√6, 3/√6, 2/√6)"),
        ("reflect-example", "(-1/√6, -3/√6, -2/√6)"),
        ("reflect-exercise", "(9/10, -1/√2, 3/10)"),
    ],
)
def test_sign_of_n_dot_l(ex, text):
    v = check_exercise(ex, text)
    assert (v.codes, v.diagnoses[0].variant, v.score) == (["reflected-sign"], "n-dot-l", 0)


def test_sign_of_n_dot_l_sentence():
    v = check_exercise("reflect-exercise", "(9/10, -1/√2, 3/10)")
    assert verdict_json(v)["details"][0]["text"] == (
        "(9/10, -1/√2, 3/10) is −2(n·L)n − L (or its reverse): R worked out with the wrong sign "
        "of n·L. With L = −v/‖v‖ = (−1/2, 1/√2, −1/2) pointing towards the light, "
        "n·L = −1/(2√5), and R = 2(n·L)n − L = (1/10, −1/√2, 7/10)."
    )


# ----- readings -----------------------------------------------------------------------------------


def test_miss_claimed_names_the_rays_points_only():
    v = check_exercise("sphere-exercise-i", "no intersection")
    assert v.codes == ["miss-claimed"]
    assert sentences(v)[1:] == [
        "The ray does meet the sphere: at (5/2, 5/2, 2).",  # not (−1/2, −1/2, −4): behind it
        "Read as the ray itself (t ≥ 0), only the points ahead of its start count: the answer "
        "is then (5/2, 5/2, 2).",
    ]
    assert v.reading is None


def test_a_first_point_is_marked_as_a_point_not_as_the_whole_answer():
    v = check_exercise("sphere-exercise-i", "first (5/2, 5/2, 2)")
    assert v.correct and v.reading == "ray"  # the ray's one point, and the first
    assert sentences(v)[0] == "Right: (5/2, 5/2, 2), first (5/2, 5/2, 2)."
    assert check_exercise("sphere-exercise-i", "(5/2, 5/2, 2)").reading == "ray"
    first, plain_ = (
        check_exercise("sphere-example", a) for a in ("first (-2, 1, 0)", "(-2, 1, 0)")
    )
    assert first.score == plain_.score == R(1, 2)  # one of the two points either way
    assert first.codes == plain_.codes == ["missing-root"]


def test_wrong_under_both_readings_does_not_repeat_the_headline():
    v = check_exercise("sphere-exercise-ii", "first (1, 1, 1)")
    assert v.codes == ["hit-claimed", "missing-root", "not-on-object", "coordinate"]
    said = sentences(v)
    assert sum(s.startswith("Not right") for s in said) == 1
    assert said[-1] == (
        "Read as the ray itself (t ≥ 0), only the points ahead of its start count: the answer "
        "is then no intersection."
    )


# ----- plane: a negated side, and a side never silently missing -----------------------------------


def test_negated_side():
    assert parse_answer("it does not hit the front").words() == ["behind"]
    assert parse_answer("not from behind").words() == ["front"]
    assert parse_answer("does not intersect").words() == ["miss"]
    assert check_exercise("plane-example", "(5/3, 0, -4/3), it does not hit the front").correct
    v = check_exercise("plane-example", "(5/3, 0, -4/3), no intersection")
    # the miss beside the point is a wrong claim (the point says it meets it), and no side
    assert (v.score, v.codes) == (R(1, 3), ["miss-claimed", "missing-part"])


# ----- the terminal table -------------------------------------------------------------------------


def test_table_words_and_plain_dash():
    v = check_exercise("sphere-exercise-ii", "first (0, 0, -1)")
    assert plain(VerdictView(v, plain=True))[1:5] == [
        "  part       given         expected",
        "  first      (0, 0, -1)    no intersection     x",
        "  point 1    (0, 0, -1)    (0, 0, -1)          ok",
        "  point 2    -             (2/3, 2/3, -1/3)    x",
    ]
    v = check_exercise("plane-example", "no intersection")
    assert plain(VerdictView(v, plain=True))[3] == "  side     -        behind            x"


# ----- --json on bad input is one JSON object everywhere -----------------------------------------


def test_check_option_json_error():
    args = ["sphere", "--ray", "(-3, 0, 0) + t(1, 1, 0)", "--sphere", "x^2 + y^2 + z^2 = 5"]
    result = run(*args, "--check", "((", "--json")
    assert result.exit_code == 2
    assert json.loads(result.stdout) == {
        "exercise": None,
        "answer": "((",
        "error": "unbalanced brackets: '(' is never closed at column 2; add the closing ')'",
    }
    result = run(*args, "--check", "(-2, 1, 0)", "--tolerance", "3", "--json")
    assert result.exit_code == 2
    assert json.loads(result.stdout)["error"].startswith("--tolerance must be between 0 and 1")
    result = run("check", "plane-example", "(1, 2, 3)", "--tolerance", "2", "--json")
    assert result.exit_code == 2
    assert json.loads(result.stdout)["error"].startswith("--tolerance must be between 0 and 1")


# ----- --sample, and the README's batch transcript is real ---------------------------------------


def test_sample_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("check", "--sample", "answers.csv")
    assert (result.exit_code, result.output) == (0, "wrote answers.csv\n")
    assert Path("answers.csv").read_text(encoding="utf-8") == SAMPLE
    assert run("check", "--sample", "answers.csv").exit_code == 2  # never overwritten
    assert run("check", "--sample", "answers.csv", "--force").exit_code == 0
    assert run("check", "--sample", "x.csv", "--batch", "answers.csv").exit_code == 2
    b = run_batch(SAMPLE)
    assert [r.status for r in b.rows] == [
        "right", "wrong", "partly", "partly", "right", "right", "not read", "wrong", "bad"
    ]  # fmt: skip


def _after(command: str) -> str:
    """The lines the README shows after ``$ command`` (up to the next ``$``)."""
    m = re.search(re.escape(f"$ {command}\n") + r"(.*?)(?=^\$ |^```)", README, flags=re.S | re.M)
    assert m, command
    return m.group(1)


def test_readme_batch_files_are_the_real_ones():
    assert _after("cat answers.csv") == SAMPLE
    assert _after("cat report.csv") == report_csv(run_batch(SAMPLE))


def test_a_group_with_no_answer_marked_shows_no_score():
    """An exercise whose only answer was not read has nothing marked: no score, not 0.00."""
    b = run_batch(
        'student,exercise,answer\na,plane-example,"(5/3, 0, -4/3), behind"\n'
        'b,sphere-example,"((("\n'
    )
    lines = plain(BatchView(b, plain=True))
    assert "sphere-example  0        0      -      -" in lines
    assert "plane-example   1        1      1.00   1.00" in lines
