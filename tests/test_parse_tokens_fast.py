"""The tokenizer's quick paths (issue 24) read what the general loop reads: names with marks,
subscripts and letters beyond ASCII, numbers with points and exponents, one-character tokens
and line breaks; and a Token is still a frozen value."""

from __future__ import annotations

import dataclasses
from fractions import Fraction

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.errors import RaysolveError
from solver.parse.lexeme import quick_tokens
from solver.parse.tokens import Token, _Lexer, tokenize


def _facts(text: str) -> list[tuple[object, ...]]:
    return [
        (t.kind, t.text, t.pos, t.end, t.plain, t.newline, t.typed, t.exact) for t in tokenize(text)
    ]


CASES = {
    "P⃗ = (1, 0, 0)": [
        ("name", "P", 0, 2, False, False, "P⃗", None),
        ("=", "=", 3, 4, False, False, "", None),
        ("(", "(", 5, 6, False, False, "", None),
        ("num", "1", 6, 7, True, False, "", 1),
        (",", ",", 7, 8, False, False, "", None),
        ("num", "0", 9, 10, True, False, "", 0),
        (",", ",", 10, 11, False, False, "", None),
        ("num", "0", 12, 13, True, False, "", 0),
        (")", ")", 13, 14, False, False, "", None),
        ("end", "", 14, 14, False, False, "", None),
    ],
    "x₀ + λt": [
        ("name", "x₀", 0, 2, False, False, "", None),
        ("op", "+", 3, 4, False, False, "", None),
        ("name", "λt", 5, 7, False, False, "", None),
        ("end", "", 7, 7, False, False, "", None),
    ],
    "abcλ2": [
        ("name", "abcλ2", 0, 5, False, False, "", None),
        ("end", "", 5, 5, False, False, "", None),
    ],
    "X = 2": [
        ("name", "x", 0, 1, False, False, "X", None),
        ("=", "=", 2, 3, False, False, "", None),
        ("num", "2", 4, 5, True, False, "", 2),
        ("end", "", 5, 5, False, False, "", None),
    ],
    "_a1 b": [
        ("name", "_a1", 0, 3, False, False, "", None),
        ("name", "b", 4, 5, False, False, "", None),
        ("end", "", 5, 5, False, False, "", None),
    ],
    "2.5e-3 + 16·5 - .5 + 3.": [
        ("num", "2.5e-3", 0, 6, False, False, "", Fraction(1, 400)),
        ("op", "+", 7, 8, False, False, "", None),
        ("num", "16·5", 9, 13, False, False, "", Fraction(33, 2)),
        ("op", "-", 14, 15, False, False, "", None),
        ("num", ".5", 16, 18, False, False, "", Fraction(1, 2)),
        ("op", "+", 19, 20, False, False, "", None),
        ("num", "3.", 21, 23, False, False, "", 3),
        ("end", "", 23, 23, False, False, "", None),
    ],
    "1e": [
        ("num", "1", 0, 1, True, False, "", 1),
        ("name", "e", 1, 2, False, False, "", None),
        ("end", "", 2, 2, False, False, "", None),
    ],
    "x\n= 7,-8;9:1/2^3": [
        ("name", "x", 0, 1, False, False, "", None),
        ("=", "=", 2, 3, False, True, "", None),
        ("num", "7", 4, 5, True, False, "", 7),
        (",", ",", 5, 6, False, False, "", None),
        ("op", "-", 6, 7, False, False, "", None),
        ("num", "8", 7, 8, True, False, "", 8),
        (";", ";", 8, 9, False, False, "", None),
        ("num", "9", 9, 10, True, False, "", 9),
        (":", ":", 10, 11, False, False, "", None),
        ("num", "1", 11, 12, True, False, "", 1),
        ("op", "/", 12, 13, False, False, "", None),
        ("num", "2", 13, 14, True, False, "", 2),
        ("op", "^", 14, 15, False, False, "", None),
        ("num", "3", 15, 16, True, False, "", 3),
        ("end", "", 16, 16, False, False, "", None),
    ],
}


