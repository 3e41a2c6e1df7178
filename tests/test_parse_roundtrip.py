"""Whatever the printer writes, the one reader reads back as the same exact value: the terminal's
text, --plain's ASCII and LaTeX, for numbers (fractions, surds, p + q√m over d) and vectors."""

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.core.vector import Vec3
from solver.parse import parse_number, parse_vector
from solver.printing.styles import fmt, to_latex

SQUAREFREE = [2, 3, 5, 6, 7, 10, 11, 13, 14, 15, 57]
ints = st.integers(-60, 60)
dens = st.integers(1, 40)


@st.composite
def exact(draw):
    """A number of the kinds the engine prints: p/q, (p/q)√m, or (a + b√m)/d."""
    shape = draw(st.sampled_from(["rational", "surd", "sum", "decimal"]))
    p, q = draw(ints), draw(dens)
    if shape == "rational":
        return sp.Rational(p, q)
    if shape == "decimal":
        return sp.Rational(p, 10 ** draw(st.integers(0, 3)))
    m = draw(st.sampled_from(SQUAREFREE))
    root = sp.Rational(p or 1, q) * sp.sqrt(m)
    if shape == "surd":
        return root
    return sp.Rational(draw(ints), draw(dens)) + root


def styles(value):
    return {
        "text": fmt(value, "unicode"),
        "plain": fmt(value, "ascii"),
        "latex": to_latex(value),
        "latex-math": f"${to_latex(value)}$",
    }


@settings(max_examples=150, deadline=None)
@given(exact())
def test_a_printed_number_reads_back_as_itself(value):
    for style, text in styles(value).items():
        assert sp.simplify(parse_number(text) - value) == 0, (style, text)
        assert parse_number(text) == value, (style, text)


@settings(max_examples=80, deadline=None)
@given(exact(), exact(), exact())
def test_a_printed_vector_reads_back_as_itself(a, b, c):
    vec = Vec3(a, b, c)
    for style, text in styles(vec).items():
        assert parse_vector(text) == vec, (style, text)


def test_the_notes_own_printings_read_back():
    v = Vec3(sp.sqrt(6) / 6, -sp.sqrt(6) / 6, sp.sqrt(6) / 3)
    latex = r"\left(\frac{1}{\sqrt{6}}, -\frac{1}{\sqrt{6}}, \frac{2}{\sqrt{6}}\right)"
    assert parse_vector(latex) == v
    assert parse_vector("(1/√6, −1/√6, 2/√6)") == v
    assert parse_vector("(1/sqrt(6), -1/sqrt(6), 2/sqrt(6))") == v
