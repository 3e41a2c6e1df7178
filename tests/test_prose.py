"""Sentences wrap as prose, and never inside a piece of maths (solver/render/prose.py)."""

import io
import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from rich.console import Console
from typer.testing import CliRunner

from solver import catalogue
from solver.cli.app import app
from solver.core.display import as_math
from solver.core.working import Phrase
from solver.printing import fmt
from solver.render.prose import Prose, keep, wrap
from solver.render.terminal import DerivationView

TITLE = (
    "Where does the ray P = (2, 10, 15) + t(−1, −3, −2) hit the mirror sphere x² + y² + z² = 57, "
    "and how is it reflected?"
)


def test_a_title_breaks_between_words_not_inside_the_sphere():
    assert wrap(TITLE, 80) == [
        "Where does the ray P = (2, 10, 15) + t(−1, −3, −2) hit the mirror sphere",
        "x² + y² + z² = 57, and how is it reflected?",
    ]


@pytest.mark.parametrize(
    ("text", "width", "lines"),
    [
        # literal maths in a template: no break beside '='
        (
            "Entry and exit are the same point: the ray only touches the box there, on the edge "
            "or corner where x = 5 and z = −2 meet.",
            100,
            [
                "Entry and exit are the same point: the ray only touches the box there, on the "
                "edge or corner where",
                "x = 5 and z = −2 meet.",
            ],
        ),
        # a bracket of maths stays whole; the inequality 0 < s < 1 too
        (
            "the unit vector along −v (‖v‖ = √14) is",
            30,
            ["the unit vector along −v", "(‖v‖ = √14) is"],
        ),
        ("an object is in the way when it meets it for 0 < s < 1:", 50,
         ["an object is in the way when it meets it for", "0 < s < 1:"]),
        # a bracket of words breaks as prose does
        (
            "and leaves it at (2, 1, 0) (it enters at the smaller t).",
            40,
            ["and leaves it at (2, 1, 0) (it enters at", "the smaller t)."],
        ),
        # ASCII (--plain): sqrt( ) inside a vector is maths, '-' and '~' bind
        (
            "so R = (1/sqrt(6), -1/sqrt(6), 2/sqrt(6)) ~ (0.4082, -0.4082, 0.8165) here",
            72,
            ["so R = (1/sqrt(6), -1/sqrt(6), 2/sqrt(6)) ~ (0.4082, -0.4082, 0.8165)", "here"],
        ),
    ],
)  # fmt: skip
def test_prose_breaks_and_maths_does_not(text, width, lines):
    assert wrap(text, width) == lines


def test_a_value_marked_by_keep_is_never_broken():
    vector = "(−27/(19√14), −65/(19√14), −10/(19√14))"
    lines = wrap(f"the answer is {keep(vector)}, so", 50)
    assert lines == ["the answer is", f"{vector}, so"]


def test_maths_wider_than_the_line_breaks_beside_an_operator_then_after_a_comma():
    vector = "(−27/(19√14), −65/(19√14), −10/(19√14))"
    assert wrap(f"R = {keep(vector)}", 30) == ["R = (−27/(19√14), −65/(19√14),", "−10/(19√14))"]
    assert wrap(f"so R = {keep(vector)} ≈ {keep('(−0.3798, −0.9143, −0.1407)')}", 60) == [
        "so R = (−27/(19√14), −65/(19√14), −10/(19√14))",
        "≈ (−0.3798, −0.9143, −0.1407)",
    ]
    assert wrap("abcdefghijklmnopqrstuvwxyz", 10) == ["abcdefghij", "klmnopqrst", "uvwxyz"]
    assert wrap("", 10) == [""]