@pytest.mark.parametrize("text", list(CASES))
def test_tokens_are_what_the_general_loop_read(text: str) -> None:
    assert _facts(text) == CASES[text]


def test_a_number_carries_its_exact_and_sympy_values() -> None:
    tokens = tokenize("12 16·5 40")
    assert [t.value for t in tokens[:-1]] == [sp.Integer(12), sp.Rational(33, 2), sp.Integer(40)]
    assert [type(t.exact) for t in tokens[:-1]] == [int, Fraction, int]


def test_a_token_is_frozen_compared_without_its_exact_value_and_replaceable() -> None:
    tok = Token("num", "2", 0, 1, value=sp.Integer(2), plain=True, exact=2)
    with pytest.raises(dataclasses.FrozenInstanceError):
        tok.pos = 3  # type: ignore[misc]
    assert tok == Token("num", "2", 0, 1, value=sp.Integer(2), plain=True, exact=None)
    assert hash(tok) == hash(Token("num", "2", 0, 1, value=sp.Integer(2), plain=True))
    moved = dataclasses.replace(tok, pos=5, end=6)
    assert (moved.kind, moved.pos, moved.end, moved.exact, tok.pos) == ("num", 5, 6, 2, 0)
    assert (
        repr(tok)
        == "Token(kind='num', text='2', pos=0, end=1, value=2, plain=True, newline=False, typed='')"
    )


# ----- the quick lane (lexeme.quick_tokens) against the loop ------------------------------------

_QUICK_ALPHABET = "0123456789xyztXYZabe_ +-*/^(),;:=" + "0123456789  ()"


def _loop_facts(text: str) -> list[tuple[object, ...]] | str:
    """What the loop reads (its tokens' every field), or the error it raises."""
    try:
        tokens = _Lexer(text).run()
    except RaysolveError as err:
        return f"{type(err).__name__}: {err}"
    return [
        (t.kind, t.text, t.pos, t.end, t.value, t.plain, t.newline, t.typed, t.exact)
        for t in tokens
    ]


def _quick_facts(text: str) -> list[tuple[object, ...]] | None:
    tokens = quick_tokens(text)
    if tokens is None:
        return None
    return [
        (t.kind, t.text, t.pos, t.end, t.value, t.plain, t.newline, t.typed, t.exact)
        for t in tokens
    ]


@settings(max_examples=400, deadline=None)
@given(st.text(alphabet=_QUICK_ALPHABET, max_size=60))
def test_the_quick_lane_reads_what_the_loop_reads(text: str) -> None:
    quick, loop = _quick_facts(text), _loop_facts(text)
    if quick is not None:  # what it takes it reads as the loop does, and the loop does not fail
        assert quick == loop
        assert [type(f[-1]) for f in quick] == [type(f[-1]) for f in loop]


@pytest.mark.parametrize(
    "text",
    [
        "(1, 0, 0) + t(1, 0, -2)",
        "x + 2y - z - 3 = 0",
        "X = 0, x=5; y:4",
        "2*x^2 - _a1/3",
        "((1))",
        "",
        "   ",
    ],
)
def test_the_quick_lane_takes_the_commonest_text(text: str) -> None:
    assert _quick_facts(text) == _loop_facts(text)


@pytest.mark.parametrize(
    "text",
    [
        "2e3",  # an exponent, perhaps
        "2E",
        "x**2",
        "x == 1",
        "1" * 41,  # too many digits: the loop says so
        "(1, 2",  # unbalanced: the loop says where
        "1)",
        "(" * 31 + ")" * 31,  # too deep
        "1.5",
        "x\t+ 1",
        "x\n= 1",
        "x ≤ 1",
        "λ + 1",
        "[1, 2, 3]",
    ],
)
def test_the_quick_lane_leaves_the_rest_to_the_loop(text: str) -> None:
    assert quick_tokens(text) is None