PROSE = st.sampled_from(["the", "ray", "meets", "a", "sphere", "(it", "is", "first)", "so", "at"])
MATHS = st.builds(
    lambda a, b, c: f"({a}, {b}, {c})", *[st.integers(-99, 99).map(str)] * 3
) | st.sampled_from(["x² + y² + z² = 57", "t = 2/3", "n·v < 0", "1/√6"])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.one_of(PROSE, MATHS.map(keep)), min_size=1, max_size=30), st.integers(20, 90))
def test_wrapping_keeps_every_word_fits_the_width_and_never_splits_maths(parts, width):
    text = " ".join(parts)
    lines = wrap(text, width)
    assert " ".join(lines) == text.replace("\x1f", " ")
    assert all(len(line) <= width for line in lines)
    for part in parts:
        if "\x1f" in part and len(part) <= width:
            assert any(part.replace("\x1f", " ") in line for line in lines), part


def _maths_in_sentences(derivation):
    """Every value the working puts into its title and sentences, as the terminal shows it."""
    values = list(derivation.values.values())
    for step in derivation:
        values += list(step.values.values())
    values += [x for v in values if isinstance(v, Phrase) for x in v.values.values()]
    values = [v for v in values if not isinstance(v, Phrase)]
    for v in values:
        items = v if isinstance(v, tuple) and len(v) != 3 else (v,)
        for item in items:
            yield fmt(as_math(item), "unicode")


@pytest.mark.parametrize("ex_id", list(catalogue.catalogue()))
@pytest.mark.parametrize("width", [50, 80])
def test_piped_working_never_breaks_a_value_of_a_sentence(ex_id, width, monkeypatch):
    monkeypatch.setenv("COLUMNS", str(width))
    result = CliRunner().invoke(app, ["exercise", "show", ex_id])
    assert result.exit_code == 0
    lines = result.output.splitlines()
    derivation = catalogue.get(ex_id).solve().derivation
    for shown in _maths_in_sentences(derivation):
        if len(shown) <= width and " " in shown:
            assert any(shown in line for line in lines), (ex_id, shown)
    prose = [line for line in lines if not line.startswith((" ", "│", "╭", "╰"))]
    assert all(len(line) <= width for line in prose), ex_id


def test_the_issue_s_example_piped():
    result = CliRunner().invoke(
        app, ["reflect", "--ray", "(2, 10, 15) + t(-1, -3, -2)", "--sphere", "x^2 + y^2 + z^2 = 57"]
    )
    lines = result.output.splitlines()
    assert lines[:2] == [
        "Where does the ray P = (2, 10, 15) + t(−1, −3, −2) hit the mirror sphere",
        "x² + y² + z² = 57, and how is it reflected?",
    ]
    assert "The vector L points towards the light source: the unit vector along −v" in lines
    assert "(‖v‖ = √14) is" in lines
    assert [line for line in lines if line.endswith(" ")] == []


def test_a_line_of_maths_wider_than_the_console_stays_whole_and_is_not_cut():
    """In a terminal 40 columns wide the maths line is written whole (the terminal wraps it);
    piped, it is one line."""
    sol = catalogue.get("reflect-sphere-example-2").solve()
    long = "    R = (−27/(19√14), −65/(19√14), −10/(19√14))   ≈ (−0.3798, −0.9143, −0.1407)"
    for terminal in (True, False):
        out = io.StringIO()
        console = Console(file=out, width=40, force_terminal=terminal, no_color=True, _environ={})
        console.print(DerivationView(sol.derivation), crop=False)
        assert long in re.sub(r"\x1b\[[0-9;]*m", "", out.getvalue()).splitlines()


def test_prose_keeps_the_styles_of_a_rich_text():
    from rich.text import Text

    text = Text("It should be: ")
    text.append("(−20/7, −32/7, 37/7) ≈ (−2.857, −4.571, 5.286)", style="green")
    out = io.StringIO()
    Console(file=out, width=30, force_terminal=True, _environ={}).print(Prose(text))
    got = out.getvalue()
    assert "\x1b[32m(−20/7, −32/7, 37/7)\x1b[0m" in got
    plain = Console(file=io.StringIO(), width=30, no_color=True, _environ={})
    with plain.capture() as cap:
        plain.print(Prose(text))
    assert cap.get().splitlines() == [
        "It should be:",
        "(−20/7, −32/7, 37/7)",
        "≈ (−2.857, −4.571, 5.286)",
    ]
